//! `reconcile eval`: runs a folder of episodes (the paper's experiments B1 and B2) through the
//! robot's pipeline or the naive baseline, judges every answer, and reports accuracy per unit as
//! a table, JSON, CSV and a bar chart. The judging and aggregation are the core's
//! (`reconcile_core::eval`); this shell reads files, calls language models and draws.

use crate::files::{read_scene, read_text};
use anyhow::{Context, Result, anyhow, bail};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use reconcile_backend::llm::{HttpTransport, LlmSettings};
use reconcile_backend::oracles::{OracleFor, OracleKind, StrategyKind, choose_oracle};
use reconcile_core::eval::{
    Answer, ChatPrompt, Difference, Episode, EvalReport, RunRecord, RunSetup, aggregate, judge, judge_prompt,
    naive_prompt, parse_episode_file, parse_judge, parse_naive, units_csv,
};
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::llm::{AnswerMemo, FallbackCause};
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::Scene;
use std::collections::BTreeMap;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

/// The sampling temperature of every language-model call of the harness.
const TEMPERATURE: f64 = reconcile_core::llm::TEMPERATURE;

#[derive(Debug, Args)]
pub struct EvalArgs {
    /// The folder of episode files (`reconcile-episodes/1`, see assets/episodes/README.md).
    #[arg(long)]
    episodes: PathBuf,
    /// How often every episode runs.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u32).range(1..=100))]
    runs: u32,
    /// The semantic matcher: `llm` when RECONCILE_LLM_URL is set, else `lexical`.
    #[arg(long, value_enum)]
    oracle: Option<OracleKind>,
    /// How the language model is asked: `fused` (one question per explanation) or `stepwise`
    /// (the paper's one call per step).
    #[arg(long, value_enum)]
    strategy: Option<StrategyKind>,
    /// Do not use the scenes' dictionaries of uncommon symbols (experiment B2's ablation).
    #[arg(long)]
    no_dictionary: bool,
    /// Answer with a baseline instead of the robot's pipeline.
    #[arg(long, value_enum)]
    baseline: Option<Baseline>,
    /// Also label every answer by a language model as judge (needs RECONCILE_LLM_URL).
    #[arg(long, value_enum)]
    judge: Option<JudgeKind>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = EvalFormat::Text)]
    format: EvalFormat,
    /// Write results.json, results.csv, runs.csv and accuracy.svg/.png to this folder.
    #[arg(long)]
    out: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Baseline {
    /// A language model without the robot's models (experiment B1's ablation).
    Naive,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum JudgeKind {
    /// The language model of RECONCILE_LLM_URL, prompted with the paper's criteria.
    Llm,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum EvalFormat {
    /// A table for a person.
    Text,
    /// The contract's JSON object.
    Json,
}

/// An episode with the unit of its file and the scene it runs in.
struct Loaded {
    episode: Episode,
    unit: String,
    scene: usize,
}

/// A scene, loaded once, by its canonical path.
type LoadedScene = (PathBuf, Scene);

/// Runs `reconcile eval`.
pub fn run(args: EvalArgs) -> Result<()> {
    let (episodes, scenes) = load_episodes(&args.episodes)?;
    let needs_model = args.baseline.is_some() || args.judge.is_some();
    let llm = if needs_model { Some(ChatClient::from_env()?) } else { None };
    let oracle_kind = args.oracle.unwrap_or(if env_url().is_some() { OracleKind::Llm } else { OracleKind::Lexical });
    let runs = args.runs as usize;
    let use_dictionary = !args.no_dictionary;
    let system = match (args.baseline, oracle_kind) {
        (Some(Baseline::Naive), _) => format!("naive {}", llm.as_ref().map_or("llm", |c| c.model.as_str())),
        (None, OracleKind::Lexical) => "reconcile (lexical)".to_owned(),
        (None, OracleKind::Llm) => "reconcile (llm)".to_owned(),
    };
    let system = match (args.baseline, args.strategy, oracle_kind) {
        (None, Some(StrategyKind::Stepwise), OracleKind::Llm) => format!("{system}, stepwise"),
        (None, _, OracleKind::Llm) => format!("{system}, fused"),
        _ => system,
    };
    let strategy = args.strategy.unwrap_or_default();
    let deterministic = args.baseline.is_none() && oracle_kind == OracleKind::Lexical;

    let progress = progress_bar((episodes.len() * runs) as u64);
    let mut records = Vec::new();
    for run in 1..=runs {
        // One oracle a scene and run, long-lived as in the server.
        let mut oracles: std::collections::HashMap<usize, Box<dyn reconcile_core::oracle::Oracle + Send>> =
            std::collections::HashMap::new();
        // One memo a run, as one a server: a recovery's query was read for the person's turn
        // before it. Runs do not share it, so that each run asks the model afresh.
        let memo = AnswerMemo::shared();
        for loaded in &episodes {
            progress.set_message(loaded.episode.id.clone());
            let scene = &scenes[loaded.scene].1;
            let oracle = match oracles.entry(loaded.scene) {
                std::collections::hash_map::Entry::Occupied(o) => o.into_mut(),
                std::collections::hash_map::Entry::Vacant(v) => v.insert(choose_oracle(
                    args.oracle,
                    OracleFor { scene, strategy, use_dictionary, memo: Some(&memo) },
                )?),
            };
            let (answer, failure) = match (args.baseline, &llm) {
                (Some(Baseline::Naive), Some(client)) => naive_answer(client, scene, &loaded.episode),
                _ => (pipeline_answer(scene, &loaded.episode, oracle.as_mut(), use_dictionary)?, None),
            };
            // A reply that never came or did not parse is wrong for that reason alone.
            let differences = match failure {
                Some(why) => vec![Difference { field: "reply".into(), expected: "an answer".into(), actual: why }],
                None => judge(&loaded.episode.expected, &answer).differences,
            };
            let judge_label = match (args.judge, &llm) {
                (Some(JudgeKind::Llm), Some(client)) => {
                    client.chat(&judge_prompt(&loaded.episode, &answer.text)).ok().and_then(|a| parse_judge(&a).ok())
                }
                _ => None,
            };
            records.push(RunRecord {
                episode: loaded.episode.id.clone(),
                unit: loaded.unit.clone(),
                run,
                correct: differences.is_empty(),
                differences,
                judge_label,
                degraded: answer.degraded,
                fallback: answer.degraded.then(|| {
                    answer.degraded_reason.as_deref().map_or("unknown", |r| FallbackCause::of(r).name()).to_owned()
                }),
                reply: answer.text,
            });
            progress.inc(1);
        }
    }
    progress.finish_and_clear();

    let report =
        aggregate(episodes.len(), runs, &records, &RunSetup { system, dictionary: use_dictionary, deterministic });
    if let Some(out) = &args.out {
        write_outputs(out, &report, &records)?;
    }
    match args.format {
        EvalFormat::Json => {
            let mut out = std::io::stdout().lock();
            serde_json::to_writer_pretty(&mut out, &report)?;
            writeln!(out)?;
        }
        EvalFormat::Text => print_table(&report)?,
    }
    Ok(())
}

fn env_url() -> Option<String> {
    std::env::var("RECONCILE_LLM_URL").ok().filter(|u| !u.trim().is_empty())
}

fn progress_bar(total: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} episodes run  {msg}") {
        bar.set_style(style);
    }
    bar
}

