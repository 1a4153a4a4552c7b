//! Any text as a scene file (its domain the kitchen's): an answer or an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let domain = include_str!("../../../assets/scenes/kitchen.pddl");
        let _ = reconcile_core::scene::load_scene("fuzzed.json", text, &mut |_| Ok(domain.to_owned()));
    }
});
