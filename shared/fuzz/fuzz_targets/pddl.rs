//! Any text as a PDDL domain and as a problem: parsed or refused, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = reconcile_core::pddl::parse_domain(text);
        let _ = reconcile_core::pddl::parse_problem(text);
    }
});
