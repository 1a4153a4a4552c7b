//! `reconcile eval` on small fixture folders and on the whole dataset: the contract's JSON,
//! the files of `--out`, and refusals with exit code 2.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets").canonicalize().unwrap()
}

fn reconcile(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .args(args)
        .env_remove("RECONCILE_LLM_URL")
        .current_dir(assets())
        .output()
        .unwrap()
}

fn json(output: &Output) -> serde_json::Value {
    assert!(output.status.success(), "stderr: {}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).unwrap()
}

/// A fresh folder for one test, removed with everything in it when the test ends.
fn folder(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new().prefix(&format!("reconcile-eval-{name}-")).tempdir().unwrap()
}

/// Two units over the kitchen: a right ground truth, a deliberately wrong one, and a recovery.
fn fixture(name: &str) -> tempfile::TempDir {
    let scratch = folder(name);
    let dir = scratch.path();
    let kitchen = assets().join("scenes/kitchen.json");
    let kitchen = kitchen.to_str().unwrap();
    std::fs::write(
        dir.join("explain.json"),
        format!(
            r#"{{"format": "reconcile-episodes/1", "unit": "unmet_precondition", "episodes": [
  {{"id": "pour", "scene": "{kitchen}", "query": "Why can't you pour into the green mug?",
    "expected": {{"divergence": "D_SA", "blocked_action": "(pour_from thermos$3 mug_green$2)",
                  "unmet_preconditions": ["(grasped thermos$3)"]}},
    "reference": "The thermos is not grasped."}},
  {{"id": "wrong-truth", "scene": "{kitchen}", "query": "Why can't you pour into the green mug?",
    "expected": {{"divergence": "D_GO"}}, "reference": "Deliberately wrong."}}
]}}"#
        ),
    )
    .unwrap();
    std::fs::write(
        dir.join("recovery.json"),
        format!(
            r#"{{"format": "reconcile-episodes/1", "unit": "recovery_suggestion", "episodes": [
  {{"id": "microwave", "scene": "{kitchen}", "query": "Why won't you put the green mug in the microwave?",
    "rebuttal": "But the microwave is open!",
    "expected": {{"divergence": "D_SA", "recovery": {{"case": "state_overwrite", "outcome": "state_overwritten",
      "state_changes": [{{"op": "add", "literal": "(open microwave$5)"}}, {{"op": "del", "literal": "(closed microwave$5)"}}]}}}},
    "reference": "The microwave is closed."}}
]}}"#
        ),
    )
    .unwrap();
    scratch
}

#[test]
fn eval_json_has_the_contract_shape() {
    let scratch = fixture("json");
    let dir = scratch.path();
    let report = json(&reconcile(&["eval", "--episodes", dir.to_str().unwrap(), "--runs", "2", "--format", "json"]));
    assert_eq!(report["episodes"], 3);
    assert_eq!(report["runs"], 2);
    assert_eq!(report["deterministic"], true);
    assert_eq!(report["dictionary"], true);
    let unit = &report["units"]["unmet_precondition"];
    assert_eq!((unit["n"].as_u64(), unit["correct"].as_u64(), unit["episodes"].as_u64()), (Some(4), Some(2), Some(2)));
    assert_eq!(unit["accuracy"], 0.5);
    let recovery = &report["units"]["recovery_suggestion"];
    assert_eq!((recovery["n"].as_u64(), recovery["correct"].as_u64()), (Some(2), Some(2)));
    assert_eq!(recovery["accuracy"], 1.0);
    let failures = report["failures"].as_array().unwrap();
    let runs: Vec<(&str, u64)> =
        failures.iter().map(|f| (f["episode"].as_str().unwrap(), f["run"].as_u64().unwrap())).collect();
    assert_eq!(runs, [("wrong-truth", 1), ("wrong-truth", 2)]);
    assert_eq!(failures[0]["differences"][0]["field"], "divergence");
    assert_eq!(failures[0]["differences"][0]["expected"], "D_GO");
    assert_eq!(failures[0]["differences"][0]["actual"], "D_SA");
}

