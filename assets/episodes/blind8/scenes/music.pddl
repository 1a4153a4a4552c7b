; A music room: the arm passes instruments, songbooks and accessories, works the latched hard case, tunes instruments, puts music on the stand, raises the piano lid, and works the metronome, the amp, the power strip and the stand lamp.
(define (domain music_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable hardcase piano metronome amplifier standlamp - object
    instrument score accessory - portable
  )
  (:predicates
    (hand_free)
    (strip_live)
    (carrying ?p - portable)
    (in_case ?p - portable ?h - hardcase)
    (cased ?p - portable)
    (case_open ?h - hardcase)
    (case_latched ?h - hardcase)
    (tuned ?i - instrument)
    (on_stand ?s - score)
    (lid_raised ?k - piano)
    (ticking ?m - metronome)
    (has_cell ?m - metronome)
    (amp_live ?a - amplifier)
    (lamp_lit ?l - standlamp)
  )
  (:action take_hold
    :parameters (?p - portable)
    :precondition (and (hand_free) (not (cased ?p)))
    :effect (and (carrying ?p) (not (hand_free))))
  (:action give_over
    :parameters (?p - portable)
    :precondition (carrying ?p)
    :effect (and (not (carrying ?p)) (hand_free)))
  (:action unpack
    :parameters (?p - portable ?h - hardcase)
    :precondition (and (hand_free) (in_case ?p ?h) (case_open ?h))
    :effect (and (carrying ?p) (not (hand_free)) (not (in_case ?p ?h)) (not (cased ?p))))
  (:action pack_away
    :parameters (?p - portable ?h - hardcase)
    :precondition (and (carrying ?p) (case_open ?h))
    :effect (and (in_case ?p ?h) (cased ?p) (hand_free) (not (carrying ?p))))
  (:action open_case
    :parameters (?h - hardcase)
    :precondition (and (not (case_open ?h)) (not (case_latched ?h)))
    :effect (case_open ?h))
  (:action shut_case
    :parameters (?h - hardcase)
    :precondition (case_open ?h)
    :effect (not (case_open ?h)))
  (:action unclip_latch
    :parameters (?h - hardcase)
    :precondition (case_latched ?h)
    :effect (not (case_latched ?h)))
  (:action clip_latch
    :parameters (?h - hardcase)
    :precondition (not (case_latched ?h))
    :effect (case_latched ?h))
  (:action tune_up
    :parameters (?i - instrument)
    :precondition (and (carrying ?i) (not (tuned ?i)))
    :effect (tuned ?i))
  (:action put_on_stand
    :parameters (?s - score)
    :precondition (and (carrying ?s) (not (on_stand ?s)))
    :effect (and (on_stand ?s) (not (carrying ?s)) (hand_free)))
  (:action take_off_stand
    :parameters (?s - score)
    :precondition (and (hand_free) (on_stand ?s))
    :effect (and (not (on_stand ?s)) (carrying ?s) (not (hand_free))))
  (:action raise_lid
    :parameters (?k - piano)
    :precondition (not (lid_raised ?k))
    :effect (lid_raised ?k))
  (:action close_lid
    :parameters (?k - piano)
    :precondition (lid_raised ?k)
    :effect (not (lid_raised ?k)))
  (:action start_metronome
    :parameters (?m - metronome)
    :precondition (and (not (ticking ?m)) (has_cell ?m))
    :effect (ticking ?m))
  (:action stop_metronome
    :parameters (?m - metronome)
    :precondition (ticking ?m)
    :effect (not (ticking ?m)))
  (:action fit_cell
    :parameters (?m - metronome)
    :precondition (not (has_cell ?m))
    :effect (has_cell ?m))
  (:action amp_on
    :parameters (?a - amplifier)
    :precondition (and (not (amp_live ?a)) (strip_live))
    :effect (amp_live ?a))
  (:action amp_off
    :parameters (?a - amplifier)
    :precondition (amp_live ?a)
    :effect (not (amp_live ?a)))
  (:action strip_on
    :parameters ()
    :precondition (not (strip_live))
    :effect (strip_live))
  (:action strip_off
    :parameters ()
    :precondition (strip_live)
    :effect (not (strip_live)))
  (:action lamp_on
    :parameters (?l - standlamp)
    :precondition (not (lamp_lit ?l))
    :effect (lamp_lit ?l))
  (:action lamp_off
    :parameters (?l - standlamp)
    :precondition (lamp_lit ?l)
    :effect (not (lamp_lit ?l))))
