//! The Scene and Camera panels' 3D views: one canvas each, drawn by the renderer only when
//! something it shows changed (the model, the robot's pose, the object asked about, the camera,
//! the canvas's size), with HTML labels over it, gestures (orbit, pan, zoom) on the twin, taps
//! that pick an object, and the robot camera's latest picture with the twin's outlines over it.
//!
//! The views keep no model state: their scene data is a function of the store, rebuilt when the
//! store changes; only the renderer, the camera around the twin and the pointers in play live here.

use crate::commands;
use crate::ctx::Ctx;
use crate::render::{
    BoxStyle, LabelPosition, OrbitCamera, Renderer, RobotCamera, SceneData, SceneOptions, ViewCamera, Viewport,
    label_positions, pick, project, project_unclipped, scene_data,
};
use crate::store::PageStoreFields;
use crate::words::{ObjectNames, object_words};
use leptos::prelude::*;
use leptos::task::spawn_local;
use reconcile_core::naming::{Namer, capitalise};
use reconcile_core::scene::Scene;
use wasm_bindgen::JsCast;
use wasm_bindgen::closure::Closure;

/// Which of the two views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewKind {
    /// The digital twin seen from around, moved by the person.
    Twin,
    /// What the robot's camera sees from its base.
    Robot,
}

impl ViewKind {
    fn name(self) -> &'static str {
        match self {
            ViewKind::Twin => "twin",
            ViewKind::Robot => "robot",
        }
    }
}

/// What a tap on an object (or its button) leads to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TapOffer {
    /// A known object: a question about it for the box to ask in.
    Ask { question: String },
    /// An object the twin has and the robot's model lacks: the page offers to tell the robot
    /// (operators only).
    Missed { object: String },
    /// Something that is in the way but is not an object the robot handles (an obstacle).
    Obstacle { name: String },
}

/// The question a tap on a known object offers.
pub fn question_about(object: &str) -> String {
    format!("Why can't you grasp {object}?")
}

/// What a tap on `id` offers: a question about a known object, the offer to point out an object
/// the robot missed (when the caller may change the model), or the name of an obstacle. A viewer's
/// tap on a missed object only offers the question.
pub fn tap_offer(scene: &Scene, id: &str, may_change_model: bool) -> TapOffer {
    let object = object_words(scene, id);
    let believed = scene.instance(id).is_some();
    let in_truth = scene.twin.as_ref().is_some_and(|t| t.truth.instances.iter().any(|i| i.id == id));
    match (believed, in_truth) {
        (true, _) => TapOffer::Ask { question: question_about(&object) },
        (false, true) if may_change_model => TapOffer::Missed { object },
        (false, true) => TapOffer::Ask { question: question_about(&object) },
        (false, false) => TapOffer::Obstacle { name: Namer::new(scene, true).symbol_words(id) },
    }
}

/// What the panel says after a tap: an offer waiting for a confirmation, or a note.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TapNote {
    /// `object` is what the robot is told; `shown` what the page shows, told apart from others
    /// of its class.
    Missed {
        object: String,
        shown: String,
    },
    Said(String),
}

/// The labels of objects whose class repeats, told apart in words ("green mug by the fridge").
fn told_apart(scene: &Scene, mut data: SceneData, base: Option<[f64; 3]>) -> SceneData {
    let names = ObjectNames::new(scene, base);
    for item in &mut data.boxes {
        if let Some(name) = item.id.as_deref().and_then(|id| names.told_apart(id)) {
            item.label = Some(name.strip_prefix("the ").unwrap_or(name).to_owned());
        }
    }
    data
}

/// The signals a panel shares with its view: what a tap offered.
#[derive(Debug, Clone, Copy)]
pub struct TapSlot(pub RwSignal<Option<TapNote>>);

impl TapSlot {
    pub fn new() -> Self {
        TapSlot(RwSignal::new(None))
    }

