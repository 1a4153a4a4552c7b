//! The eighth round of the rebuttal reader, on a workshop written for these tests and nothing
//! else: a bandsaw with a dust bag on the mains, a chained tool cabinet, a kiln with a safety
//! lock and a firing pattern, an air compressor and a pen plotter.
//!
//! Mechanisms, one test each:
//! - a rebuttal answers the explanation: when a claim is about an unmet precondition the robot
//!   just named, the other clauses are evidence and add no states of their own; with no such
//!   claim, every grounded claim still counts;
//! - a state named by a noun: the claim's thing names a word of a predicate ("the mains" of
//!   `mains_live`, "the chain" of `chained`, "the configuration" of `config_locked`) and its
//!   state only says whether it holds ("on", "off", "plugged in", "taken off", the predicate's
//!   other word), with the right polarity;
//! - "the configuration's not locked": a word a negation denies after a noun (one the household
//!   vocabulary lacks too) is the noun's state;
//!   "there's a hose on the compressor": a thing on another is a state of the other;
//! - a state of two values that deny each other, which the reader says by the positive one
//!   ("the cover's off" is "not on"), names a predicate named by the other value (`cover_off`)
//!   when only that reading answers the explanation;
//! - safety: a state of nothing the domain has, or a word that says no polarity, changes nothing
//!   and is refused with a reason.

mod common;

