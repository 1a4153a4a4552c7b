//! The pure core of reconcile: the robot's three models, PDDL, the action graph, semantic matching
//! and the explanation pipeline of the paper (sections III-IV).
//!
//! Nothing here does I/O, reads a clock or spawns a task; the crate compiles to
//! `wasm32-unknown-unknown` and native alike. Where the outside world is needed (a file, a
//! language model), the caller passes it in: text, a closure, or an [`oracle::Oracle`].

pub mod alfred;
pub mod eval;
pub mod explain;
pub mod graph;
pub mod invariants;
pub mod lexical;
pub mod llm;
pub mod naming;
pub mod oracle;
pub mod pddl;
pub mod plan;
pub mod recover;
pub mod scene;
pub mod sexpr;
pub mod synth;
pub mod twin;
pub mod wire;
