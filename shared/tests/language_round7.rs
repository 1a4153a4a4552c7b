//! The seventh round of the embedded matcher (issue 12), on a scene written for these tests and
//! nothing else: a potting shed whose domain names its skills in its own words (`kiln_up`,
//! `kiln_down`, `fountain_stop`, `lift_crate_lid`, `put_parasol_up`, `charge_radio`).
//!
//! Mechanisms, one test each:
//! - when no skill that takes the object is named, the one skill of the object's own that the
//!   query's other words name (a word of its name or of a state it makes true or false: "lift
//!   the lid off the crate" for `lift_crate_lid`), or that the phrasal verb's particle names
//!   when the skill has no verb of its own or one near the verb said ("pop the parasol up" for
//!   `put_parasol_up`), or, for a switch (one effect, a state of its object, no verb of its
//!   own), whose effect leaves the state as "on" or "off" says ("switch the kiln off" for
//!   `kiln_down`, whose state `warming` is a common verb that the older guess by the state
//!   leaves out), goes before a skill named by the verb that cannot take the object;
//! - the last word of a two-word symbol that is a household noun as well as a modifier is the
//!   symbol's head (`bench_light` is a light, not a bench), unless it is a colour.

mod common;

use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain potting_shed)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing surface kiln fountain crate parasol radio vent lamp - object)
  (:predicates
    (hand_empty)
    (carrying ?t - thing)
    (warming ?k - kiln)
    (flowing ?f - fountain)
    (lid_off ?c - crate)
    (parasol_open ?p - parasol)
    (charged ?r - radio)
    (vent_open ?v - vent))
  (:action pick_up
    :parameters (?t - thing)
    :precondition (hand_empty)
    :effect (and (carrying ?t) (not (hand_empty))))
  (:action kiln_up
    :parameters (?k - kiln)
    :precondition (not (warming ?k))
    :effect (warming ?k))
  (:action kiln_down
    :parameters (?k - kiln)
    :precondition (warming ?k)
    :effect (not (warming ?k)))
  (:action fountain_start
    :parameters (?f - fountain)
    :precondition (not (flowing ?f))
    :effect (flowing ?f))
  (:action fountain_stop
    :parameters (?f - fountain)
    :precondition (flowing ?f)
    :effect (not (flowing ?f)))
  (:action lift_crate_lid
    :parameters (?c - crate)
    :precondition (not (lid_off ?c))
    :effect (lid_off ?c))
  (:action put_crate_lid_back
    :parameters (?c - crate)
    :precondition (lid_off ?c)
    :effect (not (lid_off ?c)))
  (:action put_parasol_up
    :parameters (?p - parasol)
    :precondition (not (parasol_open ?p))
    :effect (parasol_open ?p))
  (:action fold_parasol
    :parameters (?p - parasol)
    :precondition (parasol_open ?p)
    :effect (not (parasol_open ?p)))
  (:action charge_radio
    :parameters (?r - radio)
    :precondition (not (charged ?r))
    :effect (charged ?r))
  (:action open_vent
    :parameters (?v - vent)
    :precondition (not (vent_open ?v))
    :effect (vent_open ?v)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "potting shed",
  "domain": "potting_shed.pddl",
  "object_database": [
    {"class": "trowel", "type": "thing", "description": "hand trowel"},
    {"class": "potting_bench", "type": "surface", "description": "potting bench"},
    {"class": "bench_light", "type": "lamp", "description": "LED work light"},
    {"class": "electric_kiln", "type": "kiln", "description": "pottery kiln"},
    {"class": "stone_fountain", "type": "fountain", "description": "garden fountain"},
    {"class": "seed_crate", "type": "crate", "description": "wooden seed crate"},
    {"class": "garden_parasol", "type": "parasol"},
    {"class": "transistor_radio", "type": "radio", "description": "pocket radio"},
    {"class": "roof_vent", "type": "vent"}
  ],
  "world_model": {
    "instances": [
      {"id": "trowel$1", "class": "trowel"},
      {"id": "electric_kiln$2", "class": "electric_kiln"},
      {"id": "stone_fountain$3", "class": "stone_fountain"},
      {"id": "seed_crate$4", "class": "seed_crate"},
      {"id": "garden_parasol$5", "class": "garden_parasol"},
      {"id": "transistor_radio$6", "class": "transistor_radio"},
      {"id": "roof_vent$7", "class": "roof_vent"},
      {"id": "potting_bench$8", "class": "potting_bench"},
      {"id": "bench_light$9", "class": "bench_light"}
    ],
    "state": ["(hand_empty)", "(warming electric_kiln$2)", "(flowing stone_fountain$3)", "(charged transistor_radio$6)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("potting_shed.json", SCENE_JSON, "potting_shed.pddl", DOMAIN)
}

/// The divergence, the class and the skill of the answer (`-` for none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

#[test]
fn switching_on_or_off_names_the_objects_own_switch() {
    let table: &[(&str, &str, &str, &str)] = &[
        ("Switch the kiln off, it's done.", "FD", "electric_kiln", "kiln_down"),
        ("Could you switch the pottery kiln off?", "FD", "electric_kiln", "kiln_down"),
        ("Turn the kiln off.", "FD", "electric_kiln", "kiln_down"),
    ];
    for (query, divergence, class, skill) in table {
        assert_eq!(explained(query), ((*divergence).into(), (*class).into(), (*skill).into()), "{query}");
    }
    // "On" is the other switch of the pair.
    assert_eq!(explained("Switch the kiln on.").2, "kiln_up");
    // A skill named by the verb that takes the object is kept.
    assert_eq!(explained("Can you stop the fountain?").2, "fountain_stop");
    // A skill with more than one effect is no switch: nothing switches the trowel off.
    let (d, c, _) = explained("Why won't you switch the trowel off?");
    assert_eq!((d.as_str(), c.as_str()), ("D_GA", "trowel"));
}

#[test]
fn a_word_of_the_skills_name_picks_the_objects_own_skill() {
    assert_eq!(
        explained("Lift the lid off the seed crate."),
        ("FD".into(), "seed_crate".into(), "lift_crate_lid".into())
    );
    // The verb still names a skill of the thing it takes.
    assert_eq!(explained("Open the roof vent."), ("FD".into(), "roof_vent".into(), "open_vent".into()));
    // No word of a skill of the crate's is said: nothing is chosen for it.
    let (d, c, _) = explained("Why can't you paint the seed crate?");
    assert_eq!((d.as_str(), c.as_str()), ("D_GA", "seed_crate"));
}

#[test]
fn a_particle_names_a_skill_whose_verb_is_near_the_verb_said() {
    assert_eq!(
        explained("Pop the parasol up for me, it's hot."),
        ("FD".into(), "garden_parasol".into(), "put_parasol_up".into())
    );
    // Winding is no putting: the particle alone does not name `put_parasol_up`.
    assert_ne!(explained("Wind the parasol up.").2, "put_parasol_up");
}

#[test]
fn the_last_word_of_a_symbol_that_is_a_noun_is_its_head() {
    // `bench_light` is a light: "the bench" is the potting bench, not a question.
    let (d, c, _) = explained("Why can't you pick up the bench?");
    assert_eq!((d.as_str(), c.as_str()), ("D_GA", "potting_bench"));
    let (_, c, _) = explained("Why can't you pick up the bench light?");
    assert_eq!(c, "bench_light");
}
