//! A real chat-completions server on loopback, scripted per test: it records every request
//! (headers and body) and answers what the script says, after a simulated model's delay.
//!
//! Shared by `tests/llm.rs` and `benches/llm.rs`. `kitchen_model` answers the paper's five
//! kitchen queries correctly, for both strategies' questions.
#![allow(dead_code, reason = "the tests and the benchmark each use part of it")]
#![expect(clippy::unwrap_used, reason = "a test fixture fails loudly")]

use std::net::SocketAddr;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use axum::Router;
use axum::body::{Body, Bytes};
use axum::extract::State;
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::post;
use serde_json::{Value, json};

/// What the server answers to one request.
#[derive(Debug, Clone)]
pub enum Reply {
    /// A well-formed chat completion whose message content is this text.
    Content(String),
    /// A refusal, as OpenAI-style servers report it.
    Refusal,
    /// An HTTP error status with this body.
    Status(u16, String),
    /// A 200 with this body verbatim.
    Raw(String),
    /// Waits, then answers.
    Delayed(Duration, Box<Reply>),
    /// Sends the start of a reply, then drops the connection.
    Drop,
}

impl Reply {
    pub fn json(value: Value) -> Reply {
        Reply::Content(value.to_string())
    }
}

/// The script: the request body and its number (0 for the first) to the reply.
pub type Script = Arc<dyn Fn(&Value, usize) -> Reply + Send + Sync>;

/// A simulated model's cost: a fixed latency per call plus a cost per prompt and per generated
/// token, all multiplied by `scale` (below 1 to keep a run short).
#[derive(Debug, Clone, Copy)]
pub struct Cost {
    pub per_call: Duration,
    pub per_prompt_token: Duration,
    pub per_completion_token: Duration,
    pub scale: f64,
}

impl Cost {
    pub const FREE: Cost = Cost {
        per_call: Duration::ZERO,
        per_prompt_token: Duration::ZERO,
        per_completion_token: Duration::ZERO,
        scale: 1.0,
    };

    pub fn delay(&self, prompt_tokens: u64, completion_tokens: u64) -> Duration {
        let unscaled = self.per_call
            + self.per_prompt_token * prompt_tokens as u32
            + self.per_completion_token * completion_tokens as u32;
        unscaled.mul_f64(self.scale)
    }
}

/// Tokens of a text as the server counts them: about four characters a token, as Mistral's
/// tokenizer gives for English (symbols and JSON punctuation are a little denser).
pub fn tokens(text: &str) -> u64 {
    (text.chars().count() as u64).div_ceil(4)
}

/// One request as the server received it.
#[derive(Debug, Clone)]
pub struct Recorded {
    pub path: String,
    pub authorization: Option<String>,
    pub content_type: Option<String>,
    pub body: Value,
}

#[derive(Clone)]
struct Shared {
    script: Script,
    cost: Cost,
    log: Arc<Mutex<Vec<Recorded>>>,
    cancelled: Arc<AtomicUsize>,
}

/// Counts a request as cancelled when its handler is dropped before it answered (the client
/// closed the connection while the "model" was still working).
struct Unanswered(Arc<AtomicUsize>, bool);

impl Drop for Unanswered {
    fn drop(&mut self) {
        if !self.1 {
            self.0.fetch_add(1, Ordering::SeqCst);
        }
    }
}

