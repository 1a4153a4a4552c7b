//! The types that cross the outside contract (docs/CONTRACT.md sections 2, 3 and 5) as JSON. They are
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

/// The answer of `reconcile explain` and `POST /api/explain` (docs/CONTRACT.md section 3).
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

/// The answer of `reconcile actions` and `GET /api/actions` (docs/CONTRACT.md section 2).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ActionsReport {
    pub available: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub blocked: Option<BTreeMap<String, Vec<String>>>,
}

/// [`ActionsReport`] with the count of blocked actions it left out, as `reconcile actions` and
/// `GET /api/actions` answer (docs/CONTRACT.md section 2): `omitted` only when some were (those
/// that can never become available, and those outside the page `limit` and `offset` chose).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ActionsPage {
    #[serde(flatten)]
    pub report: ActionsReport,
    #[serde(skip_serializing_if = "Option::is_none", default)]
    pub omitted: Option<u64>,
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

/// Which recovery applies (docs/CONTRACT.md section 3, `recover`).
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

/// The body of `POST /api/explain`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ExplainRequest {
    pub query: String,
    /// Answers to the clarifying questions of this same turn, in the order they were asked: each
    /// is one of the `candidates` the robot offered (a class, an instance id or a ground action).
    /// The pipeline takes an answer where a question's candidates include it; an answer that fits
    /// no question is ignored (and the trace says so), so a stale answer never picks anything.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub answers: Vec<String>,
}

/// The body of `POST /api/recover`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RecoverRequest {
    pub query: String,
    pub rebuttal: String,
    /// The answers that led to the explanation being rebutted (as in [`ExplainRequest`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub answers: Vec<String>,
}

/// What the web app needs to draw and name things (`GET /api/scene`): the scene as the robot now
/// believes it, loadable by [`crate::scene::load_scene`] in the browser (the domain inline), and
/// what the caller may do and see.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneReport {
    /// The live model's version (the number of changes applied since the scene was loaded).
    pub model_version: u64,
    /// `operator`, `viewer`, or `local` (no tokens configured: the local operator).
    pub role: String,
    /// Whether this caller may change the robot's model (recover, undo, move the base).
    pub may_change_model: bool,
    /// Whether `scene.twin.truth` holds the twin's ground truth. When it does not, the truth is
    /// cut down to what the robot believes: the poses of the instances of its world model, and its
    /// own state.
    pub truth_visible: bool,
    /// The scene file with the live world model, the domain inline.
    pub scene: crate::scene::SceneFile,
    /// The robot's link, base pose and what its camera sees.
    pub robot: RobotReport,
}

/// The state of the server's link to the robot (`robot_link` of `GET /healthz` and of the
/// `robot_link` event).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RobotLinkStatus {
    /// `twin` (the scene's digital twin) or `rosbridge`.
    pub kind: String,
    /// Whether the robot is reachable now. When it is not, the server answers from the last
    /// known world model.
    pub connected: bool,
    /// For a person: what the link is doing ("connected to ws://...", "reconnecting in 2 s; answering
    /// from the last known model").
    pub detail: String,
    /// When the robot's world model was last received (RFC 3339), if it ever was.
    #[serde(default)]
    pub last_model_at: Option<String>,
}

/// The answer of `GET /healthz`: `{"status": "ok"}` and, beyond the contract, the robot link and
/// the live model's version (the number of changes applied since the scene was loaded).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct HealthReport {
    pub status: String,
    #[serde(default)]
    pub robot_link: Option<RobotLinkStatus>,
    #[serde(default)]
    pub model_version: u64,
}

/// Why the world model changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChangeKind {
    /// A rebuttal was accepted (`POST /api/recover`).
    Recovery,
    /// An operator undid an earlier change (`POST /api/undo`).
    Undo,
    /// The robot sent a world model that differs from the live one (the ROS bridge).
    Robot,
}

impl ChangeKind {
    /// The snake-case name, as stored and sent.
    pub fn code(self) -> &'static str {
        match self {
            ChangeKind::Recovery => "recovery",
            ChangeKind::Undo => "undo",
            ChangeKind::Robot => "robot",
        }
    }
}

