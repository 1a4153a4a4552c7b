(define (domain watch_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types keeperthing - object carryable installation - keeperthing instrument paperwork flask cup - carryable optic - instrument chest device blind lantern - installation)
  (:predicates (claw_free) (beacon_turning) (carrying ?i - carryable) (inside_chest ?i - carryable ?c - chest)
    (chest_open ?c - chest) (chest_locked ?c - chest) (powered_up ?a - device) (stoppered ?b - flask)
    (filled_up ?v - cup) (blind_up ?r - blind) (lit ?l - lantern) (sooty ?l - lantern))
  (:action lift_item
    :parameters (?i - carryable)
    :precondition (and (claw_free) (not (carrying ?i)))
    :effect (and (carrying ?i) (not (claw_free))))
  (:action hand_to_keeper
    :parameters (?i - carryable)
    :precondition (and (carrying ?i))
    :effect (and (not (carrying ?i)) (claw_free)))
  (:action set_aside
    :parameters (?i - carryable)
    :precondition (and (carrying ?i))
    :effect (and (not (carrying ?i)) (claw_free)))
  (:action get_out_of_chest
    :parameters (?i - carryable ?c - chest)
    :precondition (and (claw_free) (inside_chest ?i ?c) (chest_open ?c))
    :effect (and (carrying ?i) (not (inside_chest ?i ?c)) (not (claw_free))))
  (:action put_in_chest
    :parameters (?i - carryable ?c - chest)
    :precondition (and (carrying ?i) (chest_open ?c))
    :effect (and (inside_chest ?i ?c) (not (carrying ?i)) (claw_free)))
  (:action open_chest
    :parameters (?c - chest)
    :precondition (and (not (chest_open ?c)) (not (chest_locked ?c)))
    :effect (and (chest_open ?c)))
  (:action close_chest
    :parameters (?c - chest)
    :precondition (and (chest_open ?c))
    :effect (and (not (chest_open ?c))))
  (:action unlock_chest
    :parameters (?c - chest)
    :precondition (and (chest_locked ?c))
    :effect (and (not (chest_locked ?c))))
  (:action lock_chest
    :parameters (?c - chest)
    :precondition (and (not (chest_locked ?c)))
    :effect (and (chest_locked ?c)))
  (:action power_device
    :parameters (?a - device)
    :precondition (and (not (powered_up ?a)))
    :effect (and (powered_up ?a)))
  (:action cut_power
    :parameters (?a - device)
    :precondition (and (powered_up ?a))
    :effect (and (not (powered_up ?a))))
  (:action start_beacon
    :parameters ()
    :precondition (and (not (beacon_turning)))
    :effect (and (beacon_turning)))
  (:action stop_beacon
    :parameters ()
    :precondition (and (beacon_turning))
    :effect (and (not (beacon_turning))))
  (:action stopper_flask
    :parameters (?b - flask)
    :precondition (and (not (stoppered ?b)))
    :effect (and (stoppered ?b)))
  (:action unstopper_flask
    :parameters (?b - flask)
    :precondition (and (stoppered ?b))
    :effect (and (not (stoppered ?b))))
  (:action fill_cup
    :parameters (?v - cup)
    :precondition (and (not (filled_up ?v)) (claw_free))
    :effect (and (filled_up ?v)))
  (:action empty_cup
    :parameters (?v - cup)
    :precondition (and (filled_up ?v) (claw_free))
    :effect (and (not (filled_up ?v))))
  (:action roll_blind_up
    :parameters (?r - blind)
    :precondition (and (not (blind_up ?r)))
    :effect (and (blind_up ?r)))
  (:action pull_blind_down
    :parameters (?r - blind)
    :precondition (and (blind_up ?r))
    :effect (and (not (blind_up ?r))))
  (:action light_lantern
    :parameters (?l - lantern)
    :precondition (and (not (lit ?l)))
    :effect (and (lit ?l)))
  (:action snuff_lantern
    :parameters (?l - lantern)
    :precondition (and (lit ?l))
    :effect (and (not (lit ?l))))
  (:action trim_wick
    :parameters (?l - lantern)
    :precondition (and (not (lit ?l)) (sooty ?l))
    :effect (and (not (sooty ?l)))))
