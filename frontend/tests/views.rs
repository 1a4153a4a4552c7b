//! The Scene and Camera panels' 3D views in a real browser (wasm-bindgen-test, headless
//! Chromium): they mount with a canvas and the objects as buttons, a tap on an object fills the
//! question or offers "You missed this" and sends the recovery for operators only, and they draw
//! again on a change and not without one. The fakes are those of `app.rs`, copied.
#![allow(clippy::unwrap_used, clippy::expect_used, dead_code, reason = "tests fail loudly; shared fakes")]

use futures::FutureExt;
use leptos::mount::mount_to;
use leptos::prelude::*;
use leptos::task::tick;
use reconcile_core::explain::{ExplainOptions, explain_answered};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover_answered};
use reconcile_core::scene::{Scene, SceneFile};
use reconcile_core::wire::{
    ActionsReport, ExplainRequest, Explanation, HealthReport, HistoryReport, RecoverReport, RecoverRequest,
    RobotLinkStatus, RobotReport, SceneReport, UndoReport,
};
use reconcile_frontend::client::{Api, ApiFuture, ClientError};
use reconcile_frontend::commands;
use reconcile_frontend::ctx::Ctx;
use reconcile_frontend::local::scene_of;
use reconcile_frontend::render::{RobotCamera, SceneData, SceneOptions, Viewport, pick, project, scene_data};
use reconcile_frontend::services::{
    EventStream, Heard, Listener, MemoryStore, Services, Speaker, StreamConnection, StreamSignal, Timer,
};
use reconcile_frontend::store::{PageStoreFields, Reply, Turn};
use reconcile_frontend::ui::app::Shell;
use reconcile_frontend::ui::views::{TapOffer, tap_offer};
use std::cell::{Cell, RefCell};
use std::rc::Rc;
use std::sync::Arc;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

// ----- the kitchen ---------------------------------------------------------------------------------

fn kitchen_file() -> SceneFile {
    let mut file: SceneFile = serde_json::from_str(include_str!("../../assets/scenes/kitchen.json")).unwrap();
    file.domain = include_str!("../../assets/scenes/kitchen.pddl").to_owned();
    file
}

fn robot_report() -> RobotReport {
    RobotReport {
        link: RobotLinkStatus {
            kind: "twin".into(),
            connected: true,
            detail: "the scene's digital twin".into(),
            last_model_at: None,
        },
        base: None,
        visible: vec!["red_apple$1".into(), "mug_green$2".into()],
        camera_frames: 0,
    }
}

fn kitchen_report(role: &str, may_change_model: bool) -> SceneReport {
    SceneReport {
        model_version: 0,
        role: role.into(),
        may_change_model,
        truth_visible: true,
        scene: kitchen_file(),
        robot: robot_report(),
    }
}

fn kitchen() -> Arc<Scene> {
    scene_of(&kitchen_report("local", true)).unwrap()
}

fn explained(query: &str) -> Explanation {
    explain_answered(&kitchen(), query, &[], &mut LexicalOracle::new(), ExplainOptions::default()).unwrap()
}

// ----- fakes ---------------------------------------------------------------------------------------

type HeardReport = Rc<dyn Fn(Heard)>;
type SignalReport = Rc<dyn Fn(StreamSignal)>;
type Task = Box<dyn FnOnce()>;

/// A server that answers like the real one, by running the core on the kitchen, until it is
/// switched off (then every request fails as unreachable) or told to fail once.
struct FakeServer {
    report: RefCell<SceneReport>,
    scene: Arc<Scene>,
    online: Cell<bool>,
    /// The answer to the next request instead of the core's.
    fail_next: RefCell<Option<ClientError>>,
    /// Whether the scene needs a token, and which one.
    required_token: RefCell<Option<String>>,
    token: RefCell<Option<String>>,
    explains: RefCell<Vec<ExplainRequest>>,
    recovers: RefCell<Vec<RecoverRequest>>,
    calls: RefCell<Vec<&'static str>>,
}

impl FakeServer {
    fn new(report: SceneReport) -> Rc<Self> {
        let scene = scene_of(&report).unwrap();
        Rc::new(FakeServer {
            report: RefCell::new(report),
            scene,
            online: Cell::new(true),
            fail_next: RefCell::new(None),
            required_token: RefCell::new(None),
            token: RefCell::new(None),
            explains: RefCell::default(),
            recovers: RefCell::default(),
            calls: RefCell::default(),
        })
    }

    fn count(&self, call: &str) -> usize {
        self.calls.borrow().iter().filter(|c| **c == call).count()
    }

    fn answer<T: 'static>(&self, call: &'static str, value: impl FnOnce() -> T) -> ApiFuture<T> {
        self.calls.borrow_mut().push(call);
        let result = if !self.online.get() {
            Err(ClientError::Unreachable("the network request failed".into()))
        } else if let Some(error) = self.fail_next.borrow_mut().take() {
            Err(error)
        } else if self.required_token.borrow().is_some() && *self.required_token.borrow() != *self.token.borrow() {
            Err(ClientError::Unauthorized)
        } else {
            Ok(value())
        };
        async move { result }.boxed_local()
    }
}

