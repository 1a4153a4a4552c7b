//! The twelfth round of the embedded matcher's grounding (helper QB), on a scene written for
//! these tests and nothing else: a scout hut with two thermos flasks, a kit bag, a ludo game, a
//! wrapped parcel and two books; and a shed with a bike, whose database has a stool not in it.
//!
//! Mechanisms, one test each (with a case where it must not fire):
//! - a word before the head that names nothing of a candidate (a name, a material, another
//!   thing) makes the phrase a kind of its own, which a head related to the candidate only through
//!   WordNet (another sense: a "grip" is a bag) does not reach; a head said in the candidate's own
//!   words keeps it, and a word before a name's head ("board" of "board game") is no head;
//! - a state word of the phrase ("the full flask", "the empty one") keeps the instances the world
//!   model has in that state, by a one-parameter predicate whose name has a word of the same
//!   dimension (closed world for the other value);
//! - another phrase named by the action's own verb ("paint it with paint") is what the action is
//!   done with, not an unknown object;
//! - the phrase's words run together are a head word of a candidate ("gift box" for a type
//!   `giftbox`), and name it as fully as a description would;
//! - the last word of a closed compound that is a kind of it ("book" of "hymn book", which the
//!   lexicon closes into `hymnbook`) names it as its head would, so "the book" asks between it
//!   and another book;
//! - a part word that names a class with no instance only by a relation (a stool is a seat) is
//!   the part of the present thing it is on ("the seat on the bike").

mod common;

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain scout_hut)
  (:requirements :strips :typing :negative-preconditions)
  (:types item - object flask - item)
  (:predicates
    (hand_free)
    (carrying ?i - item)
    (flask_full ?f - flask))
  (:action pick_up
    :parameters (?i - item)
    :precondition (hand_free)
    :effect (and (carrying ?i) (not (hand_free))))
  (:action hand_over
    :parameters (?i - item)
    :precondition (carrying ?i)
    :effect (and (not (carrying ?i)) (hand_free)))
  (:action pour_out
    :parameters (?f - flask)
    :precondition (and (carrying ?f) (flask_full ?f))
    :effect (not (flask_full ?f))))"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "scout_hut",
  "domain": "scout_hut.pddl",
  "object_database": [
    {"class": "thermos", "type": "flask", "description": "steel vacuum flask"},
    {"class": "kit_bag", "type": "item", "description": "canvas kit bag"},
    {"class": "ludo_box", "type": "item", "description": "ludo board game"},
    {"class": "birthday_parcel", "type": "giftbox", "description": "wrapped parcel"},
    {"class": "hymnal", "type": "item", "description": "hymn book"},
    {"class": "paperback", "type": "item", "description": "paperback book"}
  ],
  "world_model": {
    "instances": [
      {"id": "thermos$1", "class": "thermos"},
      {"id": "thermos$2", "class": "thermos"},
      {"id": "kit_bag$3", "class": "kit_bag"},
      {"id": "ludo_box$4", "class": "ludo_box"},
      {"id": "birthday_parcel$5", "class": "birthday_parcel"},
      {"id": "hymnal$6", "class": "hymnal"},
      {"id": "paperback$7", "class": "paperback"}
    ],
    "state": ["(hand_free)", "(flask_full thermos$1)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("scout_hut.json", SCENE_JSON, "scout_hut.pddl", DOMAIN)
}

/// The divergence (`?` for a question back), the class and the skill of the answer (`-` for
/// none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

/// The divergence and the instance of the answer (`-` for none).
fn instance(query: &str) -> (String, String) {
    let e = explain(&scene(), query, &mut LexicalOracle::new(), ExplainOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    (e.divergence.map_or("?".to_owned(), |d| d.code().to_owned()), e.object_instance.unwrap_or("-".into()))
}

#[test]
fn a_kind_word_before_a_head_related_only_through_wordnet_names_a_thing_of_its_own() {
    for (q, divergence, class) in [
        // A grip is a bag only in a rare sense; "Zorbex" names nothing of the kit bag.
        ("Pass me the Zorbex grip.", "D_GO", "-"),
        // "board" is only a word before the head of "ludo board game".
        ("Fetch the wibble board.", "D_GO", "-"),
    ] {
        let (d, c, _) = explained(q);
        assert_eq!((d.as_str(), c.as_str()), (divergence, class), "{q}");
    }
    // The head said in the candidate's words keeps the unknown word an extra one.
    assert_eq!(explained("Pass me the Zorbex bag.").1, "kit_bag");
    // A word before the head that the candidate has keeps it too.
    assert_eq!(explained("Fetch the ludo board.").1, "ludo_box");
}

#[test]
fn a_state_word_keeps_the_instances_in_that_state() {
    // Both flasks wait for being carried; only the first is full.
    assert_eq!(instance("Pass me the full flask."), ("D_SA".to_owned(), "thermos$1".to_owned()));
    // "empty": the other value of the fill dimension, which `flask_full` false means.
    assert_eq!(instance("Pass me the empty flask."), ("D_SA".to_owned(), "thermos$2".to_owned()));
    // A material names no state of the domain: the question stays.
    assert_eq!(common::asked(&scene(), "Pass me the steel flask."), ["thermos$1", "thermos$2"]);
}

#[test]
fn a_thing_named_by_the_actions_own_verb_is_what_it_is_done_with() {
    // No skill paints: not trained, and the paint is no unknown object.
    assert_eq!(explained("Paint the ludo box with paint."), common::triple("D_GA", "ludo_box", "-"));
    // A household thing the verb does not name, said beside the object the question is about,
    // is left out as well (round 13): still not trained.
    assert_eq!(explained("Paint the ludo box with the sponge."), common::triple("D_GA", "ludo_box", "-"));
    // But the object the question is about, unknown, is `D_GO`.
    assert_eq!(explained("Paint the sponge with paint.").0, "D_GO");
}

#[test]
fn words_run_together_name_a_candidate_whose_word_they_are() {
    // Only the type `giftbox` has both words.
    assert_eq!(explained("Fetch the gift box.").1, "birthday_parcel");
    // Not a run-together word of any class.
    assert_eq!(explained("Fetch the gift tag.").0, "D_GO");
}

#[test]
fn the_last_word_of_a_closed_compound_names_it_as_its_head() {
    assert_eq!(common::asked(&scene(), "Fetch the book."), ["hymnal", "paperback"]);
    // "paperback" is said: that one.
    assert_eq!(explained("Fetch the paperback book.").1, "paperback");
}

const SHED_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "shed",
  "domain": "scout_hut.pddl",
  "object_database": [
    {"class": "stool", "type": "item", "description": "wooden stool"},
    {"class": "bike", "type": "item", "description": "mountain bicycle"}
  ],
  "world_model": {
    "instances": [{"id": "bike$1", "class": "bike"}],
    "state": ["(hand_free)"]
  }
}"#;

#[test]
fn a_part_word_naming_an_absent_class_by_a_relation_is_the_part_of_the_thing_it_is_on() {
    let shed = common::inline_scene("shed.json", SHED_JSON, "scout_hut.pddl", DOMAIN);
    // No skill wipes: not trained, about the bike (a seat is no stool of the database here).
    assert_eq!(common::explained(&shed, "Wipe the seat on the bike."), common::triple("D_GA", "bike", "-"));
    // The stool said in its own word stays the stool, which is not in sight.
    assert_eq!(common::explained(&shed, "Wipe the stool on the bike.").0, "D_SO");
}
