; A mudroom by the back door: the arm passes boots, coats, leads and umbrellas, works the padlocked storage bench, laces and scrapes boots, hangs coats, opens umbrellas, and works the porch light, the boot dryer, the wall socket and the back door.
(define (domain mudroom)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    carryable bench porchlight bootdryer backdoor - object
    footwear garment lead brolly trinket - carryable
  )
  (:predicates
    (gripper_empty)
    (mains_on)
    (gripping ?c - carryable)
    (stowed ?c - carryable ?b - bench)
    (in_box ?c - carryable)
    (seat_up ?b - bench)
    (padlocked ?b - bench)
    (laced ?f - footwear)
    (muddy ?f - footwear)
    (on_peg ?g - garment)
    (furled ?u - brolly)
    (porch_lit ?l - porchlight)
    (dryer_running ?d - bootdryer)
    (door_ajar ?d - backdoor)
    (bolted ?d - backdoor)
  )
  (:action grip
    :parameters (?c - carryable)
    :precondition (and (gripper_empty) (not (in_box ?c)))
    :effect (and (gripping ?c) (not (gripper_empty))))
  (:action hand_over
    :parameters (?c - carryable)
    :precondition (gripping ?c)
    :effect (and (not (gripping ?c)) (gripper_empty)))
  (:action fetch_out
    :parameters (?c - carryable ?b - bench)
    :precondition (and (gripper_empty) (stowed ?c ?b) (seat_up ?b))
    :effect (and (gripping ?c) (not (gripper_empty)) (not (stowed ?c ?b)) (not (in_box ?c))))
  (:action stow
    :parameters (?c - carryable ?b - bench)
    :precondition (and (gripping ?c) (seat_up ?b))
    :effect (and (stowed ?c ?b) (in_box ?c) (gripper_empty) (not (gripping ?c))))
  (:action lift_seat
    :parameters (?b - bench)
    :precondition (and (not (seat_up ?b)) (not (padlocked ?b)))
    :effect (seat_up ?b))
  (:action lower_seat
    :parameters (?b - bench)
    :precondition (seat_up ?b)
    :effect (not (seat_up ?b)))
  (:action undo_padlock
    :parameters (?b - bench)
    :precondition (padlocked ?b)
    :effect (not (padlocked ?b)))
  (:action snap_padlock
    :parameters (?b - bench)
    :precondition (not (padlocked ?b))
    :effect (padlocked ?b))
  (:action unlace
    :parameters (?f - footwear)
    :precondition (laced ?f)
    :effect (not (laced ?f)))
  (:action lace_up
    :parameters (?f - footwear)
    :precondition (not (laced ?f))
    :effect (laced ?f))
  (:action scrape_boot
    :parameters (?f - footwear)
    :precondition (and (gripping ?f) (muddy ?f))
    :effect (not (muddy ?f)))
  (:action hang_on_peg
    :parameters (?g - garment)
    :precondition (and (gripping ?g) (not (on_peg ?g)))
    :effect (and (on_peg ?g) (not (gripping ?g)) (gripper_empty)))
  (:action unhook
    :parameters (?g - garment)
    :precondition (and (gripper_empty) (on_peg ?g))
    :effect (and (not (on_peg ?g)) (gripping ?g) (not (gripper_empty))))
  (:action put_brolly_up
    :parameters (?u - brolly)
    :precondition (and (gripping ?u) (furled ?u))
    :effect (not (furled ?u)))
  (:action roll_brolly
    :parameters (?u - brolly)
    :precondition (not (furled ?u))
    :effect (furled ?u))
  (:action porch_on
    :parameters (?l - porchlight)
    :precondition (and (not (porch_lit ?l)) (mains_on))
    :effect (porch_lit ?l))
  (:action porch_off
    :parameters (?l - porchlight)
    :precondition (porch_lit ?l)
    :effect (not (porch_lit ?l)))
  (:action run_dryer
    :parameters (?d - bootdryer)
    :precondition (and (not (dryer_running ?d)) (mains_on))
    :effect (dryer_running ?d))
  (:action halt_dryer
    :parameters (?d - bootdryer)
    :precondition (dryer_running ?d)
    :effect (not (dryer_running ?d)))
  (:action mains_up
    :parameters ()
    :precondition (not (mains_on))
    :effect (mains_on))
  (:action mains_down
    :parameters ()
    :precondition (mains_on)
    :effect (not (mains_on)))
  (:action swing_door_open
    :parameters (?d - backdoor)
    :precondition (and (not (door_ajar ?d)) (not (bolted ?d)))
    :effect (door_ajar ?d))
  (:action pull_door_to
    :parameters (?d - backdoor)
    :precondition (door_ajar ?d)
    :effect (not (door_ajar ?d)))
  (:action draw_bolt
    :parameters (?d - backdoor)
    :precondition (bolted ?d)
    :effect (not (bolted ?d)))
  (:action shoot_bolt
    :parameters (?d - backdoor)
    :precondition (not (bolted ?d))
    :effect (bolted ?d)))
