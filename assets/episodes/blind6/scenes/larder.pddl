; A pantry: the arm fetches jars, tins and packets, works the locked cupboard, decants, opens tins and jars, weighs, and works the light, the chest freezer and the dehumidifier.
(define (domain larder)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    portable cabinet scale lamp freezer dryer - object
    jar tin packet opener - portable
  )
  (:predicates
    (hand_free)
    (socket_live)
    (holding ?p - portable)
    (inside ?p - portable ?c - cabinet)
    (shut_away ?p - portable)
    (cabinet_open ?c - cabinet)
    (child_lock ?c - cabinet)
    (lid_on ?j - jar)
    (full ?j - jar)
    (tin_sealed ?t - tin)
    (scale_on ?s - scale)
    (weighed ?p - portable)
    (lit ?l - lamp)
    (lid_up ?f - freezer)
    (drying ?d - dryer)
  )
  (:action take
    :parameters (?p - portable)
    :precondition (and (hand_free) (not (shut_away ?p)))
    :effect (and (holding ?p) (not (hand_free))))
  (:action give
    :parameters (?p - portable)
    :precondition (holding ?p)
    :effect (and (not (holding ?p)) (hand_free)))
  (:action get_from
    :parameters (?p - portable ?c - cabinet)
    :precondition (and (hand_free) (inside ?p ?c) (cabinet_open ?c))
    :effect (and (holding ?p) (not (hand_free)) (not (inside ?p ?c)) (not (shut_away ?p))))
  (:action put_away
    :parameters (?p - portable ?c - cabinet)
    :precondition (and (holding ?p) (cabinet_open ?c))
    :effect (and (inside ?p ?c) (shut_away ?p) (hand_free) (not (holding ?p))))
  (:action open_cabinet
    :parameters (?c - cabinet)
    :precondition (and (not (cabinet_open ?c)) (not (child_lock ?c)))
    :effect (cabinet_open ?c))
  (:action close_cabinet
    :parameters (?c - cabinet)
    :precondition (cabinet_open ?c)
    :effect (not (cabinet_open ?c)))
  (:action release_lock
    :parameters (?c - cabinet)
    :precondition (child_lock ?c)
    :effect (not (child_lock ?c)))
  (:action set_lock
    :parameters (?c - cabinet)
    :precondition (not (child_lock ?c))
    :effect (child_lock ?c))
  (:action unscrew_lid
    :parameters (?j - jar)
    :precondition (and (holding ?j) (lid_on ?j))
    :effect (not (lid_on ?j)))
  (:action screw_lid
    :parameters (?j - jar)
    :precondition (not (lid_on ?j))
    :effect (lid_on ?j))
  (:action decant
    :parameters (?k - packet ?j - jar)
    :precondition (and (holding ?k) (not (lid_on ?j)) (not (full ?j)))
    :effect (full ?j))
  (:action empty_jar
    :parameters (?j - jar)
    :precondition (and (holding ?j) (full ?j))
    :effect (not (full ?j)))
  (:action open_tin
    :parameters (?o - opener ?t - tin)
    :precondition (and (holding ?o) (tin_sealed ?t))
    :effect (not (tin_sealed ?t)))
  (:action scale_power_on
    :parameters (?s - scale)
    :precondition (not (scale_on ?s))
    :effect (scale_on ?s))
  (:action scale_power_off
    :parameters (?s - scale)
    :precondition (scale_on ?s)
    :effect (not (scale_on ?s)))
  (:action weigh
    :parameters (?p - portable ?s - scale)
    :precondition (and (holding ?p) (scale_on ?s) (not (weighed ?p)))
    :effect (weighed ?p))
  (:action light_on
    :parameters (?l - lamp)
    :precondition (not (lit ?l))
    :effect (lit ?l))
  (:action light_off
    :parameters (?l - lamp)
    :precondition (lit ?l)
    :effect (not (lit ?l)))
  (:action raise_freezer_lid
    :parameters (?f - freezer)
    :precondition (not (lid_up ?f))
    :effect (lid_up ?f))
  (:action lower_freezer_lid
    :parameters (?f - freezer)
    :precondition (lid_up ?f)
    :effect (not (lid_up ?f)))
  (:action start_dryer
    :parameters (?d - dryer)
    :precondition (and (not (drying ?d)) (socket_live))
    :effect (drying ?d))
  (:action stop_dryer
    :parameters (?d - dryer)
    :precondition (drying ?d)
    :effect (not (drying ?d)))
  (:action socket_on
    :parameters ()
    :precondition (not (socket_live))
    :effect (socket_live))
  (:action socket_off
    :parameters ()
    :precondition (socket_live)
    :effect (not (socket_live))))
