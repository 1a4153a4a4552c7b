//! The language-model path against a real llama.cpp `llama-server` with the tiny SmolLM2-135M
//! model: the CLI, `reconcile serve` and the oracle itself. Such a small model answers badly, so
//! these tests check the protocol, the validation, the deadline and the fallback, not accuracy:
//! every request is accepted, every answer is the model's and valid (its phrases in the person's
//! text, its symbols offered) or the embedded oracle's with a reason, the deadline holds, a server
//! killed mid-request and a wrong API key are answered by the embedded oracle.
//!
//! `#[ignore]`d in a plain `cargo test`: `cargo xtask test-llm` builds the server and runs them.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

#[path = "llm/real.rs"]
mod real;
#[path = "server_support/mod.rs"]
mod server_support;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use real::{LlamaServer, MODEL};
use reconcile_backend::llm::LlmSettings;
use reconcile_backend::oracles::{OracleFor, StrategyKind, llm_oracle};
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::llm::grounding::PersonText;
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::{Scene, load_scene};
use reconcile_core::wire::Explanation;
use serde_json::{Value, json};

/// The paper's five kitchen queries.
const KITCHEN: [&str; 5] = [
    "Why can't you grasp the pineapple?",
    "Why can you not grasp the purple mug?",
    "Why can't you cut the apple?",
    "Why can't you pour into the green mug?",
    "Why can you not grasp the apple?",
];

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets")
}

fn kitchen() -> Scene {
    let folder = assets().join("scenes");
    let text = std::fs::read_to_string(folder.join("kitchen.json")).unwrap();
    let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
    load_scene("kitchen.json", &text, &mut read).unwrap()
}

fn settings(server: &LlamaServer, deadline_s: f64) -> LlmSettings {
    LlmSettings {
        model: MODEL.into(),
        timeout: Duration::from_secs(60),
        deadline: Duration::from_secs_f64(deadline_s),
        ..LlmSettings::new(server.base_url())
    }
}

/// What every answer must be: the model's, valid (every phrase it read in the query, every
/// symbol one the scene offers), or the embedded oracle's with a reason that is not a refused
/// request. Returns the reason of a degraded answer.
fn check_answer(scene: &Scene, query: &str, e: &Explanation) -> Option<String> {
    match (e.oracle.as_str(), e.degraded) {
        ("llm", false) => {
            let text = PersonText::new(query);
            for phrase in [&e.query_action, &e.query_object].into_iter().flatten() {
                assert!(text.contains(phrase), "{query}: the model's phrase {phrase:?} is not in the query");
            }
            let classes: Vec<&str> = scene.classes.iter().map(|c| c.class.as_str()).collect();
            let schemas: Vec<&str> = scene.domain.actions.iter().map(|a| a.name.as_str()).collect();
            let instances: Vec<&str> = scene.file.world_model.instances.iter().map(|i| i.id.as_str()).collect();
            assert!(e.object_class.as_deref().is_none_or(|c| classes.contains(&c)), "{query}: {e:?}");
            assert!(e.action.as_deref().is_none_or(|a| schemas.contains(&a)), "{query}: {e:?}");
            assert!(e.object_instance.as_deref().is_none_or(|i| instances.contains(&i)), "{query}: {e:?}");
            assert!(
                e.candidates
                    .iter()
                    .all(|c| classes.contains(&c.as_str()) || c.starts_with('(') || instances.contains(&c.as_str()))
            );
            None
        }
        ("lexical", true) => {
            let reason = e.degraded_reason.clone().unwrap_or_default();
            assert!(!reason.is_empty(), "{query}: degraded without a reason: {e:?}");
            assert!(!reason.contains("answered HTTP 4"), "{query}: the server refused the request: {reason}");
            Some(reason)
        }
        other => panic!("{query}: an answer of mixed source {other:?}: {e:?}"),
    }
}

