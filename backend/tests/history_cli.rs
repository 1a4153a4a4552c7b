//! `reconcile history` and `reconcile replay` on the database of a real `reconcile serve`: the
//! list, the JSON Lines export with the whole states worked out, and the scene replayed up to a
//! change; both read the database while the server still runs.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod server_support;

use serde_json::{Value, json};
use server_support::{Server, post, scene};
use std::process::Command;

fn reconcile(args: &[&str]) -> (i32, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_reconcile")).args(args).output().unwrap();
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[tokio::test]
async fn a_session_is_listed_exported_and_replayed_afterwards() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("session.db");
    let kitchen = scene("kitchen.json");
    let (db_arg, scene_arg) = (db.to_str().unwrap(), kitchen.to_str().unwrap());
    let server = Server::start(&["--scene", scene_arg, "--db", db_arg], &[]);
    let rebuttal =
        json!({"query": "Why won't you put the green mug in the microwave?", "rebuttal": "But the microwave is open!"});
    assert_eq!(post(&server.url("/api/recover"), None, rebuttal.clone()).await.0, 200);
    assert_eq!(post(&server.url("/api/undo"), None, json!({})).await.0, 200);
    assert_eq!(post(&server.url("/api/recover"), None, rebuttal).await.0, 200);

    let (code, text, stderr) = reconcile(&["history", "--db", db_arg]);
    assert_eq!(code, 0, "{stderr}");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    assert!(
        lines[0].starts_with("#1") && lines[0].contains("recovery") && lines[0].contains("(undone by #2)"),
        "{text}"
    );
    assert!(lines[1].contains("undo") && lines[1].contains("(undoes #1)"), "{text}");
    assert!(lines[2].contains("+(open microwave$5)"), "{text}");

    let (code, jsonl, stderr) = reconcile(&["history", "--db", db_arg, "--scene", scene_arg, "--format", "jsonl"]);
    assert_eq!(code, 0, "{stderr}");
    let entries: Vec<Value> = jsonl.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(entries.iter().map(|e| e["id"].as_i64().unwrap()).collect::<Vec<_>>(), [1, 2, 3]);
    assert_eq!(entries[0]["undone_by"], 2);
    let holds = |e: &Value, field: &str, literal: &str| e[field].as_array().unwrap().iter().any(|l| l == literal);
    assert!(holds(&entries[0], "state_before", "(closed microwave$5)"));
    assert!(holds(&entries[0], "state_after", "(open microwave$5)"));
    let set = |e: &Value, field: &str| {
        e[field]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l.as_str().unwrap().to_owned())
            .collect::<std::collections::BTreeSet<_>>()
    };
    assert_eq!(set(&entries[1], "state_after"), set(&entries[0], "state_before"));

    let out = dir.path().join("after.json");
    let (code, _, stderr) =
        reconcile(&["replay", "--db", db_arg, "--scene", scene_arg, "--scene-out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.contains("replayed 3 changes (model version 3)"), "{stderr}");
    let replayed: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert!(replayed["world_model"]["state"].as_array().unwrap().contains(&json!("(open microwave$5)")));
    // The replayed scene loads again, and answers as the server's model does.
    let (code, answer, stderr) = reconcile(&[
        "explain",
        "--scene",
        out.to_str().unwrap(),
        "--query",
        "Why won't you put the green mug in the microwave?",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(serde_json::from_str::<Value>(&answer).unwrap()["divergence"], "FD");
    let (code, _, stderr) = reconcile(&[
        "replay",
        "--db",
        db_arg,
        "--scene",
        scene_arg,
        "--scene-out",
        out.to_str().unwrap(),
        "--until",
        "2",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let replayed: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert!(replayed["world_model"]["state"].as_array().unwrap().contains(&json!("(closed microwave$5)")));

    // Another scene does not fit, and says which change; a missing database is refused.
    let living = scene("living_room.json");
    let (code, _, stderr) = reconcile(&[
        "replay",
        "--db",
        db_arg,
        "--scene",
        living.to_str().unwrap(),
        "--scene-out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(stderr.contains("change #1 (recovery"), "{stderr}");
    let (code, _, stderr) = reconcile(&["history", "--db", dir.path().join("none.db").to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(stderr.contains("is not a file"), "{stderr}");
    drop(server);
}
