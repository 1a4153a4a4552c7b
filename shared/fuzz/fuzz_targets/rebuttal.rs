//! Any text as the person's rebuttal of the kitchen's blocked microwave: a recovery or a
//! refusal, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| common::run("rebuttal", data));
