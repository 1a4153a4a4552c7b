//! Loading scene files: the shipped scenes load, and every kind of bad scene is refused with a
//! message naming the file, the place and the reason.

mod common;

use common::{assets, scene_from};

const DOMAIN: &str = "(define (domain d) (:requirements :strips :typing :negative-preconditions)
  (:types mug appliance - object)
  (:predicates (hand_empty) (closed ?a - appliance) (grasped ?m - mug))
  (:action grasp :parameters (?m - mug) :precondition (hand_empty) :effect (and (grasped ?m) (not (hand_empty)))))";

/// A valid scene with the domain inline, as JSON to be edited by each case.
fn base() -> serde_json::Value {
    serde_json::json!({
        "format": "reconcile-scene/1",
        "name": "test",
        "domain": DOMAIN,
        "object_database": [{"class": "mug_green", "type": "mug"}, {"class": "microwave", "type": "appliance"}],
        "world_model": {
            "instances": [{"id": "mug_green$2", "class": "mug_green"}, {"id": "microwave$5", "class": "microwave"}],
            "state": ["(hand_empty)", "(closed microwave$5)"]
        }
    })
}

fn check_text(text: &str, expected: &str) {
    match scene_from("bad.json", text, &assets().join("scenes")) {
        Ok(_) => panic!("the scene should have been refused: {expected}"),
        Err(e) => assert_eq!(e.to_string(), expected),
    }
}

fn check(edit: impl FnOnce(&mut serde_json::Value), expected: &str) {
    let mut value = base();
    edit(&mut value);
    check_text(&value.to_string(), expected);
}

#[test]
fn the_base_scene_loads() {
    let scene = scene_from("ok.json", &base().to_string(), &assets()).unwrap();
    assert_eq!(scene.instances.len(), 2);
    assert_eq!(scene.state.len(), 2);
}

#[test]
fn shipped_scenes_load() {
    for entry in std::fs::read_dir(assets().join("scenes")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let name = path.file_stem().unwrap().to_str().unwrap().to_owned();
            let scene = common::scene(&name);
            assert!(!scene.instances.is_empty(), "{name}");
        }
    }
}

#[test]
fn bad_json_and_format() {
    check_text("{\"format\": ", "bad.json: line 1, column 11: not valid JSON: EOF while parsing a value");
    check_text("[1, 2]", "bad.json: top level: a scene file is a JSON object");
    check_text("{}", "bad.json: format: missing; a scene file starts with \"format\": \"reconcile-scene/1\"");
    check(
        |v| v["format"] = "reconcile-scene/2".into(),
        "bad.json: format: unknown format `reconcile-scene/2`; this version reads `reconcile-scene/1`",
    );
    check(|v| v["format"] = 1.into(), "bad.json: format: must be the string `reconcile-scene/1`");
    check(
        |v| {
            v.as_object_mut().unwrap().remove("world_model");
        },
        "bad.json: top level: does not have the shape of a scene: missing field `world_model`",
    );
    check(
        |v| v["world_model"]["instances"][0]["id"] = 3.into(),
        "bad.json: top level: does not have the shape of a scene: invalid type: integer `3`, expected a string",
    );
}

#[test]
fn bad_domain() {
    check(
        |v| v["domain"] = "missing.pddl".into(),
        "bad.json: domain: cannot read the domain file `missing.pddl`: No such file or directory (os error 2)",
    );
    check(|v| v["domain"] = "".into(), "bad.json: domain: empty; give a PDDL file's path or the domain text");
    let refused = scene_from(
        "bad.json",
        &{
            let mut v = base();
            v["domain"] =
                "(define (domain d) (:action a :parameters (?x) :precondition (undeclared ?x) :effect ()))".into();
            v.to_string()
        },
        &assets(),
    );
    let message = refused.unwrap_err().to_string();
    assert!(message.starts_with("bad.json: domain (inline), line 1, column "), "{message}");
    assert!(message.contains("undeclared"), "{message}");
}