/// Reads every `*.json` file directly in the folder as an episode file, and the scenes they
/// name (each once). Episode ids are unique over the folder.
fn load_episodes(folder: &Path) -> Result<(Vec<Loaded>, Vec<LoadedScene>)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(folder)
        .with_context(|| format!("cannot read the episode folder `{}`", folder.display()))?
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    if files.is_empty() {
        bail!("`{}` holds no episode files (*.json)", folder.display());
    }
    let mut episodes = Vec::new();
    let mut scenes: Vec<LoadedScene> = Vec::new();
    let mut first_seen: BTreeMap<String, String> = BTreeMap::new();
    for path in files {
        let name = path.display().to_string();
        let file = parse_episode_file(&name, &read_text(&path)?)?;
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        for episode in file.episodes {
            if let Some(first) = first_seen.insert(episode.id.clone(), name.clone()) {
                bail!("episode id `{}` is used twice (in {first} and {name})", episode.id);
            }
            let scene_path = base.join(&episode.scene);
            let key = scene_path.canonicalize().unwrap_or_else(|_| scene_path.clone());
            let scene = match scenes.iter().position(|(p, _)| *p == key) {
                Some(i) => i,
                None => {
                    let scene = read_scene(&scene_path)
                        .with_context(|| format!("{name}: episode `{}`: its scene", episode.id))?;
                    scenes.push((key, scene));
                    scenes.len() - 1
                }
            };
            episodes.push(Loaded { episode, unit: file.unit.clone(), scene });
        }
    }
    Ok((episodes, scenes))
}

