//! `reconcile serve` as a process over real TCP: tokens from the environment, the event
//! stream, a restart on the same database, and the refusal to listen beyond loopback without
//! tokens.
//!
//! The recovery test uses the contract's kitchen example and passes once the core's recovery
//! (issue 3) lands.

mod server_support;

use serde_json::json;
use server_support::{Events, Server, get, post, refused_start, scene};
use std::path::Path;

const QUERY: &str = "Why won't you put the green mug in the microwave?";
const REBUTTAL: &str = "But the microwave is open!";
const TOKENS: [(&str, &str); 2] = [("RECONCILE_OPERATOR_TOKEN", "op-token"), ("RECONCILE_VIEWER_TOKEN", "view-token")];

#[tokio::test]
async fn serve_answers_over_tcp_and_streams_turns_to_every_browser() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let server = Server::start(&["--scene", scene.to_str().unwrap(), "--db", db.to_str().unwrap()], &TOKENS);

    let (status, health) = get(&server.url("/healthz"), None).await;
    assert_eq!((status, health["status"].as_str()), (200, Some("ok")));
    assert_eq!(get(&server.url("/api/world"), None).await.0, 401);
    // Its log goes to a pipe here, not a terminal: plain text, no colour codes.
    let logged = server.log.lock().unwrap().clone();
    // (Whether the first lines are INFO or WARN depends on whether a web app is built.)
    assert!(logged.iter().any(|l| l.contains(" INFO ") || l.contains(" WARN ")), "{logged:?}");
    assert!(logged.iter().all(|l| !l.contains('\u{1b}')), "no ANSI escapes in a piped log: {logged:?}");

    // Two browsers: one with the header, one with the query parameter EventSource needs.
    let mut first = Events::open(&server.url("/api/events"), Some("view-token")).await;
    let mut second = Events::open(&server.url("/api/events?access_token=view-token"), None).await;
    assert_eq!(first.next().await.0, "robot_link");
    assert_eq!(second.next().await.0, "robot_link");
    assert_eq!(get(&server.url("/api/events?access_token=wrong"), None).await.0, 401);

    let (status, answer) = post(&server.url("/api/explain"), Some("view-token"), json!({"query": QUERY})).await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(answer["divergence"], "D_SA");
    for events in [&mut first, &mut second] {
        let turn = events.until("turn").await;
        assert_eq!(turn["type"], "turn");
        assert_eq!(turn["turn"]["who"], "viewer");
        assert_eq!(turn["turn"]["explanation"]["divergence"], "D_SA");
    }
    assert_eq!(
        post(&server.url("/api/recover"), Some("view-token"), json!({"query": QUERY, "rebuttal": REBUTTAL})).await.0,
        403
    );
    let (status, body) = post(&server.url("/api/explain"), Some("view-token"), json!({"query": 7})).await;
    assert_eq!(status, 422);
    assert!(body["error"].as_str().unwrap().contains("invalid type"));
}

/// SIGTERM (what a service manager sends) and SIGINT stop the server cleanly even with an event
/// stream open: it exits 0 within a few seconds, and every acknowledged change is in the
/// database file itself, the write-ahead log emptied.
#[tokio::test]
async fn a_signal_stops_the_server_cleanly_with_every_change_in_the_database_file() {
    for signal in ["TERM", "INT"] {
        let dir = tempfile::tempdir().unwrap();
        let db = dir.path().join("r.db");
        let scene = scene("kitchen.json");
        let mut server = Server::start(&["--scene", scene.to_str().unwrap(), "--db", db.to_str().unwrap()], &[]);
        let _events = Events::open(&server.url("/api/events"), None).await;
        let (status, body) =
            post(&server.url("/api/recover"), None, json!({"query": QUERY, "rebuttal": REBUTTAL})).await;
        assert_eq!(status, 200, "{body}");
        let status = server.signal_and_wait(signal, std::time::Duration::from_secs(15));
        assert!(status.is_some_and(|s| s.success()), "SIG{signal}: {status:?}; log: {:?}", server.log.lock().unwrap());
        let wal = dir.path().join("r.db-wal");
        assert!(!wal.exists() || wal.metadata().unwrap().len() == 0, "SIG{signal}: the log still holds changes");
        // Read without the log: the change is in the file.
        let connection =
            rusqlite::Connection::open_with_flags(&db, rusqlite::OpenFlags::SQLITE_OPEN_READ_ONLY).unwrap();
        let changes: i64 = connection.query_row("SELECT COUNT(*) FROM changes", [], |row| row.get(0)).unwrap();
        assert_eq!(changes, 1, "SIG{signal}");
    }
}

