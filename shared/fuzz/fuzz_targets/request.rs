//! Any bytes as the body of `POST /api/explain` and `/api/recover`: read into the wire types or
//! refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use reconcile_core::wire::{ExplainRequest, RecoverRequest};

fuzz_target!(|data: &[u8]| {
    let _ = serde_json::from_slice::<ExplainRequest>(data);
    let _ = serde_json::from_slice::<RecoverRequest>(data);
});
