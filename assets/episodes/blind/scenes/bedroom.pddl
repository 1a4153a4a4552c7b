; A bedroom: the arm fetches things from the bedside table, the bed, the wardrobe and the chest
; of drawers, takes the dressing gown down from the door hook and hangs it back, works the
; curtains, the lights, the heater and the fan, and puts the phone on its charger.
(define (domain bedroom)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item furniture appliance curtain hook - object
    clothing phone eyewear book vessel medicine gadget toiletry - item
    storage surface - furniture
    wardrobe dresser - storage
    nightstand bed charging_pad - surface
    lamp heater fan - appliance)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?s - surface)
    (in ?i - item ?s - storage)
    (hanging ?c - clothing ?h - hook)
    (open ?s - storage)
    (closed ?c - curtain)
    (plugged_in ?a - appliance)
    (powered ?a - appliance)
    (dimmed ?l - lamp)
    (charging ?p - phone))

  (:action pick_up
    :parameters (?i - item ?s - surface)
    :precondition (and (hand_empty) (on ?i ?s))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?s))))

  (:action take_out
    :parameters (?i - item ?s - storage)
    :precondition (and (hand_empty) (open ?s) (in ?i ?s))
    :effect (and (holding ?i) (not (hand_empty)) (not (in ?i ?s))))

  ; Lift a garment off a hook.
  (:action take_down
    :parameters (?c - clothing ?h - hook)
    :precondition (and (hand_empty) (hanging ?c ?h))
    :effect (and (holding ?c) (not (hand_empty)) (not (hanging ?c ?h))))

  (:action put_away
    :parameters (?i - item ?s - storage)
    :precondition (and (holding ?i) (open ?s))
    :effect (and (in ?i ?s) (hand_empty) (not (holding ?i))))

  (:action put_down
    :parameters (?i - item ?s - surface)
    :precondition (holding ?i)
    :effect (and (on ?i ?s) (hand_empty) (not (holding ?i))))

  (:action hang_up
    :parameters (?c - clothing ?h - hook)
    :precondition (holding ?c)
    :effect (and (hanging ?c ?h) (hand_empty) (not (holding ?c))))

  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  (:action open
    :parameters (?s - storage)
    :precondition (and (hand_empty) (not (open ?s)))
    :effect (open ?s))

  (:action close
    :parameters (?s - storage)
    :precondition (and (hand_empty) (open ?s))
    :effect (not (open ?s)))

  ; Pull the curtains apart, or together.
  (:action pull_open
    :parameters (?c - curtain)
    :precondition (and (hand_empty) (closed ?c))
    :effect (not (closed ?c)))

  (:action pull_shut
    :parameters (?c - curtain)
    :precondition (and (hand_empty) (not (closed ?c)))
    :effect (closed ?c))

  (:action switch_on
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (plugged_in ?a) (not (powered ?a)))
    :effect (powered ?a))

  (:action switch_off
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (powered ?a))
    :effect (not (powered ?a)))

  (:action plug_in
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (not (plugged_in ?a)))
    :effect (plugged_in ?a))

  ; Turn a lit lamp down to its low setting.
  (:action dim
    :parameters (?l - lamp)
    :precondition (and (hand_empty) (powered ?l) (not (dimmed ?l)))
    :effect (dimmed ?l))

  ; Lay the held phone on the charging pad.
  (:action put_on_charge
    :parameters (?p - phone ?c - charging_pad)
    :precondition (holding ?p)
    :effect (and (on ?p ?c) (charging ?p) (hand_empty) (not (holding ?p)))))
