//! The sixth round of the embedded matcher (issue 12), on a scene written for these tests and
//! nothing else: a music room whose domain calls its skills `lift`, `set_down`, `start_heater`,
//! `stop_heater`, `play_radio`, `open_chest` and `close_chest`.
//!
//! Mechanisms, one test each:
//! - a first phrase headed by a noun of a setting, a measure or a content (`aspect` in the
//!   lexicon: "the volume", "the station", "a page") that names no class is about the thing it
//!   belongs to: a later phrase that names a known class ("... on the radio"), else the words
//!   before it ("the radio volume"); an unknown thing that is no aspect stays unknown;
//! - locking and unlocking are no kinds of closing and opening (the `close` and `open` action
//!   concepts no longer list them): a room that can only shut a chest cannot lock it;
//! - a verb of putting with a particle of on or off and no place ("put the heater on") switches
//!   the thing, as "turn ... on" does; with a place ("put the mug on the bench") it stays putting;
//! - a guess by meaning alone relates the verb said to a skill's verb one hop below one of its
//!   main senses ("open" for `unlatch`), not one above it ("unlock" is no `open_chest`) nor
//!   below a rarer sense ("fill the sink up" is no `plug_sink`, plugging being a kind of
//!   filling up a hole);
//! - a lone verb of putting that needs a place (`placing` in the lexicon: put, set, lay) said
//!   with one object and no place or particle ("set the alarm clock for seven") names no skill
//!   that puts a thing somewhere;
//! - a phrase that is exactly the name of one of the classes it fits ("the strip light" among
//!   lamps) names that class;
//! - `thats`, `whats`, `theres`, `wheres` (and `arent`, `wasnt`, `havent`, `hasnt`) written
//!   without the apostrophe read like the contractions.

mod common;

use reconcile_core::scene::Scene;

const DOMAIN: &str = r#"(define (domain music_room)
  (:requirements :strips :typing :negative-preconditions)
  (:types thing surface heater player chest lamp basin - object)
  (:predicates
    (hand_empty)
    (carrying ?t - thing)
    (resting_on ?t - thing ?s - surface)
    (warming ?h - heater)
    (playing ?p - player)
    (chest_shut ?c - chest)
    (lit ?l - lamp)
    (plugged ?b - basin))
  (:action lift
    :parameters (?t - thing ?s - surface)
    :precondition (and (hand_empty) (resting_on ?t ?s))
    :effect (and (carrying ?t) (not (hand_empty)) (not (resting_on ?t ?s))))
  (:action set_down
    :parameters (?t - thing ?s - surface)
    :precondition (carrying ?t)
    :effect (and (resting_on ?t ?s) (hand_empty) (not (carrying ?t))))
  (:action start_heater
    :parameters (?h - heater)
    :precondition (not (warming ?h))
    :effect (warming ?h))
  (:action stop_heater
    :parameters (?h - heater)
    :precondition (warming ?h)
    :effect (not (warming ?h)))
  (:action play_radio
    :parameters (?p - player)
    :precondition (not (playing ?p))
    :effect (playing ?p))
  (:action open_chest
    :parameters (?c - chest)
    :precondition (chest_shut ?c)
    :effect (not (chest_shut ?c)))
  (:action close_chest
    :parameters (?c - chest)
    :precondition (not (chest_shut ?c))
    :effect (chest_shut ?c))
  (:action lamp_on
    :parameters (?l - lamp)
    :precondition (not (lit ?l))
    :effect (lit ?l))
  (:action plug_sink
    :parameters (?b - basin)
    :precondition (not (plugged ?b))
    :effect (plugged ?b)))
"#;

const SCENE_JSON: &str = r#"{
  "format": "reconcile-scene/1",
  "name": "music room",
  "domain": "music_room.pddl",
  "object_database": [
    {"class": "mug", "type": "thing", "description": "tea mug"},
    {"class": "songbook", "type": "thing", "description": "song book"},
    {"class": "bench", "type": "surface", "description": "piano bench"},
    {"class": "oil_heater", "type": "heater", "description": "oil heater"},
    {"class": "valve_radio", "type": "player", "description": "valve radio"},
    {"class": "music_chest", "type": "chest", "description": "music chest"},
    {"class": "paperback", "type": "thing"},
    {"class": "alarm_clock", "type": "thing", "description": "travel alarm clock"},
    {"class": "photo_album", "type": "thing"},
    {"class": "strip_light", "type": "lamp"},
    {"class": "fairy_lights", "type": "lamp"},
    {"class": "sink", "type": "basin", "description": "hand basin"}
  ],
  "world_model": {
    "instances": [
      {"id": "mug$1", "class": "mug"},
      {"id": "songbook$6", "class": "songbook"},
      {"id": "bench$2", "class": "bench"},
      {"id": "oil_heater$3", "class": "oil_heater"},
      {"id": "valve_radio$4", "class": "valve_radio"},
      {"id": "music_chest$5", "class": "music_chest"},
      {"id": "paperback$7", "class": "paperback"},
      {"id": "alarm_clock$12", "class": "alarm_clock"},
      {"id": "photo_album$8", "class": "photo_album"},
      {"id": "strip_light$9", "class": "strip_light"},
      {"id": "fairy_lights$10", "class": "fairy_lights"},
      {"id": "sink$11", "class": "sink"}
    ],
    "state": ["(hand_empty)", "(resting_on mug$1 bench$2)", "(resting_on songbook$6 bench$2)", "(resting_on alarm_clock$12 bench$2)", "(chest_shut music_chest$5)"]
  }
}"#;

