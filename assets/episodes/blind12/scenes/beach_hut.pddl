(define (domain beach_hut)
  (:requirements :strips :typing :negative-preconditions)
  (:types loose_gear - object hut_part - object comfort - loose_gear refreshment - loose_gear pastime_gear - loose_gear towel - comfort blanket - comfort sunhat - comfort sunscreen - comfort flask - refreshment mug - refreshment food_box - refreshment book - pastime_gear kite - pastime_gear bucket - pastime_gear box - hut_part shutter - hut_part deckchair - hut_part windbreak - hut_part stove - hut_part)
  (:predicates (claw_empty) (bottle_connected) (skin_protected) (carrying ?g - loose_gear) (packed_in ?g - loose_gear ?b - box) (lid_up ?b - box) (bungee_on ?b - box) (shutter_open ?s - shutter) (unfolded ?c - deckchair) (windbreak_up ?w - windbreak) (burner_lit ?s - stove) (flask_full ?f - flask) (mug_full ?m - mug) (towel_hung ?t - towel))
  (:action pick_up_gear
    :parameters (?g - loose_gear)
    :precondition (claw_empty)
    :effect (and (carrying ?g) (not (claw_empty))))
  (:action pass_gear
    :parameters (?g - loose_gear)
    :precondition (carrying ?g)
    :effect (and (not (carrying ?g)) (claw_empty)))
  (:action take_from_box
    :parameters (?g - loose_gear ?b - box)
    :precondition (and (claw_empty) (lid_up ?b) (packed_in ?g ?b))
    :effect (and (carrying ?g) (not (packed_in ?g ?b)) (not (claw_empty))))
  (:action pack_in_box
    :parameters (?g - loose_gear ?b - box)
    :precondition (and (carrying ?g) (lid_up ?b))
    :effect (and (packed_in ?g ?b) (not (carrying ?g)) (claw_empty)))
  (:action lift_lid
    :parameters (?b - box)
    :precondition (and (not (lid_up ?b)) (not (bungee_on ?b)))
    :effect (lid_up ?b))
  (:action shut_lid
    :parameters (?b - box)
    :precondition (lid_up ?b)
    :effect (not (lid_up ?b)))
  (:action unhook_bungee
    :parameters (?b - box)
    :precondition (bungee_on ?b)
    :effect (not (bungee_on ?b)))
  (:action hook_bungee
    :parameters (?b - box)
    :precondition (not (bungee_on ?b))
    :effect (bungee_on ?b))
  (:action open_shutter
    :parameters (?s - shutter)
    :precondition (not (shutter_open ?s))
    :effect (shutter_open ?s))
  (:action close_shutter
    :parameters (?s - shutter)
    :precondition (shutter_open ?s)
    :effect (not (shutter_open ?s)))
  (:action unfold_chair
    :parameters (?c - deckchair)
    :precondition (not (unfolded ?c))
    :effect (unfolded ?c))
  (:action fold_chair
    :parameters (?c - deckchair)
    :precondition (unfolded ?c)
    :effect (not (unfolded ?c)))
  (:action put_up_windbreak
    :parameters (?w - windbreak)
    :precondition (not (windbreak_up ?w))
    :effect (windbreak_up ?w))
  (:action take_down_windbreak
    :parameters (?w - windbreak)
    :precondition (windbreak_up ?w)
    :effect (not (windbreak_up ?w)))
  (:action connect_gas
    :parameters ()
    :precondition (not (bottle_connected))
    :effect (bottle_connected))
  (:action disconnect_gas
    :parameters ()
    :precondition (bottle_connected)
    :effect (not (bottle_connected)))
  (:action light_burner
    :parameters (?s - stove)
    :precondition (and (bottle_connected) (not (burner_lit ?s)))
    :effect (burner_lit ?s))
  (:action turn_off_burner
    :parameters (?s - stove)
    :precondition (burner_lit ?s)
    :effect (not (burner_lit ?s)))
  (:action fill_flask
    :parameters (?f - flask ?s - stove)
    :precondition (and (carrying ?f) (burner_lit ?s) (not (flask_full ?f)))
    :effect (flask_full ?f))
  (:action pour_tea
    :parameters (?f - flask ?m - mug)
    :precondition (and (carrying ?f) (flask_full ?f) (not (mug_full ?m)))
    :effect (mug_full ?m))
  (:action apply_sunscreen
    :parameters (?c - sunscreen)
    :precondition (and (carrying ?c) (not (skin_protected)))
    :effect (skin_protected))
  (:action hang_towel
    :parameters (?t - towel)
    :precondition (carrying ?t)
    :effect (and (towel_hung ?t) (not (carrying ?t)) (claw_empty)))
)
