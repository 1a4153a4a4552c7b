//! The SQLite file at `--db`: every accepted change of the world model and the conversation log.
//!
//! One thread owns the connection. Requests queue on a channel; the thread runs everything
//! queued in one transaction and answers each request only after that transaction has
//! committed (group commit), so an answer of 200 always follows a durable write, and many
//! concurrent explains share one fsync instead of each paying for its own.
//!
//! Schema (version 4):
//! - `changes(id, kind, who, at, scene, query, rebuttal, recovery_case, delta, state_before,
//!   state_after, undoes, conflicts)`: one row per accepted change, applied in `id` order. `delta`
//!   is the JSON of [`WorldDelta`] (the literals that really changed, the instances added and
//!   removed), and it is all a change keeps: since version 3 `state_before`/`state_after` are
//!   written as `[]` (versions 1 and 2 wrote the whole state there), and the whole states a
//!   history page shows are worked out from the live model backwards through the deltas, so a
//!   change costs the same to write at change 100,000 as at change 10. `undoes` is the change an
//!   undo reverts (indexed); `conflicts` the JSON of the corrections a robot change overrode.
//! - `turns(id, kind, who, at, query, rebuttal, explanation, recovery, change_id, answers,
//!   follows)`: the conversation log, the answers as JSON; `follows` (version 4) is the explain
//!   turn a language model's late answer follows.

use reconcile_core::recover::WorldDelta;
use reconcile_core::wire::{
    ChangeKind, ChangeOp, ConversationTurn, CorrectionConflict, Explanation, HistoryEntry, Recovery, RecoveryCase,
    TurnKind, WorldInstance, WorldReport,
};
use rusqlite::{Connection, OpenFlags, OptionalExtension, Transaction, params};
use std::ops::ControlFlow;
use std::path::Path;
use std::sync::mpsc;
use std::time::{SystemTime, UNIX_EPOCH};
use tokio::sync::oneshot;

const SCHEMA_VERSION: i64 = 4;
/// The most requests committed in one transaction.
const MAX_BATCH: usize = 512;

/// A change of the world model, as stored and replayed.
#[derive(Debug, Clone, PartialEq)]
pub struct StoredChange {
    pub id: i64,
    pub kind: ChangeKind,
    pub who: String,
    pub at: String,
    pub query: Option<String>,
    pub rebuttal: Option<String>,
    pub case: Option<RecoveryCase>,
    pub delta: WorldDelta,
    pub state_before: Vec<String>,
    pub state_after: Vec<String>,
    pub undoes: Option<i64>,
    /// For a robot change: the corrections its fresh observations overrode.
    pub conflicts: Vec<CorrectionConflict>,
}

impl StoredChange {
    /// As `GET /api/history` shows it.
    pub fn entry(&self, undone_by: Option<i64>) -> HistoryEntry {
        let instances = |list: &[reconcile_core::scene::InstanceEntry]| {
            list.iter().map(|i| WorldInstance { id: i.id.clone(), class: i.class.clone() }).collect()
        };
        HistoryEntry {
            id: self.id,
            kind: self.kind,
            who: self.who.clone(),
            at: self.at.clone(),
            query: self.query.clone(),
            rebuttal: self.rebuttal.clone(),
            case: self.case,
            state_changes: self.delta.state_changes.clone(),
            added_instances: instances(&self.delta.added_instances),
            removed_instances: instances(&self.delta.removed_instances),
            state_before: self.state_before.clone(),
            state_after: self.state_after.clone(),
            undoes: self.undoes,
            undone_by,
            conflicts: self.conflicts.clone(),
        }
    }
}

/// A change to record; the store gives it its id and time.
#[derive(Debug, Clone)]
pub struct NewChange {
    pub kind: ChangeKind,
    pub who: String,
    pub scene: String,
    pub query: Option<String>,
    pub rebuttal: Option<String>,
    pub case: Option<RecoveryCase>,
    pub delta: WorldDelta,
    pub state_before: Vec<String>,
    pub state_after: Vec<String>,
    pub undoes: Option<i64>,
    pub conflicts: Vec<CorrectionConflict>,
}

