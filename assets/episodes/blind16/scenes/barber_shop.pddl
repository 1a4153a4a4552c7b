(define (domain barbershop)
  (:requirements :strips :typing :negative-preconditions)
  (:types shopitem - object handheld fixture - shopitem tool bottle vessel cloth - handheld blade clipper - tool jar - vessel storage gadget chair - fixture)
  (:predicates (clamp_free) (radio_playing) (holding ?i - handheld) (kept_in ?i - handheld ?c - storage)
    (unit_open ?c - storage) (unit_locked ?c - storage) (switched_on ?a - gadget) (cap_on ?b - bottle)
    (topped_up ?v - vessel) (pumped_up ?r - chair) (disinfected ?t - tool) (oiled ?c - clipper))
  (:action grab_item
    :parameters (?i - handheld)
    :precondition (and (clamp_free) (not (holding ?i)))
    :effect (and (holding ?i) (not (clamp_free))))
  (:action hand_over
    :parameters (?i - handheld)
    :precondition (and (holding ?i))
    :effect (and (not (holding ?i)) (clamp_free)))
  (:action set_item_down
    :parameters (?i - handheld)
    :precondition (and (holding ?i))
    :effect (and (not (holding ?i)) (clamp_free)))
  (:action take_out_of
    :parameters (?i - handheld ?c - storage)
    :precondition (and (clamp_free) (kept_in ?i ?c) (unit_open ?c))
    :effect (and (holding ?i) (not (kept_in ?i ?c)) (not (clamp_free))))
  (:action put_away_in
    :parameters (?i - handheld ?c - storage)
    :precondition (and (holding ?i) (unit_open ?c))
    :effect (and (kept_in ?i ?c) (not (holding ?i)) (clamp_free)))
  (:action open_unit
    :parameters (?c - storage)
    :precondition (and (not (unit_open ?c)) (not (unit_locked ?c)))
    :effect (and (unit_open ?c)))
  (:action close_unit
    :parameters (?c - storage)
    :precondition (and (unit_open ?c))
    :effect (and (not (unit_open ?c))))
  (:action unlock_unit
    :parameters (?c - storage)
    :precondition (and (unit_locked ?c))
    :effect (and (not (unit_locked ?c))))
  (:action lock_unit
    :parameters (?c - storage)
    :precondition (and (not (unit_locked ?c)))
    :effect (and (unit_locked ?c)))
  (:action power_up
    :parameters (?a - gadget)
    :precondition (and (not (switched_on ?a)))
    :effect (and (switched_on ?a)))
  (:action power_down
    :parameters (?a - gadget)
    :precondition (and (switched_on ?a))
    :effect (and (not (switched_on ?a))))
  (:action start_radio
    :parameters ()
    :precondition (and (not (radio_playing)))
    :effect (and (radio_playing)))
  (:action stop_radio
    :parameters ()
    :precondition (and (radio_playing))
    :effect (and (not (radio_playing))))
  (:action screw_cap_on
    :parameters (?b - bottle)
    :precondition (and (not (cap_on ?b)))
    :effect (and (cap_on ?b)))
  (:action unscrew_cap
    :parameters (?b - bottle)
    :precondition (and (cap_on ?b))
    :effect (and (not (cap_on ?b))))
  (:action fill_up
    :parameters (?v - vessel)
    :precondition (and (not (topped_up ?v)) (clamp_free))
    :effect (and (topped_up ?v)))
  (:action tip_out
    :parameters (?v - vessel)
    :precondition (and (topped_up ?v) (clamp_free))
    :effect (and (not (topped_up ?v))))
  (:action pump_chair_up
    :parameters (?r - chair)
    :precondition (and (not (pumped_up ?r)))
    :effect (and (pumped_up ?r)))
  (:action let_chair_down
    :parameters (?r - chair)
    :precondition (and (pumped_up ?r))
    :effect (and (not (pumped_up ?r))))
  (:action sterilise_tool
    :parameters (?t - tool ?j - jar)
    :precondition (and (holding ?t) (topped_up ?j) (not (disinfected ?t)))
    :effect (and (disinfected ?t)))
  (:action oil_blades
    :parameters (?c - clipper)
    :precondition (and (holding ?c) (not (oiled ?c)))
    :effect (and (oiled ?c))))
