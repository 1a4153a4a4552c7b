//! Names a person would say: a class's words in the order its description says them ("the
//! floor lamp", not "the lamp floor"), modifiers before the noun otherwise.

use reconcile_core::naming::Namer;
use reconcile_core::scene::load_scene;

const DOMAIN: &str = "(define (domain room) (:requirements :strips :typing) (:types thing)
  (:predicates (held ?x - thing)) (:action grasp :parameters (?x - thing) :effect (held ?x)))";

#[test]
fn class_names_follow_the_description_then_the_modifiers() {
    let scene = serde_json::json!({
        "format": "reconcile-scene/1",
        "domain": DOMAIN,
        "object_database": [
            {"class": "lamp_floor", "type": "thing", "description": "floor lamp with a linen shade"},
            {"class": "iron_steam", "type": "thing", "description": "Steam iron, blue"},
            {"class": "mug_green", "type": "thing", "description": "green ceramic mug"},
            {"class": "book_red", "type": "thing"},
            {"class": "towel_bath", "type": "thing", "description": "a soft towel for the bath"},
            {"class": "knife_bread", "type": "thing"},
            {"class": "tv_remote", "type": "thing"}
        ],
        "world_model": {"instances": [{"id": "lamp_floor$1", "class": "lamp_floor"}], "state": []}
    });
    let scene = load_scene("room.json", &scene.to_string(), &mut |_| Err("inline".into())).unwrap();
    let namer = Namer::new(&scene, true);
    let table = [
        ("lamp_floor", "floor lamp"),
        ("iron_steam", "steam iron"),
        // The description does not say the two words together: modifiers first, or the order
        // in which the dictionary has the compound.
        ("mug_green", "green mug"),
        ("book_red", "red book"),
        ("towel_bath", "bath towel"),
        ("knife_bread", "bread knife"),
        // Already in the order a person says it, and not a compound the dictionary has.
        ("tv_remote", "tv remote"),
    ];
    for (class, said) in table {
        assert_eq!(namer.class(class), said, "{class}");
    }
    assert_eq!(namer.object("lamp_floor$1"), "the floor lamp");
}

#[test]
fn phrasal_skills_put_the_particle_after_the_object() {
    let scene = serde_json::json!({
        "format": "reconcile-scene/1",
        "domain": DOMAIN,
        "object_database": [
            {"class": "book_red", "type": "thing"},
            {"class": "armchair", "type": "thing"},
            {"class": "radio", "type": "thing"}
        ],
        "world_model": {
            "instances": [
                {"id": "book_red$1", "class": "book_red"},
                {"id": "armchair$2", "class": "armchair"},
                {"id": "radio$3", "class": "radio"}
            ],
            "state": []
        }
    });
    let scene = load_scene("room.json", &scene.to_string(), &mut |_| Err("inline".into())).unwrap();
    let namer = Namer::new(&scene, true);
    let table: [(&str, &[&str], &str); 5] = [
        ("pick_up", &["book_red$1", "armchair$2"], "pick the red book up from the armchair"),
        ("put_back", &["book_red$1", "armchair$2"], "put the red book back on the armchair"),
        ("take_out", &["book_red$1", "armchair$2"], "take the red book out of the armchair"),
        ("turn_down", &["radio$3"], "turn the radio down"),
        // Not a phrasal verb: the generic phrase.
        ("place_on", &["book_red$1", "armchair$2"], "place the red book on the armchair"),
    ];
    for (schema, args, said) in table {
        assert_eq!(namer.action(schema, args), said, "{schema}");
    }
    assert_eq!(namer.verb("pick_up"), "pick up");
}

#[test]
fn a_device_of_the_room_is_said_with_its_article() {
    let domain = "(define (domain room) (:requirements :strips)
      (:predicates (suction_on) (fan_running) (hands_empty) (raining))
      (:action start_suction :parameters () :precondition (not (suction_on)) :effect (suction_on))
      (:action fan_off :parameters () :precondition (fan_running) :effect (not (fan_running)))
      (:action pick_up :parameters () :effect (hands_empty)))";
    let scene = serde_json::json!({
        "format": "reconcile-scene/1",
        "domain": domain,
        "object_database": [],
        "world_model": {"instances": [], "state": []}
    });
    let scene = load_scene("room.json", &scene.to_string(), &mut |_| Err("inline".into())).unwrap();
    let namer = Namer::new(&scene, true);
    assert_eq!(namer.action("start_suction", &[]), "start the suction");
    assert_eq!(namer.action("fan_off", &[]), "switch the fan off");
    // A phrasal verb without objects stays as it is.
    assert_eq!(namer.action("pick_up", &[]), "pick up");
    let atom = |p: &str| reconcile_core::pddl::Atom::new(p, Vec::<String>::new());
    assert_eq!(namer.literal(&atom("suction_on"), false), "the suction is not on");
    assert_eq!(namer.literal(&atom("fan_running"), true), "the fan is running");
    assert_eq!(namer.literal(&atom("hands_empty"), true), "the hands are empty");
    // One word: no device to name.
    assert_eq!(namer.literal(&atom("raining"), false), "raining does not hold");
}
