//! What the web app's browser tests share: the kitchen, a fake server that answers like the
//! real one by running the core (with a camera picture and a robot that moves), fake browser
//! services, and helpers to mount the page and act on it as a person would.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    dead_code,
    unused_imports,
    reason = "tests fail loudly; each test binary uses part of these"
)]

use futures::FutureExt;
use leptos::mount::mount_to;
use leptos::prelude::*;
use leptos::task::tick;
use reconcile_core::explain::{ExplainOptions, explain_answered};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover_answered};
use reconcile_core::scene::{Scene, SceneFile};
use reconcile_core::twin::{Pose, Twin};
use reconcile_core::wire::{
    ActionsReport, ExplainRequest, Explanation, HealthReport, HistoryReport, MoveRequest, RecoverReport,
    RecoverRequest, RobotLinkStatus, RobotReport, SceneReport, UndoReport,
};
use reconcile_frontend::client::{Api, ApiFuture, CameraImage, ClientError};
use reconcile_frontend::commands;
use reconcile_frontend::ctx::Ctx;
use reconcile_frontend::local::scene_of;
use reconcile_frontend::render::{RobotCamera, SceneData, SceneOptions, Viewport, pick, project, scene_data};
use reconcile_frontend::services::{
    EventStream, Heard, Listener, MemoryStore, Services, Speaker, StreamConnection, StreamSignal, Timer,
};
use reconcile_frontend::store::{PageStoreFields, Rebuttal, RebuttalOutcome, Reply, Turn};
use reconcile_frontend::ui::app::Shell;
use reconcile_frontend::ui::views::{TapOffer, tap_offer};
use reconcile_frontend::words::ObjectNames;
use std::cell::{Cell, RefCell};
use std::rc::Rc;
use std::sync::Arc;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

// ----- the kitchen ---------------------------------------------------------------------------------

pub fn kitchen_file() -> SceneFile {
    let mut file: SceneFile = serde_json::from_str(include_str!("../../../assets/scenes/kitchen.json")).unwrap();
    file.domain = include_str!("../../../assets/scenes/kitchen.pddl").to_owned();
    file
}

pub fn robot_report() -> RobotReport {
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

pub fn kitchen_report(role: &str, may_change_model: bool) -> SceneReport {
    SceneReport {
        model_version: 0,
        role: role.into(),
        may_change_model,
        truth_visible: true,
        scene: kitchen_file(),
        robot: robot_report(),
    }
}

pub fn kitchen() -> Arc<Scene> {
    scene_of(&kitchen_report("local", true)).unwrap()
}

pub fn explained(query: &str) -> Explanation {
    explain_answered(&kitchen(), query, &[], &mut LexicalOracle::new(), ExplainOptions::default()).unwrap()
}

// ----- fakes ---------------------------------------------------------------------------------------

pub type HeardReport = Rc<dyn Fn(Heard)>;
pub type SignalReport = Rc<dyn Fn(StreamSignal)>;
pub type Task = Box<dyn FnOnce()>;

/// A server that answers like the real one, by running the core on the kitchen, until it is
/// switched off (then every request fails as unreachable) or told to fail once.
pub struct FakeServer {
    pub report: RefCell<SceneReport>,
    pub scene: Arc<Scene>,
    pub online: Cell<bool>,
    /// The answer to the next request instead of the core's.
    pub fail_next: RefCell<Option<ClientError>>,
    /// Whether the scene needs a token, and which one.
    pub required_token: RefCell<Option<String>>,
    pub token: RefCell<Option<String>>,
    pub explains: RefCell<Vec<ExplainRequest>>,
    pub recovers: RefCell<Vec<RecoverRequest>>,
    pub moves: RefCell<Vec<MoveRequest>>,
    /// The picture `GET /api/robot/camera` answers with, if the robot has sent one.
    pub camera: RefCell<Option<CameraImage>>,
    pub calls: RefCell<Vec<&'static str>>,
}

impl FakeServer {
    pub fn new(report: SceneReport) -> Rc<Self> {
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
            moves: RefCell::default(),
            camera: RefCell::default(),
            calls: RefCell::default(),
        })
    }

    pub fn count(&self, call: &str) -> usize {
        self.calls.borrow().iter().filter(|c| **c == call).count()
    }

    pub fn answer<T: 'static>(&self, call: &'static str, value: impl FnOnce() -> T) -> ApiFuture<T> {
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

    fn move_robot(&self, request: MoveRequest) -> ApiFuture<RobotReport> {
        self.moves.borrow_mut().push(request.clone());
        let twin = Twin::new(self.scene.twin.as_ref().unwrap());
        let base = self.report.borrow().robot.base.map(Pose::from_array).unwrap_or_else(|| twin.base());
        let moved = base.moved(request.base_delta);
        self.answer("move", || {
            let mut report = self.report.borrow_mut();
            report.robot.base = Some(moved.to_array());
            report.robot.visible = twin.perceive(moved);
            report.robot.clone()
        })
    }

    fn camera_image(&self) -> ApiFuture<CameraImage> {
        let image = self.camera.borrow().clone();
        self.answer("camera", || image)
            .map(|r| r.and_then(|i| i.ok_or(ClientError::Refused { status: 404, message: "no camera frame".into() })))
            .boxed_local()
    }

    fn events_url(&self) -> String {
        "/api/events".into()
    }
}

