//! The language-model oracle: Mistral-Small-3.2 (or any model behind an OpenAI-compatible
//! chat-completions server) as the paper's semantic matcher, with everything but the HTTP call.
//!
//! - [`prompts`]: the templates of `assets/prompts/` (chain of thought, few-shot examples).
//! - [`answers`]: the structs answers are parsed into, their JSON schemas, and validation.
//! - [`questions`]: one [`ChatRequest`] per question, with the live candidates as schema `enum`s.
//! - [`protocol`]: the chat-completions request and reply types.
//! - [`narrow`]: the `fused` strategy's deterministic shortlist.
//! - [`grounding`]: the check that every phrase the model read is in the person's text.
//! - [`memo`]: the valid answers already given, so that the same question is not asked twice.
//!
//! [`LlmOracle`] implements [`Oracle`] over a [`ChatTransport`], which the shell fulfils (the
//! backend's `reqwest` client; tests script it). Nothing the model says is trusted: every answer
//! must be bare JSON of the schema that was sent (bounds included), naming only symbols that were
//! offered and only phrases the person wrote, or the call is an [`OracleError`], which the
//! pipeline answers from the embedded oracle with `degraded: true`.
//!
//! An answer (an explanation, or a recovery with its explanation) starts at
//! [`Oracle::read_query`], which tells the transport with [`ChatTransport::begin_answer`]: the
//! shell holds the answer's deadline there, since the core reads no clock.

pub mod answers;
pub mod grounding;
pub mod memo;
pub mod narrow;
pub mod prompts;
pub mod protocol;
pub mod questions;

#[cfg(test)]
mod tests;

use std::fmt;

use crate::lexical::LexicalOracle;
use crate::oracle::{CameraFrame, Candidate, Choice, MatchKind, Oracle, OracleError, QueryParts, RebuttalParts};
use crate::scene::Scene;

pub use answers::{Distance, FusedReading, Horizontal, ImageLocation};
pub use memo::{AnswerMemo, SharedMemo};
pub use protocol::{ChatRequest, ChatResponse, Usage};
pub use questions::{DEFAULT_MODEL, DEFAULT_SEED, LlmConfig, TEMPERATURE};

use answers::{FusedAnswer, LocateAnswer, MatchAnswer, QueryAnswer, RebuttalAnswer, Rejection};
use grounding::PersonText;
use questions::FusedOffer;

/// How the oracle asks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Strategy {
    /// The paper's workflow: one call per question the pipeline asks (reading the query, then
    /// each match).
    Stepwise,
    /// One structured call per explanation: the query reading with the class and skill choices,
    /// over deterministically narrowed candidates; a question it does not cover gets its own call.
    #[default]
    Fused,
}

/// The words of a reason that says the answer's deadline passed ([`TransportError::Deadline`]).
pub const DEADLINE_PASSED: &str = "the answer's deadline";

/// The words of a reason that says the model read a phrase the person did not write.
pub const NOT_IN_TEXT: &str = "not in the person's text";

/// The words of a reason that says the model named a symbol it was not offered.
pub const NOT_OFFERED: &str = "not among the";

/// Why an answer fell back to the embedded matcher, read from its `degraded_reason`: the cause
/// of the last attempt (the one that gave up), for `reconcile eval`'s count per cause.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FallbackCause {
    /// The answer's deadline passed ([`TransportError::Deadline`]).
    Deadline,
    /// No answer came: no server configured, no connection, a timeout of one call, an HTTP error.
    Unreachable,
    /// An answer came but read a phrase the person did not write or named a symbol (a class, an
    /// instance, a skill) it was not offered, or chose a skill with no action phrase.
    Ungrounded,
    /// An answer came but was not the schema's bare JSON: prose, cut off, too long, refused.
    Invalid,
}

impl FallbackCause {
    pub const ALL: [FallbackCause; 4] =
        [FallbackCause::Deadline, FallbackCause::Unreachable, FallbackCause::Ungrounded, FallbackCause::Invalid];

