;; Two cities; city c1 has an airport and a post office, city c2 only an airport.
(define (problem logistics-2-1)
  (:domain logistics)
  (:objects apt1 apt2 - airport
            pos1 - location
            c1 c2 - city
            t1 - truck
            a1 - airplane
            p1 p2 - package)
  (:init (in-city apt1 c1) (in-city pos1 c1) (in-city apt2 c2)
         (at t1 pos1) (at a1 apt1)
         (at p1 pos1) (at p2 apt1))
  (:goal (and (at p1 apt2) (at p2 pos1))))
