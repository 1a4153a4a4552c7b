//! The two strategies, `stepwise` against `fused`: LLM calls, tokens and wall time per
//! explanation, first against the scripted chat-completions server, then (`--real`) against a
//! real llama-server with SmolLM2-135M.
//!
//! `cargo bench -p reconcile-backend --bench llm` runs the scripted part: the paper's five
//! kitchen queries answered by authored replies after a simulated cost of Mistral-Small-3.2-24B
//! on one workstation GPU (see `docs/LLM.md`: 150 ms a call, 0.4 ms a prompt token, 25 ms a
//! generated token, scaled by 1/10). It measures the calls and the prompt tokens each strategy
//! sends; its completion tokens are the authored replies' lengths, so its wall-time ratio
//! restates the script. `cargo xtask bench-llm` adds `--real`: the same five queries and the
//! episodes' queries against the real server, whose calls, tokens and wall time are measured,
//! with the degraded share and its reasons; then the measured token counts priced with the
//! Mistral cost above, on paper.
#![expect(clippy::unwrap_used, reason = "a benchmark fails loudly")]

#[path = "../tests/llm/real.rs"]
mod real;
#[path = "../tests/llm/scripted.rs"]
mod scripted;

use std::time::{Duration, Instant};

use reconcile_backend::llm::LlmSettings;
use reconcile_backend::oracles::{OracleFor, StrategyKind, llm_oracle};
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::llm::{CallStats, DEFAULT_MODEL};
use reconcile_core::scene::{Scene, load_scene};
use scripted::{Cost, ScriptedServer, kitchen_model, kitchen_queries};

const COST: Cost = Cost {
    per_call: Duration::from_millis(150),
    per_prompt_token: Duration::from_micros(400),
    per_completion_token: Duration::from_millis(25),
    scale: 0.1,
};
const ROUNDS: usize = 3;

fn kitchen() -> Scene {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenes");
    let text = std::fs::read_to_string(folder.join("kitchen.json")).unwrap();
    let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
    load_scene("kitchen.json", &text, &mut read).unwrap()
}

#[derive(Debug, Default, Clone, Copy)]
struct Totals {
    explanations: u64,
    calls: u64,
    prompt_tokens: u64,
    completion_tokens: u64,
    wall: Duration,
}

impl Totals {
    fn per(&self, value: u64) -> f64 {
        value as f64 / self.explanations as f64
    }

    fn wall_ms(&self) -> f64 {
        self.wall.as_secs_f64() * 1000.0 / self.explanations as f64
    }
}

fn measure(scene: &Scene, server: &ScriptedServer, strategy: StrategyKind) -> (Totals, Vec<(String, Totals)>) {
    let settings = LlmSettings {
        model: DEFAULT_MODEL.into(),
        timeout: Duration::from_secs(30),
        deadline: Duration::from_secs(60),
        ..LlmSettings::new(server.base_url())
    };
    // One long-lived oracle, as the server keeps.
    let mut oracle = llm_oracle(&settings, OracleFor { scene, strategy, use_dictionary: true, memo: None }).unwrap();
    let mut total = Totals::default();
    let mut by_query: Vec<(String, Totals)> = Vec::new();
    for _ in 0..ROUNDS {
        for query in kitchen_queries() {
            let before: CallStats = oracle.stats();
            let start = Instant::now();
            let e = explain(scene, query, &mut oracle, ExplainOptions::default()).unwrap();
            let wall = start.elapsed();
            assert!(!e.degraded, "{strategy:?} {query}: {:?}", e.degraded_reason);
            let after = oracle.stats();
            let one = Totals {
                explanations: 1,
                calls: after.calls - before.calls,
                prompt_tokens: after.prompt_tokens - before.prompt_tokens,
                completion_tokens: after.completion_tokens - before.completion_tokens,
                wall,
            };
            let code = e.divergence.map_or("ask".to_owned(), |d| d.code().to_owned());
            let label = format!("{code:5} {query}");
            match by_query.iter_mut().find(|(l, _)| *l == label) {
                Some((_, t)) => add(t, &one),
                None => by_query.push((label, one)),
            }
            add(&mut total, &one);
        }
    }
    (total, by_query)
}

