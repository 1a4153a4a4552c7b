//! The eleventh round of the embedded matcher's grounding (helper QB), on a scene written for
//! these tests and nothing else: a campsite with a campervan, a projector, a garden shed, an
//! awning, a bread bin and a few things to fetch.
//!
//! Mechanisms, one test each (with a case where it must not fire):
//! - a part named alone that no class names, whose word the domain's predicates or skills of one
//!   parameter name (`(hold_open ?v - van)`, `hide_captions`), is the one thing they take: "open
//!   the hold" is about the campervan; as a place too ("out of the hold");
//! - a plural that is a lemma of its own sense ("drawers", underwear) names what its regular
//!   singular names when it names nothing itself;
//! - a noun before the head that is a kind one step above a candidate's own such noun ("herb"
//!   for "rosemary seedling") agrees with it;
//! - a part's word names a skill whose name has a narrower noun for it ("the catch" for
//!   `unlatch_shed`: a latch is a catch);
//! - a part word that names a class only by what that class has ("cool box *with a lid*") is the
//!   part of the thing named after it ("the lid on the bread bin");
//! - a phrasal verb's particle names the skill of the object that leaves its state that way
//!   ("pull the awning down" for `lower_awning`, which makes `(awning_up ?a)` false), whatever
//!   the verb; not a skill whose name says a part not said;
//! - "switch it on" names the skill whose one effect makes the whole thing's state `on`
//!   (`(projector_on ?p)`), before one named only by an action concept's member (`start`);
//! - a verb that is a word of a skill's own name ("cut" of `cut_rope`) is no way of switching
//!   off, and a result said with no particle names no skill against a verb of its own ("cut the
//!   rope" is not `rope_up`, which makes `(roped ?t)`);
//! - "undo the X" is the verb that reverses X's verb (`unlock`), when the lexicon has it;
//! - "some pegs" that fit several classes none of which is in sight, put into a thing whose
//!   skill names them (`peg_awning`), are a content of that thing;
//! - a direction word of the query ("get the lid *off*") tells apart two skills of the object
//!   its other words name alike; an opposite particle said ("take the pad *off*") denies a skill
//!   whose result it contradicts (`refit_pad` makes `(pad_on ?b)`).

mod common;