#[test]
fn eval_out_writes_json_csv_and_the_chart() {
    let scratch = fixture("out");
    let dir = scratch.path();
    let out = dir.join("results");
    let output =
        reconcile(&["eval", "--episodes", dir.to_str().unwrap(), "--runs", "1", "--out", out.to_str().unwrap()]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let table = String::from_utf8_lossy(&output.stdout);
    assert!(table.contains("unmet_precondition"), "{table}");
    assert!(table.contains("deterministic"), "{table}");
    assert!(table.contains("wrong-truth (run 1): divergence: expected D_GO, got D_SA"), "{table}");
    let results: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("results.json")).unwrap()).unwrap();
    assert_eq!(results["episodes"], 3);
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    assert_eq!(
        csv,
        "unit,episodes,n,correct,accuracy\nrecovery_suggestion,1,1,1,1.0000\nunmet_precondition,2,2,1,0.5000\noverall,3,3,2,0.6667\n"
    );
    let runs = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert!(runs.starts_with("episode,unit,run,structured,model_judge,person,differences,reply\n"), "{runs}");
    assert!(
        runs.contains(r#""wrong-truth","unmet_precondition",1,false,,,"divergence: expected D_GO, got D_SA""#),
        "{runs}"
    );
    assert_eq!(runs.matches("\n\"").count(), 3, "one row an answer: {runs}");
    let svg = std::fs::read_to_string(out.join("accuracy.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("unmet precondition"), "{}", &svg[..200.min(svg.len())]);
    let png = std::fs::read(out.join("accuracy.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn eval_no_dictionary_is_reported() {
    let scratch = fixture("nodict");
    let dir = scratch.path();
    let report = json(&reconcile(&[
        "eval",
        "--episodes",
        dir.to_str().unwrap(),
        "--runs",
        "1",
        "--no-dictionary",
        "--format",
        "json",
    ]));
    assert_eq!(report["dictionary"], false);
}

#[test]
fn eval_refuses_what_it_cannot_run() {
    let refused = |output: Output, reason: &str| {
        assert_eq!(output.status.code(), Some(2), "stdout: {}", String::from_utf8_lossy(&output.stdout));
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(reason), "stderr {stderr:?} should contain {reason:?}");
    };
    let scratch = fixture("refusals");
    let dir = scratch.path();
    let episodes = dir.to_str().unwrap();
    refused(reconcile(&["eval", "--episodes", episodes, "--baseline", "naive"]), "RECONCILE_LLM_URL");
    refused(reconcile(&["eval", "--episodes", episodes, "--judge", "llm"]), "RECONCILE_LLM_URL");
    refused(reconcile(&["eval", "--episodes", "/nonexistent/episodes"]), "cannot read the episode folder");
    refused(reconcile(&["eval", "--episodes", episodes, "--runs", "0"]), "runs");
    std::fs::copy(dir.join("explain.json"), dir.join("again.json")).unwrap();
    refused(reconcile(&["eval", "--episodes", episodes]), "is used twice");
    let scratch = folder("broken");
    let broken = scratch.path();
    std::fs::write(
        broken.join("e.json"),
        r#"{"format": "reconcile-episodes/1", "unit": "u", "episodes": [
            {"id": "x", "scene": "missing.json", "query": "q", "expected": {"divergence": "FD"}, "reference": "r"}]}"#,
    )
    .unwrap();
    refused(reconcile(&["eval", "--episodes", broken.to_str().unwrap()]), "episode `x`: its scene");
}

#[test]
fn the_dataset_loads_and_covers_every_unit() {
    let report = json(&reconcile(&["eval", "--episodes", "episodes", "--runs", "1", "--format", "json"]));
    assert!(report["episodes"].as_u64().unwrap() >= 60, "{}", report["episodes"]);
    let units = report["units"].as_object().unwrap();
    for unit in [
        "object_localization",
        "unmet_precondition",
        "recovery_suggestion",
        "unknown_object",
        "untrained_action",
        "false_divergence",
        "clarification",
    ] {
        assert!(units[unit]["n"].as_u64().unwrap() >= 6, "{unit}: {}", units[unit]);
    }
}