#[tokio::test]
async fn a_recovery_streams_a_change_and_survives_a_restart() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let args = ["--scene", scene.to_str().unwrap(), "--db", db.to_str().unwrap()];
    {
        let server = Server::start(&args, &[]);
        let mut events = Events::open(&server.url("/api/events"), None).await;
        let (status, body) =
            post(&server.url("/api/recover"), None, json!({"query": QUERY, "rebuttal": REBUTTAL})).await;
        assert_eq!(status, 200, "{body}");
        assert_eq!(body["recovery"]["case"], "state_overwrite");
        let change = events.until("change").await;
        assert_eq!(change["change"]["kind"], "recovery");
        assert_eq!(change["change"]["rebuttal"], REBUTTAL);
        assert!(change["world"]["state"].as_array().unwrap().contains(&json!("(open microwave$5)")));
    }
    // The same database and scene: the change is back.
    let server = Server::start(&args, &[]);
    let (_, health) = get(&server.url("/healthz"), None).await;
    assert_eq!(health["model_version"], 1);
    let (_, world) = get(&server.url("/api/world"), None).await;
    assert!(world["state"].as_array().unwrap().contains(&json!("(open microwave$5)")), "{world}");
    let (_, answer) = post(&server.url("/api/explain"), None, json!({"query": QUERY})).await;
    assert_eq!(answer["divergence"], "FD");
    // Undo, restart again: the undo is replayed too.
    assert_eq!(post(&server.url("/api/undo"), None, json!({})).await.0, 200);
    drop(server);
    let server = Server::start(&args, &[]);
    let (_, world) = get(&server.url("/api/world"), None).await;
    assert!(world["state"].as_array().unwrap().contains(&json!("(closed microwave$5)")), "{world}");
    let (_, history) = get(&server.url("/api/history"), None).await;
    assert_eq!(history["changes"].as_array().unwrap().len(), 2);
}

/// A second server on the same database is refused (exit 2, naming the first one's address);
/// once the first is gone, killed even, the database can be served again.
#[tokio::test]
async fn one_database_is_served_by_one_server_at_a_time() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let args = ["--scene", scene.to_str().unwrap(), "--db", db.to_str().unwrap(), "--addr", "127.0.0.1:0"];
    let first = Server::start(&args[..4], &[]);
    let (code, stderr) = refused_start(&args);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("is in use by another `reconcile serve` on http://127.0.0.1:"), "{stderr}");
    assert!(stderr.contains(first.base.trim_start_matches("http://")), "the first one's address: {stderr}");
    drop(first);
    let again = Server::start(&args[..4], &[]);
    assert_eq!(get(&again.url("/healthz"), None).await.0, 200);
}

