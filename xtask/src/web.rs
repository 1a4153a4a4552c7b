//! The web app's build (`trunk build --release` into `dist/`), its tests in headless Chromium, the
//! end-to-end suite of `e2e/` (Playwright driving Debian's Chromium against the release server),
//! and the screenshots and measurements of `e2e/screenshots/` against a release server.

use crate::tools::{self, CHROMEDRIVER, Tools};
use crate::{cargo, root, run};
use anyhow::{Context, Result, bail};
use std::io::{Read, Write};
use std::net::{Ipv4Addr, SocketAddr, TcpListener, TcpStream};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const WASM: &str = crate::WASM;
const FRONTEND: &str = "reconcile-frontend";
/// The Node package of the end-to-end suite and the screenshot script (`e2e/package.json`).
const E2E: &str = "e2e";
const SCREENSHOTS: &str = "e2e/screenshots";

/// Builds the web app into `dist/` with Trunk, offline: Trunk takes the tools from
/// [`Tools::path`] and fails rather than download one.
pub fn build(tools: &Tools) -> Result<()> {
    // Trunk's --offline also makes cargo offline, so fetch every crate first (all targets).
    run("cargo fetch", cargo().args(["fetch", "--locked"]))?;
    run("trunk build --release", tools.command("trunk")?.args(["build", "--release", "--offline", "--locked"]))?;
    for (name, bytes) in wasm_files()? {
        eprintln!("{name}: {:.2} MB", bytes as f64 / 1e6);
    }
    Ok(())
}

/// The `.wasm` files of `dist/` and their sizes.
fn wasm_files() -> Result<Vec<(String, u64)>> {
    let dist = root().join("dist");
    let mut files = Vec::new();
    for entry in std::fs::read_dir(&dist).with_context(|| format!("cannot read {}", dist.display()))?.flatten() {
        let path = entry.path();
        if path.extension().is_some_and(|e| e == "wasm") {
            let bytes = entry.metadata().map(|m| m.len()).unwrap_or_default();
            files.push((tools::relative(&path), bytes));
        }
    }
    if files.is_empty() {
        bail!("{} holds no .wasm file: did trunk build run?", dist.display());
    }
    Ok(files)
}

/// The frontend's own tests (`frontend/tests/*.rs`, wasm-bindgen-test) in headless Chromium
/// through ChromeDriver, with the options of `frontend/webdriver.json`.
pub fn browser_tests(tools: &Tools) -> Result<()> {
    let runner = tools.resolve("wasm-bindgen-test-runner");
    run(
        "cargo test (web app, wasm32, headless Chromium)",
        cargo()
            .args(["test", "-p", FRONTEND, "--target", WASM, "--locked"])
            .env("PATH", tools.path()?)
            .env("CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER", runner)
            .env("CHROMEDRIVER", CHROMEDRIVER)
            // A debug build of the core in the browser is slow; the runner's default is 20 s.
            .env("WASM_BINDGEN_TEST_TIMEOUT", "300")
            .env_remove("GECKODRIVER")
            .env_remove("SAFARIDRIVER"),
    )
}

/// What `cargo xtask screenshots` and `measure-web` do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Capture {
    Screenshots,
    Measurements,
}

/// Builds the web app and the release server, serves the kitchen twin on a free loopback port
/// from a scratch folder, and runs `e2e/screenshots/screenshots.mjs` against it with Playwright
/// driving Debian's Chromium.
pub fn capture(what: Capture) -> Result<()> {
    let tools = tools::ensure_web_tools()?;
    tools::ensure_chromium()?;
    build(&tools)?;
    build_server()?;
    ensure_node_modules()?;
    // The screenshots show both roles, so that server has tokens; the load is measured as
    // `cargo xtask run` serves it, without.
    let server = Server::start(what == Capture::Screenshots)?;
    let mut node = Command::new("node");
    node.current_dir(root()).arg(root().join(SCREENSHOTS).join("screenshots.mjs"));
    match what {
        Capture::Screenshots => {
            node.arg("screenshots").args(["--operator-token", OPERATOR_TOKEN, "--viewer-token", VIEWER_TOKEN])
        }
        Capture::Measurements => node.args(["measure", "--runs", "7"]),
    };
    node.args(["--base-url", &server.url()])
        .arg("--out")
        .arg(root().join("docs/screenshots"))
        .arg("--dist")
        .arg(root().join("dist"));
    let result = run("node e2e/screenshots/screenshots.mjs", &mut node);
    drop(server);
    result
}

