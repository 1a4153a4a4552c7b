(define (domain physio_rehab)
  (:requirements :strips :typing :negative-preconditions)
  (:types portable - object fixture - object kit - portable paperwork - portable resistance - kit aid - kit theraband - resistance dumbbell - resistance walking_aid - aid ice_pack - aid jug - aid cup - aid leaflet - paperwork cabinet - fixture plinth - fixture bike - fixture lamp - fixture curtain - fixture wall_bars - fixture)
  (:predicates (gripper_free) (mains_live) (holding ?p - portable) (in_store ?p - portable ?c - cabinet) (door_open ?c - cabinet) (locked ?c - cabinet) (plinth_up ?b - plinth) (pedalling ?b - bike) (lamp_lit ?l - lamp) (curtain_drawn ?c - curtain) (band_on ?t - theraband ?w - wall_bars) (jug_full ?j - jug) (cup_full ?c - cup) (wrapped ?i - ice_pack))
  (:action pick_up
    :parameters (?p - portable)
    :precondition (gripper_free)
    :effect (and (holding ?p) (not (gripper_free))))
  (:action hand_to_patient
    :parameters (?p - portable)
    :precondition (holding ?p)
    :effect (and (not (holding ?p)) (gripper_free)))
  (:action take_out
    :parameters (?p - portable ?c - cabinet)
    :precondition (and (gripper_free) (door_open ?c) (in_store ?p ?c))
    :effect (and (holding ?p) (not (in_store ?p ?c)) (not (gripper_free))))
  (:action put_away
    :parameters (?p - portable ?c - cabinet)
    :precondition (and (holding ?p) (door_open ?c))
    :effect (and (in_store ?p ?c) (not (holding ?p)) (gripper_free)))
  (:action open_door
    :parameters (?c - cabinet)
    :precondition (and (not (door_open ?c)) (not (locked ?c)))
    :effect (door_open ?c))
  (:action close_door
    :parameters (?c - cabinet)
    :precondition (door_open ?c)
    :effect (not (door_open ?c)))
  (:action unlock
    :parameters (?c - cabinet)
    :precondition (locked ?c)
    :effect (not (locked ?c)))
  (:action lock
    :parameters (?c - cabinet)
    :precondition (not (locked ?c))
    :effect (locked ?c))
  (:action raise_plinth
    :parameters (?b - plinth)
    :precondition (and (mains_live) (not (plinth_up ?b)))
    :effect (plinth_up ?b))
  (:action lower_plinth
    :parameters (?b - plinth)
    :precondition (and (mains_live) (plinth_up ?b))
    :effect (not (plinth_up ?b)))
  (:action power_on
    :parameters ()
    :precondition (not (mains_live))
    :effect (mains_live))
  (:action power_off
    :parameters ()
    :precondition (mains_live)
    :effect (not (mains_live)))
  (:action start_bike
    :parameters (?b - bike)
    :precondition (and (mains_live) (not (pedalling ?b)))
    :effect (pedalling ?b))
  (:action stop_bike
    :parameters (?b - bike)
    :precondition (pedalling ?b)
    :effect (not (pedalling ?b)))
  (:action switch_lamp_on
    :parameters (?l - lamp)
    :precondition (and (mains_live) (not (lamp_lit ?l)))
    :effect (lamp_lit ?l))
  (:action switch_lamp_off
    :parameters (?l - lamp)
    :precondition (lamp_lit ?l)
    :effect (not (lamp_lit ?l)))
  (:action draw_curtain
    :parameters (?c - curtain)
    :precondition (not (curtain_drawn ?c))
    :effect (curtain_drawn ?c))
  (:action open_curtain
    :parameters (?c - curtain)
    :precondition (curtain_drawn ?c)
    :effect (not (curtain_drawn ?c)))
  (:action hook_band
    :parameters (?t - theraband ?w - wall_bars)
    :precondition (holding ?t)
    :effect (and (band_on ?t ?w) (not (holding ?t)) (gripper_free)))
  (:action unhook_band
    :parameters (?t - theraband ?w - wall_bars)
    :precondition (and (band_on ?t ?w) (gripper_free))
    :effect (and (holding ?t) (not (band_on ?t ?w)) (not (gripper_free))))
  (:action fill_jug
    :parameters (?j - jug)
    :precondition (and (holding ?j) (not (jug_full ?j)))
    :effect (jug_full ?j))
  (:action pour_drink
    :parameters (?j - jug ?c - cup)
    :precondition (and (holding ?j) (jug_full ?j) (not (cup_full ?c)))
    :effect (cup_full ?c))
  (:action wrap_ice_pack
    :parameters (?i - ice_pack)
    :precondition (and (holding ?i) (not (wrapped ?i)))
    :effect (wrapped ?i))
)
