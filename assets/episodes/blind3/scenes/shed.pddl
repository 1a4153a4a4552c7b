; A garden potting shed: the arm on the wheelchair fetches and stows tools, charges cordless
; tools, runs the water butt's tap and the watering can, and works the lights, the heater and
; the door and window.
(define (domain potting_shed)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable fixture - object
    hand_tool power_tool can kit - portable
    surface container opening water_source seedling appliance lamp - fixture)
  (:predicates
    (gripper_free)
    (gripping ?p - portable)
    (sits_on ?p - portable ?s - surface)
    (inside ?p - portable ?c - container)
    (stashed ?p - portable)
    (lid_closed ?c - container)
    (too_high ?x - object)
    (docked ?t - power_tool)
    (has_water ?c - can)
    (tap_running ?w - water_source)
    (watered ?s - seedling)
    (mains_connected ?a - appliance)
    (running ?a - appliance)
    (shining ?l - lamp)
    (propped_open ?o - opening)
    (bolted ?o - opening))

  (:action grab
    :parameters (?p - portable)
    :precondition (and (gripper_free) (not (too_high ?p)) (not (stashed ?p)))
    :effect (and (gripping ?p) (not (gripper_free))))

  (:action set_down
    :parameters (?p - portable ?s - surface)
    :precondition (and (gripping ?p) (not (too_high ?s)))
    :effect (and (sits_on ?p ?s) (gripper_free) (not (gripping ?p))))

  (:action pass_over
    :parameters (?p - portable)
    :precondition (gripping ?p)
    :effect (and (gripper_free) (not (gripping ?p))))

  (:action drop_in
    :parameters (?p - portable ?c - container)
    :precondition (and (gripping ?p) (not (lid_closed ?c)))
    :effect (and (inside ?p ?c) (stashed ?p) (gripper_free) (not (gripping ?p))))

  (:action fish_out
    :parameters (?p - portable ?c - container)
    :precondition (and (gripper_free) (inside ?p ?c) (not (lid_closed ?c)))
    :effect (and (gripping ?p) (not (gripper_free)) (not (inside ?p ?c)) (not (stashed ?p))))

  (:action lift_lid
    :parameters (?c - container)
    :precondition (and (gripper_free) (lid_closed ?c))
    :effect (not (lid_closed ?c)))

  (:action shut_lid
    :parameters (?c - container)
    :precondition (and (gripper_free) (not (lid_closed ?c)))
    :effect (lid_closed ?c))

  (:action dock_tool
    :parameters (?t - power_tool)
    :precondition (and (gripping ?t) (not (docked ?t)))
    :effect (and (docked ?t) (gripper_free) (not (gripping ?t))))

  (:action open_tap
    :parameters (?w - water_source)
    :precondition (not (tap_running ?w))
    :effect (tap_running ?w))

  (:action close_tap
    :parameters (?w - water_source)
    :precondition (tap_running ?w)
    :effect (not (tap_running ?w)))

  (:action fill_can
    :parameters (?c - can ?w - water_source)
    :precondition (and (gripping ?c) (tap_running ?w) (not (has_water ?c)))
    :effect (has_water ?c))

  (:action water_seedlings
    :parameters (?c - can ?s - seedling)
    :precondition (and (gripping ?c) (has_water ?c) (not (too_high ?s)))
    :effect (and (watered ?s) (not (has_water ?c))))

  (:action connect
    :parameters (?a - appliance)
    :precondition (and (gripper_free) (not (mains_connected ?a)))
    :effect (mains_connected ?a))

  (:action disconnect
    :parameters (?a - appliance)
    :precondition (and (gripper_free) (mains_connected ?a) (not (running ?a)))
    :effect (not (mains_connected ?a)))

  (:action start_up
    :parameters (?a - appliance)
    :precondition (and (mains_connected ?a) (not (running ?a)))
    :effect (running ?a))

  (:action shut_down
    :parameters (?a - appliance)
    :precondition (running ?a)
    :effect (not (running ?a)))

  (:action illuminate
    :parameters (?l - lamp)
    :precondition (not (shining ?l))
    :effect (shining ?l))

  (:action darken
    :parameters (?l - lamp)
    :precondition (shining ?l)
    :effect (not (shining ?l)))

  (:action prop_open
    :parameters (?o - opening)
    :precondition (and (gripper_free) (not (bolted ?o)) (not (propped_open ?o)))
    :effect (propped_open ?o))

  (:action pull_shut
    :parameters (?o - opening)
    :precondition (and (gripper_free) (propped_open ?o))
    :effect (not (propped_open ?o)))

  (:action draw_bolt
    :parameters (?o - opening)
    :precondition (and (not (propped_open ?o)) (not (bolted ?o)))
    :effect (bolted ?o))

  (:action unbolt
    :parameters (?o - opening)
    :precondition (and (bolted ?o) (not (too_high ?o)))
    :effect (not (bolted ?o))))
