//! The recovery procedure of the paper (section IV, Fig. 4), from the person's rebuttal:
//! overwrite the symbolic state (`D_SA`), or find the object the robot failed to see (`D_SO`,
//! and `FD` where the person insists), with a wheelchair movement checked in the twin.
//!
//! Pure: the result is a new, validated [`Scene`] and the [`ModelChange`] that leads to it, a
//! value the server persists, replays and undoes. A rebuttal that cannot be grounded in the
//! scene's own predicates and ids changes nothing and says why.

mod delta;
mod exclusion;
mod localize;
mod overwrite;

use crate::explain::{ExplainOptions, QueryError, check_query, explain_answered, with_indefinite_article};
use crate::lexical::LexicalOracle;
use crate::naming::{Namer, capitalise, join_and};
use crate::oracle::{CameraFrame, Oracle, OracleError};
use crate::scene::{InstanceEntry, Scene, SceneFile};
use crate::sexpr::parse_atom;
use crate::twin::ViewpointOptions;
use crate::wire::{Divergence, Explanation, MovementSuggestion, RecoverReport, Recovery, RecoveryCase, StateChange};

pub use delta::{Misfit, WorldDelta};
pub use exclusion::Exclusions;

/// How recovery runs.
#[derive(Debug, Clone, Default)]
pub struct RecoverOptions {
    pub explain: ExplainOptions,
    pub viewpoint: ViewpointOptions,
    /// The robot's latest camera picture, when there is one: an oracle that sees images is asked
    /// where the missed object is in it (recovery case 1).
    pub camera: Option<CameraFrame>,
}

/// An accepted change of the robot's model: what the person said and what changed. The shell
/// adds who and when; [`ModelChange::apply_to`] and [`ModelChange::revert`] replay and undo it.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelChange {
    pub case: RecoveryCase,
    pub rebuttal: String,
    /// Literals added to and deleted from the world model's state, in order.
    pub state_changes: Vec<StateChange>,
    /// Instances added to the world model (with their pose, when known, as `position`).
    pub added_instances: Vec<InstanceEntry>,
}

impl ModelChange {
    /// The change as a world-model delta (recovery only adds instances, never removes them).
    pub fn delta(&self) -> WorldDelta {
        WorldDelta {
            state_changes: self.state_changes.clone(),
            added_instances: self.added_instances.clone(),
            removed_instances: Vec::new(),
        }
    }

    /// Applies the change to a scene file (the world model part); refused, leaving the file as it
    /// was, when the file does not hold what the change expects.
    pub fn apply_to(&self, file: &mut SceneFile) -> Result<(), Misfit> {
        self.delta().apply(file)
    }

    /// Undoes the change on a scene file it was applied to.
    pub fn revert(&self, file: &mut SceneFile) -> Result<(), Misfit> {
        self.delta().inverse().apply(file)
    }
}

/// The outcome of a rebuttal: the report for the person, and, when the model changed, the
/// change and the new scene.
#[derive(Debug, Clone)]
pub struct Recovered {
    pub report: RecoverReport,
    pub change: Option<ModelChange>,
    pub scene: Option<Scene>,
}

/// Explains `query`, then recovers from `rebuttal`. When the oracle fails at any point, the
/// embedded lexical oracle gives the whole answer instead (the explanation too) and the
/// explanation says `degraded`.
pub fn recover(
    scene: &Scene,
    query: &str,
    rebuttal: &str,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
) -> Result<Recovered, QueryError> {
    recover_answered(scene, query, &[], rebuttal, oracle, options)
}

/// [`recover`] from the explanation of a turn continued with answers to clarifying questions
/// (see [`explain_answered`]).
pub fn recover_answered(
    scene: &Scene,
    query: &str,
    answers: &[String],
    rebuttal: &str,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
) -> Result<Recovered, QueryError> {
    check_query(rebuttal)?;
    let mut explanation = explain_answered(scene, query, answers, oracle, options.explain)?;
    let mut lexical = LexicalOracle::new();
    let outcome = if explanation.degraded {
        respond(scene, &explanation, rebuttal, &mut lexical, options)
    } else {
        match respond(scene, &explanation, rebuttal, oracle, options) {
            Ok(outcome) => Ok(outcome),
            Err(failure) => {
                // One source per answer: the embedded oracle gives the explanation too.
                explanation = explain_answered(scene, query, answers, &mut lexical, options.explain)?;
                explanation.degraded = true;
                explanation.degraded_reason = Some(failure.to_string());
                respond(scene, &explanation, rebuttal, &mut lexical, options)
            }
        }
    };
    let outcome = outcome
        .unwrap_or_else(|e| Outcome::refused(RecoveryCase::None, format!("I could not read what you said: {e}")));
    Ok(finish(scene, explanation, rebuttal, outcome))
}

/// What one recovery case produced, before it is turned into a new scene.
#[derive(Debug, Clone)]
pub(crate) struct Outcome {
    pub case: RecoveryCase,
    pub state_changes: Vec<StateChange>,
    pub added_instances: Vec<InstanceEntry>,
    pub movement_suggestion: Option<MovementSuggestion>,
    pub explanation: String,
    pub refusal: Option<String>,
    /// The ground action the person wants, to say whether it is possible now.
    pub wanted: Option<String>,
}

impl Outcome {
    pub(crate) fn refused(case: RecoveryCase, reason: String) -> Self {
        Outcome {
            case,
            state_changes: Vec::new(),
            added_instances: Vec::new(),
            movement_suggestion: None,
            explanation: String::new(),
            refusal: Some(reason),
            wanted: None,
        }
    }
}