/// A --db file that exists but is empty, or is not a reconcile database, is refused (exit 2)
/// rather than silently starting a new history at version 0; --start-over begins one.
#[tokio::test]
async fn an_empty_or_foreign_database_file_is_refused_unless_starting_over() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene("kitchen.json");
    let serve =
        |db: &Path| ["--scene".to_owned(), scene.display().to_string(), "--db".into(), db.display().to_string()];
    let empty = dir.path().join("empty.db");
    std::fs::write(&empty, "").unwrap();
    let text = dir.path().join("notes.db");
    std::fs::write(&text, "not a database at all, but long enough to be read as one").unwrap();
    let foreign = dir.path().join("foreign.db");
    rusqlite::Connection::open(&foreign).unwrap().execute_batch("CREATE TABLE photos (id INTEGER);").unwrap();
    for (db, reason) in [
        (&empty, "exists but is empty (0 bytes)"),
        (&text, "is not an SQLite database"),
        (&foreign, "is an SQLite database of something else"),
    ] {
        let args = serve(db);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, stderr) = refused_start(&args);
        assert_eq!(code, Some(2), "{stderr}");
        assert!(stderr.contains(reason), "{db:?}: {stderr}");
    }
    assert!(std::fs::metadata(&foreign).unwrap().len() > 0, "the other database is left as it was");
    let args = serve(&empty);
    let mut args: Vec<&str> = args.iter().map(String::as_str).collect();
    args.push("--start-over");
    let server = Server::start(&args, &[]);
    let (_, health) = get(&server.url("/healthz"), None).await;
    assert_eq!(health["model_version"], 0);
}

/// Sockets opened and left silent are closed after the first-request timeout, and while they
/// last they hold at most `--max-connections` places: the server keeps answering.
#[tokio::test]
async fn idle_sockets_are_closed_and_cannot_crowd_out_requests() {
    use tokio::io::AsyncReadExt;
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let server = Server::start(
        &[
            "--scene",
            scene.to_str().unwrap(),
            "--db",
            db.to_str().unwrap(),
            "--max-connections",
            "4",
            "--first-request-timeout-s",
            "0.5",
        ],
        &[],
    );
    let address = server.base.trim_start_matches("http://").to_owned();
    let mut idle = Vec::new();
    for _ in 0..40 {
        idle.push(tokio::net::TcpStream::connect(&address).await.unwrap());
    }
    // Every place is taken by a silent socket; each is closed within the timeout, and the
    // request gets its turn.
    let (status, health) = get(&server.url("/healthz"), None).await;
    assert_eq!((status, health["status"].as_str()), (200, Some("ok")));
    let mut first = idle.remove(0);
    let mut byte = [0_u8; 1];
    let read = tokio::time::timeout(std::time::Duration::from_secs(10), first.read(&mut byte)).await;
    assert!(matches!(read, Ok(Ok(0)) | Ok(Err(_))), "a silent socket is closed: {read:?}");
    // A request that comes in time is served, and its connection kept for the next one.
    let client = reqwest::Client::new();
    for _ in 0..3 {
        assert_eq!(client.get(server.url("/healthz")).send().await.unwrap().status(), 200);
    }
}

/// A client that begins a request and then sends a byte now and then (slowloris) is closed after
/// the header timeout, and so is a kept-alive connection left idle.
#[tokio::test]
async fn slow_heads_and_idle_kept_alive_connections_are_closed() {
    use std::time::{Duration, Instant};
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let server = Server::start(
        &[
            "--scene",
            scene.to_str().unwrap(),
            "--db",
            db.to_str().unwrap(),
            "--first-request-timeout-s",
            "5",
            "--header-timeout-s",
            "1",
            "--idle-timeout-s",
            "1.5",
        ],
        &[],
    );
    let address = server.base.trim_start_matches("http://").to_owned();
    // Slowloris: a byte every 300 ms, each within the first-request timeout, never ending the head.
    let mut slow = tokio::net::TcpStream::connect(&address).await.unwrap();
    let started = Instant::now();
    let mut closed = false;
    for byte in b"GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: ".iter().cycle().take(200) {
        if slow.write_all(&[*byte]).await.is_err() {
            closed = true;
            break;
        }
        tokio::time::sleep(Duration::from_millis(300)).await;
        let mut buf = [0_u8; 256];
        if let Ok(Ok(n)) = tokio::time::timeout(Duration::from_millis(1), slow.read(&mut buf)).await {
            // Closed (0) or answered with an error: either way the head was not waited for.
            closed = n == 0 || buf.starts_with(b"HTTP/1.1 4");
            if closed {
                break;
            }
        }
    }
    assert!(closed, "a head trickled for {:?} was still being waited for", started.elapsed());
    // A kept-alive connection: one request answered, then silence; the server closes it.
    let mut kept = tokio::net::TcpStream::connect(&address).await.unwrap();
    kept.write_all(b"GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n").await.unwrap();
    let mut answer = vec![0_u8; 4096];
    let n = kept.read(&mut answer).await.unwrap();
    assert!(answer[..n].starts_with(b"HTTP/1.1 200"), "{}", String::from_utf8_lossy(&answer[..n]));
    let rest = tokio::time::timeout(Duration::from_secs(10), kept.read(&mut answer)).await;
    assert!(matches!(rest, Ok(Ok(0)) | Ok(Err(_))), "an idle kept-alive connection is closed: {rest:?}");
    // The server still answers.
    let (status, _) = get(&server.url("/healthz"), None).await;
    assert_eq!(status, 200);
}

