//! Any text as the person's question on the kitchen, with the embedded matcher: an explanation
//! or a refusal, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| common::run("query", data));