    /// Acts on a tap on `id`: fills the question, offers "You missed this", or names the obstacle.
    pub fn tapped(self, ctx: Ctx, id: &str) {
        let Some(scene) = ctx.store.scene().get_untracked() else { return };
        let note = match tap_offer(
            &scene,
            id,
            ctx.store.report().with_untracked(|r| r.as_ref().is_some_and(|r| r.may_change_model)),
        ) {
            TapOffer::Ask { question } => {
                commands::fill_question(ctx, &question);
                TapNote::Said(format!(
                    "I put \u{201c}{question}\u{201d} in the box to ask in: send it, or change it first."
                ))
            }
            TapOffer::Missed { object } => {
                let base = ctx.store.robot().with_untracked(|r| r.as_ref().and_then(|r| r.base));
                TapNote::Missed { shown: ObjectNames::new(&scene, base).name(&scene, id), object }
            }
            TapOffer::Obstacle { name } => {
                TapNote::Said(capitalise(&format!("that is the {name}: it is in the way, not something I handle.")))
            }
        };
        self.0.set(Some(note));
    }
}

impl Default for TapSlot {
    fn default() -> Self {
        TapSlot::new()
    }
}

/// The offer after a tap, with its buttons: "You missed this: the toy pineapple" and
/// "Yes, tell the robot" for operators; otherwise what the tap did.
#[component]
pub fn TapBox(taps: TapSlot) -> impl IntoView {
    let ctx = Ctx::used();
    let slot = taps;
    let body = move || match slot.0.get()? {
        TapNote::Said(text) => Some(view! { <p class="tap-note">{text}</p> }.into_any()),
        TapNote::Missed { object, shown } => {
            let confirm = {
                let object = object.clone();
                move |_| {
                    let sent = commands::point_out_missed(ctx, &object);
                    slot.0.set(Some(TapNote::Said(if sent {
                        format!(
                            "I told the robot \u{201c}{}\u{201d}; its answer is in the conversation.",
                            commands::missed_rebuttal(&object)
                        )
                    } else {
                        "Nothing was sent: only an operator can correct the robot's model.".to_owned()
                    })));
                }
            };
            Some(
                view! {
                    <div class="tap-offer">
                        <p>
                            <strong>{format!("You missed this: {shown}.")}</strong>
                            " The robot's model does not have it."
                        </p>
                        <div class="tap-actions">
                            <button type="button" class="primary" on:click=confirm>
                                "Yes, tell the robot"
                            </button>
                            <button type="button" class="secondary" on:click=move |_| slot.0.set(None)>
                                "Not now"
                            </button>
                        </div>
                    </div>
                }
                .into_any(),
            )
        }
    };
    view! {
        <div class="tap-box" role="status" aria-live="polite">
            {body}
        </div>
    }
}

/// The camera a view draws from.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Eye {
    Orbit(OrbitCamera),
    Robot(RobotCamera),
}

impl Eye {
    fn camera(&self) -> &dyn ViewCamera {
        match self {
            Eye::Orbit(camera) => camera,
            Eye::Robot(camera) => camera,
        }
    }
}

/// The pointers on the twin's canvas, for telling a tap from a drag and a pinch.
#[derive(Debug, Default)]
struct Gestures {
    /// Pointer id and where it is (CSS pixels from the canvas's corner).
    pointers: Vec<(i32, [f64; 2])>,
    /// How far the pointers moved since the first went down; a tap moves less than [`TAP_SLOP`].
    travelled: f64,
    /// More than one pointer was down during this gesture (no tap then).
    several: bool,
}

/// A tap moves at most this far (CSS pixels).
const TAP_SLOP: f64 = 8.0;
/// Keyboard steps: degrees per arrow key, zoom factor per + or -.
const KEY_DEGREES: f64 = 10.0;
const KEY_ZOOM: f64 = 1.2;

/// The non-reactive part of a view: the renderer and what it last drew.
struct ViewState {
    kind: ViewKind,
    canvas: Option<web_sys::HtmlCanvasElement>,
    renderer: Option<Renderer>,
    data: Option<SceneData>,
    orbit: Option<OrbitCamera>,
    /// The canvas's size in CSS pixels and the device pixel ratio.
    css: [f64; 2],
    dpr: f64,
    drawn: Option<(SceneData, Eye, [u32; 2])>,
    renders: u32,
    gestures: Gestures,
    observer: Option<(web_sys::ResizeObserver, Closure<dyn FnMut()>)>,
}

impl ViewState {
    fn new(kind: ViewKind) -> Self {
        ViewState {
            kind,
            canvas: None,
            renderer: None,
            data: None,
            orbit: None,
            css: [0.0, 0.0],
            dpr: 1.0,
            drawn: None,
            renders: 0,
            gestures: Gestures::default(),
            observer: None,
        }
    }

    fn eye(&self) -> Option<Eye> {
        match self.kind {
            ViewKind::Twin => self.orbit.map(Eye::Orbit),
            ViewKind::Robot => self.data.as_ref().and_then(RobotCamera::of).map(Eye::Robot),
        }
    }

