//! The two strategies against the scripted chat-completions server with a simulated model's
//! cost per call: LLM calls, tokens and wall time per explanation on the paper's five kitchen
//! queries, `stepwise` against `fused`, in one run.
//!
//! `cargo bench -p reconcile-backend --bench llm`. The simulated cost is that of
//! Mistral-Small-3.2-24B on one workstation GPU (see `docs/LLM.md`): 150 ms a call, 0.4 ms a
//! prompt token, 25 ms a generated token, all scaled by 1/10 to keep the run short.
#![allow(clippy::unwrap_used, clippy::expect_used, reason = "a benchmark fails loudly")]

#[path = "../tests/llm/scripted.rs"]
mod scripted;

use std::time::{Duration, Instant};

use reconcile_backend::llm::LlmSettings;
use reconcile_backend::oracles::{OracleFor, StrategyKind, llm_oracle};
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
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
        base_url: server.base_url(),
        model: DEFAULT_MODEL.into(),
        api_key: None,
        timeout: Duration::from_secs(30),
    };
    // One long-lived oracle, as the server keeps.
    let mut oracle = llm_oracle(&settings, OracleFor { scene, strategy, use_dictionary: true }).unwrap();
    let mut total = Totals::default();
    let mut by_query: Vec<(String, Totals)> = Vec::new();
    for _ in 0..ROUNDS {
        for query in kitchen_queries() {
            let before: CallStats = oracle.stats();
            let start = Instant::now();
            let e = explain(scene, query, &mut oracle, ExplainOptions::default()).unwrap();
            let wall = start.elapsed();
            assert!(!e.degraded, "{strategy:?} {query}: {:?}", e.degraded_reason);
            let expected = explain(scene, query, &mut LexicalOracle::new(), ExplainOptions::default()).unwrap();
            assert_eq!(
                (e.divergence, &e.object_class, &e.action),
                (expected.divergence, &expected.object_class, &expected.action)
            );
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

    println!("Per explanation (mean):");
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