    /// The cause of a fallback whose reason is `reason` (an [`OracleError`]'s text, with its
    /// attempts): a reason this does not recognise counts as [`FallbackCause::Unreachable`] when
    /// the model was not reached and as [`FallbackCause::Invalid`] otherwise.
    pub fn of(reason: &str) -> FallbackCause {
        // "<last> (2 attempts; before: <earlier>)": the last attempt decides.
        let last = reason.split("; before: ").next().unwrap_or(reason);
        let unreached = OracleError::Unavailable(String::new()).to_string();
        if last.contains(DEADLINE_PASSED) {
            FallbackCause::Deadline
        } else if last.starts_with(unreached.trim_end_matches([':', ' '])) {
            FallbackCause::Unreachable
        } else if last.contains(NOT_IN_TEXT)
            || last.contains(NOT_OFFERED)
            || last.contains(CHOSE_CANDIDATE)
            || last.contains(NO_ACTION_PHRASE)
        {
            FallbackCause::Ungrounded
        } else {
            FallbackCause::Invalid
        }
    }

    /// The cause's name in `reconcile eval`'s report: `deadline`, `unreachable`, `ungrounded`,
    /// `invalid`.
    pub fn name(self) -> &'static str {
        match self {
            FallbackCause::Deadline => "deadline",
            FallbackCause::Unreachable => "unreachable",
            FallbackCause::Ungrounded => "ungrounded",
            FallbackCause::Invalid => "invalid",
        }
    }
}

/// The words of a reason that says the model chose a candidate index beyond those offered.
pub const CHOSE_CANDIDATE: &str = "chose candidate";

/// The words of a reason that says the model chose a skill but read no action phrase.
pub const NO_ACTION_PHRASE: &str = "a skill without an action phrase";

/// Whether an explanation is the embedded matcher's because the language model missed the
/// answer's deadline (rather than failing or answering nonsense), so that a later answer of the
/// model's may still come.
pub fn missed_deadline(explanation: &crate::wire::Explanation) -> bool {
    explanation.degraded && explanation.degraded_reason.as_deref().is_some_and(|r| r.contains(DEADLINE_PASSED))
}

/// Why one chat-completions call failed, as the shell reports it.
#[derive(Debug, Clone, PartialEq)]
pub enum TransportError {
    /// No answer within the configured time of one call.
    Timeout { seconds: f64 },
    /// The whole answer's deadline passed: the call was cut off, or not made.
    Deadline { seconds: f64 },
    /// No connection, or it dropped before the answer was complete. A short summary.
    Connection(String),
    /// The server answered with an HTTP error status.
    Status(u16),
    /// The request could not be made at all (a bad URL, ...): asking again will not help.
    Config(String),
}

impl TransportError {
    /// Timeouts, dropped connections and server errors may pass; client errors (4xx) will not,
    /// and after the answer's deadline there is no time left to ask again.
    pub fn worth_retrying(&self) -> bool {
        match self {
            TransportError::Timeout { .. } | TransportError::Connection(_) => true,
            TransportError::Status(code) => *code >= 500,
            TransportError::Config(_) | TransportError::Deadline { .. } => false,
        }
    }
}

impl fmt::Display for TransportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TransportError::Timeout { seconds } => write!(f, "no answer within {seconds} s"),
            TransportError::Deadline { seconds } => write!(f, "{DEADLINE_PASSED} of {seconds} s passed"),
            TransportError::Connection(summary) => f.write_str(summary),
            TransportError::Status(code) => write!(f, "the server answered HTTP {code}"),
            TransportError::Config(summary) => f.write_str(summary),
        }
    }
}

/// One chat-completions call: the request as a value in, the reply's body (JSON text) out.
pub trait ChatTransport {
    fn complete(&mut self, request: &ChatRequest) -> Result<String, TransportError>;

    /// A new answer starts: every call until the next one belongs to it. A transport with a
    /// deadline per answer starts its clock here and fails calls with
    /// [`TransportError::Deadline`] once it has passed.
    fn begin_answer(&mut self) {}
}

impl<T: ChatTransport + ?Sized> ChatTransport for &mut T {
    fn complete(&mut self, request: &ChatRequest) -> Result<String, TransportError> {
        (**self).complete(request)
    }

    fn begin_answer(&mut self) {
        (**self).begin_answer();
    }
}

