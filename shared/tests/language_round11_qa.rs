//! The eleventh round of the embedded matcher's reading of a sentence (helper QA): which clause
//! of several is the request, what a noun's `'s` is, adjuncts of time and manner, and the claims
//! of a rebuttal with several clauses. Sentences of these tests only; the state choice is checked
//! on a scene written for them (a conservatory fountain).
//!
//! Mechanisms, one table test and one negative case each:
//! - a noun's `'s` before a participle, a particle or a state word is "is"/"has" ("the toaster's
//!   smoking"), before a noun a possessive ("the baby's bottle");
//! - a clause of evidence (what the person has done, how things are) loses to the request, and a
//!   question of where a thing is ("any tea towels about?") to nothing but a request put to the
//!   robot;
//! - after "won't"/"isn't" and the thing, the verb it does not do is the action ("why won't the
//!   blender blend");
//! - times and adverbs of manner or place are no objects ("overnight", "together", "anywhere",
//!   "on board", "an hour ago"), a number inside a name stays;
//! - "let" before a thing is a verb ("let the awning down");
//! - "the one with ..." after a comma describes the thing named before;
//! - a rebuttal's clause after "and" that opens with a participle shares the subject before; a
//!   part "on it" is a state of the thing; a thing put in another is the other's state; a particle
//!   before a noun leads a place; a clause of the circumstances ("when we moved the table") names
//!   no thing; a one-word subject's perfect ("Sam's hooked the hose up") reads as "I have ...";
//! - a subordinating word that is no preposition before a phrase opens a clause of the
//!   circumstances ("before this sun burns me");
//! - a state said in two words chooses the predicate that has both ("the cap's on it").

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

