(define (domain bee_shed)
  (:requirements :strips :typing :negative-preconditions)
  (:types shedthing - object loose fixture - shedthing implement frame jar pail garment - loose smoker - implement locker machine hatch - fixture)
  (:predicates (tongs_empty) (heater_running) (gripping ?i - loose) (stored_in ?i - loose ?c - locker)
    (is_open ?c - locker) (padlocked ?c - locker) (running ?a - machine) (lidded ?b - jar)
    (brimming ?v - pail) (raised ?r - hatch) (smouldering ?s - smoker) (waxed_over ?f - frame))
  (:action pick_up_thing
    :parameters (?i - loose)
    :precondition (and (tongs_empty) (not (gripping ?i)))
    :effect (and (gripping ?i) (not (tongs_empty))))
  (:action pass_to_keeper
    :parameters (?i - loose)
    :precondition (and (gripping ?i))
    :effect (and (not (gripping ?i)) (tongs_empty)))
  (:action lay_down
    :parameters (?i - loose)
    :precondition (and (gripping ?i))
    :effect (and (not (gripping ?i)) (tongs_empty)))
  (:action fetch_from_locker
    :parameters (?i - loose ?c - locker)
    :precondition (and (tongs_empty) (stored_in ?i ?c) (is_open ?c))
    :effect (and (gripping ?i) (not (stored_in ?i ?c)) (not (tongs_empty))))
  (:action stow_in_locker
    :parameters (?i - loose ?c - locker)
    :precondition (and (gripping ?i) (is_open ?c))
    :effect (and (stored_in ?i ?c) (not (gripping ?i)) (tongs_empty)))
  (:action open_locker
    :parameters (?c - locker)
    :precondition (and (not (is_open ?c)) (not (padlocked ?c)))
    :effect (and (is_open ?c)))
  (:action shut_locker
    :parameters (?c - locker)
    :precondition (and (is_open ?c))
    :effect (and (not (is_open ?c))))
  (:action unpadlock
    :parameters (?c - locker)
    :precondition (and (padlocked ?c))
    :effect (and (not (padlocked ?c))))
  (:action padlock_locker
    :parameters (?c - locker)
    :precondition (and (not (padlocked ?c)))
    :effect (and (padlocked ?c)))
  (:action start_machine
    :parameters (?a - machine)
    :precondition (and (not (running ?a)))
    :effect (and (running ?a)))
  (:action stop_machine
    :parameters (?a - machine)
    :precondition (and (running ?a))
    :effect (and (not (running ?a))))
  (:action heater_on
    :parameters ()
    :precondition (and (not (heater_running)))
    :effect (and (heater_running)))
  (:action heater_off
    :parameters ()
    :precondition (and (heater_running))
    :effect (and (not (heater_running))))
  (:action screw_lid_on
    :parameters (?b - jar)
    :precondition (and (not (lidded ?b)))
    :effect (and (lidded ?b)))
  (:action unscrew_lid
    :parameters (?b - jar)
    :precondition (and (lidded ?b))
    :effect (and (not (lidded ?b))))
  (:action fill_pail
    :parameters (?v - pail)
    :precondition (and (not (brimming ?v)) (tongs_empty))
    :effect (and (brimming ?v)))
  (:action empty_pail
    :parameters (?v - pail)
    :precondition (and (brimming ?v) (tongs_empty))
    :effect (and (not (brimming ?v))))
  (:action prop_hatch_open
    :parameters (?r - hatch)
    :precondition (and (not (raised ?r)))
    :effect (and (raised ?r)))
  (:action lower_hatch
    :parameters (?r - hatch)
    :precondition (and (raised ?r))
    :effect (and (not (raised ?r))))
  (:action light_smoker
    :parameters (?s - smoker)
    :precondition (and (not (smouldering ?s)))
    :effect (and (smouldering ?s)))
  (:action douse_smoker
    :parameters (?s - smoker)
    :precondition (and (smouldering ?s))
    :effect (and (not (smouldering ?s))))
  (:action uncap_frame
    :parameters (?f - frame)
    :precondition (and (gripping ?f) (waxed_over ?f))
    :effect (and (not (waxed_over ?f)))))
