//! The Scene and Camera panels' 3D views in a real browser (wasm-bindgen-test, headless
//! Chromium): they mount with a canvas and the objects as buttons, a tap on an object fills the
//! question or offers "You missed this" and sends the recovery for operators only, and they draw
//! again on a change and not without one; "Drive there" moves the robot for operators only,
//! objects of one class are told apart in words, and the camera's picture is shown with the
//! twin's outlines. The fakes and helpers are shared with `app.rs` in `support/` (with a robot that
//! moves and sends a picture).
#![allow(clippy::unwrap_used, clippy::expect_used, dead_code, reason = "tests fail loudly; shared fakes")]

use leptos::prelude::*;
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover_answered};
use reconcile_core::twin::Pose;
use reconcile_core::wire::{RecoverReport, SceneReport};
use reconcile_frontend::client::{CameraImage, ClientError};
use reconcile_frontend::commands;
use reconcile_frontend::ctx::Ctx;
use reconcile_frontend::local::scene_of;
use reconcile_frontend::render::{RobotCamera, SceneData, SceneOptions, Viewport, pick, project, scene_data};
use reconcile_frontend::store::{PageStoreFields, Rebuttal, RebuttalOutcome, Reply, Turn};
use reconcile_frontend::ui::app::Shell;
use reconcile_frontend::ui::views::{TapOffer, tap_offer};
use reconcile_frontend::words::ObjectNames;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

mod support;
use support::*;

// ----- the views -----------------------------------------------------------------------------------

/// Waits (without a timed assertion) until both views have drawn at least once.
async fn until_drawn(root: &web_sys::HtmlElement) {
    for _ in 0..400 {
        settle().await;
        let drawn = canvases(root).iter().all(|c| renders(c) > 0);
        if canvases(root).len() == 2 && drawn {
            return;
        }
        gloo_timers::future::TimeoutFuture::new(10).await;
    }
    panic!("the views never drew");
}

fn canvases(root: &web_sys::HtmlElement) -> Vec<web_sys::HtmlElement> {
    all(root, "canvas.view-canvas")
}

fn canvas_of(root: &web_sys::HtmlElement, view: &str) -> web_sys::HtmlCanvasElement {
    root.query_selector(&format!("[data-view={view}] canvas")).unwrap().unwrap().unchecked_into()
}

fn renders(canvas: &web_sys::HtmlElement) -> u32 {
    canvas.get_attribute("data-renders").and_then(|r| r.parse().ok()).unwrap_or(0)
}

fn render_counts(root: &web_sys::HtmlElement) -> Vec<u32> {
    canvases(root).iter().map(renders).collect()
}

/// What the camera view draws for this report (the page builds the same).
fn camera_data(report: &SceneReport) -> SceneData {
    let scene = scene_of(report).unwrap();
    let options = SceneOptions {
        base: report.robot.base,
        highlighted: None,
        show_truth: report.truth_visible,
        suggested_delta: None,
    };
    scene_data(&scene, &options)
}

/// Where an object's centre is on the camera's canvas (CSS pixels), checked to pick it.
fn centre_on_camera(report: &SceneReport, canvas: &web_sys::HtmlCanvasElement, id: &str) -> [f64; 2] {
    let data = camera_data(report);
    let camera = RobotCamera::of(&data).unwrap();
    let viewport = Viewport::new(f64::from(canvas.client_width()), f64::from(canvas.client_height()));
    let item = data.boxes.iter().find(|b| b.id.as_deref() == Some(id)).unwrap();
    let [x, y] = project(&camera, viewport, item.centre).expect("the object is in the camera's view");
    let pixel = [f64::from(x), f64::from(y)];
    assert_eq!(pick(&camera, viewport, pixel, &data).as_deref(), Some(id), "nothing hides {id} there");
    pixel
}

fn pointer(kind: &str, canvas: &web_sys::HtmlCanvasElement, at: [f64; 2]) {
    let rect = canvas.get_bounding_client_rect();
    let init = web_sys::PointerEventInit::new();
    init.set_bubbles(true);
    init.set_pointer_id(7);
    init.set_is_primary(true);
    init.set_pointer_type("touch");
    init.set_client_x((rect.left() + at[0]).round() as i32);
    init.set_client_y((rect.top() + at[1]).round() as i32);
    let event = web_sys::PointerEvent::new_with_event_init_dict(kind, &init).unwrap();
    canvas.dispatch_event(&event).unwrap();
}

