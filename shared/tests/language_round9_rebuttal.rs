//! The ninth round of the rebuttal reader, on a potting shed written for these tests and
//! nothing else: a propagator with a lid, a seed chest with a latch and a flap, an outside tap on
//! the water supply, a grow lamp on an isolator switch, and a shed radio on the shed's power.
//!
//! Mechanisms, one test each:
//! - a state said by the other value of two that deny each other names a predicate by any word
//!   of that value ("the lid's shut" is read as "not open", then as "closed", which `lid_shut`
//!   names by "shut");
//! - a particle that a preposition follows has no phrase of its own and is the verb's ("I've
//!   flicked the isolator on at the board");
//! - the head of a subject is the word before its first preposition ("the fan over the door" is
//!   a fan, not a door, so not the thing the explanation was about);
//! - a rebuttal answers the explanation: a known thing that names an unmet precondition's
//!   predicate ("the latch" of the chest's `latch_fastened`, "the water" of the world's
//!   `water_on` when the outside water tap is a known thing), with a state that only says
//!   whether it holds, means that precondition before a state of the thing's own that the words
//!   also fit ("done up" and `flap_up`);
//! - "there's power to the shed": a thing to, at or with another is a state of that other, said
//!   by the thing's name; a thing only placed ("behind", "under") is no state;
//! - a thing the robot does not know that carries a state of the world ("the extension cable is
//!   on" of `pump_on`) is grounded on the unmet states only (a safety net: `water_on` fits as
//!   well here, and the unmet one wins the tie with or without it);
//! - "it's full to the brim", "the power's on at the wall": a state said before a phrase that
//!   relates it to no known thing is a state of its own;
//! - "the power's on": the one word between an opening article and a state is a noun, also one
//!   the household vocabulary lacks.

mod common;

