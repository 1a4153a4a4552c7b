; A home gym and physiotherapy room: the arm passes small kit, works the locker, the mat, the treadmill, the exercise bike, the TENS unit, the fan and the lights.
(define (domain rehab_gym)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable mat treadmill bike tens fan locker lamp - object
    weight band bottle towel roller ball pack - portable
  )
  (:predicates
    (grip_open)
    (holding ?p - portable)
    (in_locker ?p - portable ?l - locker)
    (locked_up ?p - portable)
    (locker_open ?l - locker)
    (padlock_on ?l - locker)
    (rolled ?m - mat)
    (belt_moving ?t - treadmill)
    (key_in ?t - treadmill)
    (seat_high ?b - bike)
    (pulsing ?u - tens)
    (pads_on ?u - tens)
    (battery_ok ?u - tens)
    (blowing ?f - fan)
    (oscillating ?f - fan)
    (filled ?b - bottle)
    (inflated ?b - ball)
    (bright ?l - lamp)
  )
  (:action grab
    :parameters (?p - portable)
    :precondition (and (grip_open) (not (locked_up ?p)))
    :effect (and (holding ?p) (not (grip_open))))
  (:action pass_over
    :parameters (?p - portable)
    :precondition (holding ?p)
    :effect (and (not (holding ?p)) (grip_open)))
  (:action fetch_out
    :parameters (?p - portable ?l - locker)
    :precondition (and (grip_open) (in_locker ?p ?l) (locker_open ?l))
    :effect (and (holding ?p) (not (grip_open)) (not (in_locker ?p ?l)) (not (locked_up ?p))))
  (:action stash
    :parameters (?p - portable ?l - locker)
    :precondition (and (holding ?p) (locker_open ?l))
    :effect (and (in_locker ?p ?l) (locked_up ?p) (grip_open) (not (holding ?p))))
  (:action open_locker
    :parameters (?l - locker)
    :precondition (and (not (locker_open ?l)) (not (padlock_on ?l)))
    :effect (locker_open ?l))
  (:action shut_locker
    :parameters (?l - locker)
    :precondition (locker_open ?l)
    :effect (not (locker_open ?l)))
  (:action remove_padlock
    :parameters (?l - locker)
    :precondition (padlock_on ?l)
    :effect (not (padlock_on ?l)))
  (:action fit_padlock
    :parameters (?l - locker)
    :precondition (not (padlock_on ?l))
    :effect (padlock_on ?l))
  (:action unroll_mat
    :parameters (?m - mat)
    :precondition (rolled ?m)
    :effect (not (rolled ?m)))
  (:action roll_mat
    :parameters (?m - mat)
    :precondition (not (rolled ?m))
    :effect (rolled ?m))
  (:action start_treadmill
    :parameters (?t - treadmill)
    :precondition (and (not (belt_moving ?t)) (key_in ?t))
    :effect (belt_moving ?t))
  (:action stop_treadmill
    :parameters (?t - treadmill)
    :precondition (belt_moving ?t)
    :effect (not (belt_moving ?t)))
  (:action clip_key
    :parameters (?t - treadmill)
    :precondition (not (key_in ?t))
    :effect (key_in ?t))
  (:action pull_key
    :parameters (?t - treadmill)
    :precondition (key_in ?t)
    :effect (not (key_in ?t)))
  (:action raise_saddle
    :parameters (?b - bike)
    :precondition (not (seat_high ?b))
    :effect (seat_high ?b))
  (:action lower_saddle
    :parameters (?b - bike)
    :precondition (seat_high ?b)
    :effect (not (seat_high ?b)))
  (:action tens_start
    :parameters (?u - tens)
    :precondition (and (not (pulsing ?u)) (pads_on ?u) (battery_ok ?u))
    :effect (pulsing ?u))
  (:action tens_stop
    :parameters (?u - tens)
    :precondition (pulsing ?u)
    :effect (not (pulsing ?u)))
  (:action stick_pads
    :parameters (?u - tens)
    :precondition (not (pads_on ?u))
    :effect (pads_on ?u))
  (:action peel_pads
    :parameters (?u - tens)
    :precondition (and (pads_on ?u) (not (pulsing ?u)))
    :effect (not (pads_on ?u)))
  (:action new_battery
    :parameters (?u - tens)
    :precondition (not (battery_ok ?u))
    :effect (battery_ok ?u))
  (:action fan_start
    :parameters (?f - fan)
    :precondition (not (blowing ?f))
    :effect (blowing ?f))
  (:action fan_stop
    :parameters (?f - fan)
    :precondition (blowing ?f)
    :effect (not (blowing ?f)))
  (:action swivel_on
    :parameters (?f - fan)
    :precondition (and (blowing ?f) (not (oscillating ?f)))
    :effect (oscillating ?f))
  (:action swivel_off
    :parameters (?f - fan)
    :precondition (oscillating ?f)
    :effect (not (oscillating ?f)))
  (:action top_up_bottle
    :parameters (?b - bottle)
    :precondition (and (holding ?b) (not (filled ?b)))
    :effect (filled ?b))
  (:action pump_up
    :parameters (?b - ball)
    :precondition (not (inflated ?b))
    :effect (inflated ?b))
  (:action lights_up
    :parameters (?l - lamp)
    :precondition (not (bright ?l))
    :effect (bright ?l))
  (:action lights_down
    :parameters (?l - lamp)
    :precondition (bright ?l)
    :effect (not (bright ?l))))