/// A conversation turn to record.
#[derive(Debug, Clone)]
pub struct NewTurn {
    pub kind: TurnKind,
    pub who: String,
    pub query: String,
    /// The answers to clarifying questions the turn was asked with.
    pub answers: Vec<String>,
    pub rebuttal: Option<String>,
    pub explanation: Explanation,
    pub recovery: Option<Recovery>,
    /// The explain turn this one is the language model's later answer to.
    pub follows: Option<i64>,
}

/// Why the store failed (the detail goes to the log, not to the client).
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("database: {0}")]
    Sqlite(#[from] rusqlite::Error),
    #[error("database: a stored value does not read back: {0}")]
    Corrupt(String),
    #[error("the database writer has stopped")]
    Stopped,
    #[error("{0}")]
    Schema(String),
}

type Reply<T> = oneshot::Sender<Result<T, String>>;

enum Job {
    Turn(Box<NewTurn>, Reply<ConversationTurn>),
    /// A change and, optionally, the turn that led to it, in the same transaction.
    Change(Box<(NewChange, Option<NewTurn>)>, Reply<(StoredChange, Option<ConversationTurn>)>),
    /// A page of changes (and the latest turns).
    History(Box<PageQuery>, Reply<(Page, Vec<ConversationTurn>)>),
    /// The latest change that is neither an undo nor undone, up to a version.
    UndoTarget(i64, Reply<Option<StoredChange>>),
    /// The server is stopping: write what is queued, move the write-ahead log into the database
    /// file, close it.
    Close(Reply<()>),
}

/// The handle to the database thread; cheap to clone.
#[derive(Debug, Clone)]
pub struct Store {
    jobs: mpsc::Sender<Job>,
}

impl std::fmt::Debug for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Job::Turn(..) => "Job::Turn",
            Job::Change(..) => "Job::Change",
            Job::History(..) => "Job::History",
            Job::UndoTarget(..) => "Job::UndoTarget",
            Job::Close(..) => "Job::Close",
        })
    }
}

/// Which changes a history page holds: up to `limit` changes older than `before` (all when
/// `None`) and newer than `after`, of the model at `version`, whose world model is `world`.
#[derive(Debug, Clone)]
pub struct PageQuery {
    pub version: u64,
    pub world: WorldReport,
    pub before: Option<i64>,
    pub after: Option<i64>,
    pub limit: usize,
    /// How many of the latest conversation turns to add.
    pub turns: usize,
}

/// A page of the history, newest first.
#[derive(Debug, Clone, Default)]
pub struct Page {
    /// Each change with the undo that reverted it, if any, and the world model after it.
    pub changes: Vec<(HistoryEntry, WorldReport)>,
    /// Older changes remain: this is the `before` of the next page.
    pub next_before: Option<i64>,
}

/// Opens (creating if needed) the database and hands every stored change, in order, to `each`,
/// which may stop early. A file that exists but is empty is refused unless `start_over` (it is more
/// often a failed copy than a new start), and so is an SQLite database of something else.
pub fn open(
    path: &Path,
    start_over: bool,
    each: &mut dyn FnMut(StoredChange) -> ControlFlow<()>,
) -> Result<Store, StoreError> {
    let existed = match std::fs::metadata(path) {
        Ok(metadata) if metadata.len() == 0 && !start_over => {
            return Err(StoreError::Schema(format!(
                "`{}` exists but is empty (0 bytes), so it holds no history: if that is right, give --start-over \
                 to begin a new one there; otherwise restore the database, or give another --db",
                path.display()
            )));
        }
        Ok(metadata) => metadata.len() > 0,
        Err(_) => false,
    };
    let mut connection = Connection::open(path)?;
    if existed {
        let ours: bool = connection
            .query_row("SELECT COUNT(*) > 0 FROM sqlite_master WHERE type = 'table' AND name = 'meta'", [], |row| {
                row.get(0)
            })
            .map_err(|_| StoreError::Schema(format!("`{}` is not an SQLite database", path.display())))?;
        if !ours {
            return Err(StoreError::Schema(format!(
                "`{}` is an SQLite database of something else (it has no reconcile tables); give another --db",
                path.display()
            )));
        }
    }
    connection.busy_timeout(std::time::Duration::from_secs(5))?;
    // WAL with FULL synchronisation: every commit is on disk before it returns.
    connection.pragma_update(None, "journal_mode", "WAL")?;
    connection.pragma_update(None, "synchronous", "FULL")?;
    migrate(&mut connection)?;
    for_each_change(&connection, each)?;
    let (jobs, queue) = mpsc::channel();
    std::thread::Builder::new()
        .name("reconcile-db".into())
        .spawn(move || writer(connection, queue))
        .map_err(|e| StoreError::Schema(format!("cannot start the database thread: {e}")))?;
    Ok(Store { jobs })
}

