(define (domain glasshouse)
  (:requirements :strips :typing :negative-preconditions)
  (:types item fixture - object
          growable kit - item
          plant - growable
          seedling - plant
          tool supply can tray - kit
          twine seedpacket - supply
          frame vent heater shade propagator - fixture)
  (:predicates (arm_free) (water_on) (power_on)
               (holding ?i - item)
               (in_frame ?i - item ?f - frame)
               (frame_open ?f - frame) (frame_latched ?f - frame)
               (can_full ?c - can) (watered ?p - plant) (tied_in ?p - plant)
               (sown ?t - tray) (vent_open ?v - vent) (heater_running ?h - heater)
               (shade_drawn ?s - shade) (lid_on ?p - propagator) (prop_warm ?p - propagator))
  (:action pick_up_item
    :parameters (?i - item)
    :precondition (arm_free)
    :effect (and (holding ?i) (not (arm_free))))
  (:action hand_item
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (not (holding ?i)) (arm_free)))
  (:action take_from_frame
    :parameters (?i - item ?f - frame)
    :precondition (and (arm_free) (frame_open ?f) (in_frame ?i ?f))
    :effect (and (holding ?i) (not (arm_free)) (not (in_frame ?i ?f))))
  (:action put_in_frame
    :parameters (?i - item ?f - frame)
    :precondition (and (holding ?i) (frame_open ?f))
    :effect (and (in_frame ?i ?f) (arm_free) (not (holding ?i))))
  (:action open_frame
    :parameters (?f - frame)
    :precondition (and (not (frame_open ?f)) (not (frame_latched ?f)))
    :effect (frame_open ?f))
  (:action close_frame
    :parameters (?f - frame)
    :precondition (frame_open ?f)
    :effect (not (frame_open ?f)))
  (:action unlatch_frame
    :parameters (?f - frame)
    :precondition (frame_latched ?f)
    :effect (not (frame_latched ?f)))
  (:action latch_frame
    :parameters (?f - frame)
    :precondition (not (frame_latched ?f))
    :effect (frame_latched ?f))
  (:action turn_tap_on
    :parameters ()
    :precondition (not (water_on))
    :effect (water_on))
  (:action turn_tap_off
    :parameters ()
    :precondition (water_on)
    :effect (not (water_on)))
  (:action switch_supply_on
    :parameters ()
    :precondition (not (power_on))
    :effect (power_on))
  (:action switch_supply_off
    :parameters ()
    :precondition (power_on)
    :effect (not (power_on)))
  (:action fill_can
    :parameters (?c - can)
    :precondition (and (holding ?c) (water_on) (not (can_full ?c)))
    :effect (can_full ?c))
  (:action water_plant
    :parameters (?c - can ?p - plant)
    :precondition (and (holding ?c) (can_full ?c) (not (watered ?p)))
    :effect (watered ?p))
  (:action tie_in_plant
    :parameters (?t - twine ?p - plant)
    :precondition (and (holding ?t) (not (tied_in ?p)))
    :effect (tied_in ?p))
  (:action sow_tray
    :parameters (?k - seedpacket ?t - tray)
    :precondition (and (holding ?k) (not (sown ?t)))
    :effect (sown ?t))
  (:action open_vent
    :parameters (?v - vent)
    :precondition (not (vent_open ?v))
    :effect (vent_open ?v))
  (:action close_vent
    :parameters (?v - vent)
    :precondition (vent_open ?v)
    :effect (not (vent_open ?v)))
  (:action heater_on
    :parameters (?h - heater)
    :precondition (and (power_on) (not (heater_running ?h)))
    :effect (heater_running ?h))
  (:action heater_off
    :parameters (?h - heater)
    :precondition (heater_running ?h)
    :effect (not (heater_running ?h)))
  (:action draw_shade
    :parameters (?s - shade)
    :precondition (not (shade_drawn ?s))
    :effect (shade_drawn ?s))
  (:action pull_back_shade
    :parameters (?s - shade)
    :precondition (shade_drawn ?s)
    :effect (not (shade_drawn ?s)))
  (:action fit_lid
    :parameters (?p - propagator)
    :precondition (not (lid_on ?p))
    :effect (lid_on ?p))
  (:action lift_lid
    :parameters (?p - propagator)
    :precondition (lid_on ?p)
    :effect (not (lid_on ?p)))
  (:action warm_propagator
    :parameters (?p - propagator)
    :precondition (and (power_on) (lid_on ?p) (not (prop_warm ?p)))
    :effect (prop_warm ?p)))
