//! The twin's geometry against hand-worked cases: perception by the contract's centre rule, the
//! viewpoint search against a brute-force scan of the same grid, and movements in words.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use reconcile_core::scene::TwinFile;
use reconcile_core::twin::{
    NoViewpointReason, Pose, Twin, ViewpointOptions, ViewpointSearch, Visibility, describe_movement,
};
use serde_json::{Value, json};

/// A twin in the scene file's format. The camera is 1 m high, so objects at z = 1 are seen along
/// a horizontal line; 90° field of view, 3 m range, 0.9 m reach.
fn twin(objects: Value, obstacles: Value) -> Twin {
    twin_with(json!([0.0, 0.0, 0.0]), objects, obstacles)
}

fn twin_with(base: Value, objects: Value, obstacles: Value) -> Twin {
    let file: TwinFile = serde_json::from_value(json!({
        "robot": {"base": base, "camera": {"height": 1.0, "hfov_deg": 90, "range": 3.0}, "reach": 0.9},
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

const SMALL: [f64; 3] = [0.1, 0.1, 0.1];

fn occluded(by: &str) -> Visibility {
    Visibility::Occluded { by: by.to_owned() }
}

#[test]
fn visibility_table() {
    let deg = |d: f64| d.to_radians();
    #[rustfmt::skip]
    let cases: Vec<(&str, Value, Value, Pose, Visibility)> = vec![
        ("visible straight ahead",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL)]), json!([]), Pose::new(0.0, 0.0, 0.0), Visibility::Visible),
        ("hidden behind an obstacle",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL)]),
            json!([obstacle("wall", [1.0, 0.0, 1.0], [0.2, 1.0, 2.0])]), Pose::new(0.0, 0.0, 0.0), occluded("wall")),
        ("hidden behind another object",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL), object("box$2", [1.0, 0.0, 1.0], [0.3, 0.3, 0.3])]),
            json!([]), Pose::new(0.0, 0.0, 0.0), occluded("box$2")),
        ("the blocker nearest the camera is named",
            json!([object("mug$1", [2.5, 0.0, 1.0], SMALL), object("box$2", [2.0, 0.0, 1.0], [0.3, 0.3, 0.3])]),
            json!([obstacle("wall", [1.0, 0.0, 1.0], [0.2, 1.0, 2.0])]), Pose::new(0.0, 0.0, 0.0), occluded("wall")),
        ("a box behind the target does not hide it",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL), object("box$2", [2.5, 0.0, 1.0], [0.5, 0.5, 0.5])]),
            json!([]), Pose::new(0.0, 0.0, 0.0), Visibility::Visible),
        ("partly in view, centre outside the half-angle: not seen",
            json!([object("poster$1", [1.0, deg(46.0).tan(), 1.0], [0.1, 0.6, 0.1])]), json!([]),
            Pose::new(0.0, 0.0, 0.0), Visibility::OutOfView { bearing_deg: 46.0 }),
        ("exactly on the left edge of the field of view",
            json!([object("mug$1", [1.0, 1.0, 1.0], SMALL)]), json!([]), Pose::new(0.0, 0.0, 0.0), Visibility::Visible),
        ("exactly on the right edge of the field of view",
            json!([object("mug$1", [1.0, -1.0, 1.0], SMALL)]), json!([]), Pose::new(0.0, 0.0, 0.0), Visibility::Visible),
        ("behind the camera",
            json!([object("mug$1", [-1.0, 0.0, 1.0], SMALL)]), json!([]),
            Pose::new(0.0, 0.0, 0.0), Visibility::OutOfView { bearing_deg: 180.0 }),
        ("out of range in 3D though within range along the floor",
            json!([object("lamp$1", [2.9, 0.0, 2.0], SMALL)]), json!([]),
            Pose::new(0.0, 0.0, 0.0), Visibility::OutOfRange { distance: (2.9_f64).hypot(1.0) }),
        ("exactly at the range",
            json!([object("mug$1", [3.0, 0.0, 1.0], SMALL)]), json!([]), Pose::new(0.0, 0.0, 0.0), Visibility::Visible),
        ("the line of sight touches a box's corner only",
            json!([object("mug$1", [2.0, 2.0, 1.0], SMALL), object("box$2", [1.2, 0.8, 1.2], [0.4, 0.4, 0.4])]),
            json!([]), Pose::new(0.0, 0.0, 45.0), Visibility::Visible),
        ("the same box a centimetre bigger is crossed",
            json!([object("mug$1", [2.0, 2.0, 1.0], SMALL), object("box$2", [1.2, 0.8, 1.2], [0.42, 0.42, 0.42])]),
            json!([]), Pose::new(0.0, 0.0, 45.0), occluded("box$2")),
        ("the line of sight runs along a box's face",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL)]),
            json!([obstacle("shelf", [1.0, 0.25, 1.0], [0.4, 0.5, 0.4])]), Pose::new(0.0, 0.0, 0.0), Visibility::Visible),
        ("a mug standing on a table, seen from above",
            json!([object("mug$1", [1.5, 0.0, 0.8], SMALL), object("table$2", [1.5, 0.0, 0.375], [0.8, 0.8, 0.75])]),
            json!([]), Pose::new(0.0, 0.0, 0.0), Visibility::Visible),
        ("a target inside an enclosing box",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL)]),
            json!([obstacle("cabinet", [2.0, 0.0, 1.0], [0.6, 0.6, 0.6])]), Pose::new(0.0, 0.0, 0.0), occluded("cabinet")),
        ("the robot turned to the left sees what is on its left",
            json!([object("mug$1", [0.0, 2.0, 1.0], SMALL)]), json!([]), Pose::new(0.0, 0.0, 90.0), Visibility::Visible),
        ("and no longer what is ahead of the file's x axis",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL)]), json!([]),
            Pose::new(0.0, 0.0, 90.0), Visibility::OutOfView { bearing_deg: -90.0 }),
        ("from another position",
            json!([object("mug$1", [2.0, 0.0, 1.0], SMALL)]),
            json!([obstacle("wall", [1.0, 0.0, 1.0], [0.2, 1.0, 2.0])]), Pose::new(1.0, 1.5, -45.0), Visibility::Visible),
    ];
    for (name, objects, obstacles, pose, expected) in cases {
        let twin = twin(objects, obstacles);
        let got = twin.visibility(pose, first_id(&twin));
        match (&got, &expected) {
            (Visibility::OutOfView { bearing_deg: a }, Visibility::OutOfView { bearing_deg: b }) => {
                assert!((a - b).abs() < 1e-9, "{name}: bearing {a}, expected {b}")
            }
            (Visibility::OutOfRange { distance: a }, Visibility::OutOfRange { distance: b }) => {
                assert!((a - b).abs() < 1e-9, "{name}: distance {a}, expected {b}")
            }
            _ => assert_eq!(got, expected, "{name}"),
        }
    }
}