impl Api for FakeServer {
    fn set_token(&self, token: Option<String>) {
        *self.token.borrow_mut() = token;
    }

    fn token(&self) -> Option<String> {
        self.token.borrow().clone()
    }

    fn health(&self) -> ApiFuture<HealthReport> {
        self.answer("health", || HealthReport { status: "ok".into(), robot_link: None, model_version: 0 })
    }

    fn scene(&self) -> ApiFuture<SceneReport> {
        let report = self.report.borrow().clone();
        self.answer("scene", move || report)
    }

    fn actions(&self) -> ApiFuture<ActionsReport> {
        let graph = self.scene.grounder.full_graph(&self.scene.state);
        self.answer("actions", move || ActionsReport {
            available: graph.available,
            blocked: Some(graph.blocked.into_iter().collect()),
        })
    }

    fn history(&self) -> ApiFuture<HistoryReport> {
        self.answer("history", || HistoryReport { changes: Vec::new(), turns: Vec::new() })
    }

    fn explain(&self, request: ExplainRequest) -> ApiFuture<Explanation> {
        self.explains.borrow_mut().push(request.clone());
        let scene = Arc::clone(&self.scene);
        self.answer("explain", move || {
            let mut oracle = LexicalOracle::new();
            explain_answered(&scene, &request.query, &request.answers, &mut oracle, ExplainOptions::default()).unwrap()
        })
    }

    fn recover(&self, request: RecoverRequest) -> ApiFuture<RecoverReport> {
        self.recovers.borrow_mut().push(request.clone());
        let scene = Arc::clone(&self.scene);
        self.answer("recover", move || {
            let mut oracle = LexicalOracle::new();
            recover_answered(
                &scene,
                &request.query,
                &request.answers,
                &request.rebuttal,
                &mut oracle,
                &RecoverOptions::default(),
            )
            .unwrap()
            .report
        })
    }

    fn undo(&self) -> ApiFuture<UndoReport> {
        self.calls.borrow_mut().push("undo");
        async { Err(ClientError::Refused { status: 409, message: "there is no change to undo".into() }) }.boxed_local()
    }

    fn events_url(&self) -> String {
        "/api/events".into()
    }
}

#[derive(Default)]
struct FakeSpeaker {
    spoken: RefCell<Vec<String>>,
}

impl Speaker for FakeSpeaker {
    fn available(&self) -> bool {
        true
    }

    fn speak(&self, text: &str) {
        self.spoken.borrow_mut().push(text.to_owned());
    }

    fn cancel(&self) {}
}

struct FakeListener {
    available: bool,
    report: RefCell<Option<HeardReport>>,
}

impl Listener for FakeListener {
    fn available(&self) -> bool {
        self.available
    }

    fn listen(&self, report: Rc<dyn Fn(Heard)>) {
        *self.report.borrow_mut() = Some(report);
    }

    fn stop(&self) {}
}

/// An event stream the test drives: each connection's reporter is kept.
#[derive(Default)]
struct FakeEvents {
    connections: RefCell<Vec<SignalReport>>,
}

struct FakeConnection;

impl StreamConnection for FakeConnection {
    fn close(&self) {}
}

impl EventStream for FakeEvents {
    fn connect(&self, _url: &str, report: Rc<dyn Fn(StreamSignal)>) -> Result<Box<dyn StreamConnection>, String> {
        self.connections.borrow_mut().push(report);
        Ok(Box::new(FakeConnection))
    }
}

impl FakeEvents {
    fn count(&self) -> usize {
        self.connections.borrow().len()
    }

    /// Sends a signal on the newest connection.
    fn send(&self, signal: StreamSignal) {
        let report = Rc::clone(self.connections.borrow().last().unwrap());
        report(signal);
    }
}

/// Timers the test fires by hand: no waiting.
#[derive(Default)]
struct FakeTimer {
    pending: RefCell<Vec<(u32, Task)>>,
    delays: RefCell<Vec<u32>>,
}

impl Timer for FakeTimer {
    fn after(&self, millis: u32, task: Box<dyn FnOnce()>) {
        self.delays.borrow_mut().push(millis);
        self.pending.borrow_mut().push((millis, task));
    }
}

impl FakeTimer {
    /// Runs every pending task of at least `min_millis` (the reconnections, not the debounces).
    fn fire(&self, min_millis: u32) {
        let (due, rest): (Vec<_>, Vec<_>) = self.pending.take().into_iter().partition(|(ms, _)| *ms >= min_millis);
        *self.pending.borrow_mut() = rest;
        for (_, task) in due {
            task();
        }
    }

    fn reconnect_delays(&self) -> Vec<u32> {
        self.delays.borrow().iter().copied().filter(|d| *d >= 1000).collect()
    }
}