    fn viewport(&self) -> Viewport {
        Viewport::new(self.css[0], self.css[1])
    }

    fn device_size(&self) -> [u32; 2] {
        let scale = self.renderer.as_ref().map_or(self.dpr, |r| r.pixels_per_css_pixel(self.dpr));
        let device = |css: f64| (css * scale).round().clamp(1.0, 8192.0) as u32;
        [device(self.css[0]), device(self.css[1])]
    }

    /// Takes new scene data; answers whether it differs from the last.
    fn set_data(&mut self, data: Option<SceneData>) -> bool {
        if self.data == data {
            return false;
        }
        if self.kind == ViewKind::Twin
            && self.orbit.is_none()
            && let Some(data) = &data
        {
            self.orbit = Some(OrbitCamera::framing(data));
        }
        self.data = data;
        true
    }

    /// Measures the canvas (after a resize).
    fn measure(&mut self) {
        if let Some(canvas) = &self.canvas {
            self.css = [f64::from(canvas.client_width()), f64::from(canvas.client_height())];
            self.dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio()).max(0.5);
        }
    }

    /// Draws a frame if anything it shows changed since the last one: the labels to place and the
    /// number of frames drawn so far.
    fn draw(&mut self) -> Option<Result<(Vec<LabelPosition>, u32), String>> {
        let eye = self.eye()?;
        let size = self.device_size();
        let viewport = self.viewport();
        if viewport.width < 1.0 || viewport.height < 1.0 {
            return None;
        }
        let data = self.data.as_ref()?;
        let renderer = self.renderer.as_mut()?;
        let previous = self.drawn.as_ref();
        if previous.is_some_and(|(d, e, s)| d == data && *e == eye && *s == size) {
            return None;
        }
        if previous.is_none_or(|(d, _, _)| d != data) {
            renderer.update(data);
        }
        if let Some(canvas) = &self.canvas
            && (canvas.width(), canvas.height()) != (size[0], size[1])
        {
            canvas.set_width(size[0]);
            canvas.set_height(size[1]);
        }
        renderer.resize(size[0], size[1]);
        let result = renderer.render(eye.camera());
        self.renders += 1;
        match result {
            Ok(()) => {
                let labels = readable_labels(label_positions(eye.camera(), viewport, data), viewport);
                self.drawn = Some((data.clone(), eye, size));
                Some(Ok((labels, self.renders)))
            }
            Err(error) => Some(Err(error.to_string())),
        }
    }

    /// The object under a pixel (CSS pixels from the canvas's corner).
    fn pick(&self, pixel: [f64; 2]) -> Option<String> {
        let eye = self.eye()?;
        pick(eye.camera(), self.viewport(), pixel, self.data.as_ref()?)
    }
}

/// Whether the renderer could be set up.
#[derive(Debug, Clone, PartialEq, Eq)]
enum ViewStatus {
    Starting,
    Drawing,
    Failed(String),
}

/// A view's handles, `Copy` for event handlers.
#[derive(Clone, Copy)]
struct Handles {
    state: StoredValue<ViewState, LocalStorage>,
    labels: RwSignal<Vec<LabelPosition>>,
    renders: RwSignal<u32>,
    status: RwSignal<ViewStatus>,
    /// Bumped when the scene data changes (the camera picture's outlines follow it).
    data_version: RwSignal<u32>,
}

impl Handles {
    fn redraw(self) {
        match self.state.try_update_value(ViewState::draw).flatten() {
            Some(Ok((labels, renders))) => {
                self.labels.set(labels);
                self.renders.set(renders);
            }
            Some(Err(message)) => {
                self.renders.set(self.state.with_value(|s| s.renders));
                web_sys::console::warn_1(&format!("3D view: {message}").into());
            }
            None => {}
        }
    }

    /// Changes the twin's camera, then draws.
    fn move_orbit(self, change: impl FnOnce(&mut OrbitCamera, Viewport)) {
        self.state.update_value(|s| {
            let viewport = s.viewport();
            if let Some(orbit) = s.orbit.as_mut() {
                change(orbit, viewport);
            }
        });
        self.redraw();
    }
}

/// A change of the twin's camera by a key.
type OrbitChange = Box<dyn FnOnce(&mut OrbitCamera, Viewport)>;

