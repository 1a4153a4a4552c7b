;; Edge cases: no :typing (everything is an object), upper-case keywords and names, expressions
;; touching without white space, zero-arity predicates, an untyped constant, equality, negative
;; preconditions, action costs, an empty precondition `()` and a missing :precondition.
(DEFINE (DOMAIN Switches)
  (:REQUIREMENTS :STRIPS :negative-preconditions :equality :action-costs)
  (:CONSTANTS Main)
  (:PREDICATES (power-on)(switch ?s)(on ?s)(wired ?s ?t))
  (:FUNCTIONS (total-cost) - number)
  (:ACTION Power-Up
    :PARAMETERS ()
    :PRECONDITION (NOT (power-on))
    :EFFECT (AND (power-on)(increase (total-cost) 5)))
  (:action Flip-On
    :parameters (?S)
    :precondition (and (power-on)(switch ?S)(not(on ?s)))
    :effect (and (on ?s)(increase (total-cost) 1)))
  (:action Flip-Off
    :parameters (?s)
    :precondition (and(switch ?s)(on ?s))
    :effect (and (not (on ?s))(increase(total-cost)1)))
  (:action Bridge
    :parameters (?s ?t)
    :precondition (and (on ?s)(not (= ?s ?t))(not (wired ?s ?t)))
    :effect (wired ?s ?t))
  (:action Reset
    :parameters ()
    :precondition ()
    :effect (and (not (on MAIN))))
  (:action Touch
    :parameters (?s)
    :effect (on ?s)))
