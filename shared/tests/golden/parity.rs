//! The answers the core must give alike natively and in the browser, computed by one code path.
//!
//! Included with `#[path]` by `shared/tests/golden.rs` (native) and by
//! `frontend/tests/core_parity.rs` (wasm32 in headless Chromium); both compare [`answers`] with
//! `browser_parity.json`, so a difference between the two builds of the core (float formatting,
//! hashing order, a platform-dependent path) fails one of them. `UPDATE_EXPECT=1 cargo test -p
//! reconcile-core --test golden` rewrites the file.

use reconcile_core::explain::{ExplainOptions, explain};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover};
use reconcile_core::scene::{Scene, load_scene};
use reconcile_core::twin::Twin;
use serde_json::{Value, json};

/// The kitchen as the web app bundles it: the scene file and its domain, compiled in.
pub const KITCHEN_JSON: &str = include_str!("../../../assets/scenes/kitchen.json");
pub const KITCHEN_PDDL: &str = include_str!("../../../assets/scenes/kitchen.pddl");

/// The paper's five kitchen examples (README, "Its five examples") and a query that asks back.
pub const QUERIES: &[&str] = &[
    "Why can't you grasp the pineapple?",
    "Why can you not grasp the purple mug?",
    "Why can't you cut the apple?",
    "Why can't you pour into the green mug?",
    "Why can you not grasp the apple?",
    "what about the red apple?",
];

/// Recoveries: a state overwrite (D_SA) and an object localization through the twin (FD, the
/// other green mug), whose movement search is the core's heaviest floating-point work.
pub const RECOVERIES: &[(&str, &str)] = &[
    ("Why won't you put the green mug in the microwave?", "But the microwave is open!"),
    ("Why can't you grasp the greenish cup?", "no, the other green mug, behind the fridge"),
];

/// Loads the bundled kitchen; its domain is the one file it names.
pub fn kitchen() -> Result<Scene, String> {
    let mut read = |file: &str| match file {
        "kitchen.pddl" => Ok(KITCHEN_PDDL.to_owned()),
        other => Err(format!("the bundled kitchen has no file {other}")),
    };
    load_scene("kitchen.json", KITCHEN_JSON, &mut read).map_err(|e| e.to_string())
}

/// Every answer, as pretty JSON ending in a newline (the golden file's text).
pub fn answers() -> Result<String, String> {
    let scene = kitchen()?;
    let mut explanations = Vec::new();
    for query in QUERIES {
        let answer = explain(&scene, query, &mut LexicalOracle::new(), ExplainOptions::default())
            .map_err(|e| format!("{query}: {e}"))?;
        explanations.push(json!({"query": query, "answer": json(&answer)?}));
    }
    let mut recoveries = Vec::new();
    for (query, rebuttal) in RECOVERIES {
        let recovered = recover(&scene, query, rebuttal, &mut LexicalOracle::new(), &RecoverOptions::default())
            .map_err(|e| format!("{query} / {rebuttal}: {e}"))?;
        let world_after = match &recovered.scene {
            Some(next) => json(&next.file.world_model)?,
            None => Value::Null,
        };
        recoveries.push(json!({
            "query": query,
            "rebuttal": rebuttal,
            "report": json(&recovered.report)?,
            "world_model_after": world_after,
        }));
    }
    let twin = Twin::new(scene.twin.as_ref().ok_or("the kitchen has no twin")?);
    let base = twin.base();
    let visibility: Vec<Value> = twin
        .objects()
        .iter()
        .map(|o| json!({"id": o.id, "visibility": format!("{:?}", twin.visibility(base, &o.id))}))
        .collect();
    let all = json!({
        "scene": scene.name,
        "explain": explanations,
        "recover": recoveries,
        "perception": {"base": base.to_array(), "seen": twin.perceive(base), "visibility": visibility},
    });
    let text = serde_json::to_string_pretty(&all).map_err(|e| e.to_string())?;
    Ok(text + "\n")
}

fn json<T: serde::Serialize>(value: &T) -> Result<Value, String> {
    serde_json::to_value(value).map_err(|e| e.to_string())
}