fn scene() -> Scene {
    common::inline_scene("music_room.json", SCENE_JSON, "music_room.pddl", DOMAIN)
}

/// The divergence, the class and the skill of the answer (`-` for none).
fn explained(query: &str) -> (String, String, String) {
    common::explained(&scene(), query)
}

#[test]
fn a_setting_of_a_thing_is_about_the_thing() {
    let table: &[(&str, &str, &str)] = &[
        // A later phrase names the thing the setting belongs to.
        ("Why won't you turn the volume up on the radio?", "D_GA", "valve_radio"),
        ("Why can't you change the station on the valve radio?", "D_GA", "valve_radio"),
        ("Read me a chapter of the songbook, please.", "D_GA", "songbook"),
        // The words before the setting name the thing.
        ("Turn the radio volume down a bit.", "D_GA", "valve_radio"),
        ("Can you turn the heater temperature up?", "D_GA", "oil_heater"),
    ];
    for (query, divergence, class) in table {
        let (d, c, _) = explained(query);
        assert_eq!((d.as_str(), c.as_str()), (*divergence, *class), "{query}");
    }
    // "Volume" also names a book: with a later phrase it is the radio's; alone it is asked about.
    assert_eq!(explained("Turn the volume up.").0, "?");
    // A setting of nothing the robot knows, and an unknown thing that is no setting, stay
    // unknown.
    assert_eq!(explained("Turn the brightness up.").0, "D_GO");
    assert_eq!(explained("Why can't you put the stapler on the bench?").0, "D_GO");
}

#[test]
fn locking_is_not_closing() {
    assert_eq!(explained("Why won't you lock the music chest?").0, "D_GA");
    assert_eq!(explained("Why can't you unlock the music chest?").0, "D_GA");
    // Shutting and opening still name the room's own skills.
    assert_eq!(
        explained("Why can't you open the music chest?"),
        ("FD".into(), "music_chest".into(), "open_chest".into())
    );
    assert_eq!(explained("Shut the music chest.").2, "close_chest");
}

#[test]
fn put_it_on_without_a_place_switches_it() {
    assert_eq!(
        explained("Why can't you put the heater on?"),
        ("FD".into(), "oil_heater".into(), "start_heater".into())
    );
    assert_eq!(
        explained("Put the oil heater on, it's cold."),
        ("FD".into(), "oil_heater".into(), "start_heater".into())
    );
    // With a place, "put ... on" is putting.
    assert_ne!(explained("Put the mug on the bench.").2, "start_heater");
    assert_ne!(explained("Put the mug on the bench.").2, "stop_heater");
}

#[test]
fn contractions_without_the_apostrophe_read_as_contractions() {
    let pairs: &[(&str, &str)] = &[
        ("Lift the mug thats on the bench.", "Lift the mug that's on the bench."),
        ("whats stopping you from playing the radio", "what's stopping you from playing the radio"),
        ("theres a heater, why wont you start it", "there's a heater, why won't you start it"),
    ];
    for (plain, apostrophe) in pairs {
        assert_eq!(explained(plain), explained(apostrophe), "{plain}");
    }
    assert_eq!(explained("Lift the mug thats on the bench.").1, "mug");
}

#[test]
fn a_guess_by_meaning_goes_only_down_from_a_main_sense() {
    assert_eq!(explained("Fill the sink up.").0, "D_GA");
    assert_eq!(explained("Why can't you plug the sink?"), ("FD".into(), "sink".into(), "plug_sink".into()));
}

#[test]
fn the_very_name_of_a_class_names_it() {
    assert_eq!(explained("Switch the strip light on."), ("FD".into(), "strip_light".into(), "lamp_on".into()));
    assert_eq!(explained("Why won't you turn the fairy lights on?").1, "fairy_lights");
}

#[test]
fn set_without_a_place_is_no_putting() {
    assert_eq!(explained("Why won't you set the alarm clock for seven?").0, "D_GA");
    assert_eq!(explained("Can you set the alarm clock for six?").0, "D_GA");
    // With a particle or a place it is putting.
    assert_eq!(explained("Set the alarm clock down on the bench.").2, "set_down");
    assert_eq!(explained("Why can't you put the alarm clock on the bench?").2, "set_down");
}