/// A tap as a finger makes it: down and up at the same place.
async fn tap(canvas: &web_sys::HtmlCanvasElement, at: [f64; 2]) {
    pointer("pointerdown", canvas, at);
    pointer("pointerup", canvas, at);
    settle().await;
}

fn question_box(root: &web_sys::HtmlElement) -> String {
    let field: web_sys::HtmlTextAreaElement = labelled_field(root, "Ask the robot").unwrap().unchecked_into();
    field.value()
}

async fn mounted(report: SceneReport) -> (Fakes, web_sys::HtmlElement, Ctx) {
    let fakes = Fakes::new(report);
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    until_drawn(&root).await;
    (fakes, root, ctx)
}

#[wasm_bindgen_test]
fn a_tap_offers_a_question_a_missed_object_or_an_obstacle() {
    let scene = kitchen();
    assert_eq!(
        tap_offer(&scene, "mug_green$2", true),
        TapOffer::Ask { question: "Why can't you grasp the green mug?".into() }
    );
    assert_eq!(tap_offer(&scene, "toy_pineapple$9", true), TapOffer::Missed { object: "the toy pineapple".into() });
    assert_eq!(
        tap_offer(&scene, "toy_pineapple$9", false),
        TapOffer::Ask { question: "Why can't you grasp the toy pineapple?".into() }
    );
    assert_eq!(tap_offer(&scene, "fridge", true), TapOffer::Obstacle { name: "fridge".into() });
}

#[wasm_bindgen_test]
async fn the_views_mount_with_a_canvas_and_the_objects_as_buttons() {
    let (_fakes, root, _ctx) = mounted(kitchen_report("local", true)).await;
    assert_eq!(all(&root, "[data-view=scene] canvas").len(), 1);
    assert_eq!(all(&root, "[data-view=camera] canvas").len(), 1);
    let scene_buttons = texts(&root, "[data-view=scene] li button");
    assert!(scene_buttons.contains(&"The green mug on the table".to_owned()), "{scene_buttons:?}");
    assert!(scene_buttons.contains(&"The toy pineapple (not in my model)".to_owned()), "{scene_buttons:?}");
    assert!(scene_buttons.iter().all(|b| !b.contains('$')), "{scene_buttons:?}");
    assert_eq!(texts(&root, "[data-view=camera] li button"), ["The red apple", "The green mug on the table"]);
    // Labels over the views, in words (those that would cover another are left out), ghosts said so.
    let labels = texts(&root, ".view-label");
    assert!(!labels.is_empty() && labels.iter().all(|l| !l.contains('$')), "{labels:?}");
    let ghosts = texts(&root, ".view-label[data-style=ghost]");
    assert!(ghosts.iter().all(|l| l.ends_with("(not in my model)")), "{ghosts:?}");
    assert!(button(&root, "Reset view").is_some());
    let top_down = button(&root, "Top-down view").unwrap();
    assert_eq!(top_down.get_attribute("aria-pressed").as_deref(), Some("false"));
    top_down.click();
    settle().await;
    assert_eq!(top_down.get_attribute("aria-pressed").as_deref(), Some("true"));
}

#[wasm_bindgen_test]
async fn a_tap_on_a_known_object_fills_the_question() {
    let report = kitchen_report("local", true);
    let (fakes, root, _ctx) = mounted(report.clone()).await;
    let canvas = canvas_of(&root, "camera");
    let at = centre_on_camera(&report, &canvas, "red_apple$1");
    tap(&canvas, at).await;
    assert_eq!(question_box(&root), "Why can't you grasp the red apple?");
    assert!(texts(&root, ".tap-offer").is_empty());
    assert_eq!(fakes.server.count("recover"), 0);
}

#[wasm_bindgen_test]
async fn a_tap_on_a_missed_object_offers_you_missed_this_and_sends_the_recovery() {
    let report = kitchen_report("local", true);
    let (fakes, root, _ctx) = mounted(report.clone()).await;
    let canvas = canvas_of(&root, "camera");
    let at = centre_on_camera(&report, &canvas, "toy_pineapple$9");
    tap(&canvas, at).await;
    let offer = texts(&root, "[data-view=camera] .tap-offer p").join(" ");
    assert!(offer.contains("You missed this: the toy pineapple."), "{offer}");
    assert_eq!(fakes.server.count("recover"), 0, "nothing is sent before it is confirmed");
    button(&root, "Yes, tell the robot").unwrap().click();
    for _ in 0..4 {
        settle().await;
    }
    let recovers = fakes.server.recovers.borrow().clone();
    assert_eq!(recovers.len(), 1, "{recovers:?}");
    assert_eq!(recovers[0].query, "Why can't you grasp the toy pineapple?");
    assert_eq!(recovers[0].rebuttal, "this is the toy pineapple");
}

