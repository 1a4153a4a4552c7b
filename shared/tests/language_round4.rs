//! The fourth round of the embedded matcher (issue 12), on a scene written for these tests and
//! nothing else: a conservatory whose domain calls its skills `lamp_up`, `lamp_down`, `stash`,
//! `unpack`, `close_up`, `tune_in` and `serve`.
//!
//! Mechanisms, one test each:
//! - clauses: a sentence is read clause by clause (commas, dashes), and the clause put to the
//!   robot gives the action ("It's gloomy in here, *can you switch the lamp on*"), not one where
//!   the person says what they do ("*I'm looking for* the watering can"), whose "verb" is no
//!   verb ("it's *gloomy*") or which describes a thing ("the lamp is *blinding*"); "you to"
//!   before a verb starts the action asked for ("I asked you to ..."), and so does "to" after
//!   a word that is no verb ("why is it so hard to ..."); "so I can ..." is the
//!   purpose; adverbs such as "yet" end a phrase; an object pronoun makes the word before it
//!   the verb ("switch it off");
//! - a skill whose one effect is a state named by a value of a two-valued dimension
//!   (`(lamp_lit_on ?l)`) is named by a phrasal verb with that value's particle ("switch it
//!   off");
//! - a part ("the cabinet doors", "the door of the cabinet") stands for the whole;
//! - where a thing is taken from ("out of the crate") picks the instance the world model puts
//!   there;
//! - where a thing is picks its class when two classes fit its name ("the cabinet by the
//!   crate" is the pine cabinet, which the world model puts beside the crate);
//! - what an action is *for* ("for the bathroom") is no object it acts on;
//! - a verb of putting or taking with a second thing names the one skill that relates the two in
//!   that direction ("pop the trowel in the crate", "take the trowel out of the crate");
//! - in a rebuttal, a thing the robot does not know ("the wall socket is on") may carry an unmet
//!   state of the world that has no object (`(mains_on)`);
//! - a measure noun in "-ful" ("a scoopful of the compost") passes to the stuff after "of", and
//!   "round" is a preposition like "around";
//! - the plural of a compound whose last word is a lemma of its own ("glasses").
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::oracle::Oracle;
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain conservatory)
  (:requirements :strips :typing :negative-preconditions)
  (:types item lamp crate cabinet radio - object)
  (:predicates
    (hand_free)
    (holding ?i - item)
    (packed_in ?i - item ?c - crate)
    (lamp_lit_on ?l - lamp)
    (doors_open ?c - cabinet)
    (beside_crate ?c - cabinet ?k - crate)
    (mains_on)
    (tuned ?r - radio))
  (:action grab
    :parameters (?i - item)
    :precondition (hand_free)
    :effect (and (holding ?i) (not (hand_free))))
  (:action serve
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_free) (not (holding ?i))))
  (:action stash
    :parameters (?i - item ?c - crate)
    :precondition (holding ?i)
    :effect (and (packed_in ?i ?c) (hand_free) (not (holding ?i))))
  (:action unpack
    :parameters (?i - item ?c - crate)
    :precondition (and (hand_free) (packed_in ?i ?c))
    :effect (and (holding ?i) (not (hand_free)) (not (packed_in ?i ?c))))
  (:action lamp_up
    :parameters (?l - lamp)
    :precondition (not (lamp_lit_on ?l))
    :effect (lamp_lit_on ?l))
  (:action lamp_down
    :parameters (?l - lamp)
    :precondition (lamp_lit_on ?l)
    :effect (not (lamp_lit_on ?l)))
  (:action tune_in
    :parameters (?r - radio)
    :precondition (and (mains_on) (not (tuned ?r)))
    :effect (tuned ?r))
  (:action close_up
    :parameters (?c - cabinet)
    :precondition (doors_open ?c)
    :effect (not (doors_open ?c))))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "conservatory",
  "domain": "conservatory.pddl",
  "object_database": [
    {"class": "watering_can", "type": "item", "description": "green watering can"},
    {"class": "trowel", "type": "item", "description": "garden trowel"},
    {"class": "secateurs", "type": "item", "description": "pruning secateurs"},
    {"class": "beer_glass", "type": "item", "description": "beer glass"},
    {"class": "seed_crate", "type": "crate", "description": "wooden seed crate"},
    {"class": "reading_lamp", "type": "lamp", "description": "reading lamp"},
    {"class": "oak_cabinet", "type": "cabinet", "description": "oak cabinet"},
    {"class": "pine_cabinet", "type": "cabinet", "description": "pine cabinet"},
    {"class": "radio", "type": "radio", "description": "kitchen radio"},
    {"class": "potting_compost", "type": "item", "description": "bag of potting compost"}
  ],
  "world_model": {
    "instances": [
      {"id": "watering_can$1", "class": "watering_can"},
      {"id": "trowel$2", "class": "trowel"},
      {"id": "trowel$3", "class": "trowel"},
      {"id": "beer_glass$4", "class": "beer_glass"},
      {"id": "seed_crate$5", "class": "seed_crate"},
      {"id": "reading_lamp$6", "class": "reading_lamp"},
      {"id": "oak_cabinet$7", "class": "oak_cabinet"},
      {"id": "pine_cabinet$8", "class": "pine_cabinet"},
      {"id": "radio$9", "class": "radio"},
      {"id": "potting_compost$10", "class": "potting_compost"}
    ],
    "state": ["(hand_free)", "(packed_in trowel$3 seed_crate$5)", "(doors_open oak_cabinet$7)"]
  }
}"#;

