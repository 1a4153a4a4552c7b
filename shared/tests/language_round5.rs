//! The fifth round of the embedded matcher (issue 12), on a scene written for these tests and
//! nothing else: a boathouse whose domain calls its skills `torch_on`, `torch_off`, `swap_cell`,
//! `open_vent`, `fit_cover`, `play_wireless`, `start`, `lantern_up`, `lantern_down` and
//! `lift`.
//!
//! Mechanisms, one test each:
//! - a rebuttal about a thing the robot does not know that is a part of the thing explained,
//!   named by a word of an unmet precondition's predicate ("the spare cell's in" for an unmet
//!   `(cell_in ?t)`), grounds that precondition;
//! - "there is (no) X on it" in a rebuttal is a state of the thing explained, said by the
//!   thing's name and the preposition (`(cover_on ?h)`);
//! - "the aerial's up" (the possessive `'s` dropped by the tokeniser): a noun phrase, then a
//!   state word or particle at the end or before a place, is a claim;
//! - a brand's run-together name said alone ("the Duskbeam") names the class whose symbol has it
//!   (`duskbeam_torch`);
//! - "turn it on" may mean a skill that makes a plain state true even when the skill's name has
//!   a particle of its own that is no value of on and off (`lantern_up`), before a skill that
//!   cannot take the thing (`start`);
//! - where a known thing is taken from ("off the shelf"), when the robot knows no such place,
//!   only says where it is: the thing stays known; an unknown place it is put on stays unknown;
//! - "switch it on" is the phrasal verb, not "switch" (to swap): the bare verb does not name a
//!   skill named by a verb and an object of its own (`swap_cell`) that the person did not say.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain boathouse)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing torch vent wireless lantern - object)
  (:predicates
    (hand_empty)
    (carrying ?t - thing)
    (glowing ?l - torch)
    (cell_in ?l - torch)
    (cover_on ?h - vent)
    (vent_open ?h - vent)
    (aerial_up ?w - wireless)
    (sounding ?w - wireless)
    (radiant ?n - lantern))
  (:action lift
    :parameters (?t - thing)
    :precondition (hand_empty)
    :effect (and (carrying ?t) (not (hand_empty))))
  (:action torch_on
    :parameters (?l - torch)
    :precondition (and (not (glowing ?l)) (cell_in ?l))
    :effect (glowing ?l))
  (:action torch_off
    :parameters (?l - torch)
    :precondition (glowing ?l)
    :effect (not (glowing ?l)))
  (:action swap_cell
    :parameters (?l - torch)
    :precondition (not (cell_in ?l))
    :effect (cell_in ?l))
  (:action open_vent
    :parameters (?h - vent)
    :precondition (and (not (vent_open ?h)) (not (cover_on ?h)))
    :effect (vent_open ?h))
  (:action fit_cover
    :parameters (?h - vent)
    :precondition (not (cover_on ?h))
    :effect (cover_on ?h))
  (:action lantern_up
    :parameters (?n - lantern)
    :precondition (not (radiant ?n))
    :effect (radiant ?n))
  (:action lantern_down
    :parameters (?n - lantern)
    :precondition (radiant ?n)
    :effect (not (radiant ?n)))
  (:action start
    :parameters (?w - wireless)
    :precondition (aerial_up ?w)
    :effect (sounding ?w))
  (:action play_wireless
    :parameters (?w - wireless)
    :precondition (aerial_up ?w)
    :effect (sounding ?w)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "boathouse",
  "domain": "boathouse.pddl",
  "object_database": [
    {"class": "duskbeam_torch", "type": "torch"},
    {"class": "roof_vent", "type": "vent", "description": "roof vent"},
    {"class": "old_wireless", "type": "wireless", "description": "valve wireless set"},
    {"class": "rowlock", "type": "thing", "description": "brass rowlock"},
    {"class": "bailer", "type": "thing", "description": "plastic bailer"},
    {"class": "storm_lantern", "type": "lantern", "description": "storm lantern"}
  ],
  "world_model": {
    "instances": [
      {"id": "duskbeam_torch$1", "class": "duskbeam_torch"},
      {"id": "roof_vent$2", "class": "roof_vent"},
      {"id": "old_wireless$3", "class": "old_wireless"},
      {"id": "rowlock$4", "class": "rowlock"},
      {"id": "bailer$5", "class": "bailer"},
      {"id": "storm_lantern$6", "class": "storm_lantern"}
    ],
    "state": ["(hand_empty)", "(cover_on roof_vent$2)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("boathouse.json", SCENE_JSON, "boathouse.pddl", DOMAIN)
}

/// The divergence, the class and the skill of the answer (`-` for none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

/// The recovery's state changes as `+literal` / `-literal`.
fn recovered(query: &str, rebuttal: &str) -> Vec<String> {
    common::changes(&recover(&scene(), query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default()).unwrap())
}

#[test]
fn an_unknown_part_named_by_an_unmet_state_is_that_state() {
    // No cell is an object of the scene; the torch's unmet `(cell_in ...)` names it.
    assert_eq!(
        recovered("Why won't you switch the Duskbeam on?", "The spare cell is in, I fitted it this morning."),
        vec!["+(cell_in duskbeam_torch$1)"]
    );
    // A part the unmet states do not name is still refused.
    assert!(recovered("Why won't you switch the Duskbeam on?", "The strap is in.").is_empty());
}

#[test]
fn there_is_a_thing_on_it_is_a_state_of_the_thing_explained() {
    assert_eq!(
        recovered("Why can't you open the roof vent?", "There isn't a cover on it, I took it off."),
        vec!["-(cover_on roof_vent$2)"]
    );
    // Words that say when, after the pronoun, change nothing.
    assert_eq!(
        recovered("Why can't you open the roof vent?", "There's no cover on it now, honestly."),
        vec!["-(cover_on roof_vent$2)"]
    );
}

#[test]
fn a_noun_then_a_state_word_is_a_claim_without_a_linking_verb() {
    assert_eq!(
        recovered("Play the old wireless.", "The aerial's up, I raised it."),
        vec!["+(aerial_up old_wireless$3)"]
    );
    assert_eq!(
        recovered("Why won't you switch the Duskbeam on?", "The spare cell's in at the base."),
        vec!["+(cell_in duskbeam_torch$1)"]
    );
}

#[test]
fn a_run_together_brand_said_alone_names_its_class() {
    assert_eq!(explained("Pass me the Duskbeam.").1, "duskbeam_torch");
}

#[test]
fn switch_on_is_not_switch_for_a_skill_with_an_object_of_its_own() {
    // The torch has no cell: switching it on is blocked, swapping the cell is not what was asked.
    assert_eq!(
        explained("Why won't you switch the torch on?"),
        ("D_SA".into(), "duskbeam_torch".into(), "torch_on".into())
    );
    assert_eq!(
        explained("Why won't you switch the Duskbeam on?"),
        ("D_SA".into(), "duskbeam_torch".into(), "torch_on".into())
    );
}

#[test]
fn an_unknown_place_a_thing_is_taken_from_leaves_it_known() {
    assert_eq!(
        explained("Why can't you lift the bailer off the shelf?"),
        ("FD".into(), "bailer".into(), "lift".into())
    );
    assert_eq!(explained("Lift the bailer onto the shelf.").0, "D_GO");
}

#[test]
fn turn_on_may_mean_a_skill_with_another_particle_that_makes_a_state() {
    assert_eq!(
        explained("Why won't you turn the storm lantern on?"),
        ("FD".into(), "storm_lantern".into(), "lantern_up".into())
    );
    assert_eq!(explained("Switch the lantern off.").2, "lantern_down");
}
