; A nursery: the arm passes baby things, works the toy chest, the cot side, the mobile, the baby monitor, the night light, the blind and the bottle warmer.
(define (domain nursery)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable cot mobile monitor nightlight blind warmer toychest - object
    toy bottle care - portable
  )
  (:predicates
    (arm_empty)
    (monitor_paired)
    (carrying ?p - portable)
    (in_chest ?p - portable ?b - toychest)
    (packed ?p - portable)
    (chest_open ?b - toychest)
    (catch_set ?b - toychest)
    (side_down ?c - cot)
    (wound_up ?m - mobile)
    (mobile_turning ?m - mobile)
    (listening ?m - monitor)
    (glowing ?n - nightlight)
    (blind_down ?b - blind)
    (warmer_on ?w - warmer)
    (bottle_warm ?b - bottle)
  )
  (:action pick_up
    :parameters (?p - portable)
    :precondition (and (arm_empty) (not (packed ?p)))
    :effect (and (carrying ?p) (not (arm_empty))))
  (:action pass_to_me
    :parameters (?p - portable)
    :precondition (carrying ?p)
    :effect (and (not (carrying ?p)) (arm_empty)))
  (:action lift_out
    :parameters (?p - portable ?b - toychest)
    :precondition (and (arm_empty) (in_chest ?p ?b) (chest_open ?b))
    :effect (and (carrying ?p) (not (arm_empty)) (not (in_chest ?p ?b)) (not (packed ?p))))
  (:action pack_away
    :parameters (?p - portable ?b - toychest)
    :precondition (and (carrying ?p) (chest_open ?b))
    :effect (and (in_chest ?p ?b) (packed ?p) (arm_empty) (not (carrying ?p))))
  (:action open_chest
    :parameters (?b - toychest)
    :precondition (and (not (chest_open ?b)) (not (catch_set ?b)))
    :effect (chest_open ?b))
  (:action close_chest
    :parameters (?b - toychest)
    :precondition (chest_open ?b)
    :effect (not (chest_open ?b)))
  (:action release_catch
    :parameters (?b - toychest)
    :precondition (catch_set ?b)
    :effect (not (catch_set ?b)))
  (:action fasten_catch
    :parameters (?b - toychest)
    :precondition (not (catch_set ?b))
    :effect (catch_set ?b))
  (:action lower_cot_side
    :parameters (?c - cot)
    :precondition (not (side_down ?c))
    :effect (side_down ?c))
  (:action raise_cot_side
    :parameters (?c - cot)
    :precondition (side_down ?c)
    :effect (not (side_down ?c)))
  (:action wind_mobile
    :parameters (?m - mobile)
    :precondition (not (wound_up ?m))
    :effect (wound_up ?m))
  (:action start_mobile
    :parameters (?m - mobile)
    :precondition (and (wound_up ?m) (not (mobile_turning ?m)))
    :effect (mobile_turning ?m))
  (:action stop_mobile
    :parameters (?m - mobile)
    :precondition (mobile_turning ?m)
    :effect (not (mobile_turning ?m)))
  (:action pair_monitor
    :parameters ()
    :precondition (not (monitor_paired))
    :effect (monitor_paired))
  (:action unpair_monitor
    :parameters ()
    :precondition (monitor_paired)
    :effect (not (monitor_paired)))
  (:action monitor_on
    :parameters (?m - monitor)
    :precondition (and (monitor_paired) (not (listening ?m)))
    :effect (listening ?m))
  (:action monitor_off
    :parameters (?m - monitor)
    :precondition (listening ?m)
    :effect (not (listening ?m)))
  (:action night_light_on
    :parameters (?n - nightlight)
    :precondition (not (glowing ?n))
    :effect (glowing ?n))
  (:action night_light_off
    :parameters (?n - nightlight)
    :precondition (glowing ?n)
    :effect (not (glowing ?n)))
  (:action pull_blind_down
    :parameters (?b - blind)
    :precondition (not (blind_down ?b))
    :effect (blind_down ?b))
  (:action roll_blind_up
    :parameters (?b - blind)
    :precondition (blind_down ?b)
    :effect (not (blind_down ?b)))
  (:action warmer_switch_on
    :parameters (?w - warmer)
    :precondition (not (warmer_on ?w))
    :effect (warmer_on ?w))
  (:action warmer_switch_off
    :parameters (?w - warmer)
    :precondition (warmer_on ?w)
    :effect (not (warmer_on ?w)))
  (:action warm_bottle
    :parameters (?b - bottle ?w - warmer)
    :precondition (and (warmer_on ?w) (not (carrying ?b)) (not (bottle_warm ?b)))
    :effect (bottle_warm ?b)))
