//! The twelfth round of the embedded matcher's reading of a sentence (helper QA): a thing that
//! wants a gerund, particles after a determiner or before a clause of the circumstances, names
//! that look like comparatives, relative clauses in a question, partitives after a modifier, and
//! the rebuttal's states said by a word of the same family ("lit", "live", "burning" are "on"),
//! by the other of two values ("not empty" is full), by a part taken off a thing, and places said
//! in a clause of their own. Sentences of these tests only; the recoveries run on a scene written
//! for them (a boathouse).
//!
//! Mechanisms, one table test and one negative case each:
//! - "the X wants/needs <gerund>" asks for the gerund's action on X;
//! - a particle right after a determiner is a noun ("for my back");
//! - a particle before "before/when/..." and a subject is the verb's ("turn it off before it ...");
//! - a noun that is a comparative only by inflection ("lighter") after a noun is the name's;
//! - a relative clause after a thing's name in a question without a verb ("where's the X I put
//!   down") names no action;
//! - a partitive after modifiers ("a long piece of tape") names the thing after "of"; "roll" is a
//!   partitive; "handy" after a thing is no word of its name;
//! - "put/stick/pop the X on/off" (no part, no place) is switching X on or off;
//! - a light verb's action noun may have adjectives before it ("give it a good shake");
//! - "lit", "alight", "burning", "live" are values of "on" (`household.tsv`); said of a thing the
//!   robot does not know, "on" is a state of the world only when the thing is the supply or what
//!   carries it ("the power", "the extension lead");
//! - full and empty deny each other, read as said: "not empty" grounds in a `*_full` predicate;
//! - a part the person took off a thing ("took the lid off the crate") is a state of that thing;
//! - a clause of only a preposition and its phrase ("..., next to the mower") is a place;
//! - a predicate said by a value of its own of a dimension no particle says ("open") is not said
//!   by a particle ("I slid the hatch out");
//! - an owner's part ("the projector's lamp") that names an unmet state of the blocked action's
//!   object means that state, not another thing named by the part's word.

mod common;

use reconcile_core::lexical::LexicalOracle;
use reconcile_core::oracle::{Oracle, QueryParts, RebuttalParts};
use reconcile_core::scene::Scene;

fn read(query: &str) -> QueryParts {
    LexicalOracle::new().read_query(query).unwrap_or_else(|e| panic!("{query}: {e}"))
}

fn action(query: &str) -> Option<String> {
    read(query).action
}

fn objects(query: &str) -> Vec<String> {
    read(query).objects.into_iter().map(|o| o.text).collect()
}

