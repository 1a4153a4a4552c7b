//! Criterion benchmarks of the explanation pipeline (in progress).
fn main() {}