/// The release server the end-to-end suite and the screenshots run.
pub fn build_server() -> Result<()> {
    run("cargo build --release (server)", cargo().args(["build", "--release", "--locked", "-p", "reconcile-backend"]))
}

/// Installs `e2e/`'s dependencies (`@playwright/test` and `playwright-core`, which never download
/// a browser, and `ws` for the scripted robot) at their locked versions, unless every package of
/// the lock file is already in `e2e/node_modules` at its version.
fn ensure_node_modules() -> Result<()> {
    let folder = root().join(E2E);
    let lock =
        std::fs::read_to_string(folder.join("package-lock.json")).context("cannot read e2e/package-lock.json")?;
    let locked = locked_packages(&lock).context("e2e/package-lock.json lists no packages")?;
    let installed = |(path, version): &(String, String)| {
        std::fs::read_to_string(folder.join(path).join("package.json"))
            .ok()
            .and_then(|manifest| manifest_version(&manifest))
            .is_some_and(|found| &found == version)
    };
    if locked.iter().all(installed) {
        return Ok(());
    }
    run(
        "npm ci (e2e)",
        Command::new("npm")
            .current_dir(&folder)
            .args(["ci", "--no-audit", "--no-fund"])
            .env("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1"),
    )
    .context("npm (Node 20) is needed for the end-to-end tests and the screenshots")
}

/// Every required package of an npm lock file (`"packages": {"node_modules/x": {"version"}}`) as
/// its folder and version; `None` when there is none.
fn locked_packages(lock: &str) -> Option<Vec<(String, String)>> {
    let value: serde_json::Value = serde_json::from_str(lock).ok()?;
    let packages: Vec<(String, String)> = value
        .get("packages")?
        .as_object()?
        .iter()
        // An optional package (another platform's) may rightly be absent.
        .filter(|(path, entry)| path.starts_with("node_modules/") && entry.get("optional").is_none())
        .filter_map(|(path, entry)| Some((path.clone(), entry.get("version")?.as_str()?.to_owned())))
        .collect();
    (!packages.is_empty()).then_some(packages)
}

/// The `version` of a `package.json`.
fn manifest_version(manifest: &str) -> Option<String> {
    let value: serde_json::Value = serde_json::from_str(manifest).ok()?;
    value.get("version")?.as_str().map(str::to_owned)
}

/// Where the end-to-end suite leaves each flow's end-state screenshot and browser console.
pub const E2E_OUT: &str = "target/e2e";

/// Runs the end-to-end suite (`e2e/tests/*.spec.mjs`, Playwright's runner) against the release
/// server and the built web app, which the caller has built. `filter` goes to `playwright test`
/// (a file name part such as `03`, or `-g <title>`). Fails, never skips, when Chromium cannot
/// start.
pub fn e2e(filter: &[String]) -> Result<()> {
    ensure_node_modules()?;
    let out = root().join(E2E_OUT);
    // Only this run's screenshots and consoles: a stale one would tell of another build.
    if out.is_dir() {
        std::fs::remove_dir_all(&out).with_context(|| format!("cannot empty {}", out.display()))?;
    }
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    let folder = root().join(E2E);
    let result = run(
        "playwright test (e2e, headless Chromium)",
        Command::new("node")
            .current_dir(&folder)
            .arg(folder.join("node_modules/@playwright/test/cli.js"))
            .arg("test")
            .args(filter)
            .env("RECONCILE_BIN", root().join("target/release/reconcile"))
            .env("RECONCILE_WEB_DIR", root().join("dist"))
            .env("RECONCILE_E2E_OUT", &out)
            .env("CHROMIUM", tools::CHROMIUM)
            .env("PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD", "1")
            .env_remove("PLAYWRIGHT_BROWSERS_PATH"),
    );
    eprintln!("end states and browser consoles: {}/", E2E_OUT);
    result
}

/// Where the soak test leaves its report and the server's log.
pub const SOAK_OUT: &str = "target/soak";