/// The first truth object is each case's target.
fn first_id(twin: &Twin) -> &str {
    &twin.objects()[0].id
}

#[test]
fn unknown_ids_and_case() {
    let twin = twin(json!([object("Mug_Green$2", [2.0, 0.0, 1.0], SMALL)]), json!([]));
    assert_eq!(twin.visibility(twin.base(), "pineapple$9"), Visibility::Unknown);
    // Ids compare as scene loading does: trimmed, case-insensitively.
    assert_eq!(twin.visibility(twin.base(), " mug_green$2"), Visibility::Visible);
    let search = twin.find_viewpoint("pineapple$9", &ViewpointOptions::default());
    assert!(matches!(search, ViewpointSearch::NotFound(n) if n.reason == NoViewpointReason::UnknownId));
}

#[test]
fn perceive_lists_what_is_seen_in_truth_order() {
    let twin = twin(
        json!([
            object("mug$1", [2.0, 0.0, 1.0], SMALL),
            object("apple$2", [1.0, 0.5, 1.0], SMALL),
            object("thermos$3", [-1.0, 0.0, 1.0], SMALL),
            object("plate$4", [2.0, -1.0, 1.0], SMALL),
        ]),
        json!([obstacle("pillar", [1.0, -0.5, 1.0], [0.2, 0.2, 2.0])]),
    );
    assert_eq!(twin.perceive(twin.base()), ["mug$1", "apple$2"]);
    assert_eq!(twin.perceive(Pose::new(0.0, 0.0, 180.0)), ["thermos$3"]);
}

