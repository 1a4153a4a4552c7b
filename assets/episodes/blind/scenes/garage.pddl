; A garage workshop: the arm fetches tools from the workbench, the pegboard and the toolbox,
; hangs them back up or puts them away, works the radio, the work lamp and the charger, charges
; the drill's battery and unlocks the side door with its key.
(define (domain garage)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item furniture device openable vehicle - object
    tool supply key - item
    hand_tool power_tool - tool
    bench pegboard - furniture
    radio lamp charger - device
    toolbox door - openable)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?f - furniture)
    (in ?i - item ?b - toolbox)
    (open ?o - openable)
    (locked ?o - openable)
    (plugged_in ?d - device)
    (switched_on ?d - device)
    (loud ?r - radio)
    (charged ?t - power_tool))

  ; Take an item off the workbench or the pegboard.
  (:action pick_up
    :parameters (?i - item ?f - furniture)
    :precondition (and (hand_empty) (on ?i ?f))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?f))))

  (:action take_out
    :parameters (?i - item ?b - toolbox)
    :precondition (and (hand_empty) (open ?b) (in ?i ?b))
    :effect (and (holding ?i) (not (hand_empty)) (not (in ?i ?b))))

  (:action put_away
    :parameters (?i - item ?b - toolbox)
    :precondition (and (holding ?i) (open ?b))
    :effect (and (in ?i ?b) (hand_empty) (not (holding ?i))))

  ; Hang the held tool on its hook on the pegboard.
  (:action hang_up
    :parameters (?t - tool ?p - pegboard)
    :precondition (holding ?t)
    :effect (and (on ?t ?p) (hand_empty) (not (holding ?t))))

  (:action put_down
    :parameters (?i - item ?b - bench)
    :precondition (holding ?i)
    :effect (and (on ?i ?b) (hand_empty) (not (holding ?i))))

  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  ; Open the toolbox lid or the side door (neither when it is locked).
  (:action open
    :parameters (?o - openable)
    :precondition (and (hand_empty) (not (open ?o)) (not (locked ?o)))
    :effect (open ?o))

  (:action close
    :parameters (?o - openable)
    :precondition (and (hand_empty) (open ?o))
    :effect (not (open ?o)))

  ; Turn the held key in the lock.
  (:action unlock
    :parameters (?o - openable ?k - key)
    :precondition (and (holding ?k) (locked ?o))
    :effect (not (locked ?o)))

  (:action plug_in
    :parameters (?d - device)
    :precondition (and (hand_empty) (not (plugged_in ?d)))
    :effect (plugged_in ?d))

  (:action switch_on
    :parameters (?d - device)
    :precondition (and (hand_empty) (plugged_in ?d) (not (switched_on ?d)))
    :effect (switched_on ?d))

  (:action switch_off
    :parameters (?d - device)
    :precondition (and (hand_empty) (switched_on ?d))
    :effect (not (switched_on ?d)))

  ; Turn the radio's volume knob.
  (:action turn_down
    :parameters (?r - radio)
    :precondition (and (hand_empty) (switched_on ?r) (loud ?r))
    :effect (not (loud ?r)))

  (:action turn_up
    :parameters (?r - radio)
    :precondition (and (hand_empty) (switched_on ?r) (not (loud ?r)))
    :effect (loud ?r))

  ; Seat the held power tool's battery on a plugged-in charger.
  (:action charge
    :parameters (?t - power_tool ?c - charger)
    :precondition (and (holding ?t) (plugged_in ?c) (not (charged ?t)))
    :effect (charged ?t)))
