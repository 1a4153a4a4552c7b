; An art studio with a pottery corner: the arm passes brushes, paints and tools, works the lockable plan chest drawer, uncaps paint, rinses brushes, mounts canvases on the easel, and works the kiln and its breaker, the potter's wheel and the skylight blind.
(define (domain art_studio)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    supply planchest easel kiln wheel blind - object
    brush paint canvas tool - supply
  )
  (:predicates
    (arm_idle)
    (breaker_up)
    (holding_item ?s - supply)
    (in_chest ?s - supply ?c - planchest)
    (filed_away ?s - supply)
    (drawer_out ?c - planchest)
    (drawer_locked ?c - planchest)
    (cap_off ?t - paint)
    (clean ?b - brush)
    (on_easel ?v - canvas ?e - easel)
    (easel_taken ?e - easel)
    (kiln_shut ?k - kiln)
    (firing ?k - kiln)
    (spinning ?w - wheel)
    (blind_down ?b - blind)
  )
  (:action collect
    :parameters (?s - supply)
    :precondition (and (arm_idle) (not (filed_away ?s)))
    :effect (and (holding_item ?s) (not (arm_idle))))
  (:action present
    :parameters (?s - supply)
    :precondition (holding_item ?s)
    :effect (and (not (holding_item ?s)) (arm_idle)))
  (:action draw_from_chest
    :parameters (?s - supply ?c - planchest)
    :precondition (and (arm_idle) (in_chest ?s ?c) (drawer_out ?c))
    :effect (and (holding_item ?s) (not (arm_idle)) (not (in_chest ?s ?c)) (not (filed_away ?s))))
  (:action file_in_chest
    :parameters (?s - supply ?c - planchest)
    :precondition (and (holding_item ?s) (drawer_out ?c))
    :effect (and (in_chest ?s ?c) (filed_away ?s) (arm_idle) (not (holding_item ?s))))
  (:action pull_drawer
    :parameters (?c - planchest)
    :precondition (and (not (drawer_out ?c)) (not (drawer_locked ?c)))
    :effect (drawer_out ?c))
  (:action push_drawer
    :parameters (?c - planchest)
    :precondition (drawer_out ?c)
    :effect (not (drawer_out ?c)))
  (:action unlock_drawer
    :parameters (?c - planchest)
    :precondition (drawer_locked ?c)
    :effect (not (drawer_locked ?c)))
  (:action lock_drawer
    :parameters (?c - planchest)
    :precondition (not (drawer_locked ?c))
    :effect (drawer_locked ?c))
  (:action uncap
    :parameters (?t - paint)
    :precondition (and (holding_item ?t) (not (cap_off ?t)))
    :effect (cap_off ?t))
  (:action recap
    :parameters (?t - paint)
    :precondition (cap_off ?t)
    :effect (not (cap_off ?t)))
  (:action rinse_brush
    :parameters (?b - brush)
    :precondition (and (holding_item ?b) (not (clean ?b)))
    :effect (clean ?b))
  (:action mount_canvas
    :parameters (?v - canvas ?e - easel)
    :precondition (and (holding_item ?v) (not (easel_taken ?e)))
    :effect (and (on_easel ?v ?e) (easel_taken ?e) (arm_idle) (not (holding_item ?v))))
  (:action unmount_canvas
    :parameters (?v - canvas ?e - easel)
    :precondition (and (arm_idle) (on_easel ?v ?e))
    :effect (and (not (on_easel ?v ?e)) (not (easel_taken ?e)) (holding_item ?v) (not (arm_idle))))
  (:action fire_kiln
    :parameters (?k - kiln)
    :precondition (and (kiln_shut ?k) (breaker_up) (not (firing ?k)))
    :effect (firing ?k))
  (:action kiln_off
    :parameters (?k - kiln)
    :precondition (firing ?k)
    :effect (not (firing ?k)))
  (:action open_kiln
    :parameters (?k - kiln)
    :precondition (and (kiln_shut ?k) (not (firing ?k)))
    :effect (not (kiln_shut ?k)))
  (:action shut_kiln
    :parameters (?k - kiln)
    :precondition (not (kiln_shut ?k))
    :effect (kiln_shut ?k))
  (:action breaker_on
    :parameters ()
    :precondition (not (breaker_up))
    :effect (breaker_up))
  (:action breaker_off
    :parameters ()
    :precondition (breaker_up)
    :effect (not (breaker_up)))
  (:action spin_wheel
    :parameters (?w - wheel)
    :precondition (not (spinning ?w))
    :effect (spinning ?w))
  (:action stop_wheel
    :parameters (?w - wheel)
    :precondition (spinning ?w)
    :effect (not (spinning ?w)))
  (:action lower_blind
    :parameters (?b - blind)
    :precondition (not (blind_down ?b))
    :effect (blind_down ?b))
  (:action raise_blind
    :parameters (?b - blind)
    :precondition (blind_down ?b)
    :effect (not (blind_down ?b))))
