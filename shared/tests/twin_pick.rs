//! Picking against the twin: the first box a ray enters, hand-worked cases, and agreement with
//! perception on every truth object of the bundled scenes from a ring of poses.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use nalgebra::{Point3, Vector3};
use reconcile_core::scene::{SceneFile, TwinFile};
use reconcile_core::twin::geometry::Aabb;
use reconcile_core::twin::{Pose, RayHit, Twin, TwinHit, Visibility, first_crossing};
use serde_json::{Value, json};

fn twin(objects: Value, obstacles: Value) -> Twin {
    let file: TwinFile = serde_json::from_value(json!({
        "robot": {"base": [0.0, 0.0, 0.0], "camera": {"height": 1.0, "hfov_deg": 90, "range": 3.0}, "reach": 0.9},
        "truth": {"instances": objects, "state": []},
        "obstacles": obstacles,
    }))
    .unwrap();
    Twin::new(&file)
}

fn object(id: &str, position: [f64; 3], size: [f64; 3]) -> Value {
    json!({"id": id, "class": id.split('$').next().unwrap(), "position": position, "size": size})
}

fn obstacle(name: &str, position: [f64; 3], size: [f64; 3]) -> Value {
    json!({"name": name, "position": position, "size": size})
}

/// What a ray should enter first: the box's name, whether it is a truth object, and where.
type Expected<'a> = Option<(&'a str, bool, f64)>;

fn check(name: &str, twin: &Twin, from: [f64; 3], to: [f64; 3], expected: Expected<'_>) {
    let p = |[x, y, z]: [f64; 3]| Point3::new(x, y, z);
    let got = twin.first_hit(&p(from), &p(to));
    match (got, expected) {
        (None, None) => {}
        (Some(TwinHit { name: got, is_object, fraction }), Some((want, want_object, want_fraction))) => {
            assert_eq!((got.as_str(), is_object), (want, want_object), "{name}");
            assert!((fraction - want_fraction).abs() < 1e-6, "{name}: entered at {fraction}, expected {want_fraction}");
        }
        (got, expected) => panic!("{name}: got {got:?}, expected {expected:?}"),
    }
}

#[test]
fn first_hit_table() {
    const SMALL: [f64; 3] = [0.1, 0.1, 0.1];
    let scene = twin(
        json!([
            object("mug$1", [2.0, 0.0, 1.0], SMALL),
            object("box$2", [1.0, 1.0, 1.0], [0.4, 0.4, 0.4]),
            object("cup$3", [2.0, 1.0, 1.0], SMALL),
            object("twin_a$4", [1.0, -1.0, 1.0], [0.2, 0.2, 0.2]),
            object("twin_b$5", [1.0, -1.0, 1.0], [0.2, 0.2, 0.2]),
        ]),
        json!([obstacle("wall", [1.0, 2.0, 1.0], [0.2, 0.2, 2.0])]),
    );
    #[rustfmt::skip]
    let cases: Vec<(&str, [f64; 3], [f64; 3], Expected<'_>)> = vec![
        ("straight at the mug: entered 1.95 m along a 3 m ray",
            [0.0, 0.0, 1.0], [3.0, 0.0, 1.0], Some(("mug$1", true, 1.95 / 3.0))),
        ("the cup behind the box: the box is entered first",
            [0.0, 1.0, 1.0], [3.0, 1.0, 1.0], Some(("box$2", true, 0.8 / 3.0))),
        ("past everything", [0.0, 0.0, 1.0], [0.0, -3.0, 1.0], None),
        ("stopping short of the mug", [0.0, 0.0, 1.0], [1.9, 0.0, 1.0], None),
        ("along the mug's top face: a touch is not a hit",
            [0.0, 0.0, 1.05], [3.0, 0.0, 1.05], None),
        ("starting inside the box: entered at once",
            [1.0, 1.0, 1.0], [3.0, 1.0, 1.0], Some(("box$2", true, 0.0))),
        ("an obstacle is hit by its name", [0.0, 2.0, 1.0], [3.0, 2.0, 1.0], Some(("wall", false, 0.9 / 3.0))),
        ("two boxes in the same place: the first in the file",
            [0.0, -1.0, 1.0], [3.0, -1.0, 1.0], Some(("twin_a$4", true, 0.9 / 3.0))),
    ];
    for (name, from, to, expected) in cases {
        check(name, &scene, from, to, expected);
    }
}