/// What the oracle has spent: calls made (retries included) and tokens as the server reports them,
/// and the questions answered from the memo instead of a call.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CallStats {
    pub calls: u64,
    pub prompt_tokens: u64,
    pub completion_tokens: u64,
    pub recalled: u64,
}

/// The scene's candidate lists, which the fused question offers up front: classes with their
/// dictionary entries and descriptions, and action schemas. They come from the object database
/// and the domain, which recovery never changes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneCandidates {
    pub classes: Vec<Candidate>,
    pub actions: Vec<Candidate>,
}

impl SceneCandidates {
    /// The lists as the pipeline offers them (with `use_dictionary` as in `ExplainOptions`).
    pub fn from_scene(scene: &Scene, use_dictionary: bool) -> Self {
        SceneCandidates {
            classes: crate::explain::class_candidates(scene, use_dictionary),
            actions: crate::explain::action_candidates(scene, use_dictionary),
        }
    }
}

/// How many times one question is asked at most (the first try and one retry).
const MAX_ATTEMPTS: u32 = 2;

/// The language-model oracle (`"oracle": "llm"`).
pub struct LlmOracle<T> {
    transport: T,
    config: LlmConfig,
    strategy: Strategy,
    scene: SceneCandidates,
    /// The fused answer for the explanation in progress.
    reading: Option<FusedReading>,
    lexical: LexicalOracle,
    stats: CallStats,
    memo: Option<SharedMemo>,
}

impl<T> fmt::Debug for LlmOracle<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LlmOracle")
            .field("model", &self.config.model)
            .field("strategy", &self.strategy)
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

impl<T: ChatTransport> LlmOracle<T> {
    /// The paper's workflow: one call per question.
    pub fn stepwise(transport: T, config: LlmConfig) -> Self {
        LlmOracle::new(transport, config, Strategy::Stepwise, SceneCandidates::default())
    }

    /// One call per explanation over the scene's lists.
    pub fn fused(transport: T, config: LlmConfig, scene: SceneCandidates) -> Self {
        LlmOracle::new(transport, config, Strategy::Fused, scene)
    }

    pub fn new(transport: T, config: LlmConfig, strategy: Strategy, scene: SceneCandidates) -> Self {
        LlmOracle {
            transport,
            config,
            strategy,
            scene,
            reading: None,
            lexical: LexicalOracle::new(),
            stats: CallStats::default(),
            memo: None,
        }
    }

    pub fn strategy(&self) -> Strategy {
        self.strategy
    }

    pub fn stats(&self) -> CallStats {
        self.stats
    }

    /// Shares `memo` with this oracle: a question it holds a valid answer to is answered from it,
    /// with no call (see [`memo`]).
    pub fn with_memo(mut self, memo: SharedMemo) -> Self {
        self.memo = Some(memo);
        self
    }

    pub fn transport(&self) -> &T {
        &self.transport
    }

    /// Asks `request`, parses the answer as `A`, checks it against the schema sent and validates
    /// it with `check`; retries once when that may help (timeouts, dropped connections, 5xx,
    /// answers that did not validate), never for a client error, a refusal or a passed deadline.
    /// A failure's reason names every attempt's.
    fn ask<A, R>(
        &mut self,
        request: &crate::llm::ChatRequest,
        check: impl Fn(&A) -> Result<R, Rejection>,
    ) -> Result<R, OracleError>
    where
        A: for<'de> serde::Deserialize<'de>,
    {
        let mut failures: Vec<OracleError> = Vec::new();
        let mut request = request.clone();
        for attempt in 1..=MAX_ATTEMPTS {
            if attempt > 1 {
                // The same request with the same seed gets the same answer from a deterministic
                // server; the retry's seed is the next one, so a run still repeats exactly.
                request.seed = request.seed.map(|s| s.wrapping_add(1));
            }
            let (error, worth_retrying) = match self.attempt(&request, &check) {
                Ok(value) => return Ok(value),
                Err(Failure::Transport(e)) => {
                    let retry = e.worth_retrying();
                    (OracleError::Unavailable(e.to_string()), retry)
                }
                Err(Failure::Answer(r)) => (OracleError::InvalidAnswer(r.reason), r.worth_retrying),
            };
            failures.push(error);
            if !worth_retrying {
                break;
            }
        }
        Err(of_attempts(failures))
    }

