//! The threads that run the core pipeline. Each keeps one long-lived oracle (the lexical
//! oracle caches its analyses of candidate names across calls, and an oracle is not `Send`, so
//! it is built on the thread that uses it and never moves). Async handlers queue a job and await
//! its answer; the runtime's threads never block on the pipeline.

use reconcile_backend::llm::LlmSettings;
use reconcile_backend::oracles::{OracleFor, OracleKind, StrategyKind, choose_oracle, late_oracle};
use reconcile_core::explain::{ExplainOptions, QueryError, explain_answered};
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::llm::{AnswerMemo, SharedMemo};
use reconcile_core::oracle::{CameraFrame, Oracle};
use reconcile_core::recover::{RecoverOptions, Recovered, recover_answered};
use reconcile_core::scene::Scene;
use reconcile_core::wire::Explanation;
use std::sync::mpsc::{self, SyncSender, TrySendError};
use std::sync::{Arc, Mutex};
use tokio::sync::oneshot;

/// Why a job did not run.
#[derive(Debug, thiserror::Error)]
pub enum WorkError {
    #[error("{0}")]
    Query(#[from] QueryError),
    /// Every worker is busy and the queue is full.
    #[error("all workers are busy")]
    Busy,
    /// The worker stopped (it panicked, or the pool is shutting down).
    #[error("the worker stopped before answering")]
    Stopped,
}

enum Job {
    Explain {
        scene: Arc<Scene>,
        query: String,
        answers: Vec<String>,
        reply: oneshot::Sender<Result<Explanation, QueryError>>,
    },
    Recover {
        scene: Arc<Scene>,
        query: String,
        answers: Vec<String>,
        rebuttal: String,
        /// The robot's latest camera picture, for the camera question of recovery.
        camera: Option<CameraFrame>,
        reply: oneshot::Sender<Result<Recovered, QueryError>>,
    },
}

/// The pool of pipeline threads, and the one thread of late answers.
#[derive(Debug, Clone)]
pub struct Workers {
    jobs: SyncSender<Job>,
    /// The thread that asks the language model again, with a whole call's time, when it missed
    /// an answer's deadline; `None` when the language model is not the configured oracle.
    late: Option<SyncSender<Job>>,
}

/// At most this many late answers wait; more are not asked (the person has the quick answer).
const LATE_QUEUE: usize = 2;

impl std::fmt::Debug for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Job::Explain { .. } => "Job::Explain",
            Job::Recover { .. } => "Job::Recover",
        })
    }
}

impl Workers {
    /// Starts `count` threads, each with its own oracle of `kind`; at most `queue` jobs wait.
    /// A thread builds its oracle for the scene of its job and builds it again when the live model
    /// has changed (a language model's fused strategy is told the scene's candidates).
    pub fn start(
        count: usize,
        queue: usize,
        kind: Option<OracleKind>,
        strategy: StrategyKind,
    ) -> std::io::Result<Workers> {
        let (jobs, receiver) = mpsc::sync_channel::<Job>(queue);
        let receiver = Arc::new(Mutex::new(receiver));
        // The model's answers, shared by every thread: a recovery reads its query from the memo
        // when the model answered it for the person's turn (or as a late answer).
        let memo = AnswerMemo::shared();
        for n in 0..count.max(1) {
            let receiver = Arc::clone(&receiver);
            let memo = Arc::clone(&memo);
            std::thread::Builder::new().name(format!("reconcile-worker-{n}")).spawn(move || {
                let mut current: Option<(Arc<Scene>, Box<dyn Oracle + Send>)> = None;
                let oracle_for = |current: &mut Option<(Arc<Scene>, Box<dyn Oracle + Send>)>, scene: &Arc<Scene>| {
                    if let Some((built_for, oracle)) = current.take()
                        && Arc::ptr_eq(&built_for, scene)
                    {
                        return oracle;
                    }
                    // The configuration was checked when the server started; should building
                    // fail now, the embedded oracle answers.
                    choose_oracle(kind, OracleFor { scene, strategy, use_dictionary: true, memo: Some(&memo) })
                        .unwrap_or_else(|_| Box::new(LexicalOracle::new()))
                };
                loop {
                    // The lock is held only while taking the next job.
                    let job = match receiver.lock() {
                        Ok(receiver) => receiver.recv(),
                        Err(_) => return,
                    };
                    match job {
                        Ok(Job::Explain { scene, query, answers, reply }) => {
                            let mut oracle = oracle_for(&mut current, &scene);
                            let options = ExplainOptions::default();
                            let _ = reply.send(explain_answered(&scene, &query, &answers, oracle.as_mut(), options));
                            current = Some((scene, oracle));
                        }
                        Ok(Job::Recover { scene, query, answers, rebuttal, camera, reply }) => {
                            let mut oracle = oracle_for(&mut current, &scene);
                            let options = RecoverOptions { camera, ..RecoverOptions::default() };
                            let recovered =
                                recover_answered(&scene, &query, &answers, &rebuttal, oracle.as_mut(), &options);
                            let _ = reply.send(recovered);
                            current = Some((scene, oracle));
                        }
                        Err(_) => return,
                    }
                }
            })?;
        }
        let late = match (kind, LlmSettings::from_env()) {
            (Some(OracleKind::Lexical), _) | (_, Ok(None) | Err(_)) => None,
            _ => Some(Self::start_late(strategy, memo)?),
        };
        Ok(Workers { jobs, late })
    }

