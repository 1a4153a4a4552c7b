//! Command-line parsing and the subcommands.

use crate::files::{read_scene, read_text, write_scene};
use anyhow::{Context, Result, anyhow};
use clap::{Args, Parser, Subcommand, ValueEnum};
use reconcile_backend::oracles::{OracleFor, OracleKind, StrategyKind, choose_oracle};
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::graph::{GraphPage, Grounder};
use reconcile_core::oracle::CameraFrame;
use reconcile_core::pddl::{parse_domain, parse_problem};
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::wire::{ActionsPage, ActionsReport, ChangeOp, Explanation, RecoveryCase};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, Parser)]
#[command(name = "reconcile", version, about = "Explain why an assistive robot disagrees with you, and fix it.")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Explain why the robot does not offer what a query asks about.
    Explain(ExplainArgs),
    /// Print the action graph: available and blocked ground actions.
    Actions(ActionsArgs),
    /// Explain a query, then recover from the person's rebuttal.
    Recover(RecoverArgs),
    /// Serve the live robot model over HTTP and the web app (docs/CONTRACT.md section 5).
    Serve(Box<crate::server::cli::ServeArgs>),
    /// Run a folder of episodes and report accuracy per unit (the paper's experiments B1, B2).
    Eval(crate::eval::EvalArgs),
    /// List the changes a server recorded in its database (`--format jsonl` exports them).
    History(crate::server::history::HistoryArgs),
    /// Replay a server's database onto its scene and write the scene as the robot believed it.
    Replay(crate::server::history::ReplayArgs),
}

