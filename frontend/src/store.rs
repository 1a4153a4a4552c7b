//! The one store of what the page knows: the robot's model as the server reported it, the
//! conversation of this session and the state of the connection. Filled by the first load and
//! then by the event stream; components read it field by field and never keep model state of
//! their own.

use reactive_stores::Store;
use reconcile_core::scene::Scene;
use reconcile_core::wire::{
    ActionsReport, ConversationTurn, Explanation, HistoryEntry, HistoryReport, RecoverReport, RobotLinkStatus,
    RobotReport, SceneReport, WorldReport,
};
use std::sync::Arc;

/// Everything the page knows.
#[derive(Debug, Clone, Default, Store)]
pub struct Page {
    /// The last `GET /api/scene`: the scene as the robot believes it, the caller's role.
    pub report: Option<SceneReport>,
    /// The core's scene, built in the browser from `report` (for naming and answering locally).
    pub scene: Option<Arc<Scene>>,
    /// The world model: from the scene report, then from each `change` event.
    pub world: Option<WorldReport>,
    /// `GET /api/actions`.
    pub actions: Option<ActionsReport>,
    /// `GET /api/history`, then each `change` and `turn` event.
    pub history: Option<HistoryReport>,
    /// The robot's base, camera and link: from the scene report, then from `robot` events.
    pub robot: Option<RobotReport>,
    /// This session's conversation, oldest first.
    #[store(key: u64 = |turn| turn.id)]
    pub conversation: Vec<Turn>,
    pub connection: Connection,
    /// The newest model version the page has heard of (scene reports, `change` events): an
    /// older scene report arriving late is not adopted.
    pub model_version: u64,
    /// Whether answers are read aloud.
    pub speech_on: bool,
    /// The scene has loaded and the box is answerable.
    pub ready: bool,
    /// A question the page offers for the box to ask in (a tap on an object); the box takes it
    /// and clears it.
    pub draft: Option<String>,
    /// The wheelchair movement the latest recovery suggested, with the base it was suggested at.
    pub suggestion: Option<SuggestedMove>,
}

/// A movement a recovery suggested: `base_delta` (`[dx, dy, dyaw_degrees]` in the robot's frame)
/// from the base the robot had then, and in words. Once the robot has moved it no longer applies.
#[derive(Debug, Clone, PartialEq)]
pub struct SuggestedMove {
    pub from_base: Option<[f64; 3]>,
    pub base_delta: [f64; 3],
    pub text: String,
}

impl SuggestedMove {
    /// The delta to draw while the robot is still where the movement was suggested.
    pub fn delta_at(&self, base: Option<[f64; 3]>) -> Option<[f64; 3]> {
        (self.from_base == base).then_some(self.base_delta)
    }
}

/// How the page is connected to the robot's server.
#[derive(Debug, Clone, Default, PartialEq, Store)]
pub struct Connection {
    pub backend: Backend,
    pub stream: StreamState,
    /// The server's link to the robot (`robot_link` events, `/healthz`).
    pub robot_link: Option<RobotLinkStatus>,
    pub auth: Auth,
    /// Why the last load of the model failed, for a person, with "Try again".
    pub load_error: Option<String>,
}

/// Whether the robot's server answers.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub enum Backend {
    #[default]
    Unknown,
    Online,
    /// Unreachable: answers come from the core in the browser.
    Offline {
        reason: String,
    },
}

/// The event stream (`GET /api/events`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum StreamState {
    #[default]
    Idle,
    Connecting,
    Open,
    /// Dropped; the next attempt is in `delay_ms`.
    Reconnecting {
        attempt: u32,
        delay_ms: u32,
    },
}

/// Whether the page needs an access token.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Auth {
    /// Not known yet, or no token needed, or the token was accepted.
    #[default]
    Fine,
    /// The server answered 401: show the login field.
    Needed {
        /// A token was given and refused.
        refused: bool,
    },
}

/// One question of this session, with everything that followed it.
#[derive(Debug, Clone, PartialEq, Store)]
pub struct Turn {
    /// Local to this page, increasing.
    pub id: u64,
    pub query: String,
    /// When it was asked (RFC 3339).
    pub at: String,
    /// The choices the person made when the robot asked back, in order: candidate symbols.
    pub answers: Vec<String>,
    /// The robot's clarifying questions of this turn that were answered, with the choice made.
    pub asked: Vec<Asked>,
    /// The robot's latest reply.
    pub reply: Reply,
    /// What the person said against the explanation, oldest first.
    pub rebuttals: Vec<Rebuttal>,
    /// The language model's own answer, when it came after the robot had answered with its
    /// built-in matcher (the model missed the answer's deadline) and says something else.
    pub later: Option<Box<Explanation>>,
}

