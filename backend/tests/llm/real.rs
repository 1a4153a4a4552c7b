//! A real llama.cpp `llama-server` with the SmolLM2-135M model, started on a free loopback port
//! for one test or benchmark and killed when dropped. `cargo xtask test-llm` and `bench-llm`
//! build both and say where they are (`RECONCILE_TEST_LLAMA_SERVER`, `RECONCILE_TEST_LLAMA_MODEL`);
//! without them, or when the server does not come up, starting one fails loudly: a test that was
//! asked for never skips.
#![allow(dead_code, reason = "the tests and the benchmark each use part of it")]
#![expect(clippy::unwrap_used, reason = "a test fixture fails loudly")]

use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// How long the server may take to load the model and listen.
const STARTUP: Duration = Duration::from_secs(120);

/// The model name sent; llama-server answers with the model it loaded whatever the name.
pub const MODEL: &str = "smollm2-135m-instruct";

pub struct LlamaServer {
    child: Child,
    pub port: u16,
    log: PathBuf,
}

fn required(name: &str) -> PathBuf {
    let value = std::env::var_os(name).unwrap_or_else(|| {
        panic!("{name} is not set: the real-server tests run with `cargo xtask test-llm`, which builds llama-server and sets it")
    });
    let path = PathBuf::from(value);
    assert!(path.is_file(), "{name} names {}, which is not a file", path.display());
    path
}

impl LlamaServer {
    /// Starts the server with `extra` arguments (e.g. `--api-key`) and waits until it is ready.
    pub fn start(extra: &[&str]) -> LlamaServer {
        let server = required("RECONCILE_TEST_LLAMA_SERVER");
        let model = required("RECONCILE_TEST_LLAMA_MODEL");
        let port = std::net::TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
        let log = std::env::temp_dir().join(format!("reconcile-llama-{}-{port}.log", std::process::id()));
        let file = std::fs::File::create(&log).unwrap();
        // `--no-repack`: the CPU back end's AMX repacking crashes on this machine's CPU.
        let child = Command::new(&server)
            .arg("-m")
            .arg(&model)
            .args(["--host", "127.0.0.1", "--port", &port.to_string(), "-c", "8192", "-np", "1", "-t", "2"])
            .arg("--no-repack")
            .args(extra)
            .stdout(Stdio::null())
            .stderr(file)
            .spawn()
            .unwrap_or_else(|e| panic!("{} does not start: {e}", server.display()));
        let mut running = LlamaServer { child, port, log };
        running.wait_until_ready();
        running
    }

    fn wait_until_ready(&mut self) {
        let client = reqwest::blocking::Client::builder().timeout(Duration::from_secs(2)).build().unwrap();
        let start = Instant::now();
        while start.elapsed() < STARTUP {
            if let Ok(Some(status)) = self.child.try_wait() {
                panic!("llama-server stopped at start ({status}):\n{}", self.log_tail());
            }
            let health = client.get(format!("http://127.0.0.1:{}/health", self.port)).send();
            if health.is_ok_and(|r| r.status().is_success()) {
                return;
            }
            std::thread::sleep(Duration::from_millis(200));
        }
        panic!("llama-server was not ready within {STARTUP:?}:\n{}", self.log_tail());
    }

    /// `RECONCILE_LLM_URL` for this server.
    pub fn base_url(&self) -> String {
        format!("http://127.0.0.1:{}/v1", self.port)
    }

    /// Kills the server now (the test of a server that dies mid-request).
    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }

    /// The last lines the server logged.
    pub fn log_tail(&self) -> String {
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        let lines: Vec<&str> = text.lines().collect();
        lines[lines.len().saturating_sub(20)..].join("\n")
    }
}

impl Drop for LlamaServer {
    fn drop(&mut self) {
        self.kill();
        let _ = std::fs::remove_file(&self.log);
    }
}
