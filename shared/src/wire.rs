//! The types that cross the outside contract (CONTRACT sections 2, 3 and 5) as JSON. They are
//! the only types that derive `Serialize` for the wire; the CLI, the server and the web app all
//! use them, so the ends cannot drift.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;

/// The five divergences between the person's and the robot's models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Divergence {
    /// The object class is unknown to the robot (object database).
    #[serde(rename = "D_GO")]
    GeneralObject,
    /// The class is known, but no instance is in the world model.
    #[serde(rename = "D_SO")]
    SpecificObject,
    /// The robot has no trained skill for this action on this object.
    #[serde(rename = "D_GA")]
    GeneralAction,
    /// The action is blocked by unmet preconditions in the current state.
    #[serde(rename = "D_SA")]
    SpecificAction,
    /// False divergence: the action is available after all.
    #[serde(rename = "FD")]
    False,
}

impl Divergence {
    /// The contract's code: `D_GO`, `D_SO`, `D_GA`, `D_SA`, `FD`.
    pub fn code(self) -> &'static str {
        match self {
            Divergence::GeneralObject => "D_GO",
            Divergence::SpecificObject => "D_SO",
            Divergence::GeneralAction => "D_GA",
            Divergence::SpecificAction => "D_SA",
            Divergence::False => "FD",
        }
    }
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.code())
    }
}

/// One search step of the pipeline, for showing how the answer was found.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TraceStep {
    /// 1 to 4, the paper's search steps; 0 for reading the query.
    pub step: u8,
    /// Which model was searched: `query`, `object_database`, `action_graph.available`,
    /// `world_model`, `action_graph.blocked`.
    pub model: String,
    /// What was found, in a short sentence for a researcher.
    pub finding: String,
}

/// The answer of `reconcile explain` and `POST /api/explain` (CONTRACT section 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Explanation {
    /// `null` only when the robot asks a clarifying question (`candidates` is then non-empty).
    pub divergence: Option<Divergence>,
    pub query_action: Option<String>,
    pub query_object: Option<String>,
    pub action: Option<String>,
    pub object_class: Option<String>,
    pub object_instance: Option<String>,
    pub blocked_action: Option<String>,
    pub unmet_preconditions: Vec<String>,
    pub explanation: String,
    pub oracle: String,
    pub degraded: bool,
    /// Why the configured oracle was not used (`degraded: true`).
    #[serde(default)]
    pub degraded_reason: Option<String>,
    /// For `FD`: the ground action that is available.
    #[serde(default)]
    pub available_action: Option<String>,
    /// For `D_SA`: the shortest sequence of ground actions, each available in turn, after which
    /// `blocked_action` is available (empty if none was found within a few steps).
    #[serde(default)]
    pub enabling_actions: Vec<String>,
    /// When the query is ambiguous: the robot's symbols it may mean (classes, instances or
    /// actions); `explanation` then asks which one.
    #[serde(default)]
    pub candidates: Vec<String>,
    /// How the answer was found, step by step.
    #[serde(default)]
    pub trace: Vec<TraceStep>,
}

/// The answer of `reconcile actions` and `GET /api/actions` (CONTRACT section 2).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ActionsReport {
    pub available: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub blocked: Option<BTreeMap<String, Vec<String>>>,
}

/// The robot's current world model (`GET /api/world`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct WorldReport {
    pub instances: Vec<WorldInstance>,
    pub state: Vec<String>,
}

/// One instance of the world model.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct WorldInstance {
    pub id: String,
    pub class: String,
}

/// The error body of every 4xx/5xx answer of the server, and of `--format json` failures.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ErrorBody {
    pub error: String,
}

/// Which recovery applies (CONTRACT section 3, `recover`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RecoveryCase {
    /// `D_SA`: the person's rebuttal overwrites the symbolic state.
    StateOverwrite,
    /// `D_SO` (and `FD` where the person insists): find the object the robot failed to see.
    ObjectLocalization,
    /// `D_GO` and `D_GA`: new knowledge or a new skill is needed, from an expert.
    None,
}

/// Whether a literal is added to or deleted from the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChangeOp {
    Add,
    Del,
}

/// One change of the symbolic state.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct StateChange {
    pub op: ChangeOp,
    pub literal: String,
    /// Why this literal changes: `asserted` (the person said so) or `implied` (it contradicts
    /// what was asserted, by the domain's own effects).
    #[serde(default = "asserted")]
    pub reason: String,
}

fn asserted() -> String {
    "asserted".into()
}

/// A wheelchair movement that should give the camera a clear view.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MovementSuggestion {
    /// `[dx, dy, dyaw_degrees]` in the robot's frame at its current pose: dx forward, dy to the
    /// left, dyaw counter-clockwise.
    pub base_delta: [f64; 3],
    pub text: String,
    /// The twin re-perceived the scene from the suggested pose and detected the object.
    pub verified: bool,
}

/// The recovery half of `reconcile recover` and `POST /api/recover`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Recovery {
    pub case: RecoveryCase,
    pub state_changes: Vec<StateChange>,
    pub added_instances: Vec<String>,
    pub movement_suggestion: Option<MovementSuggestion>,
    /// Ground actions available after the change that were not before.
    pub now_available: Vec<String>,
    pub explanation: String,
    /// Whether the robot's model changed.
    #[serde(default)]
    pub accepted: bool,
    /// When the rebuttal was refused: why, for a person.
    #[serde(default)]
    pub refusal: Option<String>,
}

/// The answer of `reconcile recover` and `POST /api/recover`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecoverReport {
    pub explanation: Explanation,
    pub recovery: Recovery,
}