#[wasm_bindgen_test]
async fn a_missed_object_is_pointed_out_against_the_current_turn() {
    let report = kitchen_report("local", true);
    let (fakes, root, ctx) = mounted(report).await;
    ctx.store.conversation().write().push(answered(
        1,
        "Why can't you grasp the green mug?",
        explained("Why can't you grasp the green mug?"),
    ));
    settle().await;
    let ghost = all(&root, "[data-view=scene] li button")
        .into_iter()
        .find(|b| b.text_content().unwrap_or_default().contains("not in my model"))
        .unwrap();
    ghost.click();
    settle().await;
    button(&root, "Yes, tell the robot").unwrap().click();
    for _ in 0..4 {
        settle().await;
    }
    let recovers = fakes.server.recovers.borrow().clone();
    assert_eq!(recovers.len(), 1, "{:?}", texts(&root, ".tap-box"));
    assert_eq!(recovers[0].query, "Why can't you grasp the green mug?");
    assert!(recovers[0].rebuttal.starts_with("this is the "), "{:?}", recovers[0]);
}

#[wasm_bindgen_test]
async fn a_viewers_tap_only_fills_the_question() {
    let report = kitchen_report("viewer", false);
    let (fakes, root, _ctx) = mounted(report.clone()).await;
    let canvas = canvas_of(&root, "camera");
    let at = centre_on_camera(&report, &canvas, "toy_pineapple$9");
    tap(&canvas, at).await;
    assert_eq!(question_box(&root), "Why can't you grasp the toy pineapple?");
    assert!(texts(&root, ".tap-offer").is_empty());
    assert!(button(&root, "Yes, tell the robot").is_none());
    assert_eq!(fakes.server.count("recover"), 0);
}

#[wasm_bindgen_test]
async fn the_views_draw_again_on_a_change_and_not_without_one() {
    let (_fakes, root, ctx) = mounted(kitchen_report("local", true)).await;
    let before = render_counts(&root);
    // Things the views do not show: the speech switch, a question still waiting for its answer.
    ctx.store.speech_on().set(true);
    ctx.store.conversation().write().push(Turn {
        id: 99,
        query: "Why can't you grasp the red apple?".into(),
        at: "2026-01-01T00:00:00Z".into(),
        answers: Vec::new(),
        asked: Vec::new(),
        reply: Reply::Pending,
        rebuttals: Vec::new(),
        later: None,
    });
    settle().await;
    assert_eq!(render_counts(&root), before, "no change, no frame");
    // The robot moves: both views draw again, once.
    ctx.store.robot().update(|r| {
        if let Some(r) = r {
            r.base = Some([0.3, 0.0, 10.0]);
        }
    });
    settle().await;
    let moved = render_counts(&root);
    assert_eq!(moved, before.iter().map(|n| n + 1).collect::<Vec<_>>());
    // The explanation of the current turn highlights its object: both draw again.
    ctx.store.conversation().write().push(answered(
        100,
        "Why can't you grasp the green mug?",
        explained("Why can't you grasp the green mug?"),
    ));
    settle().await;
    let highlighted = render_counts(&root);
    assert!(highlighted.iter().zip(&moved).all(|(h, m)| h > m), "{highlighted:?} after {moved:?}");
    // A camera move draws the twin only.
    button(&root, "Reset view").unwrap().click();
    settle().await;
    let reset = render_counts(&root);
    let twin = canvas_of(&root, "scene");
    let _ = twin;
    button(&root, "Top-down view").unwrap().click();
    settle().await;
    let after = render_counts(&root);
    assert_eq!(after[0], reset[0] + 1, "the twin drew the top-down view");
    assert_eq!(after[1], reset[1], "the camera view did not change");
}

// ----- Drive there -----------------------------------------------------------------------------------

/// Waits (without a timed assertion) until `ready` holds, letting tasks, timers and the browser run.
async fn until(what: &str, mut ready: impl FnMut() -> bool) {
    for _ in 0..300 {
        settle().await;
        if ready() {
            return;
        }
        gloo_timers::future::TimeoutFuture::new(10).await;
    }
    panic!("never: {what}");
}

