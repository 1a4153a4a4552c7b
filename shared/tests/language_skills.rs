//! Skills named in a room's own words, on a scene written for these tests and nothing else: a den
//! whose domain calls its skills `shine_on`, `wake_display`, `pump_air`, `idle_down`, `latch`
//! and `give_over`, beside a plain `switch_on` for the heater only.
//!
//! Mechanisms: a skill is also described by what it changes (its PDDL effects), so "blow up the
//! balloon" finds the skill that makes `(inflated ?b)` and "put the television on standby" the one
//! that makes `(on_standby ?t)`; the skills offered are first those that take the object, so
//! "switch the lantern on" is not the heater's `switch_on`; a skill of the room's own verb with a
//! state particle (`shine_on`) is named by any phrasal verb with that particle; a switch that
//! changes one state of one thing and nothing else is the guess for "turn it on" when no skill
//! is named; a phrase other than the object's that names nothing known ("to Grandma") is left
//! out rather than making the object unknown; and a verb read as an object ("latch") goes back
//! to the action.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::{LexicalOracle, RESULT_PREFIX, result_descriptions};
use reconcile_core::pddl::parse_domain;
use reconcile_core::scene::{Scene, load_scene};

const DOMAIN: &str = r#"(define (domain den)
  (:requirements :strips :typing :negative-preconditions)
  (:types item lantern heater monitor balloon window desk tv - object)
  (:predicates
    (free_hand)
    (gripping ?i - item)
    (resting_on ?i - item ?d - desk)
    (beaming ?l - lantern)
    (warm ?h - heater)
    (plugged ?m - monitor)
    (awake ?m - monitor)
    (inflated ?b - balloon)
    (latched ?w - window)
    (on_standby ?t - tv))
  (:action grip
    :parameters (?i - item)
    :precondition (free_hand)
    :effect (and (gripping ?i) (not (free_hand))))
  (:action give_over
    :parameters (?i - item)
    :precondition (gripping ?i)
    :effect (and (free_hand) (not (gripping ?i))))
  (:action set_on
    :parameters (?i - item ?d - desk)
    :precondition (gripping ?i)
    :effect (and (resting_on ?i ?d) (free_hand) (not (gripping ?i))))
  (:action switch_on
    :parameters (?h - heater)
    :precondition (not (warm ?h))
    :effect (warm ?h))
  (:action shine_on
    :parameters (?l - lantern)
    :precondition (not (beaming ?l))
    :effect (beaming ?l))
  (:action shine_off
    :parameters (?l - lantern)
    :precondition (beaming ?l)
    :effect (not (beaming ?l)))
  (:action wake_display
    :parameters (?m - monitor)
    :precondition (and (plugged ?m) (not (awake ?m)))
    :effect (awake ?m))
  (:action pump_air
    :parameters (?b - balloon)
    :precondition (and (free_hand) (not (inflated ?b)))
    :effect (inflated ?b))
  (:action latch
    :parameters (?w - window)
    :precondition (and (free_hand) (not (latched ?w)))
    :effect (latched ?w))
  (:action idle_down
    :parameters (?t - tv)
    :precondition (not (on_standby ?t))
    :effect (on_standby ?t)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "den",
  "domain": "den.pddl",
  "object_database": [
    {"class": "mug", "type": "item", "description": "enamel mug"},
    {"class": "notebook", "type": "item", "description": "spiral notebook"},
    {"class": "desk", "type": "desk", "description": "writing desk"},
    {"class": "paper_lantern", "type": "lantern", "description": "paper lantern"},
    {"class": "oil_heater", "type": "heater", "description": "oil-filled heater"},
    {"class": "monitor", "type": "monitor", "description": "computer monitor"},
    {"class": "party_balloon", "type": "balloon", "description": "party balloon"},
    {"class": "sash_window", "type": "window", "description": "sash window"},
    {"class": "television", "type": "tv", "description": "television"}
  ],
  "world_model": {
    "instances": [
      {"id": "mug$1", "class": "mug"},
      {"id": "notebook$2", "class": "notebook"},
      {"id": "desk$3", "class": "desk"},
      {"id": "paper_lantern$4", "class": "paper_lantern"},
      {"id": "oil_heater$5", "class": "oil_heater"},
      {"id": "monitor$6", "class": "monitor"},
      {"id": "party_balloon$7", "class": "party_balloon"},
      {"id": "sash_window$8", "class": "sash_window"},
      {"id": "television$9", "class": "television"}
    ],
    "state": ["(gripping notebook$2)"]
  }
}"#;

