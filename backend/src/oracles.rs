//! Choosing and building the semantic matcher (docs/CONTRACT.md section 4): the embedded lexical oracle,
//! or a language model over the OpenAI chat-completions protocol.

use clap::ValueEnum;
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::llm::{LlmConfig, LlmOracle, SceneCandidates, SharedMemo, Strategy};
use reconcile_core::oracle::{Candidate, Choice, MatchKind, Oracle, OracleError, QueryParts, RebuttalParts};
use reconcile_core::scene::Scene;

use crate::llm::{HttpTransport, LlmSettings, SettingsError};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OracleKind {
    /// The embedded matcher (offline).
    Lexical,
    /// A language model over the OpenAI chat-completions protocol (`RECONCILE_LLM_URL`).
    Llm,
}

/// `--strategy`: how the language model is asked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum StrategyKind {
    /// The paper's workflow: one call per search step.
    Stepwise,
    /// Candidates narrowed first, then one structured question per explanation.
    #[default]
    Fused,
}

impl From<StrategyKind> for Strategy {
    fn from(kind: StrategyKind) -> Strategy {
        match kind {
            StrategyKind::Stepwise => Strategy::Stepwise,
            StrategyKind::Fused => Strategy::Fused,
        }
    }
}

/// What the oracle is built for: the scene whose lists the fused question offers, and the memo
/// of answers it shares with the other oracles of the server or the evaluation run, if any.
#[derive(Debug, Clone, Copy)]
pub struct OracleFor<'a> {
    pub scene: &'a Scene,
    pub strategy: StrategyKind,
    pub use_dictionary: bool,
    pub memo: Option<&'a SharedMemo>,
}

/// The oracle to use, from `--oracle` and the environment (docs/CONTRACT.md section 4). A configuration
/// that cannot work (a bad `RECONCILE_LLM_TIMEOUT_S`, ...) is an error for the caller to report.
pub fn choose_oracle(
    requested: Option<OracleKind>,
    target: OracleFor<'_>,
) -> Result<Box<dyn Oracle + Send>, SettingsError> {
    let settings = LlmSettings::from_env()?;
    let kind = requested.unwrap_or(if settings.is_some() { OracleKind::Llm } else { OracleKind::Lexical });
    Ok(match (kind, settings) {
        (OracleKind::Lexical, _) => Box::new(LexicalOracle::new()),
        (OracleKind::Llm, None) => Box::new(Unconfigured),
        (OracleKind::Llm, Some(settings)) => Box::new(llm_oracle(&settings, target)?),
    })
}

/// The language-model oracle that gives a late answer ([`crate::server`]'s follow-up of an
/// explanation whose model missed its deadline): the configured one, with the whole of one
/// call's time (`RECONCILE_LLM_TIMEOUT_S`) as its deadline when that is longer. `None` when the
/// language model is not the configured oracle.
pub fn late_oracle(
    requested: Option<OracleKind>,
    target: OracleFor<'_>,
) -> Result<Option<LlmOracle<HttpTransport>>, SettingsError> {
    let Some(mut settings) = LlmSettings::from_env()? else {
        return Ok(None);
    };
    if requested == Some(OracleKind::Lexical) {
        return Ok(None);
    }
    settings.deadline = settings.deadline.max(settings.timeout);
    llm_oracle(&settings, target).map(Some)
}

/// The language-model oracle over HTTP.
pub fn llm_oracle(settings: &LlmSettings, target: OracleFor<'_>) -> Result<LlmOracle<HttpTransport>, SettingsError> {
    let transport = HttpTransport::new(settings)?;
    let config = LlmConfig { seed: settings.seed, ..LlmConfig::with_model(&settings.model) };
    let candidates = SceneCandidates::from_scene(target.scene, target.use_dictionary);
    let oracle = LlmOracle::new(transport, config, target.strategy.into(), candidates);
    Ok(match target.memo {
        Some(memo) => oracle.with_memo(memo.clone()),
        None => oracle,
    })
}

/// `--oracle llm` without `RECONCILE_LLM_URL`: every call fails, so the pipeline answers from the
/// embedded oracle and reports `degraded: true` with the reason.
#[derive(Debug)]
struct Unconfigured;

impl Unconfigured {
    fn reason(&self) -> OracleError {
        OracleError::Unavailable("RECONCILE_LLM_URL is not set".into())
    }
}

impl Oracle for Unconfigured {
    fn name(&self) -> &str {
        "llm"
    }

    fn read_query(&mut self, _query: &str) -> Result<QueryParts, OracleError> {
        Err(self.reason())
    }

    fn choose(&mut self, _kind: MatchKind, _phrase: &str, _candidates: &[Candidate]) -> Result<Choice, OracleError> {
        Err(self.reason())
    }

    fn read_rebuttal(&mut self, _rebuttal: &str) -> Result<RebuttalParts, OracleError> {
        Err(self.reason())
    }
}
