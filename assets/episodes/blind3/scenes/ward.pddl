; A hospital ward bedside: the arm on the patient's wheelchair passes things from the over-bed
; table and the bedside locker, pours water, works the bed's backrest, the curtain, the blind
; and the lights, and rings for the nurse.
(define (domain bedside_care)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    carryable fixture - object
    drinkware jug gadget personal reading - carryable
    table_surface locker bed screen lamp call_bell window_blind - fixture)
  (:predicates
    (arm_free)
    (in_gripper ?c - carryable)
    (placed_on ?c - carryable ?t - table_surface)
    (stored_in ?c - carryable ?l - locker)
    (in_a_drawer ?c - carryable)
    (drawer_open ?l - locker)
    (beyond_reach ?x - object)
    (contains_water ?j - jug)
    (cup_full ?d - drinkware)
    (head_raised ?b - bed)
    (curtain_drawn ?s - screen)
    (light_on ?l - lamp)
    (alerted ?b - call_bell)
    (blind_lowered ?w - window_blind)
    (on_charge ?g - gadget))

  (:action take
    :parameters (?c - carryable)
    :precondition (and (arm_free) (not (beyond_reach ?c)) (not (in_a_drawer ?c)))
    :effect (and (in_gripper ?c) (not (arm_free))))

  (:action give
    :parameters (?c - carryable)
    :precondition (in_gripper ?c)
    :effect (and (arm_free) (not (in_gripper ?c))))

  (:action place_on
    :parameters (?c - carryable ?t - table_surface)
    :precondition (and (in_gripper ?c) (not (beyond_reach ?t)))
    :effect (and (placed_on ?c ?t) (arm_free) (not (in_gripper ?c))))

  (:action put_away
    :parameters (?c - carryable ?l - locker)
    :precondition (and (in_gripper ?c) (drawer_open ?l))
    :effect (and (stored_in ?c ?l) (in_a_drawer ?c) (arm_free) (not (in_gripper ?c))))

  (:action retrieve
    :parameters (?c - carryable ?l - locker)
    :precondition (and (arm_free) (drawer_open ?l) (stored_in ?c ?l))
    :effect (and (in_gripper ?c) (not (arm_free)) (not (stored_in ?c ?l)) (not (in_a_drawer ?c))))

  (:action pull_drawer
    :parameters (?l - locker)
    :precondition (and (arm_free) (not (drawer_open ?l)))
    :effect (drawer_open ?l))

  (:action push_drawer
    :parameters (?l - locker)
    :precondition (and (arm_free) (drawer_open ?l))
    :effect (not (drawer_open ?l)))

  (:action pour_water
    :parameters (?j - jug ?d - drinkware)
    :precondition (and (in_gripper ?j) (contains_water ?j) (not (cup_full ?d)))
    :effect (cup_full ?d))

  (:action raise_backrest
    :parameters (?b - bed)
    :precondition (and (arm_free) (not (head_raised ?b)))
    :effect (head_raised ?b))

  (:action lower_backrest
    :parameters (?b - bed)
    :precondition (and (arm_free) (head_raised ?b))
    :effect (not (head_raised ?b)))

  (:action draw_round
    :parameters (?s - screen)
    :precondition (and (arm_free) (not (curtain_drawn ?s)) (not (beyond_reach ?s)))
    :effect (curtain_drawn ?s))

  (:action draw_back
    :parameters (?s - screen)
    :precondition (and (arm_free) (curtain_drawn ?s) (not (beyond_reach ?s)))
    :effect (not (curtain_drawn ?s)))

  (:action lamp_on
    :parameters (?l - lamp)
    :precondition (and (not (light_on ?l)) (not (beyond_reach ?l)))
    :effect (light_on ?l))

  (:action lamp_off
    :parameters (?l - lamp)
    :precondition (and (light_on ?l) (not (beyond_reach ?l)))
    :effect (not (light_on ?l)))

  (:action ring_for_nurse
    :parameters (?b - call_bell)
    :precondition (and (not (alerted ?b)) (not (beyond_reach ?b)))
    :effect (alerted ?b))

  (:action cancel_call
    :parameters (?b - call_bell)
    :precondition (alerted ?b)
    :effect (not (alerted ?b)))

  (:action lower_blind
    :parameters (?w - window_blind)
    :precondition (and (not (blind_lowered ?w)) (not (beyond_reach ?w)))
    :effect (blind_lowered ?w))

  (:action raise_blind
    :parameters (?w - window_blind)
    :precondition (and (blind_lowered ?w) (not (beyond_reach ?w)))
    :effect (not (blind_lowered ?w)))

  (:action plug_charger
    :parameters (?g - gadget)
    :precondition (and (arm_free) (not (on_charge ?g)) (not (beyond_reach ?g)))
    :effect (on_charge ?g)))
