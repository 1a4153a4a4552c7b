; A conservatory: the arm fetches tools and feed, waters, mists, feeds and prunes plants, and works the vents, the shade, the lights, the heater and the propagator.
(define (domain glasshouse)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable plant lamp vent shade heater propagator cupboard - object
    can mister blade tool feed - portable
  )
  (:predicates
    (claw_free)
    (mains_live)
    (carrying ?p - portable)
    (stored ?p - portable ?c - cupboard)
    (tucked ?p - portable)
    (door_open ?c - cupboard)
    (padlocked ?c - cupboard)
    (brimming ?w - can)
    (mister_empty ?m - mister)
    (uncapped ?f - feed)
    (soaked ?p - plant)
    (misted ?p - plant)
    (fed ?p - plant)
    (pruned ?p - plant)
    (glowing ?l - lamp)
    (ajar ?v - vent)
    (latched ?v - vent)
    (drawn ?s - shade)
    (warming ?h - heater)
    (lidded ?t - propagator)
  )
  (:action lift
    :parameters (?p - portable)
    :precondition (and (claw_free) (not (tucked ?p)))
    :effect (and (carrying ?p) (not (claw_free))))
  (:action hand_over
    :parameters (?p - portable)
    :precondition (carrying ?p)
    :effect (and (not (carrying ?p)) (claw_free)))
  (:action take_out
    :parameters (?p - portable ?c - cupboard)
    :precondition (and (claw_free) (stored ?p ?c) (door_open ?c))
    :effect (and (carrying ?p) (not (claw_free)) (not (stored ?p ?c)) (not (tucked ?p))))
  (:action put_in
    :parameters (?p - portable ?c - cupboard)
    :precondition (and (carrying ?p) (door_open ?c))
    :effect (and (stored ?p ?c) (tucked ?p) (claw_free) (not (carrying ?p))))
  (:action open_cupboard
    :parameters (?c - cupboard)
    :precondition (and (not (door_open ?c)) (not (padlocked ?c)))
    :effect (door_open ?c))
  (:action close_cupboard
    :parameters (?c - cupboard)
    :precondition (door_open ?c)
    :effect (not (door_open ?c)))
  (:action unlock_padlock
    :parameters (?c - cupboard)
    :precondition (padlocked ?c)
    :effect (not (padlocked ?c)))
  (:action lock_padlock
    :parameters (?c - cupboard)
    :precondition (not (padlocked ?c))
    :effect (padlocked ?c))
  (:action fill_can
    :parameters (?w - can)
    :precondition (and (carrying ?w) (not (brimming ?w)))
    :effect (brimming ?w))
  (:action empty_can
    :parameters (?w - can)
    :precondition (and (carrying ?w) (brimming ?w))
    :effect (not (brimming ?w)))
  (:action water_plant
    :parameters (?w - can ?p - plant)
    :precondition (and (carrying ?w) (brimming ?w) (not (soaked ?p)))
    :effect (soaked ?p))
  (:action refill_mister
    :parameters (?m - mister)
    :precondition (mister_empty ?m)
    :effect (not (mister_empty ?m)))
  (:action mist_plant
    :parameters (?m - mister ?p - plant)
    :precondition (and (carrying ?m) (not (mister_empty ?m)))
    :effect (misted ?p))
  (:action open_feed
    :parameters (?f - feed)
    :precondition (not (uncapped ?f))
    :effect (uncapped ?f))
  (:action close_feed
    :parameters (?f - feed)
    :precondition (uncapped ?f)
    :effect (not (uncapped ?f)))
  (:action feed_plant
    :parameters (?f - feed ?p - plant)
    :precondition (and (carrying ?f) (uncapped ?f) (not (fed ?p)))
    :effect (fed ?p))
  (:action prune
    :parameters (?b - blade ?p - plant)
    :precondition (and (carrying ?b) (not (pruned ?p)))
    :effect (pruned ?p))
  (:action lamp_on
    :parameters (?l - lamp)
    :precondition (not (glowing ?l))
    :effect (glowing ?l))
  (:action lamp_off
    :parameters (?l - lamp)
    :precondition (glowing ?l)
    :effect (not (glowing ?l)))
  (:action open_vent
    :parameters (?v - vent)
    :precondition (and (not (ajar ?v)) (not (latched ?v)))
    :effect (ajar ?v))
  (:action close_vent
    :parameters (?v - vent)
    :precondition (ajar ?v)
    :effect (not (ajar ?v)))
  (:action unlatch_vent
    :parameters (?v - vent)
    :precondition (latched ?v)
    :effect (not (latched ?v)))
  (:action latch_vent
    :parameters (?v - vent)
    :precondition (not (latched ?v))
    :effect (latched ?v))
  (:action draw_shade
    :parameters (?s - shade)
    :precondition (not (drawn ?s))
    :effect (drawn ?s))
  (:action raise_shade
    :parameters (?s - shade)
    :precondition (drawn ?s)
    :effect (not (drawn ?s)))
  (:action heater_on
    :parameters (?h - heater)
    :precondition (and (not (warming ?h)) (mains_live))
    :effect (warming ?h))
  (:action heater_off
    :parameters (?h - heater)
    :precondition (warming ?h)
    :effect (not (warming ?h)))
  (:action mains_on
    :parameters ()
    :precondition (not (mains_live))
    :effect (mains_live))
  (:action mains_off
    :parameters ()
    :precondition (mains_live)
    :effect (not (mains_live)))
  (:action lift_lid
    :parameters (?t - propagator)
    :precondition (lidded ?t)
    :effect (not (lidded ?t)))
  (:action replace_lid
    :parameters (?t - propagator)
    :precondition (not (lidded ?t))
    :effect (lidded ?t)))