/// The recovery of pointing out the green mug the robot missed, as the core makes it.
fn missed_mug_recovery() -> RecoverReport {
    let query = "Why can't you grasp the green mug?";
    recover_answered(
        &kitchen(),
        query,
        &[],
        "this is the green mug",
        &mut LexicalOracle::new(),
        &RecoverOptions::default(),
    )
    .unwrap()
    .report
}

#[wasm_bindgen_test]
async fn drive_there_sends_the_suggested_movement_and_the_robot_follows() {
    let (fakes, root, ctx) = mounted(kitchen_report("local", true)).await;
    ask(&root, "Why can't you grasp the green mug?").await;
    // The green mug the robot missed, by its button in the Scene panel, then confirmed.
    let missed = all(&root, "[data-view=scene] li button")
        .into_iter()
        .find(|b| b.text_content().unwrap_or_default().trim() == "The green mug by the fridge (not in my model)")
        .expect("the missed green mug is told apart by where it is");
    missed.click();
    settle().await;
    button(&root, "Yes, tell the robot").unwrap().click();
    until("the recovery's steps", || button(&root, "Drive there").is_some()).await;
    let suggested = ctx.store.suggestion().get_untracked().expect("the recovery suggested a movement");
    assert!(!texts(&root, ".recovery .steps li").is_empty());
    let before = render_counts(&root);

    // The link is down the first time: said in words, with Try again.
    *fakes.server.fail_next.borrow_mut() =
        Some(ClientError::Server { status: 503, message: "the robot link is down; the movement was not sent".into() });
    button(&root, "Drive there").unwrap().click();
    until("the failure in words", || !texts(&root, ".drive.failed p").is_empty()).await;
    let said = texts(&root, ".drive.failed p").join(" ");
    assert!(said.contains("did not move") && said.contains("link is down"), "{said}");
    assert!(ctx.store.robot().with_untracked(|r| r.as_ref().unwrap().base.is_none()), "nothing moved");

    button(&root, "Try again").unwrap().click();
    until("the move", || !texts(&root, ".drive.done").is_empty()).await;
    let moves = fakes.server.moves.borrow().clone();
    assert_eq!(moves.len(), 2, "{moves:?}");
    assert_eq!(moves[1].base_delta, suggested.base_delta, "the suggestion's delta is sent");
    // The store has the robot's new pose: the camera view draws from there, and the suggestion,
    // drawn only from the base it was made at, no longer applies.
    let base = ctx.store.robot().with_untracked(|r| r.as_ref().unwrap().base);
    let expected = Pose::new(0.0, 0.0, 0.0).moved(suggested.base_delta).to_array();
    assert_eq!(base, Some(expected));
    assert_eq!(suggested.delta_at(base), None);
    let after = render_counts(&root);
    assert!(after.iter().zip(&before).all(|(a, b)| a > b), "both views drew again: {after:?} after {before:?}");
    assert!(button(&root, "Drive there").is_none(), "it moved once");
}

#[wasm_bindgen_test]
async fn a_viewer_gets_no_drive_there() {
    let (fakes, root, ctx) = mounted(kitchen_report("viewer", false)).await;
    let recovery = missed_mug_recovery();
    assert!(recovery.recovery.movement_suggestion.is_some(), "{:?}", recovery.recovery);
    ctx.store.conversation().write().push(Turn {
        rebuttals: vec![Rebuttal {
            id: 2,
            text: "this is the green mug".into(),
            at: "2026-01-01T00:00:00Z".into(),
            outcome: RebuttalOutcome::Done(Box::new(recovery)),
        }],
        ..answered(1, "Why can't you grasp the green mug?", explained("Why can't you grasp the green mug?"))
    });
    settle().await;
    assert!(!texts(&root, ".recovery .steps li").is_empty(), "the viewer sees the steps");
    assert!(button(&root, "Drive there").is_none());
    assert_eq!(fakes.server.moves.borrow().len(), 0);
}

// ----- telling objects of one class apart ------------------------------------------------------------