/// Opens a database to read it only (`reconcile history`, `reconcile replay`): nothing is
/// created, migrated or written, and a running server may go on using it.
pub fn open_read_only(path: &Path) -> Result<Connection, StoreError> {
    if !path.is_file() {
        return Err(StoreError::Schema(format!("`{}` is not a file", path.display())));
    }
    let connection = Connection::open_with_flags(path, OpenFlags::SQLITE_OPEN_READ_ONLY)?;
    connection.busy_timeout(std::time::Duration::from_secs(5))?;
    let ours: bool = connection
        .query_row("SELECT COUNT(*) > 0 FROM sqlite_master WHERE type = 'table' AND name = 'changes'", [], |row| {
            row.get(0)
        })
        .map_err(|_| StoreError::Schema(format!("`{}` is not an SQLite database", path.display())))?;
    if !ours {
        return Err(StoreError::Schema(format!(
            "`{}` is not a reconcile database (it has no changes)",
            path.display()
        )));
    }
    Ok(connection)
}

fn migrate(connection: &mut Connection) -> Result<(), StoreError> {
    let tx = connection.transaction()?;
    tx.execute_batch(
        "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
         CREATE TABLE IF NOT EXISTS changes (
             id INTEGER PRIMARY KEY,
             kind TEXT NOT NULL CHECK (kind IN ('recovery', 'undo', 'robot')),
             who TEXT NOT NULL,
             at TEXT NOT NULL,
             scene TEXT NOT NULL,
             query TEXT,
             rebuttal TEXT,
             recovery_case TEXT,
             delta TEXT NOT NULL,
             state_before TEXT NOT NULL,
             state_after TEXT NOT NULL,
             undoes INTEGER REFERENCES changes(id)
         );
         CREATE TABLE IF NOT EXISTS turns (
             id INTEGER PRIMARY KEY,
             kind TEXT NOT NULL CHECK (kind IN ('explain', 'recover')),
             who TEXT NOT NULL,
             at TEXT NOT NULL,
             query TEXT NOT NULL,
             rebuttal TEXT,
             explanation TEXT NOT NULL,
             recovery TEXT,
             change_id INTEGER REFERENCES changes(id)
         );",
    )?;
    let version: Option<String> =
        tx.query_row("SELECT value FROM meta WHERE key = 'schema_version'", [], |row| row.get(0)).optional()?;
    // A new database has just been created with the tables of version 1.
    let version = match version.as_deref().map(str::parse::<i64>) {
        None => 1,
        Some(Ok(version)) if (1..=SCHEMA_VERSION).contains(&version) => version,
        Some(Ok(other)) => {
            return Err(StoreError::Schema(format!(
                "the database has schema version {other}; this version of reconcile reads versions 1 to {SCHEMA_VERSION}"
            )));
        }
        Some(Err(_)) => {
            return Err(StoreError::Schema(format!(
                "the database's schema version {:?} is not a number",
                version.unwrap_or_default()
            )));
        }
    };
    if version < 2 {
        // The turns gain the answers to clarifying questions.
        tx.execute_batch("ALTER TABLE turns ADD COLUMN answers TEXT;")?;
    }
    if version < 3 {
        // Changes gain the conflicts a robot change records; undos are found by index.
        tx.execute_batch("ALTER TABLE changes ADD COLUMN conflicts TEXT;")?;
    }
    if version < 4 {
        // Turns gain the explain turn a later answer of the language model follows.
        tx.execute_batch("ALTER TABLE turns ADD COLUMN follows INTEGER REFERENCES turns(id);")?;
    }
    tx.execute_batch("CREATE INDEX IF NOT EXISTS changes_undoes ON changes (undoes);")?;
    if version < SCHEMA_VERSION {
        tx.execute(
            "INSERT INTO meta (key, value) VALUES ('schema_version', ?1)
             ON CONFLICT (key) DO UPDATE SET value = excluded.value",
            [SCHEMA_VERSION.to_string()],
        )?;
    }
    tx.commit()?;
    Ok(())
}

