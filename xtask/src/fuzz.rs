//! `cargo xtask fuzz [--minutes N] [TARGET ...]`: fuzzes the core with libFuzzer through
//! cargo-fuzz (`shared/fuzz/`): the scene loader, the PDDL parser, the query and rebuttal readers
//! and the request bodies. It installs the nightly toolchain (minimal profile) and cargo-fuzz
//! when missing; the build and tests stay on stable. The working corpus grows in
//! `target/fuzz-corpus/<target>/` from the seeds in `shared/fuzz/seeds/<target>/`; a crash stops
//! the run, its input is kept under `shared/fuzz/artifacts/`, and it belongs in a regression test
//! on stable.

use crate::{root, run};
use anyhow::{Context, Result, bail};
use std::process::Command;

/// Every target of `shared/fuzz/Cargo.toml`.
const TARGETS: [&str; 5] = ["scene", "pddl", "query", "rebuttal", "request"];

pub fn fuzz(args: &[String]) -> Result<()> {
    let mut minutes = 1.0_f64;
    let mut targets = Vec::new();
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--minutes" => {
                let value = args.next().context("--minutes needs a number")?;
                minutes = value.parse().ok().filter(|m: &f64| *m > 0.0).context("--minutes needs a number above 0")?;
            }
            target if TARGETS.contains(&target) => targets.push(target),
            other => bail!("unknown argument `{other}`: cargo xtask fuzz [--minutes N] [{}]", TARGETS.join(" | ")),
        }
    }
    if targets.is_empty() {
        targets = TARGETS.to_vec();
    }
    ensure_nightly()?;
    ensure_cargo_fuzz()?;
    let seconds = (minutes * 60.0).round().max(1.0) as u64;
    let mut report = Vec::new();
    for target in targets {
        let corpus = root().join("target/fuzz-corpus").join(target);
        std::fs::create_dir_all(&corpus).with_context(|| format!("cannot create {}", corpus.display()))?;
        let seeds = root().join("shared/fuzz/seeds").join(target);
        let log = root().join("target/fuzz-corpus").join(format!("{target}.log"));
        let output = std::fs::File::create(&log).with_context(|| format!("cannot write {}", log.display()))?;
        eprintln!("\n==> cargo +nightly fuzz run {target} ({seconds} s; log {})", log.display());
        let status = Command::new("cargo")
            .current_dir(root().join("shared"))
            .args(["+nightly", "fuzz", "run", target])
            .arg(&corpus)
            .arg(&seeds)
            .args(["--", &format!("-max_total_time={seconds}"), "-rss_limit_mb=2048", "-timeout=10"])
            .stdout(output.try_clone()?)
            .stderr(output)
            .status()
            .context("cannot start cargo fuzz")?;
        let text = std::fs::read_to_string(&log).unwrap_or_default();
        let runs = text
            .lines()
            .rev()
            .find_map(|l| l.strip_prefix("Done ").and_then(|rest| rest.split_whitespace().next()))
            .unwrap_or("?")
            .to_owned();
        let inputs = std::fs::read_dir(&corpus).map(|d| d.count()).unwrap_or(0);
        if !status.success() {
            let found: Vec<&str> = text.lines().filter(|l| l.contains("artifact") || l.contains("panicked")).collect();
            bail!("fuzz target `{target}` failed after {runs} runs:\n{}\n(see {})", found.join("\n"), log.display());
        }
        eprintln!("{target}: {runs} runs in {seconds} s, corpus of {inputs} inputs, no crash");
        report.push(format!("{target}: {runs} runs, {inputs} inputs"));
    }
    eprintln!("\nFuzzed {} for {seconds} s each: {}", report.len(), report.join("; "));
    Ok(())
}

/// The nightly toolchain cargo-fuzz needs (only for fuzzing).
fn ensure_nightly() -> Result<()> {
    let installed = Command::new("rustup").args(["toolchain", "list"]).output().context("cannot run rustup")?;
    if String::from_utf8_lossy(&installed.stdout).lines().any(|l| l.starts_with("nightly")) {
        return Ok(());
    }
    run(
        "rustup toolchain install nightly --profile minimal",
        Command::new("rustup").args(["toolchain", "install", "nightly", "--profile", "minimal"]),
    )
}

fn ensure_cargo_fuzz() -> Result<()> {
    let present = Command::new("cargo").args(["fuzz", "--version"]).output().is_ok_and(|o| o.status.success());
    if present {
        return Ok(());
    }
    run("cargo install cargo-fuzz --locked", Command::new("cargo").args(["install", "cargo-fuzz", "--locked"]))
}
