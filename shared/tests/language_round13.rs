//! The thirteenth round of the embedded matcher, on a scene written for these tests and nothing
//! else: a chiropodist's treatment room with a whirlpool bath the domain knows only as a state
//! of the room, two bottles of which only one sprays, toenail clippers, a towel and a supply
//! cabinet.
//!
//! Mechanisms, one test each (with a case where it must not fire):
//! - a device the domain models only by skills without parameters (`start_whirlpool`,
//!   `stop_whirlpool`, `(whirlpool_running)`) is no unknown object when the verb names one of
//!   those skills; a verb that names none leaves it unknown;
//! - a part of the body said with a possessive ("my toenails") is the person's, not an object:
//!   the tool said with it is what the question is about;
//! - a phrase that fits several classes alike means the one a skill the verb names takes;
//! - a light verb whose object names the action ("give the towel a *wash*") names no skill by
//!   its own word (`give_to_patient`);
//! - of several skills a query names alike, one whose name undoes or ends what the others do
//!   (`stop_warming`) is left out unless the person says such a word;
//! - a query that takes a thing off or undoes it ("take the padlock *off*") means the skill of
//!   the object whose name says undoing (`remove_padlock`), not the one that puts it on;
//! - rebuttals: "it's on" about the thing the explanation was about is its state, not a state of
//!   the room whose name has "on"; "on" or "off" of a thing with one unmet state is that state;
//! - another phrase than the object's that names nothing known is left out as words of the
//!   action, except a household thing the object is moved into or onto when a skill relates the
//!   object to another thing (the paper's dictionary ablation keeps that one `D_GO`).

mod common;

