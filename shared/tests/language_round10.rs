//! The tenth round of the embedded matcher's query reading, on a scene written for these tests
//! and nothing else: a utility room with a sump pump, a tumble dryer, a coffee grinder and a few
//! things to fetch.
//!
//! Mechanisms, one test each:
//! - a complaint that a thing is not in its working state ("why isn't the pump *running*", "the
//!   grinder's not *working*", "why's the dryer not *on*", "it won't *go*") asks for the skill that
//!   brings the state about, as "get it going" does, not a question back; without the negation,
//!   or with "on" before a place, it does not;
//! - a hyphenated word the lexicon knows is one word ("blow-up" is "blowup", "clip-on" a compound
//!   noun), not a verb and its particle; one it does not know is read as its parts ("e-reader").

mod common;

use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain utility_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types item - object pump dryer grinder - object)
  (:predicates
    (hand_free)
    (in_hand ?i - item)
    (primed ?p - pump)
    (pump_running ?p - pump)
    (door_shut ?d - dryer)
    (tumbling ?d - dryer)
    (hopper_full ?g - grinder)
    (grinding ?g - grinder))
  (:action pick_up
    :parameters (?i - item)
    :precondition (hand_free)
    :effect (and (in_hand ?i) (not (hand_free))))
  (:action prime_pump
    :parameters (?p - pump)
    :precondition (not (primed ?p))
    :effect (primed ?p))
  (:action start_pump
    :parameters (?p - pump)
    :precondition (and (primed ?p) (not (pump_running ?p)))
    :effect (pump_running ?p))
  (:action stop_pump
    :parameters (?p - pump)
    :precondition (pump_running ?p)
    :effect (not (pump_running ?p)))
  (:action shut_door
    :parameters (?d - dryer)
    :precondition (not (door_shut ?d))
    :effect (door_shut ?d))
  (:action dryer_on
    :parameters (?d - dryer)
    :precondition (and (door_shut ?d) (not (tumbling ?d)))
    :effect (tumbling ?d))
  (:action fill_hopper
    :parameters (?g - grinder)
    :precondition (not (hopper_full ?g))
    :effect (hopper_full ?g))
  (:action start_grinder
    :parameters (?g - grinder)
    :precondition (and (hopper_full ?g) (not (grinding ?g)))
    :effect (grinding ?g)))"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "utility room",
  "domain": "utility_room.pddl",
  "object_database": [
    {"class": "sump_pump", "type": "pump", "description": "sump pump"},
    {"class": "tumble_dryer", "type": "dryer", "description": "tumble dryer"},
    {"class": "coffee_grinder", "type": "grinder", "description": "coffee grinder"},
    {"class": "air_mattress", "type": "item", "description": "inflatable mattress"},
    {"class": "reading_light", "type": "item", "description": "reading light"},
    {"class": "ereader", "type": "item", "description": "e reader"},
    {"class": "peg_bag", "type": "item", "description": "bag of pegs"}
  ],
  "world_model": {
    "instances": [
      {"id": "sump_pump$1", "class": "sump_pump"},
      {"id": "tumble_dryer$2", "class": "tumble_dryer"},
      {"id": "coffee_grinder$3", "class": "coffee_grinder"},
      {"id": "air_mattress$4", "class": "air_mattress"},
      {"id": "reading_light$5", "class": "reading_light"},
      {"id": "ereader$6", "class": "ereader"},
      {"id": "peg_bag$7", "class": "peg_bag"}
    ],
    "state": ["(hand_free)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("utility_room.json", SCENE_JSON, "utility_room.pddl", DOMAIN)
}

/// The divergence (`?` for a question back), the class and the skill of the answer (`-` for
/// none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

fn triple(d: &str, c: &str, a: &str) -> (String, String, String) {
    common::triple(d, c, a)
}

#[test]
fn a_thing_not_working_asks_for_the_skill_that_starts_it() {
    for (q, class, skill) in [
        ("Why isn't the sump pump running?", "sump_pump", "start_pump"),
        ("why's the pump not going", "sump_pump", "start_pump"),
        ("The pump won't go.", "sump_pump", "start_pump"),
        ("Why's the tumble dryer not on?", "tumble_dryer", "dryer_on"),
        ("The coffee grinder's not working.", "coffee_grinder", "start_grinder"),
        ("Why isn't the grinder working, then?", "coffee_grinder", "start_grinder"),
    ] {
        assert_eq!(explained(q), triple("D_SA", class, skill), "{q}");
    }
}

#[test]
fn not_a_complaint_of_a_thing_not_working() {
    // No negation: the pump is running; the robot asks what to do with it.
    assert_eq!(explained("Why is the pump running?").0, "?");
    // "on" before a place is a preposition: the line is an object the robot does not know.
    assert_eq!(explained("Why isn't the peg bag on the line?").0, "D_GO");
}

#[test]
fn a_hyphenated_word_the_lexicon_knows_is_one_word() {
    // "blow-up" is the noun "blowup", not the verb "blow up": the mattress is the object.
    assert_eq!(explained("Fetch the blow-up mattress."), triple("FD", "air_mattress", "pick_up"));
    // "clip-on" is a compound noun, not the particle "on" ending the phrase.
    assert_eq!(explained("grab us the clip-on light"), triple("FD", "reading_light", "pick_up"));
    // Unknown as one word: read as its parts.
    assert_eq!(explained("Pass me the e-reader."), triple("FD", "ereader", "pick_up"));
}