/// Where a pointer event is on its canvas, CSS pixels.
fn on_canvas(ev: &web_sys::PointerEvent, canvas: Option<&web_sys::HtmlCanvasElement>) -> [f64; 2] {
    match canvas {
        Some(canvas) => {
            let rect = canvas.get_bounding_client_rect();
            [f64::from(ev.client_x()) - rect.left(), f64::from(ev.client_y()) - rect.top()]
        }
        None => [f64::from(ev.offset_x()), f64::from(ev.offset_y())],
    }
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

fn midpoint(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0]
}

/// About how wide a label is on the page (CSS pixels): 16 px bold text, about 11 px a character
/// (the stylesheet's sans-serif is DejaVu Sans on Debian's Chromium: "microwave" measured 113 px
/// in its bold), with its padding and border.
fn label_width(label: &LabelPosition) -> f32 {
    label_words(label).chars().count() as f32 * 11.0 + 18.0
}

/// How tall a label is, and the gap between it and its anchor above which it sits.
const LABEL_HEIGHT: f32 = 28.0;
/// The least room kept between a label and the canvas's edge.
const LABEL_MARGIN: f32 = 4.0;

/// A label's anchor moved so that the whole label lies inside the canvas (it sits centred above
/// its anchor): a label of an object near the edge is not cut off.
fn inside(label: &mut LabelPosition, viewport: Viewport) {
    let (width, height) = (viewport.width as f32, viewport.height as f32);
    let half = label_width(label) / 2.0;
    let [x, y] = label.at;
    let x = if 2.0 * (half + LABEL_MARGIN) >= width {
        width / 2.0
    } else {
        x.clamp(half + LABEL_MARGIN, width - half - LABEL_MARGIN)
    };
    let y = if LABEL_HEIGHT + 2.0 * LABEL_MARGIN >= height {
        LABEL_HEIGHT + LABEL_MARGIN
    } else {
        y.clamp(LABEL_HEIGHT + LABEL_MARGIN, height - LABEL_MARGIN)
    };
    label.at = [x, y];
}

/// The labels that can be read: the object asked about first, then believed objects, then
/// ghosts, then obstacles, each kept inside the canvas; a label that would cover one already
/// placed is left out (its object is still a button in the list).
fn readable_labels(mut labels: Vec<LabelPosition>, viewport: Viewport) -> Vec<LabelPosition> {
    for label in &mut labels {
        inside(label, viewport);
    }
    let rank = |style: BoxStyle| match style {
        BoxStyle::Highlighted => 0,
        BoxStyle::Solid => 1,
        BoxStyle::Ghost => 2,
        BoxStyle::Obstacle => 3,
    };
    labels.sort_by_key(|l| rank(l.style));
    let rect = |l: &LabelPosition| {
        let width = label_width(l);
        [l.at[0] - width / 2.0, l.at[1] - LABEL_HEIGHT, l.at[0] + width / 2.0, l.at[1]]
    };
    let mut placed: Vec<[f32; 4]> = Vec::new();
    labels
        .into_iter()
        .filter(|label| {
            let r = rect(label);
            let free = placed.iter().all(|p| r[2] <= p[0] || r[0] >= p[2] || r[3] <= p[1] || r[1] >= p[3]);
            if free {
                placed.push(r);
            }
            free
        })
        .collect()
}

/// A label's words: ghosts say they are not in the model, the object asked about says so.
fn label_words(label: &LabelPosition) -> String {
    match label.style {
        BoxStyle::Ghost => format!("{} (not in my model)", label.text),
        BoxStyle::Highlighted => format!("{} (asked about)", label.text),
        _ => label.text.clone(),
    }
}

/// Labels placed over a view or a picture, each centred above its anchor (CSS pixels).
fn label_spans(labels: Vec<LabelPosition>) -> impl IntoView {
    labels
        .into_iter()
        .map(|label| {
            let style = format!("left: {:.0}px; top: {:.0}px", label.at[0], label.at[1]);
            view! {
                <span class="view-label" data-style=style_name(label.style) style=style>
                    {label_words(&label)}
                </span>
            }
        })
        .collect_view()
}

fn style_name(style: BoxStyle) -> &'static str {
    match style {
        BoxStyle::Solid => "solid",
        BoxStyle::Ghost => "ghost",
        BoxStyle::Highlighted => "highlighted",
        BoxStyle::Obstacle => "obstacle",
    }
}