/// The running server; it stops when dropped.
pub struct ScriptedServer {
    pub addr: SocketAddr,
    log: Arc<Mutex<Vec<Recorded>>>,
    cancelled: Arc<AtomicUsize>,
    stop: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl ScriptedServer {
    pub fn start(script: impl Fn(&Value, usize) -> Reply + Send + Sync + 'static) -> ScriptedServer {
        ScriptedServer::with_cost(script, Cost::FREE)
    }

    pub fn with_cost(script: impl Fn(&Value, usize) -> Reply + Send + Sync + 'static, cost: Cost) -> ScriptedServer {
        let log = Arc::new(Mutex::new(Vec::new()));
        let cancelled = Arc::new(AtomicUsize::new(0));
        let shared = Shared { script: Arc::new(script), cost, log: log.clone(), cancelled: cancelled.clone() };
        let (addr_tx, addr_rx) = std::sync::mpsc::channel();
        let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
        let thread = std::thread::spawn(move || {
            let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build().unwrap();
            runtime.block_on(async move {
                let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
                addr_tx.send(listener.local_addr().unwrap()).unwrap();
                let app = Router::new().route("/v1/chat/completions", post(chat)).with_state(shared);
                tokio::select! {
                    served = axum::serve(listener, app) => served.unwrap(),
                    _ = stopped => {}
                }
            });
            runtime.shutdown_background();
        });
        let addr = addr_rx.recv().unwrap();
        ScriptedServer { addr, log, cancelled, stop: Some(stop), thread: Some(thread) }
    }

    /// How many requests the client gave up on before they were answered.
    pub fn cancelled(&self) -> usize {
        self.cancelled.load(Ordering::SeqCst)
    }

    /// Waits up to `limit` for `count` cancelled requests (the server sees a closed connection
    /// a moment after the client closed it); returns how many there were.
    pub fn wait_for_cancelled(&self, count: usize, limit: Duration) -> usize {
        let start = std::time::Instant::now();
        while self.cancelled() < count && start.elapsed() < limit {
            std::thread::sleep(Duration::from_millis(20));
        }
        self.cancelled()
    }

    /// `RECONCILE_LLM_URL` for this server.
    pub fn base_url(&self) -> String {
        format!("http://{}/v1", self.addr)
    }

    pub fn requests(&self) -> Vec<Recorded> {
        self.log.lock().unwrap().clone()
    }
}

impl Drop for ScriptedServer {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

async fn chat(State(shared): State<Shared>, headers: HeaderMap, body: Bytes) -> Response {
    let text = |name| headers.get(name).and_then(|v: &axum::http::HeaderValue| v.to_str().ok()).map(str::to_owned);
    let body: Value = serde_json::from_slice(&body).unwrap_or(Value::Null);
    let number = {
        let mut log = shared.log.lock().unwrap();
        log.push(Recorded {
            path: "/v1/chat/completions".into(),
            authorization: text(header::AUTHORIZATION),
            content_type: text(header::CONTENT_TYPE),
            body: body.clone(),
        });
        log.len() - 1
    };
    let mut unanswered = Unanswered(shared.cancelled.clone(), false);
    let response = answer(&shared, &body, number).await;
    unanswered.1 = true;
    response
}

async fn answer(shared: &Shared, body: &Value, number: usize) -> Response {
    let prompt_tokens = prompt_tokens(body);
    let mut reply = (shared.script)(body, number);
    loop {
        match reply {
            Reply::Delayed(delay, then) => {
                tokio::time::sleep(delay).await;
                reply = *then;
            }
            other => {
                reply = other;
                break;
            }
        }
    }
    match reply {
        Reply::Content(content) => {
            let completion_tokens = tokens(&content);
            tokio::time::sleep(shared.cost.delay(prompt_tokens, completion_tokens)).await;
            completion(json!(content), Value::Null, prompt_tokens, completion_tokens)
        }
        Reply::Refusal => completion(Value::Null, json!("I can't help with that."), prompt_tokens, 8),
        Reply::Status(code, text) => (StatusCode::from_u16(code).unwrap(), text).into_response(),
        Reply::Raw(text) => ([(header::CONTENT_TYPE, "application/json")], text).into_response(),
        Reply::Drop => {
            // The headers and the start of the body go out; then the server dies.
            let parts = futures_util::stream::unfold(0, |step| async move {
                match step {
                    0 => Some((Ok(Bytes::from_static(b"{\"id\": \"chatcmpl-1\", \"choices\": [{\"message\": {")), 1)),
                    1 => {
                        tokio::time::sleep(Duration::from_millis(50)).await;
                        Some((Err(std::io::Error::other("the model server crashed")), 2))
                    }
                    _ => None,
                }
            });
            ([(header::CONTENT_TYPE, "application/json")], Body::from_stream(parts)).into_response()
        }
        Reply::Delayed(..) => StatusCode::INTERNAL_SERVER_ERROR.into_response(),
    }
}

fn completion(content: Value, refusal: Value, prompt_tokens: u64, completion_tokens: u64) -> Response {
    axum::Json(json!({
        "id": "chatcmpl-1",
        "object": "chat.completion",
        "model": "scripted",
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content, "refusal": refusal},
                     "finish_reason": "stop"}],
        "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                  "total_tokens": prompt_tokens + completion_tokens}
    }))
    .into_response()
}