    fn attempt<A, R>(
        &mut self,
        request: &ChatRequest,
        check: &impl Fn(&A) -> Result<R, Rejection>,
    ) -> Result<R, Failure>
    where
        A: for<'de> serde::Deserialize<'de>,
    {
        let key = self.memo.as_ref().and_then(|_| AnswerMemo::key(request));
        if let (Some(memo), Some(key)) = (&self.memo, &key) {
            let recalled = memo.lock().ok().and_then(|mut memo| memo.recall(key));
            if let Some(value) = recalled.and_then(|content| read_answer(&content, request, check).ok()) {
                self.stats.recalled += 1;
                return Ok(value);
            }
        }
        self.stats.calls += 1;
        let body = self.transport.complete(request).map_err(Failure::Transport)?;
        let reply: ChatResponse = serde_json::from_str(&body)
            .map_err(|_| Failure::Answer(Rejection::retry("the server's reply was not a chat completion")))?;
        if let Some(usage) = reply.usage {
            self.stats.prompt_tokens += usage.prompt_tokens;
            self.stats.completion_tokens += usage.completion_tokens;
        }
        let Some(first) = reply.choices.into_iter().next() else {
            return Err(Failure::Answer(Rejection::retry("the server's reply had no answer")));
        };
        if first.message.refusal.as_deref().is_some_and(|r| !r.trim().is_empty()) {
            return Err(Failure::Answer(Rejection::fatal("the model refused to answer")));
        }
        if first.finish_reason.as_deref() == Some("length") {
            return Err(Failure::Answer(Rejection::fatal("the answer was cut off at its token limit")));
        }
        let content = first.message.content.unwrap_or_default();
        let value = read_answer(&content, request, check).map_err(Failure::Answer)?;
        if let (Some(memo), Some(key)) = (&self.memo, key)
            && let Ok(mut memo) = memo.lock()
        {
            memo.keep(key, content);
        }
        Ok(value)
    }

    fn read_query_stepwise(&mut self, query: &str) -> Result<QueryParts, OracleError> {
        let request = questions::query_question(&self.config, query);
        let text = PersonText::new(query);
        self.ask(&request, |a: &QueryAnswer| answers::query_parts(a, &text))
    }

    fn read_query_fused(&mut self, query: &str) -> Result<QueryParts, OracleError> {
        let scene = std::mem::take(&mut self.scene);
        let result = self.ask_fused(query, &scene);
        self.scene = scene;
        let reading = result?;
        let parts = reading.parts.clone();
        self.reading = Some(reading);
        Ok(parts)
    }

    fn ask_fused(&mut self, query: &str, scene: &SceneCandidates) -> Result<FusedReading, OracleError> {
        let class_list = narrow::shortlist(query, MatchKind::ObjectClass, &scene.classes, &mut self.lexical);
        let action_list = narrow::shortlist(query, MatchKind::Action, &scene.actions, &mut self.lexical);
        let shown_classes: Vec<Candidate> = class_list.iter().map(|&i| scene.classes[i].clone()).collect();
        let shown_actions: Vec<Candidate> = action_list.iter().map(|&i| scene.actions[i].clone()).collect();
        let class_symbols = narrow::accepted(&scene.classes, &class_list);
        let action_symbols = narrow::accepted(&scene.actions, &action_list);
        let offer = FusedOffer {
            shown_classes: &shown_classes,
            shown_actions: &shown_actions,
            class_symbols: &class_symbols,
            action_symbols: &action_symbols,
        };
        let request = questions::fused_question(&self.config, query, offer);
        let text = PersonText::new(query);
        self.ask(&request, |a: &FusedAnswer| answers::fused_reading(a, &class_symbols, &action_symbols, &text))
    }

