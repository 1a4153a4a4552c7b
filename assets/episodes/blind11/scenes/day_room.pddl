(define (domain care_day_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing furnishing - object
          pastime remote comfort - thing
          reading - pastime
          cupboard telly radio fan blind recliner - furnishing)
  (:predicates (gripper_empty) (socket_on)
               (carrying ?t - thing)
               (in_cupboard ?t - thing ?c - cupboard)
               (cupboard_open ?c - cupboard) (cupboard_locked ?c - cupboard)
               (tv_on ?v - telly) (subtitles_on ?v - telly)
               (radio_playing ?r - radio) (fan_running ?f - fan)
               (blind_closed ?b - blind)
               (chair_raised ?r - recliner) (footrest_up ?r - recliner))
  (:action pick_up_thing
    :parameters (?t - thing)
    :precondition (gripper_empty)
    :effect (and (carrying ?t) (not (gripper_empty))))
  (:action give_to_resident
    :parameters (?t - thing)
    :precondition (carrying ?t)
    :effect (and (not (carrying ?t)) (gripper_empty)))
  (:action put_on_table
    :parameters (?t - thing)
    :precondition (carrying ?t)
    :effect (and (not (carrying ?t)) (gripper_empty)))
  (:action take_from_cupboard
    :parameters (?t - thing ?c - cupboard)
    :precondition (and (gripper_empty) (cupboard_open ?c) (in_cupboard ?t ?c))
    :effect (and (carrying ?t) (not (gripper_empty)) (not (in_cupboard ?t ?c))))
  (:action put_in_cupboard
    :parameters (?t - thing ?c - cupboard)
    :precondition (and (carrying ?t) (cupboard_open ?c))
    :effect (and (in_cupboard ?t ?c) (gripper_empty) (not (carrying ?t))))
  (:action open_cupboard
    :parameters (?c - cupboard)
    :precondition (and (not (cupboard_open ?c)) (not (cupboard_locked ?c)))
    :effect (cupboard_open ?c))
  (:action close_cupboard
    :parameters (?c - cupboard)
    :precondition (cupboard_open ?c)
    :effect (not (cupboard_open ?c)))
  (:action unlock_cupboard
    :parameters (?c - cupboard)
    :precondition (cupboard_locked ?c)
    :effect (not (cupboard_locked ?c)))
  (:action lock_cupboard
    :parameters (?c - cupboard)
    :precondition (not (cupboard_locked ?c))
    :effect (cupboard_locked ?c))
  (:action switch_tv_on
    :parameters (?v - telly)
    :precondition (and (socket_on) (not (tv_on ?v)))
    :effect (tv_on ?v))
  (:action switch_tv_off
    :parameters (?v - telly)
    :precondition (tv_on ?v)
    :effect (not (tv_on ?v)))
  (:action show_subtitles
    :parameters (?v - telly)
    :precondition (and (tv_on ?v) (not (subtitles_on ?v)))
    :effect (subtitles_on ?v))
  (:action hide_subtitles
    :parameters (?v - telly)
    :precondition (subtitles_on ?v)
    :effect (not (subtitles_on ?v)))
  (:action radio_on
    :parameters (?r - radio)
    :precondition (not (radio_playing ?r))
    :effect (radio_playing ?r))
  (:action radio_off
    :parameters (?r - radio)
    :precondition (radio_playing ?r)
    :effect (not (radio_playing ?r)))
  (:action fan_on
    :parameters (?f - fan)
    :precondition (and (socket_on) (not (fan_running ?f)))
    :effect (fan_running ?f))
  (:action fan_off
    :parameters (?f - fan)
    :precondition (fan_running ?f)
    :effect (not (fan_running ?f)))
  (:action switch_socket_on
    :parameters ()
    :precondition (not (socket_on))
    :effect (socket_on))
  (:action switch_socket_off
    :parameters ()
    :precondition (socket_on)
    :effect (not (socket_on)))
  (:action close_blind
    :parameters (?b - blind)
    :precondition (not (blind_closed ?b))
    :effect (blind_closed ?b))
  (:action open_blind
    :parameters (?b - blind)
    :precondition (blind_closed ?b)
    :effect (not (blind_closed ?b)))
  (:action raise_chair
    :parameters (?r - recliner)
    :precondition (and (not (chair_raised ?r)) (not (footrest_up ?r)))
    :effect (chair_raised ?r))
  (:action lower_chair
    :parameters (?r - recliner)
    :precondition (chair_raised ?r)
    :effect (not (chair_raised ?r)))
  (:action raise_footrest
    :parameters (?r - recliner)
    :precondition (not (footrest_up ?r))
    :effect (footrest_up ?r))
  (:action lower_footrest
    :parameters (?r - recliner)
    :precondition (footrest_up ?r)
    :effect (not (footrest_up ?r))))