#[test]
#[ignore = "needs llama-server and its model: run by `cargo xtask test-llm`"]
fn every_request_is_accepted_and_every_answer_is_valid_or_degraded_with_a_reason() {
    let server = LlamaServer::start(&[]);
    let scene = kitchen();
    let mut degraded = Vec::new();
    for strategy in [StrategyKind::Fused, StrategyKind::Stepwise] {
        // A long deadline: this test looks at the model's answers, not at the deadline.
        let mut oracle = llm_oracle(
            &settings(&server, 120.0),
            OracleFor { scene: &scene, strategy, use_dictionary: true, memo: None },
        )
        .unwrap();
        for query in KITCHEN {
            let e = explain(&scene, query, &mut oracle, ExplainOptions::default()).unwrap();
            if let Some(reason) = check_answer(&scene, query, &e) {
                degraded.push(format!("{strategy:?} {query}: {reason}"));
            }
        }
        // A recovery is one oracle's work too.
        let query = "Why won't you put the green mug in the microwave?";
        let rebuttal = "But the microwave is open!";
        let recovered = recover(&scene, query, rebuttal, &mut oracle, &RecoverOptions::default()).unwrap();
        let explanation = &recovered.report.explanation;
        if let Some(reason) = check_answer(&scene, query, explanation) {
            degraded.push(format!("{strategy:?} recover: {reason}"));
            let embedded =
                recover(&scene, query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default()).unwrap();
            assert_eq!(recovered.report.recovery, embedded.report.recovery, "the embedded oracle's whole recovery");
        }
        assert!(oracle.stats().calls > 0);
    }
    eprintln!("{} of 12 answers degraded:\n{}", degraded.len(), degraded.join("\n"));
}

#[test]
#[ignore = "needs llama-server and its model: run by `cargo xtask test-llm`"]
fn the_deadline_holds_and_the_server_goes_on() {
    let server = LlamaServer::start(&[]);
    let scene = kitchen();
    let deadline = 1.0;
    let mut oracle = llm_oracle(
        &settings(&server, deadline),
        OracleFor { scene: &scene, strategy: StrategyKind::Stepwise, use_dictionary: true, memo: None },
    )
    .unwrap();
    let mut cut = 0;
    for query in KITCHEN {
        let start = Instant::now();
        let e = explain(&scene, query, &mut oracle, ExplainOptions::default()).unwrap();
        let took = start.elapsed().as_secs_f64();
        // The deadline is a promise to the person, checked here with room for the embedded
        // oracle's answer and a loaded machine; it is not a speed goal.
        assert!(took < deadline + 2.0, "{query}: the answer took {took:.2} s with a deadline of {deadline} s");
        if check_answer(&scene, query, &e).is_some_and(|r| r.contains("deadline")) {
            cut += 1;
        }
    }
    assert!(cut > 0, "stepwise on SmolLM2 with two cores takes more than 1 s an answer: some must be cut");
    // The calls given up on did not wedge the server: the next answer is accepted.
    let mut patient = llm_oracle(
        &settings(&server, 120.0),
        OracleFor { scene: &scene, strategy: StrategyKind::Fused, use_dictionary: true, memo: None },
    )
    .unwrap();
    let e = explain(&scene, KITCHEN[3], &mut patient, ExplainOptions::default()).unwrap();
    assert!(check_answer(&scene, KITCHEN[3], &e).is_none_or(|r| !r.contains("could not be reached")), "{e:?}");
}

