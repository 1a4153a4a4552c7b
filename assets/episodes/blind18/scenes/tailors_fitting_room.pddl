(define (domain fitting_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types movable - shop_thing smallware - movable flask - smallware jug - smallware notion - smallware garment - movable fixture - shop_thing cabinet - fixture machine - fixture steamer - machine curtain - fixture)
  (:predicates (hand_idle) (music_playing) (in_hand ?x - movable) (kept_inside ?x - movable ?f - cabinet) (doors_open ?f - cabinet) (bolted ?f - cabinet) (running ?d - machine) (cap_fitted ?b - flask) (brimming ?c - jug) (drawn_across ?r - curtain) (steamed ?g - garment) (on_rail ?g - garment))
  (:action take_hold_of
    :parameters (?x - movable)
    :precondition (hand_idle)
    :effect (and (in_hand ?x) (not (hand_idle))))
  (:action hand_to_client
    :parameters (?x - movable)
    :precondition (in_hand ?x)
    :effect (and (not (in_hand ?x)) (hand_idle)))
  (:action lay_down_item
    :parameters (?x - movable)
    :precondition (in_hand ?x)
    :effect (and (not (in_hand ?x)) (hand_idle)))
  (:action fetch_out_of
    :parameters (?x - movable ?f - cabinet)
    :precondition (and (hand_idle) (doors_open ?f) (kept_inside ?x ?f))
    :effect (and (in_hand ?x) (not (hand_idle)) (not (kept_inside ?x ?f))))
  (:action put_back_in
    :parameters (?x - movable ?f - cabinet)
    :precondition (and (in_hand ?x) (doors_open ?f))
    :effect (and (kept_inside ?x ?f) (hand_idle) (not (in_hand ?x))))
  (:action open_cabinet
    :parameters (?f - cabinet)
    :precondition (and (not (doors_open ?f)) (not (bolted ?f)))
    :effect (doors_open ?f))
  (:action close_cabinet
    :parameters (?f - cabinet)
    :precondition (doors_open ?f)
    :effect (not (doors_open ?f)))
  (:action unbolt_cabinet
    :parameters (?f - cabinet)
    :precondition (bolted ?f)
    :effect (not (bolted ?f)))
  (:action bolt_cabinet
    :parameters (?f - cabinet)
    :precondition (not (bolted ?f))
    :effect (bolted ?f))
  (:action start_machine
    :parameters (?d - machine)
    :precondition (not (running ?d))
    :effect (running ?d))
  (:action stop_machine
    :parameters (?d - machine)
    :precondition (running ?d)
    :effect (not (running ?d)))
  (:action put_music_on
    :parameters ()
    :precondition (not (music_playing))
    :effect (music_playing))
  (:action turn_music_off
    :parameters ()
    :precondition (music_playing)
    :effect (not (music_playing)))
  (:action fit_cap
    :parameters (?b - flask)
    :precondition (not (cap_fitted ?b))
    :effect (cap_fitted ?b))
  (:action remove_cap
    :parameters (?b - flask)
    :precondition (cap_fitted ?b)
    :effect (not (cap_fitted ?b)))
  (:action fill_jug
    :parameters (?c - jug)
    :precondition (not (brimming ?c))
    :effect (brimming ?c))
  (:action pour_jug_out
    :parameters (?c - jug)
    :precondition (brimming ?c)
    :effect (not (brimming ?c)))
  (:action draw_curtain
    :parameters (?r - curtain)
    :precondition (not (drawn_across ?r))
    :effect (drawn_across ?r))
  (:action pull_curtain_back
    :parameters (?r - curtain)
    :precondition (drawn_across ?r)
    :effect (not (drawn_across ?r)))
  (:action steam_garment
    :parameters (?g - garment ?s - steamer)
    :precondition (and (running ?s) (not (steamed ?g)))
    :effect (steamed ?g))
  (:action hang_on_rail
    :parameters (?g - garment)
    :precondition (in_hand ?g)
    :effect (and (on_rail ?g) (hand_idle) (not (in_hand ?g))))
  (:action take_off_rail
    :parameters (?g - garment)
    :precondition (and (hand_idle) (on_rail ?g))
    :effect (and (in_hand ?g) (not (hand_idle)) (not (on_rail ?g)))))