/// The robot's own answer: the explanation, and the recovery when the person rebuts.
fn pipeline_answer(
    scene: &Scene,
    episode: &Episode,
    oracle: &mut dyn reconcile_core::oracle::Oracle,
    use_dictionary: bool,
) -> Result<Answer> {
    let explain_options = ExplainOptions { use_dictionary, ..ExplainOptions::default() };
    let failed = |e: &dyn std::fmt::Display| anyhow!("episode `{}`: {e}", episode.id);
    Ok(match &episode.rebuttal {
        None => {
            let explanation = explain(scene, &episode.query, oracle, explain_options).map_err(|e| failed(&e))?;
            Answer::from_pipeline(&explanation, None)
        }
        Some(rebuttal) => {
            // As in a conversation: the person's question is answered first (its own answer,
            // with its own deadline), then they rebut. The recovery explains the query again,
            // from the run's memo when the model answered it the first time.
            explain(scene, &episode.query, oracle, explain_options).map_err(|e| failed(&e))?;
            let options = RecoverOptions { explain: explain_options, ..RecoverOptions::default() };
            let recovered = recover(scene, &episode.query, rebuttal, oracle, &options).map_err(|e| failed(&e))?;
            Answer::from_pipeline(&recovered.report.explanation, Some(&recovered.report.recovery))
        }
    })
}

/// The naive baseline's answer; a failed call or an unreadable reply is an answer that is
/// wrong, with the reason.
fn naive_answer(client: &ChatClient, scene: &Scene, episode: &Episode) -> (Answer, Option<String>) {
    let unanswered = |why: String| {
        let answer = Answer { text: String::new(), names_symbols: false, ..Answer::default() };
        (answer, Some(why))
    };
    match client.chat(&naive_prompt(scene, episode)) {
        Err(e) => unanswered(format!("the model failed: {e}")),
        Ok(text) => match parse_naive(&text) {
            Ok(answer) => (answer, None),
            Err(e) => unanswered(format!("unreadable reply: {e}")),
        },
    }
}

/// The language model for the naive baseline and the judge: the backend's chat-completions
/// transport (docs/CONTRACT.md section 4), asked free-text questions.
struct ChatClient {
    model: String,
    transport: std::cell::RefCell<HttpTransport>,
}

impl ChatClient {
    fn from_env() -> Result<ChatClient> {
        let Some(settings) = LlmSettings::from_env()? else {
            bail!(
                "--baseline naive and --judge llm need a language model: set RECONCILE_LLM_URL to an OpenAI-compatible server (e.g. http://127.0.0.1:8000/v1)"
            );
        };
        let transport = HttpTransport::new(&settings)?;
        Ok(ChatClient { model: settings.model.clone(), transport: std::cell::RefCell::new(transport) })
    }

    /// One chat completion; the answer's text, or why there is none.
    fn chat(&self, prompt: &ChatPrompt) -> Result<String> {
        let mut messages = Vec::new();
        if !prompt.system.is_empty() {
            messages.push(serde_json::json!({"role": "system", "content": prompt.system}));
        }
        messages.push(serde_json::json!({"role": "user", "content": prompt.user}));
        let body = serde_json::json!({"model": self.model, "messages": messages, "temperature": TEMPERATURE});
        let text = self.transport.borrow_mut().post_json(&body).map_err(|e| anyhow!("{e}"))?;
        let value: serde_json::Value =
            serde_json::from_str(&text).context("the language-model server's answer is not JSON")?;
        value["choices"][0]["message"]["content"]
            .as_str()
            .map(str::to_owned)
            .ok_or_else(|| anyhow!("the language-model server's answer has no message content"))
    }
}