/// One of the two 3D views on a canvas, drawn from the store, with its labels; taps go to `slot`.
#[component]
pub fn SceneCanvas(kind: ViewKind, taps: TapSlot) -> impl IntoView {
    let ctx = Ctx::used();
    let slot = taps;
    let canvas_ref = NodeRef::<leptos::html::Canvas>::new();
    let handles = Handles {
        state: StoredValue::new_local(ViewState::new(kind)),
        labels: RwSignal::new(Vec::new()),
        renders: RwSignal::new(0),
        status: RwSignal::new(ViewStatus::Starting),
        data_version: RwSignal::new(0),
    };
    let top_down = RwSignal::new(false);

    // The scene data follows the store: the model, the robot's base, the object asked about, the
    // truth when the caller may see it, and on the twin the suggested movement.
    Effect::new(move |_| {
        let scene = ctx.store.scene().get();
        let show_truth = ctx.store.report().with(|r| r.as_ref().is_some_and(|r| r.truth_visible));
        let base = ctx.store.robot().with(|r| r.as_ref().and_then(|r| r.base));
        let highlighted = ctx.focus();
        let suggested_delta = match kind {
            ViewKind::Twin => ctx.store.suggestion().get().and_then(|m| m.delta_at(base)),
            ViewKind::Robot => None,
        };
        let options = SceneOptions { base, highlighted, show_truth, suggested_delta };
        let data = scene.map(|scene| told_apart(&scene, scene_data(&scene, &options), base));
        if handles.state.try_update_value(|s| s.set_data(data)).unwrap_or(false) {
            handles.data_version.update(|v| *v += 1);
        }
        handles.redraw();
    });

    // Once the canvas is on the page: its size, the renderer, and a watch on its size.
    Effect::new(move |started: Option<bool>| {
        if started == Some(true) {
            return true;
        }
        let Some(canvas) = canvas_ref.get() else { return false };
        handles.state.update_value(|s| {
            s.canvas = Some(canvas.clone());
            s.measure();
            let [width, height] = s.device_size();
            canvas.set_width(width);
            canvas.set_height(height);
        });
        let measure = move || {
            handles.state.update_value(ViewState::measure);
            handles.redraw();
        };
        let closure = Closure::<dyn FnMut()>::new(measure);
        if let Ok(observer) = web_sys::ResizeObserver::new(closure.as_ref().unchecked_ref()) {
            observer.observe(&canvas);
            handles.state.update_value(|s| s.observer = Some((observer, closure)));
        }
        // The device pixel ratio changes without a resize of the canvas (browser zoom).
        let on_resize = window_event_listener(leptos::ev::resize, move |_| measure());
        on_cleanup(move || {
            on_resize.remove();
            handles.state.try_update_value(|s| {
                if let Some((observer, _)) = s.observer.take() {
                    observer.disconnect();
                }
            });
        });
        spawn_local(async move {
            match Renderer::new(canvas).await {
                Ok(renderer) => {
                    if handles.state.try_update_value(|s| s.renderer = Some(renderer)).is_some() {
                        handles.status.set(ViewStatus::Drawing);
                        handles.redraw();
                    }
                }
                Err(error) => {
                    let _ = handles.status.try_set(ViewStatus::Failed(error.to_string()));
                }
            }
        });
        true
    });

    let on_down = move |ev: web_sys::PointerEvent| {
        let Some(canvas) = canvas_ref.get_untracked() else { return };
        let at = on_canvas(&ev, Some(&canvas));
        let _ = canvas.set_pointer_capture(ev.pointer_id());
        handles.state.update_value(|s| {
            let gestures = &mut s.gestures;
            if gestures.pointers.is_empty() {
                gestures.travelled = 0.0;
                gestures.several = false;
            }
            gestures.pointers.retain(|(id, _)| *id != ev.pointer_id());
            gestures.pointers.push((ev.pointer_id(), at));
            gestures.several |= gestures.pointers.len() > 1;
        });
    };
    let on_move = move |ev: web_sys::PointerEvent| {
        let canvas = canvas_ref.get_untracked();
        let at = on_canvas(&ev, canvas.as_ref());
        let pan = ev.shift_key() || ev.buttons() & 2 != 0;
        let moved = handles.state.try_update_value(|s| {
            let viewport = s.viewport();
            let gestures = &mut s.gestures;
            let index = gestures.pointers.iter().position(|(id, _)| *id == ev.pointer_id())?;
            let before = gestures.pointers.clone();
            gestures.pointers[index].1 = at;
            let step = distance(before[index].1, at);
            gestures.travelled += step;
            if s.kind != ViewKind::Twin || step == 0.0 {
                return Some(false);
            }
            let orbit = s.orbit.as_mut()?;
            match (before.as_slice(), s.gestures.pointers.as_slice()) {
                ([(_, from)], _) if pan => orbit.pan(at[0] - from[0], at[1] - from[1], viewport),
                ([(_, from)], _) => orbit.orbit_by_drag(at[0] - from[0], at[1] - from[1], viewport),
                ([(_, a0), (_, b0), ..], [(_, a1), (_, b1), ..]) => {
                    let (d0, d1) = (distance(*a0, *b0), distance(*a1, *b1));
                    if d0 > 1.0 && d1 > 1.0 {
                        orbit.zoom(d1 / d0);
                    }
                    let (m0, m1) = (midpoint(*a0, *b0), midpoint(*a1, *b1));
                    orbit.pan(m1[0] - m0[0], m1[1] - m0[1], viewport);
                }
                _ => return Some(false),
            }
            Some(true)
        });
        if moved.flatten() == Some(true) {
            top_down.set(false);
            handles.redraw();
        }
    };
    let on_up = move |ev: web_sys::PointerEvent| {
        let canvas = canvas_ref.get_untracked();
        let at = on_canvas(&ev, canvas.as_ref());
        let tapped = handles.state.try_update_value(|s| {
            let gestures = &mut s.gestures;
            let known = gestures.pointers.iter().any(|(id, _)| *id == ev.pointer_id());
            gestures.pointers.retain(|(id, _)| *id != ev.pointer_id());
            let tap = known && gestures.pointers.is_empty() && !gestures.several && gestures.travelled < TAP_SLOP;
            if tap { s.pick(at) } else { None }
        });
        if let Some(id) = tapped.flatten() {
            slot.tapped(ctx, &id);
        }
    };
    let on_cancel = move |ev: web_sys::PointerEvent| {
        handles.state.update_value(|s| s.gestures.pointers.retain(|(id, _)| *id != ev.pointer_id()));
    };
    let on_wheel = move |ev: web_sys::WheelEvent| {
        if kind == ViewKind::Twin {
            ev.prevent_default();
            let factor = (-ev.delta_y() * 0.0015).clamp(-0.5, 0.5).exp();
            handles.move_orbit(|orbit, _| orbit.zoom(factor));
        }
    };
    let on_key = move |ev: web_sys::KeyboardEvent| {
        if kind != ViewKind::Twin {
            return;
        }
        let change: Option<OrbitChange> = match ev.key().as_str() {
            "ArrowLeft" => Some(Box::new(|o, _| o.orbit(KEY_DEGREES, 0.0))),
            "ArrowRight" => Some(Box::new(|o, _| o.orbit(-KEY_DEGREES, 0.0))),
            "ArrowUp" => Some(Box::new(|o, _| o.orbit(0.0, KEY_DEGREES))),
            "ArrowDown" => Some(Box::new(|o, _| o.orbit(0.0, -KEY_DEGREES))),
            "+" | "=" => Some(Box::new(|o, _| o.zoom(KEY_ZOOM))),
            "-" | "_" => Some(Box::new(|o, _| o.zoom(1.0 / KEY_ZOOM))),
            _ => None,
        };
        if let Some(change) = change {
            ev.prevent_default();
            top_down.set(false);
            handles.move_orbit(change);
        }
    };
    let reset = move |_| {
        top_down.set(false);
        handles.move_orbit(|orbit, _| orbit.reset());
    };
    let toggle_top_down = move |_| {
        let on = !top_down.get_untracked();
        top_down.set(on);
        handles.move_orbit(|orbit, _| if on { orbit.top_down() } else { orbit.reset() });
    };

    let failed = move || matches!(handles.status.get(), ViewStatus::Failed(_));
    let failure = move || match handles.status.get() {
        ViewStatus::Failed(why) => Some(view! {
            <p class="error view-error">
                {format!("The 3D view can't be drawn on this device: {why}. The objects are listed below.")}
            </p>
        }),
        _ => None,
    };
    let labels = move || label_spans(handles.labels.get());
    let description = match kind {
        ViewKind::Twin => {
            "The robot's model in 3D, seen from around. Drag to turn it, right-drag or shift-drag to move it, \
             pinch or use the wheel to zoom; with the view focused, arrow keys turn it and plus and minus zoom. \
             The objects are listed as buttons below."
        }
        ViewKind::Robot => "What the robot's camera sees from where it is. The objects are listed as buttons below.",
    };
    let controls = (kind == ViewKind::Twin).then(|| {
        view! {
            <div class="view-controls">
                <button type="button" class="secondary" on:click=reset>
                    "Reset view"
                </button>
                <button
                    type="button"
                    class="secondary"
                    aria-pressed=move || if top_down.get() { "true" } else { "false" }
                    on:click=toggle_top_down
                >
                    "Top-down view"
                </button>
            </div>
        }
    });
    let picture = (kind == ViewKind::Robot).then(|| view! { <CameraPicture handles /> });
    view! {
        <div class="scene-view" data-kind=kind.name()>
            {failure}
            <div class="canvas-box" class:hidden=failed>
                <canvas
                    node_ref=canvas_ref
                    class="view-canvas"
                    data-kind=kind.name()
                    data-renders=move || handles.renders.get().to_string()
                    role="img"
                    aria-label=description
                    tabindex=if kind == ViewKind::Twin { "0" } else { "-1" }
                    on:pointerdown=on_down
                    on:pointermove=on_move
                    on:pointerup=on_up
                    on:pointercancel=on_cancel
                    on:wheel=on_wheel
                    on:keydown=on_key
                    on:contextmenu=move |ev| {
                        if kind == ViewKind::Twin {
                            ev.prevent_default();
                        }
                    }
                ></canvas>
                <div class="view-labels" aria-hidden="true">
                    {labels}
                </div>
            </div>
            {controls}
            {picture}
        </div>
    }
}

