//! How people talk, on a scene none of the matcher's data was written for: a utility room with
//! its own domain (phrasal skills such as `turn_on`, `hang_up`, `pull_open`, `push_shut`; only
//! `powered` and `locked` as states of power and locking). Question frames, particles split from
//! their verb, light verbs, verb plus result, trailing sentences, part names, typos, and
//! rebuttals with pronouns, parts, evidence clauses and negated states of either polarity.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain laundry)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item furniture appliance - object
    garment supply - item
    shelf rail - furniture
    machine iron - appliance)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?f - furniture)
    (in ?i - item ?m - machine)
    (open ?m - machine)
    (locked ?m - machine)
    (plugged_in ?a - appliance)
    (powered ?a - appliance)
    (folded ?g - garment))
  (:action pick_up
    :parameters (?i - item ?f - furniture)
    :precondition (and (hand_empty) (on ?i ?f))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?f))))
  (:action take_out
    :parameters (?i - item ?m - machine)
    :precondition (and (hand_empty) (open ?m) (in ?i ?m))
    :effect (and (holding ?i) (not (hand_empty)) (not (in ?i ?m))))
  (:action hang_up
    :parameters (?g - garment ?r - rail)
    :precondition (holding ?g)
    :effect (and (on ?g ?r) (hand_empty) (not (holding ?g))))
  (:action put_away
    :parameters (?s - supply ?f - shelf)
    :precondition (holding ?s)
    :effect (and (on ?s ?f) (hand_empty) (not (holding ?s))))
  (:action pull_open
    :parameters (?m - machine)
    :precondition (and (hand_empty) (not (open ?m)) (not (locked ?m)))
    :effect (open ?m))
  (:action push_shut
    :parameters (?m - machine)
    :precondition (and (hand_empty) (open ?m))
    :effect (not (open ?m)))
  (:action plug_in
    :parameters (?a - appliance)
    :precondition (and (hand_empty) (not (plugged_in ?a)))
    :effect (plugged_in ?a))
  (:action turn_on
    :parameters (?a - appliance)
    :precondition (and (plugged_in ?a) (not (powered ?a)))
    :effect (powered ?a))
  (:action turn_off
    :parameters (?a - appliance)
    :precondition (powered ?a)
    :effect (not (powered ?a)))
  (:action fold
    :parameters (?g - garment)
    :precondition (holding ?g)
    :effect (folded ?g))
  (:action hand_over
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i)))))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "utility room",
  "domain": "laundry.pddl",
  "object_database": [
    {"class": "jumper", "type": "garment", "description": "woollen jumper"},
    {"class": "shirt_white", "type": "garment", "description": "white cotton shirt"},
    {"class": "tea_towel", "type": "garment", "description": "striped tea towel"},
    {"class": "peg_bag", "type": "supply", "description": "bag of clothes pegs"},
    {"class": "fabric_softener", "type": "supply", "description": "bottle of fabric softener"},
    {"class": "washing_machine", "type": "machine", "description": "front-loading washing machine"},
    {"class": "tumble_dryer", "type": "machine", "description": "tumble dryer"},
    {"class": "steam_iron", "type": "iron", "description": "steam iron"},
    {"class": "laundry_shelf", "type": "shelf", "description": "shelf above the sink"},
    {"class": "ikea_mulig", "type": "rail"}
  ],
  "dictionary": {"ikea_mulig": "clothes rack"},
  "world_model": {
    "instances": [
      {"id": "jumper$1", "class": "jumper"},
      {"id": "shirt_white$2", "class": "shirt_white"},
      {"id": "tea_towel$3", "class": "tea_towel"},
      {"id": "peg_bag$4", "class": "peg_bag"},
      {"id": "washing_machine$5", "class": "washing_machine"},
      {"id": "tumble_dryer$6", "class": "tumble_dryer"},
      {"id": "laundry_shelf$7", "class": "laundry_shelf"},
      {"id": "steam_iron$8", "class": "steam_iron"},
      {"id": "ikea_mulig$9", "class": "ikea_mulig"}
    ],
    "state": [
      "(hand_empty)",
      "(in jumper$1 washing_machine$5)",
      "(on shirt_white$2 laundry_shelf$7)",
      "(in tea_towel$3 tumble_dryer$6)",
      "(locked tumble_dryer$6)",
      "(on peg_bag$4 laundry_shelf$7)",
      "(plugged_in washing_machine$5)",
      "(powered washing_machine$5)"
    ]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("utility.json", SCENE_JSON, "laundry.pddl", DOMAIN)
}

