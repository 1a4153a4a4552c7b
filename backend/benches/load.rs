//! Load benchmark of `POST /api/explain` over loopback: starts `reconcile serve` on the kitchen
//! scene with the embedded oracle and a fresh database, then keeps N keep-alive connections
//! busy for a bounded time and prints requests per second and latency percentiles.
//!
//! `cargo bench -p reconcile-backend --bench load -- [--connections N] [--seconds S]`
//! (defaults 32 and 10). Every request is answered, its turn logged to SQLite, before the next
//! one is sent on that connection.
#![expect(clippy::unwrap_used, clippy::expect_used, reason = "a benchmark fails loudly")]

use http_body_util::{BodyExt, Full};
use hyper::Request;
use hyper::body::Bytes;
use hyper_util::rt::TokioIo;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const QUERIES: [&str; 5] = [
    "Why can't you grasp the pineapple?",
    "Why can you not grasp the purple mug?",
    "Why can't you cut the apple?",
    "Why can't you pour into the green mug?",
    "Why can you not grasp the apple?",
];

fn argument(name: &str, default: u64) -> u64 {
    let args: Vec<String> = std::env::args().collect();
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// One connection's loop: answers the latencies (microseconds) and the number of failures.
async fn connection(address: String, until: Instant, offset: usize) -> (Vec<u32>, u64) {
    let stream = tokio::net::TcpStream::connect(&address).await.unwrap();
    stream.set_nodelay(true).unwrap();
    let (mut sender, connection) = hyper::client::conn::http1::handshake(TokioIo::new(stream)).await.unwrap();
    tokio::spawn(connection);
    let bodies: Vec<Bytes> =
        QUERIES.iter().map(|q| Bytes::from(serde_json::json!({ "query": q }).to_string())).collect();
    let mut latencies = Vec::new();
    let mut failures = 0;
    let mut n = offset;
    while Instant::now() < until {
        let request = Request::post("/api/explain")
            .header("host", &address)
            .header("content-type", "application/json")
            .body(Full::new(bodies[n % bodies.len()].clone()))
            .unwrap();
        n += 1;
        let start = Instant::now();
        match sender.send_request(request).await {
            Ok(response) => {
                let ok = response.status() == 200;
                let body = response.into_body().collect().await;
                if ok && body.is_ok() {
                    latencies.push(start.elapsed().as_micros() as u32);
                } else {
                    failures += 1;
                }
            }
            Err(_) => failures += 1,
        }
    }
    (latencies, failures)
}

fn percentile(sorted: &[u32], p: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let index = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    f64::from(sorted[index]) / 1000.0
}

fn main() {
    let connections = argument("--connections", 32) as usize;
    let seconds = argument("--seconds", 10);
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenes/kitchen.json");
    let dir = tempfile::tempdir().unwrap();
    let mut server = Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .args(["serve", "--addr", "127.0.0.1:0", "--oracle", "lexical", "--scene"])
        .arg(&scene)
        .arg("--db")
        .arg(dir.path().join("load.db"))
        .env("RECONCILE_LOG", "warn")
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
    // Keep reading the server's log so that it never blocks on a full pipe.
    std::thread::spawn(move || for _ in lines {});

    let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(1).enable_all().build().unwrap();
    let (latencies, failures, elapsed) = runtime.block_on(async {
        // Warm up: every worker's oracle caches its analyses.
        let warm = Instant::now() + Duration::from_secs(1);
        let tasks: Vec<_> = (0..connections).map(|i| tokio::spawn(connection(address.clone(), warm, i))).collect();
        for task in tasks {
            task.await.unwrap();
        }
        let start = Instant::now();
        let until = start + Duration::from_secs(seconds);
        let tasks: Vec<_> = (0..connections).map(|i| tokio::spawn(connection(address.clone(), until, i))).collect();
        let mut latencies = Vec::new();
        let mut failures = 0;
        for task in tasks {
            let (l, f) = task.await.unwrap();
            latencies.extend(l);
            failures += f;
        }
        (latencies, failures, start.elapsed())
    });
    let _ = server.kill();
    let _ = server.wait();

    let mut sorted = latencies;
    sorted.sort_unstable();
    let rate = sorted.len() as f64 / elapsed.as_secs_f64();
    println!(
        "POST /api/explain, {connections} connections, {:.1} s: {} answers, {failures} failures, {rate:.0} requests/s; \
         latency p50 {:.2} ms, p90 {:.2} ms, p99 {:.2} ms, max {:.2} ms",
        elapsed.as_secs_f64(),
        sorted.len(),
        percentile(&sorted, 0.5),
        percentile(&sorted, 0.9),
        percentile(&sorted, 0.99),
        percentile(&sorted, 1.0),
    );
}