#[derive(Debug, Args)]
struct RecoverArgs {
    /// The scene file (`reconcile-scene/1`).
    #[arg(long)]
    scene: PathBuf,
    /// The person's question, in plain words.
    #[arg(long)]
    query: String,
    /// What the person answers to the explanation ("but the microwave is open!").
    #[arg(long)]
    rebuttal: String,
    /// Write the scene as the robot now believes it to this file.
    #[arg(long)]
    scene_out: Option<PathBuf>,
    /// The semantic matcher: `llm` when RECONCILE_LLM_URL is set, else `lexical`.
    #[arg(long, value_enum)]
    oracle: Option<OracleKind>,
    /// Do not use the scene's dictionary of uncommon symbols.
    #[arg(long)]
    no_dictionary: bool,
    /// How the language model is asked: `fused` (one question per explanation) or `stepwise`.
    #[arg(long, value_enum, default_value_t = StrategyKind::Fused)]
    strategy: StrategyKind,
    /// A JPEG picture of the robot's camera: a language model that sees images is asked where
    /// the missed object is in it (`D_SO`, and `FD` when the person insists).
    #[arg(long, value_name = "FILE.jpg")]
    camera_frame: Option<PathBuf>,
    #[command(flatten)]
    common: Common,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Format {
    /// Plain English for a person.
    Text,
    /// One JSON object on stdout.
    Json,
}

#[derive(Debug, Args)]
struct Common {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
}

#[derive(Debug, Args)]
struct ExplainArgs {
    /// The scene file (`reconcile-scene/1`).
    #[arg(long)]
    scene: PathBuf,
    /// The person's question, in plain words.
    #[arg(long)]
    query: String,
    /// The semantic matcher: `llm` when RECONCILE_LLM_URL is set, else `lexical`.
    #[arg(long, value_enum)]
    oracle: Option<OracleKind>,
    /// How the language model is asked: one call per search step, or one fused question.
    #[arg(long, value_enum, default_value_t = StrategyKind::Fused)]
    strategy: StrategyKind,
    /// Do not use the scene's dictionary of uncommon symbols (experiment B2's ablation).
    #[arg(long)]
    no_dictionary: bool,
    #[command(flatten)]
    common: Common,
}

#[derive(Debug, Args)]
struct ActionsArgs {
    /// The scene file (`reconcile-scene/1`).
    #[arg(long, conflicts_with_all = ["domain", "problem"], required_unless_present = "domain")]
    scene: Option<PathBuf>,
    /// A standard PDDL domain file (with --problem).
    #[arg(long, requires = "problem")]
    domain: Option<PathBuf>,
    /// A standard PDDL problem file: its objects and :init are the world model.
    #[arg(long, requires = "domain")]
    problem: Option<PathBuf>,
    /// Print only the available actions.
    #[arg(long)]
    available_only: bool,
    /// List at most N blocked actions (those whose static preconditions hold, sorted); the
    /// rest are counted in `omitted`.
    #[arg(long, value_name = "N", default_value_t = GraphPage::DEFAULT_LIMIT)]
    limit: usize,
    /// Skip the first K of those blocked actions.
    #[arg(long, value_name = "K", default_value_t = 0)]
    offset: usize,
    /// Accepted on every subcommand (docs/CONTRACT.md section 4); the action graph needs no
    /// semantic matcher, so it changes nothing here.
    #[arg(long, value_enum)]
    oracle: Option<OracleKind>,
    #[command(flatten)]
    common: Common,
}

/// Runs the tool; bad input is reported on stderr with exit code 2.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // clap prints help and version to stdout with success, and usage errors with code 2.
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 2 } else { 0 });
        }
    };
    let result = match cli.command {
        Command::Explain(args) => run_explain(args),
        Command::Actions(args) => run_actions(args),
        Command::Recover(args) => run_recover(args),
        Command::Serve(args) => crate::server::cli::run(*args),
        Command::Eval(args) => crate::eval::run(args),
        Command::History(args) => crate::server::history::run_history(args),
        Command::Replay(args) => crate::server::history::run_replay(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("reconcile: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn print_json<T: serde::Serialize>(value: &T) -> Result<()> {
    let mut out = std::io::stdout().lock();
    serde_json::to_writer_pretty(&mut out, value)?;
    writeln!(out)?;
    Ok(())
}

fn run_explain(args: ExplainArgs) -> Result<()> {
    let scene = read_scene(&args.scene)?;
    let target = OracleFor { scene: &scene, strategy: args.strategy, use_dictionary: !args.no_dictionary, memo: None };
    let mut oracle = choose_oracle(args.oracle, target)?;
    let options = ExplainOptions { use_dictionary: !args.no_dictionary, ..ExplainOptions::default() };
    let explanation = explain(&scene, &args.query, oracle.as_mut(), options).map_err(|e| anyhow!("{e}"))?;
    match args.common.format {
        Format::Json => print_json(&explanation),
        Format::Text => print_explanation(&explanation),
    }
}

fn print_explanation(e: &Explanation) -> Result<()> {
    let mut out = std::io::stdout().lock();
    writeln!(out, "{}", e.explanation)?;
    let kind = match e.divergence.map(|d| d.code()) {
        Some("D_GO") => "D_GO: the object is unknown to me",
        Some("D_SO") => "D_SO: I know the object but have not seen one",
        Some("D_GA") => "D_GA: I am not trained for this action here",
        Some("D_SA") => "D_SA: the action is blocked by unmet preconditions",
        Some("FD") => "FD: no divergence, the action is available",
        _ => "a question back to you",
    };
    writeln!(out, "\n  divergence: {kind}")?;
    if let Some(a) = &e.blocked_action {
        writeln!(out, "  blocked:    {a}, needs {}", e.unmet_preconditions.join(" "))?;
    }
    if let Some(a) = &e.available_action {
        writeln!(out, "  available:  {a}")?;
    }
    if !e.enabling_actions.is_empty() {
        writeln!(out, "  enabled by: {}", e.enabling_actions.join(", then "))?;
    }
    if !e.candidates.is_empty() {
        writeln!(out, "  candidates: {}", e.candidates.join(", "))?;
    }
    if e.degraded {
        writeln!(
            out,
            "  (answered by the {} oracle: {})",
            e.oracle,
            e.degraded_reason.as_deref().unwrap_or("the configured oracle failed")
        )?;
    }
    Ok(())
}

/// The largest camera picture `recover --camera-frame` reads (bytes).
const MAX_CAMERA_FRAME_BYTES: u64 = 8 * 1024 * 1024;

/// `--camera-frame`: a JPEG file. No base pose comes with it: a position from it is in the robot's own frame.
fn read_camera_frame(path: &std::path::Path) -> Result<CameraFrame> {
    let size =
        std::fs::metadata(path).map_err(|e| anyhow!("{}: cannot read the camera frame: {e}", path.display()))?.len();
    if size > MAX_CAMERA_FRAME_BYTES {
        return Err(anyhow!("{}: the camera frame is larger than {MAX_CAMERA_FRAME_BYTES} bytes", path.display()));
    }
    let data = std::fs::read(path).map_err(|e| anyhow!("{}: cannot read the camera frame: {e}", path.display()))?;
    let frame = CameraFrame { media_type: "image/jpeg".into(), data, base: None };
    if !frame.is_jpeg() {
        return Err(anyhow!("{}: the camera frame is not a JPEG image", path.display()));
    }
    Ok(frame)
}

fn run_recover(args: RecoverArgs) -> Result<()> {
    let scene = read_scene(&args.scene)?;
    let target = OracleFor { scene: &scene, strategy: args.strategy, use_dictionary: !args.no_dictionary, memo: None };
    let mut oracle = choose_oracle(args.oracle, target)?;
    let camera = args.camera_frame.as_deref().map(read_camera_frame).transpose()?;
    let options = RecoverOptions {
        explain: ExplainOptions { use_dictionary: !args.no_dictionary, ..ExplainOptions::default() },
        camera,
        ..RecoverOptions::default()
    };
    let recovered =
        recover(&scene, &args.query, &args.rebuttal, oracle.as_mut(), &options).map_err(|e| anyhow!("{e}"))?;
    if let Some(out) = &args.scene_out {
        let next = recovered.scene.as_ref().unwrap_or(&scene);
        write_scene(&next.file, &args.scene, out)?;
    }
    let report = &recovered.report;
    match args.common.format {
        Format::Json => print_json(report),
        Format::Text => {
            print_explanation(&report.explanation)?;
            let r = &report.recovery;
            let mut out = std::io::stdout().lock();
            writeln!(out, "\n{}", r.explanation)?;
            let case = match r.case {
                RecoveryCase::StateOverwrite => "state overwrite",
                RecoveryCase::ObjectLocalization => "object localization",
                RecoveryCase::None => "none",
            };
            writeln!(out, "\n  recovery:   {case}{}", if r.accepted { "" } else { " (the model is unchanged)" })?;
            for c in &r.state_changes {
                let op = if c.op == ChangeOp::Add { "+" } else { "-" };
                writeln!(out, "  {op} {} ({})", c.literal, c.reason)?;
            }
            if !r.added_instances.is_empty() {
                writeln!(out, "  added:      {}", r.added_instances.join(", "))?;
            }
            if let Some(m) = &r.movement_suggestion {
                writeln!(
                    out,
                    "  movement:   {} [{:.2} m, {:.2} m, {:.0} deg]{}",
                    m.text,
                    m.base_delta[0],
                    m.base_delta[1],
                    m.base_delta[2],
                    if m.verified { ", verified in the twin" } else { "" }
                )?;
            }
            if !r.now_available.is_empty() {
                writeln!(out, "  now available: {}", r.now_available.join(", "))?;
            }
            Ok(())
        }
    }
}

fn run_actions(args: ActionsArgs) -> Result<()> {
    let (grounder, state) = match (&args.scene, &args.domain, &args.problem) {
        (Some(scene), _, _) => {
            let scene = read_scene(scene)?;
            (scene.grounder, scene.state)
        }
        (None, Some(domain_path), Some(problem_path)) => {
            let domain =
                parse_domain(&read_text(domain_path)?).map_err(|e| anyhow!("{}: {e}", domain_path.display()))?;
            let problem =
                parse_problem(&read_text(problem_path)?).map_err(|e| anyhow!("{}: {e}", problem_path.display()))?;
            let grounder = Grounder::with_typed_objects(&domain, &problem.objects)
                .with_context(|| format!("{}", problem_path.display()))?;
            let state =
                grounder.state(&problem.init).with_context(|| format!("{}: in :init", problem_path.display()))?;
            (grounder, state)
        }
        _ => return Err(anyhow!("give --scene FILE, or --domain FILE and --problem FILE")),
    };
    let page = if args.available_only {
        ActionsPage {
            report: ActionsReport { available: grounder.available_actions(&state), blocked: None },
            omitted: None,
        }
    } else {
        let graph = grounder.graph(&state, GraphPage { offset: args.offset, limit: args.limit });
        ActionsPage {
            report: ActionsReport { available: graph.available, blocked: Some(graph.blocked.into_iter().collect()) },
            omitted: (graph.omitted > 0).then_some(graph.omitted),
        }
    };
    match args.common.format {
        Format::Json => print_json(&page),
        Format::Text => {
            let report = &page.report;
            let mut out = std::io::stdout().lock();
            writeln!(out, "Available now ({}):", report.available.len())?;
            for a in &report.available {
                writeln!(out, "  {a}")?;
            }
            if let Some(blocked) = &report.blocked {
                writeln!(out, "Blocked ({}):", blocked.len())?;
                for (a, unmet) in blocked {
                    writeln!(out, "  {a}  needs {}", unmet.join(" "))?;
                }
            }
            if let Some(omitted) = page.omitted {
                writeln!(out, "Left out: {omitted} blocked action(s) (never possible, or beyond --limit/--offset).")?;
            }
            Ok(())
        }
    }
}