/// The cheapest visible candidate of the search's grid by trying every one: each reachable
/// offset with each turn.
fn brute_force(twin: &Twin, id: &str, options: &ViewpointOptions) -> Option<(f64, [f64; 3])> {
    let base = twin.base();
    let mut best: Option<(f64, [f64; 3])> = None;
    for [dx, dy] in twin.reachable_offsets(base, options) {
        for turn in options.turns() {
            let delta = [dx, dy, turn];
            if twin.visibility(base.moved(delta), id) == Visibility::Visible {
                let cost = options.cost(delta);
                if best.is_none_or(|(b, _)| cost < b) {
                    best = Some((cost, delta));
                }
            }
        }
    }
    best
}

fn found(search: ViewpointSearch) -> reconcile_core::twin::Movement {
    match search {
        ViewpointSearch::Found(m) => m,
        other => panic!("expected a movement, got {other:?}"),
    }
}

/// Options of a coarser grid, so that the brute force stays quick in a debug build.
fn coarse() -> ViewpointOptions {
    ViewpointOptions { grid_step: 0.2, yaw_step_deg: 10.0, reach_slack: None, ..ViewpointOptions::default() }
}

#[test]
fn the_search_finds_the_cheapest_movement() {
    // A wall between the robot and the mug; the mug can be seen past either end, the left end
    // being nearer.
    let twin = twin(
        json!([object("mug$1", [2.5, 0.0, 1.0], SMALL)]),
        json!([obstacle("wall", [1.5, -0.2, 1.0], [0.1, 1.2, 2.0])]),
    );
    for options in [coarse(), ViewpointOptions { reach_slack: None, ..ViewpointOptions::default() }] {
        assert_eq!(twin.visibility(twin.base(), "mug$1"), occluded("wall"));
        let movement = found(twin.find_viewpoint("mug$1", &options));
        let pose = Pose::from_array(movement.pose);
        assert_eq!(twin.visibility(pose, "mug$1"), Visibility::Visible);
        assert_eq!(twin.base().moved(movement.base_delta), pose);
        assert!(movement.base_delta[1] > 0.0, "the left end is nearer: {movement:?}");
        if options.grid_step > 0.15 {
            let (cost, _) = brute_force(&twin, "mug$1", &options).unwrap();
            assert!((movement.cost - cost).abs() < 1e-12, "search {movement:?}, brute force {cost}");
        }
    }
}

/// A small deterministic generator: the search against brute force on rooms nobody tuned.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

#[test]
fn the_search_matches_brute_force_on_generated_rooms() {
    let mut found_some = 0;
    for seed in 1..=12_u64 {
        let mut rng = Lcg(seed);
        let mut objects =
            vec![object("target$0", [rng.range(1.0, 2.5), rng.range(-1.5, 1.5), rng.range(0.6, 1.2)], SMALL)];
        for i in 1..8 {
            let size = [rng.range(0.1, 0.5), rng.range(0.1, 0.5), rng.range(0.1, 0.5)];
            objects.push(object(
                &format!("thing${i}"),
                [rng.range(-2.0, 3.0), rng.range(-2.5, 2.5), rng.range(0.3, 1.3)],
                size,
            ));
        }
        let mut obstacles = vec![];
        for i in 0..4 {
            let size = [rng.range(0.1, 1.0), rng.range(0.1, 1.0), rng.range(1.0, 2.0)];
            obstacles.push(obstacle(&format!("block{i}"), [rng.range(0.5, 2.5), rng.range(-2.0, 2.0), 0.9], size));
        }
        let base = json!([rng.range(-0.5, 0.0), rng.range(-0.3, 0.3), rng.range(-180.0, 180.0)]);
        let twin = twin_with(base, Value::Array(objects), Value::Array(obstacles));
        let options = coarse();
        let expected = brute_force(&twin, "target$0", &options);
        match twin.find_viewpoint("target$0", &options) {
            ViewpointSearch::AlreadyVisible => {
                assert_eq!(twin.visibility(twin.base(), "target$0"), Visibility::Visible, "seed {seed}")
            }
            ViewpointSearch::Found(m) => {
                found_some += 1;
                let (cost, _) = expected.unwrap_or_else(|| panic!("seed {seed}: brute force finds none"));
                assert!((m.cost - cost).abs() < 1e-12, "seed {seed}: search {m:?}, brute force {cost}");
                assert_eq!(twin.visibility(Pose::from_array(m.pose), "target$0"), Visibility::Visible);
            }
            ViewpointSearch::NotFound(n) => assert_eq!(expected, None, "seed {seed}: {n:?}"),
        }
    }
    assert!(found_some >= 4, "the generated rooms should mostly need a movement: {found_some}");
}