#[wasm_bindgen_test]
fn two_green_mugs_get_different_names() {
    let scene = kitchen();
    let names = ObjectNames::new(&scene, None);
    // By the nearest furniture or obstacle.
    assert_eq!(names.name(&scene, "mug_green$2"), "the green mug on the table");
    assert_eq!(names.name(&scene, "mug_green$8"), "the green mug by the fridge");
    assert_eq!(names.name(&scene, "red_apple$1"), "the red apple", "an object alone keeps its name");

    // Both on the table: by their side, seen from the robot (the left is +y when it faces +x).
    let mut file = kitchen_file();
    let twin = file.twin.as_mut().unwrap();
    twin.truth.instances.iter_mut().find(|i| i.id == "mug_green$8").unwrap().position = [1.2, -0.4, 0.8];
    let report = SceneReport { scene: file.clone(), ..kitchen_report("local", true) };
    let scene = scene_of(&report).unwrap();
    let names = ObjectNames::new(&scene, None);
    assert_eq!(names.name(&scene, "mug_green$2"), "the green mug on the left");
    assert_eq!(names.name(&scene, "mug_green$8"), "the green mug on the right");
    // Turned round, the sides swap.
    let names = ObjectNames::new(&scene, Some([2.4, 0.0, 180.0]));
    assert_eq!(names.name(&scene, "mug_green$2"), "the green mug on the right");

    // No positions (no twin), both in the model: by their order.
    let mut file = kitchen_file();
    file.twin = None;
    let mut extra = file.world_model.instances[1].clone();
    extra.id = "mug_green$8".into();
    file.world_model.instances.push(extra);
    let report = SceneReport { scene: file, ..kitchen_report("local", true) };
    let scene = scene_of(&report).unwrap();
    let names = ObjectNames::new(&scene, None);
    assert_eq!(names.name(&scene, "mug_green$2"), "the first green mug");
    assert_eq!(names.name(&scene, "mug_green$8"), "the second green mug");
}

#[wasm_bindgen_test]
async fn the_panels_and_labels_tell_the_two_green_mugs_apart() {
    let (_fakes, root, _ctx) = mounted(kitchen_report("local", true)).await;
    let buttons = texts(&root, "[data-view=scene] li button");
    let mugs: Vec<&String> = buttons.iter().filter(|b| b.contains("green mug")).collect();
    assert_eq!(mugs, ["The green mug on the table", "The green mug by the fridge (not in my model)"], "{buttons:?}");
    let world = texts(&root, ".world li strong");
    assert!(world.contains(&"The green mug on the table".to_owned()), "{world:?}");
    // The labels over the views: never the bare class twice, never an id.
    let labels = texts(&root, ".view-label");
    let bare = labels.iter().filter(|l| l.starts_with("green mug") && !l.contains(" the ")).count();
    assert_eq!(bare, 0, "{labels:?}");
    assert!(labels.iter().all(|l| !l.contains('$')), "{labels:?}");
}

#[wasm_bindgen_test]
async fn labels_stay_inside_their_canvas() {
    let (_fakes, root, _ctx) = mounted(kitchen_report("local", true)).await;
    // The twin moved (shift-drag) until its objects sit at the canvas's left edge.
    let twin = canvas_of(&root, "scene");
    let (width, height) = (f64::from(twin.client_width()), f64::from(twin.client_height()));
    let drag = |kind: &str, at: [f64; 2]| {
        let rect = twin.get_bounding_client_rect();
        let init = web_sys::PointerEventInit::new();
        init.set_bubbles(true);
        init.set_pointer_id(3);
        init.set_is_primary(true);
        init.set_shift_key(true);
        init.set_client_x((rect.left() + at[0]).round() as i32);
        init.set_client_y((rect.top() + at[1]).round() as i32);
        twin.dispatch_event(&web_sys::PointerEvent::new_with_event_init_dict(kind, &init).unwrap()).unwrap();
    };
    drag("pointerdown", [width / 2.0, height / 2.0]);
    drag("pointermove", [width * 0.25, height / 2.0]);
    drag("pointermove", [4.0, height / 2.0]);
    drag("pointerup", [4.0, height / 2.0]);
    settle().await;
    for view in ["scene", "camera"] {
        let canvas = canvas_of(&root, view);
        let (width, height) = (f64::from(canvas.client_width()), f64::from(canvas.client_height()));
        let labels = all(&root, &format!("[data-view={view}] .view-label"));
        assert!(!labels.is_empty(), "the {view} view has labels");
        for label in labels {
            // Each label sits centred above its anchor (`left`, `top` in CSS pixels).
            let style = label.get_attribute("style").unwrap_or_default();
            let number = |key: &str| -> f64 {
                let rest = &style[style.find(key).unwrap() + key.len()..];
                rest.trim_start().split("px").next().unwrap().trim().parse().unwrap()
            };
            let (x, y) = (number("left:"), number("top:"));
            let text_width = label.get_bounding_client_rect().width();
            let text = label.text_content().unwrap_or_default();
            assert!(
                x - text_width / 2.0 >= 0.0 && x + text_width / 2.0 <= width && y >= 24.0 && y <= height,
                "{text:?} ({text_width} px wide) at {x}, {y} is cut off by the {width} x {height} {view} view"
            );
        }
    }
}