struct Fakes {
    server: Rc<FakeServer>,
    local: Rc<MemoryStore>,
    session: Rc<MemoryStore>,
    speaker: Rc<FakeSpeaker>,
    listener: Rc<FakeListener>,
    events: Rc<FakeEvents>,
    timer: Rc<FakeTimer>,
    touch_layout: bool,
}

impl Fakes {
    fn new(report: SceneReport) -> Self {
        Fakes {
            server: FakeServer::new(report),
            local: Rc::default(),
            session: Rc::default(),
            speaker: Rc::default(),
            listener: Rc::new(FakeListener { available: false, report: RefCell::new(None) }),
            events: Rc::default(),
            timer: Rc::default(),
            touch_layout: false,
        }
    }

    fn services(&self) -> Services {
        Services {
            api: self.server.clone(),
            local: self.local.clone(),
            session: self.session.clone(),
            speaker: self.speaker.clone(),
            listener: self.listener.clone(),
            events: self.events.clone(),
            timer: self.timer.clone(),
            touch_layout: self.touch_layout,
        }
    }
}

// ----- mounting --------------------------------------------------------------------------------------

fn fresh_element() -> web_sys::HtmlElement {
    let document = document();
    let element = document.create_element("div").unwrap();
    document.body().unwrap().append_child(&element).unwrap();
    element.unchecked_into()
}

/// Mounts `view` on a fresh element under a context on `services`; the context is returned so
/// the test can fill the store. The mount stays for the rest of the test run.
fn mount_with<V: IntoView + 'static>(
    services: Services,
    view: impl FnOnce() -> V + 'static,
) -> (web_sys::HtmlElement, Ctx) {
    let element = fresh_element();
    let slot = Rc::new(Cell::new(None));
    let handle = mount_to(element.clone(), {
        let slot = Rc::clone(&slot);
        move || {
            slot.set(Some(Ctx::provide(services)));
            view()
        }
    });
    std::mem::forget(handle);
    (element, slot.get().unwrap())
}

/// Lets the page's tasks and effects run.
async fn settle() {
    for _ in 0..8 {
        tick().await;
    }
}

fn all(root: &web_sys::HtmlElement, selector: &str) -> Vec<web_sys::HtmlElement> {
    let list = root.query_selector_all(selector).unwrap();
    (0..list.length()).filter_map(|i| list.item(i)).map(|n| n.unchecked_into()).collect()
}

fn texts(root: &web_sys::HtmlElement, selector: &str) -> Vec<String> {
    all(root, selector).iter().map(|e| e.text_content().unwrap_or_default().trim().to_owned()).collect()
}

fn button(root: &web_sys::HtmlElement, name: &str) -> Option<web_sys::HtmlElement> {
    all(root, "button").into_iter().find(|b| b.text_content().unwrap_or_default().trim() == name)
}

fn labelled_field(root: &web_sys::HtmlElement, label: &str) -> Option<web_sys::HtmlElement> {
    let label = all(root, "label").into_iter().find(|l| l.text_content().unwrap_or_default().trim() == label)?;
    let id = label.get_attribute("for")?;
    root.query_selector(&format!("#{id}")).ok().flatten().map(|e| e.unchecked_into())
}

/// Types into a text box as a person would: the value, then an `input` event.
fn type_into(field: &web_sys::HtmlElement, text: &str) {
    if let Some(area) = field.dyn_ref::<web_sys::HtmlTextAreaElement>() {
        area.set_value(text);
    } else if let Some(input) = field.dyn_ref::<web_sys::HtmlInputElement>() {
        input.set_value(text);
    }
    let init = web_sys::EventInit::new();
    init.set_bubbles(true);
    let event = web_sys::Event::new_with_event_init_dict("input", &init).unwrap();
    field.dispatch_event(&event).unwrap();
}

fn answered(id: u64, query: &str, explanation: Explanation) -> Turn {
    Turn {
        id,
        query: query.into(),
        at: "2026-01-01T00:00:00Z".into(),
        answers: Vec::new(),
        asked: Vec::new(),
        reply: Reply::Answered { explanation: Box::new(explanation), on_tablet: false },
        rebuttals: Vec::new(),
    }
}

/// Asks through the box on the page and lets the answer arrive.
async fn ask(root: &web_sys::HtmlElement, query: &str) {
    let field = labelled_field(root, "Ask the robot").expect("the box is named \"Ask the robot\"");
    type_into(&field, query);
    settle().await;
    button(root, "Send").expect("a Send button").click();
    settle().await;
}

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
    assert!(scene_buttons.contains(&"The green mug".to_owned()), "{scene_buttons:?}");
    assert!(scene_buttons.contains(&"The toy pineapple (not in my model)".to_owned()), "{scene_buttons:?}");
    assert!(scene_buttons.iter().all(|b| !b.contains('$')), "{scene_buttons:?}");
    assert_eq!(texts(&root, "[data-view=camera] li button"), ["The red apple", "The green mug"]);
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