fn json<T: serde::de::DeserializeOwned>(text: &str) -> Result<T, StoreError> {
    serde_json::from_str(text).map_err(|e| StoreError::Corrupt(e.to_string()))
}

fn to_json<T: serde::Serialize>(value: &T) -> String {
    // Serialising these plain data types to a string cannot fail.
    serde_json::to_string(value).unwrap_or_else(|_| "null".into())
}

fn kind_from(text: &str) -> Result<ChangeKind, StoreError> {
    json(&format!("\"{text}\""))
}

/// The columns of a change, in the order [`change_from_row`] reads them.
const CHANGE_COLUMNS: &str = "c.id, c.kind, c.who, c.at, c.query, c.rebuttal, c.recovery_case, c.delta, c.undoes, \
     c.conflicts, (SELECT u.id FROM changes u WHERE u.undoes = c.id AND u.id <= ?1 LIMIT 1)";

/// A change as stored, and the undo that reverted it (column 10, if selected). The whole states
/// are not read: they are worked out where they are shown.
fn change_from_row(row: &rusqlite::Row<'_>) -> Result<(StoredChange, Option<i64>), StoreError> {
    let kind: String = row.get(1)?;
    let case: Option<String> = row.get(6)?;
    let delta: String = row.get(7)?;
    let conflicts: Option<String> = row.get(9)?;
    let change = StoredChange {
        id: row.get(0)?,
        kind: kind_from(&kind)?,
        who: row.get(2)?,
        at: row.get(3)?,
        query: row.get(4)?,
        rebuttal: row.get(5)?,
        case: case.map(|c| json(&format!("\"{c}\""))).transpose()?,
        delta: json(&delta)?,
        state_before: Vec::new(),
        state_after: Vec::new(),
        undoes: row.get(8)?,
        conflicts: conflicts.map(|c| json(&c)).transpose()?.unwrap_or_default(),
    };
    Ok((change, row.get(10)?))
}

/// Hands every stored change to `each`, in order, one row at a time (so a long history is never
/// held in memory at once), until it answers `Break`.
pub fn for_each_change(
    connection: &Connection,
    each: &mut dyn FnMut(StoredChange) -> ControlFlow<()>,
) -> Result<(), StoreError> {
    let mut statement =
        connection.prepare(&format!("SELECT {CHANGE_COLUMNS} FROM changes c WHERE c.id <= ?1 ORDER BY c.id"))?;
    let mut rows = statement.query([i64::MAX])?;
    while let Some(row) = rows.next()? {
        let (change, _) = change_from_row(row)?;
        if each(change).is_break() {
            break;
        }
    }
    Ok(())
}

/// Every change with the undo that reverted it, in order (`reconcile history`), until `each`
/// answers `Break`.
pub fn for_each_undone(
    connection: &Connection,
    each: &mut dyn FnMut(StoredChange, Option<i64>) -> ControlFlow<()>,
) -> Result<(), StoreError> {
    let mut statement =
        connection.prepare(&format!("SELECT {CHANGE_COLUMNS} FROM changes c WHERE c.id <= ?1 ORDER BY c.id"))?;
    let mut rows = statement.query([i64::MAX])?;
    while let Some(row) = rows.next()? {
        let (change, undone_by) = change_from_row(row)?;
        if each(change, undone_by).is_break() {
            break;
        }
    }
    Ok(())
}

fn same_literal(a: &str, b: &str) -> bool {
    a == b || super::robot::merge::canonical(a) == super::robot::merge::canonical(b)
}