use reconcile_core::lexical::LexicalOracle;
use reconcile_core::oracle::Oracle;
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain potting_shed)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing propagator chest tap lamp radio fountain - object)
  (:predicates
    (hand_empty)
    (holding ?t - thing)
    (lid_shut ?p - propagator)
    (heating ?p - propagator)
    (latch_fastened ?c - chest)
    (flap_up ?c - chest)
    (water_on)
    (tap_running ?t - tap)
    (isolator_up)
    (lamp_running ?l - lamp)
    (shed_power)
    (radio_playing ?r - radio)
    (pump_on)
    (basin_filled ?f - fountain)
    (bubbling ?f - fountain))
  (:action pick_up
    :parameters (?t - thing)
    :precondition (hand_empty)
    :effect (and (holding ?t) (not (hand_empty))))
  (:action heat_propagator
    :parameters (?p - propagator)
    :precondition (and (lid_shut ?p) (not (heating ?p)))
    :effect (heating ?p))
  (:action lift_flap
    :parameters (?c - chest)
    :precondition (and (not (latch_fastened ?c)) (not (flap_up ?c)))
    :effect (flap_up ?c))
  (:action run_tap
    :parameters (?t - tap)
    :precondition (and (water_on) (not (tap_running ?t)))
    :effect (tap_running ?t))
  (:action lamp_on
    :parameters (?l - lamp)
    :precondition (and (isolator_up) (not (lamp_running ?l)))
    :effect (lamp_running ?l))
  (:action radio_on
    :parameters (?r - radio)
    :precondition (and (shed_power) (not (radio_playing ?r)))
    :effect (radio_playing ?r))
  (:action start_fountain
    :parameters (?f - fountain)
    :precondition (and (pump_on) (basin_filled ?f) (not (bubbling ?f)))
    :effect (bubbling ?f)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "potting shed",
  "domain": "potting_shed.pddl",
  "object_database": [
    {"class": "trowel", "type": "thing", "description": "hand trowel"},
    {"class": "propagator", "type": "propagator", "description": "heated seed propagator"},
    {"class": "seed_chest", "type": "chest", "description": "wooden seed chest with a latch"},
    {"class": "outside_tap", "type": "tap", "description": "outside water tap"},
    {"class": "grow_lamp", "type": "lamp", "description": "grow lamp"},
    {"class": "shed_radio", "type": "radio", "description": "battered radio"},
    {"class": "water_feature", "type": "fountain", "description": "solar water feature"}
  ],
  "world_model": {
    "instances": [
      {"id": "trowel$1", "class": "trowel"},
      {"id": "propagator$2", "class": "propagator"},
      {"id": "seed_chest$3", "class": "seed_chest"},
      {"id": "outside_tap$4", "class": "outside_tap"},
      {"id": "grow_lamp$5", "class": "grow_lamp"},
      {"id": "shed_radio$6", "class": "shed_radio"},
      {"id": "water_feature$7", "class": "water_feature"}
    ],
    "state": ["(hand_empty)", "(latch_fastened seed_chest$3)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("potting_shed.json", SCENE_JSON, "potting_shed.pddl", DOMAIN)
}

/// Each row: query, rebuttal, the state changes wanted.
fn check(rows: &[(&str, &str, &[&str])]) {
    common::check_changes(&scene(), rows);
}

/// The claims the reader finds, as `subject|state|negated`.
fn claims(rebuttal: &str) -> Vec<String> {
    let parts = LexicalOracle::new().read_rebuttal(rebuttal).unwrap_or_else(|e| panic!("{rebuttal}: {e}"));
    parts
        .claims
        .iter()
        .map(|c| format!("{}|{}|{}", c.subject.as_ref().map_or("-", |s| s.text.as_str()), c.state, c.negated))
        .collect()
}

const PROPAGATOR: &str = "Why won't you heat the propagator?";
const FLAP: &str = "Lift the flap on the seed chest.";
const TAP: &str = "Why can't you run the outside tap?";
const LAMP: &str = "Turn the grow lamp on.";
const RADIO: &str = "Why won't you put the radio on?";
const FOUNTAIN: &str = "Why won't you start the water feature?";

#[test]
fn the_other_value_names_a_predicate_by_any_of_its_words() {
    check(&[
        (PROPAGATOR, "The lid's shut, I shut it after I'd sown the seeds.", &["+(lid_shut propagator$2)"]),
        (PROPAGATOR, "The lid is closed.", &["+(lid_shut propagator$2)"]),
        // Said open, it is what the robot already believes.
        (PROPAGATOR, "The lid is open.", &[]),
    ]);
}

#[test]
fn a_particle_before_a_preposition_is_the_verbs() {
    let got = claims("I've flicked the isolator on at the board.");
    assert_eq!(got, ["isolator|flicked on|false"], "{got:?}");
    // A particle that heads its own phrase stays a place.
    let got = claims("I put the trowel in the chest.");
    assert_eq!(got, ["trowel|put|false"], "{got:?}");
    check(&[
        (LAMP, "I've flicked the isolator on at the board.", &["+(isolator_up)"]),
        (LAMP, "I've switched the isolator off at the board.", &[]),
    ]);
}

#[test]
fn the_head_of_a_subject_comes_before_its_preposition() {
    let got = claims("The little fan over the door is working.");
    assert_eq!(got, ["fan over door|working|false"], "{got:?}");
    // A part of a part is still the thing the explanation was about.
    let got = claims("The lid on top is shut.");
    assert_eq!(got, ["-|open|true"], "{got:?}");
    // A fan the robot does not know is not the lamp it was asked about.
    check(&[(LAMP, "The fan over the door is working.", &[])]);
}

#[test]
fn a_thing_that_names_an_unmet_precondition_means_it() {
    check(&[
        // "Done up" would fit `flap_up` by its particle: the latch names the unmet precondition.
        (FLAP, "The latch isn't done up, I left it hanging loose.", &["-(latch_fastened seed_chest$3)"]),
        (FLAP, "The latch is off.", &["-(latch_fastened seed_chest$3)"]),
        // The outside water tap is a known thing; "the water" still names the world's state.
        (TAP, "The water's on, I turned the stopcock on this morning.", &["+(water_on)"]),
        (TAP, "The water is off.", &[]),
        // Said of the state the robot already believes, nothing changes.
        (FLAP, "The latch is done up.", &[]),
    ]);
}

#[test]
fn a_thing_to_another_is_its_state() {
    assert_eq!(claims("There's power to the shed."), ["shed|power to|false"]);
    // A thing only placed somewhere is no state.
    assert!(claims("There's a trowel behind the radio.").is_empty());
    check(&[
        (RADIO, "There's power to the shed, the fairy lights behind the potting bench are on.", &["+(shed_power)"]),
        (RADIO, "There's no power to the shed.", &[]),
    ]);
}

#[test]
fn an_unknown_thing_and_a_phrase_of_nothing_known() {
    assert_eq!(claims("The power's on at the wall."), ["power|on|false"]);
    check(&[
        (FOUNTAIN, "The extension cable is on.", &["+(pump_on)"]),
        (FOUNTAIN, "The power's on at the wall, the little light on the plug is lit.", &["+(pump_on)"]),
        (
            FOUNTAIN,
            "It's full to the brim, and the power's back on since lunch.",
            &["+(basin_filled water_feature$7)", "+(pump_on)"],
        ),
        // What the robot already believes changes nothing.
        (FOUNTAIN, "The power's off at the wall.", &[]),
        (FOUNTAIN, "It's empty to the brim.", &[]),
    ]);
}