use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain campsite)
  (:requirements :strips :typing :negative-preconditions)
  (:types item - object van projector shed awning bin box cabinet trailer bench - object)
  (:predicates
    (hand_free)
    (in_hand ?i - item)
    (in_hold ?i - item ?v - van)
    (hold_open ?v - van)
    (van_locked ?v - van)
    (step_out ?v - van)
    (captions_on ?p - projector)
    (projector_on ?p - projector)
    (showing ?p - projector)
    (shed_latched ?s - shed)
    (awning_up ?a - awning)
    (bin_lid_on ?b - bin)
    (hatch_open ?c - cabinet)
    (vent_open ?v - van)
    (roped ?t - trailer)
    (pegged ?a - awning)
    (pad_on ?b - bench)
    (bench_folded ?b - bench))
  (:action pick_up
    :parameters (?i - item)
    :precondition (hand_free)
    :effect (and (in_hand ?i) (not (hand_free))))
  (:action fetch_from_hold
    :parameters (?i - item ?v - van)
    :precondition (and (hand_free) (in_hold ?i ?v) (hold_open ?v))
    :effect (and (in_hand ?i) (not (hand_free)) (not (in_hold ?i ?v))))
  (:action open_hold
    :parameters (?v - van)
    :precondition (and (not (hold_open ?v)) (not (van_locked ?v)))
    :effect (hold_open ?v))
  (:action close_hold
    :parameters (?v - van)
    :precondition (hold_open ?v)
    :effect (not (hold_open ?v)))
  (:action unlock_van
    :parameters (?v - van)
    :precondition (van_locked ?v)
    :effect (not (van_locked ?v)))
  (:action fold_step_in
    :parameters (?v - van)
    :precondition (step_out ?v)
    :effect (not (step_out ?v)))
  (:action show_captions
    :parameters (?p - projector)
    :precondition (and (projector_on ?p) (not (captions_on ?p)))
    :effect (captions_on ?p))
  (:action hide_captions
    :parameters (?p - projector)
    :precondition (captions_on ?p)
    :effect (not (captions_on ?p)))
  (:action power_projector_on
    :parameters (?p - projector)
    :precondition (not (projector_on ?p))
    :effect (projector_on ?p))
  (:action start_show
    :parameters (?p - projector)
    :precondition (and (projector_on ?p) (not (showing ?p)))
    :effect (showing ?p))
  (:action unlatch_shed
    :parameters (?s - shed)
    :precondition (shed_latched ?s)
    :effect (not (shed_latched ?s)))
  (:action latch_shed
    :parameters (?s - shed)
    :precondition (not (shed_latched ?s))
    :effect (shed_latched ?s))
  (:action raise_awning
    :parameters (?a - awning)
    :precondition (not (awning_up ?a))
    :effect (awning_up ?a))
  (:action lower_awning
    :parameters (?a - awning)
    :precondition (awning_up ?a)
    :effect (not (awning_up ?a)))
  (:action fit_bin_lid
    :parameters (?b - bin)
    :precondition (not (bin_lid_on ?b))
    :effect (bin_lid_on ?b))
  (:action lift_bin_lid
    :parameters (?b - bin)
    :precondition (bin_lid_on ?b)
    :effect (not (bin_lid_on ?b)))
  (:action open_hatch
    :parameters (?c - cabinet)
    :precondition (not (hatch_open ?c))
    :effect (hatch_open ?c))
  (:action cut_rope
    :parameters (?t - trailer)
    :precondition (roped ?t)
    :effect (not (roped ?t)))
  (:action rope_up
    :parameters (?t - trailer)
    :precondition (not (roped ?t))
    :effect (roped ?t))
  (:action peg_awning
    :parameters (?a - awning)
    :precondition (not (pegged ?a))
    :effect (pegged ?a))
  (:action strip_pad
    :parameters (?b - bench)
    :precondition (pad_on ?b)
    :effect (not (pad_on ?b)))
  (:action refit_pad
    :parameters (?b - bench)
    :precondition (not (pad_on ?b))
    :effect (pad_on ?b))
  (:action fold_bench
    :parameters (?b - bench)
    :precondition (not (bench_folded ?b))
    :effect (bench_folded ?b))
  (:action pull_drawer_out
    :parameters (?b - box)
    :precondition (hand_free)
    :effect (hand_free)))"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "campsite",
  "domain": "campsite.pddl",
  "object_database": [
    {"class": "westfalia", "type": "van"},
    {"class": "beamer", "type": "projector", "description": "film projector"},
    {"class": "garden_shed", "type": "shed", "description": "garden shed"},
    {"class": "awning", "type": "awning", "description": "roll-out awning"},
    {"class": "bread_bin", "type": "bin", "description": "bread bin"},
    {"class": "cool_box", "type": "item", "description": "cool box with a lid"},
    {"class": "drawer_unit", "type": "box", "description": "drawer unit"},
    {"class": "kite", "type": "item", "description": "stunt kite"},
    {"class": "rosemary_seedling", "type": "item", "description": "rosemary seedling"},
    {"class": "thyme_seedling", "type": "item", "description": "thyme seedling"},
    {"class": "gas_cabinet", "type": "cabinet", "description": "gas bottle cabinet"},
    {"class": "box_trailer", "type": "trailer", "description": "box trailer"},
    {"class": "picnic_bench", "type": "bench", "description": "folding picnic bench"},
    {"class": "tent_pegs", "type": "item", "description": "tent pegs"},
    {"class": "clothes_pegs", "type": "item", "description": "clothes pegs"}
  ],
  "dictionary": {"westfalia": "campervan"},
  "world_model": {
    "instances": [
      {"id": "westfalia$1", "class": "westfalia"},
      {"id": "beamer$2", "class": "beamer"},
      {"id": "garden_shed$3", "class": "garden_shed"},
      {"id": "awning$4", "class": "awning"},
      {"id": "bread_bin$5", "class": "bread_bin"},
      {"id": "cool_box$6", "class": "cool_box"},
      {"id": "drawer_unit$7", "class": "drawer_unit"},
      {"id": "kite$8", "class": "kite"},
      {"id": "rosemary_seedling$9", "class": "rosemary_seedling"},
      {"id": "thyme_seedling$10", "class": "thyme_seedling"},
      {"id": "gas_cabinet$11", "class": "gas_cabinet"},
      {"id": "box_trailer$12", "class": "box_trailer"},
      {"id": "picnic_bench$13", "class": "picnic_bench"}
    ],
    "state": ["(hand_free)", "(van_locked westfalia$1)", "(in_hold kite$8 westfalia$1)",
              "(captions_on beamer$2)", "(shed_latched garden_shed$3)", "(awning_up awning$4)",
              "(bin_lid_on bread_bin$5)", "(roped box_trailer$12)", "(pad_on picnic_bench$13)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("campsite.json", SCENE_JSON, "campsite.pddl", DOMAIN)
}

/// The divergence (`?` for a question back), the class and the skill of the answer (`-` for
/// none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

fn triple(d: &str, c: &str, a: &str) -> (String, String, String) {
    common::triple(d, c, a)
}

#[test]
fn a_part_the_models_name_is_the_one_thing_they_take() {
    for (q, expected) in [
        // `open_hold` needs the van unlocked.
        ("Open the hold, please.", triple("D_SA", "westfalia", "open_hold")),
        ("Turn the captions off.", triple("FD", "beamer", "hide_captions")),
        // As the place a thing is taken from: the van, whose hold is shut.
        ("Fetch my kite out of the hold.", triple("D_SA", "kite", "fetch_from_hold")),
    ] {
        assert_eq!(explained(q), expected, "{q}");
    }
}

#[test]
fn a_part_the_models_name_for_several_things_or_a_kind_of_its_own_is_unknown() {
    // `(hatch_open ?c - cabinet)` and no hatch of the van: one thing, the cabinet; but a noun
    // before the head makes a thing of its own ("the roof vent" is no vent of the van's).
    assert_eq!(explained("Open the hatch.").1, "gas_cabinet");
    assert_eq!(explained("Open the roof vent.").0, "D_GO");
    // A word no predicate or skill names stays unknown.
    assert_eq!(explained("Open the sunroof.").0, "D_GO");
}

#[test]
fn a_plural_of_its_own_sense_names_what_its_singular_names() {
    assert_eq!(explained("Pull the drawers out.").1, "drawer_unit");
    // No class is a glass: "the glasses" stay unknown.
    assert_eq!(explained("Fetch the glasses.").0, "D_GO");
}

#[test]
fn a_noun_one_kind_above_a_candidates_noun_agrees_with_it() {
    assert_eq!(common::asked(&scene(), "Fetch the herb seedling."), ["rosemary_seedling", "thyme_seedling"]);
    // A tree is no kind above rosemary or thyme: no class.
    assert_eq!(explained("Fetch the tree seedling.").0, "D_GO");
}

#[test]
fn a_part_is_named_by_a_skill_with_a_narrower_word_for_it() {
    // A latch is a catch: `unlatch_shed` names "the catch"; the shed is latched, so it can.
    assert_eq!(explained("Release the catch on the garden shed.").0, "FD");
    assert_eq!(explained("Release the catch on the garden shed.").1, "garden_shed");
    // A fastener is two steps above a latch: no skill of the shed names it.
    assert_ne!(explained("Release the fastener on the garden shed.").1, "garden_shed");
}

#[test]
fn a_part_word_named_only_by_what_a_class_has_is_the_part_of_the_thing_after_it() {
    // "lid" names the cool box only by "with a lid": the bread bin's lid is meant, and putting
    // it back *on* is the skill that makes `(bin_lid_on ?b)` true (it is on already).
    assert_eq!(explained("Put the lid back on the bread bin."), triple("D_SA", "bread_bin", "fit_bin_lid"));
    // Without a part word, the thing before stays itself.
    assert_eq!(explained("Put the cool box on the bread bin.").1, "cool_box");
}

#[test]
fn a_particle_names_the_skill_that_leaves_the_state_so() {
    assert_eq!(explained("Pull the awning down."), triple("FD", "awning", "lower_awning"));
    assert_eq!(explained("Bring the awning down."), triple("FD", "awning", "lower_awning"));
    // "in" of `fold_step_in` is in its name, but the step is a part not said: no skill of the van.
    assert_eq!(explained("Push the campervan in.").2, "-");
}

#[test]
fn switching_on_names_the_skill_that_makes_the_whole_thing_on() {
    assert_eq!(explained("Switch the beamer on."), triple("FD", "beamer", "power_projector_on"));
    // "start" names the show, not the power.
    assert_eq!(explained("Start the beamer.").2, "start_show");
}

#[test]
fn a_verb_of_a_skills_own_name_names_it_not_a_result_or_a_switch() {
    assert_eq!(explained("Cut the rope on the box trailer."), triple("FD", "box_trailer", "cut_rope"));
    assert_eq!(explained("Slice the rope on the box trailer."), triple("FD", "box_trailer", "cut_rope"));
}

#[test]
fn undoing_a_thing_is_the_verb_that_reverses_its_verb() {
    // The van is locked: `unlock_van` can be done.
    assert_eq!(explained("Undo the lock on the campervan."), triple("FD", "westfalia", "unlock_van"));
    // No verb "unkite": no skill.
    assert_eq!(explained("Undo the kite."), triple("D_GA", "kite", "-"));
}

#[test]
fn unseen_things_put_into_a_thing_whose_skill_names_them_are_its_content() {
    assert_eq!(explained("Bang some pegs into the awning."), triple("FD", "awning", "peg_awning"));
    // No skill of the bread bin names pegs: the pegs are the object, and none is in sight.
    assert_eq!(explained("Bang some pegs into the bread bin.").0, "D_SO");
}

#[test]
fn a_direction_word_tells_apart_the_skills_of_a_part() {
    assert_eq!(explained("Get the lid off the bread bin."), triple("FD", "bread_bin", "lift_bin_lid"));
    assert_eq!(explained("Take the pad off the picnic bench."), triple("FD", "picnic_bench", "strip_pad"));
    // Without "off", the result said names the skill that puts it on (on already).
    assert_eq!(explained("Put the pad on the picnic bench."), triple("D_SA", "picnic_bench", "refit_pad"));
}
