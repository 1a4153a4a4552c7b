//! Any text as a scene file (its domain the kitchen's): an answer or an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| common::run("scene", data));