/// Each query gives the divergence (`?` for a question back), the class and the instance (`-`
/// for none).
fn check_explain(rows: &[(&str, &str, &str, &str)]) {
    let scene = scene();
    let mut failures = Vec::new();
    for (query, divergence, class, instance) in rows {
        let e = explain(&scene, query, &mut LexicalOracle::new(), ExplainOptions::default()).unwrap();
        let got = (
            e.divergence.map_or("?".to_owned(), |d| d.code().to_owned()),
            e.object_class.clone().unwrap_or("-".into()),
            e.object_instance.clone().unwrap_or("-".into()),
        );
        if (got.0.as_str(), got.1.as_str(), got.2.as_str()) != (*divergence, *class, *instance) {
            failures.push(format!("{query:?}: got {got:?}, want {divergence} {class} {instance} ({})", e.explanation));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn question_frames_and_statements() {
    check_explain(&[
        ("What's keeping you from getting my jumper out of the washing machine?", "D_SA", "jumper", "jumper$1"),
        ("what stops you from folding the white shirt", "D_SA", "shirt_white", "shirt_white$2"),
        ("Any chance you could take the white shirt off the shelf?", "FD", "shirt_white", "shirt_white$2"),
        (
            "Is there a reason you won't pull the dryer open? It's full of towels.",
            "D_SA",
            "tumble_dryer",
            "tumble_dryer$6",
        ),
        ("You never switch the iron on.", "D_SA", "steam_iron", "steam_iron$8"),
        ("you didn't plug the iron in", "FD", "steam_iron", "steam_iron$8"),
        ("I need the shirt, why won't you hand it to me?", "D_SA", "shirt_white", "shirt_white$2"),
        ("Where's the fabric softener? Can't you pass it over?", "D_SO", "fabric_softener", "-"),
        ("wy cant u hand me the shirt", "D_SA", "shirt_white", "shirt_white$2"),
    ]);
}

#[test]
fn particles_results_and_light_verbs() {
    check_explain(&[
        // The particle after the object, and a trailing amount or time.
        ("Why won't you turn the washing machine off for a minute?", "FD", "washing_machine", "washing_machine$5"),
        ("can you switch the washer off at 5", "FD", "washing_machine", "washing_machine$5"),
        ("why won't you hang the tea towel back up on the rack", "D_SA", "tea_towel", "tea_towel$3"),
        // A verb with its result: `pull_open` by "open", `push_shut` by "shut" and "close".
        ("why can't you prop the dryer open", "D_SA", "tumble_dryer", "tumble_dryer$6"),
        ("why can't you close the washing machine", "D_SA", "washing_machine", "washing_machine$5"),
        // An unknown verb of putting with the skill's particle.
        ("Could you pop the iron on?", "D_SA", "steam_iron", "steam_iron$8"),
        // Light verbs: the noun is the action, known or not.
        ("Why can't you give the shirt a fold?", "D_SA", "shirt_white", "shirt_white$2"),
        ("why won't you give my jumper a spin", "D_GA", "jumper", "jumper$1"),
        ("Why can't you iron my white shirt?", "D_GA", "shirt_white", "shirt_white$2"),
    ]);
}

#[test]
fn names_a_person_would_say() {
    check_explain(&[
        // What a description says a thing holds names it; a head a compound ends in names it.
        ("why can't you put the pegs away", "D_SA", "peg_bag", "peg_bag$4"),
        ("why can't you open the dryer", "D_SA", "tumble_dryer", "tumble_dryer$6"),
        ("why won't you hang the tea towel on the Mulig", "D_SA", "tea_towel", "tea_towel$3"),
        // Another kind of the same head is not this one.
        ("why won't you pass me the bath towel", "D_GO", "-", "-"),
        ("why can't you take the shirt off the shelf above the sink", "FD", "shirt_white", "shirt_white$2"),
    ]);
}

/// Each rebuttal after its query changes the state by at least these literals (`+` added,
/// `-` deleted).
fn check_recover(rows: &[(&str, &str, &[&str])]) {
    let scene = scene();
    let mut failures = Vec::new();
    for (query, rebuttal, want) in rows {
        let r = recover(&scene, query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default()).unwrap();
        let got = common::changes(&r);
        if !r.report.recovery.accepted || want.iter().any(|w| !got.iter().any(|g| g == w)) {
            failures
                .push(format!("{query:?} / {rebuttal:?}: got {got:?} {:?}, want {want:?}", r.report.recovery.refusal));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn rebuttals() {
    check_recover(&[
        // A negated state the domain names by its opposite: only `powered` exists.
        (
            "Why won't you turn the iron off?",
            "The iron isn't switched off, I can see the little light.",
            &["+(powered steam_iron$8)"],
        ),
        ("Why won't you turn the iron off?", "It is on!", &["+(powered steam_iron$8)"]),
        // A negated state the domain names as such: only `locked` exists.
        (
            "Why won't you pull the dryer open?",
            "It's not locked, I took the child lock off.",
            &["-(locked tumble_dryer$6)"],
        ),
        ("Why won't you pull the dryer open?", "I unlocked it an hour ago.", &["-(locked tumble_dryer$6)"]),
        // A part for the whole.
        (
            "What's stopping you from getting the jumper out of the washing machine?",
            "The door's open, I opened it myself.",
            &["+(open washing_machine$5)"],
        ),
        // Pronouns and "that one".
        (
            "Is there a reason you won't fold the shirt?",
            "You're already holding that one.",
            &["+(holding shirt_white$2)", "-(hand_empty)"],
        ),
        ("Why won't you switch the iron on?", "I've plugged it back in.", &["+(plugged_in steam_iron$8)"]),
    ]);
}
