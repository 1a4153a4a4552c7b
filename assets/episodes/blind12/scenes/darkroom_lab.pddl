(define (domain darkroom_lab)
  (:requirements :strips :typing :negative-preconditions)
  (:types handheld - object fitting - object photo_kit - handheld stationery - handheld vessel - photo_kit tool - photo_kit tray - vessel tank - vessel bottle - vessel tongs - tool timer - tool enlarger - fitting safelight - fitting drawer_unit - fitting blind - fitting fan - fitting)
  (:predicates (hands_free) (water_running) (gripping ?h - handheld) (stored_in ?h - handheld ?d - drawer_unit) (drawer_open ?d - drawer_unit) (capped ?b - bottle) (tray_filled ?t - tray) (safelight_lit ?s - safelight) (lamp_lit ?e - enlarger) (focused ?e - enlarger) (blind_down ?b - blind) (fan_running ?f - fan) (ticking ?c - timer))
  (:action pick_up_handheld
    :parameters (?h - handheld)
    :precondition (hands_free)
    :effect (and (gripping ?h) (not (hands_free))))
  (:action hand_across
    :parameters (?h - handheld)
    :precondition (gripping ?h)
    :effect (and (not (gripping ?h)) (hands_free)))
  (:action take_from_drawer
    :parameters (?h - handheld ?d - drawer_unit)
    :precondition (and (hands_free) (drawer_open ?d) (stored_in ?h ?d))
    :effect (and (gripping ?h) (not (stored_in ?h ?d)) (not (hands_free))))
  (:action put_in_drawer
    :parameters (?h - handheld ?d - drawer_unit)
    :precondition (and (gripping ?h) (drawer_open ?d))
    :effect (and (stored_in ?h ?d) (not (gripping ?h)) (hands_free)))
  (:action pull_drawer_out
    :parameters (?d - drawer_unit)
    :precondition (not (drawer_open ?d))
    :effect (drawer_open ?d))
  (:action push_drawer_in
    :parameters (?d - drawer_unit)
    :precondition (drawer_open ?d)
    :effect (not (drawer_open ?d)))
  (:action uncap_bottle
    :parameters (?b - bottle)
    :precondition (and (gripping ?b) (capped ?b))
    :effect (not (capped ?b)))
  (:action cap_bottle
    :parameters (?b - bottle)
    :precondition (and (gripping ?b) (not (capped ?b)))
    :effect (capped ?b))
  (:action pour_chemical
    :parameters (?b - bottle ?t - tray)
    :precondition (and (gripping ?b) (not (capped ?b)) (not (tray_filled ?t)))
    :effect (tray_filled ?t))
  (:action rinse_tray
    :parameters (?t - tray)
    :precondition (and (water_running) (tray_filled ?t))
    :effect (not (tray_filled ?t)))
  (:action tap_on
    :parameters ()
    :precondition (not (water_running))
    :effect (water_running))
  (:action tap_off
    :parameters ()
    :precondition (water_running)
    :effect (not (water_running)))
  (:action safelight_on
    :parameters (?s - safelight)
    :precondition (not (safelight_lit ?s))
    :effect (safelight_lit ?s))
  (:action safelight_off
    :parameters (?s - safelight)
    :precondition (safelight_lit ?s)
    :effect (not (safelight_lit ?s)))
  (:action switch_enlarger_on
    :parameters (?e - enlarger)
    :precondition (not (lamp_lit ?e))
    :effect (lamp_lit ?e))
  (:action switch_enlarger_off
    :parameters (?e - enlarger)
    :precondition (lamp_lit ?e)
    :effect (not (lamp_lit ?e)))
  (:action focus_enlarger
    :parameters (?e - enlarger)
    :precondition (and (lamp_lit ?e) (not (focused ?e)))
    :effect (focused ?e))
  (:action lower_blind
    :parameters (?b - blind)
    :precondition (not (blind_down ?b))
    :effect (blind_down ?b))
  (:action raise_blind
    :parameters (?b - blind)
    :precondition (blind_down ?b)
    :effect (not (blind_down ?b)))
  (:action fan_on
    :parameters (?f - fan)
    :precondition (not (fan_running ?f))
    :effect (fan_running ?f))
  (:action fan_off
    :parameters (?f - fan)
    :precondition (fan_running ?f)
    :effect (not (fan_running ?f)))
  (:action start_timer
    :parameters (?c - timer)
    :precondition (not (ticking ?c))
    :effect (ticking ?c))
  (:action stop_timer
    :parameters (?c - timer)
    :precondition (ticking ?c)
    :effect (not (ticking ?c)))
)