#[test]
fn bad_models() {
    check(
        |v| v["world_model"]["instances"][1]["class"] = "fridge".into(),
        "bad.json: world_model.instances[1].class: `fridge` is not a class of the object database",
    );
    check(
        |v| v["world_model"]["instances"][1]["id"] = "mug_green$2".into(),
        "bad.json: world_model.instances[1].id: instance `mug_green$2` is listed twice",
    );
    check(
        |v| v["world_model"]["instances"][0]["id"] = "mug green".into(),
        "bad.json: world_model.instances[0].id: `mug green` contains ` `; a symbol is one name",
    );
    check(
        |v| v["object_database"][1]["class"] = "mug_green".into(),
        "bad.json: object_database[1].class: class `mug_green` is listed twice",
    );
    check(
        |v| v["world_model"]["state"][1] = "(open microwave$5)".into(),
        "bad.json: world_model.state[1]: `(open microwave$5)`: predicate `open` is not declared in the domain",
    );
    check(
        |v| v["world_model"]["state"][1] = "(closed microwave$9)".into(),
        "bad.json: world_model.state[1]: `(closed microwave$9)`: `microwave$9` is neither an instance of the world model nor a constant of the domain",
    );
    check(
        |v| v["world_model"]["state"][1] = "(closed mug_green$2)".into(),
        "bad.json: world_model.state[1]: `(closed mug_green$2)`: argument 1 of `(closed mug_green$2)` must be of type `appliance`, but `mug_green$2` is not",
    );
    check(
        |v| v["world_model"]["state"][1] = "(closed)".into(),
        "bad.json: world_model.state[1]: `(closed)`: predicate `closed` takes 1 argument(s), 0 given",
    );
    check(
        |v| v["world_model"]["state"][1] = "(not (closed microwave$5))".into(),
        "bad.json: world_model.state[1]: `(not (closed microwave$5))`: a state lists only true atoms; a negated literal is not allowed here",
    );
    check(
        |v| v["world_model"]["state"][1] = "closed microwave$5".into(),
        "bad.json: world_model.state[1]: `closed microwave$5`: expected `(`, found `closed`",
    );
}

#[test]
fn bad_twin() {
    let twin = serde_json::json!({
        "robot": {"base": [0.0, 0.0, 0.0], "camera": {"height": 1.1, "hfov_deg": 70, "range": 3.0}, "reach": 0.9},
        "truth": {"instances": [{"id": "mug_green$2", "class": "mug_green", "position": [1.2, 0.3, 0.8], "size": [0.09, 0.09, 0.1]},
                                {"id": "toy_pineapple$9", "class": "toy_pineapple", "position": [1.0, 0.4, 0.8], "size": [0.1, 0.1, 0.2]}],
                  "state": ["(hand_empty)"]},
        "obstacles": [{"name": "fridge", "position": [1.0, 0.0, 0.9], "size": [0.6, 0.6, 1.8]}]
    });
    fn with_twin(
        twin: &serde_json::Value,
        edit: impl Fn(&mut serde_json::Value),
    ) -> impl FnOnce(&mut serde_json::Value) {
        let twin = twin.clone();
        move |v: &mut serde_json::Value| {
            v["twin"] = twin;
            edit(&mut v["twin"]);
        }
    }
    let with = |edit: fn(&mut serde_json::Value)| with_twin(&twin, edit);
    // The valid twin loads, with a class the robot does not know in its truth.
    let mut ok = base();
    with(|_| {})(&mut ok);
    assert!(scene_from("ok.json", &ok.to_string(), &assets()).is_ok());
    check(
        with(|t| t["robot"]["camera"]["hfov_deg"] = 0.into()),
        "bad.json: twin.robot.camera.hfov_deg: must be in (0, 360]",
    );
    check(with(|t| t["robot"]["camera"]["range"] = (-1).into()), "bad.json: twin.robot.camera.range: must be positive");
    check(with(|t| t["robot"]["reach"] = 0.into()), "bad.json: twin.robot.reach: must be positive");
    check(
        with(|t| t["truth"]["instances"][0]["size"][2] = 0.into()),
        "bad.json: twin.truth.instances[0].size: every extent must be positive",
    );
    check(
        with(|t| t["obstacles"][0]["size"][0] = (-0.5).into()),
        "bad.json: twin.obstacles[0].size: every extent must be positive",
    );
    check(
        with(|t| t["truth"]["instances"][1]["id"] = "mug_green$2".into()),
        "bad.json: twin.truth.instances[1].id: `mug_green$2` is listed twice",
    );
    check(
        with(|t| t["truth"]["state"][0] = "(grasped unicorn$1)".into()),
        "bad.json: twin.truth.state[0]: `(grasped unicorn$1)`: `unicorn$1` is neither an instance of the world model nor a constant of the domain",
    );
    check(
        with(|t| t["robot"]["base"] = serde_json::json!([0.0, 0.0])),
        "bad.json: top level: does not have the shape of a scene: invalid length 2, expected an array of length 3",
    );
}

#[test]
fn names_are_case_insensitive_and_extra_fields_survive() {
    let mut v = base();
    v["world_model"]["instances"][0]["id"] = "Mug_Green$2".into();
    v["world_model"]["instances"][0]["pose"] = serde_json::json!([1, 2, 3]);
    v["world_model"]["state"][0] = "(HAND_EMPTY)".into();
    v["integrator_note"] = "kept".into();
    let scene = scene_from("ok.json", &v.to_string(), &assets()).unwrap();
    assert_eq!(scene.instances[0].id, "mug_green$2");
    let written = serde_json::to_value(&scene.file).unwrap();
    assert_eq!(written["integrator_note"], "kept");
    assert_eq!(written["world_model"]["instances"][0]["pose"], serde_json::json!([1, 2, 3]));
}
