; A laundry room: the arm loads and empties the machines, hangs washing out, works the iron's plug.
(define (domain laundry)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item appliance furniture - object
    garment detergent pegs - item
    washer dryer iron - appliance
    basket airer shelf board - furniture)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?f - furniture)
    (inside ?g - garment ?a - appliance)
    (hung ?g - garment ?r - airer)
    (door_open ?a - appliance)
    (running ?a - appliance)
    (plugged_in ?a - appliance)
    (dosed ?w - washer)
    (within_reach ?x - object))

  (:action pick_up
    :parameters (?i - item ?f - furniture)
    :precondition (and (hand_empty) (on ?i ?f) (within_reach ?i))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?f))))

  (:action put_down
    :parameters (?i - item ?f - furniture)
    :precondition (and (holding ?i) (within_reach ?f))
    :effect (and (on ?i ?f) (hand_empty) (not (holding ?i))))

  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  (:action load
    :parameters (?g - garment ?a - appliance)
    :precondition (and (holding ?g) (door_open ?a) (not (running ?a)) (within_reach ?a))
    :effect (and (inside ?g ?a) (hand_empty) (not (holding ?g))))

  (:action unload
    :parameters (?g - garment ?a - appliance)
    :precondition (and (hand_empty) (inside ?g ?a) (door_open ?a) (not (running ?a)) (within_reach ?a))
    :effect (and (holding ?g) (not (hand_empty)) (not (inside ?g ?a))))

  (:action hang_out
    :parameters (?g - garment ?r - airer)
    :precondition (and (holding ?g) (within_reach ?r))
    :effect (and (hung ?g ?r) (hand_empty) (not (holding ?g))))

  (:action open_door
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (not (door_open ?a)) (not (running ?a)) (within_reach ?a))
    :effect (door_open ?a))

  (:action close_door
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (door_open ?a) (within_reach ?a))
    :effect (not (door_open ?a)))

  (:action switch_on
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (plugged_in ?a) (not (door_open ?a)) (not (running ?a)) (within_reach ?a))
    :effect (running ?a))

  (:action switch_off
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (running ?a) (within_reach ?a))
    :effect (not (running ?a)))

  (:action plug_in
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (not (plugged_in ?a)) (within_reach ?a))
    :effect (plugged_in ?a))

  (:action unplug
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (plugged_in ?a) (not (running ?a)) (within_reach ?a))
    :effect (not (plugged_in ?a)))

  (:action add_detergent
    :parameters (?d - detergent ?w - washer)
    :precondition (and (holding ?d) (door_open ?w) (within_reach ?w))
    :effect (dosed ?w)))
