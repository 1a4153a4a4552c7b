//! The live world model: its single owner.
//!
//! Readers take a snapshot (an `Arc` of an immutable [`Snapshot`]) and run the pipeline on it
//! without holding any lock. Writers (a recovery, an undo, the robot link) are serialized by
//! one async mutex: a writer computes the new scene from the current one, commits the change to
//! the database, and only then swaps the snapshot (which carries the list of applied changes
//! with the model, so the history and the model a reader sees always agree). A reader therefore sees the model before or after a change, never a mix, and a
//! change answered 200 is on disk. The write runs in its own task, so a client that hangs up
//! cannot cancel it between the commit and the swap.

use super::error::{AppError, AppResult};
use super::store::{NewChange, NewTurn, Store, StoredChange};
use super::workers::{WorkError, Workers};
use axum::http::StatusCode;
use reconcile_core::recover::WorldDelta;
use reconcile_core::scene::{InstanceEntry, Scene, SceneFile, build_scene};
use reconcile_core::wire::{
    ActionsReport, ChangeKind, ConversationTurn, Explanation, HistoryEntry, RecoverReport, RobotWorldMessage,
    ServerEvent, TurnKind, WorldInstance, WorldReport,
};
use std::sync::{Arc, OnceLock, RwLock};
use tokio::sync::{Mutex, broadcast};

/// One version of the world model, immutable once published.
#[derive(Debug)]
pub struct Snapshot {
    pub scene: Arc<Scene>,
    /// The id of the last change applied (0: the scene as loaded).
    pub version: u64,
    pub world: WorldReport,
    /// Every change applied to reach this version, in order.
    pub changes: Arc<Vec<StoredChange>>,
    actions: OnceLock<ActionsReport>,
}

impl Snapshot {
    fn new(scene: Scene, changes: Arc<Vec<StoredChange>>) -> Snapshot {
        let version = changes.last().map_or(0, |c| c.id as u64);
        let world = WorldReport {
            instances: scene
                .instances
                .iter()
                .map(|i| WorldInstance { id: i.id.clone(), class: i.class.clone() })
                .collect(),
            state: scene.atoms.iter().map(ToString::to_string).collect(),
        };
        Snapshot { scene: Arc::new(scene), version, world, changes, actions: OnceLock::new() }
    }

    /// The whole action graph of this version, computed once on first use.
    pub fn actions(&self) -> &ActionsReport {
        self.actions.get_or_init(|| {
            let graph = self.scene.grounder.full_graph(&self.scene.state);
            ActionsReport { available: graph.available, blocked: Some(graph.blocked.into_iter().collect()) }
        })
    }
}

/// Builds a scene from a file whose domain is inline (the server makes it so at start).
pub fn rebuild(file_name: &str, file: SceneFile) -> Result<Scene, String> {
    let mut no_files = |name: &str| -> Result<String, String> {
        Err(format!("`{name}`: the live model's domain is inline; no file is read"))
    };
    build_scene(file_name, file, &mut no_files).map_err(|e| e.to_string())
}