#[tokio::test]
async fn a_body_trickled_after_its_head_is_answered_408() {
    use std::time::Duration;
    use tokio::io::{AsyncReadExt, AsyncWriteExt};
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let server = Server::start(
        &[
            "--scene",
            scene.to_str().unwrap(),
            "--db",
            db.to_str().unwrap(),
            "--body-timeout-s",
            "1",
            "--idle-timeout-s",
            "5",
        ],
        &[],
    );
    let address = server.base.trim_start_matches("http://").to_owned();
    let mut slow = tokio::net::TcpStream::connect(&address).await.unwrap();
    let head = "POST /api/explain HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 200\r\n\r\n";
    slow.write_all(head.as_bytes()).await.unwrap();
    // A byte every 200 ms: each well within the idle timeout, the whole far beyond the body's.
    let mut answer = Vec::new();
    for byte in br#"{"query": "why can't you grasp the mug?"   "#.iter().cycle().take(60) {
        if slow.write_all(&[*byte]).await.is_err() {
            break;
        }
        let mut buf = [0_u8; 1024];
        if let Ok(Ok(n)) = tokio::time::timeout(Duration::from_millis(200), slow.read(&mut buf)).await {
            answer.extend_from_slice(&buf[..n]);
            if n == 0 || answer.windows(4).any(|w| w == b"\r\n\r\n") {
                break;
            }
        }
    }
    let text = String::from_utf8_lossy(&answer);
    assert!(text.starts_with("HTTP/1.1 408"), "a trickled body is refused: {text:?}");
    // A body sent at once is still read.
    let (status, body) =
        post(&server.url("/api/explain"), None, json!({"query": "why can't you grasp the mug?"})).await;
    assert_eq!(status, 200, "{body}");
}

#[test]
fn serve_refuses_to_listen_beyond_loopback_without_tokens() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let (code, stderr) =
        refused_start(&["--scene", scene.to_str().unwrap(), "--db", db.to_str().unwrap(), "--addr", "0.0.0.0:0"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("refusing to listen on `0.0.0.0:0` without tokens"), "{stderr}");
    assert!(!db.exists(), "nothing is opened before the refusal");
}

#[test]
fn serve_refuses_a_broken_scene_and_a_missing_rosbridge_url() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let broken = dir.path().join("broken.json");
    std::fs::write(&broken, "{\"format\": \"reconcile-scene/1\"").unwrap();
    let (code, stderr) = refused_start(&["--scene", broken.to_str().unwrap(), "--db", db.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("broken.json"), "{stderr}");
    let scene = scene("kitchen.json");
    let (code, stderr) = refused_start(&["--scene", scene.to_str().unwrap(), "--robot", "rosbridge"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("--rosbridge-url"), "{stderr}");
}
