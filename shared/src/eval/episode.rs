//! The episode files of `assets/episodes/` (format `reconcile-episodes/1`, described in
//! `assets/episodes/README.md`): one file per unit, each episode a scene, a query, an optional
//! rebuttal and the ground truth written by reasoning about the robot's models.
//!
//! Like the scene file, this is a file format, read here and validated; the harness's answer
//! is in [`super::report`].

use crate::wire::{ChangeOp, Divergence, RecoveryCase};
use serde::{Deserialize, Deserializer, Serialize};
use std::collections::BTreeSet;
use thiserror::Error;

/// The only format this version reads.
pub const EPISODES_FORMAT: &str = "reconcile-episodes/1";

/// One episode file: a unit and its episodes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EpisodeFile {
    pub format: String,
    /// The unit every episode of the file belongs to (`object_localization`, ...).
    pub unit: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    pub episodes: Vec<Episode>,
}

/// One human-robot interaction and its ground truth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Episode {
    /// Unique over the dataset, for failures and CSV rows.
    pub id: String,
    /// The scene file, relative to the episode file.
    pub scene: String,
    /// The person's first question.
    pub query: String,
    /// What the person answers to the explanation; the robot then runs its recovery.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebuttal: Option<String>,
    /// What the episode exercises: `synonym`, `misleading_adjective`, `dictionary`,
    /// `several_instances`, `movement`, `direct_add`, ...
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tags: Vec<String>,
    pub expected: Expected,
    /// The reference explanation in English, for a person or a model as judge.
    pub reference: String,
    /// The reference answer to the rebuttal, when there is one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_recovery: Option<String>,
    /// Why the ground truth is what it is, for the next person who reads the dataset.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// The ground truth of the explanation (and the recovery). A field that is absent is not judged;
/// `null` means the answer must have none (`"divergence": null`: a clarifying question).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expected {
    #[serde(default, deserialize_with = "present", skip_serializing_if = "Option::is_none")]
    pub divergence: Option<Option<Divergence>>,
    #[serde(default, deserialize_with = "present", skip_serializing_if = "Option::is_none")]
    pub object_class: Option<Option<String>>,
    #[serde(default, deserialize_with = "present", skip_serializing_if = "Option::is_none")]
    pub object_instance: Option<Option<String>>,
    #[serde(default, deserialize_with = "present", skip_serializing_if = "Option::is_none")]
    pub blocked_action: Option<Option<String>>,
    /// Compared as sets of literals.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unmet_preconditions: Option<Vec<String>>,
    /// What a clarifying question offers, compared as a set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub candidates: Option<Vec<String>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub recovery: Option<ExpectedRecovery>,
}

/// The ground truth of a recovery.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExpectedRecovery {
    pub case: RecoveryCase,
    pub outcome: Outcome,
    /// For `state_overwritten`: exactly these changes (asserted and implied), as a set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub state_changes: Option<Vec<ExpectedChange>>,
    /// For `verified_movement` and `added_directly`: this instance must be among those added.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub added_instance: Option<String>,
    /// For a direct add with a fresh id: an instance of this class must be added.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub added_class: Option<String>,
    /// Ground actions that must be available afterwards (a subset of `now_available`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub now_available: Option<Vec<String>>,
}

/// What the recovery achieved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The rebuttal overwrote the symbolic state.
    StateOverwritten,
    /// A wheelchair movement, checked in the twin, let perception add the object.
    VerifiedMovement,
    /// No movement helps (or there is no twin): the object was added directly.
    AddedDirectly,
    /// Nothing changed: the robot refused (D_GO, D_GA, or a rebuttal it cannot ground).
    Unchanged,
}

impl Outcome {
    pub fn code(self) -> &'static str {
        match self {
            Outcome::StateOverwritten => "state_overwritten",
            Outcome::VerifiedMovement => "verified_movement",
            Outcome::AddedDirectly => "added_directly",
            Outcome::Unchanged => "unchanged",
        }
    }
}

/// One expected change of the state.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExpectedChange {
    pub op: ChangeOp,
    pub literal: String,
}

/// `Some(value)` when the field is present, even as `null`.
fn present<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Option<Option<T>>, D::Error> {
    Option::<T>::deserialize(d).map(Some)
}

/// An episode file that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum EpisodeError {
    #[error("{file}: not a valid episode file: {reason}")]
    Shape { file: String, reason: String },
    #[error("{file}: unknown format `{format}`; this version reads `{EPISODES_FORMAT}`")]
    Format { file: String, format: String },
    #[error("{file}: episode `{id}`: {reason}")]
    Episode { file: String, id: String, reason: String },
    #[error("episode id `{id}` is used twice (in {first} and {second})")]
    DuplicateId { id: String, first: String, second: String },
}

/// Reads and checks one episode file's text.
pub fn parse_episode_file(file_name: &str, text: &str) -> Result<EpisodeFile, EpisodeError> {
    let file: EpisodeFile = serde_json::from_str(text)
        .map_err(|e| EpisodeError::Shape { file: file_name.to_owned(), reason: e.to_string() })?;
    if file.format != EPISODES_FORMAT {
        return Err(EpisodeError::Format { file: file_name.to_owned(), format: file.format });
    }
    if file.unit.trim().is_empty() {
        return Err(EpisodeError::Shape { file: file_name.to_owned(), reason: "the unit is empty".into() });
    }
    let mut seen = BTreeSet::new();
    for episode in &file.episodes {
        let fail = |reason: &str| EpisodeError::Episode {
            file: file_name.to_owned(),
            id: episode.id.clone(),
            reason: reason.to_owned(),
        };
        if episode.id.trim().is_empty() {
            return Err(fail("the id is empty"));
        }
        if !seen.insert(episode.id.as_str()) {
            return Err(fail("the id is used twice in this file"));
        }
        if episode.query.trim().is_empty() {
            return Err(fail("the query is empty"));
        }
        if episode.expected == Expected::default() {
            return Err(fail("the ground truth (`expected`) judges nothing"));
        }
        if episode.expected.recovery.is_some() && episode.rebuttal.is_none() {
            return Err(fail("a recovery is expected but there is no rebuttal"));
        }
    }
    Ok(file)
}
