//! What the targets share: the kitchen scene, loaded once, and each target's entry point, which
//! the stable tests replay the kept corpus through (`shared/tests/fuzz_corpus.rs` includes this
//! file), so the fuzzer and the replay run the same code.

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::{Scene, load_scene};
use reconcile_core::wire::{ExplainRequest, RecoverRequest};
use std::sync::OnceLock;

const KITCHEN_SCENE: &str = include_str!("../../../assets/scenes/kitchen.json");
const KITCHEN_DOMAIN: &str = include_str!("../../../assets/scenes/kitchen.pddl");

/// Every target, by its name in `Cargo.toml` and in the kept corpus.
pub const TARGETS: [&str; 5] = ["scene", "pddl", "query", "rebuttal", "request"];

pub fn kitchen() -> &'static Scene {
    static KITCHEN: OnceLock<Scene> = OnceLock::new();
    KITCHEN.get_or_init(|| {
        load_scene("kitchen.json", KITCHEN_SCENE, &mut |_| Ok(KITCHEN_DOMAIN.to_owned())).expect("the kitchen loads")
    })
}

/// Runs one input through the target named `target`: any bytes are answered or refused, never a
/// panic.
pub fn run(target: &str, data: &[u8]) {
    let text = std::str::from_utf8(data);
    match (target, text) {
        // Any text as a scene file whose domain is the kitchen's.
        ("scene", Ok(text)) => {
            let _ = load_scene("fuzzed.json", text, &mut |_| Ok(KITCHEN_DOMAIN.to_owned()));
        }
        // Any text as a PDDL domain and as a problem.
        ("pddl", Ok(text)) => {
            let _ = reconcile_core::pddl::parse_domain(text);
            let _ = reconcile_core::pddl::parse_problem(text);
        }
        // Any text as the person's question about the kitchen.
        ("query", Ok(query)) => {
            let _ = explain(kitchen(), query, &mut LexicalOracle::new(), ExplainOptions::default());
        }
        // Any text as the rebuttal of the kitchen's blocked microwave.
        ("rebuttal", Ok(rebuttal)) => {
            let query = "Why won't you put the green mug in the microwave?";
            let _ = recover(kitchen(), query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default());
        }
        // Any bytes as the body of `POST /api/explain` and `/api/recover`.
        ("request", _) => {
            let _ = serde_json::from_slice::<ExplainRequest>(data);
            let _ = serde_json::from_slice::<RecoverRequest>(data);
        }
        (known, _) if TARGETS.contains(&known) => {} // not UTF-8: nothing to read
        (other, _) => panic!("no fuzz target is named `{other}`"),
    }
}
