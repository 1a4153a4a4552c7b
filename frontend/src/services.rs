//! The browser services the page uses, each behind a small interface so the logic above them is
//! tested with fakes: storage, speech synthesis and recognition, the event stream, timers. The
//! real ones are here too; `Services::browser` puts them together.

use crate::client::{Api, HttpClient};
use js_sys::{Function, Reflect};
use std::cell::RefCell;
use std::fmt;
use std::rc::Rc;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

/// A string store: `localStorage`, `sessionStorage`, or a fake.
pub trait KeyValueStore {
    fn get(&self, key: &str) -> Option<String>;
    fn set(&self, key: &str, value: &str);
    fn remove(&self, key: &str);
}

/// Reads text aloud (`speechSynthesis`).
pub trait Speaker {
    fn available(&self) -> bool;
    fn speak(&self, text: &str);
    /// Stops what is being read.
    fn cancel(&self);
}

/// What a speech recogniser reports.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Heard {
    /// Words so far (`is_final` once the person stopped speaking).
    Words { text: String, is_final: bool },
    /// It stopped listening, with the reason when that was an error.
    Ended { error: Option<String> },
}

/// Turns speech into text (the browser's `SpeechRecognition`, where it exists).
pub trait Listener {
    fn available(&self) -> bool;
    /// Starts listening; `report` is called with what is heard until `Heard::Ended`.
    fn listen(&self, report: Rc<dyn Fn(Heard)>);
    fn stop(&self);
}

/// What an event stream reports.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum StreamSignal {
    Open,
    /// A server-sent event: its name (`change`, `turn`, ...) and data.
    Event {
        name: String,
        data: String,
    },
    /// The connection failed or dropped.
    Error,
}

/// An open event stream.
pub trait StreamConnection {
    fn close(&self);
}

/// Opens server-sent event streams (`EventSource`).
pub trait EventStream {
    fn connect(&self, url: &str, report: Rc<dyn Fn(StreamSignal)>) -> Result<Box<dyn StreamConnection>, String>;
}

/// Runs something later (`setTimeout`).
pub trait Timer {
    fn after(&self, millis: u32, task: Box<dyn FnOnce()>);
}

/// The services the page runs on.
#[derive(Clone)]
pub struct Services {
    pub api: Rc<dyn Api>,
    /// Preferences that outlive the session (`localStorage`): speech on or off.
    pub local: Rc<dyn KeyValueStore>,
    /// This tab's session (`sessionStorage`): the access token, the last scene.
    pub session: Rc<dyn KeyValueStore>,
    pub speaker: Rc<dyn Speaker>,
    pub listener: Rc<dyn Listener>,
    pub events: Rc<dyn EventStream>,
    pub timer: Rc<dyn Timer>,
    /// The tablet layout (a touch screen): answers are read aloud unless switched off.
    pub touch_layout: bool,
}

impl fmt::Debug for Services {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Services").field("touch_layout", &self.touch_layout).finish_non_exhaustive()
    }
}

impl Services {
    /// The real browser services, talking to the server the page came from.
    pub fn browser() -> Self {
        let touch_layout = web_sys::window()
            .and_then(|w| w.match_media("(pointer: coarse)").ok().flatten())
            .is_some_and(|m| m.matches());
        Services {
            api: Rc::new(HttpClient::new("")),
            local: Rc::new(BrowserStorage::Local),
            session: Rc::new(BrowserStorage::Session),
            speaker: Rc::new(BrowserSpeaker),
            listener: Rc::new(BrowserListener::default()),
            events: Rc::new(BrowserEventStream),
            timer: Rc::new(BrowserTimer),
            touch_layout,
        }
    }
}

// ----- storage -----------------------------------------------------------------------------------

/// `localStorage` or `sessionStorage`; does nothing where the browser refuses storage.
#[derive(Debug, Clone, Copy)]
pub enum BrowserStorage {
    Local,
    Session,
}

impl BrowserStorage {
    fn storage(self) -> Option<web_sys::Storage> {
        let window = web_sys::window()?;
        match self {
            BrowserStorage::Local => window.local_storage().ok().flatten(),
            BrowserStorage::Session => window.session_storage().ok().flatten(),
        }
    }
}

impl KeyValueStore for BrowserStorage {
    fn get(&self, key: &str) -> Option<String> {
        self.storage()?.get_item(key).ok().flatten()
    }

    fn set(&self, key: &str, value: &str) {
        if let Some(storage) = self.storage() {
            // A full or disabled storage only loses a preference.
            let _ = storage.set_item(key, value);
        }
    }