use common::{changes, explained, recovered, triple};
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain chiropody_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types item cabinet - object bottle clippers - item spray - bottle)
  (:predicates
    (hand_free)
    (holding ?i - item)
    (bottle_full ?b - bottle)
    (cabinet_open ?c - cabinet)
    (stored_in ?i - item ?c - cabinet)
    (padlocked ?c - cabinet)
    (warming ?i - item)
    (powered ?i - item)
    (light_on)
    (whirlpool_running))
  (:action pick_up
    :parameters (?i - item)
    :precondition (hand_free)
    :effect (and (holding ?i) (not (hand_free))))
  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (not (holding ?i)) (hand_free)))
  (:action spray_skin
    :parameters (?s - spray)
    :precondition (and (holding ?s) (bottle_full ?s))
    :effect (not (bottle_full ?s)))
  (:action trim_nails
    :parameters (?c - clippers)
    :precondition (holding ?c)
    :effect (hand_free))
  (:action store_in
    :parameters (?i - item ?c - cabinet)
    :precondition (and (holding ?i) (cabinet_open ?c))
    :effect (and (stored_in ?i ?c) (hand_free) (not (holding ?i))))
  (:action give_to_patient
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (not (holding ?i)) (hand_free)))
  (:action fit_padlock
    :parameters (?c - cabinet)
    :precondition (not (padlocked ?c))
    :effect (padlocked ?c))
  (:action remove_padlock
    :parameters (?c - cabinet)
    :precondition (padlocked ?c)
    :effect (not (padlocked ?c)))
  (:action warm_item
    :parameters (?i - item)
    :precondition (hand_free)
    :effect (warming ?i))
  (:action stop_warming
    :parameters (?i - item)
    :precondition (warming ?i)
    :effect (not (warming ?i)))
  (:action power_off
    :parameters (?i - item)
    :precondition (powered ?i)
    :effect (not (powered ?i)))
  (:action lights_on
    :parameters ()
    :precondition (not (light_on))
    :effect (light_on))
  (:action start_whirlpool
    :parameters ()
    :precondition (not (whirlpool_running))
    :effect (whirlpool_running))
  (:action stop_whirlpool
    :parameters ()
    :precondition (whirlpool_running)
    :effect (not (whirlpool_running))))"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "chiropody_room",
  "domain": "chiropody_room.pddl",
  "object_database": [
    {"class": "antiseptic_spray", "type": "spray", "description": "antiseptic spray bottle"},
    {"class": "lotion_bottle", "type": "bottle", "description": "lotion bottle"},
    {"class": "nail_clippers", "type": "clippers", "description": "toenail clippers"},
    {"class": "towel", "type": "item", "description": "hand towel"},
    {"class": "supply_cabinet", "type": "cabinet", "description": "supply cabinet"},
    {"class": "towel_warmer", "type": "item", "description": "heated towel rail"}
  ],
  "world_model": {
    "instances": [
      {"id": "antiseptic_spray$1", "class": "antiseptic_spray"},
      {"id": "lotion_bottle$2", "class": "lotion_bottle"},
      {"id": "nail_clippers$3", "class": "nail_clippers"},
      {"id": "towel$4", "class": "towel"},
      {"id": "supply_cabinet$5", "class": "supply_cabinet"},
      {"id": "towel_warmer$6", "class": "towel_warmer"}
    ],
    "state": ["(hand_free)", "(bottle_full antiseptic_spray$1)", "(bottle_full lotion_bottle$2)",
      "(padlocked supply_cabinet$5)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("chiropody_room.json", SCENE_JSON, "chiropody_room.pddl", DOMAIN)
}

fn blocked(query: &str) -> (String, Option<String>, Vec<String>) {
    let e = reconcile_core::explain::explain(
        &scene(),
        query,
        &mut reconcile_core::lexical::LexicalOracle::new(),
        reconcile_core::explain::ExplainOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    (e.divergence.map_or("?".to_owned(), |d| d.code().to_owned()), e.blocked_action, e.unmet_preconditions)
}

#[test]
fn a_device_known_only_as_a_state_of_the_room_is_no_unknown_object() {
    for q in ["Turn the whirlpool off, please.", "why won't you stop the whirlpool"] {
        assert_eq!(
            blocked(q),
            ("D_SA".to_owned(), Some("(stop_whirlpool)".to_owned()), vec!["(whirlpool_running)".to_owned()]),
            "{q}"
        );
    }
    assert_eq!(explained(&scene(), "Could you put the whirlpool on?"), triple("FD", "-", "start_whirlpool"));
    // A verb that names none of the device's skills: the whirlpool is no object to pass.
    assert_eq!(explained(&scene(), "Pass me the whirlpool.").0, "D_GO");
    // The rebuttal's state is the room's own.
    let r = recovered(&scene(), "Turn the whirlpool off, please.", "It is running, I can hear it bubbling.");
    assert_eq!(changes(&r), ["+(whirlpool_running)"]);
}

#[test]
fn a_part_of_the_body_said_with_a_possessive_is_the_persons() {
    assert_eq!(
        explained(&scene(), "Trim my toenails with the clippers, would you?"),
        triple("D_SA", "nail_clippers", "trim_nails")
    );
    assert_eq!(
        explained(&scene(), "Can you spray my feet with the antiseptic?"),
        triple("D_SA", "antiseptic_spray", "spray_skin")
    );
    // Not said as the person's: "nail" of the clippers' name is the clippers.
    assert_eq!(explained(&scene(), "Fetch the nail clippers.").1, "nail_clippers");
}

#[test]
fn of_the_classes_a_phrase_fits_the_verb_picks_the_one_it_is_a_skill_of() {
    // Both are bottles; only the antiseptic sprays.
    assert_eq!(explained(&scene(), "Spray my heel with the bottle."), triple("D_SA", "antiseptic_spray", "spray_skin"));
    // Both can be picked up: the question stays.
    assert_eq!(common::asked(&scene(), "Pick up the bottle."), ["antiseptic_spray", "lotion_bottle"]);
}

#[test]
fn another_phrase_that_names_nothing_known_is_left_out() {
    // No skill wipes: not trained, and the sponge is no unknown object.
    assert_eq!(explained(&scene(), "Wipe the lotion bottle with a sponge."), triple("D_GA", "lotion_bottle", "-"));
    // A household thing the towel would be put into, when a skill puts items into things: an
    // object the robot does not know.
    assert_eq!(explained(&scene(), "Put the towel into the laundry basket.").0, "D_GO");
    // The object the question is about, unknown, is always `D_GO`.
    assert_eq!(explained(&scene(), "Wipe the sponge with the towel.").0, "D_GO");
}

#[test]
fn a_light_verb_names_no_skill_by_its_own_word() {
    assert_eq!(explained(&scene(), "Give the towel a wash, would you?"), triple("D_GA", "towel", "-"));
    // Said as the action itself, "give" names the skill.
    assert_eq!(explained(&scene(), "Give the towel to the patient.").2, "give_to_patient");
}

#[test]
fn a_skill_that_undoes_is_not_asked_for_unless_said() {
    assert_eq!(explained(&scene(), "Why isn't the towel warming?").2, "warm_item");
    assert_eq!(explained(&scene(), "Stop warming the towel.").2, "stop_warming");
}

#[test]
fn taking_a_thing_off_means_the_skill_that_undoes_it() {
    assert_eq!(
        explained(&scene(), "Take the padlock off the supply cabinet."),
        triple("FD", "supply_cabinet", "remove_padlock")
    );
    // Putting it on: the skill that fits it (blocked: it is on already).
    assert_eq!(
        explained(&scene(), "Put the padlock on the supply cabinet."),
        triple("D_SA", "supply_cabinet", "fit_padlock")
    );
}

#[test]
fn it_is_on_means_the_state_the_explanation_was_about() {
    // Not `(light_on)`, a state of the room whose name says "on".
    let r = recovered(&scene(), "Switch the towel warmer off.", "It's on! The little light is red.");
    assert_eq!(changes(&r), ["+(powered towel_warmer$6)"]);
    // "On" of the one unmet state, whose name does not say it.
    let r = recovered(&scene(), "Turn the whirlpool off, please.", "It's on, I can hear it.");
    assert_eq!(changes(&r), ["+(whirlpool_running)"]);
    let r = recovered(&scene(), "Switch the whirlpool on.", "It isn't on, it's silent.");
    assert_eq!(changes(&r), Vec::<String>::new(), "nothing to change: the robot already believes it is off");
}
