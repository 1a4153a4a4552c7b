//! Criterion benchmarks of grounding by joins on the generated household problem
//! (`reconcile_core::alfred`: 20 schemas of up to 5 typed parameters, `:adl`): the applicable
//! actions at 250 objects and their growth from 50 to 1000, a page of blocked actions, the
//! kitchen's whole graph, explanations on the household scene, and enabling plans.
//!
//! `cargo bench -p reconcile-core --bench grounding`; the medians are in the README.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use reconcile_core::alfred;
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::graph::relaxed::RelaxedBound;
use reconcile_core::graph::{GraphPage, Grounder, State};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::pddl::{parse_domain, parse_problem};
use reconcile_core::plan::enabling_plan;
use reconcile_core::scene::{Scene, build_scene, load_scene};
use std::hint::black_box;

/// The household problem of that size (seed 7), as a grounder and its initial state.
fn household(objects: usize) -> (Grounder, State) {
    let domain = parse_domain(alfred::DOMAIN).unwrap_or_else(|e| panic!("the household domain parses: {e}"));
    let problem = parse_problem(&alfred::problem(objects, 7)).unwrap_or_else(|e| panic!("the problem parses: {e}"));
    let grounder = Grounder::with_typed_objects(&domain, &problem.objects).unwrap_or_else(|e| panic!("{e}"));
    let state = grounder.state(&problem.init).unwrap_or_else(|e| panic!("{e}"));
    (grounder, state)
}

fn household_scene(objects: usize) -> Scene {
    build_scene("household.json", alfred::scene(objects, 7), &mut |f: &str| Err(format!("no file {f}")))
        .unwrap_or_else(|e| panic!("the household scene loads: {e}"))
}

fn kitchen() -> Scene {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenes");
    let text = std::fs::read_to_string(folder.join("kitchen.json")).unwrap_or_else(|e| panic!("{e}"));
    let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
    load_scene("kitchen.json", &text, &mut read).unwrap_or_else(|e| panic!("{e}"))
}

fn applicable(c: &mut Criterion) {
    let mut group = c.benchmark_group("applicable_actions");
    for objects in [50, 100, 250, 500, 1000] {
        let (grounder, state) = household(objects);
        group.bench_with_input(BenchmarkId::from_parameter(objects), &(grounder, state), |b, (g, s)| {
            b.iter(|| black_box(g.available_actions(s)))
        });
    }
    group.finish();
}

fn blocked_page(c: &mut Criterion) {
    let mut group = c.benchmark_group("blocked_page");
    let (grounder, state) = household(250);
    for limit in [100, 1000] {
        group.bench_with_input(BenchmarkId::new("household-250", limit), &limit, |b, &limit| {
            b.iter(|| black_box(grounder.graph(&state, GraphPage { offset: 0, limit })))
        });
    }
    group.finish();
}

fn kitchen_graph(c: &mut Criterion) {
    let scene = kitchen();
    c.bench_function("full_graph/kitchen", |b| b.iter(|| black_box(scene.grounder.full_graph(&scene.state))));
}

/// Explanations on the household scene of 250 objects: an available action (FD), a blocked
/// one made possible in one step, a question back among many instances, and a blocked one
/// that nothing makes possible within three steps (the relaxed lower bound proves it before
/// any search).
const QUERIES: &[(&str, &str)] = &[
    ("FD", "Why can't you pick up the mug?"),
    ("D_SA-done", "Why can't you rinse the kettle?"),
    ("ask", "Why can't you slice the apple?"),
    ("D_SA-none-within-3", "Why can't you fill the kettle?"),
];

fn explain_household(c: &mut Criterion) {
    let mut group = c.benchmark_group("explain_household");
    let scene = household_scene(250);
    for (label, query) in QUERIES {
        let mut oracle = LexicalOracle::new();
        group.bench_with_input(BenchmarkId::new(*label, 250), &scene, |b, scene| {
            b.iter(|| black_box(explain(scene, black_box(query), &mut oracle, ExplainOptions::default())))
        });
    }
    group.finish();
}

/// Enabling plans on the household of 250 objects: the hard case of [`explain_household`]
/// without the rest of the pipeline (filling the kettle, for which no plan of three steps
/// exists: the relaxed bound alone, and the whole answer), and a sample of blocked actions.
fn kettle(c: &mut Criterion) {
    let mut group = c.benchmark_group("enabling_plan");
    let (grounder, state) = household(250);
    let world = alfred::world(250, 7);
    let name = world.objects.iter().find(|(_, ty)| ty == "pot").map(|(n, _)| n.replace('$', "-"));
    let kettle = name.and_then(|n| grounder.object(&n)).unwrap_or_else(|| panic!("the household has a pot"));
    let fill = grounder.schema("fill").unwrap_or_else(|| panic!("the domain has fill"));
    let target = grounder.best(&state, fill, &[None, Some(kettle)], 5).unwrap_or_else(|| panic!("a fill")).action;
    group.bench_function("relaxed-bound/kettle-250", |b| {
        b.iter(|| black_box(RelaxedBound::new(&grounder, &target).steps(&state, 3)))
    });
    group.bench_function("none-within-3/kettle-250", |b| {
        b.iter(|| black_box(enabling_plan(&grounder, &state, &target, 3)))
    });
    // Every 25th of the first 500 blocked actions whose static preconditions hold (without the
    // bound, with `enabling_plan_unpruned`, about 17 times slower).
    let graph = grounder.graph(&state, GraphPage { offset: 0, limit: 500 });
    let targets: Vec<_> = graph
        .blocked
        .iter()
        .step_by(25)
        .map(|(text, _)| {
            let words: Vec<&str> = text.trim_matches(['(', ')']).split(' ').collect();
            let schema = grounder.schema(words[0]).unwrap_or_else(|| panic!("{text}"));
            grounder.ground(schema, &words[1..]).unwrap_or_else(|| panic!("{text}"))
        })
        .collect();
    group.bench_function("sample/household-250", |b| {
        b.iter(|| {
            for target in &targets {
                black_box(enabling_plan(&grounder, &state, target, 3));
            }
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = applicable, blocked_page, kitchen_graph, explain_household, kettle
}
criterion_main!(benches);