    fn remove(&self, key: &str) {
        if let Some(storage) = self.storage() {
            let _ = storage.remove_item(key);
        }
    }
}

/// A storage in memory (tests, and browsers without storage).
#[derive(Debug, Clone, Default)]
pub struct MemoryStore {
    items: Rc<RefCell<Vec<(String, String)>>>,
}

impl KeyValueStore for MemoryStore {
    fn get(&self, key: &str) -> Option<String> {
        self.items.borrow().iter().find(|(k, _)| k == key).map(|(_, v)| v.clone())
    }

    fn set(&self, key: &str, value: &str) {
        let mut items = self.items.borrow_mut();
        match items.iter_mut().find(|(k, _)| k == key) {
            Some(item) => item.1 = value.to_owned(),
            None => items.push((key.to_owned(), value.to_owned())),
        }
    }

    fn remove(&self, key: &str) {
        self.items.borrow_mut().retain(|(k, _)| k != key);
    }
}

// ----- speech --------------------------------------------------------------------------------------

/// The browser's `speechSynthesis`.
#[derive(Debug, Clone, Copy)]
pub struct BrowserSpeaker;

impl BrowserSpeaker {
    fn synthesis() -> Option<web_sys::SpeechSynthesis> {
        let window = web_sys::window()?;
        // Reading the property first: `speech_synthesis()` throws where it does not exist.
        let present = Reflect::has(&window, &JsValue::from_str("speechSynthesis")).unwrap_or(false);
        if present { window.speech_synthesis().ok() } else { None }
    }
}

impl Speaker for BrowserSpeaker {
    fn available(&self) -> bool {
        Self::synthesis().is_some()
    }

    fn speak(&self, text: &str) {
        let Some(synthesis) = Self::synthesis() else { return };
        if let Ok(utterance) = web_sys::SpeechSynthesisUtterance::new_with_text(text) {
            utterance.set_lang("en");
            synthesis.cancel();
            synthesis.speak(&utterance);
        }
    }

    fn cancel(&self) {
        if let Some(synthesis) = Self::synthesis() {
            synthesis.cancel();
        }
    }
}

/// The browser's `SpeechRecognition` (`webkitSpeechRecognition` in Chromium), reached through
/// `Reflect` because web-sys has it only as an unstable API.
#[derive(Default)]
pub struct BrowserListener {
    active: RefCell<Option<ActiveRecognition>>,
}

impl fmt::Debug for BrowserListener {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("BrowserListener").field("listening", &self.active.borrow().is_some()).finish()
    }
}

/// A running recognition and the callbacks it holds (dropped when it ends).
struct ActiveRecognition {
    recognition: JsValue,
    _callbacks: Vec<Closure<dyn FnMut(JsValue)>>,
}

fn recognition_constructor() -> Option<Function> {
    let window = web_sys::window()?;
    ["SpeechRecognition", "webkitSpeechRecognition"]
        .iter()
        .filter_map(|name| Reflect::get(&window, &JsValue::from_str(name)).ok())
        .find_map(|value| value.dyn_into::<Function>().ok())
}

fn call_method(target: &JsValue, name: &str) {
    if let Ok(method) = Reflect::get(target, &JsValue::from_str(name))
        && let Ok(method) = method.dyn_into::<Function>()
    {
        let _ = method.call0(target);
    }
}

/// The words of a `SpeechRecognitionEvent` so far, and whether the last result is final.
fn heard_words(event: &JsValue) -> Option<(String, bool)> {
    let results = Reflect::get(event, &JsValue::from_str("results")).ok()?;
    let length = Reflect::get(&results, &JsValue::from_str("length")).ok()?.as_f64()? as u32;
    let mut text = String::new();
    let mut is_final = false;
    for i in 0..length {
        let result = Reflect::get_u32(&results, i).ok()?;
        is_final = Reflect::get(&result, &JsValue::from_str("isFinal")).ok()?.as_bool().unwrap_or(false);
        let best = Reflect::get_u32(&result, 0).ok()?;
        if let Some(words) = Reflect::get(&best, &JsValue::from_str("transcript")).ok()?.as_string() {
            text.push_str(&words);
        }
    }
    Some((text.trim().to_owned(), is_final))
}

impl Listener for BrowserListener {
    fn available(&self) -> bool {
        recognition_constructor().is_some()
    }