#[test]
fn turning_in_place_is_preferred_when_it_is_enough() {
    let options = ViewpointOptions::default();
    // Behind: a left turn of 135° brings the bearing to the field's edge (left first on a tie).
    let twin = twin(json!([object("mug$1", [-2.0, 0.0, 1.0], SMALL)]), json!([]));
    let movement = found(twin.find_viewpoint("mug$1", &options));
    assert_eq!(movement.base_delta, [0.0, 0.0, 135.0]);
    assert_eq!(movement.text, "turn about 135° to your left");
    // Slightly off to the right: the smallest turn on the 5° grid.
    let twin = twin_with(json!([0.0, 0.0, 0.0]), json!([object("mug$1", [1.0, -1.2, 1.0], SMALL)]), json!([]));
    let movement = found(twin.find_viewpoint("mug$1", &options));
    let bearing = (-1.2_f64).atan2(1.0).to_degrees();
    let needed = ((-bearing - 45.0) / 5.0).ceil() * 5.0;
    assert_eq!(movement.base_delta, [0.0, 0.0, -needed]);
    assert_eq!(movement.text, "turn slightly right");
}

#[test]
fn already_visible_needs_no_movement() {
    let twin = twin(json!([object("mug$1", [2.0, 0.0, 1.0], SMALL)]), json!([]));
    assert_eq!(twin.find_viewpoint("mug$1", &ViewpointOptions::default()), ViewpointSearch::AlreadyVisible);
}

#[test]
fn poses_where_the_wheelchair_collides_are_rejected() {
    // The wall hides the mug; the cheapest clear view is past its left end, where a low stool
    // (below the line of sight) stands.
    let objects = json!([object("mug$1", [2.5, 0.0, 1.0], SMALL)]);
    let wall = obstacle("wall", [1.5, -0.2, 1.0], [0.1, 1.2, 2.0]);
    let options = ViewpointOptions { reach_slack: None, ..ViewpointOptions::default() };
    let free = found(twin(objects.clone(), json!([wall.clone()])).find_viewpoint("mug$1", &options));
    let [dx, dy, _] = free.base_delta;
    let stool = obstacle("stool", [dx, dy, 0.2], [0.3, 0.3, 0.4]);
    let twin = twin(objects, json!([wall, stool]));
    assert_eq!(twin.visibility(Pose::from_array(free.pose), "mug$1"), Visibility::Visible, "the stool is low");
    let movement = found(twin.find_viewpoint("mug$1", &options));
    assert!(movement.cost > free.cost);
    let at = Pose::from_array(movement.pose);
    let clearance = |cx: f64, cy: f64, half: f64| {
        let ddx = ((cx - at.x).abs() - half).max(0.0);
        let ddy = ((cy - at.y).abs() - half).max(0.0);
        ddx.hypot(ddy)
    };
    assert!(clearance(dx, dy, 0.15) >= options.footprint_radius, "{movement:?}");
    // Every offset offered as reachable keeps the footprint clear of every box.
    for [ox, oy] in twin.reachable_offsets(twin.base(), &options).into_iter().skip(1) {
        let pose = twin.base().moved([ox, oy, 0.0]);
        let cx = ((dx - pose.x).abs() - 0.15).max(0.0);
        let cy = ((dy - pose.y).abs() - 0.15).max(0.0);
        assert!(cx.hypot(cy) >= options.footprint_radius);
    }
}