#[test]
fn first_crossing_over_any_boxes() {
    let unit = |x: f64| Aabb::from_centre_size(Point3::new(x, 0.0, 0.0), Vector3::new(1.0, 1.0, 1.0));
    let boxes = [unit(5.0), unit(2.0), unit(8.0)];
    let hit = first_crossing(&boxes, &Point3::new(0.0, 0.0, 0.0), &Point3::new(10.0, 0.0, 0.0));
    assert_eq!(hit.map(|h| h.index), Some(1));
    assert!(hit.is_some_and(|RayHit { fraction, .. }| (fraction - 0.15).abs() < 1e-6));
    assert_eq!(first_crossing(&[], &Point3::origin(), &Point3::new(1.0, 0.0, 0.0)), None);
}

fn bundled(text: &str) -> Twin {
    let file: SceneFile = serde_json::from_str(text).unwrap();
    Twin::new(file.twin.as_ref().unwrap())
}

/// From every pose of a ring around the base, for every truth object the camera has in view and
/// in range: perception sees it exactly when a ray from the camera to its centre enters it first,
/// and when it is hidden the ray enters the blocker perception names.
#[test]
fn picking_agrees_with_perception_on_the_bundled_scenes() {
    let scenes = [
        ("kitchen", include_str!("../../assets/scenes/kitchen.json")),
        ("living room", include_str!("../../assets/scenes/living_room.json")),
        ("breakfast", include_str!("../../assets/scenes/breakfast.json")),
    ];
    let bundled_files = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scenes"))
        .unwrap()
        .filter(|entry| entry.as_ref().unwrap().path().extension().is_some_and(|e| e == "json"))
        .count();
    assert_eq!(
        bundled_files,
        scenes.len(),
        "a scene in assets/scenes/ is missing from this test (and from frontend/tests/render.rs)"
    );
    let mut checked = (0, 0);
    for (scene, text) in scenes {
        let twin = bundled(text);
        let start = twin.base();
        for step in 0..24 {
            let yaw = f64::from(step) * 15.0;
            for [dx, dy] in [[0.0, 0.0], [0.3, 0.0], [0.0, 0.4], [-0.3, -0.3]] {
                let base = Pose::new(start.x + dx, start.y + dy, yaw);
                let camera = twin.camera_position(base);
                for object in twin.objects() {
                    let visibility = twin.visibility(base, &object.id);
                    let hit = twin.first_hit(&camera, &object.centre).map(|h| h.name);
                    match &visibility {
                        Visibility::Visible => {
                            assert_eq!(hit.as_deref(), Some(object.id.as_str()), "{scene}, {base:?}: {}", object.id);
                            checked.0 += 1;
                        }
                        Visibility::Occluded { by } => {
                            assert_eq!(hit.as_deref(), Some(by.as_str()), "{scene}, {base:?}: {}", object.id);
                            checked.1 += 1;
                        }
                        Visibility::OutOfView { .. } | Visibility::OutOfRange { .. } | Visibility::Unknown => {}
                    }
                }
            }
        }
    }
    // Both kinds of answer occur, so the comparison means something.
    assert!(checked.0 > 50 && checked.1 > 10, "visible and occluded cases checked: {checked:?}");
}

/// The case the web app's test taps: in the kitchen, turned 40° to the left, the second green mug
/// is in view but behind the fridge.
#[test]
fn the_kitchen_mug_behind_the_fridge() {
    let twin = bundled(include_str!("../../assets/scenes/kitchen.json"));
    let base = Pose::new(0.0, 0.0, 40.0);
    assert_eq!(twin.visibility(base, "mug_green$8"), Visibility::Occluded { by: "fridge".into() });
    let mug = twin.object("mug_green$8").unwrap().centre;
    let hit = twin.first_hit(&twin.camera_position(base), &mug).unwrap();
    assert_eq!((hit.name.as_str(), hit.is_object), ("fridge", false));
}
