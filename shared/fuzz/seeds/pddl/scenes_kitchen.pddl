; The kitchen of the paper: the skills of a wheelchair-mounted arm in shared control.
; Types follow the robot's object database; every object the arm can pick up is `graspable`.
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types
    graspable openable surface - object
    container food utensil - graspable
    mug bottle bowl plate - container
    fruit bread - food
    sponge knife - utensil
    appliance cabinet drawer - openable
    table counter - surface)
  (:predicates
    (hand_empty)
    (grasped ?o - graspable)
    (on ?o - graspable ?s - surface)
    (in ?o - graspable ?c - openable)
    (open ?x - openable)
    (closed ?x - openable)
    (filled ?c - container)
    (clean ?c - container)
    (switched_on ?a - appliance))

  ; Pick an object up with the gripper.
  (:action grasp
    :parameters (?o - graspable)
    :precondition (and (hand_empty) (not (grasped ?o)))
    :effect (and (grasped ?o) (not (hand_empty))))

  ; Put the grasped object down on a surface.
  (:action place
    :parameters (?o - graspable ?s - surface)
    :precondition (grasped ?o)
    :effect (and (on ?o ?s) (hand_empty) (not (grasped ?o))))

  ; Pick an object and put it inside an open appliance, cabinet or drawer (one skill).
  (:action place_in
    :parameters (?o - graspable ?c - openable)
    :precondition (and (hand_empty) (open ?c) (not (in ?o ?c)))
    :effect (and (in ?o ?c)))

  ; Take an object back out of an open appliance, cabinet or drawer.
  (:action take_out
    :parameters (?o - graspable ?c - openable)
    :precondition (and (hand_empty) (open ?c) (in ?o ?c))
    :effect (and (grasped ?o) (not (hand_empty)) (not (in ?o ?c))))

  ; Pour from a grasped, filled bottle into a mug.
  (:action pour_from
    :parameters (?src - bottle ?dst - mug)
    :precondition (and (grasped ?src) (filled ?src) (not (filled ?dst)))
    :effect (and (filled ?dst)))

  (:action open
    :parameters (?x - openable)
    :precondition (and (hand_empty) (closed ?x))
    :effect (and (open ?x) (not (closed ?x))))

  (:action close
    :parameters (?x - openable)
    :precondition (and (hand_empty) (open ?x))
    :effect (and (closed ?x) (not (open ?x))))

  ; Start a closed appliance (the microwave).
  (:action switch_on
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (closed ?a) (not (switched_on ?a)))
    :effect (and (switched_on ?a)))

  (:action switch_off
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (switched_on ?a))
    :effect (and (not (switched_on ?a))))

  ; Hand the grasped object over to the person.
  (:action hand_over
    :parameters (?o - graspable)
    :precondition (grasped ?o)
    :effect (and (hand_empty) (not (grasped ?o))))

  ; Wipe a surface with the grasped sponge.
  (:action wipe
    :parameters (?t - sponge ?s - surface)
    :precondition (grasped ?t)
    :effect (and))

  ; Cut bread with the grasped knife (the robot has no skill for cutting fruit).
  (:action slice
    :parameters (?k - knife ?b - bread)
    :precondition (and (grasped ?k) (not (grasped ?b)))
    :effect (and)))