/// The world model before `delta` was applied, given the one after it.
fn before_delta(after: &WorldReport, delta: &WorldDelta) -> WorldReport {
    let mut world = after.clone();
    for change in &delta.state_changes {
        match change.op {
            ChangeOp::Add => world.state.retain(|l| !same_literal(l, &change.literal)),
            ChangeOp::Del => world.state.push(change.literal.clone()),
        }
    }
    let added: Vec<String> = delta.added_instances.iter().map(|i| i.id.to_lowercase()).collect();
    world.instances.retain(|i| !added.contains(&i.id.to_lowercase()));
    world
        .instances
        .extend(delta.removed_instances.iter().map(|i| WorldInstance { id: i.id.clone(), class: i.class.clone() }));
    world
}

/// A page of changes, newest first, with the whole states worked out backwards from the model
/// at `query.version` through the deltas of the changes after each one.
pub fn read_page(connection: &Connection, query: &PageQuery) -> Result<Page, StoreError> {
    let version = i64::try_from(query.version).unwrap_or(i64::MAX);
    let mut statement = connection.prepare(&format!(
        "SELECT {CHANGE_COLUMNS} FROM changes c WHERE c.id <= ?1 AND c.id > ?2 ORDER BY c.id DESC"
    ))?;
    let mut rows = statement.query(params![version, query.after.unwrap_or(0)])?;
    let before = query.before.unwrap_or(i64::MAX);
    let mut world = query.world.clone();
    let mut page = Page::default();
    while let Some(row) = rows.next()? {
        let (mut change, undone_by) = change_from_row(row)?;
        if page.changes.len() >= query.limit.max(1) && change.id < before {
            page.next_before = page.changes.last().map(|(entry, _)| entry.id);
            break;
        }
        let earlier = before_delta(&world, &change.delta);
        if change.id < before {
            change.state_after = world.state.clone();
            change.state_before = earlier.state.clone();
            page.changes.push((change.entry(undone_by), world));
        }
        world = earlier;
    }
    Ok(page)
}

/// The latest change at or before `version` that is neither an undo nor undone.
fn read_undo_target(connection: &Connection, version: i64) -> Result<Option<StoredChange>, StoreError> {
    let mut statement = connection.prepare(&format!(
        "SELECT {CHANGE_COLUMNS} FROM changes c WHERE c.id <= ?1 AND c.kind != 'undo'
         AND NOT EXISTS (SELECT 1 FROM changes u WHERE u.undoes = c.id AND u.id <= ?1)
         ORDER BY c.id DESC LIMIT 1"
    ))?;
    let mut rows = statement.query([version])?;
    match rows.next()? {
        Some(row) => Ok(Some(change_from_row(row)?.0)),
        None => Ok(None),
    }
}

fn read_turns(connection: &Connection, limit: usize) -> Result<Vec<ConversationTurn>, StoreError> {
    let mut statement = connection.prepare(
        "SELECT id, kind, who, at, query, rebuttal, explanation, recovery, change_id, answers, follows
         FROM (SELECT * FROM turns ORDER BY id DESC LIMIT ?1) ORDER BY id",
    )?;
    let rows = statement.query_map([limit as i64], |row| {
        Ok((
            row.get::<_, i64>(0)?,
            row.get::<_, String>(1)?,
            row.get::<_, String>(2)?,
            row.get::<_, String>(3)?,
            row.get::<_, String>(4)?,
            row.get::<_, Option<String>>(5)?,
            row.get::<_, String>(6)?,
            row.get::<_, Option<String>>(7)?,
            row.get::<_, Option<i64>>(8)?,
            row.get::<_, Option<String>>(9)?,
            row.get::<_, Option<i64>>(10)?,
        ))
    })?;
    // The conversation log is a record, not the model: a row that does not read back (a disk
    // fault, a hand edit) is left out with a warning instead of failing every history request.
    let mut turns = Vec::new();
    for (n, row) in rows.enumerate() {
        let turn = row.map_err(StoreError::from).and_then(
            |(id, kind, who, at, query, rebuttal, explanation, recovery, change_id, answers, follows)| {
                Ok(ConversationTurn {
                    id,
                    kind: json(&format!("\"{kind}\""))?,
                    who,
                    at,
                    query,
                    answers: answers.map(|a| json(&a)).transpose()?.unwrap_or_default(),
                    rebuttal,
                    explanation: json(&explanation)?,
                    recovery: recovery.map(|r| json(&r)).transpose()?,
                    change_id,
                    follows,
                })
            },
        );
        match turn {
            Ok(turn) => turns.push(turn),
            Err(error) => {
                tracing::warn!(row = n, %error, "a conversation turn in the database does not read back; left out")
            }
        }
    }
    Ok(turns)
}

