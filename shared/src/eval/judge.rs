//! Structured judging: an answer is correct when the divergence and the robot's symbols match
//! the ground truth, and, for a recovery, the change or the outcome does.

use super::episode::{Expected, Outcome};
pub use crate::wire::Difference;
use crate::wire::{ChangeOp, Divergence, Explanation, Recovery, RecoveryCase};
use std::collections::BTreeSet;

/// What one run answered, in the terms the ground truth is written in.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Answer {
    /// `None`: the robot asked a clarifying question.
    pub divergence: Option<Divergence>,
    pub object_class: Option<String>,
    pub object_instance: Option<String>,
    pub blocked_action: Option<String>,
    pub unmet_preconditions: Vec<String>,
    pub candidates: Vec<String>,
    pub recovery: Option<RecoveryAnswer>,
    /// What the person read: the explanation, then the answer to the rebuttal.
    pub text: String,
    /// Whether the answer can name the robot's symbols. The naive baseline, which never sees
    /// the robot's models, cannot, so only its divergence and recovery outcome are judged.
    pub names_symbols: bool,
    /// The configured oracle failed and the embedded matcher gave this answer.
    pub degraded: bool,
    /// Why it failed, when it did.
    pub degraded_reason: Option<String>,
}

/// The recovery part of an answer.
#[derive(Debug, Clone, PartialEq)]
pub struct RecoveryAnswer {
    pub case: RecoveryCase,
    pub outcome: Outcome,
    pub state_changes: Vec<(ChangeOp, String)>,
    pub added_instances: Vec<String>,
    pub now_available: Vec<String>,
}

impl Answer {
    /// The answer of the robot's own pipeline.
    pub fn from_pipeline(explanation: &Explanation, recovery: Option<&Recovery>) -> Answer {
        let mut text = explanation.explanation.clone();
        if let Some(r) = recovery {
            text.push_str("\n\n");
            text.push_str(&r.explanation);
        }
        Answer {
            divergence: explanation.divergence,
            object_class: explanation.object_class.clone(),
            object_instance: explanation.object_instance.clone(),
            blocked_action: explanation.blocked_action.clone(),
            unmet_preconditions: explanation.unmet_preconditions.clone(),
            candidates: explanation.candidates.clone(),
            recovery: recovery.map(RecoveryAnswer::from_recovery),
            text,
            names_symbols: true,
            degraded: explanation.degraded,
            degraded_reason: explanation.degraded_reason.clone(),
        }
    }
}

impl RecoveryAnswer {
    pub fn from_recovery(r: &Recovery) -> RecoveryAnswer {
        RecoveryAnswer {
            case: r.case,
            outcome: outcome_of(r),
            state_changes: r.state_changes.iter().map(|c| (c.op, c.literal.clone())).collect(),
            added_instances: r.added_instances.clone(),
            now_available: r.now_available.clone(),
        }
    }
}

/// What a recovery achieved, read from its report.
pub fn outcome_of(r: &Recovery) -> Outcome {
    if !r.accepted {
        Outcome::Unchanged
    } else if r.movement_suggestion.as_ref().is_some_and(|m| m.verified) && !r.added_instances.is_empty() {
        Outcome::VerifiedMovement
    } else if !r.added_instances.is_empty() {
        Outcome::AddedDirectly
    } else if !r.state_changes.is_empty() {
        Outcome::StateOverwritten
    } else {
        Outcome::Unchanged
    }
}

/// The structured judgement of one answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verdict {
    pub differences: Vec<Difference>,
}

impl Verdict {
    pub fn correct(&self) -> bool {
        self.differences.is_empty()
    }
}

