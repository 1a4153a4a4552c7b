; A living room: the arm fetches small things, works lights and the curtains, and waters a plant.
(define (domain living_room)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions)
  (:types
    item furniture device openable plant - object
    can remote book glasses - item
    lamp television - device
    curtain window - openable
    sofa shelf low_table - furniture)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?f - furniture)
    (plugged_in ?d - device)
    (switched_on ?d - device)
    (open ?o - openable)
    (filled ?c - can)
    (watered ?p - plant)
    (within_reach ?x - object))

  (:action grasp
    :parameters (?i - item)
    :precondition (and (hand_empty) (within_reach ?i))
    :effect (and (holding ?i) (not (hand_empty))))

  (:action put_on
    :parameters (?i - item ?f - furniture)
    :precondition (and (holding ?i) (within_reach ?f))
    :effect (and (on ?i ?f) (hand_empty) (not (holding ?i))))

  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  (:action switch_on
    :parameters (?d - device)
    :precondition (and (hand_empty) (plugged_in ?d) (not (switched_on ?d)) (within_reach ?d))
    :effect (switched_on ?d))

  (:action switch_off
    :parameters (?d - device)
    :precondition (and (hand_empty) (switched_on ?d) (within_reach ?d))
    :effect (not (switched_on ?d)))

  (:action open
    :parameters (?o - openable)
    :precondition (and (hand_empty) (not (open ?o)) (within_reach ?o))
    :effect (open ?o))

  (:action close
    :parameters (?o - openable)
    :precondition (and (hand_empty) (open ?o) (within_reach ?o))
    :effect (not (open ?o)))

  ; Water a plant from a filled can held in the gripper, or from the person's glass of water.
  (:action water
    :parameters (?c - can ?p - plant)
    :precondition (and (or (holding ?c) (on ?c ?p)) (filled ?c) (within_reach ?p))
    :effect (and (watered ?p) (not (filled ?c)))))
