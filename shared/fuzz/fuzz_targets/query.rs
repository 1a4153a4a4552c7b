//! Any text as the person's question on the kitchen, with the embedded matcher: an explanation
//! or a refusal, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    if let Ok(query) = std::str::from_utf8(data) {
        let _ = explain(common::kitchen(), query, &mut LexicalOracle::new(), ExplainOptions::default());
    }
});
