//! The core in the browser gives the native answers: the paper's five kitchen examples, a question
//! back, two recoveries and the twin's perception, computed by the same code as
//! `shared/tests/golden.rs` and compared with the same golden file.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

#[path = "../../shared/tests/golden/parity.rs"]
mod parity;

/// What the native build of the core answers (`cargo test -p reconcile-core --test golden`).
const NATIVE: &str = include_str!("../../shared/tests/golden/browser_parity.json");

#[wasm_bindgen_test]
fn the_browser_answers_as_native() {
    let browser = parity::answers().unwrap();
    if browser != NATIVE {
        // The whole files are long: name the first line that differs.
        let (line, (got, want)) = browser
            .lines()
            .zip(NATIVE.lines())
            .enumerate()
            .find(|(_, (got, want))| got != want)
            .unwrap_or((browser.lines().count().min(NATIVE.lines().count()), ("(end)", "(end)")));
        panic!(
            "the browser's core differs from native at line {} of browser_parity.json:\n  browser: {got}\n  native:  {want}\n\nbrowser's answers:\n{browser}",
            line + 1
        );
    }
}

#[wasm_bindgen_test]
fn the_bundled_kitchen_loads() {
    let scene = parity::kitchen().unwrap();
    assert_eq!(scene.name, "kitchen");
    assert!(scene.twin.is_some());
}
