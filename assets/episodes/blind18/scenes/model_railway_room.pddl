(define (domain railway_den)
  (:requirements :strips :typing :negative-preconditions)
  (:types loose_item - layout_thing handtool - loose_item tube - handtool pot - handtool bits - handtool rolling_stock - loose_item loco - rolling_stock fitting - layout_thing drawers - fitting powered_kit - fitting solder_iron - powered_kit bridge - fitting)
  (:predicates (fingers_free) (station_sounds) (gripping ?x - loose_item) (kept_in_drawer ?x - loose_item ?f - drawers) (pulled_out ?f - drawers) (key_turned ?f - drawers) (live ?d - powered_kit) (top_screwed ?b - tube) (pot_filled ?c - pot) (bridge_raised ?r - bridge) (off_the_rails ?l - loco) (tip_tinned ?s - solder_iron))
  (:action lift_piece
    :parameters (?x - loose_item)
    :precondition (fingers_free)
    :effect (and (gripping ?x) (not (fingers_free))))
  (:action give_to_modeller
    :parameters (?x - loose_item)
    :precondition (gripping ?x)
    :effect (and (not (gripping ?x)) (fingers_free)))
  (:action rest_piece
    :parameters (?x - loose_item)
    :precondition (gripping ?x)
    :effect (and (not (gripping ?x)) (fingers_free)))
  (:action take_from_drawer
    :parameters (?x - loose_item ?f - drawers)
    :precondition (and (fingers_free) (pulled_out ?f) (kept_in_drawer ?x ?f))
    :effect (and (gripping ?x) (not (fingers_free)) (not (kept_in_drawer ?x ?f))))
  (:action put_in_drawer
    :parameters (?x - loose_item ?f - drawers)
    :precondition (and (gripping ?x) (pulled_out ?f))
    :effect (and (kept_in_drawer ?x ?f) (fingers_free) (not (gripping ?x))))
  (:action pull_drawer_out
    :parameters (?f - drawers)
    :precondition (and (not (pulled_out ?f)) (not (key_turned ?f)))
    :effect (pulled_out ?f))
  (:action push_drawer_in
    :parameters (?f - drawers)
    :precondition (pulled_out ?f)
    :effect (not (pulled_out ?f)))
  (:action unlock_drawers
    :parameters (?f - drawers)
    :precondition (key_turned ?f)
    :effect (not (key_turned ?f)))
  (:action lock_drawers
    :parameters (?f - drawers)
    :precondition (not (key_turned ?f))
    :effect (key_turned ?f))
  (:action power_kit_up
    :parameters (?d - powered_kit)
    :precondition (not (live ?d))
    :effect (live ?d))
  (:action power_kit_down
    :parameters (?d - powered_kit)
    :precondition (live ?d)
    :effect (not (live ?d)))
  (:action play_station_sounds
    :parameters ()
    :precondition (not (station_sounds))
    :effect (station_sounds))
  (:action mute_station_sounds
    :parameters ()
    :precondition (station_sounds)
    :effect (not (station_sounds)))
  (:action screw_top_on
    :parameters (?b - tube)
    :precondition (not (top_screwed ?b))
    :effect (top_screwed ?b))
  (:action unscrew_top
    :parameters (?b - tube)
    :precondition (top_screwed ?b)
    :effect (not (top_screwed ?b)))
  (:action fill_pot
    :parameters (?c - pot)
    :precondition (not (pot_filled ?c))
    :effect (pot_filled ?c))
  (:action empty_pot
    :parameters (?c - pot)
    :precondition (pot_filled ?c)
    :effect (not (pot_filled ?c)))
  (:action raise_bridge
    :parameters (?r - bridge)
    :precondition (not (bridge_raised ?r))
    :effect (bridge_raised ?r))
  (:action lower_bridge
    :parameters (?r - bridge)
    :precondition (bridge_raised ?r)
    :effect (not (bridge_raised ?r)))
  (:action rerail_loco
    :parameters (?l - loco)
    :precondition (off_the_rails ?l)
    :effect (not (off_the_rails ?l)))
  (:action tin_tip
    :parameters (?s - solder_iron)
    :precondition (and (live ?s) (not (tip_tinned ?s)))
    :effect (tip_tinned ?s)))
