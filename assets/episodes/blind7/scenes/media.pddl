; A home cinema: the arm passes remotes, discs and snacks, works the locked media cabinet, loads and plays discs, and works the projector, the screen, the recliner, the soundbar and the router.
(define (domain media_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    handheld mediacab player projector screen recliner soundbar - object
    remote controller disc snack gadget - handheld
  )
  (:predicates
    (claw_free)
    (router_up)
    (clutching ?h - handheld)
    (in_cab ?h - handheld ?c - mediacab)
    (filed ?h - handheld)
    (cab_open ?c - mediacab)
    (cab_locked ?c - mediacab)
    (batteries_in ?r - remote)
    (disc_in ?d - disc ?p - player)
    (tray_full ?p - player)
    (playing ?p - player)
    (beaming ?j - projector)
    (screen_down ?s - screen)
    (reclined ?r - recliner)
    (bar_live ?k - soundbar)
  )
  (:action clutch
    :parameters (?h - handheld)
    :precondition (and (claw_free) (not (filed ?h)))
    :effect (and (clutching ?h) (not (claw_free))))
  (:action pass_over
    :parameters (?h - handheld)
    :precondition (clutching ?h)
    :effect (and (not (clutching ?h)) (claw_free)))
  (:action retrieve
    :parameters (?h - handheld ?c - mediacab)
    :precondition (and (claw_free) (in_cab ?h ?c) (cab_open ?c))
    :effect (and (clutching ?h) (not (claw_free)) (not (in_cab ?h ?c)) (not (filed ?h))))
  (:action file_away
    :parameters (?h - handheld ?c - mediacab)
    :precondition (and (clutching ?h) (cab_open ?c))
    :effect (and (in_cab ?h ?c) (filed ?h) (claw_free) (not (clutching ?h))))
  (:action open_cab
    :parameters (?c - mediacab)
    :precondition (and (not (cab_open ?c)) (not (cab_locked ?c)))
    :effect (cab_open ?c))
  (:action close_cab
    :parameters (?c - mediacab)
    :precondition (cab_open ?c)
    :effect (not (cab_open ?c)))
  (:action unlock_cab
    :parameters (?c - mediacab)
    :precondition (cab_locked ?c)
    :effect (not (cab_locked ?c)))
  (:action lock_cab
    :parameters (?c - mediacab)
    :precondition (not (cab_locked ?c))
    :effect (cab_locked ?c))
  (:action fit_batteries
    :parameters (?r - remote)
    :precondition (not (batteries_in ?r))
    :effect (batteries_in ?r))
  (:action load_disc
    :parameters (?d - disc ?p - player)
    :precondition (and (clutching ?d) (not (tray_full ?p)))
    :effect (and (disc_in ?d ?p) (tray_full ?p) (not (clutching ?d)) (claw_free)))
  (:action eject_disc
    :parameters (?d - disc ?p - player)
    :precondition (and (claw_free) (disc_in ?d ?p) (not (playing ?p)))
    :effect (and (not (disc_in ?d ?p)) (not (tray_full ?p)) (clutching ?d) (not (claw_free))))
  (:action play_film
    :parameters (?p - player ?j - projector)
    :precondition (and (tray_full ?p) (beaming ?j) (not (playing ?p)))
    :effect (playing ?p))
  (:action pause_film
    :parameters (?p - player)
    :precondition (playing ?p)
    :effect (not (playing ?p)))
  (:action projector_up
    :parameters (?r - remote ?j - projector)
    :precondition (and (batteries_in ?r) (not (beaming ?j)))
    :effect (beaming ?j))
  (:action projector_down
    :parameters (?j - projector)
    :precondition (beaming ?j)
    :effect (not (beaming ?j)))
  (:action drop_screen
    :parameters (?s - screen)
    :precondition (not (screen_down ?s))
    :effect (screen_down ?s))
  (:action retract_screen
    :parameters (?s - screen)
    :precondition (screen_down ?s)
    :effect (not (screen_down ?s)))
  (:action tilt_back
    :parameters (?r - recliner)
    :precondition (not (reclined ?r))
    :effect (reclined ?r))
  (:action sit_upright
    :parameters (?r - recliner)
    :precondition (reclined ?r)
    :effect (not (reclined ?r)))
  (:action bar_on
    :parameters (?k - soundbar)
    :precondition (and (not (bar_live ?k)) (router_up))
    :effect (bar_live ?k))
  (:action bar_off
    :parameters (?k - soundbar)
    :precondition (bar_live ?k)
    :effect (not (bar_live ?k)))
  (:action router_reboot
    :parameters ()
    :precondition (not (router_up))
    :effect (router_up))
  (:action router_kill
    :parameters ()
    :precondition (router_up)
    :effect (not (router_up))))
