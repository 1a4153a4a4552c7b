//! The live world model: its single owner.
//!
//! Readers take a snapshot (an `Arc` of an immutable [`Snapshot`]) and run the pipeline on it
//! without holding any lock. Writers (a recovery, an undo, the robot link) are serialized by
//! one async mutex, which also guards the [`Ledger`] of the person's corrections: a writer
//! computes the new scene from the current one, commits the change to the database, and only
//! then swaps the snapshot. A reader therefore sees the model before or after a change, never a
//! mix, and a change answered 200 is on disk. The write runs in its own task, so a client that
//! hangs up cannot cancel it between the commit and the swap.
//!
//! A recovery does not hold the lock while the oracle thinks (a language model may take
//! seconds): it computes on a snapshot, then takes the lock and commits only if the model is
//! still that snapshot's; otherwise it computes again on the new one (the last attempt holds the
//! lock throughout, so a recovery always ends).
//!
//! A snapshot holds no history: the changes are in the database, which answers the history a
//! page at a time and finds what an undo reverts, so a commit costs the same at change 100,000
//! as at change 10.

use super::error::{AppError, AppResult};
use super::robot::RobotLink;
use super::robot::merge::{Corrections, Observed};
use super::store::{NewChange, NewTurn, PageQuery, Store, StoreError, StoredChange};
use super::workers::{WorkError, Workers};
use axum::http::StatusCode;
use reconcile_core::llm::missed_deadline;
use reconcile_core::oracle::CameraFrame;
use reconcile_core::recover::WorldDelta;
use reconcile_core::scene::{InstanceEntry, Scene, SceneError, SceneFile, build_scene};
use reconcile_core::wire::{
    ActionsReport, ChangeKind, ConflictEvent, ConversationTurn, Explanation, HistoryEntry, HistoryPage,
    ROBOT_CHANGE_FORMAT, ROBOT_WORLD_FORMAT, RecoverReport, RobotChangeMessage, RobotWorldMessage, ServerEvent,
    TurnKind, WorldInstance, WorldReport,
};
use std::collections::HashMap;
use std::ops::ControlFlow;
use std::path::Path;
use std::sync::{Arc, OnceLock, RwLock};
use tokio::sync::{Mutex, broadcast};

/// How many times a recovery computes on a snapshot before it holds the lock while it computes.
const RECOVER_ATTEMPTS: usize = 3;

/// One version of the world model, immutable once published.
#[derive(Debug)]
pub struct Snapshot {
    pub scene: Arc<Scene>,
    /// The id of the last change applied (0: the scene as loaded).
    pub version: u64,
    pub world: WorldReport,
    actions: OnceLock<ActionsReport>,
}

impl Snapshot {
    fn new(scene: Scene, version: u64) -> Snapshot {
        let world = world_report(&scene);
        Snapshot { scene: Arc::new(scene), version, world, actions: OnceLock::new() }
    }

    /// The whole action graph of this version, computed once on first use.
    pub fn actions(&self) -> &ActionsReport {
        self.actions.get_or_init(|| {
            let graph = self.scene.grounder.full_graph(&self.scene.state);
            ActionsReport { available: graph.available, blocked: Some(graph.blocked.into_iter().collect()) }
        })
    }
}

fn world_report(scene: &Scene) -> WorldReport {
    WorldReport {
        instances: scene.instances.iter().map(|i| WorldInstance { id: i.id.clone(), class: i.class.clone() }).collect(),
        state: world_of(scene),
    }
}