    /// The thread of late answers: each explanation is asked of the language model alone (no
    /// fallback: an answer that does not come or does not validate is no answer).
    fn start_late(strategy: StrategyKind, memo: SharedMemo) -> std::io::Result<SyncSender<Job>> {
        let (jobs, receiver) = mpsc::sync_channel::<Job>(LATE_QUEUE);
        std::thread::Builder::new().name("reconcile-late".into()).spawn(move || {
            while let Ok(job) = receiver.recv() {
                let Job::Explain { scene, query, answers, reply } = job else { continue };
                let target = OracleFor { scene: &scene, strategy, use_dictionary: true, memo: Some(&memo) };
                let Ok(Some(mut oracle)) = late_oracle(Some(OracleKind::Llm), target) else { continue };
                let _ = reply.send(explain_answered(&scene, &query, &answers, &mut oracle, ExplainOptions::default()));
            }
        })?;
        Ok(jobs)
    }

    /// The language model's own answer to `query`, asked again with a whole call's time after it
    /// missed the answer's deadline; `None` when there is no language model, the late thread is
    /// busy, or the model did not answer (the answer would be the embedded matcher's again).
    pub async fn late_explain(&self, scene: Arc<Scene>, query: String, answers: Vec<String>) -> Option<Explanation> {
        let late = self.late.as_ref()?;
        let (reply, answer) = oneshot::channel();
        late.try_send(Job::Explain { scene, query, answers, reply }).ok()?;
        answer.await.ok()?.ok().filter(|e| !e.degraded)
    }

    fn submit(&self, job: Job) -> Result<(), WorkError> {
        self.jobs.try_send(job).map_err(|e| match e {
            TrySendError::Full(_) => WorkError::Busy,
            TrySendError::Disconnected(_) => WorkError::Stopped,
        })
    }

    /// Explains `query` on `scene`, with the answers to clarifying questions of the turn.
    pub async fn explain(
        &self,
        scene: Arc<Scene>,
        query: String,
        answers: Vec<String>,
    ) -> Result<Explanation, WorkError> {
        let (reply, answer) = oneshot::channel();
        self.submit(Job::Explain { scene, query, answers, reply })?;
        Ok(answer.await.map_err(|_| WorkError::Stopped)??)
    }

    /// Explains `query` on `scene` (with the turn's answers), then recovers from `rebuttal`,
    /// with the robot's latest camera picture when there is one.
    pub async fn recover(
        &self,
        scene: Arc<Scene>,
        query: String,
        answers: Vec<String>,
        rebuttal: String,
        camera: Option<CameraFrame>,
    ) -> Result<Recovered, WorkError> {
        let (reply, answer) = oneshot::channel();
        self.submit(Job::Recover { scene, query, answers, rebuttal, camera, reply })?;
        Ok(answer.await.map_err(|_| WorkError::Stopped)??)
    }
}
