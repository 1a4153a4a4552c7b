//! The tools the web build and the browser tests need, each installed once and skipped when it is
//! already there at the right version: Trunk and wasm-bindgen-cli (cargo), wasm-opt (npm's
//! binaryen, cached under `target/`), and Chromium with its ChromeDriver (Debian's apt).
//!
//! CI machines reach only the package registries, so Trunk must never download a tool itself:
//! everything it looks for is put on the `PATH` it runs with ([`Tools::path`]), at the versions
//! `Trunk.toml` pins, and `cargo xtask` checks that those pins match `Cargo.lock`.

use crate::{root, run};
use anyhow::{Context, Result, bail};
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

/// `cargo install trunk@0.21.14 --locked`: 0.22 needs a newer rustc than the workspace's.
pub const TRUNK_VERSION: &str = "0.21.14";
/// npm's `binaryen@132`; Debian's binaryen 108 produces wasm that fails to load.
pub const BINARYEN_VERSION: &str = "132";
/// Where `npm install --prefix` puts binaryen, below the workspace root (`cargo clean` removes it).
const BINARYEN_DIR: &str = "target/tools/binaryen";
pub const CHROMIUM: &str = "/usr/bin/chromium";
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// What the build found or installed: the folders to put first on `PATH` for Trunk and the
/// browser tests.
#[derive(Debug, Clone)]
pub struct Tools {
    /// The folder holding npm's `wasm-opt`.
    pub wasm_opt_dir: PathBuf,
    /// Cargo's binary folder (`$CARGO_HOME/bin`), where `cargo install` puts Trunk and wasm-bindgen.
    pub cargo_bin: PathBuf,
}

impl Tools {
    /// `PATH` with npm's wasm-opt first, then cargo's binaries, then the caller's `PATH`.
    pub fn path(&self) -> Result<OsString> {
        let inherited = std::env::var_os("PATH").unwrap_or_default();
        let folders =
            [self.wasm_opt_dir.clone(), self.cargo_bin.clone()].into_iter().chain(std::env::split_paths(&inherited));
        std::env::join_paths(folders).context("a tool folder contains a character PATH cannot hold")
    }

    /// A command for one of the tools, found on [`Tools::path`].
    pub fn command(&self, program: &str) -> Result<Command> {
        let mut command = Command::new(self.resolve(program));
        command.current_dir(root()).env("PATH", self.path()?);
        Ok(command)
    }

    /// Where `program` is: in one of the tool folders, or else left to the inherited `PATH`.
    pub fn resolve(&self, program: &str) -> PathBuf {
        [&self.wasm_opt_dir, &self.cargo_bin]
            .into_iter()
            .map(|dir| dir.join(program))
            .find(|p| p.is_file())
            .unwrap_or_else(|| PathBuf::from(program))
    }
}

/// Everything `trunk build` needs: Trunk, wasm-bindgen-cli at the `Cargo.lock` version, and
/// wasm-opt.
pub fn ensure_web_tools() -> Result<Tools> {
    let tools =
        Tools { wasm_opt_dir: root().join(BINARYEN_DIR).join("node_modules/binaryen/bin"), cargo_bin: cargo_bin() };
    check_trunk_pins()?;
    ensure_trunk(&tools)?;
    ensure_wasm_bindgen(&tools)?;
    ensure_wasm_opt(&tools)?;
    Ok(tools)
}

/// `$CARGO_HOME/bin`, by default `~/.cargo/bin`.
fn cargo_bin() -> PathBuf {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| Path::new(&h).join(".cargo")))
        .unwrap_or_else(|| PathBuf::from(".cargo"));
    home.join("bin")
}

/// The first line a tool prints for `--version`, or `None` when it does not start.
fn version_line(command: &mut Command) -> Option<String> {
    let out = command.arg("--version").output().ok()?;
    if !out.status.success() {
        return None;
    }
    let text = String::from_utf8_lossy(&out.stdout);
    Some(text.lines().next().unwrap_or_default().trim().to_owned())
}

/// Whether `line` (e.g. `trunk 0.21.14`) names exactly `version` as one of its words.
fn names_version(line: &str, version: &str) -> bool {
    line.split_whitespace().any(|word| word.trim_start_matches('v') == version)
}

