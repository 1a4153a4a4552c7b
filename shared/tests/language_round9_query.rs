//! The ninth round of the embedded matcher's query reading, on a scene written for these tests
//! and nothing else: a garden cabin with a heater, a fan, an oil lamp, a stove, a few tools and
//! two instruments.
//!
//! Mechanisms, one test each:
//! - frame words of a question about what can be done ("what are my *options* with", "is there
//!   *anything* you can do with", the text spelling "wat") ask for the thing's skills;
//! - a noun that is only a kind of a class's type (a tambourine is an instrument) does not name a
//!   class whose own name is another known noun (a banjo);
//! - light verbs: "give *it* a polish" (a thing given an action) and "a *good* scrub" (adjectives
//!   before the action noun);
//! - a participle after the object: "get the heater *going*" turns it on, "start the fan
//!   *whirring*" only ends the object's phrase; "the soup's *going* cold" describes, it asks for
//!   nothing; "get *hold of*" is one verb;
//! - the thing a part or a smear belongs to: a verb of cleaning acts on the thing what it removes
//!   is taken from ("wipe the mud *off the spade*"), a class with no instance gives way to a
//!   present thing whose skill names it ("the wick on the lamp"), a part the lexicon knows stands
//!   for the thing before it ("the stove door");
//! - "one of the", "a dollop of": partitives; a verb after "and" with its own object is a second
//!   request; a word that makes a compound noun with the next ("hand towel") is no verb; "to dry"
//!   is a purpose, not a word of the action; "present" is a verb of handing over;
//! - what "it" stands for and which sentence names the object: a verb linking a thing to how it
//!   seems ("*looks* rusty") ends its phrase, a subordinate clause ("so I don't ...") names no
//!   antecedent, a question where a thing is names the object beside statements; an adjective
//!   that is also a noun ("spare") makes no subkind.

mod common;

