(define (domain ferry_cabin)
  (:requirements :strips :typing :negative-preconditions)
  (:types portable - cabin_thing handy - portable bottle - handy cup - handy kit - handy bulky - portable inflatable - bulky fixture - cabin_thing stowage - fixture appliance - fixture kettle - appliance bunk - fixture)
  (:predicates (claw_empty) (telly_on) (carrying ?x - portable) (stowed_in ?x - portable ?f - stowage) (locker_open ?f - stowage) (locker_locked ?f - stowage) (switched_on ?d - appliance) (lid_on ?b - bottle) (has_drink ?c - cup) (folded_up ?r - bunk) (blown_up ?p - inflatable))
  (:action pick_up_item
    :parameters (?x - portable)
    :precondition (claw_empty)
    :effect (and (carrying ?x) (not (claw_empty))))
  (:action hand_to_passenger
    :parameters (?x - portable)
    :precondition (carrying ?x)
    :effect (and (not (carrying ?x)) (claw_empty)))
  (:action put_item_down
    :parameters (?x - portable)
    :precondition (carrying ?x)
    :effect (and (not (carrying ?x)) (claw_empty)))
  (:action take_from_stowage
    :parameters (?x - portable ?f - stowage)
    :precondition (and (claw_empty) (locker_open ?f) (stowed_in ?x ?f))
    :effect (and (carrying ?x) (not (claw_empty)) (not (stowed_in ?x ?f))))
  (:action stow_in
    :parameters (?x - portable ?f - stowage)
    :precondition (and (carrying ?x) (locker_open ?f))
    :effect (and (stowed_in ?x ?f) (claw_empty) (not (carrying ?x))))
  (:action open_stowage
    :parameters (?f - stowage)
    :precondition (and (not (locker_open ?f)) (not (locker_locked ?f)))
    :effect (locker_open ?f))
  (:action shut_stowage
    :parameters (?f - stowage)
    :precondition (locker_open ?f)
    :effect (not (locker_open ?f)))
  (:action unlock_stowage
    :parameters (?f - stowage)
    :precondition (locker_locked ?f)
    :effect (not (locker_locked ?f)))
  (:action lock_stowage
    :parameters (?f - stowage)
    :precondition (not (locker_locked ?f))
    :effect (locker_locked ?f))
  (:action switch_on_appliance
    :parameters (?d - appliance)
    :precondition (not (switched_on ?d))
    :effect (switched_on ?d))
  (:action switch_off_appliance
    :parameters (?d - appliance)
    :precondition (switched_on ?d)
    :effect (not (switched_on ?d)))
  (:action switch_tv_on
    :parameters ()
    :precondition (not (telly_on))
    :effect (telly_on))
  (:action switch_tv_off
    :parameters ()
    :precondition (telly_on)
    :effect (not (telly_on)))
  (:action screw_lid_on
    :parameters (?b - bottle)
    :precondition (not (lid_on ?b))
    :effect (lid_on ?b))
  (:action unscrew_lid
    :parameters (?b - bottle)
    :precondition (lid_on ?b)
    :effect (not (lid_on ?b)))
  (:action pour_water_into
    :parameters (?c - cup)
    :precondition (not (has_drink ?c))
    :effect (has_drink ?c))
  (:action tip_cup_out
    :parameters (?c - cup)
    :precondition (has_drink ?c)
    :effect (not (has_drink ?c)))
  (:action fold_bunk_up
    :parameters (?r - bunk)
    :precondition (not (folded_up ?r))
    :effect (folded_up ?r))
  (:action let_bunk_down
    :parameters (?r - bunk)
    :precondition (folded_up ?r)
    :effect (not (folded_up ?r)))
  (:action inflate_pillow
    :parameters (?p - inflatable)
    :precondition (not (blown_up ?p))
    :effect (blown_up ?p))
  (:action deflate_pillow
    :parameters (?p - inflatable)
    :precondition (blown_up ?p)
    :effect (not (blown_up ?p)))
  (:action brew_into
    :parameters (?c - cup ?k - kettle)
    :precondition (and (switched_on ?k) (not (has_drink ?c)))
    :effect (has_drink ?c)))