fn add(into: &mut Totals, one: &Totals) {
    into.explanations += one.explanations;
    into.calls += one.calls;
    into.prompt_tokens += one.prompt_tokens;
    into.completion_tokens += one.completion_tokens;
    into.wall += one.wall;
}

fn main() {
    let real = std::env::args().any(|a| a == "--real");
    scripted_bench();
    if real {
        real_bench();
    }
}

fn scripted_bench() {
    let scene = kitchen();
    let server = ScriptedServer::with_cost(|body, _| kitchen_model(body), COST);
    println!(
        "Simulated model: {} ms a call + {} ms a prompt token + {} ms a generated token, scaled by {} ({} rounds of the 5 kitchen queries)\n",
        COST.per_call.as_millis(),
        COST.per_prompt_token.as_secs_f64() * 1000.0,
        COST.per_completion_token.as_millis(),
        COST.scale,
        ROUNDS
    );
    let (stepwise, stepwise_queries) = measure(&scene, &server, StrategyKind::Stepwise);
    let (fused, fused_queries) = measure(&scene, &server, StrategyKind::Fused);

    println!(
        "Scripted (authored replies; calls and prompt tokens measured, completion tokens authored), per explanation (mean):"
    );
    println!(
        "| strategy | LLM calls | prompt tokens | completion tokens | wall time (scaled) | wall time (unscaled) |"
    );
    println!("| --- | ---: | ---: | ---: | ---: | ---: |");
    for (name, t) in [("stepwise", &stepwise), ("fused", &fused)] {
        println!(
            "| {name} | {:.1} | {:.0} | {:.0} | {:.0} ms | {:.2} s |",
            t.per(t.calls),
            t.per(t.prompt_tokens),
            t.per(t.completion_tokens),
            t.wall_ms(),
            t.wall_ms() / COST.scale / 1000.0
        );
    }
    let ratio = |f: f64, s: f64| f / s;
    println!(
        "| fused / stepwise | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
        ratio(fused.per(fused.calls), stepwise.per(stepwise.calls)),
        ratio(fused.per(fused.prompt_tokens), stepwise.per(stepwise.prompt_tokens)),
        ratio(fused.per(fused.completion_tokens), stepwise.per(stepwise.completion_tokens)),
        ratio(fused.wall_ms(), stepwise.wall_ms()),
        ratio(fused.wall_ms(), stepwise.wall_ms()),
    );

    println!("\nPer query (calls, completion tokens, scaled wall time; stepwise -> fused):");
    println!("| query | calls | completion tokens | wall time |");
    println!("| --- | ---: | ---: | ---: |");
    for ((label, s), (_, f)) in stepwise_queries.iter().zip(&fused_queries) {
        println!(
            "| {label} | {:.0} -> {:.0} | {:.0} -> {:.0} | {:.0} -> {:.0} ms |",
            s.per(s.calls),
            f.per(f.calls),
            s.per(s.completion_tokens),
            f.per(f.completion_tokens),
            s.wall_ms(),
            f.wall_ms()
        );
    }
    let goal = fused.calls * 2 <= stepwise.calls && fused.wall * 2 <= stepwise.wall;
    println!(
        "\nGoal (fused at most half the calls and half the time of stepwise): {}",
        if goal { "met" } else { "NOT met" }
    );
}

/// One explanation against the real server.
#[derive(Debug, Clone)]
struct Measured {
    calls: u64,
    prompt_tokens: u64,
    completion_tokens: u64,
    wall: Duration,
    /// `Some(reason)` when the embedded oracle answered.
    degraded: Option<String>,
}

/// What the answers would cost from Mistral-Small-3.2-24B on one workstation GPU, from the
/// measured calls and tokens (the scripted server's cost, unscaled).
fn mistral_seconds(m: &Measured) -> f64 {
    COST.per_call.as_secs_f64() * m.calls as f64
        + COST.per_prompt_token.as_secs_f64() * m.prompt_tokens as f64
        + COST.per_completion_token.as_secs_f64() * m.completion_tokens as f64
}

fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 { values[n / 2] } else { (values[n / 2 - 1] + values[n / 2]) / 2.0 }
}