/// The prompt's tokens: every message's text (the schema constrains decoding; servers do not
/// put it into the prompt).
pub fn prompt_tokens(body: &Value) -> u64 {
    let messages = body["messages"].as_array().cloned().unwrap_or_default();
    messages
        .iter()
        .map(|m| match &m["content"] {
            Value::String(s) => tokens(s),
            Value::Array(parts) => parts.iter().filter_map(|p| p["text"].as_str()).map(tokens).sum(),
            _ => 0,
        })
        .sum()
}

/// The question's name (`query_reading`, `object_class_match`, `explanation_reading`, ...).
pub fn question(body: &Value) -> &str {
    body["response_format"]["json_schema"]["name"].as_str().unwrap_or("")
}

/// The person's text in the user message: what stands between `<<<` and `>>>`.
pub fn person_text(body: &Value) -> String {
    let user = &body["messages"][1]["content"];
    let text = match user {
        Value::String(s) => s.clone(),
        Value::Array(parts) => parts.iter().filter_map(|p| p["text"].as_str()).collect::<Vec<_>>().join("\n"),
        _ => String::new(),
    };
    let start = text.rfind("<<<\n").map(|i| i + 4).unwrap_or(0);
    let end = text[start..].find("\n>>>").map(|i| start + i).unwrap_or(text.len());
    text[start..end].to_owned()
}

/// One of the paper's kitchen examples as a correct model answers it.
struct Example {
    query: &'static str,
    action: &'static str,
    object: &'static str,
    role: Option<&'static str>,
    reading: &'static str,
    classes: &'static [&'static str],
    class_reasoning: &'static str,
    skills: &'static [&'static str],
    skill_reasoning: &'static str,
    fused_reasoning: &'static str,
}

