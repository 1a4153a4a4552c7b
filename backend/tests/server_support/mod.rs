//! Helpers for the tests that run `reconcile serve` as a process and talk to it over TCP.
#![allow(clippy::unwrap_used, clippy::expect_used, dead_code, reason = "test helpers")]

use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex, mpsc};
use std::time::Duration;

/// How long any one wait in these tests may take before the test fails.
pub const PATIENCE: Duration = Duration::from_secs(30);

pub fn scene(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenes").join(name)
}

/// A running `reconcile serve`, killed when dropped.
#[derive(Debug)]
pub struct Server {
    child: Child,
    pub base: String,
    pub log: Arc<Mutex<Vec<String>>>,
}

impl Server {
    /// Starts the server on 127.0.0.1 (a free port) with `args` after `serve`, and waits until it
    /// listens.
    pub fn start(args: &[&str], env: &[(&str, &str)]) -> Server {
        let mut command = Command::new(env!("CARGO_BIN_EXE_reconcile"));
        command
            .arg("serve")
            .args(["--addr", "127.0.0.1:0", "--workers", "2"])
            .args(args)
            .env_remove("RECONCILE_LLM_URL")
            .env_remove("RECONCILE_OPERATOR_TOKEN")
            .env_remove("RECONCILE_VIEWER_TOKEN")
            .env("RECONCILE_LOG", "info")
            .stdout(Stdio::null())
            .stderr(Stdio::piped());
        for (key, value) in env {
            command.env(key, value);
        }
        let mut child = command.spawn().unwrap();
        let stderr = child.stderr.take().unwrap();
        let log = Arc::new(Mutex::new(Vec::new()));
        let (found, address) = mpsc::channel();
        let lines = Arc::clone(&log);
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines() {
                let Ok(line) = line else { break };
                // Kept before the address is announced, so a test that reads the log once the
                // server is up finds the line that said so.
                let address = line
                    .split(" on http://")
                    .nth(1)
                    .map(|rest| rest.split_whitespace().next().unwrap_or_default().to_owned());
                lines.lock().unwrap().push(line);
                if let Some(address) = address {
                    let _ = found.send(address);
                }
            }
        });
        match address.recv_timeout(PATIENCE) {
            Ok(address) => Server { child, base: format!("http://{address}"), log },
            Err(_) => {
                let _ = child.kill();
                let status = child.wait().unwrap();
                panic!("the server did not start ({status}): {:?}", log.lock().unwrap());
            }
        }
    }

    pub fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    /// Sends the server a signal (`TERM`, `INT`) and waits, at most `patience`, for it to exit;
    /// answers its exit status, `None` when it did not exit in time.
    pub fn signal_and_wait(&mut self, signal: &str, patience: std::time::Duration) -> Option<std::process::ExitStatus> {
        let sent = Command::new("kill").arg(format!("-{signal}")).arg(self.child.id().to_string()).status().unwrap();
        assert!(sent.success(), "kill -{signal}");
        let started = std::time::Instant::now();
        while started.elapsed() < patience {
            if let Some(status) = self.child.try_wait().unwrap() {
                return Some(status);
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        None
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Runs `reconcile serve` expecting it to refuse to start; answers its exit code and stderr.
pub fn refused_start(args: &[&str]) -> (Option<i32>, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .arg("serve")
        .args(args)
        .env_remove("RECONCILE_OPERATOR_TOKEN")
        .env_remove("RECONCILE_VIEWER_TOKEN")
        .output()
        .unwrap();
    (output.status.code(), String::from_utf8_lossy(&output.stderr).into_owned())
}

/// A server-sent event stream.
#[derive(Debug)]
pub struct Events {
    response: reqwest::Response,
    buffer: String,
}

impl Events {
    pub async fn open(url: &str, token: Option<&str>) -> Events {
        let mut request = reqwest::Client::new().get(url);
        if let Some(token) = token {
            request = request.bearer_auth(token);
        }
        let response = request.send().await.unwrap();
        assert_eq!(response.status(), 200);
        assert_eq!(response.headers()["content-type"], "text/event-stream");
        Events { response, buffer: String::new() }
    }

    /// The next event: its name and its JSON data.
    pub async fn next(&mut self) -> (String, Value) {
        tokio::time::timeout(PATIENCE, async {
            loop {
                if let Some(end) = self.buffer.find("\n\n") {
                    let block: String = self.buffer.drain(..end + 2).collect();
                    let mut name = String::new();
                    let mut data = String::new();
                    for line in block.lines() {
                        if let Some(value) = line.strip_prefix("event:") {
                            name = value.trim().to_owned();
                        } else if let Some(value) = line.strip_prefix("data:") {
                            data.push_str(value.trim_start());
                        }
                    }
                    if name.is_empty() {
                        continue; // a keep-alive comment
                    }
                    return (name, serde_json::from_str(&data).unwrap_or(Value::String(data)));
                }
                let chunk = self.response.chunk().await.unwrap().expect("the event stream ended");
                self.buffer.push_str(&String::from_utf8_lossy(&chunk));
            }
        })
        .await
        .expect("no event in time")
    }

    /// Skips events until one named `name`.
    pub async fn until(&mut self, name: &str) -> Value {
        loop {
            let (event, data) = self.next().await;
            if event == name {
                return data;
            }
        }
    }
}

/// JSON requests with an optional bearer token.
pub async fn get(url: &str, token: Option<&str>) -> (u16, Value) {
    let mut request = reqwest::Client::new().get(url);
    if let Some(token) = token {
        request = request.bearer_auth(token);
    }
    let response = request.send().await.unwrap();
    (response.status().as_u16(), response.json().await.unwrap_or(Value::Null))
}

pub async fn post(url: &str, token: Option<&str>, body: Value) -> (u16, Value) {
    let mut request = reqwest::Client::new().post(url).json(&body);
    if let Some(token) = token {
        request = request.bearer_auth(token);
    }
    let response = request.send().await.unwrap();
    (response.status().as_u16(), response.json().await.unwrap_or(Value::Null))
}
