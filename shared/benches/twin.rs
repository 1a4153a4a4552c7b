//! Criterion benchmark of the viewpoint search: the time to a verified suggestion in a generated
//! room of 50 objects and 10 obstacles where the target is hidden from the start pose (the
//! issue's goal: a median under 50 ms natively), and the time to give up when nothing helps
//! (every reachable position is searched).
//!
//! `cargo bench -p reconcile-core --bench twin`; criterion writes the median to
//! `target/criterion/<name>/new/estimates.json`.

use criterion::{Criterion, criterion_group, criterion_main};
use reconcile_core::scene::TwinFile;
use reconcile_core::twin::{Twin, ViewpointOptions, ViewpointSearch, Visibility};
use serde_json::{Value, json};
use std::hint::black_box;

/// A small deterministic generator, so every run measures the same room.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

const TARGET: [f64; 3] = [2.6, 0.0, 0.9];

/// 50 objects (the target first) and 10 obstacles, one of them a partition between the robot and
/// the target; the others kept off the robot and the target so that a view exists.
fn room(seed: u64, partition_width: f64) -> Twin {
    let mut rng = Lcg(seed);
    let far_from = |x: f64, y: f64, (px, py): (f64, f64), clearance: f64| (x - px).hypot(y - py) > clearance;
    let mut obstacles: Vec<Value> =
        vec![json!({"name": "partition", "position": [1.4, 0.0, 1.0], "size": [0.1, partition_width, 2.0]})];
    while obstacles.len() < 10 {
        let (x, y) = (rng.range(-2.5, 4.5), rng.range(-3.5, 3.5));
        let size = [rng.range(0.3, 0.8), rng.range(0.3, 0.8), rng.range(0.8, 2.0)];
        if far_from(x, y, (0.0, 0.0), 1.5) && far_from(x, y, (TARGET[0], TARGET[1]), 1.2) {
            let name = format!("block{}", obstacles.len());
            obstacles.push(json!({"name": name, "position": [x, y, size[2] / 2.0], "size": size}));
        }
    }
    let mut objects: Vec<Value> =
        vec![json!({"id": "target$0", "class": "mug", "position": TARGET, "size": [0.1, 0.1, 0.1]})];
    while objects.len() < 50 {
        let (x, y) = (rng.range(-2.5, 4.5), rng.range(-3.5, 3.5));
        let size = [rng.range(0.05, 0.3), rng.range(0.05, 0.3), rng.range(0.05, 0.3)];
        if far_from(x, y, (0.0, 0.0), 0.9) && far_from(x, y, (TARGET[0], TARGET[1]), 0.5) {
            let id = format!("thing${}", objects.len());
            objects.push(json!({"id": id, "class": "thing", "position": [x, y, rng.range(0.4, 1.4)], "size": size}));
        }
    }
    let file: TwinFile = match serde_json::from_value(json!({
        "robot": {"base": [0.0, 0.0, 0.0], "camera": {"height": 1.1, "hfov_deg": 70, "range": 3.5}, "reach": 0.9},
        "truth": {"instances": objects, "state": []},
        "obstacles": obstacles,
    })) {
        Ok(file) => file,
        Err(e) => panic!("the generated twin must parse: {e}"),
    };
    Twin::new(&file)
}

/// The first generated room in which the target is hidden from the start and found by the
/// search, so the benchmark measures a search that succeeds.
fn hidden_but_findable(options: &ViewpointOptions) -> Twin {
    for seed in 1..100 {
        let twin = room(seed, 1.6);
        let hidden = matches!(twin.visibility(twin.base(), "target$0"), Visibility::Occluded { .. });
        if hidden && let ViewpointSearch::Found(m) = twin.find_viewpoint("target$0", options) {
            eprintln!("room seed {seed}: {} (cost {:.3})", m.text, m.cost);
            return twin;
        }
    }
    panic!("no generated room has a hidden but findable target");
}

fn find_viewpoint(c: &mut Criterion) {
    let options = ViewpointOptions::default();
    let twin = hidden_but_findable(&options);
    c.bench_function("find_viewpoint/50_objects_10_obstacles", |b| {
        b.iter(|| black_box(twin.find_viewpoint(black_box("target$0"), &options)))
    });
    // A partition too wide to see past: the search visits every reachable position.
    let walled = room(1, 12.0);
    assert!(matches!(walled.find_viewpoint("target$0", &options), ViewpointSearch::NotFound(_)));
    c.bench_function("find_viewpoint/nothing_helps", |b| {
        b.iter(|| black_box(walled.find_viewpoint(black_box("target$0"), &options)))
    });
}

criterion_group!(benches, find_viewpoint);
criterion_main!(benches);
