//! A long history: the latency of `POST /api/recover` and the server's memory at 1,000 and at
//! 100,000 stored changes, in one run. The database is seeded directly (recoveries of "the
//! microwave is open", each undone), `reconcile serve` is started on it (it replays every change),
//! and then recoveries, each followed by an undo, are timed over loopback. The goal: p50 at
//! 100,000 at most 1.5 times p50 at 1,000, and the resident memory under 100 MB.
//!
//! `cargo bench -p reconcile-backend --bench history -- [--rounds N] [--sizes 1000,100000]`
//! (defaults 200 and 1000,100000). Prints one table row per size.
#![expect(clippy::unwrap_used, clippy::expect_used, reason = "a benchmark fails loudly")]

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::Instant;

const QUERY: &str = "Why won't you put the green mug in the microwave?";
const REBUTTAL: &str = "But the microwave is open!";

fn argument(name: &str) -> Option<String> {
    let args: Vec<String> = std::env::args().collect();
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned()
}

/// Starts `reconcile serve` on `db`; answers the process and its address.
fn serve(scene: &Path, db: &Path) -> (Child, String) {
    let mut server = Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .args(["serve", "--addr", "127.0.0.1:0", "--oracle", "lexical", "--workers", "2", "--scene"])
        .arg(scene)
        .arg("--db")
        .arg(db)
        .env("RECONCILE_LOG", "warn")
        .env_remove("RECONCILE_LLM_URL")
        .env_remove("RECONCILE_OPERATOR_TOKEN")
        .env_remove("RECONCILE_VIEWER_TOKEN")
        .stderr(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(server.stderr.take().unwrap()).lines();
    let address = loop {
        let line = lines.next().expect("the server stopped before listening").unwrap();
        if let Some(rest) = line.split(" on http://").nth(1) {
            break rest.split_whitespace().next().unwrap().to_owned();
        }
    };
    std::thread::spawn(move || for _ in lines {});
    (server, address)
}

fn stop(mut server: Child) {
    // SIGTERM: a clean stop that checkpoints the database for the next seeding.
    let _ = Command::new("kill").arg("-TERM").arg(server.id().to_string()).status();
    let _ = server.wait();
}

/// The resident and peak memory of a process, in MB (Linux).
fn memory(pid: u32) -> (f64, f64) {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find(|l| l.starts_with(name))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|kb| kb.parse::<f64>().ok())
            .map_or(f64::NAN, |kb| kb / 1024.0)
    };
    (field("VmRSS:"), field("VmHWM:"))
}

/// Adds recoveries and their undos until the database holds `total` changes.
fn seed(db: &Path, total: i64) {
    let mut connection = rusqlite::Connection::open(db).unwrap();
    let have: i64 = connection.query_row("SELECT COUNT(*) FROM changes", [], |r| r.get(0)).unwrap();
    let recovery = serde_json::json!({"state_changes": [
        {"op": "del", "literal": "(closed microwave$5)", "reason": "implied"},
        {"op": "add", "literal": "(open microwave$5)", "reason": "asserted"}],
        "added_instances": [], "removed_instances": []})
    .to_string();
    let undo = serde_json::json!({"state_changes": [
        {"op": "del", "literal": "(open microwave$5)", "reason": "undone"},
        {"op": "add", "literal": "(closed microwave$5)", "reason": "undone"}],
        "added_instances": [], "removed_instances": []})
    .to_string();
    let tx = connection.transaction().unwrap();
    {
        let mut insert = tx
            .prepare(
                "INSERT INTO changes (id, kind, who, at, scene, query, rebuttal, recovery_case, delta, state_before,
                     state_after, undoes)
                 VALUES (?1, ?2, 'operator', '2026-12-17T00:00:00.000Z', 'kitchen', ?3, ?4, ?5, ?6, '[]', '[]', ?7)",
            )
            .unwrap();
        for id in have + 1..=total {
            let is_recovery = id % 2 == 1;
            let (kind, delta, undoes, case) = if is_recovery {
                ("recovery", &recovery, None, Some("state_overwrite"))
            } else {
                ("undo", &undo, Some(id - 1), Some("state_overwrite"))
            };
            insert.execute(rusqlite::params![id, kind, QUERY, REBUTTAL, case, delta, undoes]).unwrap();
        }
    }
    tx.commit().unwrap();
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

fn main() {
    let rounds: usize = argument("--rounds").and_then(|r| r.parse().ok()).unwrap_or(200);
    let sizes: Vec<i64> = argument("--sizes")
        .map(|s| s.split(',').filter_map(|n| n.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![1_000, 100_000]);
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenes/kitchen.json");
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("history.db");
    // The first start creates the schema.
    let (server, _) = serve(&scene, &db);
    stop(server);
    let client = reqwest::blocking::Client::new();
    println!(
        "| stored changes | start (replay) | recover p50 | recover p99 | undo p50 | history page | RSS | peak RSS |"
    );
    println!("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    let mut first_p50 = None;
    for size in sizes {
        // Seeded to an even count, so the model is the scene's and every recovery below applies.
        let size = size + size % 2;
        seed(&db, size);
        let started = Instant::now();
        let (server, address) = serve(&scene, &db);
        let start_ms = started.elapsed().as_secs_f64() * 1e3;
        let url = |path: &str| format!("http://{address}{path}");
        let body = serde_json::json!({"query": QUERY, "rebuttal": REBUTTAL});
        let (mut recovers, mut undos) = (Vec::new(), Vec::new());
        for round in 0..rounds + 10 {
            let at = Instant::now();
            let answer = client.post(url("/api/recover")).json(&body).send().unwrap();
            assert_eq!(answer.status(), 200);
            let answer: serde_json::Value = answer.json().unwrap();
            assert_eq!(answer["recovery"]["accepted"], true, "{answer}");
            let recover_ms = at.elapsed().as_secs_f64() * 1e3;
            let at = Instant::now();
            assert_eq!(client.post(url("/api/undo")).send().unwrap().status(), 200);
            let undo_ms = at.elapsed().as_secs_f64() * 1e3;
            // The first rounds warm the oracle and the caches.
            if round >= 10 {
                recovers.push(recover_ms);
                undos.push(undo_ms);
            }
        }
        let at = Instant::now();
        let page = client.get(url("/api/history")).send().unwrap().bytes().unwrap();
        let page_ms = at.elapsed().as_secs_f64() * 1e3;
        let (rss, peak) = memory(server.id());
        stop(server);
        recovers.sort_by(f64::total_cmp);
        undos.sort_by(f64::total_cmp);
        let p50 = percentile(&recovers, 0.5);
        println!(
            "| {size} | {start_ms:.0} ms | {p50:.2} ms | {:.2} ms | {:.2} ms | {page_ms:.1} ms, {} kB | {rss:.1} MB | {peak:.1} MB |",
            percentile(&recovers, 0.99),
            percentile(&undos, 0.5),
            page.len() / 1024,
        );
        match first_p50 {
            None => first_p50 = Some(p50),
            Some(first) => println!("\nrecover p50 ratio to the first size: {:.2} (goal at most 1.5)", p50 / first),
        }
    }
}
