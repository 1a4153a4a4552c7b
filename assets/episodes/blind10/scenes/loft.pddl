; A loft conversion used for storage: the arm lifts and passes decorations, keepsakes, linen and games, unpacks and packs the taped storage crate, wraps keepsakes, tests strings of lights, and works the extension lead, the dehumidifier and its bucket, the oil radiator, the roof window, the loft ladder and the zip of a suitcase.
(define (domain loft_store)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    storable crate loftladder skylight dehumidifier heater luggage - object
    decoration keepsake linen game - storable
    fairylights - decoration
  )
  (:predicates
    (arm_idle)
    (lead_live)
    (holding ?t - storable)
    (packed_in ?t - storable ?c - crate)
    (boxed ?t - storable)
    (lid_off ?c - crate)
    (taped ?c - crate)
    (wrapped ?k - keepsake)
    (lit_up ?x - fairylights)
    (ladder_down ?l - loftladder)
    (skylight_open ?v - skylight)
    (drying ?d - dehumidifier)
    (bucket_empty ?d - dehumidifier)
    (heating ?h - heater)
    (case_open ?s - luggage)
  )
  (:action lift_item
    :parameters (?t - storable)
    :precondition (and (arm_idle) (not (boxed ?t)))
    :effect (and (holding ?t) (not (arm_idle))))
  (:action hand_over
    :parameters (?t - storable)
    :precondition (holding ?t)
    :effect (and (not (holding ?t)) (arm_idle)))
  (:action unpack_from_crate
    :parameters (?t - storable ?c - crate)
    :precondition (and (arm_idle) (packed_in ?t ?c) (lid_off ?c))
    :effect (and (holding ?t) (not (arm_idle)) (not (packed_in ?t ?c)) (not (boxed ?t))))
  (:action pack_into_crate
    :parameters (?t - storable ?c - crate)
    :precondition (and (holding ?t) (lid_off ?c))
    :effect (and (packed_in ?t ?c) (boxed ?t) (arm_idle) (not (holding ?t))))
  (:action remove_lid
    :parameters (?c - crate)
    :precondition (and (not (lid_off ?c)) (not (taped ?c)))
    :effect (lid_off ?c))
  (:action replace_lid
    :parameters (?c - crate)
    :precondition (lid_off ?c)
    :effect (not (lid_off ?c)))
  (:action cut_tape
    :parameters (?c - crate)
    :precondition (taped ?c)
    :effect (not (taped ?c)))
  (:action tape_up
    :parameters (?c - crate)
    :precondition (not (taped ?c))
    :effect (taped ?c))
  (:action wrap_keepsake
    :parameters (?k - keepsake)
    :precondition (and (holding ?k) (not (wrapped ?k)))
    :effect (wrapped ?k))
  (:action test_lights
    :parameters (?x - fairylights)
    :precondition (and (holding ?x) (lead_live) (not (lit_up ?x)))
    :effect (lit_up ?x))
  (:action unplug_lights
    :parameters (?x - fairylights)
    :precondition (lit_up ?x)
    :effect (not (lit_up ?x)))
  (:action lower_ladder
    :parameters (?l - loftladder)
    :precondition (not (ladder_down ?l))
    :effect (ladder_down ?l))
  (:action stow_ladder
    :parameters (?l - loftladder)
    :precondition (ladder_down ?l)
    :effect (not (ladder_down ?l)))
  (:action open_skylight
    :parameters (?v - skylight)
    :precondition (not (skylight_open ?v))
    :effect (skylight_open ?v))
  (:action close_skylight
    :parameters (?v - skylight)
    :precondition (skylight_open ?v)
    :effect (not (skylight_open ?v)))
  (:action start_dehumidifier
    :parameters (?d - dehumidifier)
    :precondition (and (lead_live) (bucket_empty ?d) (not (drying ?d)))
    :effect (drying ?d))
  (:action stop_dehumidifier
    :parameters (?d - dehumidifier)
    :precondition (drying ?d)
    :effect (not (drying ?d)))
  (:action empty_bucket
    :parameters (?d - dehumidifier)
    :precondition (not (bucket_empty ?d))
    :effect (bucket_empty ?d))
  (:action heater_on
    :parameters (?h - heater)
    :precondition (and (lead_live) (not (heating ?h)))
    :effect (heating ?h))
  (:action heater_off
    :parameters (?h - heater)
    :precondition (heating ?h)
    :effect (not (heating ?h)))
  (:action plug_lead_in
    :parameters ()
    :precondition (not (lead_live))
    :effect (lead_live))
  (:action unplug_lead
    :parameters ()
    :precondition (lead_live)
    :effect (not (lead_live)))
  (:action unzip_case
    :parameters (?s - luggage)
    :precondition (not (case_open ?s))
    :effect (case_open ?s))
  (:action zip_case
    :parameters (?s - luggage)
    :precondition (case_open ?s)
    :effect (not (case_open ?s))))
