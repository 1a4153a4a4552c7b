//! Any text as the person's rebuttal of the kitchen's blocked microwave: a recovery or a
//! refusal, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover};

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| {
    if let Ok(rebuttal) = std::str::from_utf8(data) {
        let query = "Why won't you put the green mug in the microwave?";
        let _ = recover(common::kitchen(), query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default());
    }
});