/// A box outlined on the camera's picture, in the picture's pixels, with its box's id and label.
#[derive(Debug, Clone, PartialEq)]
struct Outline {
    rect: [f64; 4],
    style: BoxStyle,
    id: Option<String>,
    label: String,
}

/// The outlines' labels where the picture is shown `shown` CSS pixels wide and high: each
/// centred above its outline, at the page's label size however large the picture is, kept
/// inside the picture and left out where it would cover one already placed (the object asked
/// about first), as the 3D views place theirs.
fn outline_labels(outlines: &[Outline], picture: [f64; 2], shown: [f64; 2]) -> Vec<LabelPosition> {
    if picture[0] <= 0.0 || picture[1] <= 0.0 || shown[0] < 1.0 || shown[1] < 1.0 {
        return Vec::new();
    }
    let (sx, sy) = (shown[0] / picture[0], shown[1] / picture[1]);
    let labels = outlines
        .iter()
        .filter(|o| !o.label.is_empty())
        .map(|o| {
            let [x, y, w, _] = o.rect;
            LabelPosition {
                id: o.id.clone(),
                text: o.label.clone(),
                style: o.style,
                at: [((x + w / 2.0) * sx) as f32, (y * sy) as f32],
            }
        })
        .collect();
    readable_labels(labels, Viewport::new(shown[0], shown[1]))
}

