; A hobby room with an aquarium and a hamster: the arm passes pet supplies, works the combination-locked supplies locker, lifts the tank lid, feeds the fish, tests the water, and works the tank light, the filter, the heater, the pump plug, the hamster cage and its water bottle.
(define (domain fish_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    kit locker tank tanklight filter heater cage - object
    food testkit tool drinker - kit
  )
  (:predicates
    (grip_empty)
    (pump_powered)
    (held ?k - kit)
    (in_locker ?k - kit ?l - locker)
    (locked_away ?k - kit)
    (locker_open ?l - locker)
    (combo_set ?l - locker)
    (lid_off ?t - tank)
    (fed ?t - tank)
    (tested ?t - tank)
    (glowing ?a - tanklight)
    (filtering ?f - filter)
    (heating ?h - heater)
    (cage_door_open ?c - cage)
    (bottle_full ?b - drinker)
  )
  (:action pick
    :parameters (?k - kit)
    :precondition (and (grip_empty) (not (locked_away ?k)))
    :effect (and (held ?k) (not (grip_empty))))
  (:action hand_me
    :parameters (?k - kit)
    :precondition (held ?k)
    :effect (and (not (held ?k)) (grip_empty)))
  (:action take_from_locker
    :parameters (?k - kit ?l - locker)
    :precondition (and (grip_empty) (in_locker ?k ?l) (locker_open ?l))
    :effect (and (held ?k) (not (grip_empty)) (not (in_locker ?k ?l)) (not (locked_away ?k))))
  (:action return_to_locker
    :parameters (?k - kit ?l - locker)
    :precondition (and (held ?k) (locker_open ?l))
    :effect (and (in_locker ?k ?l) (locked_away ?k) (grip_empty) (not (held ?k))))
  (:action open_locker
    :parameters (?l - locker)
    :precondition (and (not (locker_open ?l)) (not (combo_set ?l)))
    :effect (locker_open ?l))
  (:action close_locker
    :parameters (?l - locker)
    :precondition (locker_open ?l)
    :effect (not (locker_open ?l)))
  (:action release_combo
    :parameters (?l - locker)
    :precondition (combo_set ?l)
    :effect (not (combo_set ?l)))
  (:action scramble_combo
    :parameters (?l - locker)
    :precondition (not (combo_set ?l))
    :effect (combo_set ?l))
  (:action lift_tank_lid
    :parameters (?t - tank)
    :precondition (not (lid_off ?t))
    :effect (lid_off ?t))
  (:action replace_tank_lid
    :parameters (?t - tank)
    :precondition (lid_off ?t)
    :effect (not (lid_off ?t)))
  (:action feed_fish
    :parameters (?f - food ?t - tank)
    :precondition (and (held ?f) (lid_off ?t) (not (fed ?t)))
    :effect (fed ?t))
  (:action test_water
    :parameters (?s - testkit ?t - tank)
    :precondition (and (held ?s) (not (tested ?t)))
    :effect (tested ?t))
  (:action tank_light_on
    :parameters (?a - tanklight)
    :precondition (not (glowing ?a))
    :effect (glowing ?a))
  (:action tank_light_off
    :parameters (?a - tanklight)
    :precondition (glowing ?a)
    :effect (not (glowing ?a)))
  (:action filter_start
    :parameters (?f - filter)
    :precondition (and (not (filtering ?f)) (pump_powered))
    :effect (filtering ?f))
  (:action filter_stop
    :parameters (?f - filter)
    :precondition (filtering ?f)
    :effect (not (filtering ?f)))
  (:action heater_up
    :parameters (?h - heater)
    :precondition (not (heating ?h))
    :effect (heating ?h))
  (:action heater_down
    :parameters (?h - heater)
    :precondition (heating ?h)
    :effect (not (heating ?h)))
  (:action plug_pump_in
    :parameters ()
    :precondition (not (pump_powered))
    :effect (pump_powered))
  (:action unplug_pump
    :parameters ()
    :precondition (pump_powered)
    :effect (not (pump_powered)))
  (:action open_cage_door
    :parameters (?c - cage)
    :precondition (not (cage_door_open ?c))
    :effect (cage_door_open ?c))
  (:action close_cage_door
    :parameters (?c - cage)
    :precondition (cage_door_open ?c)
    :effect (not (cage_door_open ?c)))
  (:action refill_bottle
    :parameters (?b - drinker)
    :precondition (and (held ?b) (not (bottle_full ?b)))
    :effect (bottle_full ?b)))