use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain garden_cabin)
  (:requirements :strips :typing :negative-preconditions)
  (:types item - object tool instrument towel - item heater fan lamp stove chest - object)
  (:predicates
    (hand_free)
    (in_hand ?i - item)
    (heater_lit ?h - heater)
    (fan_spinning ?f - fan)
    (wick_trimmed ?l - lamp)
    (stove_shut ?s - stove)
    (chest_locked ?c - chest)
    (chest_open ?c - chest)
    (on_rail ?t - towel))
  (:action pick_up
    :parameters (?i - item)
    :precondition (hand_free)
    :effect (and (in_hand ?i) (not (hand_free))))
  (:action present
    :parameters (?i - item)
    :precondition (in_hand ?i)
    :effect (and (hand_free) (not (in_hand ?i))))
  (:action hang_on_rail
    :parameters (?t - towel)
    :precondition (in_hand ?t)
    :effect (and (on_rail ?t) (hand_free) (not (in_hand ?t))))
  (:action heater_on
    :parameters (?h - heater)
    :precondition (and (hand_free) (not (heater_lit ?h)))
    :effect (heater_lit ?h))
  (:action heater_off
    :parameters (?h - heater)
    :precondition (heater_lit ?h)
    :effect (not (heater_lit ?h)))
  (:action start_fan
    :parameters (?f - fan)
    :precondition (not (fan_spinning ?f))
    :effect (fan_spinning ?f))
  (:action trim_wick
    :parameters (?l - lamp)
    :precondition (in_hand ?l)
    :effect (wick_trimmed ?l))
  (:action shut_stove
    :parameters (?s - stove)
    :precondition (not (stove_shut ?s))
    :effect (stove_shut ?s))
  (:action unlock_chest
    :parameters (?c - chest)
    :precondition (chest_locked ?c)
    :effect (not (chest_locked ?c)))
  (:action open_chest
    :parameters (?c - chest)
    :precondition (and (not (chest_locked ?c)) (not (chest_open ?c)))
    :effect (chest_open ?c)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "garden cabin",
  "domain": "garden_cabin.pddl",
  "object_database": [
    {"class": "spade", "type": "tool", "description": "border spade"},
    {"class": "trowel", "type": "tool"},
    {"class": "mug", "type": "item", "description": "enamel mug"},
    {"class": "banjo", "type": "instrument", "description": "five-string banjo"},
    {"class": "mandolin", "type": "instrument", "description": "bowlback mandolin"},
    {"class": "hand_towel", "type": "towel"},
    {"class": "hand_cream", "type": "item"},
    {"class": "paraffin_heater", "type": "heater", "description": "paraffin heater"},
    {"class": "desk_fan", "type": "fan", "description": "desk fan"},
    {"class": "oil_lamp", "type": "lamp", "description": "oil lamp"},
    {"class": "spare_wick", "type": "item", "description": "replacement wick"},
    {"class": "wood_stove", "type": "stove", "description": "wood stove"},
    {"class": "tool_chest", "type": "chest", "description": "tool chest"}
  ],
  "world_model": {
    "instances": [
      {"id": "spade$1", "class": "spade"},
      {"id": "trowel$2", "class": "trowel"},
      {"id": "mug$3", "class": "mug"},
      {"id": "mug$4", "class": "mug"},
      {"id": "banjo$5", "class": "banjo"},
      {"id": "mandolin$6", "class": "mandolin"},
      {"id": "hand_towel$7", "class": "hand_towel"},
      {"id": "hand_cream$13", "class": "hand_cream"},
      {"id": "paraffin_heater$8", "class": "paraffin_heater"},
      {"id": "desk_fan$9", "class": "desk_fan"},
      {"id": "oil_lamp$10", "class": "oil_lamp"},
      {"id": "wood_stove$11", "class": "wood_stove"},
      {"id": "tool_chest$12", "class": "tool_chest"}
    ],
    "state": ["(hand_free)", "(chest_locked tool_chest$12)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("garden_cabin.json", SCENE_JSON, "garden_cabin.pddl", DOMAIN)
}

/// The divergence (`?` for a question back), the class and the skill of the answer (`-` for
/// none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

fn triple(d: &str, c: &str, a: &str) -> (String, String, String) {
    common::triple(d, c, a)
}

/// The candidates of a question back.
fn asked(query: &str) -> Vec<String> {
    common::asked(&scene(), query)
}

#[test]
fn frame_words_of_what_can_be_done() {
    for q in [
        "What are my options with the tool chest?",
        "Is there anything you can do with the tool chest?",
        "Anything you can do about that tool chest?",
        "wat can u do with the tool chest",
    ] {
        assert_eq!(asked(q), ["(unlock_chest tool_chest$12)"], "{q}");
    }
}

#[test]
fn a_kind_of_the_type_is_not_a_class_of_another_name() {
    // A tambourine is an instrument, but neither the banjo nor the mandolin.
    assert_eq!(explained("Pass me the tambourine.").0, "D_GO");
    // The type itself still names both.
    assert_eq!(asked("Pass me the instrument."), ["banjo", "mandolin"]);
    assert_eq!(explained("Pass me the banjo.").1, "banjo");
}

#[test]
fn light_verbs_with_a_pronoun_or_an_adjective() {
    // "it" is the spade of the clause before; no skill polishes or scrubs.
    assert_eq!(explained("The spade's all rusty, give it a polish."), triple("D_GA", "spade", "-"));
    assert_eq!(explained("The mug's dirty, give it a good scrub."), triple("D_GA", "mug", "-"));
    // A person given something is a recipient: the mug is the object.
    assert_eq!(explained("Give me a mug, would you?").1, "mug");
}

#[test]
fn a_participle_after_the_object() {
    assert_eq!(explained("Get the paraffin heater going, would you?"), triple("FD", "paraffin_heater", "heater_on"));
    // A verb of becoming describes: the request is the second clause.
    assert_eq!(
        explained("The tea's going cold, can you get the heater going?"),
        triple("FD", "paraffin_heater", "heater_on")
    );
    // After a verb other than "get" or "set" the participle only ends the phrase.
    assert_eq!(explained("Start the desk fan spinning for me."), triple("FD", "desk_fan", "start_fan"));
    // "get hold of" is one verb of grasping.
    assert_eq!(explained("Could you get hold of the trowel for me?"), triple("FD", "trowel", "pick_up"));
    assert_eq!(explained("Take hold of the spade."), triple("FD", "spade", "pick_up"));
}

#[test]
fn the_thing_a_part_or_a_smear_belongs_to() {
    // A verb of cleaning acts on the thing the mud is taken from.
    assert_eq!(explained("Wipe the mud off the spade, would you?"), triple("D_GA", "spade", "-"));
    // A verb of taking moves the unknown thing: still an unknown object.
    assert_eq!(explained("Take the sticker off the spade.").0, "D_GO");
    // A class without an instance (the spare wick) gives way to the lamp whose skill names it.
    assert_eq!(explained("Trim the wick on the oil lamp."), triple("D_SA", "oil_lamp", "trim_wick"));
    assert_eq!(explained("Can you trim the oil lamp's wick?"), triple("D_SA", "oil_lamp", "trim_wick"));
    // Said alone, the wick is the spare one, which is not here.
    assert_eq!(explained("Pass me the wick.").0, "D_SO");
    // A part the lexicon knows stands for the thing before it.
    assert_eq!(explained("Shut the wood stove door."), triple("FD", "wood_stove", "shut_stove"));
}

#[test]
fn partitives_clauses_and_compounds() {
    assert_eq!(explained("Fetch one of the mugs for me.").1, "mug");
    assert_eq!(explained("Pass me a dab of the hand cream.").1, "hand_cream");
    // The second request ("lean it by the gate") is not an object of the first.
    assert_eq!(explained("Pick the spade up and lean it by the gate."), triple("FD", "spade", "pick_up"));
    // "hand towel" is a compound noun, not the verb "hand".
    assert_eq!(explained("where's me hand towel gone, pass it here").1, "hand_towel");
    // "to dry" is what the hanging is for.
    assert_eq!(explained("Hang the hand towel on the rail to dry."), triple("D_SA", "hand_towel", "hang_on_rail"));
    // "present" is handing over.
    assert_eq!(explained("Hand me the trowel, please.").2, "present");
}

#[test]
fn which_phrase_it_and_the_question_name() {
    // "looks" ends the phrase: "it" is the spade.
    assert_eq!(explained("My spade looks rusty, pass it here.").1, "spade");
    // The subordinate clause's "bulbs" is not what "it" stands for.
    assert_eq!(explained("I need the trowel, so I don't dig up the bulbs. Can you get it?").1, "trowel");
    // The statement before names no object of the question.
    assert_eq!(explained("The lamp's smoking. Where's the spare wick got to?"), triple("D_SO", "spare_wick", "-"));
    // "spare" says how the spade is, not which kind of spade.
    assert_eq!(explained("Pass me the spare spade.").1, "spade");
}