fn scene() -> Scene {
    let mut read = |file: &str| if file == "den.pddl" { Ok(DOMAIN.to_owned()) } else { Err(format!("no {file}")) };
    load_scene("den.json", SCENE_JSON, &mut read).unwrap()
}

/// Each query gives the divergence, the class and the instance (`-` for none), and the skill
/// of the answer (`-` for none).
fn check_explain(rows: &[(&str, &str, &str, &str, &str)]) {
    let scene = scene();
    let mut failures = Vec::new();
    for (query, divergence, class, instance, action) in rows {
        let e = explain(&scene, query, &mut LexicalOracle::new(), ExplainOptions::default()).unwrap();
        let got = (
            e.divergence.map_or("?".to_owned(), |d| d.code().to_owned()),
            e.object_class.clone().unwrap_or("-".into()),
            e.object_instance.clone().unwrap_or("-".into()),
            e.action.clone().unwrap_or("-".into()),
        );
        if (got.0.as_str(), got.1.as_str(), got.2.as_str(), got.3.as_str()) != (*divergence, *class, *instance, *action)
        {
            failures.push(format!("{query:?}: got {got:?}, want {divergence} {class} {instance} {action}"));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn effects_describe_what_a_skill_changes() {
    let domain = parse_domain(DOMAIN).unwrap();
    let of = |name: &str| result_descriptions(domain.actions.iter().find(|a| a.name == name).unwrap());
    let p = RESULT_PREFIX;
    assert_eq!(of("set_on"), vec![format!("{p}resting on"), format!("{p}not gripping")]);
    // A switch changes one state of one thing and nothing else.
    assert_eq!(of("pump_air"), vec![format!("{p}only inflated")]);
    assert_eq!(of("shine_off"), vec![format!("{p}only not beaming")]);
    // The hand's own state is no parameter's.
    assert_eq!(of("grip"), vec![format!("{p}gripping")]);
}

#[test]
fn skills_found_by_their_result() {
    check_explain(&[
        ("Why can't you blow up the balloon?", "D_SA", "party_balloon", "party_balloon$7", "pump_air"),
        ("How come you won't inflate the party balloon?", "D_SA", "party_balloon", "party_balloon$7", "pump_air"),
        ("Why won't you put the television on standby?", "FD", "television", "television$9", "idle_down"),
    ]);
}

#[test]
fn skills_that_take_the_object_come_first() {
    check_explain(&[
        // `switch_on` is the heater's: the lantern has `shine_on`, named by its particle.
        ("Why won't you switch the lantern on?", "FD", "paper_lantern", "paper_lantern$4", "shine_on"),
        ("Why can't you turn the paper lantern off?", "D_SA", "paper_lantern", "paper_lantern$4", "shine_off"),
        ("Why can't you switch the heater on?", "FD", "oil_heater", "oil_heater$5", "switch_on"),
        // A switch of one state, guessed for "turn it on" when no skill is named.
        ("Why can't you turn on the monitor?", "D_SA", "monitor", "monitor$6", "wake_display"),
        // Nothing the notebook takes is folding, and the guess is only for switching.
        ("Why won't you fold the notebook?", "D_GA", "notebook", "notebook$2", "-"),
    ]);
}

#[test]
fn phrases_that_name_no_object() {
    check_explain(&[
        // A person is no unknown object; the object the question is about still is.
        ("Why can't you give the notebook to Grandma?", "FD", "notebook", "notebook$2", "give_over"),
        ("Why can't you hand the ukulele to Grandma?", "D_GO", "-", "-", "-"),
        // A verb the reader took for an object goes back to the action.
        ("Why can't you latch the sash window?", "D_SA", "sash_window", "sash_window$8", "latch"),
    ]);
}