    /// Recovery case 1, the VLM step: is the object `phrase` means in the camera image (JPEG
    /// bytes), and where? `Ok(None)` when the model does not see it. The caller checks any
    /// movement it derives from the answer in the twin before offering it. The question belongs
    /// to the answer in progress (the recovery that asks it), and so to its deadline.
    pub fn locate(&mut self, phrase: &str, jpeg: &[u8]) -> Result<Option<ImageLocation>, OracleError> {
        if !questions::is_jpeg(jpeg) {
            return Err(OracleError::Unavailable("the camera frame is not a JPEG image".into()));
        }
        let phrase: String = phrase.chars().take(answers::MAX_PHRASE_CHARS).collect();
        let request = questions::locate_question(&self.config, &phrase, jpeg);
        self.ask(&request, |a: &LocateAnswer| answers::image_location(a))
    }
}

/// The model's answer (its message's content) read against the request's schema and checked.
fn read_answer<A, R>(
    content: &str,
    request: &ChatRequest,
    check: &impl Fn(&A) -> Result<R, Rejection>,
) -> Result<R, Rejection>
where
    A: for<'de> serde::Deserialize<'de>,
{
    let value = answers::parse_json(content)?;
    answers::conforms(&value, &request.response_format.json_schema.schema)?;
    let answer: A = answers::read_value(value)?;
    check(&answer)
}

/// One attempt's failure.
enum Failure {
    Transport(TransportError),
    Answer(Rejection),
}

/// One error for all the attempts at a question: the last one's kind and reason, with the count
/// of attempts and, when an earlier one failed otherwise, its reason too.
fn of_attempts(mut failures: Vec<OracleError>) -> OracleError {
    let Some(last) = failures.pop() else {
        return OracleError::Unavailable("no call was made".into());
    };
    if failures.is_empty() {
        return last;
    }
    let attempts = failures.len() + 1;
    let reason = |e: &OracleError| match e {
        OracleError::Unavailable(r) | OracleError::InvalidAnswer(r) => r.clone(),
    };
    let last_reason = reason(&last);
    let earlier: Vec<String> = failures.iter().map(reason).filter(|r| *r != last_reason).collect();
    let summary = if earlier.is_empty() {
        format!("{last_reason} ({attempts} attempts)")
    } else {
        format!("{last_reason} ({attempts} attempts; before: {})", earlier.join("; "))
    };
    match last {
        OracleError::Unavailable(_) => OracleError::Unavailable(summary),
        OracleError::InvalidAnswer(_) => OracleError::InvalidAnswer(summary),
    }
}

impl<T: ChatTransport> Oracle for LlmOracle<T> {
    fn name(&self) -> &str {
        "llm"
    }

    fn read_query(&mut self, query: &str) -> Result<QueryParts, OracleError> {
        // A new explanation, and with it a new answer: what was read for the last one no longer
        // applies, and the answer's deadline starts now.
        self.reading = None;
        self.transport.begin_answer();
        match self.strategy {
            Strategy::Fused if !self.scene.classes.is_empty() => self.read_query_fused(query),
            _ => self.read_query_stepwise(query),
        }
    }

    fn choose(&mut self, kind: MatchKind, phrase: &str, candidates: &[Candidate]) -> Result<Choice, OracleError> {
        if candidates.is_empty() {
            return Ok(Choice::NoMatch);
        }
        if let Some(choice) = self.reading.as_ref().and_then(|r| r.answer(kind, phrase, candidates)) {
            return Ok(choice);
        }
        let request = questions::match_question(&self.config, kind, phrase, candidates);
        self.ask(&request, |a: &MatchAnswer| answers::match_choice(a, candidates))
    }

    fn read_rebuttal(&mut self, rebuttal: &str) -> Result<RebuttalParts, OracleError> {
        let request = questions::rebuttal_question(&self.config, rebuttal);
        let text = PersonText::new(rebuttal);
        self.ask(&request, |a: &RebuttalAnswer| answers::rebuttal_parts(a, &text))
    }

    /// The chat-completions request carries the image as `image_url` content (a `data:` URL),
    /// which vision models (Mistral-Small-3.2 among them) read.
    fn sees_images(&self) -> bool {
        true
    }

    fn locate_in(&mut self, phrase: &str, frame: &CameraFrame) -> Result<Option<ImageLocation>, OracleError> {
        self.locate(phrase, &frame.data)
    }
}
