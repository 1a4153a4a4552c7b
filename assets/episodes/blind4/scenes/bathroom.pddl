; An accessible bathroom: the arm fetches toiletries and towels, works the taps, the lights,
; the extractor fan, the sink plug, the cabinets and the shaver's charger.
(define (domain washroom)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    carryable fixture - object
    toiletry towel brush tumbler shaver - carryable
    faucet cabinet lamp vent basin rail window cistern - fixture)
  (:predicates
    (gripper_free)
    (power_on)
    (clutching ?c - carryable)
    (tucked ?c - carryable)
    (stowed ?c - carryable ?k - cabinet)
    (hung ?t - towel ?r - rail)
    (door_open ?k - cabinet)
    (childlocked ?k - cabinet)
    (flowing ?f - faucet)
    (glowing ?l - lamp)
    (spinning ?v - vent)
    (plugged ?b - basin)
    (lidded ?t - toiletry)
    (brimming ?u - tumbler)
    (charging ?s - shaver))

  (:action pick_up
    :parameters (?c - carryable)
    :precondition (and (gripper_free) (not (tucked ?c)))
    :effect (and (clutching ?c) (not (gripper_free))))

  (:action hand_over
    :parameters (?c - carryable)
    :precondition (clutching ?c)
    :effect (and (gripper_free) (not (clutching ?c))))

  (:action take_out
    :parameters (?c - carryable ?k - cabinet)
    :precondition (and (gripper_free) (door_open ?k) (stowed ?c ?k))
    :effect (and (clutching ?c) (not (gripper_free)) (not (stowed ?c ?k)) (not (tucked ?c))))

  (:action put_away
    :parameters (?c - carryable ?k - cabinet)
    :precondition (and (clutching ?c) (door_open ?k))
    :effect (and (stowed ?c ?k) (tucked ?c) (gripper_free) (not (clutching ?c))))

  (:action hang_up
    :parameters (?t - towel ?r - rail)
    :precondition (clutching ?t)
    :effect (and (hung ?t ?r) (gripper_free) (not (clutching ?t))))

  (:action unhook
    :parameters (?t - towel ?r - rail)
    :precondition (and (gripper_free) (hung ?t ?r))
    :effect (and (clutching ?t) (not (gripper_free)) (not (hung ?t ?r))))

  (:action open_door
    :parameters (?k - cabinet)
    :precondition (and (gripper_free) (not (door_open ?k)) (not (childlocked ?k)))
    :effect (door_open ?k))

  (:action close_door
    :parameters (?k - cabinet)
    :precondition (and (gripper_free) (door_open ?k))
    :effect (not (door_open ?k)))

  (:action unlock_cabinet
    :parameters (?k - cabinet)
    :precondition (and (gripper_free) (childlocked ?k))
    :effect (not (childlocked ?k)))

  (:action lock_cabinet
    :parameters (?k - cabinet)
    :precondition (and (gripper_free) (not (door_open ?k)) (not (childlocked ?k)))
    :effect (childlocked ?k))

  (:action turn_on_tap
    :parameters (?f - faucet)
    :precondition (and (gripper_free) (not (flowing ?f)))
    :effect (flowing ?f))

  (:action turn_off_tap
    :parameters (?f - faucet)
    :precondition (and (gripper_free) (flowing ?f))
    :effect (not (flowing ?f)))

  (:action fill_tumbler
    :parameters (?u - tumbler ?f - faucet)
    :precondition (and (clutching ?u) (flowing ?f) (not (brimming ?u)))
    :effect (brimming ?u))

  (:action tip_out
    :parameters (?u - tumbler)
    :precondition (and (clutching ?u) (brimming ?u))
    :effect (not (brimming ?u)))

  (:action light_on
    :parameters (?l - lamp)
    :precondition (not (glowing ?l))
    :effect (glowing ?l))

  (:action light_off
    :parameters (?l - lamp)
    :precondition (glowing ?l)
    :effect (not (glowing ?l)))

  (:action start_fan
    :parameters (?v - vent)
    :precondition (not (spinning ?v))
    :effect (spinning ?v))

  (:action stop_fan
    :parameters (?v - vent)
    :precondition (spinning ?v)
    :effect (not (spinning ?v)))

  (:action plug_basin
    :parameters (?b - basin)
    :precondition (and (gripper_free) (not (plugged ?b)))
    :effect (plugged ?b))

  (:action unplug_basin
    :parameters (?b - basin)
    :precondition (and (gripper_free) (plugged ?b))
    :effect (not (plugged ?b)))

  (:action uncap
    :parameters (?t - toiletry)
    :precondition (and (clutching ?t) (lidded ?t))
    :effect (not (lidded ?t)))

  (:action recap
    :parameters (?t - toiletry)
    :precondition (and (clutching ?t) (not (lidded ?t)))
    :effect (lidded ?t))

  (:action power_up
    :parameters ()
    :precondition (not (power_on))
    :effect (power_on))

  (:action power_down
    :parameters ()
    :precondition (power_on)
    :effect (not (power_on)))

  (:action charge
    :parameters (?s - shaver)
    :precondition (and (power_on) (not (charging ?s)) (not (clutching ?s)))
    :effect (charging ?s))

  (:action stop_charging
    :parameters (?s - shaver)
    :precondition (charging ?s)
    :effect (not (charging ?s))))
