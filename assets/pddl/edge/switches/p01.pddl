;; Power is off; the main switch and s2 are on. Objects range over s1, s2 and the constant main.
(define (problem switches-1)
  (:domain SWITCHES)
  (:objects S1 s2)
  (:init (switch s1)(switch S2)(switch main)(on Main)(on s2)(= (total-cost) 0))
  (:goal (and (on s1)(not (on s2))))
  (:metric minimize (total-cost)))
