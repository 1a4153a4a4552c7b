//! The eighth round of the embedded matcher's query reading, on a scene written for these tests
//! and nothing else: a bike shed whose domain names some skills after a part or a content of
//! their object (`unclip_pannier`, `ring_bell`, `fit_mudguards`, `raise_saddle`).
//!
//! Mechanisms, one test each:
//! - a bare noun ("a saw", "a tin") names alike every class whose name, description or type it
//!   heads, or that is a one-sense kind of it one step down (a hacksaw is a saw), wherever the
//!   word came from; a phrase "of" its contents picks one of those that fit ("the tin of linseed
//!   oil");
//! - a phrase that names no class, attached to a known thing ("the panniers *off* the bike", "the
//!   *bike* bell"), is about that thing when one of its skills names the phrase's head; taking it
//!   out or off (or with a verb of undoing) is the skill that makes its state false, and a
//!   particle picks the skill that leaves the state as it says ("put the saddle back *up*");
//!   a part the lexicon knows ("the *door* on the locker") stands for its thing with no skill
//!   naming it; a later phrase that a skill of the object names ("on its *hook*") is a word of
//!   the action;
//! - a clause opened by a subordinating word and a subject ("before I ...", "when I ...") gives
//!   neither the action nor the object; a frame word that is a verb with its particle ("won't
//!   *come on*") is the action; two phrases side by side after a comma ("the cat needs a nap")
//!   are a clause of their own; a verb that is a way of switching off ("kill") switches off.

mod common;