/// The fallbacks of a run by cause, per unit: which of the deadline, an unreachable server, an
/// answer that named what it was not offered or read what the person did not write, or an answer
/// that was not the schema's JSON, made the embedded matcher answer.
fn print_fallbacks(out: &mut impl Write, report: &EvalReport) -> Result<()> {
    let mut causes: Vec<String> = FallbackCause::ALL.iter().map(|c| c.name().to_owned()).collect();
    for s in report.units.values() {
        causes.extend(s.fallbacks.keys().filter(|k| !causes.contains(k)).cloned().collect::<Vec<_>>());
    }
    writeln!(out, "\nFell back, by cause:")?;
    write!(out, "{:<22}", "unit")?;
    for c in &causes {
        write!(out, " {c:>11}")?;
    }
    writeln!(out)?;
    let overall = ("overall".to_owned(), report.overall.clone());
    for (unit, s) in report.units.iter().map(|(u, s)| (u.clone(), s.clone())).chain(std::iter::once(overall)) {
        write!(out, "{unit:<22}")?;
        for c in &causes {
            write!(out, " {:>11}", s.fallbacks.get(c).copied().unwrap_or(0))?;
        }
        writeln!(out)?;
    }
    writeln!(
        out,
        "(deadline: the answer's deadline passed; unreachable: no server, no connection or an HTTP error; \
         ungrounded: a phrase not in the person's text or a symbol not offered; invalid: not the schema's JSON)"
    )?;
    Ok(())
}

fn print_table(report: &EvalReport) -> Result<()> {
    let mut out = std::io::stdout().lock();
    writeln!(
        out,
        "{} episodes, {} run{} each, answered by {}{}",
        report.episodes,
        report.runs,
        if report.runs == 1 { "" } else { "s" },
        report.system,
        if report.dictionary { "" } else { ", without the dictionaries" }
    )?;
    if report.deterministic {
        writeln!(out, "(the embedded oracle is deterministic: every run gives the same answers)")?;
    } else {
        writeln!(out, "(a language model answers: runs may differ)")?;
    }
    writeln!(out)?;
    let judged = report.judge.is_some();
    // Only a run in which some answer fell back shows how many did, per unit.
    let fell_back = report.overall.degraded > 0;
    writeln!(
        out,
        "{:<22} {:>8} {:>6} {:>8} {:>9}{}{}",
        "unit",
        "episodes",
        "n",
        "correct",
        "accuracy",
        if fell_back { "  embedded" } else { "" },
        if judged { "  model judge" } else { "" }
    )?;
    let overall = ("overall".to_owned(), report.overall.clone());
    for (unit, s) in report.units.iter().map(|(u, s)| (u.clone(), s.clone())).chain(std::iter::once(overall)) {
        let embedded = if fell_back { format!("  {:>8}", s.degraded) } else { String::new() };
        let judge = s.judge_accuracy.map(|a| format!("  {:>10.1}%", a * 100.0)).unwrap_or_default();
        writeln!(
            out,
            "{unit:<22} {:>8} {:>6} {:>8} {:>8.1}%{embedded}{judge}",
            s.episodes,
            s.n,
            s.correct,
            s.accuracy * 100.0
        )?;
    }
    if fell_back {
        writeln!(out, "(\"embedded\": answers the embedded matcher gave because the configured oracle failed)")?;
        print_fallbacks(&mut out, report)?;
    }
    if let Some(j) = &report.judge {
        let kappa = j.kappa.map_or("undefined".to_owned(), |k| format!("{k:.2}"));
        writeln!(
            out,
            "\nStructured vs model judge: {} labelled ({} unparsed), agreement {:.1}%, Cohen's kappa {kappa}",
            j.labelled,
            j.unparsed,
            j.agreement * 100.0
        )?;
    }
    if !report.failures.is_empty() {
        writeln!(out, "\nFailures ({}):", report.failures.len())?;
        for f in &report.failures {
            let what: Vec<String> = f
                .differences
                .iter()
                .map(|d| format!("{}: expected {}, got {}", d.field, d.expected, d.actual))
                .collect();
            writeln!(out, "  {} (run {}): {}", f.episode, f.run, what.join("; "))?;
        }
    }
    Ok(())
}

fn write_outputs(folder: &Path, report: &EvalReport, records: &[RunRecord]) -> Result<()> {
    std::fs::create_dir_all(folder).with_context(|| format!("cannot create `{}`", folder.display()))?;
    let write = |name: &str, bytes: &[u8]| -> Result<()> {
        let path = folder.join(name);
        std::fs::write(&path, bytes).with_context(|| format!("cannot write `{}`", path.display()))
    };
    write("results.json", format!("{}\n", serde_json::to_string_pretty(report)?).as_bytes())?;
    write("results.csv", units_csv(report).as_bytes())?;
    write("runs.csv", runs_csv(records).as_bytes())?;
    chart::draw(report, &folder.join("accuracy.svg"), &folder.join("accuracy.png"))
}