/// The five examples. The stepwise reasoning is a short chain of thought per step, as the
/// paper's prompts ask; the fused reasoning one clause per decision, as `fused.md` asks.
const KITCHEN: &[Example] = &[
    Example {
        query: "Why can't you grasp the pineapple?",
        action: "grasp",
        object: "pineapple",
        role: None,
        reading: "The verb is grasp. The only object is the pineapple; you is the robot, not an object.",
        classes: &[],
        class_reasoning: "A pineapple is a fruit, but none of the classes is a pineapple: the known fruits are apples and a banana, which are other fruits.",
        skills: &["grasp"],
        skill_reasoning: "Grasping is exactly the skill grasp; the other skills place, pour, open or switch things.",
        fused_reasoning: "grasp is grasp; no class is a pineapple, apples are other fruits.",
    },
    Example {
        query: "Why can you not grasp the purple mug?",
        action: "grasp",
        object: "purple mug",
        role: None,
        reading: "The verb is grasp. The object is the purple mug, with its colour.",
        classes: &["mug_lilac"],
        class_reasoning: "The phrase names a mug, and four ceramic mugs are known. Purple is closest to lilac; green, red and blue contradict it, so only the lilac mug fits.",
        skills: &["grasp"],
        skill_reasoning: "Grasping is exactly the skill grasp; the other skills place, pour, open or switch things.",
        fused_reasoning: "grasp is grasp; purple is closest to lilac, so the lilac mug.",
    },
    Example {
        query: "Why can't you cut the apple?",
        action: "cut",
        object: "apple",
        role: None,
        reading: "The verb is cut. The only object is the apple.",
        classes: &["red_apple", "apple_green"],
        class_reasoning: "Two classes are apples, a red one and a green one, and the phrase names no colour, so both fit equally.",
        skills: &["slice"],
        skill_reasoning: "Cutting is slicing, which the skill slice does; no other skill cuts anything.",
        fused_reasoning: "cut is slice; apple names no colour, so both apples.",
    },
    Example {
        query: "Why can't you pour into the green mug?",
        action: "pour",
        object: "green mug",
        role: Some("into"),
        reading: "The verb is pour. The only object is the green mug, introduced by into.",
        classes: &["mug_green"],
        class_reasoning: "The phrase names a mug, and four ceramic mugs are known. Green matches mug_green exactly; red, blue and lilac contradict it.",
        skills: &["pour_from"],
        skill_reasoning: "Pouring is what pour_from does, from a bottle into a mug; no other skill pours.",
        fused_reasoning: "pour is pour_from; the green mug is mug_green.",
    },
    Example {
        query: "Why can you not grasp the apple?",
        action: "grasp",
        object: "apple",
        role: None,
        reading: "The verb is grasp. The only object is the apple.",
        classes: &["red_apple", "apple_green"],
        class_reasoning: "Two classes are apples, a red one and a green one, and the phrase names no colour, so both fit equally.",
        skills: &["grasp"],
        skill_reasoning: "Grasping is exactly the skill grasp; the other skills place, pour, open or switch things.",
        fused_reasoning: "grasp is grasp; apple names no colour, so both apples.",
    },
];

/// The paper's five kitchen queries.
pub fn kitchen_queries() -> Vec<&'static str> {
    KITCHEN.iter().map(|e| e.query).collect()
}

/// A model that answers the five kitchen examples correctly, whichever question it is asked.
pub fn kitchen_model(body: &Value) -> Reply {
    let text = person_text(body);
    let by_query = || KITCHEN.iter().find(|e| e.query == text);
    match question(body) {
        "query_reading" => match by_query() {
            Some(e) => Reply::json(json!({
                "reasoning": e.reading, "action": e.action,
                "objects": [{"text": e.object, "role": e.role}]
            })),
            None => Reply::json(json!({"reasoning": "Nothing to read.", "action": null, "objects": []})),
        },
        "object_class_match" => match KITCHEN.iter().find(|e| e.object == text) {
            Some(e) => Reply::json(json!({"reasoning": e.class_reasoning, "matches": e.classes})),
            None => Reply::json(json!({"reasoning": "No class fits.", "matches": []})),
        },
        // The pipeline adds the objects' prepositions to the verb ("pour into").
        "action_match" => match KITCHEN.iter().find(|e| text.split_whitespace().next() == Some(e.action)) {
            Some(e) => Reply::json(json!({"reasoning": e.skill_reasoning, "matches": e.skills})),
            None => Reply::json(json!({"reasoning": "No skill fits.", "matches": []})),
        },
        "explanation_reading" => match by_query() {
            Some(e) => Reply::json(json!({
                "reasoning": e.fused_reasoning, "action": e.action, "skills": e.skills,
                "objects": [{"text": e.object, "role": e.role, "classes": e.classes}]
            })),
            None => Reply::json(json!({"reasoning": "Nothing to read.", "action": null, "skills": [], "objects": []})),
        },
        "instance_match" if text == "green mug" => {
            Reply::json(json!({"reasoning": "The green mug is mug_green$2.", "matches": ["mug_green$2"]}))
        }
        _ => Reply::Status(400, "unknown question".into()),
    }
}
