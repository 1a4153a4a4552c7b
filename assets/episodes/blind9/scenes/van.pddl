; A camper van interior: the arm passes crockery, bedding, gadgets and snacks, works the overhead locker and its push catch, folds blankets, and works the gas hob and the gas bottle, the three-way fridge, the roof vent, the water pump and its tank, and the electric entry step.
(define (domain camper_van)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    stowable locker hob fridge rooflight waterpump entrystep - object
    crockery bedding gadget snack - stowable
  )
  (:predicates
    (hands_empty)
    (gas_on)
    (held ?s - stowable)
    (in_locker ?s - stowable ?l - locker)
    (stowed ?s - stowable)
    (locker_open ?l - locker)
    (catch_on ?l - locker)
    (folded ?b - bedding)
    (hob_lit ?h - hob)
    (fridge_running ?f - fridge)
    (vent_up ?v - rooflight)
    (tank_full ?p - waterpump)
    (pump_running ?p - waterpump)
    (step_out ?t - entrystep)
  )
  (:action grasp_item
    :parameters (?s - stowable)
    :precondition (and (hands_empty) (not (stowed ?s)))
    :effect (and (held ?s) (not (hands_empty))))
  (:action hand_to_user
    :parameters (?s - stowable)
    :precondition (held ?s)
    :effect (and (not (held ?s)) (hands_empty)))
  (:action take_from_locker
    :parameters (?s - stowable ?l - locker)
    :precondition (and (hands_empty) (in_locker ?s ?l) (locker_open ?l))
    :effect (and (held ?s) (not (hands_empty)) (not (in_locker ?s ?l)) (not (stowed ?s))))
  (:action stow_in_locker
    :parameters (?s - stowable ?l - locker)
    :precondition (and (held ?s) (locker_open ?l))
    :effect (and (in_locker ?s ?l) (stowed ?s) (hands_empty) (not (held ?s))))
  (:action open_locker
    :parameters (?l - locker)
    :precondition (and (not (locker_open ?l)) (not (catch_on ?l)))
    :effect (locker_open ?l))
  (:action close_locker
    :parameters (?l - locker)
    :precondition (locker_open ?l)
    :effect (not (locker_open ?l)))
  (:action release_catch
    :parameters (?l - locker)
    :precondition (catch_on ?l)
    :effect (not (catch_on ?l)))
  (:action set_catch
    :parameters (?l - locker)
    :precondition (not (catch_on ?l))
    :effect (catch_on ?l))
  (:action fold_blanket
    :parameters (?b - bedding)
    :precondition (and (held ?b) (not (folded ?b)))
    :effect (folded ?b))
  (:action light_hob
    :parameters (?h - hob)
    :precondition (and (gas_on) (not (hob_lit ?h)))
    :effect (hob_lit ?h))
  (:action hob_off
    :parameters (?h - hob)
    :precondition (hob_lit ?h)
    :effect (not (hob_lit ?h)))
  (:action gas_open
    :parameters ()
    :precondition (not (gas_on))
    :effect (gas_on))
  (:action gas_close
    :parameters ()
    :precondition (gas_on)
    :effect (not (gas_on)))
  (:action fridge_on
    :parameters (?f - fridge)
    :precondition (and (gas_on) (not (fridge_running ?f)))
    :effect (fridge_running ?f))
  (:action fridge_off
    :parameters (?f - fridge)
    :precondition (fridge_running ?f)
    :effect (not (fridge_running ?f)))
  (:action open_vent
    :parameters (?v - rooflight)
    :precondition (not (vent_up ?v))
    :effect (vent_up ?v))
  (:action close_vent
    :parameters (?v - rooflight)
    :precondition (vent_up ?v)
    :effect (not (vent_up ?v)))
  (:action fill_tank
    :parameters (?p - waterpump)
    :precondition (not (tank_full ?p))
    :effect (tank_full ?p))
  (:action pump_on
    :parameters (?p - waterpump)
    :precondition (and (tank_full ?p) (not (pump_running ?p)))
    :effect (pump_running ?p))
  (:action pump_off
    :parameters (?p - waterpump)
    :precondition (pump_running ?p)
    :effect (not (pump_running ?p)))
  (:action deploy_step
    :parameters (?t - entrystep)
    :precondition (not (step_out ?t))
    :effect (step_out ?t))
  (:action retract_step
    :parameters (?t - entrystep)
    :precondition (step_out ?t)
    :effect (not (step_out ?t))))