fn respond(
    scene: &Scene,
    explanation: &Explanation,
    rebuttal: &str,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
) -> Result<Outcome, OracleError> {
    let namer = Namer::new(scene, options.explain.use_dictionary);
    match explanation.divergence {
        Some(Divergence::SpecificAction) => overwrite::overwrite(scene, explanation, rebuttal, oracle, options),
        Some(Divergence::SpecificObject) | Some(Divergence::False) => {
            localize::localize(scene, explanation, rebuttal, oracle, options)
        }
        Some(Divergence::GeneralObject) => Ok(Outcome::refused(
            RecoveryCase::None,
            match &explanation.query_object {
                Some(o) => format!(
                    "I can't fix this myself: I would have to learn what {} is, and an expert has to teach me new objects",
                    with_indefinite_article(o)
                ),
                None => "I can't fix this myself: an expert has to teach me new objects".into(),
            },
        )),
        Some(Divergence::GeneralAction) => Ok(Outcome::refused(
            RecoveryCase::None,
            format!(
                "I can't fix this myself: I have no skill to {}{}, and an expert has to teach me new skills",
                explanation.query_action.as_deref().unwrap_or("do that"),
                explanation.object_instance.as_deref().map(|o| format!(" {}", namer.object(o))).unwrap_or_default()
            ),
        )),
        None => Ok(Outcome::refused(
            RecoveryCase::None,
            "I asked you a question first; please answer it, then tell me what is wrong".into(),
        )),
    }
}

/// Applies an outcome: the new scene, validated, and what became possible.
fn finish(scene: &Scene, explanation: Explanation, rebuttal: &str, outcome: Outcome) -> Recovered {
    let namer = Namer::new(scene, true);
    let change = ModelChange {
        case: outcome.case,
        rebuttal: rebuttal.to_owned(),
        state_changes: outcome.state_changes.clone(),
        added_instances: outcome.added_instances.clone(),
    };
    let mut recovery = Recovery {
        case: outcome.case,
        state_changes: outcome.state_changes.clone(),
        added_instances: outcome.added_instances.iter().map(|i| i.id.clone()).collect(),
        movement_suggestion: outcome.movement_suggestion.clone(),
        now_available: Vec::new(),
        explanation: outcome.explanation.clone(),
        accepted: false,
        refusal: outcome.refusal.clone(),
    };
    let changed = !change.state_changes.is_empty() || !change.added_instances.is_empty();
    if let Some(reason) = &outcome.refusal {
        recovery.explanation = capitalise(&format!("{reason}."));
        recovery.state_changes.clear();
        recovery.added_instances.clear();
        return Recovered { report: RecoverReport { explanation, recovery }, change: None, scene: None };
    }
    if !changed {
        return Recovered { report: RecoverReport { explanation, recovery }, change: None, scene: None };
    }
    let mut file = scene.file.clone();
    let next = match change
        .apply_to(&mut file)
        .map_err(|e| e.to_string())
        .and_then(|()| scene.rebuilt(file).map_err(|e| e.to_string()))
    {
        Ok(next) => next,
        // Everything was checked against the scene before; should the rebuilt scene still not
        // validate, the model is left as it was and the person is told.
        Err(e) => {
            recovery.explanation = format!("I could not update my model safely, so I left it as it was ({e}).");
            recovery.refusal = Some(e);
            recovery.state_changes.clear();
            recovery.added_instances.clear();
            return Recovered { report: RecoverReport { explanation, recovery }, change: None, scene: None };
        }
    };
    // What became possible: the available actions over the objects the change touched.
    let mut touched: Vec<String> = change
        .state_changes
        .iter()
        .filter_map(|c| parse_atom(&c.literal).ok())
        .flat_map(|a| a.args)
        .chain(change.added_instances.iter().map(|i| i.id.clone()))
        .collect();
    touched.sort();
    touched.dedup();
    let available = |s: &Scene| {
        if touched.is_empty() {
            s.grounder.available_actions(&s.state)
        } else {
            let ids: Vec<_> = touched.iter().filter_map(|t| s.grounder.object(t)).collect();
            s.grounder.available_involving(&s.state, &ids)
        }
    };
    let before = available(scene);
    recovery.now_available = available(&next).into_iter().filter(|a| !before.contains(a)).collect();
    if let Some(wanted) = &outcome.wanted {
        let words: Vec<&str> = wanted.trim_matches(['(', ')']).split_whitespace().collect();
        if let Some((schema, args)) = words.split_first() {
            let phrase = namer.action(schema, args);
            let possible = next
                .grounder
                .schema(schema)
                .and_then(|s| next.grounder.ground(s, args))
                .map(|a| next.grounder.assess(&next.state, &a));
            match possible {
                Some(a) if a.is_available() => recovery.explanation.push_str(&format!(" Now I can {phrase}.")),
                Some(a) => {
                    let reasons: Vec<String> = next
                        .grounder
                        .unmet_conditions(&a)
                        .iter()
                        .map(|u| match &u.literal {
                            Some((atom, needed)) => Namer::new(&next, true).literal(atom, !needed),
                            None => "a condition of it does not hold".to_owned(),
                        })
                        .collect();
                    recovery
                        .explanation
                        .push_str(&format!(" I still can't {phrase}, because I believe {}.", join_and(&reasons)));
                }
                None => {}
            }
        }
    }
    recovery.explanation = capitalise(recovery.explanation.trim());
    recovery.accepted = true;
    Recovered { report: RecoverReport { explanation, recovery }, change: Some(change), scene: Some(next) }
}
