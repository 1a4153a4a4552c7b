; An office: the arm fetches small things from the desk and the drawer unit, works the lamp,
; the laptop and the printer, and staples paper. It has no skill for writing or typing.
(define (domain office)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item furniture device - object
    paper stapler pen usb_stick cup notebook scissors - item
    desk storage shelf - furniture
    laptop lamp printer - device)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?f - furniture)
    (in ?i - item ?s - storage)
    (open ?s - storage)
    (closed ?s - storage)
    (plugged_in ?d - device)
    (switched_on ?d - device)
    (loaded ?p - printer)
    (filled ?c - cup)
    (reachable ?x - object))

  (:action grasp
    :parameters (?i - item)
    :precondition (and (hand_empty) (reachable ?i) (not (holding ?i)))
    :effect (and (holding ?i) (not (hand_empty))))

  (:action put_on
    :parameters (?i - item ?f - furniture)
    :precondition (and (holding ?i) (reachable ?f))
    :effect (and (on ?i ?f) (hand_empty) (not (holding ?i))))

  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  ; Pull a drawer of the storage unit open, and push it shut.
  (:action open
    :parameters (?s - storage)
    :precondition (and (hand_empty) (closed ?s) (reachable ?s))
    :effect (and (open ?s) (not (closed ?s))))

  (:action close
    :parameters (?s - storage)
    :precondition (and (hand_empty) (open ?s) (reachable ?s))
    :effect (and (closed ?s) (not (open ?s))))

  (:action take_out
    :parameters (?i - item ?s - storage)
    :precondition (and (hand_empty) (open ?s) (in ?i ?s))
    :effect (and (holding ?i) (not (hand_empty)) (not (in ?i ?s))))

  (:action switch_on
    :parameters (?d - device)
    :precondition (and (hand_empty) (plugged_in ?d) (not (switched_on ?d)) (reachable ?d))
    :effect (switched_on ?d))

  (:action switch_off
    :parameters (?d - device)
    :precondition (and (hand_empty) (switched_on ?d) (reachable ?d))
    :effect (not (switched_on ?d)))

  ; Feed the grasped stack of paper into the printer's tray.
  (:action load_paper
    :parameters (?p - paper ?r - printer)
    :precondition (and (holding ?p) (not (loaded ?r)) (reachable ?r))
    :effect (and (loaded ?r) (hand_empty) (not (holding ?p))))

  ; Staple a stack of paper lying on the desk with the grasped stapler.
  (:action staple
    :parameters (?t - stapler ?p - paper ?d - desk)
    :precondition (and (holding ?t) (on ?p ?d))
    :effect (and))

  ; Plug the USB stick in the grasped hand into a laptop that is on.
  (:action plug_into
    :parameters (?u - usb_stick ?l - laptop)
    :precondition (and (holding ?u) (switched_on ?l))
    :effect (and (hand_empty) (not (holding ?u)))))
