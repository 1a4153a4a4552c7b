//! The renderer in a real browser: the camera models, picking against the core's perception on
//! every bundled scene, a WebGL2 frame read back pixel by pixel, and (printed, never asserted)
//! frame times for both views on the kitchen and on a generated scene of 2000 boxes.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use reconcile_core::scene::{Scene, SceneFile, TruthInstance, build_scene, load_scene};
use reconcile_core::twin::{Pose, Twin};
use reconcile_frontend::render::{Backend, Renderer};
use reconcile_frontend::render::{
    BackendChoice, BoxStyle, CLEAR_RGB8, OrbitCamera, RobotCamera, SceneData, SceneOptions, ViewCamera, Viewport,
    label_positions, pick, project, project_unclipped, ray, scene_data,
};
use std::collections::BTreeMap;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{console_log, wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

/// Every bundled scene: its name, the scene file and its PDDL domain.
const SCENES: &[(&str, &str, &str)] = &[
    ("kitchen", include_str!("../../assets/scenes/kitchen.json"), include_str!("../../assets/scenes/kitchen.pddl")),
    (
        "living room",
        include_str!("../../assets/scenes/living_room.json"),
        include_str!("../../assets/scenes/living_room.pddl"),
    ),
    ("breakfast", include_str!("../../assets/scenes/breakfast.json"), include_str!("../../assets/scenes/kitchen.pddl")),
];

fn load(name: &str, json: &str, pddl: &str) -> Scene {
    load_scene(name, json, &mut |_| Ok(pddl.to_owned())).unwrap()
}

fn kitchen() -> Scene {
    let (name, json, pddl) = SCENES[0];
    load(name, json, pddl)
}

fn truth_shown() -> SceneOptions {
    SceneOptions { show_truth: true, ..Default::default() }
}

fn twin_of(scene: &Scene) -> Twin {
    Twin::new(scene.twin.as_ref().unwrap())
}

fn pixel(p: [f32; 2]) -> [f64; 2] {
    [f64::from(p[0]), f64::from(p[1])]
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

// The camera models.

#[wasm_bindgen_test]
fn the_robot_camera_looks_level_along_the_heading() {
    let scene = scene_data(&kitchen(), &SceneOptions::default());
    let camera = RobotCamera::of(&scene).unwrap();
    assert_eq!(camera.eye(), nalgebra::Point3::new(0.0, 0.0, 1.1));
    let viewport = Viewport::new(640.0, 480.0);
    // Straight ahead at the camera's height: the middle of the picture.
    let ahead = project(&camera, viewport, [2.0, 0.0, 1.1]).unwrap();
    assert!(close(f64::from(ahead[0]), 320.0, 1e-3) && close(f64::from(ahead[1]), 240.0, 1e-3), "{ahead:?}");
    // At half the horizontal field of view to the left and right: the picture's edges.
    let (sin, cos) = 35.0_f64.to_radians().sin_cos();
    let left = project_unclipped(&camera, viewport, [2.0 * cos, 2.0 * sin, 0.7]).unwrap();
    let right = project_unclipped(&camera, viewport, [2.0 * cos, -2.0 * sin, 1.5]).unwrap();
    assert!(close(left[0], 0.0, 1e-6) && close(right[0], 640.0, 1e-6), "{left:?} {right:?}");
    // Above the camera is up in the picture, to the left is left.
    assert!(project(&camera, viewport, [2.0, 0.0, 1.5]).unwrap()[1] < 240.0);
    assert!(project(&camera, viewport, [2.0, 0.3, 1.1]).unwrap()[0] < 320.0);
    // The vertical field of view follows the aspect; the range is the far plane.
    assert!(close(camera.vfov_deg(1.0), 70.0, 1e-9));
    assert!(close(
        camera.vfov_deg(640.0 / 480.0),
        2.0 * (35.0_f64.to_radians().tan() * 0.75).atan().to_degrees(),
        1e-9
    ));
    assert_eq!(project(&camera, viewport, [3.05, 0.0, 1.1]), None, "beyond the range");
    assert_eq!(project(&camera, viewport, [-1.0, 0.0, 1.1]), None, "behind the camera");
    // Turned, the camera looks the other way.
    let turned = RobotCamera::new(Pose::new(0.0, 0.0, 90.0), camera.camera);
    assert!(project(&turned, viewport, [0.0, 2.0, 1.1]).is_some());
    assert_eq!(project(&turned, viewport, [2.0, 0.0, 1.1]), None);
    // The ray under the middle pixel goes straight ahead to the far plane.
    let (from, to) = ray(&camera, viewport, [320.0, 240.0]).unwrap();
    assert!((from - nalgebra::Point3::new(0.0, 0.0, 1.1)).norm() < 1e-9);
    assert!((to - nalgebra::Point3::new(3.0, 0.0, 1.1)).norm() < 1e-6, "{to:?}");
}

#[wasm_bindgen_test]
fn the_orbit_camera_orbits_pans_zooms_and_resets() {
    let scene = scene_data(&kitchen(), &truth_shown());
    let viewport = Viewport::new(800.0, 600.0);
    let mut camera = OrbitCamera::framing(&scene);
    let home = camera;
    // The framing shows every box.
    for b in &scene.boxes {
        assert!(project(&camera, viewport, b.centre).is_some(), "{:?} is off screen", b.id);
    }
    // The target is in the middle of the picture however the camera moves around it.
    let middle = |c: &OrbitCamera| project(c, viewport, c.target.into()).unwrap();
    camera.orbit(30.0, 10.0);
    let m = middle(&camera);
    assert!(close(f64::from(m[0]), 400.0, 1e-3) && close(f64::from(m[1]), 300.0, 1e-3));
    assert!(close((camera.eye() - camera.target).norm(), home.distance, 1e-9));
    camera.orbit(0.0, 500.0);
    assert_eq!(camera.elevation_deg, OrbitCamera::MAX_ELEVATION_DEG);
    // Panning moves the target across the picture by the drag: what was under the middle pixel
    // follows the pointer.
    camera.reset();
    let before = camera.target;
    camera.pan(100.0, 0.0, viewport);
    let moved = project(&camera, viewport, before.into()).unwrap();
    assert!(close(f64::from(moved[0]), 500.0, 0.5) && close(f64::from(moved[1]), 300.0, 0.5), "{moved:?}");
    // Zooming in halves the distance; it stops at the limits.
    camera.reset();
    camera.zoom(2.0);
    assert!(close(camera.distance, home.distance / 2.0, 1e-9));
    camera.zoom(1e9);
    assert_eq!(camera.distance, OrbitCamera::MIN_DISTANCE);
    camera.reset();
    assert_eq!(camera, home);
    // From the top the eye is straight above the target.
    camera.top_down();
    let eye = camera.eye();
    assert!(close(eye.x, home.target.x, 1e-9) && close(eye.y, home.target.y, 1e-9) && eye.z > home.target.z);
    let m = middle(&camera);
    assert!(close(f64::from(m[0]), 400.0, 1e-3) && close(f64::from(m[1]), 300.0, 1e-3));
}

// Picking.

/// A square canvas: the vertical field of view equals the horizontal one (70°), so the kitchen's
/// table centre, 32° below the camera, is in the picture.
const SQUARE: Viewport = Viewport::new(480.0, 480.0);

#[wasm_bindgen_test]
fn a_tap_on_each_object_the_robot_sees_picks_it() {
    let core = kitchen();
    let twin = twin_of(&core);
    let scene = scene_data(&core, &truth_shown());
    let camera = RobotCamera::of(&scene).unwrap();
    let seen = twin.perceive(twin.base());
    assert!(seen.len() >= 5, "{seen:?}");
    for id in &seen {
        let object = twin.object(id).unwrap();
        let at = project(&camera, SQUARE, object.centre.into()).unwrap_or_else(|| panic!("{id} is off the picture"));
        assert_eq!(pick(&camera, SQUARE, pixel(at), &scene).as_deref(), Some(id.as_str()), "a tap on {id}");
    }
    // The empty wall above everything picks nothing.
    assert_eq!(pick(&camera, SQUARE, [240.0, 2.0], &scene), None);
}

#[wasm_bindgen_test]
fn a_tap_on_a_hidden_object_picks_what_hides_it() {
    // Turned 40° to the left, the second green mug is in view but behind the fridge.
    let core = kitchen();
    let twin = twin_of(&core);
    let base = Pose::new(0.0, 0.0, 40.0);
    assert!(!twin.perceive(base).contains(&"mug_green$8".to_owned()));
    let scene = scene_data(&core, &SceneOptions { base: Some(base.to_array()), ..truth_shown() });
    let camera = RobotCamera::of(&scene).unwrap();
    let mug = twin.object("mug_green$8").unwrap().centre;
    let at = project(&camera, SQUARE, mug.into()).unwrap();
    assert_eq!(pick(&camera, SQUARE, pixel(at), &scene).as_deref(), Some("fridge"));
    // From above, the same mug is in plain view and a tap picks it.
    let around = OrbitCamera::new(mug.into(), 2.0, 0.0, 90.0);
    let at = project(&around, SQUARE, mug.into()).unwrap();
    assert_eq!(pick(&around, SQUARE, pixel(at), &scene).as_deref(), Some("mug_green$8"));
}

/// For every truth object of every bundled scene, from the base and turned through a full circle:
/// the robot's view has its centre within the picture's width exactly when perception has it in
/// view, and it is in the view's range and a tap on its centre picks it exactly when perception
/// sees it (the contract's centre rule: range by the distance to the centre).
#[wasm_bindgen_test]
fn the_robot_view_and_picking_agree_with_perception_on_every_scene() {
    let viewport = Viewport::new(640.0, 480.0);
    let mut seen_count = 0;
    let mut below_the_picture = std::collections::BTreeSet::new();
    for &(name, json, pddl) in SCENES {
        let core = load(name, json, pddl);
        let twin = twin_of(&core);
        for step in 0..12 {
            let base = Pose::new(twin.base().x, twin.base().y, twin.base().yaw_deg + f64::from(step) * 30.0);
            let scene = scene_data(&core, &SceneOptions { base: Some(base.to_array()), ..truth_shown() });
            let camera = RobotCamera::of(&scene).unwrap();
            let seen = twin.perceive(base);
            for object in twin.objects() {
                let centre: [f64; 3] = object.centre.into();
                let on_plane = project_unclipped(&camera, viewport, centre);
                let within_width = on_plane.is_some_and(|[x, _]| (0.0..=viewport.width).contains(&x));
                let bearing = {
                    let d = object.centre - camera.eye();
                    reconcile_core::twin::geometry::wrap_degrees(d.y.atan2(d.x).to_degrees() - base.yaw_deg)
                };
                let in_view = bearing.abs() <= twin.camera().hfov_deg / 2.0;
                assert_eq!(within_width, in_view, "{name}, {base:?}: {} at bearing {bearing}", object.id);
                let in_range = (object.centre - camera.eye()).norm() <= twin.camera().range;
                let picked = on_plane.and_then(|at| pick(&camera, viewport, at, &scene));
                let tapped = within_width && in_range && picked.as_deref() == Some(object.id.as_str());
                let perceived = seen.contains(&object.id);
                assert_eq!(tapped, perceived, "{name}, {base:?}: {} (picked {picked:?})", object.id);
                if perceived {
                    seen_count += 1;
                    if project(&camera, viewport, centre).is_none() {
                        below_the_picture.insert(format!("{name}: {}", object.id));
                    }
                }
            }
        }
    }
    assert!(seen_count > 30, "only {seen_count} sightings checked");
    console_log!(
        "perceived but above or below a 4:3 picture (vertical field of view {:.1}°): {below_the_picture:?}",
        RobotCamera::new(Pose::new(0.0, 0.0, 0.0), twin_of(&kitchen()).camera()).vfov_deg(4.0 / 3.0)
    );
}

// The scene data.

#[wasm_bindgen_test]
fn the_scene_shows_beliefs_solid_truth_as_ghosts_and_obstacles() {
    let core = kitchen();
    let style_of =
        |scene: &SceneData, id: &str| scene.boxes.iter().find(|b| b.id.as_deref() == Some(id)).map(|b| b.style);
    let hidden = scene_data(&core, &SceneOptions::default());
    assert_eq!(style_of(&hidden, "mug_green$2"), Some(BoxStyle::Solid));
    assert_eq!(style_of(&hidden, "mug_green$8"), None, "the truth is hidden");
    assert_eq!(style_of(&hidden, "fridge"), Some(BoxStyle::Obstacle));
    let shown = scene_data(
        &core,
        &SceneOptions {
            highlighted: Some("thermos$3".into()),
            suggested_delta: Some([0.5, 0.0, 30.0]),
            ..truth_shown()
        },
    );
    assert_eq!(style_of(&shown, "mug_green$8"), Some(BoxStyle::Ghost));
    assert_eq!(style_of(&shown, "toy_pineapple$9"), Some(BoxStyle::Ghost));
    assert_eq!(style_of(&shown, "thermos$3"), Some(BoxStyle::Highlighted));
    // Named as a person would, never by id.
    let label = |id: &str| shown.boxes.iter().find(|b| b.id.as_deref() == Some(id)).and_then(|b| b.label.clone());
    assert_eq!(label("mug_green$2").as_deref(), Some("green mug"));
    assert_eq!(label("ikea_bagganas$6").as_deref(), Some("kitchen cabinet"));
    // Ghosts are translucent; believed objects opaque.
    let ghost = shown.boxes.iter().find(|b| b.style == BoxStyle::Ghost).unwrap();
    assert!(ghost.colour.0[3] < 1.0);
    // The suggestion is the base moved in its own frame.
    let target = shown.suggestion.unwrap().target;
    assert!(close(target.x, 0.5, 1e-9) && close(target.yaw_deg, 30.0, 1e-9));
    // The grid is on half metres and covers everything.
    let grid = shown.grid;
    assert!(grid.min.iter().chain(&grid.max).all(|v| close((v / 0.5).round() * 0.5, *v, 1e-9)));
    assert!(grid.min[0] <= 0.0 && grid.max[0] >= 2.2 && grid.min[1] <= -1.1 && grid.max[1] >= 1.3);
    // Labels sit over the boxes the camera shows.
    let around = OrbitCamera::framing(&shown);
    let labels = label_positions(&around, Viewport::new(800.0, 600.0), &shown);
    assert_eq!(labels.len(), shown.boxes.len());
}

#[wasm_bindgen_test]
fn a_believed_object_without_a_twin_is_drawn_where_the_model_says() {
    let core = kitchen();
    let mut file = core.file.clone();
    let mut extra = BTreeMap::new();
    extra.insert("position".to_owned(), serde_json::json!([0.5, 0.5, 0.4]));
    file.world_model.instances.push(reconcile_core::scene::InstanceEntry {
        id: "mug_red$20".into(),
        class: "mug_red".into(),
        extra,
    });
    let scene = core.rebuilt(file).unwrap();
    let data = scene_data(&scene, &SceneOptions::default());
    let mug = data.boxes.iter().find(|b| b.id.as_deref() == Some("mug_red$20")).unwrap();
    assert_eq!((mug.centre, mug.style), ([0.5, 0.5, 0.4], BoxStyle::Solid));
    assert_eq!(mug.label.as_deref(), Some("red mug"));
}

// Drawing.

fn canvas(width: u32, height: u32) -> web_sys::HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let canvas: web_sys::HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    canvas.set_width(width);
    canvas.set_height(height);
    document.body().unwrap().append_child(&canvas).unwrap();
    canvas
}

/// The canvas's pixels as a 2D canvas copies them (read in the same task as the frame, before
/// the browser may clear the drawing buffer).
fn read_back(canvas: &web_sys::HtmlCanvasElement) -> impl Fn(u32, u32) -> [u8; 3] {
    let (width, height) = (canvas.width(), canvas.height());
    let document = web_sys::window().unwrap().document().unwrap();
    let copy: web_sys::HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    copy.set_width(width);
    copy.set_height(height);
    let context: web_sys::CanvasRenderingContext2d = copy.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    context.draw_image_with_html_canvas_element(canvas, 0.0, 0.0).unwrap();
    let data = context.get_image_data(0.0, 0.0, f64::from(width), f64::from(height)).unwrap().data().0;
    move |x, y| {
        let i = ((y * width + x) * 4) as usize;
        [data[i], data[i + 1], data[i + 2]]
    }
}

fn near_colour(a: [u8; 3], b: [u8; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= 3)
}

#[wasm_bindgen_test]
async fn a_webgl2_surface_renders_a_frame() {
    let core = kitchen();
    let scene = scene_data(&core, &truth_shown());
    let canvas = canvas(320, 240);
    let mut renderer = Renderer::with_backend(canvas.clone(), BackendChoice::WebGl2).await.unwrap();
    assert_eq!(renderer.backend(), Backend::WebGl2);
    renderer.update(&scene);
    let viewport = Viewport::new(320.0, 240.0);

    // The robot's view: the table below the middle, the empty wall in the top-right corner.
    let camera = RobotCamera::of(&scene).unwrap();
    renderer.render(&camera).unwrap();
    let pixel = read_back(&canvas);
    let thermos = project(&camera, viewport, [1.15, 0.05, 0.86]).unwrap();
    let on_thermos = pixel(thermos[0] as u32, thermos[1] as u32);
    let corner = pixel(318, 1);
    console_log!("robot view: thermos pixel {on_thermos:?}, corner {corner:?}, clear {CLEAR_RGB8:?}");
    assert!(near_colour(corner, CLEAR_RGB8), "the wall is the clear colour: {corner:?}");
    assert!(!near_colour(on_thermos, CLEAR_RGB8), "the thermos is drawn: {on_thermos:?}");

    // The view from around, after a resize: the table is drawn, in its own colour, not the floor's.
    renderer.resize(400, 300);
    assert_eq!((canvas.width(), canvas.height()), (400, 300));
    let around = OrbitCamera::framing(&scene);
    renderer.render(&around).unwrap();
    let pixel = read_back(&canvas);
    let table = project(&around, Viewport::new(400.0, 300.0), [1.4, -0.3, 0.72]).unwrap();
    let on_table = pixel(table[0] as u32, table[1] as u32);
    console_log!("view from around: table-top pixel {on_table:?}");
    assert!(!near_colour(on_table, CLEAR_RGB8), "{on_table:?}");
    // The table is wood-coloured: more red than blue.
    assert!(on_table[0] > on_table[2] + 30, "{on_table:?}");
}

#[wasm_bindgen_test]
async fn the_automatic_choice_sets_up_and_draws() {
    let scene = scene_data(&kitchen(), &truth_shown());
    let mut renderer = Renderer::new(canvas(64, 48)).await.unwrap();
    console_log!("automatic backend: {:?}", renderer.backend());
    renderer.update(&scene);
    renderer.render(&OrbitCamera::framing(&scene)).unwrap();
    // New data replaces the old, empty data draws the floor only.
    renderer.update(&SceneData { boxes: Vec::new(), ..scene });
    renderer.render(&OrbitCamera::new([0.0; 3], 3.0, 0.0, 45.0)).unwrap();
}

// Frame times (printed for the report, never asserted).

/// The kitchen with `boxes` objects in all: the generated kitchen's instances laid out on a
/// grid of shelves in front of the robot, as truth and beliefs at once.
fn generated(boxes: usize) -> Scene {
    let mut file: SceneFile = reconcile_core::synth::kitchen_world(boxes);
    let mut twin = kitchen().file.twin.unwrap();
    twin.truth.instances = file
        .world_model
        .instances
        .iter()
        .enumerate()
        .map(|(i, entry)| {
            let (column, row, level) = (i % 40, (i / 40) % 10, i / 400);
            TruthInstance {
                id: entry.id.clone(),
                class: entry.class.clone(),
                position: [0.8 + row as f64 * 0.3, -3.0 + column as f64 * 0.15, 0.1 + level as f64 * 0.3],
                size: [0.1, 0.1, 0.15],
                extra: BTreeMap::new(),
            }
        })
        .collect();
    twin.truth.state.clear();
    file.twin = Some(twin);
    build_scene("generated", file, &mut |_| Err("inline".into())).unwrap()
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

#[wasm_bindgen_test]
async fn frame_times() {
    let performance = web_sys::window().unwrap().performance().unwrap();
    // A 640x480 view at full resolution, and the drawing buffer the page gives it on this adapter
    // (on a software one, SOFTWARE_SCALE of it).
    let probe = Renderer::with_backend(canvas(640, 480), BackendChoice::WebGl2).await.unwrap();
    let scale = probe.pixels_per_css_pixel(1.0);
    console_log!(
        "adapter: {}; software: {}; drawing buffer per CSS pixel: {scale}",
        probe.adapter_name(),
        probe.software()
    );
    drop(probe);
    let mut sizes = vec![(640_u32, 480_u32)];
    if scale < 1.0 {
        sizes.push(((640.0 * scale).round() as u32, (480.0 * scale).round() as u32));
    }
    for name in ["kitchen", "2000 boxes"] {
        let start = performance.now();
        let core = if name == "kitchen" { kitchen() } else { generated(2000) };
        let scene = scene_data(&core, &truth_shown());
        console_log!("{name}: scene and scene data built in {:.0} ms", performance.now() - start);
        for &(width, height) in &sizes {
            idle().await;
            let canvas = canvas(width, height);
            let mut renderer = Renderer::with_backend(canvas.clone(), BackendChoice::WebGl2).await.unwrap();
            let start = performance.now();
            renderer.update(&scene);
            let update = performance.now() - start;
            let robot = RobotCamera::of(&scene).unwrap();
            let mut away = robot;
            away.pose.yaw_deg += 180.0;
            let around = OrbitCamera::framing(&scene);
            for (view, camera) in [("robot", &robot as &dyn ViewCamera), ("around", &around), ("away", &away)] {
                // Once to warm up (shader compilation), then timed.
                renderer.render(camera).unwrap();
                let (mut submit, mut finished) = (Vec::new(), Vec::new());
                for _ in 0..25 {
                    let start = performance.now();
                    renderer.render(camera).unwrap();
                    let submitted = performance.now();
                    // Reading one pixel back waits for the frame to be drawn.
                    read_one_pixel(&canvas);
                    submit.push(submitted - start);
                    finished.push(performance.now() - start);
                    // Each frame in a task of its own, as the page draws them.
                    idle().await;
                }
                // What the read-back alone costs, to tell it apart from drawing.
                let mut reading = Vec::new();
                for _ in 0..9 {
                    let start = performance.now();
                    read_one_pixel(&canvas);
                    reading.push(performance.now() - start);
                    idle().await;
                }
                console_log!(
                    "frame time, {name} ({} boxes), {view} view, {width}x{height}: median {:.2} ms to submit, {:.2} ms drawn and read back (reading back alone {:.2} ms; update {:.2} ms)",
                    scene.boxes.len(),
                    median(submit),
                    median(finished),
                    median(reading),
                    update
                );
            }
        }
    }
}

/// Lets the browser run other tasks (and the test runner poll the page).
async fn idle() {
    gloo_timers::future::TimeoutFuture::new(0).await;
}

fn read_one_pixel(canvas: &web_sys::HtmlCanvasElement) {
    let document = web_sys::window().unwrap().document().unwrap();
    let copy: web_sys::HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    copy.set_width(1);
    copy.set_height(1);
    let context: web_sys::CanvasRenderingContext2d = copy.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    context.draw_image_with_html_canvas_element(canvas, 0.0, 0.0).unwrap();
    let _ = context.get_image_data(0.0, 0.0, 1.0, 1.0).unwrap();
}