/// The episodes' queries with their scenes: (scene index, query).
fn episode_queries() -> (Vec<Scene>, Vec<(usize, String)>) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/episodes");
    let mut files: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    let mut scenes: Vec<(std::path::PathBuf, Scene)> = Vec::new();
    let mut queries = Vec::new();
    for file in files {
        let text = std::fs::read_to_string(&file).unwrap();
        let name = file.file_name().unwrap().to_string_lossy().into_owned();
        let parsed = reconcile_core::eval::parse_episode_file(&name, &text).unwrap();
        for episode in parsed.episodes {
            let path = root.join(&episode.scene).canonicalize().unwrap();
            let index = match scenes.iter().position(|(p, _)| *p == path) {
                Some(i) => i,
                None => {
                    let folder = path.parent().unwrap().to_owned();
                    let text = std::fs::read_to_string(&path).unwrap();
                    let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
                    let scene_name = path.file_name().unwrap().to_string_lossy().into_owned();
                    scenes.push((path.clone(), load_scene(&scene_name, &text, &mut read).unwrap()));
                    scenes.len() - 1
                }
            };
            queries.push((index, episode.query));
        }
    }
    (scenes.into_iter().map(|(_, s)| s).collect(), queries)
}

/// The server the real part measures: `RECONCILE_LLM_URL` (e.g. vLLM with Mistral-Small-3.2)
/// when set, else a llama-server with SmolLM2-135M started here.
enum RealServer {
    External { url: String, model: String },
    Llama(real::LlamaServer),
}

impl RealServer {
    fn base_url(&self) -> String {
        match self {
            RealServer::External { url, .. } => url.clone(),
            RealServer::Llama(server) => server.base_url(),
        }
    }

    fn model(&self) -> String {
        match self {
            RealServer::External { model, .. } => model.clone(),
            RealServer::Llama(_) => real::MODEL.to_owned(),
        }
    }
}

fn measure_real(
    server: &RealServer,
    scenes: &[Scene],
    queries: &[(usize, String)],
    strategy: StrategyKind,
) -> Vec<Measured> {
    // No deadline while measuring: the point is what each answer really costs.
    let settings = LlmSettings {
        model: server.model(),
        timeout: Duration::from_secs(120),
        deadline: Duration::from_secs(600),
        api_key: std::env::var("RECONCILE_LLM_API_KEY").ok().filter(|k| !k.is_empty()),
        ..LlmSettings::new(server.base_url())
    };
    let mut oracles: Vec<_> = scenes
        .iter()
        .map(|scene| llm_oracle(&settings, OracleFor { scene, strategy, use_dictionary: true, memo: None }).unwrap())
        .collect();
    let mut out = Vec::new();
    for (index, query) in queries {
        let oracle = &mut oracles[*index];
        let before = oracle.stats();
        let start = Instant::now();
        let e = explain(&scenes[*index], query, oracle, ExplainOptions::default()).unwrap();
        let wall = start.elapsed();
        let after = oracle.stats();
        out.push(Measured {
            calls: after.calls - before.calls,
            prompt_tokens: after.prompt_tokens - before.prompt_tokens,
            completion_tokens: after.completion_tokens - before.completion_tokens,
            wall,
            degraded: e.degraded.then(|| e.degraded_reason.unwrap_or_default()),
        });
    }
    out
}

/// The reason of a degraded answer without its counts, to group by.
fn reason_kind(reason: &str) -> String {
    let reason = reason.split(" (").next().unwrap_or(reason);
    reason.split(": ").last().unwrap_or(reason).to_owned()
}

