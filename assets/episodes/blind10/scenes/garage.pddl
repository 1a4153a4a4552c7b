; A garage with the family car: the gripper passes tools, fluids and car accessories, loads and unloads the car's boot, locks and unlocks the car, opens its bonnet and its charging flap, plugs in and charges it from the wall charger, tops up its tyres from the inflator and its screenwash, and works the garage's circuit breaker, the electric garage door and the strip light.
(define (domain garage_bay)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    gear car wallbox garagedoor striplight - object
    tool fluid accessory inflator - gear
  )
  (:predicates
    (gripper_open)
    (sockets_live)
    (gripped ?g - gear)
    (in_boot ?g - gear ?c - car)
    (stowed_away ?g - gear)
    (boot_open ?c - car)
    (car_locked ?c - car)
    (bonnet_up ?c - car)
    (flap_open ?c - car)
    (lead_plugged ?c - car)
    (car_charging ?c - car)
    (tyres_ok ?c - car)
    (washer_full ?c - car)
    (door_open ?d - garagedoor)
    (light_on ?l - striplight)
  )
  (:action pick_up
    :parameters (?g - gear)
    :precondition (and (gripper_open) (not (stowed_away ?g)))
    :effect (and (gripped ?g) (not (gripper_open))))
  (:action pass_over
    :parameters (?g - gear)
    :precondition (gripped ?g)
    :effect (and (not (gripped ?g)) (gripper_open)))
  (:action take_from_boot
    :parameters (?g - gear ?c - car)
    :precondition (and (gripper_open) (in_boot ?g ?c) (boot_open ?c))
    :effect (and (gripped ?g) (not (gripper_open)) (not (in_boot ?g ?c)) (not (stowed_away ?g))))
  (:action load_boot
    :parameters (?g - gear ?c - car)
    :precondition (and (gripped ?g) (boot_open ?c))
    :effect (and (in_boot ?g ?c) (stowed_away ?g) (gripper_open) (not (gripped ?g))))
  (:action open_boot
    :parameters (?c - car)
    :precondition (and (not (boot_open ?c)) (not (car_locked ?c)))
    :effect (boot_open ?c))
  (:action close_boot
    :parameters (?c - car)
    :precondition (boot_open ?c)
    :effect (not (boot_open ?c)))
  (:action unlock_car
    :parameters (?c - car)
    :precondition (car_locked ?c)
    :effect (not (car_locked ?c)))
  (:action lock_car
    :parameters (?c - car)
    :precondition (not (car_locked ?c))
    :effect (car_locked ?c))
  (:action raise_bonnet
    :parameters (?c - car)
    :precondition (and (not (bonnet_up ?c)) (not (car_locked ?c)))
    :effect (bonnet_up ?c))
  (:action lower_bonnet
    :parameters (?c - car)
    :precondition (bonnet_up ?c)
    :effect (not (bonnet_up ?c)))
  (:action open_flap
    :parameters (?c - car)
    :precondition (not (flap_open ?c))
    :effect (flap_open ?c))
  (:action close_flap
    :parameters (?c - car)
    :precondition (and (flap_open ?c) (not (lead_plugged ?c)))
    :effect (not (flap_open ?c)))
  (:action plug_lead
    :parameters (?c - car)
    :precondition (and (flap_open ?c) (not (lead_plugged ?c)))
    :effect (lead_plugged ?c))
  (:action unplug_lead
    :parameters (?c - car)
    :precondition (and (lead_plugged ?c) (not (car_charging ?c)))
    :effect (not (lead_plugged ?c)))
  (:action charge_car
    :parameters (?c - car ?w - wallbox)
    :precondition (and (lead_plugged ?c) (sockets_live) (not (car_charging ?c)))
    :effect (car_charging ?c))
  (:action stop_charge
    :parameters (?c - car ?w - wallbox)
    :precondition (car_charging ?c)
    :effect (not (car_charging ?c)))
  (:action top_up_tyres
    :parameters (?c - car ?t - inflator)
    :precondition (and (gripped ?t) (sockets_live) (not (tyres_ok ?c)))
    :effect (tyres_ok ?c))
  (:action top_up_screenwash
    :parameters (?c - car ?f - fluid)
    :precondition (and (gripped ?f) (bonnet_up ?c) (not (washer_full ?c)))
    :effect (washer_full ?c))
  (:action reset_breaker
    :parameters ()
    :precondition (not (sockets_live))
    :effect (sockets_live))
  (:action switch_off_breaker
    :parameters ()
    :precondition (sockets_live)
    :effect (not (sockets_live)))
  (:action open_garage_door
    :parameters (?d - garagedoor)
    :precondition (and (sockets_live) (not (door_open ?d)))
    :effect (door_open ?d))
  (:action close_garage_door
    :parameters (?d - garagedoor)
    :precondition (and (sockets_live) (door_open ?d))
    :effect (not (door_open ?d)))
  (:action strip_light_on
    :parameters (?l - striplight)
    :precondition (and (sockets_live) (not (light_on ?l)))
    :effect (light_on ?l))
  (:action strip_light_off
    :parameters (?l - striplight)
    :precondition (light_on ?l)
    :effect (not (light_on ?l))))