#[derive(Default)]
pub struct FakeSpeaker {
    pub spoken: RefCell<Vec<String>>,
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

pub struct FakeListener {
    pub available: bool,
    pub report: RefCell<Option<HeardReport>>,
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
pub struct FakeEvents {
    pub connections: RefCell<Vec<SignalReport>>,
}

pub struct FakeConnection;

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
    pub fn count(&self) -> usize {
        self.connections.borrow().len()
    }

    /// Sends a signal on the newest connection.
    pub fn send(&self, signal: StreamSignal) {
        let report = Rc::clone(self.connections.borrow().last().unwrap());
        report(signal);
    }
}

/// Timers the test fires by hand: no waiting.
#[derive(Default)]
pub struct FakeTimer {
    pub pending: RefCell<Vec<(u32, Task)>>,
    pub delays: RefCell<Vec<u32>>,
}

impl Timer for FakeTimer {
    fn after(&self, millis: u32, task: Box<dyn FnOnce()>) {
        self.delays.borrow_mut().push(millis);
        self.pending.borrow_mut().push((millis, task));
    }
}

impl FakeTimer {
    /// Runs every pending task of at least `min_millis` (the reconnections, not the debounces).
    pub fn fire(&self, min_millis: u32) {
        let (due, rest): (Vec<_>, Vec<_>) = self.pending.take().into_iter().partition(|(ms, _)| *ms >= min_millis);
        *self.pending.borrow_mut() = rest;
        for (_, task) in due {
            task();
        }
    }

    pub fn reconnect_delays(&self) -> Vec<u32> {
        self.delays.borrow().iter().copied().filter(|d| *d >= 1000).collect()
    }
}

pub struct Fakes {
    pub server: Rc<FakeServer>,
    pub local: Rc<MemoryStore>,
    pub session: Rc<MemoryStore>,
    pub speaker: Rc<FakeSpeaker>,
    pub listener: Rc<FakeListener>,
    pub events: Rc<FakeEvents>,
    pub timer: Rc<FakeTimer>,
    pub touch_layout: bool,
}

impl Fakes {
    pub fn new(report: SceneReport) -> Self {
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

    pub fn services(&self) -> Services {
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

/// A fresh element to mount on, on a page that has the app's own stylesheet (once), so views
/// are laid out as in the app: a canvas's size comes from its box, never from its drawing buffer.
pub fn fresh_element() -> web_sys::HtmlElement {
    let document = document();
    if document.get_element_by_id("app-style").is_none() {
        let style = document.create_element("style").unwrap();
        style.set_id("app-style");
        style.set_text_content(Some(include_str!("../../style.css")));
        document.head().unwrap().append_child(&style).unwrap();
    }
    let element = document.create_element("div").unwrap();
    document.body().unwrap().append_child(&element).unwrap();
    element.unchecked_into()
}

/// Mounts `view` on a fresh element under a context on `services`; the context is returned so
/// the test can fill the store. The mount stays for the rest of the test run.
pub fn mount_with<V: IntoView + 'static>(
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
pub async fn settle() {
    for _ in 0..8 {
        tick().await;
    }
}

pub fn all(root: &web_sys::HtmlElement, selector: &str) -> Vec<web_sys::HtmlElement> {
    let list = root.query_selector_all(selector).unwrap();
    (0..list.length()).filter_map(|i| list.item(i)).map(|n| n.unchecked_into()).collect()
}

pub fn texts(root: &web_sys::HtmlElement, selector: &str) -> Vec<String> {
    all(root, selector).iter().map(|e| e.text_content().unwrap_or_default().trim().to_owned()).collect()
}

pub fn button(root: &web_sys::HtmlElement, name: &str) -> Option<web_sys::HtmlElement> {
    all(root, "button").into_iter().find(|b| b.text_content().unwrap_or_default().trim() == name)
}

pub fn labelled_field(root: &web_sys::HtmlElement, label: &str) -> Option<web_sys::HtmlElement> {
    let label = all(root, "label").into_iter().find(|l| l.text_content().unwrap_or_default().trim() == label)?;
    let id = label.get_attribute("for")?;
    root.query_selector(&format!("#{id}")).ok().flatten().map(|e| e.unchecked_into())
}

/// Types into a text box as a person would: the value, then an `input` event.
pub fn type_into(field: &web_sys::HtmlElement, text: &str) {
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

pub fn answered(id: u64, query: &str, explanation: Explanation) -> Turn {
    Turn {
        id,
        query: query.into(),
        at: "2026-01-01T00:00:00Z".into(),
        answers: Vec::new(),
        asked: Vec::new(),
        reply: Reply::Answered { explanation: Box::new(explanation), on_tablet: false },
        rebuttals: Vec::new(),
        later: None,
    }
}

/// Asks through the box on the page and lets the answer arrive.
pub async fn ask(root: &web_sys::HtmlElement, query: &str) {
    let field = labelled_field(root, "Ask the robot").expect("the box is named \"Ask the robot\"");
    type_into(&field, query);
    settle().await;
    button(root, "Send").expect("a Send button").click();
    settle().await;
}