/// The outlines of the twin's objects on a picture of that size, by the same projection as the
/// rendered view (the camera model is the calibration).
fn outlines(data: &SceneData, size: [f64; 2]) -> Vec<Outline> {
    let Some(camera) = RobotCamera::of(data) else { return Vec::new() };
    let viewport = Viewport::new(size[0], size[1]);
    data.boxes
        .iter()
        .filter(|b| b.style != BoxStyle::Obstacle)
        .filter(|b| project(&camera, viewport, b.centre).is_some())
        .filter_map(|b| {
            let corners: Option<Vec<[f64; 2]>> = (0..8)
                .map(|i| {
                    let corner = std::array::from_fn(|axis| {
                        let sign = if i & (1 << axis) == 0 { -0.5 } else { 0.5 };
                        b.centre[axis] + sign * b.size[axis]
                    });
                    project_unclipped(&camera, viewport, corner)
                })
                .collect();
            let corners = corners?;
            let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
            for [x, y] in corners {
                lo = [lo[0].min(x), lo[1].min(y)];
                hi = [hi[0].max(x), hi[1].max(y)];
            }
            let (x0, y0) = (lo[0].clamp(0.0, size[0]), lo[1].clamp(0.0, size[1]));
            let (x1, y1) = (hi[0].clamp(0.0, size[0]), hi[1].clamp(0.0, size[1]));
            let label = b.label.clone().unwrap_or_default();
            (x1 > x0 && y1 > y0).then_some(Outline {
                rect: [x0, y0, x1 - x0, y1 - y0],
                style: b.style,
                id: b.id.clone(),
                label,
            })
        })
        .collect()
}

