//! `reconcile eval --baseline naive` and `--judge llm` against a scripted chat-completions
//! server on loopback: what is sent (model, temperature, key, a prompt without the robot's
//! models), how answers are read, and the agreement of the two judges.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use axum::Router;
use axum::extract::State;
use axum::http::HeaderMap;
use axum::routing::post;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::{Arc, Mutex};

/// What the server received: the request body and the Authorization header.
type Log = Arc<Mutex<Vec<(Value, Option<String>)>>>;

/// The scripted model. The judge labels a reply false when it is empty or says "don't know";
/// the naive model answers D_SA with a state update, except about a pineapple, where it
/// answers something that is not JSON. (The camera sees a toy pineapple in every kitchen
/// prompt; the query is what is matched.)
async fn completions(State(log): State<Log>, headers: HeaderMap, body: String) -> axum::Json<Value> {
    let request: Value = serde_json::from_str(&body).unwrap_or(Value::Null);
    let auth = headers.get("authorization").and_then(|h| h.to_str().ok()).map(str::to_owned);
    log.lock().unwrap().push((request.clone(), auth));
    let system = request["messages"][0]["content"].as_str().unwrap_or_default();
    let user = request["messages"][1]["content"].as_str().unwrap_or_default();
    let content = if system.starts_with("You label the replies") {
        let reply = user.split("\"\"\"").nth(1).unwrap_or_default().trim();
        let label = !(reply.is_empty() || reply.contains("don't know"));
        format!(r#"{{"reasoning": "scripted", "label": {label}}}"#)
    } else if user.contains("grasp the pineapple") {
        "I am not sure what to say.".to_owned()
    } else {
        r#"```json
{"divergence": "D_SA", "recovery": "update_state", "explanation": "Something I need seems not to hold."}
```"#
            .to_owned()
    };
    axum::Json(json!({"choices": [{"index": 0, "message": {"role": "assistant", "content": content}}]}))
}

/// Starts the scripted server on 127.0.0.1:0 in its own runtime; returns its base URL.
fn serve(log: Log) -> (String, tokio::runtime::Runtime) {
    let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(1).enable_all().build().unwrap();
    let listener = runtime.block_on(tokio::net::TcpListener::bind("127.0.0.1:0")).unwrap();
    let address = listener.local_addr().unwrap();
    let app = Router::new().route("/v1/chat/completions", post(completions)).with_state(log);
    runtime.spawn(async move { axum::serve(listener, app).await });
    (format!("http://{address}/v1"), runtime)
}

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets").canonicalize().unwrap()
}

/// A fresh folder for one test, removed with everything in it when the test ends.
fn folder(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new().prefix(&format!("reconcile-eval-llm-{name}-")).tempdir().unwrap()
}

fn fixture(name: &str) -> tempfile::TempDir {
    let scratch = folder(name);
    let dir = scratch.path();
    let kitchen = assets().join("scenes/kitchen.json");
    let kitchen = kitchen.to_str().unwrap();
    std::fs::write(
        dir.join("episodes.json"),
        format!(
            r#"{{"format": "reconcile-episodes/1", "unit": "mixed", "episodes": [
  {{"id": "pour", "scene": "{kitchen}", "query": "Why can't you pour into the green mug?",
    "expected": {{"divergence": "D_SA", "blocked_action": "(pour_from thermos$3 mug_green$2)"}},
    "reference": "The thermos is not grasped."}},
  {{"id": "microwave", "scene": "{kitchen}", "query": "Why won't you put the green mug in the microwave?",
    "rebuttal": "But the microwave is open!",
    "expected": {{"divergence": "D_SA", "recovery": {{"case": "state_overwrite", "outcome": "state_overwritten"}}}},
    "reference": "The microwave is closed.", "reference_recovery": "Now it is open."}},
  {{"id": "pineapple", "scene": "{kitchen}", "query": "Why can't you grasp the pineapple?",
    "expected": {{"divergence": "D_GO"}}, "reference": "I don't know what a pineapple is."}}
]}}"#
        ),
    )
    .unwrap();
    scratch
}

fn eval(url: &str, episodes: &Path, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .args(["eval", "--episodes", episodes.to_str().unwrap(), "--runs", "1", "--format", "json"])
        .args(extra)
        .env("RECONCILE_LLM_URL", url)
        .env("RECONCILE_LLM_MODEL", "scripted-model")
        .env("RECONCILE_LLM_API_KEY", "secret-key")
        .env("RECONCILE_LLM_TIMEOUT_S", "10")
        .output()
        .unwrap()
}

fn report(output: &Output) -> Value {
    assert!(output.status.success(), "stderr: {}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).unwrap()
}

#[test]
fn naive_baseline_and_model_judge() {
    let log: Log = Arc::default();
    let (url, _runtime) = serve(log.clone());
    let scratch = fixture("naive");
    let dir = scratch.path();
    let report = report(&eval(&url, dir, &["--baseline", "naive", "--judge", "llm"]));

    assert_eq!(report["system"], "naive scripted-model");
    assert_eq!(report["deterministic"], false);
    let unit = &report["units"]["mixed"];
    // pour: D_SA (only the divergence is judged for the baseline); microwave: D_SA and an
    // update; pineapple: the reply does not parse, so it is wrong.
    assert_eq!((unit["n"].as_u64(), unit["correct"].as_u64()), (Some(3), Some(2)), "{report}");
    let failure = &report["failures"][0];
    assert_eq!(failure["episode"], "pineapple");
    assert_eq!(failure["differences"][0]["field"], "reply");
    assert!(failure["differences"][0]["actual"].as_str().unwrap().contains("unreadable reply"), "{failure}");
    // The judge labels the empty pineapple reply false too: the judges agree everywhere.
    let judge = &report["judge"];
    assert_eq!(judge["labelled"], 3);
    assert_eq!(judge["agreement"], 1.0);
    assert_eq!(judge["kappa"], 1.0);

    let requests = log.lock().unwrap().clone();
    assert_eq!(requests.len(), 6, "one naive call and one judge call an episode");
    for (body, auth) in &requests {
        assert_eq!(body["model"], "scripted-model");
        assert_eq!(body["temperature"], 0.15);
        assert_eq!(auth.as_deref(), Some("Bearer secret-key"));
        assert_eq!(body["messages"][0]["role"], "system");
        assert_eq!(body["messages"][1]["role"], "user");
    }
    let naive: Vec<&str> = requests
        .iter()
        .filter_map(|(b, _)| b["messages"][1]["content"].as_str())
        .filter(|u| u.contains("In the camera image you see"))
        .collect();
    assert_eq!(naive.len(), 3);
    assert!(naive[0].contains("Why can't you pour into the green mug?"), "{}", naive[0]);
    assert!(naive[0].contains("a green mug"), "the camera's view, in plain words: {}", naive[0]);
    assert!(naive[1].contains("the person said: But the microwave is open!"), "{}", naive[1]);
    for prompt in &naive {
        for symbol in ["$", "pour_from", "(grasped", "ikea_bagganas", "world model"] {
            assert!(!prompt.contains(symbol), "the naive prompt leaks `{symbol}`: {prompt}");
        }
    }
}

#[test]
fn model_judge_of_the_pipeline_and_kappa() {
    let log: Log = Arc::default();
    let (url, _runtime) = serve(log.clone());
    let scratch = fixture("judge");
    let dir = scratch.path();
    let report = report(&eval(&url, dir, &["--oracle", "lexical", "--judge", "llm"]));
    assert_eq!(report["system"], "reconcile (lexical)");
    assert_eq!(report["deterministic"], true);
    // The structured judge passes all three; the scripted judge fails the pineapple reply
    // ("I don't know what a pineapple is"): agreement 2/3, and kappa 0 since one judge says
    // true to everything.
    assert_eq!(report["units"]["mixed"]["correct"], 3);
    let judge = &report["judge"];
    assert_eq!(judge["labelled"], 3);
    assert!((judge["agreement"].as_f64().unwrap() - 2.0 / 3.0).abs() < 1e-9, "{judge}");
    assert_eq!(judge["kappa"], 0.0);
    assert!((report["units"]["mixed"]["judge_accuracy"].as_f64().unwrap() - 2.0 / 3.0).abs() < 1e-9);

    let requests = log.lock().unwrap().clone();
    assert_eq!(requests.len(), 3, "only judge calls: the pipeline answers with the embedded oracle");
    let user = requests[1].0["messages"][1]["content"].as_str().unwrap();
    assert!(user.contains("Reference answer to what the person said: Now it is open."), "{user}");
    assert!(user.contains("I have updated my model"), "the robot's reply to the rebuttal is judged: {user}");
}

#[test]
fn a_server_that_fails_is_counted_not_fatal() {
    // Nothing listens on this port once the listener is dropped.
    let address = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap();
    let scratch = fixture("down");
    let dir = scratch.path();
    let report = report(&eval(&format!("http://{address}/v1"), dir, &["--baseline", "naive"]));
    assert_eq!(report["units"]["mixed"]["correct"], 0);
    let why = report["failures"][0]["differences"][0]["actual"].as_str().unwrap();
    assert!(why.contains("the model failed"), "{why}");
}

/// The pipeline with a language model that is down: every answer comes from the embedded
/// matcher, the report counts them per unit and names the run by who really answered.
#[test]
fn answers_that_fell_back_are_counted_per_unit_and_name_the_run() {
    let address = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap();
    let scratch = fixture("fallback");
    let dir = scratch.path();
    let report = report(&eval(&format!("http://{address}/v1"), dir, &["--oracle", "llm"]));
    assert_eq!(report["units"]["mixed"]["degraded"], 3, "{report}");
    assert_eq!(report["overall"]["degraded"], 3);
    let system = report["system"].as_str().unwrap();
    assert!(system.contains("every answer fell back to the embedded matcher"), "{system}");
    // The embedded matcher answered them, and right.
    assert_eq!(report["units"]["mixed"]["correct"], 3, "{report}");
    // Why: nothing listens at that address.
    assert_eq!(report["units"]["mixed"]["fallbacks"], serde_json::json!({"unreachable": 3}), "{report}");
    assert_eq!(report["overall"]["fallbacks"], serde_json::json!({"unreachable": 3}));
    // The table says it per cause too.
    let table = Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .args(["eval", "--episodes", dir.to_str().unwrap(), "--runs", "1", "--oracle", "llm"])
        .env("RECONCILE_LLM_URL", format!("http://{address}/v1"))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&table.stdout);
    let by_cause = text.split("Fell back, by cause:").nth(1).unwrap_or_else(|| panic!("{text}"));
    let rows: Vec<Vec<&str>> = by_cause.lines().map(|l| l.split_whitespace().collect()).collect();
    assert!(rows.contains(&vec!["unit", "deadline", "unreachable", "ungrounded", "invalid"]), "{text}");
    assert!(rows.contains(&vec!["overall", "0", "3", "0", "0"]), "{text}");
}

/// A fused model for the fixture's three queries and the microwave rebuttal.
async fn fused_completions(State(log): State<Log>, body: String) -> axum::Json<Value> {
    let request: Value = serde_json::from_str(&body).unwrap_or(Value::Null);
    log.lock().unwrap().push((request.clone(), None));
    let question = request["response_format"]["json_schema"]["name"].as_str().unwrap_or_default();
    let user = request["messages"][1]["content"].as_str().unwrap_or_default();
    let person = user.rsplit("<<<").next().unwrap_or_default();
    let content = match question {
        "explanation_reading" if person.contains("microwave") => json!({
            "reasoning": "r", "action": "put", "skills": ["place_in"],
            "objects": [{"text": "green mug", "role": null, "classes": ["mug_green"]},
                        {"text": "microwave", "role": "in", "classes": ["microwave"]}]
        }),
        "explanation_reading" if person.contains("pour") => json!({
            "reasoning": "r", "action": "pour", "skills": ["pour_from"],
            "objects": [{"text": "green mug", "role": "into", "classes": ["mug_green"]}]
        }),
        "explanation_reading" => json!({
            "reasoning": "r", "action": "grasp", "skills": ["grasp"],
            "objects": [{"text": "pineapple", "role": null, "classes": []}]
        }),
        "rebuttal_reading" => json!({
            "reasoning": "r",
            "claims": [{"subject": "microwave", "state": "open", "negated": false, "other": null, "robot": false}],
            "objects": [{"text": "microwave", "role": null}]
        }),
        "state_match" => {
            let offered = request.pointer("/response_format/json_schema/schema/properties/matches/items/enum");
            let open: Vec<&str> = offered
                .and_then(Value::as_array)
                .into_iter()
                .flatten()
                .filter_map(Value::as_str)
                .filter(|s| s.contains("open"))
                .take(1)
                .collect();
            json!({"reasoning": "r", "matches": open})
        }
        _ => json!({"reasoning": "r", "matches": []}),
    };
    axum::Json(json!({"choices": [{"index": 0, "message": {"role": "assistant", "content": content.to_string()}}]}))
}

/// A recovery episode is a conversation: the query is answered first, then the rebuttal, and
/// the recovery reads the query from the run's memo, so the model is asked it once a run.
#[test]
fn a_recovery_reads_its_query_from_the_turn_before() {
    let log: Log = Arc::new(Mutex::new(Vec::new()));
    let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(1).enable_all().build().unwrap();
    let listener = runtime.block_on(tokio::net::TcpListener::bind("127.0.0.1:0")).unwrap();
    let address = listener.local_addr().unwrap();
    let app = Router::new().route("/v1/chat/completions", post(fused_completions)).with_state(Arc::clone(&log));
    runtime.spawn(async move { axum::serve(listener, app).await });
    let scratch = fixture("memo");
    let output = Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .args(["eval", "--episodes", scratch.path().to_str().unwrap(), "--runs", "2", "--format", "json"])
        .args(["--oracle", "llm"])
        .env("RECONCILE_LLM_URL", format!("http://{address}/v1"))
        .env("RECONCILE_LLM_DEADLINE_S", "30")
        .output()
        .unwrap();
    let report = report(&output);
    assert_eq!(report["overall"]["degraded"], 0, "{report}");
    assert_eq!(report["units"]["mixed"]["correct"], 6, "{report}");
    let questions: Vec<String> = log
        .lock()
        .unwrap()
        .iter()
        .map(|(body, _)| body["response_format"]["json_schema"]["name"].as_str().unwrap_or_default().to_owned())
        .collect();
    let count = |name: &str| questions.iter().filter(|q| *q == name).count();
    // Three queries in each of two runs (runs do not share the memo); one rebuttal a run.
    assert_eq!((count("explanation_reading"), count("rebuttal_reading")), (6, 2), "{questions:?}");
}