/// A clarifying question of a turn and the candidate the person chose.
#[derive(Debug, Clone, PartialEq)]
pub struct Asked {
    pub explanation: Explanation,
    pub on_tablet: bool,
    pub choice: String,
}

/// The robot's reply to a turn.
#[derive(Debug, Clone, PartialEq)]
pub enum Reply {
    Pending,
    Answered {
        explanation: Box<Explanation>,
        /// Answered by the core in the browser because the server was unreachable.
        on_tablet: bool,
    },
    Failed {
        message: String,
    },
}

impl Reply {
    /// The explanation, once there is one.
    pub fn explanation(&self) -> Option<&Explanation> {
        match self {
            Reply::Answered { explanation, .. } => Some(explanation),
            _ => None,
        }
    }
}

/// A rebuttal and what became of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Rebuttal {
    pub id: u64,
    pub text: String,
    pub at: String,
    pub outcome: RebuttalOutcome,
}

/// The server's answer to a rebuttal.
#[derive(Debug, Clone, PartialEq)]
pub enum RebuttalOutcome {
    Pending,
    Done(Box<RecoverReport>),
    Failed { message: String },
}

impl Page {
    /// A page that knows nothing yet; `speech_on` from the stored preference.
    pub fn new(speech_on: bool) -> Self {
        Page { speech_on, ..Page::default() }
    }

    /// Whether this caller may change the robot's model (rebut, undo). False until the server
    /// has said so, and false while it is offline: the server is the only writer.
    pub fn may_change_model(&self) -> bool {
        self.report.as_ref().is_some_and(|r| r.may_change_model)
    }

    /// The explanation the page is currently about: the latest turn's answer.
    pub fn current_explanation(&self) -> Option<&Explanation> {
        self.conversation.iter().rev().find_map(|t| t.reply.explanation())
    }
}

/// Records a change of the world model in the history: the entry itself, and on an undo the
/// mark on the change it reverts.
pub fn record_change(history: &mut HistoryReport, change: &HistoryEntry) {
    if let Some(target) = change.undoes
        && let Some(undone) = history.changes.iter_mut().find(|c| c.id == target)
    {
        undone.undone_by = Some(change.id);
    }
    match history.changes.iter_mut().find(|c| c.id == change.id) {
        Some(existing) => *existing = change.clone(),
        None => history.changes.push(change.clone()),
    }
    history.changes.sort_by_key(|c| c.id);
}

/// Records a conversation turn of anyone in the history, keeping the latest `keep`.
/// Gives a later answer of the language model (a turn that `follows` another) to the newest turn
/// of this session that asked the same question and got the built-in matcher's answer; returns
/// whether one took it.
pub fn attach_later(conversation: &mut [Turn], later: &ConversationTurn) -> bool {
    if later.follows.is_none() {
        return false;
    }
    let waiting = conversation.iter_mut().rev().find(|turn| {
        turn.later.is_none()
            && turn.query == later.query
            && turn.answers == later.answers
            && matches!(&turn.reply, Reply::Answered { explanation, on_tablet: false } if explanation.degraded)
    });
    match waiting {
        Some(turn) => {
            turn.later = Some(Box::new(later.explanation.clone()));
            true
        }
        None => false,
    }
}

pub fn record_turn(history: &mut HistoryReport, turn: ConversationTurn, keep: usize) {
    if history.turns.iter().any(|t| t.id == turn.id) {
        return;
    }
    history.turns.push(turn);
    let excess = history.turns.len().saturating_sub(keep);
    history.turns.drain(..excess);
}

/// The change `POST /api/undo` would revert: the latest change that is not an undo and was not
/// undone (the server's rule).
pub fn undo_target(history: &HistoryReport) -> Option<&HistoryEntry> {
    let undone = |id: i64| history.changes.iter().any(|c| c.undoes == Some(id));
    history
        .changes
        .iter()
        .rev()
        .find(|c| c.kind != reconcile_core::wire::ChangeKind::Undo && c.undone_by.is_none() && !undone(c.id))
}
