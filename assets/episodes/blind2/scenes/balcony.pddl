; A balcony: watering the plants from the outdoor tap, the deck chair, the parasol, fairy lights, the bird feeder.
(define (domain balcony)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item plant furniture fixture - object
    can seed_bag cushion tool - item
    tap chair parasol lights feeder - fixture)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?f - furniture)
    (filled ?c - can)
    (watered ?p - plant)
    (running ?t - tap)
    (folded ?c - chair)
    (open ?p - parasol)
    (plugged_in ?l - lights)
    (lit ?l - lights)
    (full ?b - feeder)
    (within_reach ?x - object))

  (:action pick_up
    :parameters (?i - item ?f - furniture)
    :precondition (and (hand_empty) (on ?i ?f) (within_reach ?i))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?f))))

  (:action put_down
    :parameters (?i - item ?f - furniture)
    :precondition (and (holding ?i) (within_reach ?f))
    :effect (and (on ?i ?f) (hand_empty) (not (holding ?i))))

  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))

  (:action fill
    :parameters (?c - can ?t - tap)
    :precondition (and (holding ?c) (running ?t) (not (filled ?c)) (within_reach ?t))
    :effect (filled ?c))

  (:action water
    :parameters (?c - can ?p - plant)
    :precondition (and (holding ?c) (filled ?c) (within_reach ?p))
    :effect (and (watered ?p) (not (filled ?c))))

  (:action turn_on
    :parameters (?t - tap)
    :precondition (and (hand_empty) (not (running ?t)) (within_reach ?t))
    :effect (running ?t))

  (:action turn_off
    :parameters (?t - tap)
    :precondition (and (hand_empty) (running ?t) (within_reach ?t))
    :effect (not (running ?t)))

  (:action unfold
    :parameters (?c - chair)
    :precondition (and (hand_empty) (folded ?c) (within_reach ?c))
    :effect (not (folded ?c)))

  (:action fold
    :parameters (?c - chair)
    :precondition (and (hand_empty) (not (folded ?c)) (within_reach ?c))
    :effect (folded ?c))

  (:action put_up
    :parameters (?p - parasol)
    :precondition (and (hand_empty) (not (open ?p)) (within_reach ?p))
    :effect (open ?p))

  (:action take_down
    :parameters (?p - parasol)
    :precondition (and (hand_empty) (open ?p) (within_reach ?p))
    :effect (not (open ?p)))

  (:action switch_on
    :parameters (?l - lights)
    :precondition (and (hand_empty) (plugged_in ?l) (not (lit ?l)) (within_reach ?l))
    :effect (lit ?l))

  (:action switch_off
    :parameters (?l - lights)
    :precondition (and (hand_empty) (lit ?l) (within_reach ?l))
    :effect (not (lit ?l)))

  (:action refill
    :parameters (?s - seed_bag ?b - feeder)
    :precondition (and (holding ?s) (not (full ?b)) (within_reach ?b))
    :effect (full ?b)))
