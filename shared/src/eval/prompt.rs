//! The prompts of the harness and the reading of what a language model answers: the model as
//! judge, with the paper's criteria (`assets/episodes/judge_prompt.md`), and the naive baseline
//! of experiment B1, a model that never sees the robot's models (`assets/episodes/naive_prompt.md`).
//!
//! A model's answer is untrusted: reading it never panics, and what does not parse is an error
//! value the caller counts.

use super::episode::{Episode, Outcome};
use super::judge::{Answer, RecoveryAnswer};
use crate::naming::Namer;
use crate::scene::Scene;
use crate::twin::Twin;
use crate::wire::{Divergence, RecoveryCase};
use serde_json::Value;
use thiserror::Error;

/// Why a model's answer (the judge's label or the naive baseline's reply) could not be read.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum UnreadableAnswer {
    #[error("`{key}` is neither true nor false: {value}")]
    NotABoolean { key: &'static str, value: String },
    #[error("the judge's answer has no label")]
    NoLabel,
    #[error("the answer has no JSON object")]
    NoJsonObject,
    #[error("`{0}` is not a string: {1}")]
    NotAString(&'static str, String),
    #[error("unknown divergence `{0}`")]
    UnknownDivergence(String),
    #[error("unknown recovery `{0}`")]
    UnknownRecovery(String),
}

/// The model-as-judge template.
pub const JUDGE_TEMPLATE: &str = include_str!("../../../assets/episodes/judge_prompt.md");
/// The naive baseline's template.
pub const NAIVE_TEMPLATE: &str = include_str!("../../../assets/episodes/naive_prompt.md");

/// A chat prompt: the system message and the user message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChatPrompt {
    pub system: String,
    pub user: String,
}

/// Splits a template at its `# System` and `# User` headings and fills `{{name}}` slots.
pub fn render(template: &str, slots: &[(&str, &str)]) -> ChatPrompt {
    let fill = |text: &str| {
        let mut out = text.to_owned();
        for (name, value) in slots {
            out = out.replace(&format!("{{{{{name}}}}}"), value);
        }
        // Lines whose slot was empty are dropped, not left blank twice.
        let mut lines: Vec<&str> = Vec::new();
        for line in out.lines() {
            if !(line.trim().is_empty() && lines.last().is_some_and(|l| l.trim().is_empty())) {
                lines.push(line);
            }
        }
        lines.join("\n").trim().to_owned()
    };
    let (system, user) = match template.split_once("\n# User\n") {
        Some((system, user)) => (system.trim_start().strip_prefix("# System").unwrap_or(system), user),
        None => ("", template),
    };
    ChatPrompt { system: fill(system), user: fill(user) }
}

/// The model-as-judge prompt for one answer.
pub fn judge_prompt(episode: &Episode, reply: &str) -> ChatPrompt {
    let rebuttal = episode.rebuttal.as_deref().map(|r| format!("After the robot's first answer, the person said: {r}"));
    let reference_recovery =
        episode.reference_recovery.as_deref().map(|r| format!("Reference answer to what the person said: {r}"));
    render(
        JUDGE_TEMPLATE,
        &[
            ("query", &episode.query),
            ("rebuttal_line", rebuttal.as_deref().unwrap_or("")),
            ("reference", &episode.reference),
            ("reference_recovery_line", reference_recovery.as_deref().unwrap_or("")),
            ("reply", reply),
        ],
    )
}

/// Reads the judge's label: a JSON object with `label` (or `correct`, `verdict`) true or false,
/// possibly inside a code fence or after some text; else a last `true`/`false` word.
pub fn parse_judge(answer: &str) -> Result<bool, UnreadableAnswer> {
    if let Some(object) = first_json_object(answer) {
        for key in ["label", "correct", "verdict"] {
            if let Some(value) = object.get(key) {
                return truth_value(value)
                    .ok_or_else(|| UnreadableAnswer::NotABoolean { key, value: value.to_string() });
            }
        }
    }
    let last = answer
        .split(|c: char| !c.is_alphanumeric())
        .filter(|w| !w.is_empty())
        .filter_map(|w| word_truth(&w.to_lowercase()))
        .next_back();
    last.ok_or(UnreadableAnswer::NoLabel)
}

