//! `reconcile history` and `reconcile replay` (docs/CONTRACT.md section 3.6): a session's
//! database read afterwards, for researchers. Both open the database read-only, so they may run
//! beside the server that writes it.

use super::store::{StoredChange, for_each_change, for_each_undone, open_read_only};
use crate::files::{read_scene, write_scene};
use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use reconcile_core::wire::{ChangeOp, HistoryEntry};
use std::io::Write;
use std::ops::ControlFlow;
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum HistoryFormat {
    /// One line per change, for a person.
    Text,
    /// One JSON object per line (a history entry of `GET /api/history`), oldest first.
    Jsonl,
}

#[derive(Debug, Args)]
pub struct HistoryArgs {
    /// The server's database (`reconcile serve --db`).
    #[arg(long)]
    db: PathBuf,
    /// The scene the server ran: each change's whole state before and after is then worked out.
    #[arg(long)]
    scene: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = HistoryFormat::Text)]
    format: HistoryFormat,
}

#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// The server's database (`reconcile serve --db`).
    #[arg(long)]
    db: PathBuf,
    /// The scene the server ran.
    #[arg(long)]
    scene: PathBuf,
    /// Where to write the scene as the robot believed it after the changes.
    #[arg(long)]
    scene_out: PathBuf,
    /// Replay only the changes up to this id (the model version then).
    #[arg(long)]
    until: Option<i64>,
}

/// Why a change does not apply to the scene given.
fn misfit(change: &StoredChange, reason: impl std::fmt::Display) -> anyhow::Error {
    anyhow::anyhow!(
        "change #{} ({}, by {} at {}) does not apply to this scene: {reason}; give the scene the server ran",
        change.id,
        change.kind.code(),
        change.who,
        change.at
    )
}

/// `reconcile history --db FILE [--scene FILE] [--format text|jsonl]`.
pub fn run_history(args: HistoryArgs) -> Result<()> {
    let connection = open_read_only(&args.db).with_context(|| format!("cannot read `{}`", args.db.display()))?;
    let mut file = match &args.scene {
        Some(path) => Some(read_scene(path)?.file),
        None => None,
    };
    let mut out = std::io::stdout().lock();
    let mut failure = None;
    let mut count = 0usize;
    for_each_undone(&connection, &mut |mut change, undone_by| {
        if let Some(file) = file.as_mut() {
            change.state_before = file.world_model.state.clone();
            if let Err(reason) = change.delta.apply(file) {
                failure = Some(misfit(&change, reason));
                return ControlFlow::Break(());
            }
            change.state_after = file.world_model.state.clone();
        }
        let entry = change.entry(undone_by);
        count += 1;
        let written = match args.format {
            HistoryFormat::Jsonl => {
                serde_json::to_writer(&mut out, &entry).map_err(anyhow::Error::from).and_then(|()| Ok(writeln!(out)?))
            }
            HistoryFormat::Text => write_line(&mut out, &entry),
        };
        match written {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                failure = Some(e);
                ControlFlow::Break(())
            }
        }
    })?;
    if let Some(failure) = failure {
        return Err(failure);
    }
    if args.format == HistoryFormat::Text && count == 0 {
        writeln!(out, "no changes")?;
    }
    Ok(())
}

fn write_line(out: &mut impl Write, entry: &HistoryEntry) -> Result<()> {
    let mut what: Vec<String> = entry
        .state_changes
        .iter()
        .map(|c| format!("{}{}", if c.op == ChangeOp::Add { "+" } else { "-" }, c.literal))
        .collect();
    what.extend(entry.added_instances.iter().map(|i| format!("+instance {}", i.id)));
    what.extend(entry.removed_instances.iter().map(|i| format!("-instance {}", i.id)));
    let mut line =
        format!("#{:<5} {}  {:<8} {:<8} {}", entry.id, entry.at, entry.kind.code(), entry.who, what.join(" "));
    if let Some(rebuttal) = &entry.rebuttal {
        line.push_str(&format!("  \"{rebuttal}\""));
    }
    if let Some(target) = entry.undoes {
        line.push_str(&format!("  (undoes #{target})"));
    }
    if let Some(undo) = entry.undone_by {
        line.push_str(&format!("  (undone by #{undo})"));
    }
    for conflict in &entry.conflicts {
        line.push_str(&format!("  (overrode correction #{} of {})", conflict.correction, conflict.subject));
    }
    writeln!(out, "{line}")?;
    Ok(())
}

/// `reconcile replay --db FILE --scene FILE --scene-out FILE [--until ID]`.
pub fn run_replay(args: ReplayArgs) -> Result<()> {
    let connection = open_read_only(&args.db).with_context(|| format!("cannot read `{}`", args.db.display()))?;
    let scene = read_scene(&args.scene)?;
    let mut file = scene.file.clone();
    let (mut version, mut count, mut failure) = (0, 0usize, None);
    for_each_change(&connection, &mut |change| {
        if args.until.is_some_and(|until| change.id > until) {
            return ControlFlow::Break(());
        }
        if let Err(reason) = change.delta.apply(&mut file) {
            failure = Some(misfit(&change, reason));
            return ControlFlow::Break(());
        }
        version = change.id;
        count += 1;
        ControlFlow::Continue(())
    })?;
    if let Some(failure) = failure {
        return Err(failure);
    }
    // The result must load as a scene again: the same check as the server's.
    let mut check = file.clone();
    if !check.domain.to_lowercase().contains("(define") {
        let folder = args.scene.parent().map(PathBuf::from).unwrap_or_default();
        check.domain = crate::files::read_text(&folder.join(&check.domain))?;
    }
    super::live::rebuild(&scene.file_name, check).context("the replayed world model is not valid for this scene")?;
    write_scene(&file, &args.scene, &args.scene_out)?;
    eprintln!(
        "reconcile: replayed {count} changes (model version {version}) onto `{}`; wrote `{}`",
        args.scene.display(),
        args.scene_out.display()
    );
    Ok(())
}