/// The latest picture of the robot's camera (when it has sent any), with the twin's objects
/// outlined over it.
#[component]
fn CameraPicture(handles: Handles) -> impl IntoView {
    let ctx = Ctx::used();
    let url = RwSignal::new(None::<String>);
    let size = RwSignal::new([640.0_f64, 480.0]);
    let error = RwSignal::new(None::<String>);
    Effect::new(move |previous: Option<u64>| {
        let frames = ctx.store.robot().with(|r| r.as_ref().map_or(0, |r| r.camera_frames));
        if frames > 0 && previous != Some(frames) {
            let api = ctx.services().api;
            spawn_local(async move {
                match api.camera_image().await {
                    Ok(image) => match object_url(&image.bytes, &image.content_type) {
                        Some(new) => {
                            if let Some(old) = url.try_get_untracked().flatten() {
                                let _ = web_sys::Url::revoke_object_url(&old);
                            }
                            let _ = url.try_set(Some(new));
                            let _ = error.try_set(None);
                        }
                        None => {
                            let _ = error.try_set(Some("The camera's picture could not be shown.".into()));
                        }
                    },
                    Err(why) => {
                        let _ = error.try_set(Some(format!("The camera's picture could not be loaded. {why}")));
                    }
                }
            });
        }
        frames
    });
    on_cleanup(move || {
        if let Some(old) = url.try_get_untracked().flatten() {
            let _ = web_sys::Url::revoke_object_url(&old);
        }
    });
    // How large the picture is shown (CSS pixels), for its labels' places.
    let shown = RwSignal::new([0.0_f64, 0.0]);
    let picture_ref = NodeRef::<leptos::html::Img>::new();
    let measure = move || {
        if let Some(img) = picture_ref.get_untracked() {
            let _ = shown.try_set([f64::from(img.client_width()), f64::from(img.client_height())]);
        }
    };
    let on_resize = window_event_listener(leptos::ev::resize, move |_| measure());
    on_cleanup(move || on_resize.remove());
    let outlined = move || {
        handles.data_version.track();
        let size = size.get();
        handles.state.try_with_value(|s| s.data.as_ref().map(|d| outlines(d, size))).flatten().unwrap_or_default()
    };
    let boxes = move || {
        outlined()
            .into_iter()
            .map(|o| {
                let [x, y, w, h] = o.rect;
                view! {
                    <g class="outline" data-style=style_name(o.style)>
                        <rect x=x y=y width=w height=h vector-effect="non-scaling-stroke"></rect>
                    </g>
                }
            })
            .collect_view()
    };
    let labels = move || label_spans(outline_labels(&outlined(), size.get(), shown.get()));
    let on_load = move |ev: leptos::ev::Event| {
        if let Some(img) = ev.target().and_then(|t| t.dyn_into::<web_sys::HtmlImageElement>().ok()) {
            let (w, h) = (f64::from(img.natural_width()), f64::from(img.natural_height()));
            if w > 0.0 && h > 0.0 {
                size.set([w, h]);
            }
        }
        measure();
    };
    move || {
        let message = error.get().map(|m| view! { <p class="error">{m}</p> });
        let picture = url.get().map(|src| {
            let view_box = move || {
                let [w, h] = size.get();
                format!("0 0 {w} {h}")
            };
            view! {
                <figure class="camera-picture">
                    <div class="picture-box">
                        <img
                            node_ref=picture_ref
                            src=src
                            alt="The latest picture from the robot's camera"
                            on:load=on_load
                        />
                        <svg class="outlines" viewBox=view_box preserveAspectRatio="none" aria-hidden="true">
                            {boxes}
                        </svg>
                        <div class="view-labels" aria-hidden="true">
                            {labels}
                        </div>
                    </div>
                    <figcaption>"The camera's latest picture, with the objects of the twin outlined."</figcaption>
                </figure>
            }
        });
        view! {
            {message}
            {picture}
        }
    }
}

/// An object URL for a picture's bytes.
fn object_url(bytes: &[u8], content_type: &str) -> Option<String> {
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(content_type);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).ok()?;
    web_sys::Url::create_object_url_with_blob(&blob).ok()
}