/// The naive baseline's prompt: general context, what the camera image shows (the objects the
/// twin's camera sees from the robot's pose, by plain name), the query and the rebuttal. Nothing
/// of the robot's object database, world model or action model is in it.
pub fn naive_prompt(scene: &Scene, episode: &Episode) -> ChatPrompt {
    let namer = Namer::new(scene, true);
    let visible: Vec<String> = scene
        .twin
        .as_ref()
        .map(|file| {
            let twin = Twin::new(file);
            twin.perceive(twin.base())
                .iter()
                .filter_map(|id| twin.object(id))
                .map(|o| match scene.class(&o.class) {
                    Some(_) => format!("a {}", namer.class(&o.class)),
                    None => format!("a {}", o.class.replace('_', " ")),
                })
                .collect()
        })
        .unwrap_or_default();
    let visible = if visible.is_empty() { "nothing you can name".to_owned() } else { visible.join(", ") };
    let rebuttal = episode
        .rebuttal
        .as_deref()
        .map(|r| format!("After your first answer, the person said: {r}"))
        .unwrap_or_default();
    render(NAIVE_TEMPLATE, &[("visible_objects", &visible), ("query", &episode.query), ("rebuttal_line", &rebuttal)])
}

/// Reads the naive baseline's answer into an [`Answer`] that names no symbols.
pub fn parse_naive(answer: &str) -> Result<Answer, UnreadableAnswer> {
    let object = first_json_object(answer).ok_or(UnreadableAnswer::NoJsonObject)?;
    let divergence = match object.get("divergence") {
        Some(Value::String(code)) => parse_divergence(code)?,
        Some(Value::Null) | None => None,
        Some(other) => return Err(UnreadableAnswer::NotAString("divergence", other.to_string())),
    };
    let recovery = match object.get("recovery") {
        Some(Value::String(kind)) => Some(parse_naive_recovery(kind)?),
        Some(Value::Null) | None => None,
        Some(other) => return Err(UnreadableAnswer::NotAString("recovery", other.to_string())),
    };
    let text = object.get("explanation").and_then(Value::as_str).unwrap_or_default().to_owned();
    Ok(Answer { divergence, recovery, text, names_symbols: false, ..Answer::default() })
}

fn parse_divergence(code: &str) -> Result<Option<Divergence>, UnreadableAnswer> {
    let squashed: String = code.to_uppercase().chars().filter(|c| c.is_ascii_alphabetic()).collect();
    Ok(Some(match squashed.as_str() {
        "DGO" => Divergence::GeneralObject,
        "DSO" => Divergence::SpecificObject,
        "DGA" => Divergence::GeneralAction,
        "DSA" => Divergence::SpecificAction,
        "FD" => Divergence::False,
        "QUESTION" | "CLARIFICATION" => return Ok(None),
        _ => return Err(UnreadableAnswer::UnknownDivergence(code.to_owned())),
    }))
}

fn parse_naive_recovery(kind: &str) -> Result<RecoveryAnswer, UnreadableAnswer> {
    let (case, outcome) = match kind.trim().to_lowercase().replace([' ', '-'], "_").as_str() {
        "update_state" => (RecoveryCase::StateOverwrite, Outcome::StateOverwritten),
        "move" => (RecoveryCase::ObjectLocalization, Outcome::VerifiedMovement),
        "add" => (RecoveryCase::ObjectLocalization, Outcome::AddedDirectly),
        "none" => (RecoveryCase::None, Outcome::Unchanged),
        _ => return Err(UnreadableAnswer::UnknownRecovery(kind.to_owned())),
    };
    Ok(RecoveryAnswer {
        case,
        outcome,
        state_changes: Vec::new(),
        added_instances: Vec::new(),
        now_available: Vec::new(),
    })
}

fn truth_value(value: &Value) -> Option<bool> {
    match value {
        Value::Bool(b) => Some(*b),
        Value::String(s) => word_truth(&s.trim().to_lowercase()),
        _ => None,
    }
}

fn word_truth(word: &str) -> Option<bool> {
    match word {
        "true" | "yes" | "correct" => Some(true),
        "false" | "no" | "incorrect" | "wrong" => Some(false),
        _ => None,
    }
}

/// The first `{...}` in the text that parses as a JSON object (strings and nesting respected).
fn first_json_object(text: &str) -> Option<serde_json::Map<String, Value>> {
    let bytes = text.as_bytes();
    let mut start = 0;
    while let Some(offset) = text[start..].find('{') {
        let open = start + offset;
        let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
        for (i, &b) in bytes.iter().enumerate().skip(open) {
            if in_string {
                match b {
                    _ if escaped => escaped = false,
                    b'\\' => escaped = true,
                    b'"' => in_string = false,
                    _ => {}
                }
                continue;
            }
            match b {
                b'"' => in_string = true,
                b'{' => depth += 1,
                b'}' => {
                    depth -= 1;
                    if depth == 0 {
                        if let Ok(Value::Object(map)) = serde_json::from_str(&text[open..=i]) {
                            return Some(map);
                        }
                        break;
                    }
                }
                _ => {}
            }
        }
        start = open + 1;
    }
    None
}
