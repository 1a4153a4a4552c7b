; A home bar: the arm passes glassware, bottles, garnishes and bar tools, works the lockable drinks cabinet, uncorks bottles, polishes glasses, and works the beer tap and its keg, the ice maker, the bar's mains, the neon sign and the jukebox.
(define (domain home_bar)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    servable cabinet beertap icemaker neonsign jukebox - object
    glassware bottle garnish barkit - servable
  )
  (:predicates
    (gripper_clear)
    (bar_power)
    (carrying_item ?s - servable)
    (in_cabinet ?s - servable ?c - cabinet)
    (shelved ?s - servable)
    (cabinet_open ?c - cabinet)
    (cabinet_locked ?c - cabinet)
    (opened ?b - bottle)
    (polished ?g - glassware)
    (keg_connected ?t - beertap)
    (pouring ?t - beertap)
    (making_ice ?m - icemaker)
    (sign_lit ?n - neonsign)
    (playing ?j - jukebox)
  )
  (:action pick_item
    :parameters (?s - servable)
    :precondition (and (gripper_clear) (not (shelved ?s)))
    :effect (and (carrying_item ?s) (not (gripper_clear))))
  (:action serve_over
    :parameters (?s - servable)
    :precondition (carrying_item ?s)
    :effect (and (not (carrying_item ?s)) (gripper_clear)))
  (:action fetch_from_cabinet
    :parameters (?s - servable ?c - cabinet)
    :precondition (and (gripper_clear) (in_cabinet ?s ?c) (cabinet_open ?c))
    :effect (and (carrying_item ?s) (not (gripper_clear)) (not (in_cabinet ?s ?c)) (not (shelved ?s))))
  (:action shelve_in_cabinet
    :parameters (?s - servable ?c - cabinet)
    :precondition (and (carrying_item ?s) (cabinet_open ?c))
    :effect (and (in_cabinet ?s ?c) (shelved ?s) (gripper_clear) (not (carrying_item ?s))))
  (:action open_cabinet
    :parameters (?c - cabinet)
    :precondition (and (not (cabinet_open ?c)) (not (cabinet_locked ?c)))
    :effect (cabinet_open ?c))
  (:action close_cabinet
    :parameters (?c - cabinet)
    :precondition (cabinet_open ?c)
    :effect (not (cabinet_open ?c)))
  (:action unlock_cabinet
    :parameters (?c - cabinet)
    :precondition (cabinet_locked ?c)
    :effect (not (cabinet_locked ?c)))
  (:action lock_cabinet
    :parameters (?c - cabinet)
    :precondition (not (cabinet_locked ?c))
    :effect (cabinet_locked ?c))
  (:action uncork
    :parameters (?b - bottle)
    :precondition (and (carrying_item ?b) (not (opened ?b)))
    :effect (opened ?b))
  (:action polish_glass
    :parameters (?g - glassware)
    :precondition (and (carrying_item ?g) (not (polished ?g)))
    :effect (polished ?g))
  (:action connect_keg
    :parameters (?t - beertap)
    :precondition (not (keg_connected ?t))
    :effect (keg_connected ?t))
  (:action disconnect_keg
    :parameters (?t - beertap)
    :precondition (keg_connected ?t)
    :effect (not (keg_connected ?t)))
  (:action start_tap
    :parameters (?t - beertap)
    :precondition (and (keg_connected ?t) (bar_power) (not (pouring ?t)))
    :effect (pouring ?t))
  (:action stop_tap
    :parameters (?t - beertap)
    :precondition (pouring ?t)
    :effect (not (pouring ?t)))
  (:action ice_on
    :parameters (?m - icemaker)
    :precondition (and (bar_power) (not (making_ice ?m)))
    :effect (making_ice ?m))
  (:action ice_off
    :parameters (?m - icemaker)
    :precondition (making_ice ?m)
    :effect (not (making_ice ?m)))
  (:action sign_on
    :parameters (?n - neonsign)
    :precondition (not (sign_lit ?n))
    :effect (sign_lit ?n))
  (:action sign_off
    :parameters (?n - neonsign)
    :precondition (sign_lit ?n)
    :effect (not (sign_lit ?n)))
  (:action mains_on
    :parameters ()
    :precondition (not (bar_power))
    :effect (bar_power))
  (:action mains_off
    :parameters ()
    :precondition (bar_power)
    :effect (not (bar_power)))
  (:action play_jukebox
    :parameters (?j - jukebox)
    :precondition (and (bar_power) (not (playing ?j)))
    :effect (playing ?j))
  (:action stop_jukebox
    :parameters (?j - jukebox)
    :precondition (playing ?j)
    :effect (not (playing ?j))))
