//! Developer and CI entry point (in progress).
mod lexicon;
fn main() {}
