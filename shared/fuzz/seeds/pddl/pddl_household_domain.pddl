;; An ALFRED-style household domain: a one-handed agent walks between locations and picks,
;; places, opens, closes, toggles, slices, cleans, heats and cools things. Names are camelCase
;; as in ALFRED's generated PDDL; the parser compares them case-insensitively.
(define (domain household)
  (:requirements :strips :typing :negative-preconditions :equality :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions :conditional-effects)
  (:types agent location thing - object
          receptacle item - thing
          appliance - receptacle)
  ;; The appliances every kitchen has.
  (:constants Fridge Microwave Sink - appliance)
  (:predicates
    (atLocation ?a - agent ?l - location)
    (objectAtLocation ?o - thing ?l - location)
    (inReceptacle ?o - item ?r - receptacle)
    (holds ?a - agent ?o - item)
    (handEmpty ?a - agent)
    (openable ?r - receptacle)
    (opened ?r - receptacle)
    (toggleable ?o - (either item appliance))
    (isToggled ?o - (either item appliance))
    (sliceable ?o - item)
    (sliced ?o - item)
    (isKnife ?o - item)
    (cleanable ?o - item)
    (isClean ?o - item)
    (heatable ?o - item)
    (isHot ?o - item)
    (coolable ?o - item)
    (isCool ?o - item))

  (:action GotoLocation
    :parameters (?a - agent ?from - location ?to - location)
    :precondition (and (atLocation ?a ?from) (not (= ?from ?to)))
    :effect (and (atLocation ?a ?to) (not (atLocation ?a ?from))))

  (:action PickupObject
    :parameters (?a - agent ?l - location ?o - item ?r - receptacle)
    :precondition (and (atLocation ?a ?l)
                       (objectAtLocation ?r ?l)
                       (inReceptacle ?o ?r)
                       (handEmpty ?a)
                       (or (not (openable ?r)) (opened ?r)))
    :effect (and (holds ?a ?o)
                 (not (handEmpty ?a))
                 (not (inReceptacle ?o ?r))
                 (not (objectAtLocation ?o ?l))))

  (:action PutObject
    :parameters (?a - agent ?l - location ?o - item ?r - receptacle)
    :precondition (and (atLocation ?a ?l)
                       (objectAtLocation ?r ?l)
                       (holds ?a ?o)
                       (imply (openable ?r) (opened ?r)))
    :effect (and (inReceptacle ?o ?r)
                 (objectAtLocation ?o ?l)
                 (handEmpty ?a)
                 (not (holds ?a ?o))))

  (:action OpenObject
    :parameters (?a - agent ?l - location ?r - receptacle)
    :precondition (and (atLocation ?a ?l) (objectAtLocation ?r ?l)
                       (openable ?r) (not (opened ?r)))
    :effect (opened ?r))

  (:action CloseObject
    :parameters (?a - agent ?l - location ?r - receptacle)
    :precondition (and (atLocation ?a ?l) (objectAtLocation ?r ?l)
                       (openable ?r) (opened ?r))
    :effect (not (opened ?r)))

  ;; Toggling flips the switch; switching a microwave on heats what is inside it.
  (:action ToggleObject
    :parameters (?a - agent ?l - location ?o - (either item appliance))
    :precondition (and (atLocation ?a ?l) (objectAtLocation ?o ?l) (toggleable ?o))
    :effect (and (when (isToggled ?o) (not (isToggled ?o)))
                 (when (not (isToggled ?o)) (isToggled ?o))
                 (forall (?x - item)
                   (when (and (inReceptacle ?x ?o) (not (isToggled ?o)) (= ?o Microwave))
                         (isHot ?x)))))

  ;; Slicing needs a knife in the hand.
  (:action SliceObject
    :parameters (?a - agent ?l - location ?o - item)
    :precondition (and (atLocation ?a ?l) (objectAtLocation ?o ?l)
                       (sliceable ?o) (not (sliced ?o))
                       (exists (?k - item) (and (holds ?a ?k) (isKnife ?k))))
    :effect (sliced ?o))

  ;; Washing happens at the sink, which must be empty.
  (:action CleanObject
    :parameters (?a - agent ?l - location ?o - item)
    :precondition (and (atLocation ?a ?l) (objectAtLocation Sink ?l)
                       (holds ?a ?o) (cleanable ?o)
                       (forall (?x - item) (not (inReceptacle ?x Sink))))
    :effect (isClean ?o))

  (:action HeatObject
    :parameters (?a - agent ?l - location ?o - item)
    :precondition (and (atLocation ?a ?l) (objectAtLocation Microwave ?l)
                       (holds ?a ?o) (heatable ?o))
    :effect (and (isHot ?o) (not (isCool ?o))))

  (:action CoolObject
    :parameters (?a - agent ?l - location ?o - item)
    :precondition (and (atLocation ?a ?l) (objectAtLocation Fridge ?l)
                       (holds ?a ?o) (coolable ?o))
    :effect (and (isCool ?o) (not (isHot ?o))))
)