use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain bike_shed)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing - object tool tin - thing bike lamp blind locker - object)
  (:predicates
    (hand_empty)
    (holding ?t - thing)
    (pannier_clipped ?b - bike)
    (mudguards_fitted ?b - bike)
    (saddle_down ?b - bike)
    (lamp_lit ?l - lamp)
    (blind_down ?b - blind)
    (locker_open ?l - locker))
  (:action pick_up
    :parameters (?t - thing)
    :precondition (hand_empty)
    :effect (and (holding ?t) (not (hand_empty))))
  (:action hand_over
    :parameters (?t - thing)
    :precondition (holding ?t)
    :effect (and (hand_empty) (not (holding ?t))))
  (:action clip_pannier
    :parameters (?b - bike)
    :precondition (not (pannier_clipped ?b))
    :effect (pannier_clipped ?b))
  (:action unclip_pannier
    :parameters (?b - bike)
    :precondition (pannier_clipped ?b)
    :effect (not (pannier_clipped ?b)))
  (:action fit_mudguards
    :parameters (?b - bike)
    :precondition (not (mudguards_fitted ?b))
    :effect (mudguards_fitted ?b))
  (:action ring_bell
    :parameters (?b - bike)
    :precondition (hand_empty)
    :effect (hand_empty))
  (:action lower_saddle
    :parameters (?b - bike)
    :precondition (not (saddle_down ?b))
    :effect (saddle_down ?b))
  (:action raise_saddle
    :parameters (?b - bike)
    :precondition (saddle_down ?b)
    :effect (not (saddle_down ?b)))
  (:action lamp_on
    :parameters (?l - lamp)
    :precondition (hand_empty)
    :effect (lamp_lit ?l))
  (:action lamp_off
    :parameters (?l - lamp)
    :precondition (lamp_lit ?l)
    :effect (not (lamp_lit ?l)))
  (:action hang_on_hook
    :parameters (?t - tool)
    :precondition (holding ?t)
    :effect (and (hand_empty) (not (holding ?t))))
  (:action draw_blind_down
    :parameters (?b - blind)
    :precondition (not (blind_down ?b))
    :effect (blind_down ?b))
  (:action wind_blind_up
    :parameters (?b - blind)
    :precondition (blind_down ?b)
    :effect (not (blind_down ?b)))
  (:action open_locker
    :parameters (?l - locker)
    :precondition (not (locker_open ?l))
    :effect (locker_open ?l)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "bike shed",
  "domain": "bike_shed.pddl",
  "object_database": [
    {"class": "hacksaw", "type": "tool", "description": "junior hacksaw"},
    {"class": "bow_saw", "type": "tool", "description": "bow saw for logs"},
    {"class": "trowel", "type": "tool"},
    {"class": "bulb_planter", "type": "tool", "description": "bulb planting trowel"},
    {"class": "linseed_oil", "type": "tin", "description": "tin of linseed oil"},
    {"class": "wd40", "type": "tin"},
    {"class": "touring_bike", "type": "bike", "description": "touring bicycle"},
    {"class": "shed_lamp", "type": "lamp", "description": "shed lamp"},
    {"class": "roller_blind", "type": "blind", "description": "window roller blind"},
    {"class": "steel_locker", "type": "locker", "description": "steel locker"}
  ],
  "dictionary": {"wd40": "lubricating spray"},
  "world_model": {
    "instances": [
      {"id": "hacksaw$1", "class": "hacksaw"},
      {"id": "bow_saw$2", "class": "bow_saw"},
      {"id": "trowel$3", "class": "trowel"},
      {"id": "bulb_planter$4", "class": "bulb_planter"},
      {"id": "linseed_oil$5", "class": "linseed_oil"},
      {"id": "wd40$6", "class": "wd40"},
      {"id": "touring_bike$7", "class": "touring_bike"},
      {"id": "shed_lamp$8", "class": "shed_lamp"},
      {"id": "roller_blind$9", "class": "roller_blind"},
      {"id": "steel_locker$10", "class": "steel_locker"}
    ],
    "state": ["(hand_empty)", "(pannier_clipped touring_bike$7)", "(saddle_down touring_bike$7)",
      "(lamp_lit shed_lamp$8)", "(blind_down roller_blind$9)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("bike_shed.json", SCENE_JSON, "bike_shed.pddl", DOMAIN)
}

/// The divergence, the class and the skill of the answer (`-` for none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

/// The candidates of a question back.
fn asked(query: &str) -> Vec<String> {
    common::asked(&scene(), query)
}

#[test]
fn a_bare_noun_fits_every_class_it_heads_alike() {
    // A description's head ("bow saw") and a one-sense kind one step down (a hacksaw).
    assert_eq!(asked("Pass me the saw."), ["bow_saw", "hacksaw"]);
    // A description's head and the type alone, for a class whose own name is another noun.
    assert_eq!(asked("Could you hand me a tin?"), ["linseed_oil", "wd40"]);
    // A modifier tells them apart.
    assert_eq!(explained("Pass me the bow saw.").1, "bow_saw");
    // The class of that very name and a class whose description it heads fit alike.
    assert_eq!(asked("Pass me the trowel."), ["bulb_planter", "trowel"]);
    // What the tin holds says which tin.
    assert_eq!(explained("Pass me the tin of linseed oil.").1, "linseed_oil");
}

#[test]
fn a_part_named_by_a_skill_of_the_thing_it_is_on() {
    // Taken off: the skill that makes the part's state false.
    assert_eq!(
        explained("Take the panniers off the bike, would you?"),
        ("FD".into(), "touring_bike".into(), "unclip_pannier".into())
    );
    // A verb of undoing ("un-do") takes it off too.
    assert_eq!(explained("Undo the panniers on the bike.").2, "unclip_pannier");
    // A compound: the noun before the head names the thing.
    assert_eq!(explained("Ring the bike bell."), ("FD".into(), "touring_bike".into(), "ring_bell".into()));
    // Put in: the skill that makes it true.
    assert_eq!(
        explained("Pop some mudguards on the bicycle."),
        ("FD".into(), "touring_bike".into(), "fit_mudguards".into())
    );
    // A particle says the state the skill leaves.
    assert_eq!(explained("Put the bike saddle back up."), ("FD".into(), "touring_bike".into(), "raise_saddle".into()));
    // So it does for the object's own skill: "up" undoes `blind_down`.
    assert_eq!(explained("Put the roller blind up."), ("FD".into(), "roller_blind".into(), "wind_blind_up".into()));
    // A thing that a skill of the object names is a word of the action, not an unknown object.
    assert_eq!(explained("Hang the hacksaw up on its hook."), ("D_SA".into(), "hacksaw".into(), "hang_on_hook".into()));
    // A part the lexicon knows ("door") stands for the thing it is on, with no skill naming it.
    assert_eq!(
        explained("Open the door on the steel locker."),
        ("FD".into(), "steel_locker".into(), "open_locker".into())
    );
    // No skill of the bike names a sticker: the sticker is an object the robot does not know.
    let (d, c, _) = explained("Take the sticker off the bike.");
    assert_eq!((d.as_str(), c.as_str()), ("D_GO", "-"));
}

#[test]
fn a_subordinate_clause_gives_neither_action_nor_object() {
    // "plant" and "bulbs" are the circumstances, not the object.
    let (d, c, a) = explained("Could you pass me the bow saw before I plant the bulbs?");
    assert_eq!((c.as_str(), a.as_str()), ("bow_saw", "hand_over"), "{d}");
    // "when I press it" does not make "press" the action; "come on" is.
    assert_eq!(explained("Why won't the shed lamp come on when I press it?").2, "lamp_on");
    // A way of switching off ("kill") switches off; "the cat needs a nap" is a clause of its own.
    assert_eq!(
        explained("Kill the shed lamp, the cat needs a nap."),
        ("FD".into(), "shed_lamp".into(), "lamp_off".into())
    );
    // Without a subject after it, "before" opens no clause: "lunch" is still read as an object.
    assert_eq!(explained("Pass me the bow saw before lunch.").0, "D_GO");
}
