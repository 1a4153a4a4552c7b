(define (domain narrowboat_cabin)
  (:requirements :strips :typing :negative-preconditions)
  (:types loose fitting - object
          tool fuel galley textile - loose
          kettle cup - galley
          locker hatch curtain stove - fitting)
  (:predicates (hand_empty) (gas_on) (pump_running)
               (gripping ?o - loose)
               (in_locker ?o - loose ?l - locker)
               (lid_up ?l - locker) (cushion_on ?l - locker)
               (hatch_open ?h - hatch) (curtain_drawn ?c - curtain)
               (stove_door_open ?s - stove) (stove_fuelled ?s - stove) (stove_lit ?s - stove)
               (kettle_full ?k - kettle) (on_hob ?k - kettle) (kettle_boiled ?k - kettle)
               (cup_full ?c - cup))
  (:action grab_item
    :parameters (?o - loose)
    :precondition (hand_empty)
    :effect (and (gripping ?o) (not (hand_empty))))
  (:action pass_item
    :parameters (?o - loose)
    :precondition (gripping ?o)
    :effect (and (not (gripping ?o)) (hand_empty)))
  (:action fetch_from_locker
    :parameters (?o - loose ?l - locker)
    :precondition (and (hand_empty) (lid_up ?l) (in_locker ?o ?l))
    :effect (and (gripping ?o) (not (hand_empty)) (not (in_locker ?o ?l))))
  (:action stow_in_locker
    :parameters (?o - loose ?l - locker)
    :precondition (and (gripping ?o) (lid_up ?l))
    :effect (and (in_locker ?o ?l) (hand_empty) (not (gripping ?o))))
  (:action lift_locker_lid
    :parameters (?l - locker)
    :precondition (and (not (lid_up ?l)) (not (cushion_on ?l)))
    :effect (lid_up ?l))
  (:action lower_locker_lid
    :parameters (?l - locker)
    :precondition (lid_up ?l)
    :effect (not (lid_up ?l)))
  (:action remove_cushion
    :parameters (?l - locker)
    :precondition (cushion_on ?l)
    :effect (not (cushion_on ?l)))
  (:action replace_cushion
    :parameters (?l - locker)
    :precondition (not (cushion_on ?l))
    :effect (cushion_on ?l))
  (:action open_hatch
    :parameters (?h - hatch)
    :precondition (not (hatch_open ?h))
    :effect (hatch_open ?h))
  (:action close_hatch
    :parameters (?h - hatch)
    :precondition (hatch_open ?h)
    :effect (not (hatch_open ?h)))
  (:action draw_curtain
    :parameters (?c - curtain)
    :precondition (not (curtain_drawn ?c))
    :effect (curtain_drawn ?c))
  (:action open_curtain
    :parameters (?c - curtain)
    :precondition (curtain_drawn ?c)
    :effect (not (curtain_drawn ?c)))
  (:action open_stove_door
    :parameters (?s - stove)
    :precondition (not (stove_door_open ?s))
    :effect (stove_door_open ?s))
  (:action shut_stove_door
    :parameters (?s - stove)
    :precondition (stove_door_open ?s)
    :effect (not (stove_door_open ?s)))
  (:action stoke_stove
    :parameters (?f - fuel ?s - stove)
    :precondition (and (gripping ?f) (stove_door_open ?s))
    :effect (and (stove_fuelled ?s) (hand_empty) (not (gripping ?f))))
  (:action light_stove
    :parameters (?s - stove)
    :precondition (and (stove_fuelled ?s) (stove_door_open ?s) (not (stove_lit ?s)))
    :effect (stove_lit ?s))
  (:action open_gas_valve
    :parameters ()
    :precondition (not (gas_on))
    :effect (gas_on))
  (:action close_gas_valve
    :parameters ()
    :precondition (gas_on)
    :effect (not (gas_on)))
  (:action switch_pump_on
    :parameters ()
    :precondition (not (pump_running))
    :effect (pump_running))
  (:action switch_pump_off
    :parameters ()
    :precondition (pump_running)
    :effect (not (pump_running)))
  (:action fill_kettle
    :parameters (?k - kettle)
    :precondition (and (gripping ?k) (pump_running) (not (kettle_full ?k)))
    :effect (kettle_full ?k))
  (:action put_on_hob
    :parameters (?k - kettle)
    :precondition (gripping ?k)
    :effect (and (on_hob ?k) (hand_empty) (not (gripping ?k))))
  (:action boil_kettle
    :parameters (?k - kettle)
    :precondition (and (on_hob ?k) (kettle_full ?k) (gas_on))
    :effect (kettle_boiled ?k))
  (:action pour_into_cup
    :parameters (?k - kettle ?c - cup)
    :precondition (and (gripping ?k) (kettle_boiled ?k) (not (cup_full ?c)))
    :effect (cup_full ?c)))