/// Installs `trunk` unless `trunk --version` already says [`TRUNK_VERSION`].
fn ensure_trunk(tools: &Tools) -> Result<()> {
    let found = version_line(&mut tools.command("trunk")?);
    if found.as_deref().is_some_and(|line| names_version(line, TRUNK_VERSION)) {
        eprintln!("ok: trunk {TRUNK_VERSION}");
        return Ok(());
    }
    eprintln!("trunk: found {}, need {TRUNK_VERSION}", found.as_deref().unwrap_or("nothing"));
    run(
        &format!("cargo install trunk@{TRUNK_VERSION} --locked (about 7 minutes)"),
        crate::cargo().args(["install", &format!("trunk@{TRUNK_VERSION}"), "--locked"]),
    )
}

/// The version of the `wasm-bindgen` crate in `Cargo.lock`, which the CLI must equal exactly.
pub fn wasm_bindgen_version() -> Result<String> {
    let lock = std::fs::read_to_string(root().join("Cargo.lock")).context("cannot read Cargo.lock")?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line.trim() == "name = \"wasm-bindgen\"" {
            let version = lines.next().and_then(|l| l.trim().strip_prefix("version = \"")?.strip_suffix('"'));
            if let Some(version) = version {
                return Ok(version.to_owned());
            }
        }
    }
    bail!("Cargo.lock has no wasm-bindgen package: is the web app (frontend/) in the workspace?")
}

/// Installs wasm-bindgen-cli at the `Cargo.lock` version unless both `wasm-bindgen` and
/// `wasm-bindgen-test-runner` already are at it.
fn ensure_wasm_bindgen(tools: &Tools) -> Result<()> {
    let version = wasm_bindgen_version()?;
    let bindgen = version_line(&mut tools.command("wasm-bindgen")?);
    let runner = version_line(&mut tools.command("wasm-bindgen-test-runner")?);
    if [&bindgen, &runner].iter().all(|found| found.as_deref().is_some_and(|line| names_version(line, &version))) {
        eprintln!("ok: wasm-bindgen-cli {version}");
        return Ok(());
    }
    eprintln!("wasm-bindgen: found {}, need {version} (Cargo.lock)", bindgen.as_deref().unwrap_or("nothing"));
    // Without --locked: the CLI's own lockfile names a crate version the registry no longer has.
    run(
        &format!("cargo install wasm-bindgen-cli@{version} (about 3 minutes)"),
        crate::cargo().args(["install", &format!("wasm-bindgen-cli@{version}")]),
    )
}

/// Installs npm's binaryen into `target/tools/binaryen` unless its `wasm-opt` is already there at
/// [`BINARYEN_VERSION`].
fn ensure_wasm_opt(tools: &Tools) -> Result<()> {
    let wasm_opt = tools.wasm_opt_dir.join("wasm-opt");
    let found = version_line(&mut Command::new(&wasm_opt));
    if found.as_deref().is_some_and(|line| names_version(line, BINARYEN_VERSION)) {
        eprintln!("ok: wasm-opt {BINARYEN_VERSION} (npm binaryen, {})", relative(&tools.wasm_opt_dir));
        return Ok(());
    }
    let prefix = root().join(BINARYEN_DIR);
    std::fs::create_dir_all(&prefix).with_context(|| format!("cannot create {}", prefix.display()))?;
    run(
        &format!("npm install binaryen@{BINARYEN_VERSION} into {BINARYEN_DIR}"),
        Command::new("npm")
            .args(["install", "--no-audit", "--no-fund", "--no-save", "--prefix"])
            .arg(&prefix)
            .arg(format!("binaryen@{BINARYEN_VERSION}")),
    )
    .context("npm (Node 20) is needed for wasm-opt")?;
    match version_line(&mut Command::new(&wasm_opt)) {
        Some(line) if names_version(&line, BINARYEN_VERSION) => Ok(()),
        other => bail!("{} says {:?} after installing, want version {BINARYEN_VERSION}", wasm_opt.display(), other),
    }
}

