; A utility room: the arm loads and unloads the washer and the dryer, doses detergent, works the
; stopcock, the steam iron, the clothes airer and the light, and passes things over.
(define (domain utility_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable appliance furniture - object
    laundry soap clip iron - portable
    machine valve lamp - appliance
    washer dryer - machine
    hamper airer - furniture)
  (:predicates
    (arm_idle)
    (carrying ?x - portable)
    (loaded ?x - portable)
    (in_drum ?g - laundry ?m - machine)
    (in_hamper ?g - laundry ?h - hamper)
    (draped ?g - laundry ?a - airer)
    (hatch_open ?m - machine)
    (cycling ?m - machine)
    (dosed ?w - washer)
    (valve_open ?v - valve)
    (unfolded ?a - airer)
    (iron_plugged ?i - iron)
    (reservoir_full ?i - iron)
    (heated ?i - iron)
    (bulb_on ?l - lamp))

  (:action lift
    :parameters (?x - portable)
    :precondition (and (arm_idle) (not (loaded ?x)))
    :effect (and (carrying ?x) (not (arm_idle))))

  (:action give
    :parameters (?x - portable)
    :precondition (carrying ?x)
    :effect (and (arm_idle) (not (carrying ?x))))

  (:action load
    :parameters (?g - laundry ?m - machine)
    :precondition (and (carrying ?g) (hatch_open ?m) (not (cycling ?m)))
    :effect (and (in_drum ?g ?m) (loaded ?g) (arm_idle) (not (carrying ?g))))

  (:action unload
    :parameters (?g - laundry ?m - machine)
    :precondition (and (arm_idle) (hatch_open ?m) (in_drum ?g ?m) (not (cycling ?m)))
    :effect (and (carrying ?g) (not (arm_idle)) (not (in_drum ?g ?m)) (not (loaded ?g))))

  (:action drop_in_basket
    :parameters (?g - laundry ?h - hamper)
    :precondition (carrying ?g)
    :effect (and (in_hamper ?g ?h) (arm_idle) (not (carrying ?g))))

  (:action peg_on_airer
    :parameters (?g - laundry ?a - airer)
    :precondition (and (carrying ?g) (unfolded ?a))
    :effect (and (draped ?g ?a) (arm_idle) (not (carrying ?g))))

  (:action open_hatch
    :parameters (?m - machine)
    :precondition (and (arm_idle) (not (hatch_open ?m)) (not (cycling ?m)))
    :effect (hatch_open ?m))

  (:action close_hatch
    :parameters (?m - machine)
    :precondition (hatch_open ?m)
    :effect (not (hatch_open ?m)))

  (:action add_detergent
    :parameters (?d - soap ?w - washer)
    :precondition (and (carrying ?d) (not (dosed ?w)))
    :effect (dosed ?w))

  (:action start_wash
    :parameters (?w - washer ?v - valve)
    :precondition (and (not (hatch_open ?w)) (not (cycling ?w)) (dosed ?w) (valve_open ?v))
    :effect (cycling ?w))

  (:action start_drying
    :parameters (?d - dryer)
    :precondition (and (not (hatch_open ?d)) (not (cycling ?d)))
    :effect (cycling ?d))

  (:action stop_cycle
    :parameters (?m - machine)
    :precondition (cycling ?m)
    :effect (not (cycling ?m)))

  (:action open_valve
    :parameters (?v - valve)
    :precondition (and (arm_idle) (not (valve_open ?v)))
    :effect (valve_open ?v))

  (:action close_valve
    :parameters (?v - valve)
    :precondition (and (arm_idle) (valve_open ?v))
    :effect (not (valve_open ?v)))

  (:action unfold_airer
    :parameters (?a - airer)
    :precondition (and (arm_idle) (not (unfolded ?a)))
    :effect (unfolded ?a))

  (:action fold_airer
    :parameters (?a - airer)
    :precondition (and (arm_idle) (unfolded ?a))
    :effect (not (unfolded ?a)))

  (:action plug_in_iron
    :parameters (?i - iron)
    :precondition (and (arm_idle) (not (iron_plugged ?i)))
    :effect (iron_plugged ?i))

  (:action unplug_iron
    :parameters (?i - iron)
    :precondition (and (arm_idle) (iron_plugged ?i))
    :effect (not (iron_plugged ?i)))

  (:action fill_reservoir
    :parameters (?i - iron)
    :precondition (and (carrying ?i) (not (reservoir_full ?i)))
    :effect (reservoir_full ?i))

  (:action heat_up
    :parameters (?i - iron)
    :precondition (and (iron_plugged ?i) (reservoir_full ?i) (not (heated ?i)))
    :effect (heated ?i))

  (:action cool_down
    :parameters (?i - iron)
    :precondition (heated ?i)
    :effect (not (heated ?i)))

  (:action bulb_up
    :parameters (?l - lamp)
    :precondition (not (bulb_on ?l))
    :effect (bulb_on ?l))

  (:action bulb_down
    :parameters (?l - lamp)
    :precondition (bulb_on ?l)
    :effect (not (bulb_on ?l))))
