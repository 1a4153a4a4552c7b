; A children's playroom: the arm on the wheelchair picks toys up, hands them to a child, packs
; them into the toy chest or onto shelves, works the audio player, the toy keyboard and the
; night light, blows up and rolls a ball, and latches the stair gate.
(define (domain playroom)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    plaything fixture - object
    plush vehicle book blocks ball puzzle baby_toy - plaything
    toybox shelving gadget nightlight gate - fixture)
  (:predicates
    (claw_empty)
    (clutching ?t - plaything)
    (sat_on ?t - plaything ?s - shelving)
    (packed_in ?t - plaything ?b - toybox)
    (tucked_away ?t - plaything)
    (lid_down ?b - toybox)
    (high_up ?x - object)
    (batteries_in ?g - gadget)
    (playing ?g - gadget)
    (glowing ?n - nightlight)
    (latched ?g - gate)
    (inflated ?b - ball))

  (:action scoop_up
    :parameters (?t - plaything)
    :precondition (and (claw_empty) (not (high_up ?t)) (not (tucked_away ?t)))
    :effect (and (clutching ?t) (not (claw_empty))))

  (:action hand_to_child
    :parameters (?t - plaything)
    :precondition (clutching ?t)
    :effect (and (claw_empty) (not (clutching ?t))))

  (:action shelve
    :parameters (?t - plaything ?s - shelving)
    :precondition (and (clutching ?t) (not (high_up ?s)))
    :effect (and (sat_on ?t ?s) (claw_empty) (not (clutching ?t))))

  (:action pack_away
    :parameters (?t - plaything ?b - toybox)
    :precondition (and (clutching ?t) (not (lid_down ?b)))
    :effect (and (packed_in ?t ?b) (tucked_away ?t) (claw_empty) (not (clutching ?t))))

  (:action unpack
    :parameters (?t - plaything ?b - toybox)
    :precondition (and (claw_empty) (packed_in ?t ?b) (not (lid_down ?b)))
    :effect (and (clutching ?t) (not (claw_empty)) (not (packed_in ?t ?b)) (not (tucked_away ?t))))

  (:action raise_lid
    :parameters (?b - toybox)
    :precondition (and (claw_empty) (lid_down ?b))
    :effect (not (lid_down ?b)))

  (:action lower_lid
    :parameters (?b - toybox)
    :precondition (and (claw_empty) (not (lid_down ?b)))
    :effect (lid_down ?b))

  (:action press_play
    :parameters (?g - gadget)
    :precondition (and (batteries_in ?g) (not (playing ?g)) (not (high_up ?g)))
    :effect (playing ?g))

  (:action press_stop
    :parameters (?g - gadget)
    :precondition (and (playing ?g) (not (high_up ?g)))
    :effect (not (playing ?g)))

  (:action fit_batteries
    :parameters (?g - gadget)
    :precondition (and (claw_empty) (not (batteries_in ?g)) (not (high_up ?g)))
    :effect (batteries_in ?g))

  (:action glow_on
    :parameters (?n - nightlight)
    :precondition (not (glowing ?n))
    :effect (glowing ?n))

  (:action glow_off
    :parameters (?n - nightlight)
    :precondition (glowing ?n)
    :effect (not (glowing ?n)))

  (:action unlatch
    :parameters (?g - gate)
    :precondition (and (claw_empty) (latched ?g))
    :effect (not (latched ?g)))

  (:action latch
    :parameters (?g - gate)
    :precondition (and (claw_empty) (not (latched ?g)))
    :effect (latched ?g))

  (:action pump_up
    :parameters (?b - ball)
    :precondition (and (clutching ?b) (not (inflated ?b)))
    :effect (inflated ?b))

  (:action roll_over
    :parameters (?b - ball)
    :precondition (and (clutching ?b) (inflated ?b))
    :effect (and (claw_empty) (not (clutching ?b)))))
