//! The phenomena of issue 12, one table each, on a scene written for these tests and nothing
//! else: a snug (a small sitting room with a kitchenette) with its own domain. Its skills are
//! named as a roboticist might (`bring`, `put_back`, `turn_down`, `prop_open`, `vacuum`,
//! `hang_up`); its states have one polarity only (`locked`, `powered`, `loud`); two books and two
//! glasses stand in different places, and the twin knows where.
//!
//! Queries: question frames and statements, particles split from their verb, verbs with a result,
//! light verbs, modifiers and compounds, prepositional phrases resolved by the world model's
//! relations and the twin's positions, product names said in part, typos, unknown words in a
//! phrase whose head is known, colloquial names, unknown verbs compared with the skills by
//! meaning, and two instances blocked for the same reason. Rebuttals: negated states of either
//! polarity, pronouns and "that one", perfect tense with particles, and evidence clauses.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::explain::{ExplainOptions, explain, explain_answered};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain snug)
  (:requirements :strips :typing :negative-preconditions)
  (:types
    item surface appliance door rug - object
    garment - item
    hook - surface
    cleaner - appliance)
  (:predicates
    (hand_empty)
    (holding ?i - item)
    (on ?i - item ?s - surface)
    (plugged_in ?a - appliance)
    (powered ?a - appliance)
    (loud ?a - appliance)
    (locked ?d - door)
    (open ?d - door)
    (clean ?s - surface)
    (vacuumed ?r - rug))
  (:action pick_up
    :parameters (?i - item ?s - surface)
    :precondition (and (hand_empty) (on ?i ?s))
    :effect (and (holding ?i) (not (hand_empty)) (not (on ?i ?s))))
  (:action bring
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (hand_empty) (not (holding ?i))))
  (:action put_back
    :parameters (?i - item ?s - surface)
    :precondition (holding ?i)
    :effect (and (on ?i ?s) (hand_empty) (not (holding ?i))))
  (:action hang_up
    :parameters (?g - garment ?h - hook)
    :precondition (holding ?g)
    :effect (and (on ?g ?h) (hand_empty) (not (holding ?g))))
  (:action switch_on
    :parameters (?a - appliance)
    :precondition (and (plugged_in ?a) (not (powered ?a)))
    :effect (powered ?a))
  (:action switch_off
    :parameters (?a - appliance)
    :precondition (powered ?a)
    :effect (not (powered ?a)))
  (:action turn_down
    :parameters (?a - appliance)
    :precondition (and (powered ?a) (loud ?a))
    :effect (not (loud ?a)))
  (:action prop_open
    :parameters (?d - door)
    :precondition (and (hand_empty) (not (locked ?d)) (not (open ?d)))
    :effect (open ?d))
  (:action wipe
    :parameters (?s - surface)
    :precondition (hand_empty)
    :effect (clean ?s))
  (:action vacuum
    :parameters (?r - rug ?v - cleaner)
    :precondition (and (hand_empty) (plugged_in ?v))
    :effect (vacuumed ?r)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "snug",
  "domain": "snug.pddl",
  "object_database": [
    {"class": "book", "type": "item", "description": "paperback book"},
    {"class": "glass_tumbler", "type": "item", "description": "drinking glass"},
    {"class": "keys", "type": "item", "description": "bunch of house keys"},
    {"class": "umbrella", "type": "item", "description": "folding umbrella"},
    {"class": "cardigan", "type": "garment", "description": "grey wool cardigan"},
    {"class": "toilet_roll", "type": "item", "description": "roll of toilet paper"},
    {"class": "tv_remote", "type": "item", "description": "remote control"},
    {"class": "phone", "type": "item", "description": "mobile phone"},
    {"class": "sweater", "type": "garment", "description": "navy sweater"},
    {"class": "armchair", "type": "surface", "description": "armchair by the window"},
    {"class": "ikea_billy", "type": "surface"},
    {"class": "worktop", "type": "surface", "description": "kitchen worktop"},
    {"class": "side_table", "type": "surface", "description": "small side table"},
    {"class": "coat_hook", "type": "hook", "description": "hook behind the door"},
    {"class": "radio", "type": "appliance", "description": "kitchen radio"},
    {"class": "kettle", "type": "appliance", "description": "electric kettle"},
    {"class": "lamp_reading", "type": "appliance", "description": "reading lamp"},
    {"class": "television", "type": "appliance", "description": "flat screen television"},
    {"class": "vacuum_cleaner", "type": "cleaner", "description": "upright vacuum cleaner"},
    {"class": "door_back", "type": "door", "description": "back door to the garden"},
    {"class": "rug", "type": "rug", "description": "woollen rug"}
  ],
  "dictionary": {"ikea_billy": "Billy bookcase"},
  "world_model": {
    "instances": [
      {"id": "book$1", "class": "book"},
      {"id": "book$2", "class": "book"},
      {"id": "glass_tumbler$3", "class": "glass_tumbler"},
      {"id": "glass_tumbler$4", "class": "glass_tumbler"},
      {"id": "keys$5", "class": "keys"},
      {"id": "cardigan$6", "class": "cardigan"},
      {"id": "armchair$7", "class": "armchair"},
      {"id": "ikea_billy$8", "class": "ikea_billy"},
      {"id": "worktop$9", "class": "worktop"},
      {"id": "side_table$10", "class": "side_table"},
      {"id": "coat_hook$11", "class": "coat_hook"},
      {"id": "radio$12", "class": "radio"},
      {"id": "kettle$13", "class": "kettle"},
      {"id": "vacuum_cleaner$14", "class": "vacuum_cleaner"},
      {"id": "door_back$15", "class": "door_back"},
      {"id": "rug$16", "class": "rug"},
      {"id": "lamp_reading$17", "class": "lamp_reading"},
      {"id": "television$18", "class": "television"}
    ],
    "state": [
      "(on book$1 armchair$7)",
      "(on book$2 ikea_billy$8)",
      "(on glass_tumbler$3 worktop$9)",
      "(on glass_tumbler$4 side_table$10)",
      "(on keys$5 worktop$9)",
      "(holding cardigan$6)",
      "(plugged_in radio$12)",
      "(powered radio$12)",
      "(loud radio$12)",
      "(plugged_in kettle$13)",
      "(locked door_back$15)",
      "(plugged_in lamp_reading$17)",
      "(powered television$18)"
    ]
  },
  "twin": {
    "robot": {"base": [0.0, 0.0, 0.0], "camera": {"height": 1.1, "hfov_deg": 70, "range": 4.0}, "reach": 0.9},
    "truth": {
      "instances": [
        {"id": "book$1", "class": "book", "position": [1.0, 1.0, 0.5], "size": [0.15, 0.03, 0.22]},
        {"id": "book$2", "class": "book", "position": [2.5, -1.0, 1.2], "size": [0.15, 0.03, 0.22]},
        {"id": "glass_tumbler$3", "class": "glass_tumbler", "position": [2.0, 1.6, 0.95], "size": [0.07, 0.07, 0.12]},
        {"id": "glass_tumbler$4", "class": "glass_tumbler", "position": [0.8, -1.2, 0.55], "size": [0.07, 0.07, 0.12]},
        {"id": "keys$5", "class": "keys", "position": [2.3, 1.2, 0.92], "size": [0.08, 0.03, 0.02]},
        {"id": "armchair$7", "class": "armchair", "position": [1.0, 1.0, 0.4], "size": [0.8, 0.8, 0.9]},
        {"id": "ikea_billy$8", "class": "ikea_billy", "position": [2.6, -1.0, 1.0], "size": [0.3, 0.8, 2.0]},
        {"id": "worktop$9", "class": "worktop", "position": [2.2, 1.5, 0.45], "size": [0.6, 1.2, 0.9]},
        {"id": "side_table$10", "class": "side_table", "position": [0.8, -1.2, 0.25], "size": [0.45, 0.45, 0.5]},
        {"id": "kettle$13", "class": "kettle", "position": [2.1, 1.7, 1.0], "size": [0.2, 0.15, 0.25]},
        {"id": "radio$12", "class": "radio", "position": [2.3, 0.9, 1.0], "size": [0.25, 0.1, 0.15]}
      ],
      "state": []
    },
    "obstacles": []
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("snug.json", SCENE_JSON, "snug.pddl", DOMAIN)
}

/// Each query gives the divergence (`?` for a question back), the class and the instance (`-`
/// for none); a question back lists its candidates in place of the instance, joined by `|`.
fn check_explain(rows: &[(&str, &str, &str, &str)]) {
    let scene = scene();
    let mut failures = Vec::new();
    for (query, divergence, class, instance) in rows {
        let e = explain(&scene, query, &mut LexicalOracle::new(), ExplainOptions::default()).unwrap();
        let mut candidates = e.candidates.clone();
        candidates.sort();
        let got = (
            e.divergence.map_or("?".to_owned(), |d| d.code().to_owned()),
            e.object_class.clone().unwrap_or("-".into()),
            if e.divergence.is_none() { candidates.join("|") } else { e.object_instance.clone().unwrap_or("-".into()) },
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
        ("What keeps you from bringing me the cardigan?", "FD", "cardigan", "cardigan$6"),
        ("what's keeping you from switching the kettle on", "FD", "kettle", "kettle$13"),
        ("Is there a reason you won't prop the back door open?", "D_SA", "door_back", "door_back$15"),
        ("Any chance you could turn the radio down?", "FD", "radio", "radio$12"),
        ("You never hang my cardigan up.", "FD", "cardigan", "cardigan$6"),
        ("you didn't bring me my keys", "D_SA", "keys", "keys$5"),
    ]);
}

#[test]
fn particles_results_and_light_verbs() {
    check_explain(&[
        // A particle after the object.
        ("why won't you turn the radio down a notch", "FD", "radio", "radio$12"),
        ("can't you put my cardigan back on the side table", "FD", "cardigan", "cardigan$6"),
        ("why won't you switch the reading lamp on", "FD", "lamp_reading", "lamp_reading$17"),
        // A verb with its result.
        ("Why can't you prop the back door open?", "D_SA", "door_back", "door_back$15"),
        ("why can't you wipe the side table dry", "D_SA", "side_table", "side_table$10"),
        // Light verbs.
        ("Why won't you give the worktop a wipe?", "D_SA", "worktop", "worktop$9"),
        ("could you give the rug a hoover", "D_SA", "rug", "rug$16"),
    ]);
}

#[test]
fn modifiers_compounds_names_in_part_and_typos() {
    check_explain(&[
        ("why can't you turn on the reading light", "FD", "lamp_reading", "lamp_reading$17"),
        ("why can't you put the cardigan back on the Billy", "FD", "cardigan", "cardigan$6"),
        ("why can't you put my cardigan on the bookcase", "FD", "cardigan", "cardigan$6"),
        ("why cant you brign me my keyes", "D_SA", "keys", "keys$5"),
        ("wy wont you swich on the ketle", "FD", "kettle", "kettle$13"),
        // An unknown word in a phrase whose head is known is no unknown object.
        ("why can't you turn down the blaring radio", "FD", "radio", "radio$12"),
        ("why won't you bring me the gorgeous woolly cardigan", "FD", "cardigan", "cardigan$6"),
        ("why can't you switch on the flatscreen telly", "D_SA", "television", "television$18"),
        // A compound with a known head that names another kind is still unknown.
        ("why won't you pass me the bath towel", "D_GO", "-", "-"),
    ]);
}

#[test]
fn colloquial_names() {
    check_explain(&[
        ("why won't you switch the telly off", "FD", "television", "television$18"),
        ("why can't you bring me my brolly", "D_SO", "umbrella", "-"),
        ("why won't you plug the hoover in", "D_GA", "vacuum_cleaner", "vacuum_cleaner$14"),
        ("why can't you fetch me a loo roll", "D_SO", "toilet_roll", "-"),
        ("why can't you make me a cuppa", "D_GO", "-", "-"),
        ("why can't you bring me the clicker", "D_SO", "tv_remote", "-"),
        ("where's my mobile, can't you bring it", "D_SO", "phone", "-"),
        ("why won't you bring me my blue jumper", "D_SO", "sweater", "-"),
    ]);
}

#[test]
fn prepositional_phrases_pick_the_instance() {
    check_explain(&[
        // The world model's relations: the book on the armchair, not the one on the bookcase.
        ("why won't you bring me the book on the armchair", "D_SA", "book", "book$1"),
        ("why won't you bring me the book from the Billy", "D_SA", "book", "book$2"),
        // The twin's positions.
        ("why can't you bring me the glass I left by the kettle", "D_SA", "glass_tumbler", "glass_tumbler$3"),
        ("why can't you bring me the glass next to the side table", "D_SA", "glass_tumbler", "glass_tumbler$4"),
        // Without a place the person is asked which.
        ("why can't you bring me the book", "?", "book", "book$1|book$2"),
    ]);
}

#[test]
fn skills_by_meaning() {
    check_explain(&[
        // Verbs that are not the skill's name, nor seeded, compared by meaning.
        ("why won't you hoover the rug", "D_SA", "rug", "rug$16"),
        ("why can't you lower the radio", "FD", "radio", "radio$12"),
        ("why won't you hang my cardigan on the hook", "FD", "cardigan", "cardigan$6"),
        // A verb that means no skill stays untrained.
        ("why can't you repaint the side table", "D_GA", "side_table", "side_table$10"),
        ("why won't you tune the radio", "D_GA", "radio", "radio$12"),
    ]);
}

#[test]
fn two_instances_blocked_for_the_same_reason_are_asked_about() {
    let scene = scene();
    let e = explain(&scene, "why can't you bring me the glass", &mut LexicalOracle::new(), ExplainOptions::default())
        .unwrap();
    let mut candidates = e.candidates.clone();
    candidates.sort();
    assert_eq!(e.divergence, None, "{}", e.explanation);
    assert_eq!(candidates, ["glass_tumbler$3", "glass_tumbler$4"], "{}", e.explanation);
    // The answer continues the turn.
    let e = explain_answered(
        &scene,
        "why can't you bring me the glass",
        &["glass_tumbler$4".to_owned()],
        &mut LexicalOracle::new(),
        ExplainOptions::default(),
    )
    .unwrap();
    assert_eq!(e.object_instance.as_deref(), Some("glass_tumbler$4"), "{}", e.explanation);
    assert_eq!(e.divergence.map(|d| d.code()), Some("D_SA"), "{}", e.explanation);
}

/// Each rebuttal after its query changes the state by exactly these literals (`+` added, `-`
/// deleted) when `exact`, or by at least them.
fn check_recover(rows: &[(&str, &str, &[&str], bool)]) {
    let scene = scene();
    let mut failures = Vec::new();
    for (query, rebuttal, want, exact) in rows {
        let r = recover(&scene, query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default()).unwrap();
        let mut got = common::changes(&r);
        got.sort();
        let mut wanted: Vec<String> = want.iter().map(|w| (*w).to_owned()).collect();
        wanted.sort();
        let fits = if *exact { got == wanted } else { wanted.iter().all(|w| got.contains(w)) };
        if !r.report.recovery.accepted || !fits {
            failures
                .push(format!("{query:?} / {rebuttal:?}: got {got:?} {:?}, want {want:?}", r.report.recovery.refusal));
        }
    }
    assert!(failures.is_empty(), "{} of {} rows failed:\n{}", failures.len(), rows.len(), failures.join("\n"));
}

#[test]
fn rebuttals_negated_states_of_either_polarity() {
    check_recover(&[
        // Only `locked` exists: denying it deletes it; "unlocked" says the same.
        ("Why can't you prop the back door open?", "The back door isn't locked.", &["-(locked door_back$15)"], true),
        ("Why can't you prop the back door open?", "But it's unlocked!", &["-(locked door_back$15)"], true),
        // Only `powered` exists: "not switched off" adds it, "off" deletes it.
        ("Why can't you turn the kettle off?", "The kettle is not switched off.", &["+(powered kettle$13)"], true),
        (
            "Why won't you switch the television on?",
            "The telly is off, the screen is black.",
            &["-(powered television$18)"],
            false,
        ),
    ]);
}

#[test]
fn rebuttals_pronouns_perfect_tense_and_evidence() {
    check_recover(&[
        // Pronouns and "that one" are the explanation's object.
        (
            "Why can't you bring me the book on the armchair?",
            "You're already holding that one.",
            &["+(holding book$1)"],
            false,
        ),
        ("why can't you bring me my keys", "You're holding them.", &["+(holding keys$5)"], false),
        // Perfect tense with particles.
        ("Why can't you turn the lamp off?", "I've switched it back on.", &["+(powered lamp_reading$17)"], true),
        ("Why won't you vacuum the rug?", "I have plugged the hoover in.", &["+(plugged_in vacuum_cleaner$14)"], true),
        // Evidence is support, not a claim of its own.
        (
            "Why can't you turn the lamp off?",
            "It is on, I can see the light under the door.",
            &["+(powered lamp_reading$17)"],
            true,
        ),
        ("Why can't you turn the lamp off?", "I can see it's on from here.", &["+(powered lamp_reading$17)"], true),
        (
            "Why can't you prop the back door open?",
            "It isn't locked, I unlocked it this morning.",
            &["-(locked door_back$15)"],
            true,
        ),
    ]);
}