// ----- the camera's picture --------------------------------------------------------------------------

/// A 64 x 48 grey PNG.
const TINY_PNG: [u8; 124] = [
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00,
    0x40, 0x00, 0x00, 0x00, 0x30, 0x08, 0x02, 0x00, 0x00, 0x00, 0x2e, 0x29, 0xeb, 0x48, 0x00, 0x00, 0x00, 0x43, 0x49,
    0x44, 0x41, 0x54, 0x78, 0xda, 0xed, 0xcf, 0x41, 0x09, 0x00, 0x00, 0x08, 0x04, 0xb0, 0x8b, 0x6e, 0x04, 0x23, 0x18,
    0xd5, 0x0a, 0x7e, 0x85, 0xc1, 0x0a, 0x2c, 0xd5, 0xf3, 0x5a, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04,
    0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04,
    0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0xae, 0x16, 0x1d, 0x56, 0x41, 0x2d, 0xc3, 0xae, 0xaf, 0x9b, 0x00, 0x00,
    0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82,
];

#[wasm_bindgen_test]
async fn the_camera_panel_shows_the_robots_picture_with_the_outlines() {
    let mut report = kitchen_report("local", true);
    report.robot.camera_frames = 1;
    let fakes = Fakes::new(report);
    *fakes.server.camera.borrow_mut() =
        Some(CameraImage { bytes: TINY_PNG.to_vec(), content_type: "image/png".into() });
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    until_drawn(&root).await;
    until("the picture loaded", || {
        all(&root, "[data-view=camera] img")
            .first()
            .and_then(|img| img.dyn_ref::<web_sys::HtmlImageElement>().map(|i| i.complete() && i.natural_width() == 64))
            .unwrap_or(false)
    })
    .await;
    assert_eq!(fakes.server.count("camera"), 1);
    let img = all(&root, "[data-view=camera] img").remove(0);
    let name = img.get_attribute("alt").unwrap_or_default();
    assert!(name.contains("robot's camera"), "the picture has an accessible name: {name:?}");
    assert!(img.get_attribute("src").unwrap_or_default().starts_with("blob:"));
    // The outlines over it, in the picture's own pixels, named in words.
    until("the outlines", || !all(&root, "[data-view=camera] svg.outlines g.outline").is_empty()).await;
    // The picture's size comes from its load event, which can run after `complete()` is true.
    let svg = root.query_selector("[data-view=camera] svg.outlines").unwrap().unwrap();
    until("the outlines in the picture's own pixels", || svg.get_attribute("viewBox").as_deref() == Some("0 0 64 48"))
        .await;
    // Their labels at the page's label size over the picture, inside it, none covering another.
    until("the outlines' labels", || !all(&root, "[data-view=camera] .picture-box .view-label").is_empty()).await;
    let outlined = texts(&root, "[data-view=camera] .picture-box .view-label");
    assert!(outlined.iter().any(|t| t.contains("red apple")), "{outlined:?}");
    assert!(outlined.iter().all(|t| !t.contains('$')), "{outlined:?}");
    let picture = img.get_bounding_client_rect();
    let boxes: Vec<web_sys::DomRect> = all(&root, "[data-view=camera] .picture-box .view-label")
        .iter()
        .map(|l| l.get_bounding_client_rect())
        .collect();
    for (i, a) in boxes.iter().enumerate() {
        assert!(a.height() >= 16.0, "a label is at least 16 px tall: {}", a.height());
        assert!(
            a.left() >= picture.left() - 0.5 && a.right() <= picture.right() + 0.5,
            "{outlined:?}: label {i} inside the picture"
        );
        for b in &boxes[i + 1..] {
            let apart =
                a.right() <= b.left() || b.right() <= a.left() || a.bottom() <= b.top() || b.bottom() <= a.top();
            assert!(apart, "{outlined:?}: labels overlap");
        }
    }
    assert!(texts(&root, "[data-view=camera] figcaption").iter().any(|c| c.contains("latest picture")));
}