/// The live model and its writers' lock.
#[derive(Debug)]
pub struct LiveModel {
    current: RwLock<Arc<Snapshot>>,
    /// Held by every writer for the whole change.
    writer: Mutex<()>,
    store: Store,
    events: broadcast::Sender<ServerEvent>,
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

fn undone_by(changes: &[StoredChange], id: i64) -> Option<i64> {
    changes.iter().find(|c| c.undoes == Some(id)).map(|c| c.id)
}

impl LiveModel {
    /// Replays `changes` over `scene` (whose domain must be inline) and publishes the result.
    /// A change that no longer fits the scene is an error naming it: nothing is dropped.
    pub fn replay(scene: Scene, changes: Vec<StoredChange>, store: Store) -> Result<LiveModel, String> {
        let file_name = scene.file_name.clone();
        let mut file = scene.file.clone();
        for change in &changes {
            change.delta.apply(&mut file).map_err(|reason| misfit(change, &reason.to_string()))?;
        }
        let scene = if changes.is_empty() {
            scene
        } else {
            match rebuild(&file_name, file) {
                Ok(scene) => scene,
                Err(_) => return Err(first_invalid(&scene, &changes)),
            }
        };
        let (events, _) = broadcast::channel(256);
        Ok(LiveModel {
            current: RwLock::new(Arc::new(Snapshot::new(scene, Arc::new(changes)))),
            writer: Mutex::new(()),
            store,
            events,
        })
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

    pub fn subscribe(&self) -> broadcast::Receiver<ServerEvent> {
        self.events.subscribe()
    }

    /// Sends an event to every connected browser (none listening is fine).
    pub fn announce(&self, event: ServerEvent) {
        let _ = self.events.send(event);
    }

    pub fn store(&self) -> &Store {
        &self.store
    }

    /// Every applied change, as `GET /api/history` lists them.
    pub fn history(&self) -> Vec<HistoryEntry> {
        let changes = Arc::clone(&self.snapshot().changes);
        changes.iter().map(|c| c.entry(undone_by(&changes, c.id))).collect()
    }

    /// Explains `query` on the current model and logs the turn.
    pub async fn explain(
        &self,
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
            query,
            answers,
            rebuttal: None,
            explanation: explanation.clone(),
            recovery: None,
        };
        let turn = self.store.log_turn(turn).await.map_err(AppError::internal)?;
        self.announce(ServerEvent::Turn { turn: Box::new(turn) });
        Ok(explanation)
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
        let _writer = self.writer.lock().await;
        let before = self.snapshot();
        let recovered = workers
            .recover(Arc::clone(&before.scene), query.clone(), answers.clone(), rebuttal.clone())
            .await
            .map_err(work_error)?;
        let report = recovered.report;
        let turn = NewTurn {
            kind: TurnKind::Recover,
            who: who.clone(),
            query: query.clone(),
            answers,
            rebuttal: Some(rebuttal.clone()),
            explanation: report.explanation.clone(),
            recovery: Some(report.recovery.clone()),
        };
        let Some(model_change) = recovered.change else {
            let turn = self.store.log_turn(turn).await.map_err(AppError::internal)?;
            self.announce(ServerEvent::Turn { turn: Box::new(turn) });
            return Ok(RecoverOutcome { report, change: None });
        };
        let mut file = before.scene.file.clone();
        model_change.apply_to(&mut file).map_err(AppError::internal)?;
        let delta = WorldDelta::between(&before.scene.file.world_model, &file.world_model, &model_change.state_changes);
        if delta.is_empty() {
            let turn = self.store.log_turn(turn).await.map_err(AppError::internal)?;
            self.announce(ServerEvent::Turn { turn: Box::new(turn) });
            return Ok(RecoverOutcome { report, change: None });
        }
        let new_change = NewChange {
            kind: ChangeKind::Recovery,
            who,
            scene: before.scene.name.clone(),
            query: Some(query),
            rebuttal: Some(rebuttal),
            case: Some(model_change.case),
            delta,
            state_before: world_of(&before.scene),
            state_after: Vec::new(),
            undoes: None,
        };
        let (entry, turn) = self.commit(&before, new_change, Some(turn)).await?;
        if let Some(turn) = turn {
            self.announce(ServerEvent::Turn { turn: Box::new(turn) });
        }
        Ok(RecoverOutcome { report, change: Some(entry) })
    }

    /// Reverts the last change that is not an undo and not yet undone.
    pub async fn undo(self: &Arc<Self>, who: &str) -> AppResult<HistoryEntry> {
        let (this, who) = (Arc::clone(self), who.to_owned());
        tokio::spawn(async move { this.undo_now(who).await }).await.map_err(AppError::internal)?
    }

