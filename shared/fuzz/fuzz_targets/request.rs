//! Any bytes as the body of `POST /api/explain` and `/api/recover`: read into the wire types or
//! refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "common.rs"]
mod common;

fuzz_target!(|data: &[u8]| common::run("request", data));