/// Why the live model's scene could not be built.
#[derive(Debug, Clone, thiserror::Error)]
pub enum RebuildError {
    /// The world model (or another part of the scene) is not valid for the scene's domain.
    #[error("{0}")]
    Invalid(#[from] SceneError),
}

/// Builds a scene from a file whose domain is inline (the server makes it so at start).
pub fn rebuild(file_name: &str, file: SceneFile) -> Result<Scene, RebuildError> {
    let mut no_files = |name: &str| -> Result<String, String> {
        Err(format!("`{name}`: the live model's domain is inline; no file is read"))
    };
    Ok(build_scene(file_name, file, &mut no_files)?)
}

/// Why the database's changes could not be replayed onto the scene.
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    #[error(
        "stored change #{id} ({kind}, by {who} at {at}) no longer applies to this scene: {reason}. \
         Start with the scene file these changes were recorded against, or with another --db"
    )]
    Misfit { id: i64, kind: &'static str, who: String, at: String, reason: String },
    #[error("the stored changes do not apply to this scene")]
    DoesNotApply,
    #[error(transparent)]
    Store(#[from] StoreError),
}

impl ReplayError {
    fn misfit(change: &StoredChange, reason: impl std::fmt::Display) -> ReplayError {
        ReplayError::Misfit {
            id: change.id,
            kind: change.kind.code(),
            who: change.who.clone(),
            at: change.at.clone(),
            reason: reason.to_string(),
        }
    }
}

/// What the writers keep besides the model: the person's corrections in force, and what the
/// robot reported last (robot/merge.rs says how they meet).
#[derive(Debug, Default)]
pub struct Ledger {
    corrections: Corrections,
    observed: Option<Observed>,
}

/// What the server tells the browsers: the contract's events, and conflicts between the
/// person's corrections and the robot (a separate event, which pages that do not know it skip).
#[derive(Debug, Clone)]
pub enum Announcement {
    Event(ServerEvent),
    Conflict(ConflictEvent),
}

/// The live model and its writers' lock.
#[derive(Debug)]
pub struct LiveModel {
    current: RwLock<Arc<Snapshot>>,
    /// Held by every writer for the whole commit.
    writer: Mutex<Ledger>,
    store: Store,
    events: broadcast::Sender<Announcement>,
    /// Where every change is published (the robot link), once attached.
    robot: OnceLock<Arc<dyn RobotLink>>,
}

/// What a recovery answered, and the change it made, if any.
#[derive(Debug)]
pub struct RecoverOutcome {
    pub report: RecoverReport,
    pub change: Option<HistoryEntry>,
}

fn world_of(scene: &Scene) -> Vec<String> {
    scene.atoms.iter().map(ToString::to_string).collect()
}

/// The scene's world model with every stored change applied, and the corrections in force.
fn replayed(
    scene: &Scene,
    db: &Path,
    start_over: bool,
) -> Result<(Store, SceneFile, Corrections, u64, usize), ReplayError> {
    let mut file = scene.file.clone();
    let mut corrections = Corrections::default();
    // Only the kinds of changes are kept while replaying (an undo needs its target's).
    let mut kinds: HashMap<i64, ChangeKind> = HashMap::new();
    let (mut version, mut count) = (0, 0);
    let mut failure = None;
    let store = super::store::open(db, start_over, &mut |change| {
        if let Err(reason) = change.delta.apply(&mut file) {
            failure = Some(ReplayError::misfit(&change, reason));
            return ControlFlow::Break(());
        }
        let undone = change.undoes.and_then(|target| kinds.get(&target).map(|kind| (*kind, target)));
        corrections.record(change.kind, change.id, &change.delta, undone);
        kinds.insert(change.id, change.kind);
        version = change.id as u64;
        count += 1;
        ControlFlow::Continue(())
    })?;
    match failure {
        Some(failure) => Err(failure),
        None => Ok((store, file, corrections, version, count)),
    }
}

impl LiveModel {
    /// Opens the database at `db`, replays its changes over `scene` (whose domain must be
    /// inline) and publishes the result. A change that no longer fits the scene is an error
    /// naming it: nothing is dropped.
    pub fn open(scene: Scene, db: &Path, start_over: bool) -> Result<(LiveModel, usize), ReplayError> {
        let (store, file, corrections, version, count) = replayed(&scene, db, start_over)?;
        let scene = if count == 0 {
            scene
        } else {
            match rebuild(&scene.file_name, file) {
                Ok(rebuilt) => rebuilt,
                Err(_) => return Err(first_invalid(&scene, db)),
            }
        };
        let (events, _) = broadcast::channel(256);
        let live = LiveModel {
            current: RwLock::new(Arc::new(Snapshot::new(scene, version))),
            writer: Mutex::new(Ledger { corrections, observed: None }),
            store,
            events,
            robot: OnceLock::new(),
        };
        Ok((live, count))
    }

    /// From now on every change is published to `robot`. When the database held changes, the
    /// robot is told the model they made first (`change: null`): it may not know them.
    pub fn attach_robot(&self, robot: Arc<dyn RobotLink>) {
        let snapshot = self.snapshot();
        if snapshot.version > 0 {
            robot.publish_change(&robot_message(snapshot.version, None, &snapshot.world));
        }
        let _ = self.robot.set(robot);
    }

    /// The current version of the model.
    pub fn snapshot(&self) -> Arc<Snapshot> {
        match self.current.read() {
            Ok(current) => Arc::clone(&current),
            // A writer never panics while holding the lock (it only swaps an Arc), but if one
            // did, the value inside is still a whole snapshot.
            Err(poisoned) => Arc::clone(&poisoned.into_inner()),
        }
    }

    fn publish(&self, snapshot: Snapshot) {
        let snapshot = Arc::new(snapshot);
        match self.current.write() {
            Ok(mut current) => *current = snapshot,
            Err(poisoned) => *poisoned.into_inner() = snapshot,
        }
    }

    pub fn subscribe(&self) -> broadcast::Receiver<Announcement> {
        self.events.subscribe()
    }

    /// Sends an event to every connected browser (none listening is fine).
    pub fn announce(&self, event: ServerEvent) {
        let _ = self.events.send(Announcement::Event(event));
    }

    pub fn store(&self) -> &Store {
        &self.store
    }

    /// How many facts stand corrected by the person.
    #[cfg(test)]
    pub async fn corrections_in_force(&self) -> usize {
        self.writer.lock().await.corrections.len()
    }

    /// A page of the history, newest changes first (`before`: only changes older than that id;
    /// `after`: only changes newer than that id), with the latest `turns` conversation turns.
    pub async fn history_page(
        &self,
        before: Option<i64>,
        after: Option<i64>,
        limit: usize,
        turns: usize,
    ) -> Result<(HistoryPage, Vec<WorldReport>), StoreError> {
        let snapshot = self.snapshot();
        let query = PageQuery { version: snapshot.version, world: snapshot.world.clone(), before, after, limit, turns };
        let (page, turns) = self.store.history(query).await?;
        // Oldest first within the page, as `GET /api/history` always listed them.
        let (mut changes, mut worlds): (Vec<HistoryEntry>, Vec<WorldReport>) = page.changes.into_iter().unzip();
        changes.reverse();
        worlds.reverse();
        let page = HistoryPage { changes, turns, model_version: snapshot.version, next_cursor: page.next_before };
        Ok((page, worlds))
    }

    /// Every applied change, oldest first.
    #[cfg(test)]
    pub async fn history(&self) -> Result<Vec<HistoryEntry>, StoreError> {
        Ok(self.history_page(None, None, usize::MAX, 0).await?.0.changes)
    }

    /// Explains `query` on the current model and logs the turn.
    pub async fn explain(
        self: &Arc<Self>,
        workers: &Workers,
        who: &str,
        query: String,
        answers: Vec<String>,
    ) -> AppResult<Explanation> {
        let snapshot = self.snapshot();
        let explanation =
            workers.explain(Arc::clone(&snapshot.scene), query.clone(), answers.clone()).await.map_err(work_error)?;
        let turn = NewTurn {
            kind: TurnKind::Explain,
            who: who.to_owned(),
            query: query.clone(),
            answers: answers.clone(),
            rebuttal: None,
            explanation: explanation.clone(),
            recovery: None,
            follows: None,
        };
        let turn = self.store.log_turn(turn).await.map_err(AppError::internal)?;
        let id = turn.id;
        self.announce(ServerEvent::Turn { turn: Box::new(turn) });
        if missed_deadline(&explanation) {
            let (this, workers, who) = (Arc::clone(self), workers.clone(), who.to_owned());
            let given = explanation.clone();
            tokio::spawn(async move { this.follow_up(&workers, snapshot, id, who, query, answers, given).await });
        }
        Ok(explanation)
    }

    /// The language model's later answer to explain turn `id`, which the embedded matcher
    /// answered (`given`) when the model missed the deadline: asked again with a whole call's
    /// time and, if it says something else about the same model, logged and announced as a turn
    /// that `follows` it. Nothing is said when the model agrees, fails again, or the model
    /// changed meanwhile (the answer would be about a world that is gone).
    #[expect(clippy::too_many_arguments, reason = "the turn being followed, field by field")]
    async fn follow_up(
        &self,
        workers: &Workers,
        snapshot: Arc<Snapshot>,
        id: i64,
        who: String,
        query: String,
        answers: Vec<String>,
        given: Explanation,
    ) {
        let Some(late) = workers.late_explain(Arc::clone(&snapshot.scene), query.clone(), answers.clone()).await else {
            tracing::info!(turn = id, "the language model gave no late answer");
            return;
        };
        if self.snapshot().version != snapshot.version {
            tracing::info!(turn = id, "the language model's late answer is about a model that has changed; not sent");
            return;
        }
        if same_answer(&late, &given) {
            tracing::info!(turn = id, "the language model's late answer agrees with the quick one; not sent");
            return;
        }
        let turn = NewTurn {
            kind: TurnKind::Explain,
            who,
            query,
            answers,
            rebuttal: None,
            explanation: late,
            recovery: None,
            follows: Some(id),
        };
        match self.store.log_turn(turn).await {
            Ok(turn) => {
                tracing::info!(turn = turn.id, follows = id, "the language model answered after its deadline");
                self.announce(ServerEvent::Turn { turn: Box::new(turn) });
            }
            Err(error) => tracing::warn!(%error, "a late answer of the language model could not be logged"),
        }
    }

    /// Runs a recovery and, if the model changes, commits and publishes the change. Runs to the
    /// end even when the caller stops waiting.
    pub async fn recover(
        self: &Arc<Self>,
        workers: &Workers,
        who: &str,
        query: String,
        answers: Vec<String>,
        rebuttal: String,
    ) -> AppResult<RecoverOutcome> {
        let (this, workers, who) = (Arc::clone(self), workers.clone(), who.to_owned());
        tokio::spawn(async move { this.recover_now(&workers, who, query, answers, rebuttal).await })
            .await
            .map_err(AppError::internal)?
    }

    async fn recover_now(
        &self,
        workers: &Workers,
        who: String,
        query: String,
        answers: Vec<String>,
        rebuttal: String,
    ) -> AppResult<RecoverOutcome> {
        // The picture the robot's camera sent last, as the person saw it when they answered.
        let camera = self.robot.get().and_then(|robot| latest_picture(robot.as_ref()));
        for attempt in 1..=RECOVER_ATTEMPTS {
            // The last attempt computes holding the lock, so that it cannot lose the race again.
            let held = if attempt == RECOVER_ATTEMPTS { Some(self.writer.lock().await) } else { None };
            let before = self.snapshot();
            let recovered = workers
                .recover(Arc::clone(&before.scene), query.clone(), answers.clone(), rebuttal.clone(), camera.clone())
                .await
                .map_err(work_error)?;
            let report = recovered.report;
            let turn = NewTurn {
                kind: TurnKind::Recover,
                who: who.clone(),
                query: query.clone(),
                answers: answers.clone(),
                rebuttal: Some(rebuttal.clone()),
                explanation: report.explanation.clone(),
                recovery: Some(report.recovery.clone()),
                follows: None,
            };
            let delta = match recovered.change {
                Some(model_change) => {
                    let mut file = before.scene.file.clone();
                    model_change.apply_to(&mut file).map_err(AppError::internal)?;
                    let delta = WorldDelta::between(
                        &before.scene.file.world_model,
                        &file.world_model,
                        &model_change.state_changes,
                    );
                    Some((model_change.case, delta)).filter(|(_, delta)| !delta.is_empty())
                }
                None => None,
            };
            let Some((case, delta)) = delta else {
                let turn = self.store.log_turn(turn).await.map_err(AppError::internal)?;
                self.announce(ServerEvent::Turn { turn: Box::new(turn) });
                return Ok(RecoverOutcome { report, change: None });
            };
            let mut ledger = match held {
                Some(ledger) => ledger,
                None => self.writer.lock().await,
            };
            if self.snapshot().version != before.version {
                // The model changed while the oracle thought: this answer is about a model that
                // is gone, so it is worked out again on the new one.
                tracing::info!(attempt, "the model changed during a recovery; computing it again");
                continue;
            }
            let new_change = NewChange {
                kind: ChangeKind::Recovery,
                who,
                scene: before.scene.name.clone(),
                query: Some(query),
                rebuttal: Some(rebuttal),
                case: Some(case),
                delta,
                state_before: before.world.state.clone(),
                state_after: Vec::new(),
                undoes: None,
                conflicts: Vec::new(),
            };
            let (entry, turn) = self.commit(&mut ledger, &before, new_change, Some(turn), None).await?;
            drop(ledger);
            if let Some(turn) = turn {
                self.announce(ServerEvent::Turn { turn: Box::new(turn) });
            }
            return Ok(RecoverOutcome { report, change: Some(entry) });
        }
        Err(AppError::internal("a recovery's last attempt did not commit"))
    }

    /// Reverts the last change that is not an undo and not yet undone.
    pub async fn undo(self: &Arc<Self>, who: &str) -> AppResult<HistoryEntry> {
        let (this, who) = (Arc::clone(self), who.to_owned());
        tokio::spawn(async move { this.undo_now(who).await }).await.map_err(AppError::internal)?
    }

    async fn undo_now(&self, who: String) -> AppResult<HistoryEntry> {
        let mut ledger = self.writer.lock().await;
        let before = self.snapshot();
        let target = self
            .store
            .undo_target(before.version)
            .await
            .map_err(AppError::internal)?
            .ok_or_else(|| AppError::client(StatusCode::CONFLICT, "there is no change to undo"))?;
        let new_change = NewChange {
            kind: ChangeKind::Undo,
            who,
            scene: before.scene.name.clone(),
            query: target.query.clone(),
            rebuttal: target.rebuttal.clone(),
            case: target.case,
            delta: target.delta.inverse(),
            state_before: before.world.state.clone(),
            state_after: Vec::new(),
            undoes: Some(target.id),
            conflicts: Vec::new(),
        };
        let (entry, _) = self.commit(&mut ledger, &before, new_change, None, Some(target.kind)).await?;
        Ok(entry)
    }

    /// Merges the robot's world model into the live one (robot/merge.rs: the person's
    /// corrections stand against stale reports) and records the difference as a change by
    /// `robot`, with the corrections its fresh observations overrode. Answers `Ok(None)` when
    /// nothing changes, and `Err` (a reason) when the robot's model is not valid for this scene
    /// (unknown class, predicate or id); the live model is then as it was.
    pub async fn adopt_robot_world(
        self: &Arc<Self>,
        message: RobotWorldMessage,
    ) -> Result<Option<HistoryEntry>, String> {
        let this = Arc::clone(self);
        tokio::spawn(async move { this.adopt_now(message).await })
            .await
            .map_err(|e| format!("the robot's model could not be applied: {e}"))?
    }

    async fn adopt_now(&self, message: RobotWorldMessage) -> Result<Option<HistoryEntry>, String> {
        let mut ledger = self.writer.lock().await;
        let before = self.snapshot();
        let live = &before.scene.file.world_model;
        let mut report = live.clone();
        report.instances =
            message
                .instances
                .iter()
                .map(|i| {
                    live.instances.iter().find(|e| e.id == i.id && e.class == i.class).cloned().unwrap_or(
                        InstanceEntry { id: i.id.clone(), class: i.class.clone(), extra: Default::default() },
                    )
                })
                .collect();
        report.state = message.state;
        let merged = ledger.corrections.merge(live, &report, ledger.observed.as_ref(), message.acknowledged_change);
        if !merged.kept.is_empty() {
            tracing::info!(
                kept = merged.kept.len(),
                "the robot's report repeats what it saw before the person's corrections: they stand"
            );
        }
        let delta = WorldDelta::between(live, &merged.model, &[]);
        if delta.is_empty() {
            ledger.corrections.settle(&merged);
            ledger.observed = Some(Observed::of(&report));
            return Ok(None);
        }
        let conflicts = merged.conflicts.clone();
        let new_change = NewChange {
            kind: ChangeKind::Robot,
            who: "robot".into(),
            scene: before.scene.name.clone(),
            query: None,
            rebuttal: None,
            case: None,
            delta,
            state_before: before.world.state.clone(),
            state_after: Vec::new(),
            undoes: None,
            conflicts: conflicts.clone(),
        };
        match self.commit(&mut ledger, &before, new_change, None, None).await {
            Ok((entry, _)) => {
                ledger.corrections.settle(&merged);
                ledger.observed = Some(Observed::of(&report));
                if !conflicts.is_empty() {
                    tracing::warn!(
                        change = entry.id,
                        conflicts = conflicts.len(),
                        "the robot's fresh observations overrode the person's corrections"
                    );
                    let _ = self.events.send(Announcement::Conflict(ConflictEvent {
                        kind: "conflict".into(),
                        model_version: entry.id as u64,
                        change: entry.id,
                        conflicts,
                    }));
                }
                Ok(Some(entry))
            }
            Err(e) => Err(e.detail.unwrap_or(e.message)),
        }
    }

    /// Applies `change` to `before`, commits it, then publishes the new snapshot, announces it
    /// and sends it to the robot. The caller holds the writers' lock (`ledger`); `undone` is the
    /// kind of the change an undo reverts.
    async fn commit(
        &self,
        ledger: &mut Ledger,
        before: &Snapshot,
        mut change: NewChange,
        turn: Option<NewTurn>,
        undone: Option<ChangeKind>,
    ) -> AppResult<(HistoryEntry, Option<ConversationTurn>)> {
        let mut file = before.scene.file.clone();
        change.delta.apply(&mut file).map_err(|reason| AppError::client(StatusCode::CONFLICT, reason.to_string()))?;
        let file_name = before.scene.file_name.clone();
        let scene = tokio::task::spawn_blocking(move || rebuild(&file_name, file))
            .await
            .map_err(AppError::internal)?
            .map_err(|reason| AppError {
            status: StatusCode::UNPROCESSABLE_ENTITY,
            message: "the change would make the world model invalid for this scene; the model is unchanged".into(),
            detail: Some(reason.to_string()),
        })?;
        change.state_after = world_of(&scene);
        let (stored, turn) = self.store.record_change(change, turn).await.map_err(AppError::internal)?;
        let undone = stored.undoes.zip(undone).map(|(id, kind)| (kind, id));
        ledger.corrections.record(stored.kind, stored.id, &stored.delta, undone);
        let snapshot = Snapshot::new(scene, stored.id as u64);
        let world = snapshot.world.clone();
        let version = snapshot.version;
        self.publish(snapshot);
        let entry = stored.entry(None);
        if let Some(robot) = self.robot.get() {
            robot.publish_change(&robot_message(version, Some(entry.clone()), &world));
        }
        self.announce(ServerEvent::Change { model_version: version, change: Box::new(entry.clone()), world });
        Ok((entry, turn))
    }
}

/// The `reconcile-change/1` message of a change (or, without one, of the model as it is).
/// The robot link's latest camera frame for recovery's camera question, with the base pose the
/// robot reports (where it stood when it sent the picture, as far as the server knows).
fn latest_picture(robot: &dyn RobotLink) -> Option<CameraFrame> {
    let frame = robot.camera_frame()?;
    Some(CameraFrame { media_type: frame.content_type().to_owned(), data: frame.data, base: robot.report().base })
}

fn robot_message(version: u64, change: Option<HistoryEntry>, world: &WorldReport) -> RobotChangeMessage {
    RobotChangeMessage {
        format: ROBOT_CHANGE_FORMAT.into(),
        model_version: version,
        change,
        world: RobotWorldMessage {
            format: ROBOT_WORLD_FORMAT.into(),
            instances: world.instances.clone(),
            state: world.state.clone(),
            base: None,
            acknowledged_change: None,
        },
    }
}

/// Whether two explanations say the same thing about the model, whoever answered: the same
/// finding, about the same symbols, with the same question back.
fn same_answer(a: &Explanation, b: &Explanation) -> bool {
    let key = |e: &Explanation| {
        (
            e.divergence,
            e.action.clone(),
            e.object_class.clone(),
            e.object_instance.clone(),
            e.blocked_action.clone(),
            e.unmet_preconditions.clone(),
            e.available_action.clone(),
            e.candidates.clone(),
        )
    };
    key(a) == key(b)
}

fn work_error(error: WorkError) -> AppError {
    match error {
        WorkError::Query(e) => AppError::bad_request(e.to_string()),
        WorkError::Busy => AppError::busy(),
        WorkError::Stopped => AppError::internal("a pipeline worker stopped before answering"),
    }
}

/// Finds the first change after which the scene no longer validates (replay builds once at
/// the end; this runs only when that build failed, reading the database again).
fn first_invalid(scene: &Scene, db: &Path) -> ReplayError {
    let Ok(connection) = super::store::open_read_only(db) else {
        return ReplayError::DoesNotApply;
    };
    let mut file = scene.file.clone();
    let mut found = None;
    let _ = super::store::for_each_change(&connection, &mut |change| {
        if change.delta.apply(&mut file).is_err() {
            return ControlFlow::Break(());
        }
        match rebuild(&scene.file_name, file.clone()) {
            Ok(_) => ControlFlow::Continue(()),
            Err(reason) => {
                found = Some(ReplayError::misfit(&change, format!("the world model would not be valid: {reason}")));
                ControlFlow::Break(())
            }
        }
    });
    found.unwrap_or(ReplayError::DoesNotApply)
}
