; A sewing room: the arm passes sewing things, works the locked drawer chest, threads and runs the machine, heats and fills the iron, presses, cuts and pins fabric, and works the lamp.
(define (domain sewing_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable machine iron lamp chest fabric - object
    reel shears gadget - portable
  )
  (:predicates
    (free_hand)
    (pedal_plugged)
    (grasping ?p - portable)
    (in_drawer ?p - portable ?d - chest)
    (tucked_away ?p - portable)
    (drawer_out ?d - chest)
    (drawer_locked ?d - chest)
    (threaded ?m - machine)
    (running ?m - machine)
    (iron_hot ?i - iron)
    (water_in ?i - iron)
    (pressed ?f - fabric)
    (cut ?f - fabric)
    (pinned ?f - fabric)
    (lamp_lit ?l - lamp)
  )
  (:action grasp
    :parameters (?p - portable)
    :precondition (and (free_hand) (not (tucked_away ?p)))
    :effect (and (grasping ?p) (not (free_hand))))
  (:action hand_across
    :parameters (?p - portable)
    :precondition (grasping ?p)
    :effect (and (not (grasping ?p)) (free_hand)))
  (:action pull_out
    :parameters (?p - portable ?d - chest)
    :precondition (and (free_hand) (in_drawer ?p ?d) (drawer_out ?d))
    :effect (and (grasping ?p) (not (free_hand)) (not (in_drawer ?p ?d)) (not (tucked_away ?p))))
  (:action tidy_into
    :parameters (?p - portable ?d - chest)
    :precondition (and (grasping ?p) (drawer_out ?d))
    :effect (and (in_drawer ?p ?d) (tucked_away ?p) (free_hand) (not (grasping ?p))))
  (:action open_drawer
    :parameters (?d - chest)
    :precondition (and (not (drawer_out ?d)) (not (drawer_locked ?d)))
    :effect (drawer_out ?d))
  (:action shut_drawer
    :parameters (?d - chest)
    :precondition (drawer_out ?d)
    :effect (not (drawer_out ?d)))
  (:action unlock_drawer
    :parameters (?d - chest)
    :precondition (drawer_locked ?d)
    :effect (not (drawer_locked ?d)))
  (:action lock_drawer
    :parameters (?d - chest)
    :precondition (not (drawer_locked ?d))
    :effect (drawer_locked ?d))
  (:action thread_machine
    :parameters (?r - reel ?m - machine)
    :precondition (and (grasping ?r) (not (threaded ?m)))
    :effect (threaded ?m))
  (:action unthread
    :parameters (?m - machine)
    :precondition (and (threaded ?m) (not (running ?m)))
    :effect (not (threaded ?m)))
  (:action start_sewing
    :parameters (?m - machine)
    :precondition (and (threaded ?m) (pedal_plugged) (not (running ?m)))
    :effect (running ?m))
  (:action stop_sewing
    :parameters (?m - machine)
    :precondition (running ?m)
    :effect (not (running ?m)))
  (:action plug_pedal
    :parameters ()
    :precondition (not (pedal_plugged))
    :effect (pedal_plugged))
  (:action unplug_pedal
    :parameters ()
    :precondition (pedal_plugged)
    :effect (not (pedal_plugged)))
  (:action heat_iron
    :parameters (?i - iron)
    :precondition (not (iron_hot ?i))
    :effect (iron_hot ?i))
  (:action cool_iron
    :parameters (?i - iron)
    :precondition (iron_hot ?i)
    :effect (not (iron_hot ?i)))
  (:action fill_iron
    :parameters (?i - iron)
    :precondition (not (water_in ?i))
    :effect (water_in ?i))
  (:action press_fabric
    :parameters (?i - iron ?f - fabric)
    :precondition (and (iron_hot ?i) (water_in ?i) (not (pressed ?f)))
    :effect (pressed ?f))
  (:action cut_fabric
    :parameters (?s - shears ?f - fabric)
    :precondition (and (grasping ?s) (not (cut ?f)))
    :effect (cut ?f))
  (:action pin_fabric
    :parameters (?f - fabric)
    :precondition (not (pinned ?f))
    :effect (pinned ?f))
  (:action unpin_fabric
    :parameters (?f - fabric)
    :precondition (pinned ?f)
    :effect (not (pinned ?f)))
  (:action switch_on_lamp
    :parameters (?l - lamp)
    :precondition (not (lamp_lit ?l))
    :effect (lamp_lit ?l))
  (:action switch_off_lamp
    :parameters (?l - lamp)
    :precondition (lamp_lit ?l)
    :effect (not (lamp_lit ?l))))