/// One accepted change of the live world model (`GET /api/history`, the `change` event).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryEntry {
    /// The change's number: changes are applied in this order.
    pub id: i64,
    pub kind: ChangeKind,
    /// The role and token name that made it (`operator`, `viewer`, `local` without tokens,
    /// `robot` for the robot link).
    pub who: String,
    /// Wall-clock time of the server when it was accepted, RFC 3339 UTC.
    pub at: String,
    #[serde(default)]
    pub query: Option<String>,
    #[serde(default)]
    pub rebuttal: Option<String>,
    #[serde(default)]
    pub case: Option<RecoveryCase>,
    /// What changed in the state, deletions first: only literals that really changed.
    pub state_changes: Vec<StateChange>,
    pub added_instances: Vec<WorldInstance>,
    #[serde(default)]
    pub removed_instances: Vec<WorldInstance>,
    /// The whole state before and after the change.
    pub state_before: Vec<String>,
    pub state_after: Vec<String>,
    /// For an undo: the change it reverts.
    #[serde(default)]
    pub undoes: Option<i64>,
    /// For a change that was undone: the undo that reverted it.
    #[serde(default)]
    pub undone_by: Option<i64>,
    /// For a change by the robot: the person's corrections that its fresh observations overrode
    /// (docs/CONTRACT.md section 5.7, "Corrections stay"). Left out when there are none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub conflicts: Vec<CorrectionConflict>,
}

/// A person's correction that a fresh observation of the robot contradicted. The observation is
/// adopted, and the conflict is recorded with the robot's change and announced (the `conflict`
/// event), so that nobody's word is dropped silently.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct CorrectionConflict {
    /// The literal, e.g. `(open microwave$5)`, or the instance id the two disagree on.
    pub subject: String,
    /// `literal` or `instance`.
    pub kind: String,
    /// The change that made the correction (a recovery, or an undo of a robot change).
    pub correction: i64,
    /// What the correction holds: the literal is true (the instance is there), or not.
    pub corrected: bool,
    /// What the robot now observes.
    pub observed: bool,
    /// Why the observation counts as fresh: `changed` (the robot's own value of it changed since
    /// its previous report) or `acknowledged` (the robot said it had applied the correction).
    pub evidence: String,
}

/// The answer of `GET /api/history` with paging: a [`HistoryReport`] (the same `changes` and
/// `turns`, so callers that read only those keep working) and where the next, older page starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryPage {
    /// The page's changes, oldest first (as [`HistoryReport::changes`]); pages go from the
    /// newest changes back.
    pub changes: Vec<HistoryEntry>,
    pub turns: Vec<ConversationTurn>,
    /// The live model's version the page was read at.
    pub model_version: u64,
    /// Give it as `?before=` for the next older page; `null` when there are no older changes.
    pub next_cursor: Option<i64>,
}

/// A conflict between the person's corrections and the robot's observations, as the `conflict`
/// event of `GET /api/events` carries it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ConflictEvent {
    /// `conflict`.
    #[serde(rename = "type")]
    pub kind: String,
    pub model_version: u64,
    /// The robot's change that adopted the observations.
    pub change: i64,
    pub conflicts: Vec<CorrectionConflict>,
}

/// Which request a conversation turn answered.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TurnKind {
    Explain,
    Recover,
}

/// One turn of the conversation log: a question (and rebuttal) and the robot's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConversationTurn {
    pub id: i64,
    pub kind: TurnKind,
    pub who: String,
    pub at: String,
    pub query: String,
    /// The answers to clarifying questions this turn was asked with.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub answers: Vec<String>,
    #[serde(default)]
    pub rebuttal: Option<String>,
    pub explanation: Explanation,
    #[serde(default)]
    pub recovery: Option<Recovery>,
    /// The change the turn led to, if the model changed.
    #[serde(default)]
    pub change_id: Option<i64>,
    /// A later answer: the language model's own answer to the explain turn of this id, which
    /// the embedded matcher answered when the model missed the answer's deadline. Only sent when
    /// the model's answer differs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub follows: Option<i64>,
}

/// The answer of `GET /api/history`: every change in order, and the latest conversation turns.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HistoryReport {
    pub changes: Vec<HistoryEntry>,
    pub turns: Vec<ConversationTurn>,
}

/// The answer of `POST /api/undo`: the undo recorded, and the world model after it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UndoReport {
    pub undo: HistoryEntry,
    pub world: WorldReport,
}

/// The body of `POST /api/robot/move`: a base movement in the robot's frame, as in
/// [`MovementSuggestion::base_delta`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MoveRequest {
    pub base_delta: [f64; 3],
}

/// The robot as the server knows it (`GET /api/robot`, `POST /api/robot/move`, the `robot`
/// event).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotReport {
    pub link: RobotLinkStatus,
    /// The base pose `[x, y, yaw_degrees]`, when known.
    #[serde(default)]
    pub base: Option<[f64; 3]>,
    /// The instance ids the camera sees from there (the twin's perception), when known.
    #[serde(default)]
    pub visible: Vec<String>,
    /// The number of camera frames received; the latest is at `GET /api/robot/camera`.
    #[serde(default)]
    pub camera_frames: u64,
}