fn first_object(query: &str) -> String {
    objects(query).into_iter().next().unwrap_or_default()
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

#[test]
fn a_nouns_s_before_a_state_is_a_verb() {
    for (q, verb, thing) in [
        ("The toaster's smoking, unplug it.", "unplug", "toaster"),
        ("The sink's blocked up again, clear it out.", "clear out", "sink"),
        ("The kite's tangled, sort it out for me.", "sort out", "kite"),
    ] {
        assert_eq!(action(q).as_deref(), Some(verb), "{q}");
        assert_eq!(first_object(q), thing, "{q}");
    }
}

#[test]
fn a_nouns_s_before_a_noun_is_a_possessive() {
    assert_eq!(objects("Fetch the baby's bottle."), ["baby bottle"]);
    let q = "Bring grandma's warm cardigan over.";
    assert_eq!(action(q).as_deref(), Some("bring over"));
    assert_eq!(objects(q), ["warm cardigan"]);
    // The whole a described part belongs to stays.
    assert!(objects("Fetch the teapot's chipped lid.").iter().any(|o| o.contains("teapot")));
}

#[test]
fn the_request_outranks_the_evidence() {
    for (q, verb, thing) in [
        ("Why isn't the dishwasher doing anything? I loaded the plates an hour ago.", None, "dishwasher"),
        ("I've spilt the juice, is the mop still here?", None, "mop"),
        ("Where has the colander gone? These carrots need draining.", None, "colander"),
        ("Any tea towels about? The mugs are wet.", None, "tea towels"),
    ] {
        let verb = verb.or((q.starts_with("Why")).then_some("turn on"));
        assert_eq!(action(q).as_deref(), verb, "{q}");
        assert_eq!(objects(q), [thing], "{q}");
    }
}

#[test]
fn a_request_to_the_robot_outranks_a_question_of_where() {
    let q = "Where's the colander? Bring it to the sink, please.";
    assert_eq!(action(q).as_deref(), Some("bring"));
}

#[test]
fn the_verb_a_thing_will_not_do_is_the_action() {
    for (q, verb, thing) in [
        ("Why won't the blender blend?", "blend", "blender"),
        ("why isn't the oven heating up", "heat up", "oven"),
        ("Why isn't the bread maker baking?", "bake", "bread maker"),
    ] {
        assert_eq!(action(q).as_deref(), Some(verb), "{q}");
        assert_eq!(objects(q), [thing], "{q}");
    }
}

#[test]
fn no_negation_or_a_person_is_no_verb_of_the_thing() {
    assert_eq!(action("Why is the oven heating up?"), None);
    assert_eq!(action("Why won't you wash the blender?").as_deref(), Some("wash"));
}

#[test]
fn times_and_adverbs_are_no_objects() {
    for (q, things) in [
        ("Have you got the corkscrew anywhere?", &["corkscrew"][..]),
        ("Glue the vase together.", &["vase"]),
        ("Leave the casserole in the oven overnight.", &["casserole", "oven"]),
        ("Have we got any batteries on board?", &["batteries"]),
        ("Reheat the soup, I made it two hours ago.", &["soup"]),
        ("Tip the stool forward.", &["stool"]),
    ] {
        assert_eq!(objects(q), things, "{q}");
    }
}

#[test]
fn a_number_or_a_day_inside_a_name_stays() {
    assert_eq!(objects("Grab the grade two exam paper."), ["grade two exam paper"]);
    assert_eq!(objects("Find the Sunday paper."), ["sunday paper"]);
}

#[test]
fn let_before_a_thing_is_a_verb() {
    assert_eq!(action("Let the awning down.").as_deref(), Some("let down"));
    assert_eq!(objects("Let the awning down."), ["awning"]);
    assert_eq!(action("Let the hens out, it's sunny.").as_deref(), Some("let out"));
}

#[test]
fn let_before_a_person_frames_the_request() {
    assert_ne!(action("Let me see the menu.").as_deref().map(|a| a.starts_with("let")), Some(true));
}

#[test]
fn the_one_with_describes_the_thing_before() {
    let q = "Get the jar out of the fridge, the one with the pickles in.";
    assert_eq!(action(q).as_deref(), Some("get"));
    assert_eq!(objects(q), ["jar with the pickles", "fridge"]);
}

#[test]
fn a_description_of_its_own_is_not_merged() {
    let q = "Get the jar out of the fridge, the glass one.";
    assert_eq!(objects(q), ["jar", "fridge", "glass one"]);
}

#[test]
fn a_plural_subject_linked_to_a_state_ends_its_phrase() {
    let q = "The cushions look flat, plump them up.";
    assert_eq!(action(q).as_deref(), Some("plump up"));
    assert_eq!(first_object(q), "cushions");
    // A singular noun before "sound" is a name of its own.
    assert_eq!(objects("Turn the tv sound down."), ["tv sound"]);
}

#[test]
fn rebuttal_clauses_read_into_claims() {
    for (text, wanted) in [
        ("The heater's switched on.", &["heater|on|false"][..]),
        ("The fan's back on.", &["fan|back on|false"]),
        ("The fan's on at the socket.", &["fan|on|false"]),
        ("The kettle's filled and switched on.", &["kettle|filled|false", "kettle|on|false"]),
        ("The lid's on it.", &["-|lid on|false"]),
        ("I put fresh batteries in the remote.", &["remote|fresh batteries in|false"]),
        ("I tipped the water down the drain.", &["water|tipped|false"]),
        ("Sam's hooked the hose up.", &["hose|hooked up|false"]),
    ] {
        assert_eq!(claims(text), wanted, "{text}");
    }
}

#[test]
fn rebuttal_clauses_that_must_not_be_read_so() {
    // A place of the lid, not a state of the thing.
    assert_eq!(claims("The lid is on the table."), ["-|on the table|false"]);
    // A pronoun put somewhere is a movement, not a state of the place.
    assert_eq!(claims("I put it in the drawer."), ["-|put|false"]);
    // A particle that is no preposition, before a place, keeps the place as a relation.
    let back = rebuttal("The colander is back in the cupboard.");
    assert!(back.claims.iter().any(|c| c.other.as_ref().is_some_and(|o| o.text == "cupboard")), "{:?}", back.claims);
    // "has got" is having: no perfect of a person.
    assert_eq!(claims("The router's got its light on."), ["router got light|on|false"]);
    // A clause of the circumstances names no thing; one that opens the rebuttal still does.
    let moved = rebuttal("It fell behind the sofa when we moved the table.");
    assert!(moved.objects.iter().all(|o| o.text != "table"), "{:?}", moved.objects);
    assert_eq!(claims("When I looked, the fridge was shut."), ["fridge|open|true"]);
}

const DOMAIN: &str = r#"(define (domain conservatory)
  (:requirements :strips :typing :negative-preconditions)
  (:types fountain - object)
  (:predicates
    (cap_on ?f - fountain)
    (mains_on)
    (jets_on ?f - fountain))
  (:action fit_cap
    :parameters (?f - fountain)
    :precondition (not (cap_on ?f))
    :effect (cap_on ?f))
  (:action mains_switch_on
    :parameters ()
    :precondition (not (mains_on))
    :effect (mains_on))
  (:action start_fountain
    :parameters (?f - fountain)
    :precondition (and (cap_on ?f) (mains_on) (not (jets_on ?f)))
    :effect (jets_on ?f)))"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "conservatory",
  "domain": "conservatory.pddl",
  "object_database": [
    {"class": "fountain", "type": "fountain", "description": "garden fountain"}
  ],
  "world_model": {
    "instances": [{"id": "fountain$1", "class": "fountain"}],
    "state": []
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("conservatory.json", SCENE_JSON, "conservatory.pddl", DOMAIN)
}

#[test]
fn a_state_of_two_words_chooses_the_predicate_with_both() {
    let s = scene();
    let r = common::recovered(&s, "Start the fountain.", "The cap's on it and the mains is on.");
    assert_eq!(common::changes(&r), ["+(cap_on fountain$1)", "+(mains_on)"]);
}

#[test]
fn a_state_of_one_word_stays_unsure() {
    let s = scene();
    let r = common::recovered(&s, "Start the fountain.", "It's on.");
    assert!(!common::changes(&r).contains(&"+(cap_on fountain$1)".to_owned()), "{:?}", common::changes(&r));
}

#[test]
fn a_clause_of_when_with_a_phrase_for_subject_is_left_out() {
    let q = "Pass the sunscreen before this sun burns me.";
    assert_eq!(action(q).as_deref(), Some("pass"));
    assert_eq!(objects(q), ["sunscreen"]);
    // Before the action, the clause is read as it was: no action is lost.
    assert!(action("Before the guests arrive, hoover the rug.").is_some());
}
