//! The `reconcile` command-line tool.
fn main() {}
