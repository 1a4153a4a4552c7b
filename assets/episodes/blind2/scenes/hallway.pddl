; A hallway with a front door: keys, coats, the post, the door and the lights.
(define (domain hallway)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item fixture - object
    key coat umbrella post shoes - item
    door lamp hook surface - fixture)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?s - surface)
    (hung ?i - item ?h - hook)
    (locked ?d - door)
    (open ?d - door)
    (fits ?k - key ?d - door)
    (switched_on ?l - lamp)
    (within_reach ?x - object))

  (:action pick_up
    :parameters (?i - item ?s - surface)
    :precondition (and (hand_empty) (on ?i ?s) (within_reach ?i))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?s))))

  (:action put_down
    :parameters (?i - item ?s - surface)
    :precondition (and (holding ?i) (within_reach ?s))
    :effect (and (on ?i ?s) (hand_empty) (not (holding ?i))))

  (:action take_down
    :parameters (?i - item ?h - hook)
    :precondition (and (hand_empty) (hung ?i ?h) (within_reach ?i))
    :effect (and (holding ?i) (not (hand_empty)) (not (hung ?i ?h))))

  (:action hang_up
    :parameters (?i - item ?h - hook)
    :precondition (and (holding ?i) (within_reach ?h))
    :effect (and (hung ?i ?h) (hand_empty) (not (holding ?i))))

  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  (:action unlock
    :parameters (?d - door ?k - key)
    :precondition (and (holding ?k) (fits ?k ?d) (locked ?d) (within_reach ?d))
    :effect (not (locked ?d)))

  (:action lock
    :parameters (?d - door ?k - key)
    :precondition (and (holding ?k) (fits ?k ?d) (not (locked ?d)) (not (open ?d)) (within_reach ?d))
    :effect (locked ?d))

  (:action open
    :parameters (?d - door)
    :precondition (and (hand_empty) (not (locked ?d)) (not (open ?d)) (within_reach ?d))
    :effect (open ?d))

  (:action close
    :parameters (?d - door)
    :precondition (and (hand_empty) (open ?d) (within_reach ?d))
    :effect (not (open ?d)))

  (:action switch_on
    :parameters (?l - lamp)
    :precondition (and (hand_empty) (not (switched_on ?l)) (within_reach ?l))
    :effect (switched_on ?l))

  (:action switch_off
    :parameters (?l - lamp)
    :precondition (and (hand_empty) (switched_on ?l) (within_reach ?l))
    :effect (not (switched_on ?l))))