fn insert_change(tx: &Transaction<'_>, change: NewChange, at: &str) -> Result<StoredChange, StoreError> {
    let case = change.case.map(|c| to_json(&c).trim_matches('"').to_owned());
    tx.execute(
        "INSERT INTO changes (kind, who, at, scene, query, rebuttal, recovery_case, delta, state_before, state_after,
             undoes, conflicts)
         VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, '[]', '[]', ?9, ?10)",
        params![
            change.kind.code(),
            change.who,
            at,
            change.scene,
            change.query,
            change.rebuttal,
            case,
            to_json(&change.delta),
            change.undoes,
            Some(&change.conflicts).filter(|c| !c.is_empty()).map(to_json),
        ],
    )?;
    Ok(StoredChange {
        id: tx.last_insert_rowid(),
        kind: change.kind,
        who: change.who,
        at: at.to_owned(),
        query: change.query,
        rebuttal: change.rebuttal,
        case: change.case,
        delta: change.delta,
        state_before: change.state_before,
        state_after: change.state_after,
        undoes: change.undoes,
        conflicts: change.conflicts,
    })
}

fn insert_turn(
    tx: &Transaction<'_>,
    turn: NewTurn,
    at: &str,
    change_id: Option<i64>,
) -> Result<ConversationTurn, StoreError> {
    let kind = match turn.kind {
        TurnKind::Explain => "explain",
        TurnKind::Recover => "recover",
    };
    tx.execute(
        "INSERT INTO turns (kind, who, at, query, rebuttal, explanation, recovery, change_id, answers, follows)
         VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)",
        params![
            kind,
            turn.who,
            at,
            turn.query,
            turn.rebuttal,
            to_json(&turn.explanation),
            turn.recovery.as_ref().map(to_json),
            change_id,
            Some(&turn.answers).filter(|a| !a.is_empty()).map(to_json),
            turn.follows,
        ],
    )?;
    Ok(ConversationTurn {
        id: tx.last_insert_rowid(),
        kind: turn.kind,
        who: turn.who,
        at: at.to_owned(),
        query: turn.query,
        answers: turn.answers,
        rebuttal: turn.rebuttal,
        explanation: turn.explanation,
        recovery: turn.recovery,
        change_id,
        follows: turn.follows,
    })
}

/// Sends a job's answer once the batch's transaction has committed (or failed).
type Answer = Box<dyn FnOnce(Result<(), String>)>;

/// The database thread: runs queued jobs in batches, one transaction each, and answers every
/// job of a batch after its commit.
fn writer(mut connection: Connection, queue: mpsc::Receiver<Job>) {
    while let Ok(first) = queue.recv() {
        let (mut batch, mut close) = (Vec::new(), None);
        let mut next = Some(first);
        while let Some(job) = next.take() {
            match job {
                Job::Close(reply) => close = Some(reply),
                job => batch.push(job),
            }
            if close.is_none() && batch.len() < MAX_BATCH {
                next = queue.try_recv().ok();
            }
        }
        let at = now_rfc3339();
        let mut answers: Vec<Answer> = Vec::with_capacity(batch.len());
        let outcome = (|| -> Result<(), StoreError> {
            let tx = connection.transaction()?;
            for job in batch {
                match job {
                    Job::Turn(turn, reply) => {
                        let stored = insert_turn(&tx, *turn, &at, None)?;
                        answers.push(Box::new(move |r| {
                            let _ = reply.send(r.map(|()| stored));
                        }));
                    }
                    Job::Change(job, reply) => {
                        let (change, turn) = *job;
                        let stored = insert_change(&tx, change, &at)?;
                        let turn = turn.map(|t| insert_turn(&tx, t, &at, Some(stored.id))).transpose()?;
                        answers.push(Box::new(move |r| {
                            let _ = reply.send(r.map(|()| (stored, turn)));
                        }));
                    }
                    Job::History(query, reply) => {
                        let read = read_page(&tx, &query).and_then(|page| Ok((page, read_turns(&tx, query.turns)?)));
                        answers.push(Box::new(move |r| {
                            let _ = reply.send(r.and_then(|()| read.map_err(|e| e.to_string())));
                        }));
                    }
                    Job::UndoTarget(version, reply) => {
                        let read = read_undo_target(&tx, version);
                        answers.push(Box::new(move |r| {
                            let _ = reply.send(r.and_then(|()| read.map_err(|e| e.to_string())));
                        }));
                    }
                    Job::Close(_) => {}
                }
            }
            tx.commit()?;
            Ok(())
        })();
        // When the transaction failed, every job of the batch fails: none of it was written.
        // Jobs never reached (after the failing one) were dropped, and their callers see the
        // closed reply channel as a failure too.
        let outcome = outcome.map_err(|e| e.to_string());
        for answer in answers {
            answer(outcome.clone());
        }
        if let Some(reply) = close {
            // Every acknowledged change into the database file itself, and the log emptied.
            let checkpoint = connection
                .query_row("PRAGMA wal_checkpoint(TRUNCATE)", [], |row| row.get::<_, i64>(0))
                .map_err(|e| e.to_string())
                .and_then(|busy| if busy == 0 { Ok(()) } else { Err("the database was busy".to_owned()) });
            drop(connection);
            let _ = reply.send(checkpoint);
            return;
        }
    }
}

