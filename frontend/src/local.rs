//! The core in the browser: the robot's scene built from the server's `SceneReport`, and a
//! long-lived embedded oracle, for naming things, showing what a question is about while it is
//! typed, previewing what a rebuttal would change, and answering when the server is offline.
//! Nothing here changes the robot's model: the server is its only writer.

use reconcile_core::explain::{ExplainOptions, explain_answered};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover_answered};
use reconcile_core::scene::{Scene, build_scene};
use reconcile_core::wire::{Explanation, RecoverReport, SceneReport};
use std::sync::Arc;

/// The name the browser's copy of the scene goes by in messages.
pub const LOCAL_SCENE_NAME: &str = "live";

/// Builds the core's scene from the server's report (the domain is inline, so nothing is read).
pub fn scene_of(report: &SceneReport) -> Result<Arc<Scene>, String> {
    build_scene(LOCAL_SCENE_NAME, report.scene.clone(), &mut |path| {
        Err(format!("the scene names the file `{path}`, but the browser reads no files"))
    })
    .map(Arc::new)
    .map_err(|e| e.to_string())
}

/// Explains a query (continued with `answers`) with the browser's copy of the scene.
pub fn explain_here(
    scene: &Scene,
    query: &str,
    answers: &[String],
    oracle: &mut LexicalOracle,
) -> Result<Explanation, String> {
    explain_answered(scene, query, answers, oracle, ExplainOptions::default()).map_err(|e| capitalise_error(&e))
}

/// What a rebuttal would do, computed in the browser and applied nowhere: the report, and
/// whether the model would change.
pub fn preview_rebuttal(
    scene: &Scene,
    query: &str,
    answers: &[String],
    rebuttal: &str,
    oracle: &mut LexicalOracle,
) -> Result<RecoverReport, String> {
    recover_answered(scene, query, answers, rebuttal, oracle, &RecoverOptions::default())
        .map(|recovered| recovered.report)
        .map_err(|e| capitalise_error(&e))
}

fn capitalise_error(error: &impl std::fmt::Display) -> String {
    reconcile_core::naming::capitalise(&format!("{error}."))
}