    async fn undo_now(&self, who: String) -> AppResult<HistoryEntry> {
        let _writer = self.writer.lock().await;
        let before = self.snapshot();
        let changes = &before.changes;
        let target = changes
            .iter()
            .rev()
            .find(|c| c.kind != ChangeKind::Undo && undone_by(changes, c.id).is_none())
            .cloned()
            .ok_or_else(|| AppError::client(StatusCode::CONFLICT, "there is no change to undo"))?;
        let new_change = NewChange {
            kind: ChangeKind::Undo,
            who,
            scene: before.scene.name.clone(),
            query: target.query.clone(),
            rebuttal: target.rebuttal.clone(),
            case: target.case,
            delta: target.delta.inverse(),
            state_before: world_of(&before.scene),
            state_after: Vec::new(),
            undoes: Some(target.id),
        };
        let (entry, _) = self.commit(&before, new_change, None).await?;
        Ok(entry)
    }

    /// Makes the live model the robot's: records the difference as a change by `robot`. Answers
    /// `Ok(None)` when the robot's model is the live one already, and `Err` (a reason) when the
    /// robot's model is not valid for this scene (unknown class, predicate or id).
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
        let _writer = self.writer.lock().await;
        let before = self.snapshot();
        let mut robot_model = before.scene.file.world_model.clone();
        robot_model.instances = message
            .instances
            .iter()
            .map(|i| {
                before
                    .scene
                    .file
                    .world_model
                    .instances
                    .iter()
                    .find(|e| e.id == i.id && e.class == i.class)
                    .cloned()
                    .unwrap_or(InstanceEntry { id: i.id.clone(), class: i.class.clone(), extra: Default::default() })
            })
            .collect();
        robot_model.state = message.state;
        let delta = WorldDelta::between(&before.scene.file.world_model, &robot_model, &[]);
        if delta.is_empty() {
            return Ok(None);
        }
        let new_change = NewChange {
            kind: ChangeKind::Robot,
            who: "robot".into(),
            scene: before.scene.name.clone(),
            query: None,
            rebuttal: None,
            case: None,
            delta,
            state_before: world_of(&before.scene),
            state_after: Vec::new(),
            undoes: None,
        };
        match self.commit(&before, new_change, None).await {
            Ok((entry, _)) => Ok(Some(entry)),
            Err(e) => Err(e.detail.unwrap_or(e.message)),
        }
    }

    /// Applies `change` to `before`, commits it, then publishes the new snapshot and announces
    /// it. The caller holds the writers' lock.
    async fn commit(
        &self,
        before: &Snapshot,
        mut change: NewChange,
        turn: Option<NewTurn>,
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
            detail: Some(reason),
        })?;
        change.state_after = world_of(&scene);
        let (stored, turn) = self.store.record_change(change, turn).await.map_err(AppError::internal)?;
        let mut changes = Vec::clone(&before.changes);
        changes.push(stored.clone());
        let snapshot = Snapshot::new(scene, Arc::new(changes));
        let world = snapshot.world.clone();
        let version = snapshot.version;
        self.publish(snapshot);
        let entry = stored.entry(None);
        self.announce(ServerEvent::Change { model_version: version, change: Box::new(entry.clone()), world });
        Ok((entry, turn))
    }
}

fn work_error(error: WorkError) -> AppError {
    match error {
        WorkError::Query(e) => AppError::bad_request(e.to_string()),
        WorkError::Busy => AppError::busy(),
        WorkError::Stopped => AppError::internal("a pipeline worker stopped before answering"),
    }
}

fn misfit(change: &StoredChange, reason: &str) -> String {
    format!(
        "stored change #{} ({}, by {} at {}) no longer applies to this scene: {reason}. \
         Start with the scene file these changes were recorded against, or with another --db",
        change.id,
        change.kind.code(),
        change.who,
        change.at
    )
}

/// Finds the first change after which the scene no longer validates (replay builds once at
/// the end; this runs only when that build failed).
fn first_invalid(scene: &Scene, changes: &[StoredChange]) -> String {
    let mut file = scene.file.clone();
    for change in changes {
        if change.delta.apply(&mut file).is_err() {
            break;
        }
        if let Err(reason) = rebuild(&scene.file_name, file.clone()) {
            return misfit(change, &format!("the world model would not be valid: {reason}"));
        }
    }
    "the stored changes do not apply to this scene".into()
}