/// The world-model message a robot publishes to the server (ROS bridge: the `data` of a
/// `std_msgs/String` on the world-model topic), format `reconcile-world/1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotWorldMessage {
    pub format: String,
    pub instances: Vec<WorldInstance>,
    pub state: Vec<String>,
    /// The base pose `[x, y, yaw_degrees]` in the scene's frame, if the robot knows it.
    #[serde(default)]
    pub base: Option<[f64; 3]>,
    /// The `model_version` of the latest `reconcile-change/1` message the robot has applied to
    /// its own model, if it applies them: its report of every correction up to there is then
    /// fresh evidence.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acknowledged_change: Option<u64>,
}

/// The format tag of [`RobotWorldMessage`].
pub const ROBOT_WORLD_FORMAT: &str = "reconcile-world/1";

/// What the server publishes to the robot after every change of the live model (ROS bridge: the
/// `data` of a `std_msgs/String` on the change topic), format `reconcile-change/1`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotChangeMessage {
    pub format: String,
    /// The live model's version after the change (the change's id).
    pub model_version: u64,
    /// The change; `null` in the message sent when the link (re)connects, which only says what
    /// the model is now.
    pub change: Option<HistoryEntry>,
    /// The whole live world model after the change (`format` `reconcile-world/1`, without `base`).
    pub world: RobotWorldMessage,
}

/// The format tag of [`RobotChangeMessage`].
pub const ROBOT_CHANGE_FORMAT: &str = "reconcile-change/1";

/// What the server pushes to every browser on `GET /api/events` (server-sent events; the SSE
/// event name is the `type`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ServerEvent {
    /// The live world model changed (a recovery, an undo, the robot).
    Change { model_version: u64, change: Box<HistoryEntry>, world: WorldReport },
    /// A question was answered.
    Turn { turn: Box<ConversationTurn> },
    /// The robot link connected, dropped, or is reconnecting.
    RobotLink { status: RobotLinkStatus },
    /// The robot moved or perceived.
    Robot { robot: RobotReport },
}

// ----- `reconcile eval` (docs/CONTRACT.md section 3) -----

/// One field that did not match.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Difference {
    pub field: String,
    pub expected: String,
    pub actual: String,
}

/// One judged answer: an episode in one run.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunRecord {
    pub episode: String,
    pub unit: String,
    /// 1-based.
    pub run: usize,
    /// The structured judgement.
    pub correct: bool,
    pub differences: Vec<Difference>,
    /// The model-as-judge label, when one was asked; `None` also when its answer did not parse.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub judge_label: Option<bool>,
    /// What the person read.
    pub reply: String,
    /// The configured oracle did not answer and the embedded matcher did (`degraded`).
    #[serde(default)]
    pub degraded: bool,
    /// Why, when it did not: the fallback's cause (`deadline`, `unreachable`, `ungrounded`,
    /// `invalid`; [`crate::llm::FallbackCause`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fallback: Option<String>,
}

/// Accuracy of one unit. `n` counts judged answers: the unit's episodes times the runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct UnitScore {
    pub n: usize,
    pub correct: usize,
    pub accuracy: f64,
    /// Episodes of the unit (`n / runs`).
    pub episodes: usize,
    /// Accuracy by the model as judge over the answers it labelled, when it was asked.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub judge_accuracy: Option<f64>,
    /// How many of the `n` answers came from the embedded matcher because the configured oracle
    /// failed (`degraded`); always 0 for the embedded matcher itself.
    #[serde(default)]
    pub degraded: usize,
    /// The `degraded` answers by cause (`deadline`, `unreachable`, `ungrounded`, `invalid`),
    /// only the causes that occurred.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub fallbacks: BTreeMap<String, usize>,
}

/// One wrong answer.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Failure {
    pub episode: String,
    pub unit: String,
    pub run: usize,
    pub differences: Vec<Difference>,
    pub reply: String,
}

/// How well the structured judge and the model as judge agree.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JudgeAgreement {
    /// Answers both judges labelled.
    pub labelled: usize,
    /// Answers whose model-as-judge reply did not parse.
    pub unparsed: usize,
    /// Share of labelled answers on which the judges agree.
    pub agreement: f64,
    /// Cohen's kappa; `null` when it is undefined (nothing labelled).
    pub kappa: Option<f64>,
}

/// The answer of `reconcile eval`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EvalReport {
    pub episodes: usize,
    pub runs: usize,
    pub units: BTreeMap<String, UnitScore>,
    pub failures: Vec<Failure>,
    /// Who answered: `reconcile (lexical)`, `reconcile (llm)`, `naive llm`.
    pub system: String,
    /// Whether the scene dictionaries were used (`false`: experiment B2's ablation).
    pub dictionary: bool,
    /// True when every run necessarily gives the same answers (the embedded oracle).
    pub deterministic: bool,
    /// Accuracy over every judged answer.
    pub overall: UnitScore,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub judge: Option<JudgeAgreement>,
}
