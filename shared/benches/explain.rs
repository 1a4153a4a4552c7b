//! Criterion benchmarks of the explanation pipeline on generated kitchens of 10 to 10000
//! instances (the paper's queries, embedded lexical oracle), of the whole action graph, and of
//! loading the embedded lexicon.
//!
//! `cargo xtask bench`; the medians are in the README.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::{LexicalOracle, Lexicon};
use reconcile_core::scene::{Scene, build_scene};
use reconcile_core::synth::kitchen_world;
use std::hint::black_box;

fn world(instances: usize) -> Scene {
    let mut no_files = |name: &str| Err(format!("no file {name}"));
    match build_scene("generated.json", kitchen_world(instances), &mut no_files) {
        Ok(scene) => scene,
        Err(e) => panic!("the generated scene must load: {e}"),
    }
}

/// One query per divergence, as a person would ask.
const QUERIES: &[(&str, &str)] = &[
    ("D_SA", "Why can't you pour into the green mug?"),
    ("FD", "Why can you not grasp the apple?"),
    ("D_SO", "Why can't you grasp the purple mug?"),
    ("D_GO", "Why can't you grasp the pineapple?"),
    ("D_GA", "Why can't you cut the apple?"),
];

/// A long-lived oracle, as the server keeps one: candidate analyses are cached across queries.
fn explain_by_size(c: &mut Criterion) {
    let mut group = c.benchmark_group("explain");
    for size in [10, 200, 2000, 10000] {
        let scene = world(size);
        for (divergence, query) in QUERIES {
            let mut oracle = LexicalOracle::new();
            group.bench_with_input(BenchmarkId::new(*divergence, size), &scene, |b, scene| {
                b.iter(|| black_box(explain(scene, black_box(query), &mut oracle, ExplainOptions::default())))
            });
        }
    }
    group.finish();
}

/// A fresh oracle for every query, as one `reconcile explain` process has.
fn explain_cold(c: &mut Criterion) {
    let mut group = c.benchmark_group("explain_cold");
    for size in [10, 2000] {
        let scene = world(size);
        group.bench_with_input(BenchmarkId::new("D_SA", size), &scene, |b, scene| {
            b.iter(|| {
                let mut oracle = LexicalOracle::new();
                black_box(explain(scene, black_box(QUERIES[0].1), &mut oracle, ExplainOptions::default()))
            })
        });
    }
    group.finish();
}

fn full_graph(c: &mut Criterion) {
    let scene = world(200);
    c.bench_function("full_action_graph/200", |b| b.iter(|| black_box(scene.grounder.full_graph(&scene.state))));
}

fn loading(c: &mut Criterion) {
    let mut group = c.benchmark_group("load_scene");
    for size in [200, 2000] {
        group.bench_with_input(BenchmarkId::from_parameter(size), &size, |b, &size| b.iter(|| black_box(world(size))));
    }
    group.finish();
}

/// Parsing the embedded lexicon, as the first query of a process or a page does once.
fn lexicon_load(c: &mut Criterion) {
    let mut group = c.benchmark_group("lexicon");
    group.sample_size(10);
    group.bench_function("parse_embedded", |b| b.iter(|| black_box(Lexicon::parse_embedded())));
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
    targets = explain_by_size, explain_cold, full_graph, loading, lexicon_load
}
criterion_main!(benches);
