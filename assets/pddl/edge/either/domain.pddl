;; Edge cases: a type hierarchy three levels deep declared out of order, `(either ...)` in
;; predicates and parameters, typed constants (declared after the predicates), equality against
;; a constant, and a universal precondition that fails for one cage.
(define (domain zoo)
  (:requirements :typing :negative-preconditions :equality :universal-preconditions)
  (:types dog cat - mammal
          parrot - bird
          mammal bird - animal
          cage food)
  (:predicates (in ?a - animal ?c - cage)
               (likes ?a - (either mammal bird) ?f - food)
               (fed ?a - animal)
               (tame ?x - (either dog parrot))
               (empty ?c - cage))
  (:constants kibble - food Rex - dog)

  (:action feed
    :parameters (?a - (either dog parrot) ?f - food)
    :precondition (and (likes ?a ?f) (not (fed ?a)))
    :effect (fed ?a))

  (:action pet-rex
    :parameters (?c - cage)
    :precondition (and (in Rex ?c) (tame Rex))
    :effect (and))

  (:action groom
    :parameters (?x ?y - mammal)
    :precondition (and (not (= ?x ?y)) (not (= ?y rex)))
    :effect (fed ?y))

  (:action clean
    :parameters (?c - cage)
    :precondition (forall (?a - animal) (not (in ?a ?c)))
    :effect (empty ?c)))