/// Judges an answer against the ground truth: every field the ground truth gives must match.
pub fn judge(expected: &Expected, answer: &Answer) -> Verdict {
    let mut differences = Vec::new();
    let mut differ = |field: &str, expected: String, actual: String| {
        differences.push(Difference { field: field.to_owned(), expected, actual });
    };
    if let Some(want) = &expected.divergence
        && *want != answer.divergence
    {
        differ("divergence", divergence_text(*want), divergence_text(answer.divergence));
    }
    if answer.names_symbols {
        let fields = [
            ("object_class", &expected.object_class, &answer.object_class),
            ("object_instance", &expected.object_instance, &answer.object_instance),
            ("blocked_action", &expected.blocked_action, &answer.blocked_action),
        ];
        for (field, want, got) in fields {
            if let Some(want) = want
                && want.as_deref().map(normalise) != got.as_deref().map(normalise)
            {
                differ(field, optional_text(want.as_deref()), optional_text(got.as_deref()));
            }
        }
        if let Some(want) = &expected.unmet_preconditions
            && set(want) != set(&answer.unmet_preconditions)
        {
            differ("unmet_preconditions", list_text(want), list_text(&answer.unmet_preconditions));
        }
        if let Some(want) = &expected.candidates
            && set(want) != set(&answer.candidates)
        {
            differ("candidates", list_text(want), list_text(&answer.candidates));
        }
    }
    if let Some(want) = &expected.recovery {
        match &answer.recovery {
            None => differ("recovery", format!("{} ({})", case_text(want.case), want.outcome.code()), "none".into()),
            Some(got) => {
                if want.case != got.case {
                    differ("recovery.case", case_text(want.case), case_text(got.case));
                }
                if want.outcome != got.outcome {
                    differ("recovery.outcome", want.outcome.code().into(), got.outcome.code().into());
                }
                if answer.names_symbols {
                    judge_recovery_symbols(want, got, &mut differ);
                }
            }
        }
    }
    Verdict { differences }
}

fn judge_recovery_symbols(
    want: &super::episode::ExpectedRecovery,
    got: &RecoveryAnswer,
    differ: &mut impl FnMut(&str, String, String),
) {
    if let Some(changes) = &want.state_changes {
        let expected: BTreeSet<String> = changes.iter().map(|c| change_text(c.op, &c.literal)).collect();
        let actual: BTreeSet<String> = got.state_changes.iter().map(|(op, l)| change_text(*op, l)).collect();
        if expected != actual {
            differ(
                "recovery.state_changes",
                expected.into_iter().collect::<Vec<_>>().join(" "),
                actual.into_iter().collect::<Vec<_>>().join(" "),
            );
        }
    }
    let added: BTreeSet<String> = got.added_instances.iter().map(|i| normalise(i)).collect();
    if let Some(instance) = &want.added_instance
        && !added.contains(&normalise(instance))
    {
        differ("recovery.added_instance", instance.clone(), list_text(&got.added_instances));
    }
    if let Some(class) = &want.added_class {
        let class = normalise(class);
        if !added.iter().any(|i| i.rsplit_once('$').map_or(i.as_str(), |(c, _)| c) == class) {
            differ("recovery.added_class", class, list_text(&got.added_instances));
        }
    }
    if let Some(wanted) = &want.now_available {
        let available = set(&got.now_available);
        let missing: Vec<String> = wanted.iter().filter(|a| !available.contains(&normalise(a))).cloned().collect();
        if !missing.is_empty() {
            differ("recovery.now_available", list_text(&missing), list_text(&got.now_available));
        }
    }
}

/// Lower case, single spaces, no space just inside parentheses: `( on  a b )` -> `(on a b)`.
pub fn normalise(symbol: &str) -> String {
    let spaced: String = symbol.trim().to_lowercase().split_whitespace().collect::<Vec<_>>().join(" ");
    spaced.replace("( ", "(").replace(" )", ")")
}

fn set(items: &[String]) -> BTreeSet<String> {
    items.iter().map(|i| normalise(i)).collect()
}

fn change_text(op: ChangeOp, literal: &str) -> String {
    format!("{}{}", if op == ChangeOp::Add { "+" } else { "-" }, normalise(literal))
}

fn divergence_text(d: Option<Divergence>) -> String {
    d.map_or_else(|| "a clarifying question".to_owned(), |d| d.code().to_owned())
}

fn optional_text(s: Option<&str>) -> String {
    s.map_or_else(|| "null".to_owned(), str::to_owned)
}

fn list_text(items: &[String]) -> String {
    if items.is_empty() { "[]".into() } else { items.join(" ") }
}

fn case_text(case: RecoveryCase) -> String {
    match case {
        RecoveryCase::StateOverwrite => "state_overwrite",
        RecoveryCase::ObjectLocalization => "object_localization",
        RecoveryCase::None => "none",
    }
    .into()
}
