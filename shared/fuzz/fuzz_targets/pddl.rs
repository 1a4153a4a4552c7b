//! Any text as a PDDL domain and as a problem: parsed or refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| common::run("pddl", data));