#[test]
fn the_wheelchair_does_not_pass_through_walls() {
    // A long wall ahead: the other side is within 2.5 m and would see the mug, but the
    // wheelchair cannot get there.
    let twin = twin(
        json!([object("mug$1", [2.5, 0.0, 1.0], SMALL)]),
        json!([obstacle("wall", [1.0, 0.0, 1.0], [0.1, 10.0, 2.0])]),
    );
    let options = ViewpointOptions::default();
    assert!(twin.reachable_offsets(twin.base(), &options).iter().all(|[dx, _]| *dx < 1.0));
    match twin.find_viewpoint("mug$1", &options) {
        ViewpointSearch::NotFound(n) => {
            assert!(matches!(&n.reason, NoViewpointReason::Blocked { by, .. } if by == "wall"), "{n:?}");
            assert_eq!(n.text, "the wall is in the way from everywhere I could move within 2.5 m");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn nothing_helps_for_an_enclosed_target() {
    let twin = twin(
        json!([object("mug$1", [2.0, 0.0, 1.0], SMALL), object("ikea_bagganas$6", [2.0, 0.0, 1.0], [0.6, 0.4, 0.7])]),
        json!([]),
    );
    match twin.find_viewpoint("mug$1", &ViewpointOptions::default()) {
        ViewpointSearch::NotFound(n) => {
            assert_eq!(n.reason, NoViewpointReason::Inside { container: "ikea_bagganas$6".into() });
            assert_eq!(n.text, "it is inside the ikea bagganas");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn other_reasons_nothing_helps() {
    let reason = |twin: Twin, options: ViewpointOptions| match twin.find_viewpoint("mug$1", &options) {
        ViewpointSearch::NotFound(n) => n.reason,
        other => panic!("{other:?}"),
    };
    let far = twin(json!([object("mug$1", [10.0, 0.0, 1.0], SMALL)]), json!([]));
    assert!(
        matches!(reason(far, ViewpointOptions::default()), NoViewpointReason::TooFar { distance } if (distance - 7.5).abs() < 1e-9)
    );
    // A low bed fills the floor in front; the mug above it is out of range from where the
    // wheelchair may stand.
    let bed = twin(
        json!([object("mug$1", [3.3, 0.0, 1.0], SMALL)]),
        json!([obstacle("bed", [3.25, 0.0, 0.25], [5.5, 8.0, 0.5])]),
    );
    assert_eq!(reason(bed, ViewpointOptions::default()), NoViewpointReason::NoRoom);
    let behind = twin(json!([object("mug$1", [-2.0, 0.0, 1.0], SMALL)]), json!([]));
    let no_turning = ViewpointOptions { max_turn_deg: 10.0, max_translation: 0.5, ..ViewpointOptions::default() };
    assert_eq!(reason(behind, no_turning), NoViewpointReason::TurnLimit);
}

#[test]
fn a_pose_within_reach_is_preferred_when_it_costs_little_more() {
    let twin = twin(
        json!([object("mug$1", [1.6, 0.0, 1.0], SMALL)]),
        json!([obstacle("screen", [1.0, 0.0, 1.0], [0.05, 0.8, 2.0])]),
    );
    let cheapest = found(twin.find_viewpoint("mug$1", &ViewpointOptions { reach_slack: None, ..coarse() }));
    for slack in [0.0, 0.2, 1.0] {
        let options = ViewpointOptions { reach_slack: Some(slack), ..coarse() };
        let chosen = found(twin.find_viewpoint("mug$1", &options));
        assert!(chosen.cost <= cheapest.cost + slack + 1e-12);
        assert_eq!(twin.visibility(Pose::from_array(chosen.pose), "mug$1"), Visibility::Visible);
        // Either it is within reach, or no pose within reach is affordable.
        if !chosen.within_reach {
            let base = twin.base();
            for [dx, dy] in twin.reachable_offsets(base, &options) {
                for turn in options.turns() {
                    let delta = [dx, dy, turn];
                    let pose = base.moved(delta);
                    assert!(
                        options.cost(delta) > cheapest.cost + slack
                            || !twin.within_reach(pose, "mug$1")
                            || twin.visibility(pose, "mug$1") != Visibility::Visible
                    );
                }
            }
        }
    }
    let generous = found(twin.find_viewpoint("mug$1", &ViewpointOptions { reach_slack: Some(1.0), ..coarse() }));
    assert!(generous.within_reach, "{generous:?}");
}

#[test]
fn base_delta_is_in_the_robots_frame() {
    // The robot faces +y (left in the file's frame); the wall is ahead of it; driving to *its*
    // left is towards -x.
    let twin = twin_with(
        json!([0.0, 0.0, 90.0]),
        json!([object("mug$1", [0.0, 2.5, 1.0], SMALL)]),
        json!([obstacle("wall", [0.2, 1.5, 1.0], [1.2, 0.1, 2.0])]),
    );
    let movement = found(twin.find_viewpoint("mug$1", &ViewpointOptions { reach_slack: None, ..coarse() }));
    let [dx, dy, _] = movement.base_delta;
    assert!(dy > 0.0, "the wall extends to the robot's right, so it goes left: {movement:?}");
    assert!((movement.pose[0] - -dy).abs() < 1e-9 && (movement.pose[1] - dx).abs() < 1e-9, "{movement:?}");
    assert_eq!(
        Pose::new(0.0, 0.0, 90.0).delta_to(&Pose::from_array(movement.pose)).map(|v| (v * 1e6).round()),
        movement.base_delta.map(|v| (v * 1e6).round())
    );
}

#[test]
fn movements_in_words() {
    #[rustfmt::skip]
    let cases: &[([f64; 3], &str)] = &[
        ([0.0, 0.0, 0.0], "stay where you are"),
        ([0.03, -0.02, 2.0], "stay where you are"),
        ([0.0, 0.4, -10.0], "drive about 40 cm to your left, then turn slightly right"),
        ([0.0, 0.0, 30.0], "turn about 30° to your left"),
        ([0.0, 0.0, -32.0], "turn about 30° to your right"),
        ([0.0, 0.0, 12.4], "turn slightly left"),
        ([0.0, 0.0, 13.0], "turn about 15° to your left"),
        ([0.0, 0.0, 180.0], "turn around"),
        ([1.0, 0.0, 0.0], "drive about 1 m forward"),
        ([0.96, 0.0, 0.0], "drive about 1 m forward"),
        ([1.3, 0.0, 0.0], "drive about 1.5 m forward"),
        ([2.2, 0.0, 0.0], "drive about 2 m forward"),
        ([-0.2, 0.0, 0.0], "back up about 20 cm"),
        ([0.3, 0.4, 0.0], "drive about 30 cm forward and 40 cm to your left"),
        ([-0.2, -0.44, 0.0], "drive about 20 cm backward and 40 cm to your right"),
        ([0.3, -0.7, 45.0], "drive about 30 cm forward and 70 cm to your right, then turn about 45° to your left"),
        ([0.0, -1.7, 0.0], "drive about 1.5 m to your right"),
        ([0.26, 0.0, -5.0], "drive about 30 cm forward, then turn slightly right"),
    ];
    for (delta, text) in cases {
        assert_eq!(describe_movement(*delta), *text, "{delta:?}");
    }
}

#[test]
fn the_scene_files_twins_load() {
    // The shipped scenes' twins: the search answers for every object without panicking, and
    // what it finds is seen from where it says.
    for name in ["kitchen", "living_room"] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../assets/scenes/{name}.json"));
        let scene: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let file: TwinFile = serde_json::from_value(scene["twin"].clone()).unwrap();
        let twin = Twin::new(&file);
        for o in twin.objects() {
            let search = twin.find_viewpoint(&o.id, &ViewpointOptions::default());
            if std::env::var_os("TWIN_DEBUG").is_some() {
                eprintln!("{name} {}: {:?} -> {search:?}", o.id, twin.visibility(twin.base(), &o.id));
            }
            if let ViewpointSearch::Found(m) = search {
                assert_eq!(twin.visibility(Pose::from_array(m.pose), &o.id), Visibility::Visible);
            }
        }
    }
}

#[test]
fn a_box_the_wheelchair_starts_against_does_not_trap_it() {
    // The scene puts the wheelchair 15 cm from a low sofa's box, well inside its 0.45 m
    // footprint. It may move away or along the sofa, never nearer.
    let twin = twin(
        json!([object("mug$1", [-2.0, 1.0, 1.0], SMALL)]),
        json!([obstacle("sofa", [0.6, -1.0, 0.2], [0.9, 2.0, 0.4])]),
    );
    let options = ViewpointOptions::default();
    let offsets = twin.reachable_offsets(twin.base(), &options);
    assert!(offsets.len() > 100, "{}", offsets.len());
    let to_sofa = |x: f64, y: f64| (0.15 - x).max(x - 1.05).max(0.0).hypot((-2.0 - y).max(y).max(0.0));
    assert!(offsets.iter().all(|&[x, y]| to_sofa(x, y) >= to_sofa(0.0, 0.0)));
    assert!(!offsets.contains(&[0.1, 0.0]) && offsets.contains(&[-0.1, 0.0]) && offsets.contains(&[0.0, 0.1]));
}