use reconcile_core::recover::Recovered;
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain workshop)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing saw cabinet kiln compressor plotter - object)
  (:predicates
    (hand_empty)
    (holding ?t - thing)
    (mains_live)
    (dust_bag ?s - saw)
    (saw_running ?s - saw)
    (chained ?c - cabinet)
    (cabinet_open ?c - cabinet)
    (safety_lock ?k - kiln)
    (cover_off ?k - kiln)
    (pattern_set ?k - kiln)
    (firing ?k - kiln)
    (compressor_powered ?c - compressor)
    (hose_fitted ?c - compressor)
    (pumping ?c - compressor)
    (config_locked ?p - plotter)
    (plotting ?p - plotter))
  (:action pick_up
    :parameters (?t - thing)
    :precondition (hand_empty)
    :effect (and (holding ?t) (not (hand_empty))))
  (:action start_saw
    :parameters (?s - saw)
    :precondition (and (mains_live) (dust_bag ?s) (not (saw_running ?s)))
    :effect (saw_running ?s))
  (:action open_cabinet
    :parameters (?c - cabinet)
    :precondition (and (not (chained ?c)) (not (cabinet_open ?c)))
    :effect (cabinet_open ?c))
  (:action fire_kiln
    :parameters (?k - kiln)
    :precondition (and (not (safety_lock ?k)) (cover_off ?k) (not (firing ?k)))
    :effect (firing ?k))
  (:action reset_kiln
    :parameters (?k - kiln)
    :precondition (not (pattern_set ?k))
    :effect (pattern_set ?k))
  (:action start_compressor
    :parameters (?c - compressor)
    :precondition (and (compressor_powered ?c) (hose_fitted ?c) (not (pumping ?c)))
    :effect (pumping ?c))
  (:action start_plot
    :parameters (?p - plotter)
    :precondition (and (not (config_locked ?p)) (not (plotting ?p)))
    :effect (plotting ?p)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "workshop",
  "domain": "workshop.pddl",
  "object_database": [
    {"class": "chisel", "type": "thing", "description": "wood chisel"},
    {"class": "bandsaw", "type": "saw", "description": "bench bandsaw"},
    {"class": "metal_cabinet", "type": "cabinet", "description": "tool cabinet"},
    {"class": "pottery_kiln", "type": "kiln", "description": "pottery kiln"},
    {"class": "air_compressor", "type": "compressor", "description": "air compressor"},
    {"class": "pen_plotter", "type": "plotter", "description": "pen plotter"}
  ],
  "world_model": {
    "instances": [
      {"id": "chisel$1", "class": "chisel"},
      {"id": "bandsaw$2", "class": "bandsaw"},
      {"id": "metal_cabinet$3", "class": "metal_cabinet"},
      {"id": "pottery_kiln$4", "class": "pottery_kiln"},
      {"id": "air_compressor$5", "class": "air_compressor"},
      {"id": "pen_plotter$6", "class": "pen_plotter"}
    ],
    "state": ["(hand_empty)", "(chained metal_cabinet$3)", "(safety_lock pottery_kiln$4)",
              "(pattern_set pottery_kiln$4)", "(config_locked pen_plotter$6)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("workshop.json", SCENE_JSON, "workshop.pddl", DOMAIN)
}

fn recovered(query: &str, rebuttal: &str) -> Recovered {
    common::recovered(&scene(), query, rebuttal)
}

/// Each row: query, rebuttal, the state changes wanted.
fn check(rows: &[(&str, &str, &[&str])]) {
    common::check_changes(&scene(), rows);
}

const SAW: &str = "Why can't you start the bandsaw?";
const CABINET: &str = "Why won't you open the tool cabinet?";
const KILN: &str = "Why won't you fire the kiln?";
const RESET: &str = "Why can't you reset the kiln?";
const COMPRESSOR: &str = "Why won't you start the compressor?";
const PLOTTER: &str = "Why can't you start the plotter?";

#[test]
fn a_rebuttal_answers_the_explanation() {
    check(&[
        // The second clause is the person's evidence: the cabinet is no precondition named.
        (SAW, "The mains are on, the cabinet is open.", &["+(mains_live)"]),
        (CABINET, "The chain isn't on, I pulled the cabinet door open with it.", &["-(chained metal_cabinet$3)"]),
        // No claim is about the named preconditions: the others still count.
        (SAW, "The cabinet is open.", &["+(cabinet_open metal_cabinet$3)"]),
    ]);
}

#[test]
fn a_state_named_by_a_noun() {
    check(&[
        // A state of the world, named by a word of the predicate that is not the state said.
        (SAW, "The mains are on, I checked the fuse box.", &["+(mains_live)"]),
        (SAW, "The dust bag's on, I fitted it this morning.", &["+(dust_bag bandsaw$2)"]),
        // "Off", "isn't on", "taken off": the named state does not hold.
        (CABINET, "The chain isn't on.", &["-(chained metal_cabinet$3)"]),
        (CABINET, "I've taken the chain off.", &["-(chained metal_cabinet$3)"]),
        (KILN, "The safety lock's off.", &["-(safety_lock pottery_kiln$4)"]),
        // The thing itself names the state; "plugged in" says it holds.
        (COMPRESSOR, "The compressor is plugged in.", &["+(compressor_powered air_compressor$5)"]),
        // A name's word clipped from the word said, and the predicate's other word as the state.
        (PLOTTER, "The configuration is not locked.", &["-(config_locked pen_plotter$6)"]),
    ]);
}

#[test]
fn a_negated_word_and_a_thing_on_another_are_states() {
    check(&[
        (RESET, "The pattern's not set.", &["-(pattern_set pottery_kiln$4)"]),
        (PLOTTER, "The configuration's not locked.", &["-(config_locked pen_plotter$6)"]),
        (COMPRESSOR, "There's a hose on the compressor.", &["+(hose_fitted air_compressor$5)"]),
    ]);
}

#[test]
fn a_state_said_by_the_other_value() {
    check(&[
        (KILN, "The cover's already off.", &["+(cover_off pottery_kiln$4)"]),
        (KILN, "The cover is not on.", &["+(cover_off pottery_kiln$4)"]),
        // Said as a predicate's own value, the state is read as said.
        (CABINET, "The chain isn't off.", &[]),
    ]);
}

#[test]
fn the_polarity_is_kept_and_nothing_is_made_up() {
    // What the robot already believes changes nothing.
    check(&[
        (SAW, "The dust bag's off.", &[]),
        (CABINET, "The chain is on.", &[]),
        // A word that says neither on nor off of the named state, and a thing the domain has no
        // state for, change nothing.
        (CABINET, "The chain is rusty.", &[]),
        (SAW, "The flux capacitor is on.", &[]),
    ]);
    let refused = [(SAW, "The flux capacitor is on."), (CABINET, "The chain is rusty.")];
    for (query, rebuttal) in refused {
        let r = recovered(query, rebuttal);
        assert!(!r.report.recovery.accepted, "{rebuttal}");
        assert!(r.report.recovery.refusal.as_deref().is_some_and(|s| !s.is_empty()), "{rebuttal}: no reason");
    }
}
