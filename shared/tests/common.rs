//! Helpers shared by the core's integration tests: loading scenes and fixtures from `assets/`.
#![allow(dead_code, reason = "each test binary uses part of these helpers")]

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, Recovered, recover};
use reconcile_core::scene::{Scene, SceneError, load_scene};
use reconcile_core::wire::ChangeOp;
use std::path::{Path, PathBuf};

/// The workspace's `assets/` folder.
pub fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets")
}

/// Loads a scene from text, reading named files relative to `folder`.
pub fn scene_from(name: &str, text: &str, folder: &Path) -> Result<Scene, SceneError> {
    let mut read = |file: &str| std::fs::read_to_string(folder.join(file)).map_err(|e| e.to_string());
    load_scene(name, text, &mut read)
}

/// Loads `assets/scenes/<name>.json`.
pub fn scene(name: &str) -> Scene {
    let folder = assets().join("scenes");
    let path = folder.join(format!("{name}.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    scene_from(&format!("{name}.json"), &text, &folder).unwrap_or_else(|e| panic!("{e}"))
}

/// Loads a scene written in a test (`json`, named `name`) whose domain file `domain_file` is the
/// test's `domain` text; any other file it names is missing.
pub fn inline_scene(name: &str, json: &str, domain_file: &str, domain: &str) -> Scene {
    let mut read = |file: &str| if file == domain_file { Ok(domain.to_owned()) } else { Err(format!("no {file}")) };
    load_scene(name, json, &mut read).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// A recovery's state changes as `+literal` / `-literal`.
pub fn changes(r: &Recovered) -> Vec<String> {
    r.report
        .recovery
        .state_changes
        .iter()
        .map(|c| format!("{}{}", if c.op == ChangeOp::Add { "+" } else { "-" }, c.literal))
        .collect()
}

/// The divergence (`?` for a question back), the class and the skill of the embedded matcher's
/// answer to `query` (`-` for none).
pub fn explained(scene: &Scene, query: &str) -> (String, String, String) {
    let e =
        explain(scene, query, &mut LexicalOracle::new(), ExplainOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    (
        e.divergence.map_or("?".to_owned(), |d| d.code().to_owned()),
        e.object_class.unwrap_or("-".into()),
        e.action.unwrap_or("-".into()),
    )
}

/// An expected answer of [`explained`].
pub fn triple(d: &str, c: &str, a: &str) -> (String, String, String) {
    (d.into(), c.into(), a.into())
}

/// The sorted candidates of the question the embedded matcher asks back for `query`.
pub fn asked(scene: &Scene, query: &str) -> Vec<String> {
    let e =
        explain(scene, query, &mut LexicalOracle::new(), ExplainOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert!(e.divergence.is_none(), "{query}: {:?}", e.divergence);
    let mut c = e.candidates;
    c.sort();
    c
}

/// The embedded matcher's recovery from `rebuttal` to `query`.
pub fn recovered(scene: &Scene, query: &str, rebuttal: &str) -> Recovered {
    recover(scene, query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default())
        .unwrap_or_else(|e| panic!("{query} / {rebuttal}: {e}"))
}

/// Each row: query, rebuttal, the state changes wanted; every row that differs is reported.
pub fn check_changes(scene: &Scene, rows: &[(&str, &str, &[&str])]) {
    let mut failures = Vec::new();
    for (query, rebuttal, want) in rows {
        let r = recovered(scene, query, rebuttal);
        let got = changes(&r);
        if got != *want {
            failures.push(format!(
                "{query:?} / {rebuttal:?}: got {got:?}, want {want:?} ({})",
                r.report.recovery.explanation
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