/// Trunk downloads any tool whose pinned version it does not find: the pins in `Trunk.toml` must
/// be the versions this file installs.
fn check_trunk_pins() -> Result<()> {
    let text = std::fs::read_to_string(root().join("Trunk.toml")).context("cannot read Trunk.toml")?;
    let pin = |key: &str| {
        text.lines().find_map(|l| {
            let (k, v) = l.split_once('=')?;
            (k.trim() == key).then(|| v.trim().trim_matches('"').to_owned())
        })
    };
    let bindgen = wasm_bindgen_version()?;
    let wants = [("wasm_bindgen", bindgen), ("wasm_opt", format!("version_{BINARYEN_VERSION}"))];
    for (key, want) in wants {
        match pin(key) {
            Some(got) if got == want => {}
            got => bail!(
                "Trunk.toml pins [tools] {key} = {got:?} but the build provides {want:?}; make them equal, or \
                 Trunk would try to download its own and fail offline"
            ),
        }
    }
    Ok(())
}

/// Installs Debian's `chromium` and `chromium-driver` unless both binaries are there; runs
/// `apt-get update` only when a plain install fails (a fresh machine's package index may be empty
/// or stale). Uses `sudo` when not root.
pub fn ensure_chromium() -> Result<()> {
    if Path::new(CHROMIUM).is_file() && Path::new(CHROMEDRIVER).is_file() {
        let browser = version_line(&mut Command::new(CHROMIUM)).unwrap_or_default();
        let driver = version_line(&mut Command::new(CHROMEDRIVER)).unwrap_or_default();
        let major = |line: &str| {
            line.split_whitespace()
                .find_map(|w| w.split('.').next().filter(|m| m.parse::<u32>().is_ok()).map(String::from))
        };
        if major(&browser) != major(&driver) {
            bail!("{CHROMIUM} ({browser}) and {CHROMEDRIVER} ({driver}) differ in major version; reinstall both");
        }
        eprintln!("ok: {browser}; {driver}");
        return Ok(());
    }
    let mut apt = apt_get()?;
    let install = ["install", "-y", "chromium", "chromium-driver"];
    if run("apt-get install chromium chromium-driver", apt.args(install)).is_err() {
        run("apt-get update", apt_get()?.arg("update"))?;
        run("apt-get install chromium chromium-driver", apt_get()?.args(install))?;
    }
    if !(Path::new(CHROMIUM).is_file() && Path::new(CHROMEDRIVER).is_file()) {
        bail!("apt-get installed chromium and chromium-driver, but {CHROMIUM} or {CHROMEDRIVER} is missing");
    }
    Ok(())
}

/// `apt-get` as root, or through `sudo -n` when not root and sudo exists.
fn apt_get() -> Result<Command> {
    let uid = user_id();
    let mut command = if uid == Some(0) {
        Command::new("apt-get")
    } else if Command::new("sudo").args(["-n", "true"]).status().is_ok_and(|s| s.success()) {
        let mut sudo = Command::new("sudo");
        sudo.args(["-n", "--preserve-env=DEBIAN_FRONTEND", "apt-get"]);
        sudo
    } else {
        bail!(
            "Chromium and ChromeDriver are missing and this user can neither run apt-get (not root) nor sudo \
             without a password; install them once with `sudo apt-get install -y chromium chromium-driver`"
        )
    };
    command.env("DEBIAN_FRONTEND", "noninteractive");
    Ok(command)
}

/// The user id, from `id -u`.
fn user_id() -> Option<u32> {
    let out = Command::new("id").arg("-u").output().ok()?;
    String::from_utf8_lossy(&out.stdout).trim().parse().ok()
}

/// A path shown relative to the workspace root.
pub fn relative(path: &Path) -> String {
    let root = root();
    path.strip_prefix(&root).unwrap_or(path).display().to_string()
}

#[cfg(test)]
mod tests {
    use super::names_version;

    #[test]
    fn version_lines() {
        assert!(names_version("trunk 0.21.14", "0.21.14"));
        assert!(names_version("wasm-bindgen 0.2.130", "0.2.130"));
        assert!(names_version("wasm-opt version 132 (version_132)", "132"));
        assert!(!names_version("trunk 0.21.1", "0.21.14"));
        assert!(!names_version("wasm-bindgen 0.2.1300", "0.2.130"));
        assert!(!names_version("wasm-opt version 108", "132"));
    }
}