impl Store {
    async fn ask<T>(&self, make: impl FnOnce(Reply<T>) -> Job) -> Result<T, StoreError> {
        let (reply, answer) = oneshot::channel();
        self.jobs.send(make(reply)).map_err(|_| StoreError::Stopped)?;
        answer.await.map_err(|_| StoreError::Stopped)?.map_err(StoreError::Schema)
    }

    /// Records a conversation turn; returns after the commit.
    pub async fn log_turn(&self, turn: NewTurn) -> Result<ConversationTurn, StoreError> {
        self.ask(|reply| Job::Turn(Box::new(turn), reply)).await
    }

    /// Records a change (and the turn that led to it) in one transaction; returns after the
    /// commit.
    pub async fn record_change(
        &self,
        change: NewChange,
        turn: Option<NewTurn>,
    ) -> Result<(StoredChange, Option<ConversationTurn>), StoreError> {
        self.ask(|reply| Job::Change(Box::new((change, turn)), reply)).await
    }

    /// Writes what is queued, checkpoints the write-ahead log into the database file and closes
    /// the database; later calls fail with [`StoreError::Stopped`].
    pub async fn close(&self) -> Result<(), StoreError> {
        self.ask(Job::Close).await
    }

    /// A page of changes, newest first, and the latest `query.turns` conversation turns.
    pub async fn history(&self, query: PageQuery) -> Result<(Page, Vec<ConversationTurn>), StoreError> {
        self.ask(|reply| Job::History(Box::new(query), reply)).await
    }

    /// The change an undo at `version` reverts: the latest that is neither an undo nor undone.
    pub async fn undo_target(&self, version: u64) -> Result<Option<StoredChange>, StoreError> {
        let version = i64::try_from(version).unwrap_or(i64::MAX);
        self.ask(|reply| Job::UndoTarget(version, reply)).await
    }
}

/// The wall-clock time, RFC 3339 in UTC with milliseconds.
pub fn now_rfc3339() -> String {
    let since = SystemTime::now().duration_since(UNIX_EPOCH).unwrap_or_default();
    rfc3339(since.as_secs() as i64, since.subsec_millis())
}

fn rfc3339(seconds: i64, millis: u32) -> String {
    let days = seconds.div_euclid(86_400);
    let rest = seconds.rem_euclid(86_400);
    // Howard Hinnant's days-to-civil algorithm.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}.{millis:03}Z", rest / 3600, rest % 3600 / 60, rest % 60)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_are_rfc3339_utc() {
        assert_eq!(rfc3339(0, 0), "1970-01-01T00:00:00.000Z");
        assert_eq!(rfc3339(951_782_400, 5), "2000-02-29T00:00:00.005Z");
        assert_eq!(rfc3339(1_780_000_000, 123), "2026-05-28T20:26:40.123Z");
    }
}