/// Every judged answer, for labelling by a person (a column to fill in) and for kappa.
fn runs_csv(records: &[RunRecord]) -> String {
    let field = |t: &str| format!("\"{}\"", t.replace('"', "\"\""));
    let mut out = String::from("episode,unit,run,structured,model_judge,person,differences,reply\n");
    for r in records {
        let differences: Vec<String> =
            r.differences.iter().map(|d| format!("{}: expected {}, got {}", d.field, d.expected, d.actual)).collect();
        out.push_str(&format!(
            "{},{},{},{},{},,{},{}\n",
            field(&r.episode),
            field(&r.unit),
            r.run,
            r.correct,
            r.judge_label.map_or(String::new(), |l| l.to_string()),
            field(&differences.join("; ")),
            field(&r.reply)
        ));
    }
    out
}

/// The accuracy-per-unit bar chart, like the paper's Fig. 9, drawn with `plotters` to SVG and
/// PNG. Text uses DejaVu Sans, embedded in the binary, so no system font library is needed.
mod chart {
    use anyhow::{Result, anyhow};
    use plotters::coord::Shift;
    use plotters::prelude::*;
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    use plotters::style::{FontStyle, register_font};
    use reconcile_core::eval::EvalReport;
    use std::path::Path;
    use std::sync::Once;

    const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
    const SIZE: (u32, u32) = (1100, 520);
    /// One colour a unit, in the order of the paper's divergences.
    const COLOURS: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(127, 127, 127),
    ];

    fn font() {
        static REGISTER: Once = Once::new();
        REGISTER.call_once(|| {
            // The font is compiled in; should it not register, text is left out and the bars stay.
            let _ = register_font("sans-serif", FontStyle::Normal, FONT);
        });
    }

    pub fn draw(report: &EvalReport, svg: &Path, png: &Path) -> Result<()> {
        font();
        {
            let root = SVGBackend::new(svg, SIZE).into_drawing_area();
            plot(report, &root).map_err(|e| anyhow!("cannot draw `{}`: {e}", svg.display()))?;
            root.present().map_err(|e| anyhow!("cannot write `{}`: {e}", svg.display()))?;
        }
        let root = BitMapBackend::new(png, SIZE).into_drawing_area();
        plot(report, &root).map_err(|e| anyhow!("cannot draw `{}`: {e}", png.display()))?;
        root.present().map_err(|e| anyhow!("cannot write `{}`: {e}", png.display()))?;
        Ok(())
    }

    fn plot<DB: DrawingBackend>(report: &EvalReport, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let units: Vec<(&String, f64)> = report.units.iter().map(|(u, s)| (u, s.accuracy * 100.0)).collect();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let caption = format!(
            "Accuracy per unit: {}{} ({} episodes x {} runs)",
            report.system,
            if report.dictionary { "" } else { ", no dictionary" },
            report.episodes,
            report.runs
        );
        let mut chart = ChartBuilder::on(root)
            .caption(caption, ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(70)
            .y_label_area_size(56)
            .build_cartesian_2d((0..units.len().saturating_sub(1)).into_segmented(), 0.0..105.0)
            .map_err(|e| e.to_string())?;
        let names: Vec<String> = units.iter().map(|(u, _)| u.replace('_', " ")).collect();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .light_line_style(RGBColor(235, 235, 235))
            .y_labels(11)
            .y_desc("accuracy (%)")
            .x_labels(units.len())
            .x_label_formatter(&|x| match x {
                SegmentValue::CenterOf(i) => names.get(*i).cloned().unwrap_or_default(),
                _ => String::new(),
            })
            .x_label_style(("sans-serif", 13))
            .y_label_style(("sans-serif", 13))
            .draw()
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(units.iter().enumerate().map(|(i, (_, accuracy))| {
                let colour = COLOURS[i % COLOURS.len()];
                let mut bar = Rectangle::new(
                    [(SegmentValue::Exact(i), 0.0), (SegmentValue::Exact(i + 1), *accuracy)],
                    colour.filled(),
                );
                bar.set_margin(0, 0, 12, 12);
                bar
            }))
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(units.iter().enumerate().map(|(i, (_, accuracy))| {
                Text::new(
                    format!("{accuracy:.1}"),
                    (SegmentValue::CenterOf(i), (accuracy + 1.0).min(101.0)),
                    ("sans-serif", 14).into_font().color(&BLACK).pos(Pos::new(HPos::Center, VPos::Bottom)),
                )
            }))
            .map_err(|e| e.to_string())?;
        Ok(())
    }
}
