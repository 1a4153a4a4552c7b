; A dining room: the arm takes and passes tableware, lays places, pours drinks, works the
; sideboard, the candles, the speaker, the blind, the chairs and the dimmer.
(define (domain dining_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    movable fitting - object
    tableware vessel condiment cutlery - movable
    plate glass - tableware
    sideboard table candle speaker blind chair - fitting)
  (:predicates
    (free_hand)
    (lights_dimmed)
    (gripping ?x - movable)
    (shelved ?x - movable)
    (shelved_in ?x - movable ?s - sideboard)
    (laid ?x - movable ?t - table)
    (sideboard_open ?s - sideboard)
    (full ?v - vessel)
    (has_drink ?g - glass)
    (lit ?c - candle)
    (playing ?s - speaker)
    (lowered ?b - blind)
    (tucked_in ?c - chair))

  (:action take
    :parameters (?x - movable)
    :precondition (and (free_hand) (not (shelved ?x)))
    :effect (and (gripping ?x) (not (free_hand))))

  (:action pass_to_person
    :parameters (?x - movable)
    :precondition (gripping ?x)
    :effect (and (free_hand) (not (gripping ?x))))

  (:action lay
    :parameters (?x - movable ?t - table)
    :precondition (gripping ?x)
    :effect (and (laid ?x ?t) (free_hand) (not (gripping ?x))))

  (:action fetch_from
    :parameters (?x - movable ?s - sideboard)
    :precondition (and (free_hand) (sideboard_open ?s) (shelved_in ?x ?s))
    :effect (and (gripping ?x) (not (free_hand)) (not (shelved_in ?x ?s)) (not (shelved ?x))))

  (:action stow
    :parameters (?x - movable ?s - sideboard)
    :precondition (and (gripping ?x) (sideboard_open ?s))
    :effect (and (shelved_in ?x ?s) (shelved ?x) (free_hand) (not (gripping ?x))))

  (:action open_sideboard
    :parameters (?s - sideboard)
    :precondition (and (free_hand) (not (sideboard_open ?s)))
    :effect (sideboard_open ?s))

  (:action shut_sideboard
    :parameters (?s - sideboard)
    :precondition (and (free_hand) (sideboard_open ?s))
    :effect (not (sideboard_open ?s)))

  (:action pour_drink
    :parameters (?v - vessel ?g - glass)
    :precondition (and (gripping ?v) (full ?v) (not (has_drink ?g)))
    :effect (has_drink ?g))

  (:action drain
    :parameters (?v - vessel)
    :precondition (and (gripping ?v) (full ?v))
    :effect (not (full ?v)))

  (:action clear_glass
    :parameters (?g - glass)
    :precondition (and (gripping ?g) (has_drink ?g))
    :effect (not (has_drink ?g)))

  (:action light_candle
    :parameters (?c - candle)
    :precondition (not (lit ?c))
    :effect (lit ?c))

  (:action snuff_candle
    :parameters (?c - candle)
    :precondition (lit ?c)
    :effect (not (lit ?c)))

  (:action play_music
    :parameters (?s - speaker)
    :precondition (not (playing ?s))
    :effect (playing ?s))

  (:action stop_music
    :parameters (?s - speaker)
    :precondition (playing ?s)
    :effect (not (playing ?s)))

  (:action lower_blind
    :parameters (?b - blind)
    :precondition (and (free_hand) (not (lowered ?b)))
    :effect (lowered ?b))

  (:action raise_blind
    :parameters (?b - blind)
    :precondition (and (free_hand) (lowered ?b))
    :effect (not (lowered ?b)))

  (:action pull_out_chair
    :parameters (?c - chair)
    :precondition (and (free_hand) (tucked_in ?c))
    :effect (not (tucked_in ?c)))

  (:action push_in_chair
    :parameters (?c - chair)
    :precondition (and (free_hand) (not (tucked_in ?c)))
    :effect (tucked_in ?c))

  (:action dim_lights
    :parameters ()
    :precondition (not (lights_dimmed))
    :effect (lights_dimmed))

  (:action brighten_lights
    :parameters ()
    :precondition (lights_dimmed)
    :effect (not (lights_dimmed))))