fn scene(state: &[&str]) -> Scene {
    let json = SCENE_JSON.replace(
        r#""state": ["(hand_free)", "(packed_in trowel$3 seed_crate$5)", "(doors_open oak_cabinet$7)"]"#,
        &format!("\"state\": [{}]", state.iter().map(|s| format!("\"{s}\"")).collect::<Vec<_>>().join(", ")),
    );
    common::inline_scene("conservatory.json", &json, "conservatory.pddl", DOMAIN)
}

/// The robot's hand is free, the second trowel is in the crate, the oak cabinet's doors are
/// open, the pine cabinet stands by the crate.
const FREE: &[&str] = &[
    "(hand_free)",
    "(packed_in trowel$3 seed_crate$5)",
    "(doors_open oak_cabinet$7)",
    "(beside_crate pine_cabinet$8 seed_crate$5)",
];
/// The robot holds the watering can; the lamp is lit; the second trowel is in the crate.
const BUSY: &[&str] =
    &["(holding watering_can$1)", "(packed_in trowel$3 seed_crate$5)", "(lamp_lit_on reading_lamp$6)"];

/// Each query gives the divergence, the class and the instance (`-` for none), and the skill
/// of the answer (`-` for none).
fn check_explain(state: &[&str], rows: &[(&str, &str, &str, &str, &str)]) {
    let scene = scene(state);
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
            failures.push(format!(
                "{query:?}: got {got:?}, want {divergence} {class} {instance} {action}: {}",
                e.explanation
            ));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn the_clause_put_to_the_robot_gives_the_action() {
    check_explain(
        FREE,
        &[
            (
                "It's gloomy in here, can you switch the reading lamp on?",
                "FD",
                "reading_lamp",
                "reading_lamp$6",
                "lamp_up",
            ),
            ("I'm looking for the watering can, can't you grab it?", "FD", "watering_can", "watering_can$1", "grab"),
            ("I asked you to fetch the watering can.", "FD", "watering_can", "watering_can$1", "grab"),
            ("Why is it so hard to lift the watering can?", "FD", "watering_can", "watering_can$1", "grab"),
            ("Grab the watering can so I can water the ferns.", "FD", "watering_can", "watering_can$1", "grab"),
            ("Why haven't you handed me the secateurs yet?", "D_SO", "secateurs", "-", "serve"),
        ],
    );
    check_explain(
        BUSY,
        &[
            ("The lamp is blinding - switch it off.", "FD", "reading_lamp", "reading_lamp$6", "lamp_down"),
            (
                "That watering can is heavy, why haven't you brought it over?",
                "FD",
                "watering_can",
                "watering_can$1",
                "serve",
            ),
        ],
    );
}

#[test]
fn a_state_particle_names_the_skill_that_leaves_the_state_so() {
    check_explain(
        FREE,
        &[
            ("Why won't you switch the reading lamp on?", "FD", "reading_lamp", "reading_lamp$6", "lamp_up"),
            ("Why can't you turn the reading lamp off?", "D_SA", "reading_lamp", "reading_lamp$6", "lamp_down"),
        ],
    );
    check_explain(
        BUSY,
        &[("Switch the reading lamp off, would you?", "FD", "reading_lamp", "reading_lamp$6", "lamp_down")],
    );
}

#[test]
fn a_part_stands_for_the_whole() {
    check_explain(
        FREE,
        &[
            ("Why won't you shut the oak cabinet doors?", "FD", "oak_cabinet", "oak_cabinet$7", "close_up"),
            ("Close the door of the oak cabinet.", "FD", "oak_cabinet", "oak_cabinet$7", "close_up"),
        ],
    );
}

#[test]
fn where_a_thing_is_taken_from_picks_the_instance() {
    // The first trowel is nowhere in particular, the second is in the crate: "out of the crate"
    // is the second, and no question is asked.
    check_explain(
        BUSY,
        &[("Why can't you take the trowel out of the seed crate?", "D_SA", "trowel", "trowel$3", "unpack")],
    );
}

#[test]
fn where_a_thing_is_picks_its_class() {
    check_explain(
        FREE,
        &[
            (
                "Why can't you close the cabinet by the seed crate?",
                "D_SA",
                "pine_cabinet",
                "pine_cabinet$8",
                "close_up",
            ),
            // Without a place, the person is asked.
            ("Why can't you close the cabinet?", "?", "-", "-", "-"),
        ],
    );
}

#[test]
fn what_an_action_is_for_is_no_object() {
    check_explain(
        BUSY,
        &[
            ("Hand the watering can over for the bathroom.", "FD", "watering_can", "watering_can$1", "serve"),
            // An unknown thing acted on stays unknown.
            ("Hand me the hosepipe for the bathroom.", "D_GO", "-", "-", "-"),
        ],
    );
}

#[test]
fn a_verb_of_putting_or_taking_names_the_skill_relating_the_two() {
    check_explain(
        BUSY,
        &[
            ("Pop the watering can in the seed crate.", "FD", "watering_can", "watering_can$1", "stash"),
            ("Why can't you take the trowel out of the crate?", "D_SA", "trowel", "trowel$3", "unpack"),
        ],
    );
    // A verb of giving with a place says where the thing is: no skill that puts it there.
    check_explain(
        BUSY,
        &[("Hand me the watering can in the seed crate.", "FD", "watering_can", "watering_can$1", "serve")],
    );
}

#[test]
fn plural_compounds_whose_last_word_is_a_lemma_of_its_own() {
    let mut oracle = LexicalOracle::new();
    let parts = oracle.read_query("Why won't you grab the beer glasses?").unwrap();
    assert_eq!(parts.objects.first().map(|o| o.text.as_str()), Some("beer glasses"));
    check_explain(FREE, &[("Why won't you grab the beer glasses?", "FD", "beer_glass", "beer_glass$4", "grab")]);
}

/// The recovery's state changes as `+literal` / `-literal`.
fn recovered(state: &[&str], query: &str, rebuttal: &str) -> (Vec<String>, Vec<String>) {
    let r = recover(&scene(state), query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default()).unwrap();
    (common::changes(&r), r.report.recovery.now_available.clone())
}

#[test]
fn a_rebuttal_answers_the_explanation() {
    // The lamp must be lit for `lamp_down`; "on" could also be the mains (the explanation's
    // unmet precondition is preferred, as before this round).
    let (changes, now) = recovered(FREE, "Why can't you turn the reading lamp off?", "But it's already on, look.");
    assert_eq!(changes, vec!["+(lamp_lit_on reading_lamp$6)"]);
    assert!(now.contains(&"(lamp_down reading_lamp$6)".to_owned()), "{now:?}");
    // No wall socket is known, but the mains are what the radio waits for.
    let (changes, now) =
        recovered(FREE, "Why can't you tune in the radio?", "The wall socket is on, I can see it glowing.");
    assert_eq!(changes, vec!["+(mains_on)"]);
    assert!(now.contains(&"(tune_in radio$9)".to_owned()), "{now:?}");
    // An unknown thing with a state no unmet precondition has is still refused.
    let (changes, _) = recovered(FREE, "Why can't you tune in the radio?", "The wall socket is dusty.");
    assert!(changes.is_empty(), "{changes:?}");
}

#[test]
fn measures_and_round() {
    check_explain(
        BUSY,
        &[(
            "Why can't you pop a scoopful of the potting compost in the seed crate?",
            "D_SA",
            "potting_compost",
            "potting_compost$10",
            "stash",
        )],
    );
    let mut oracle = LexicalOracle::new();
    let parts = oracle.read_query("Why won't you wrap the scarf round the post?").unwrap();
    let objects: Vec<(&str, Option<&str>)> =
        parts.objects.iter().map(|o| (o.text.as_str(), o.role.as_deref())).collect();
    assert_eq!(objects, vec![("scarf", None), ("post", Some("round"))]);
}
