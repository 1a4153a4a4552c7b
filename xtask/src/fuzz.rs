//! `cargo xtask fuzz [--minutes N] [TARGET ...]`: fuzzes the core with libFuzzer through
//! cargo-fuzz (`shared/fuzz/`): the scene loader, the PDDL parser, the query and rebuttal readers
//! and the request bodies. It installs the nightly toolchain (minimal profile) and cargo-fuzz
//! when missing; the build and tests stay on stable. The working corpus grows in
//! `target/fuzz-corpus/<target>/` from the seeds in `shared/fuzz/seeds/<target>/`; a crash stops
//! the run, its input is kept under `shared/fuzz/artifacts/`, and it belongs in a regression test
//! on stable.
//!
//! The corpus outlives the machine: `shared/fuzz/corpus.tar.gz` holds every target's corpus
//! minimised by `cargo fuzz cmin` (the inputs that reach coverage no smaller set reaches). A run
//! starts from it when a target's working corpus is empty, and `--keep` minimises the working
//! corpus after the run and writes the archive again, to commit.

use crate::{root, run};
use anyhow::{Context, Result, bail};
use std::process::Command;

/// Every target of `shared/fuzz/Cargo.toml`.
const TARGETS: [&str; 5] = ["scene", "pddl", "query", "rebuttal", "request"];
/// The kept corpus, relative to the root: one folder per target, minimised.
const KEPT: &str = "shared/fuzz/corpus.tar.gz";

pub fn fuzz(args: &[String]) -> Result<()> {
    let mut minutes = 1.0_f64;
    let mut targets = Vec::new();
    let mut keep = false;
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--keep" => keep = true,
            "--minutes" => {
                let value = args.next().context("--minutes needs a number")?;
                minutes = value.parse().ok().filter(|m: &f64| *m > 0.0).context("--minutes needs a number above 0")?;
            }
            target if TARGETS.contains(&target) => targets.push(target),
            other => {
                bail!("unknown argument `{other}`: cargo xtask fuzz [--minutes N] [--keep] [{}]", TARGETS.join(" | "))
            }
        }
    }
    if targets.is_empty() {
        targets = TARGETS.to_vec();
    }
    ensure_nightly()?;
    ensure_cargo_fuzz()?;
    let seconds = (minutes * 60.0).round().max(1.0) as u64;
    let mut report = Vec::new();
    for &target in &targets {
        let corpus = root().join("target/fuzz-corpus").join(target);
        std::fs::create_dir_all(&corpus).with_context(|| format!("cannot create {}", corpus.display()))?;
        unpack_kept(target)?;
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
    if keep {
        keep_corpus(&targets)?;
    }
    Ok(())
}

/// Fills an empty working corpus of `target` from the kept archive (nothing when the target has
/// inputs already or the archive does not hold it).
fn unpack_kept(target: &str) -> Result<()> {
    let corpus = root().join("target/fuzz-corpus");
    let empty = std::fs::read_dir(corpus.join(target)).map_or(true, |mut d| d.next().is_none());
    let archive = root().join(KEPT);
    if !empty || !archive.is_file() {
        return Ok(());
    }
    let listed = Command::new("tar").arg("-tzf").arg(&archive).output().context("cannot run tar")?;
    let prefix = format!("{target}/");
    if !String::from_utf8_lossy(&listed.stdout).lines().any(|l| l.starts_with(&prefix) && l.len() > prefix.len()) {
        return Ok(());
    }
    run(
        &format!("tar -xzf {KEPT} {target} (the kept corpus)"),
        Command::new("tar").arg("-xzf").arg(&archive).arg("-C").arg(&corpus).arg(target),
    )
}

/// Minimises each target's working corpus (`cargo fuzz cmin`, on a copy) and writes every
/// target's minimised corpus to the kept archive; targets not fuzzed now keep their archived
/// inputs.
fn keep_corpus(fuzzed: &[&str]) -> Result<()> {
    let staging = root().join("target/fuzz-keep");
    if staging.exists() {
        std::fs::remove_dir_all(&staging).with_context(|| format!("cannot clear {}", staging.display()))?;
    }
    std::fs::create_dir_all(&staging)?;
    let archive = root().join(KEPT);
    if archive.is_file() {
        run("tar -xzf (the kept corpus)", Command::new("tar").arg("-xzf").arg(&archive).arg("-C").arg(&staging))?;
    }
    for &target in fuzzed {
        let minimised = staging.join(target);
        if minimised.exists() {
            std::fs::remove_dir_all(&minimised)?;
        }
        std::fs::create_dir_all(&minimised)?;
        let working = root().join("target/fuzz-corpus").join(target);
        for entry in std::fs::read_dir(&working).with_context(|| format!("cannot read {}", working.display()))? {
            let entry = entry?;
            if entry.file_type()?.is_file() {
                std::fs::copy(entry.path(), minimised.join(entry.file_name()))?;
            }
        }
        let log = staging.join(format!("{target}.cmin.log"));
        let output = std::fs::File::create(&log)?;
        let status = Command::new("cargo")
            .current_dir(root().join("shared"))
            .args(["+nightly", "fuzz", "cmin", target])
            .arg(&minimised)
            .args(["--", "-rss_limit_mb=2048", "-timeout=20"])
            .stdout(output.try_clone()?)
            .stderr(output)
            .status()
            .context("cannot start cargo fuzz cmin")?;
        if !status.success() {
            bail!("`cargo fuzz cmin {target}` failed (see {})", log.display());
        }
        std::fs::remove_file(&log)?;
        let inputs = std::fs::read_dir(&minimised).map(|d| d.count()).unwrap_or(0);
        eprintln!("{target}: minimised to {inputs} inputs");
    }
    // A stable archive: sorted names, fixed times and owners, so that only new inputs change it.
    let mut tar = Command::new("tar");
    tar.args(["--sort=name", "--mtime=2026-01-01 00:00Z", "--owner=0", "--group=0", "--numeric-owner", "-czf"])
        .arg(&archive)
        .arg("-C")
        .arg(&staging);
    for target in TARGETS {
        if staging.join(target).is_dir() {
            tar.arg(target);
        }
    }
    run(&format!("tar -czf {KEPT}"), &mut tar)?;
    let size = std::fs::metadata(&archive).map(|m| m.len()).unwrap_or(0);
    eprintln!("kept corpus: {KEPT}, {} kB; commit it", size / 1000);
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