fn rebuttal(text: &str) -> RebuttalParts {
    LexicalOracle::new().read_rebuttal(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// Each claim as `subject|state|negated`.
fn claims(text: &str) -> Vec<String> {
    rebuttal(text)
        .claims
        .iter()
        .map(|c| format!("{}|{}|{}", c.subject.as_ref().map_or("-", |s| s.text.as_str()), c.state, c.negated))
        .collect()
}

/// Each object phrase as `text|role`.
fn rebuttal_objects(text: &str) -> Vec<String> {
    rebuttal(text).objects.iter().map(|o| format!("{}|{}", o.text, o.role.as_deref().unwrap_or("-"))).collect()
}

#[test]
fn a_thing_that_wants_a_gerund_asks_for_its_action() {
    for (q, verb, thing) in [
        ("The deck chair wants folding.", "folding", "deck chair"),
        ("These boots need polishing before the walk.", "polishing", "boots"),
        ("the hammock needed rolling up", "rolling up", "hammock"),
    ] {
        assert_eq!(action(q).as_deref(), Some(verb), "{q}");
        assert_eq!(objects(q).first().map(String::as_str), Some(thing), "{q}");
    }
}

#[test]
fn a_thing_that_needs_a_noun_asks_no_action() {
    let q = "The radiator needs a new valve.";
    assert_eq!(action(q), None, "{q}");
    assert!(objects(q).contains(&"radiator".to_owned()), "{q}");
}

#[test]
fn a_particle_after_a_determiner_is_a_noun() {
    let q = "Bring a cushion for my back.";
    assert_eq!(action(q).as_deref(), Some("bring"));
    assert_eq!(objects(q), ["cushion", "back"]);
}

#[test]
fn a_particle_after_the_thing_stays_the_verbs() {
    assert_eq!(action("Turn the fan down.").as_deref(), Some("turn down"));
}

#[test]
fn a_particle_before_a_clause_of_the_circumstances_is_the_verbs() {
    for (q, verb, thing) in [
        ("Turn the kettle off before it boils over.", "turn off", "kettle"),
        ("Switch the grill on when we sit down.", "switch on", "grill"),
    ] {
        assert_eq!(action(q).as_deref(), Some(verb), "{q}");
        assert_eq!(objects(q), [thing], "{q}");
    }
}

#[test]
fn a_preposition_before_its_phrase_stays_a_place() {
    let q = "Put the cup on the shelf before you go.";
    assert_eq!(action(q).as_deref(), Some("put"));
    assert_eq!(objects(q), ["cup", "shelf"]);
}

#[test]
fn a_name_that_looks_like_a_comparative_stays_the_names() {
    for (q, verb, thing) in [
        ("Hand me the cigarette lighter.", "hand", "cigarette lighter"),
        ("Have we got a gas lighter anywhere?", "got", "gas lighter"),
    ] {
        assert_eq!(action(q).as_deref(), Some(verb), "{q}");
        assert_eq!(objects(q), [thing], "{q}");
    }
}

#[test]
fn an_adjective_after_the_thing_is_still_a_result() {
    assert_eq!(action("Wipe the bench dry.").as_deref(), Some("wipe dry"));
}

#[test]
fn a_relative_clause_in_a_question_names_no_action() {
    for q in ["Where's the trowel I put down?", "Where is the scarf you hung up?"] {
        assert_eq!(action(q), None, "{q}");
        assert_eq!(objects(q).len(), 1, "{q}");
    }
}

#[test]
fn a_pronoun_and_a_verb_that_open_a_sentence_are_its_action() {
    assert_eq!(action("I left the trowel out.").as_deref(), Some("left out"));
}

#[test]
fn a_partitive_after_a_modifier_names_the_thing_after_of() {
    for (q, thing) in [
        ("Tear me a long piece of tape.", "tape"),
        ("Grab the roll of bin bags.", "bin bags"),
        ("Have you got a torch handy?", "torch"),
    ] {
        assert_eq!(objects(q), [thing], "{q}");
    }
}

#[test]
fn a_partitive_alone_or_in_a_name_stays() {
    assert_eq!(objects("Pass the long piece."), ["long piece"]);
    assert_eq!(objects("Grab the bread roll."), ["bread roll"]);
}

#[test]
fn a_thing_put_on_or_off_is_switched() {
    for (q, verb, thing) in [
        ("Stick the heater on.", "turn on", "heater"),
        ("Put the telly on for me.", "turn on", "telly"),
        ("Pop the fan off, it's chilly.", "turn off", "fan"),
    ] {
        assert_eq!(action(q).as_deref(), Some(verb), "{q}");
        assert_eq!(objects(q).first().map(String::as_str), Some(thing), "{q}");
    }
}

#[test]
fn a_part_put_on_or_a_thing_put_somewhere_is_not_switched() {
    assert_eq!(action("Put the lid on.").as_deref(), Some("put on"));
    assert_eq!(action("Put the vase on the shelf.").as_deref(), Some("put"));
}

#[test]
fn a_light_verb_with_an_adjective_before_the_action_noun() {
    let q = "Give the rug a good shake.";
    assert_eq!(action(q).as_deref(), Some("shake"));
    assert_eq!(objects(q), ["rug"]);
}

#[test]
fn a_light_verb_with_a_count_gives_things() {
    assert_eq!(action("Give the guests two towels.").as_deref(), Some("give"));
}

#[test]
fn rebuttal_states_of_the_on_family_and_of_a_part_taken_off() {
    for (text, want) in [
        ("The candle's alight.", &["candle|on|false"][..]),
        ("The lantern's unlit.", &["lantern|on|true"]),
        ("The wick is burning.", &["wick|on|false"]),
        ("The tank isn't empty.", &["tank|empty|true"]),
        ("We took the lid off the crate.", &["crate|lid off|false"]),
        ("I pulled the cap off.", &["-|cap off|false"]),
    ] {
        assert_eq!(claims(text), want, "{text}");
    }
}

#[test]
fn a_thing_taken_off_another_is_no_state_of_a_part() {
    let got = claims("I took the crate off the shelf.");
    assert!(got.iter().all(|c| !c.contains(" off|")), "{got:?}");
    assert_eq!(claims("The tank is empty."), ["tank|empty|false"]);
}

#[test]
fn a_clause_of_only_a_place_is_a_place() {
    assert_eq!(rebuttal_objects("It's in the shed, next to the mower."), ["shed|in", "mower|next_to"]);
    assert_eq!(
        rebuttal_objects("It's under the bench, in front of the paint tins."),
        ["bench|under", "paint tins|in_front_of"]
    );
}

#[test]
fn a_clause_with_a_verb_is_no_place() {
    let got = rebuttal_objects("It's in the shed, the mower is next to it.");
    assert!(got.contains(&"mower|-".to_owned()), "{got:?}");
}

const DOMAIN: &str = r#"(define (domain boathouse)
  (:requirements :strips :typing :negative-preconditions)
  (:types lantern crate projector lamp bucket locker boat hook - object)
  (:predicates
    (wick_burning)
    (winch_live)
    (raised ?l - lantern)
    (cover_on ?c - crate)
    (crate_open ?c - crate)
    (lamp_lit ?p - projector)
    (showing ?p - projector)
    (lamp_on ?l - lamp)
    (bucket_full ?b - bucket)
    (hatch_open ?k - locker)
    (hauled ?b - boat)
    (holding ?h - hook))
  (:action hang_lantern
    :parameters (?l - lantern)
    :precondition (and (wick_burning) (not (raised ?l)))
    :effect (raised ?l))
  (:action haul_boat
    :parameters (?b - boat)
    :precondition (and (winch_live) (not (hauled ?b)))
    :effect (hauled ?b))
  (:action open_crate
    :parameters (?c - crate)
    :precondition (and (not (cover_on ?c)) (not (crate_open ?c)))
    :effect (crate_open ?c))
  (:action start_projector
    :parameters (?p - projector)
    :precondition (and (lamp_lit ?p) (not (showing ?p)))
    :effect (showing ?p))
  (:action switch_lamp_off
    :parameters (?l - lamp)
    :precondition (lamp_on ?l)
    :effect (not (lamp_on ?l)))
  (:action tip_bucket
    :parameters (?b - bucket)
    :precondition (bucket_full ?b)
    :effect (not (bucket_full ?b)))
  (:action close_locker
    :parameters (?k - locker)
    :precondition (hatch_open ?k)
    :effect (not (hatch_open ?k)))
  (:action pick_up_hook
    :parameters (?h - hook)
    :precondition (not (holding ?h))
    :effect (holding ?h)))"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "boathouse",
  "domain": "boathouse.pddl",
  "object_database": [
    {"class": "storm_lantern", "type": "lantern", "description": "storm lantern"},
    {"class": "tool_crate", "type": "crate", "description": "tool crate"},
    {"class": "slide_projector", "type": "projector", "description": "slide projector"},
    {"class": "desk_lamp", "type": "lamp", "description": "desk lamp"},
    {"class": "bait_bucket", "type": "bucket", "description": "bait bucket"},
    {"class": "oar_locker", "type": "locker", "description": "oar locker"},
    {"class": "dinghy", "type": "boat", "description": "dinghy"},
    {"class": "boat_hook", "type": "hook", "description": "boat hook"},
    {"class": "life_jacket", "type": "hook", "description": "life jacket"}
  ],
  "world_model": {
    "instances": [
      {"id": "storm_lantern$1", "class": "storm_lantern"},
      {"id": "tool_crate$2", "class": "tool_crate"},
      {"id": "slide_projector$3", "class": "slide_projector"},
      {"id": "desk_lamp$4", "class": "desk_lamp"},
      {"id": "bait_bucket$5", "class": "bait_bucket"},
      {"id": "oar_locker$6", "class": "oar_locker"},
      {"id": "dinghy$7", "class": "dinghy"}
    ],
    "state": ["(cover_on tool_crate$2)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("boathouse.json", SCENE_JSON, "boathouse.pddl", DOMAIN)
}

#[test]
fn states_said_by_a_word_of_their_family_or_by_the_other_value() {
    common::check_changes(
        &scene(),
        &[
            // "alight" and "lit" are "on"; a wick the robot does not know names `wick_burning`.
            ("Hang the storm lantern up.", "The wick is alight.", &["+(wick_burning)"]),
            // "on" is "live": a state of the world, said of the supply or what carries it.
            ("Haul the dinghy out.", "The power's on at the wall.", &["+(winch_live)"]),
            ("Haul the dinghy out.", "The extension cable is on.", &["+(winch_live)"]),
            // Not empty is full.
            (
                "Tip the bait bucket out.",
                "The bait bucket isn't empty, I topped it up.",
                &["+(bucket_full bait_bucket$5)"],
            ),
            // A part taken off the thing.
            ("Open the tool crate.", "I've taken the cover off the crate.", &["-(cover_on tool_crate$2)"]),
            ("Open the tool crate.", "I took the cover off.", &["-(cover_on tool_crate$2)"]),
            // "out" does not say open; "it's open" does.
            ("Close the oar locker.", "I've slid the hatch out, it's open.", &["+(hatch_open oar_locker$6)"]),
            // The projector's lamp, not the desk lamp.
            ("Start the slide projector.", "The projector's lamp is on.", &["+(lamp_lit slide_projector$3)"]),
        ],
    );
}

#[test]
fn states_that_must_not_be_read_so() {
    common::check_changes(
        &scene(),
        &[
            // A desk lamp is its own thing.
            ("Start the slide projector.", "The desk lamp is on.", &["+(lamp_on desk_lamp$4)"]),
            // An empty bucket is what the robot believes already.
            ("Tip the bait bucket out.", "The bait bucket is empty.", &[]),
            // A state of no family of the predicate's words.
            ("Hang the storm lantern up.", "The wick is wet.", &[]),
            // A thing the robot does not know, no supply, is no state of the world.
            ("Haul the dinghy out.", "The kettle is on.", &[]),
        ],
    );
}

#[test]
fn a_place_named_in_a_clause_of_its_own_adds_the_thing_asked_about() {
    let s = scene();
    let r = common::recovered(&s, "Where's the boat hook?", "It's in the oar locker, behind the life jacket.");
    let added: Vec<&str> =
        r.report.recovery.added_instances.iter().map(|i| i.split('$').next().unwrap_or_default()).collect();
    assert_eq!(added, ["boat_hook"], "{}", r.report.recovery.explanation);
}