    fn listen(&self, report: Rc<dyn Fn(Heard)>) {
        self.stop();
        let Some(constructor) = recognition_constructor() else {
            report(Heard::Ended { error: Some("this browser has no speech recognition".into()) });
            return;
        };
        let Ok(recognition) = Reflect::construct(&constructor, &js_sys::Array::new()) else {
            report(Heard::Ended { error: Some("speech recognition could not start".into()) });
            return;
        };
        let language = web_sys::window().and_then(|w| w.navigator().language()).unwrap_or_else(|| "en-US".into());
        let _ = Reflect::set(&recognition, &JsValue::from_str("lang"), &JsValue::from_str(&language));
        let _ = Reflect::set(&recognition, &JsValue::from_str("interimResults"), &JsValue::TRUE);
        let _ = Reflect::set(&recognition, &JsValue::from_str("continuous"), &JsValue::FALSE);
        let mut callbacks: Vec<Closure<dyn FnMut(JsValue)>> = Vec::new();
        let on_result = {
            let report = Rc::clone(&report);
            Closure::<dyn FnMut(JsValue)>::new(move |event: JsValue| {
                if let Some((text, is_final)) = heard_words(&event) {
                    report(Heard::Words { text, is_final });
                }
            })
        };
        let error = Rc::new(RefCell::new(None::<String>));
        let on_error = {
            let error = Rc::clone(&error);
            Closure::<dyn FnMut(JsValue)>::new(move |event: JsValue| {
                let reason = Reflect::get(&event, &JsValue::from_str("error"))
                    .ok()
                    .and_then(|e| e.as_string())
                    .unwrap_or_else(|| "unknown".into());
                *error.borrow_mut() = Some(reason);
            })
        };
        let on_end = {
            let report = Rc::clone(&report);
            Closure::<dyn FnMut(JsValue)>::new(move |_event: JsValue| {
                report(Heard::Ended { error: error.borrow_mut().take() });
            })
        };
        for (name, callback) in [("onresult", on_result), ("onerror", on_error), ("onend", on_end)] {
            let _ = Reflect::set(&recognition, &JsValue::from_str(name), callback.as_ref().unchecked_ref());
            callbacks.push(callback);
        }
        call_method(&recognition, "start");
        *self.active.borrow_mut() = Some(ActiveRecognition { recognition, _callbacks: callbacks });
    }

    fn stop(&self) {
        if let Some(active) = self.active.borrow().as_ref() {
            call_method(&active.recognition, "stop");
        }
    }
}

// ----- the event stream ------------------------------------------------------------------------

/// The server-sent event names of `GET /api/events`.
pub const EVENT_NAMES: [&str; 5] = ["change", "turn", "robot_link", "robot", "lagged"];

/// The browser's `EventSource`, without its own reconnection: the page reconnects with backoff.
#[derive(Debug, Clone, Copy)]
pub struct BrowserEventStream;

struct BrowserConnection {
    source: web_sys::EventSource,
    _callbacks: Vec<Closure<dyn FnMut(web_sys::Event)>>,
}

impl StreamConnection for BrowserConnection {
    fn close(&self) {
        self.source.close();
    }
}

impl Drop for BrowserConnection {
    fn drop(&mut self) {
        self.source.close();
    }
}

impl EventStream for BrowserEventStream {
    fn connect(&self, url: &str, report: Rc<dyn Fn(StreamSignal)>) -> Result<Box<dyn StreamConnection>, String> {
        let source = web_sys::EventSource::new(url).map_err(|e| format!("{e:?}"))?;
        let mut callbacks = Vec::new();
        let listen = |name: &str, callback: Closure<dyn FnMut(web_sys::Event)>| {
            let _ = source.add_event_listener_with_callback(name, callback.as_ref().unchecked_ref());
            callback
        };
        {
            let report = Rc::clone(&report);
            callbacks.push(listen("open", Closure::new(move |_: web_sys::Event| report(StreamSignal::Open))));
        }
        {
            let report = Rc::clone(&report);
            callbacks.push(listen("error", Closure::new(move |_: web_sys::Event| report(StreamSignal::Error))));
        }
        for name in EVENT_NAMES {
            let report = Rc::clone(&report);
            callbacks.push(listen(
                name,
                Closure::new(move |event: web_sys::Event| {
                    let data =
                        event.dyn_ref::<web_sys::MessageEvent>().and_then(|m| m.data().as_string()).unwrap_or_default();
                    report(StreamSignal::Event { name: name.to_owned(), data });
                }),
            ));
        }
        Ok(Box::new(BrowserConnection { source, _callbacks: callbacks }))
    }
}

/// `setTimeout`.
#[derive(Debug, Clone, Copy)]
pub struct BrowserTimer;

impl Timer for BrowserTimer {
    fn after(&self, millis: u32, task: Box<dyn FnOnce()>) {
        gloo_timers::callback::Timeout::new(millis, task).forget();
    }
}