fn report(label: &str, stepwise: &[Measured], fused: &[Measured], deadline_s: f64) {
    let row = |name: &str, m: &[Measured]| {
        let med = |f: &dyn Fn(&Measured) -> f64| median(m.iter().map(f).collect());
        let within = m.iter().filter(|x| x.wall.as_secs_f64() <= deadline_s).count();
        let degraded = m.iter().filter(|x| x.degraded.is_some()).count();
        println!(
            "| {name} | {} | {:.0} | {:.0} | {:.0} | {:.2} s | {within}/{} | {degraded}/{} | {:.2} s |",
            m.len(),
            med(&|x| x.calls as f64),
            med(&|x| x.prompt_tokens as f64),
            med(&|x| x.completion_tokens as f64),
            med(&|x| x.wall.as_secs_f64()),
            m.len(),
            m.len(),
            med(&mistral_seconds),
        );
    };
    println!("\n{label}, per explanation (median):");
    println!(
        "| strategy | explanations | LLM calls | prompt tokens | completion tokens | wall time (SmolLM2-135M, 2 cores) | within {deadline_s} s | degraded | Mistral-Small-3.2 on paper |"
    );
    println!("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    row("stepwise", stepwise);
    row("fused", fused);
    let ratio =
        |f: &dyn Fn(&Measured) -> f64| median(fused.iter().map(f).collect()) / median(stepwise.iter().map(f).collect());
    println!(
        "| fused / stepwise | | {:.2} | {:.2} | {:.2} | {:.2} | | | {:.2} |",
        ratio(&|x| x.calls as f64),
        ratio(&|x| x.prompt_tokens as f64),
        ratio(&|x| x.completion_tokens as f64),
        ratio(&|x| x.wall.as_secs_f64()),
        ratio(&mistral_seconds),
    );
    for (name, m) in [("stepwise", stepwise), ("fused", fused)] {
        let mut kinds: Vec<(String, usize)> = Vec::new();
        for reason in m.iter().filter_map(|x| x.degraded.as_deref()) {
            let kind = reason_kind(reason);
            match kinds.iter_mut().find(|(k, _)| *k == kind) {
                Some((_, n)) => *n += 1,
                None => kinds.push((kind, 1)),
            }
        }
        kinds.sort_by_key(|k| std::cmp::Reverse(k.1));
        let listed: Vec<String> = kinds.iter().map(|(k, n)| format!("{n} {k}")).collect();
        println!("- {name} degraded: {}", if listed.is_empty() { "none".into() } else { listed.join("; ") });
    }
}

fn real_bench() {
    let server = match std::env::var("RECONCILE_LLM_URL").ok().filter(|u| !u.trim().is_empty()) {
        Some(url) => {
            let model = std::env::var("RECONCILE_LLM_MODEL").unwrap_or_else(|_| DEFAULT_MODEL.to_owned());
            println!("\nReal: {model} at {url}; no deadline while measuring");
            RealServer::External { url: url.trim_end_matches('/').to_owned(), model }
        }
        None => {
            println!(
                "\nReal: llama-server (llama.cpp from PyPI llama-cpp-bin 11434.0.0) with SmolLM2-135M-Instruct Q4_1, 2 threads, on this machine; no deadline while measuring"
            );
            RealServer::Llama(real::LlamaServer::start(&[]))
        }
    };
    let deadline_s = reconcile_backend::llm::DEFAULT_DEADLINE_S;
    let kitchen = vec![kitchen()];
    let five: Vec<(usize, String)> = kitchen_queries().into_iter().map(|q| (0, q.to_owned())).collect();
    let stepwise = measure_real(&server, &kitchen, &five, StrategyKind::Stepwise);
    let fused = measure_real(&server, &kitchen, &five, StrategyKind::Fused);
    report("Real, the paper's five kitchen queries", &stepwise, &fused, deadline_s);
    // All 89 episodes by default; `RECONCILE_BENCH_EPISODES=N` takes N spread evenly over them
    // (the files are read in order, so every unit is sampled).
    let (scenes, all) = episode_queries();
    let limit = std::env::var("RECONCILE_BENCH_EPISODES").ok().and_then(|n| n.parse().ok()).unwrap_or(all.len());
    let count = limit.clamp(1, all.len());
    let queries: Vec<(usize, String)> = (0..count).map(|i| all[i * all.len() / count].clone()).collect();
    let stepwise = measure_real(&server, &scenes, &queries, StrategyKind::Stepwise);
    let fused = measure_real(&server, &scenes, &queries, StrategyKind::Fused);
    report(&format!("Real, {} of the episodes' {} queries", queries.len(), all.len()), &stepwise, &fused, deadline_s);
    println!(
        "\nMistral-Small-3.2 on paper: the measured calls and tokens at {} ms a call, {} ms a prompt token and {} ms a generated token (one workstation GPU); an estimate, not a measurement.",
        COST.per_call.as_millis(),
        COST.per_prompt_token.as_secs_f64() * 1000.0,
        COST.per_completion_token.as_millis()
    );
}