#[test]
#[ignore = "needs llama-server and its model: run by `cargo xtask test-llm`"]
fn a_server_killed_mid_request_is_answered_by_the_embedded_oracle() {
    let mut server = LlamaServer::start(&[]);
    let scene = kitchen();
    let settings = settings(&server, 120.0);
    let answer = std::thread::spawn(move || {
        let scene = kitchen();
        let mut oracle = llm_oracle(
            &settings,
            OracleFor { scene: &scene, strategy: StrategyKind::Stepwise, use_dictionary: true, memo: None },
        )
        .unwrap();
        explain(&scene, KITCHEN[3], &mut oracle, ExplainOptions::default()).unwrap()
    });
    // Stepwise makes three calls of about a second each: the server dies during one of them.
    std::thread::sleep(Duration::from_millis(1500));
    server.kill();
    let e = answer.join().unwrap();
    let reason = check_answer(&scene, KITCHEN[3], &e).expect("a dead server cannot answer");
    assert!(reason.starts_with("the language model could not be reached"), "{reason}");
    assert_eq!(e.divergence.map(|d| d.code()), Some("D_SA"), "the embedded oracle's answer: {e:?}");
}

#[test]
#[ignore = "needs llama-server and its model: run by `cargo xtask test-llm`"]
fn a_wrong_api_key_is_refused_and_not_asked_again() {
    let server = LlamaServer::start(&["--api-key", "the-right-key"]);
    let scene = kitchen();
    let target = OracleFor { scene: &scene, strategy: StrategyKind::Fused, use_dictionary: true, memo: None };
    let wrong = LlmSettings { api_key: Some("a-wrong-key".into()), ..settings(&server, 120.0) };
    let mut oracle = llm_oracle(&wrong, target).unwrap();
    let e = explain(&scene, KITCHEN[3], &mut oracle, ExplainOptions::default()).unwrap();
    assert_eq!(
        e.degraded_reason.as_deref(),
        Some("the language model could not be reached: the server answered HTTP 401")
    );
    assert_eq!((e.oracle.as_str(), oracle.stats().calls), ("lexical", 1));
    let right = LlmSettings { api_key: Some("the-right-key".into()), ..settings(&server, 120.0) };
    let mut oracle = llm_oracle(&right, target).unwrap();
    let e = explain(&scene, KITCHEN[3], &mut oracle, ExplainOptions::default()).unwrap();
    check_answer(&scene, KITCHEN[3], &e);
}

#[test]
#[ignore = "needs llama-server and its model: run by `cargo xtask test-llm`"]
fn the_cli_and_the_server_answer_through_the_real_model() {
    let llama = LlamaServer::start(&[]);
    let scene = kitchen();
    let env = [
        ("RECONCILE_LLM_URL", llama.base_url()),
        ("RECONCILE_LLM_MODEL", MODEL.to_owned()),
        ("RECONCILE_LLM_DEADLINE_S", "5".to_owned()),
    ];
    for strategy in ["fused", "stepwise"] {
        let out = Command::new(env!("CARGO_BIN_EXE_reconcile"))
            .args(["explain", "--scene", "scenes/kitchen.json", "--query", KITCHEN[1], "--format", "json"])
            .args(["--strategy", strategy])
            .current_dir(assets())
            .envs(env.iter().map(|(k, v)| (*k, v.as_str())))
            .env_remove("RECONCILE_LLM_API_KEY")
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let e: Explanation = serde_json::from_slice(&out.stdout).unwrap();
        check_answer(&scene, KITCHEN[1], &e);
    }
    let scratch = tempfile::tempdir().unwrap();
    let db = scratch.path().join("reconcile.db");
    let scene_file = server_support::scene("kitchen.json");
    let env: Vec<(&str, &str)> = env.iter().map(|(k, v)| (*k, v.as_str())).collect();
    let served =
        server_support::Server::start(&["--scene", scene_file.to_str().unwrap(), "--db", db.to_str().unwrap()], &env);
    let client = reqwest::blocking::Client::builder().timeout(Duration::from_secs(60)).build().unwrap();
    for query in [KITCHEN[0], KITCHEN[3]] {
        let response = client.post(served.url("/api/explain")).json(&json!({"query": query})).send().unwrap();
        assert_eq!(response.status().as_u16(), 200);
        let body: Value = response.json().unwrap();
        let e: Explanation = serde_json::from_value(body).unwrap();
        check_answer(&scene, query, &e);
    }
}