/// The soak test (`e2e/soak/soak.mjs`): the release server under mixed load with kills and
/// restarts for `--minutes N` (default 2), then every acknowledged change checked against the
/// database and the replayed model against the served one. `args` go to the script
/// (`--minutes N`, `--seed S`). The caller builds the release server.
pub fn soak(args: &[String]) -> Result<()> {
    ensure_node_modules()?;
    let folder = root().join(E2E);
    let result = run(
        "soak (release server, kills and restarts)",
        Command::new("node")
            .current_dir(&folder)
            .arg(folder.join("soak/soak.mjs"))
            .args(args)
            .env("RECONCILE_BIN", root().join("target/release/reconcile")),
    );
    eprintln!("report and server log: {SOAK_OUT}/");
    result
}

/// Throwaway tokens of the scratch server, so the screenshots show both roles.
const OPERATOR_TOKEN: &str = "screenshots-operator";
const VIEWER_TOKEN: &str = "screenshots-viewer";

/// `target/release/reconcile serve` on a free loopback port with a scratch database and a copy of
/// the kitchen scene; stopped (by its process id) and its folder removed when dropped.
struct Server {
    child: Child,
    address: SocketAddr,
    folder: PathBuf,
}

impl Server {
    fn start(with_tokens: bool) -> Result<Server> {
        let folder = std::env::temp_dir().join(format!("reconcile-screenshots-{}", std::process::id()));
        std::fs::create_dir_all(&folder).with_context(|| format!("cannot create {}", folder.display()))?;
        let scenes = root().join("assets/scenes");
        for file in ["kitchen.json", "kitchen.pddl"] {
            std::fs::copy(scenes.join(file), folder.join(file)).with_context(|| format!("cannot copy {file}"))?;
        }
        let address = free_loopback_port()?;
        eprintln!("\n==> reconcile serve on http://{address} ({})", folder.display());
        let mut serve = Command::new(root().join("target/release/reconcile"));
        serve
            .args(["serve", "--oracle", "lexical", "--addr", &address.to_string()])
            .arg("--scene")
            .arg(folder.join("kitchen.json"))
            .arg("--db")
            .arg(folder.join("reconcile.db"))
            .arg("--web-dir")
            .arg(root().join("dist"))
            .env_remove("RECONCILE_OPERATOR_TOKEN")
            .env_remove("RECONCILE_VIEWER_TOKEN")
            .env_remove("RECONCILE_LLM_URL")
            .stdin(Stdio::null());
        if with_tokens {
            serve.args(["--operator-token", OPERATOR_TOKEN, "--viewer-token", VIEWER_TOKEN]);
        }
        let child = serve.spawn().context("cannot start target/release/reconcile serve")?;
        let mut server = Server { child, address, folder };
        server.wait_healthy(Duration::from_secs(60))?;
        Ok(server)
    }

    fn url(&self) -> String {
        format!("http://{}", self.address)
    }

    /// Polls `GET /healthz` until it answers 200 (the server loads the scene and opens the
    /// database before it listens).
    fn wait_healthy(&mut self, patience: Duration) -> Result<()> {
        let started = Instant::now();
        loop {
            if let Some(status) = self.child.try_wait().context("cannot watch the server")? {
                bail!("reconcile serve exited before it was healthy ({status})");
            }
            if healthz(self.address).unwrap_or(false) {
                return Ok(());
            }
            if started.elapsed() > patience {
                bail!("reconcile serve did not answer /healthz within {} s", patience.as_secs());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = std::fs::remove_dir_all(&self.folder);
    }
}

/// A loopback port nothing listens on right now (the OS picks it; the server binds it next).
fn free_loopback_port() -> Result<SocketAddr> {
    let listener = TcpListener::bind((Ipv4Addr::LOCALHOST, 0)).context("cannot bind a loopback port")?;
    listener.local_addr().context("cannot read the port the OS gave")
}

/// Whether `GET /healthz` answers 200, by a plain HTTP/1.1 request (no client library needed).
fn healthz(address: SocketAddr) -> std::io::Result<bool> {
    let mut stream = TcpStream::connect_timeout(&address, Duration::from_secs(1))?;
    stream.set_read_timeout(Some(Duration::from_secs(2)))?;
    write!(stream, "GET /healthz HTTP/1.1\r\nHost: {address}\r\nConnection: close\r\n\r\n")?;
    let mut head = [0_u8; 12];
    stream.read_exact(&mut head)?;
    Ok(head.starts_with(b"HTTP/1.1 200"))
}
