//! Choosing and building the semantic matcher (CONTRACT section 4): the embedded lexical oracle,
//! or a language model over the OpenAI chat-completions protocol.

use clap::ValueEnum;
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::oracle::{Candidate, Choice, MatchKind, Oracle, OracleError, QueryParts, RebuttalParts};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OracleKind {
    /// The embedded matcher (offline).
    Lexical,
    /// A language model over the OpenAI chat-completions protocol (`RECONCILE_LLM_URL`).
    Llm,
}

/// The oracle to use, from `--oracle` and the environment (CONTRACT section 4).
pub fn choose_oracle(requested: Option<OracleKind>) -> Box<dyn Oracle> {
    let configured = std::env::var("RECONCILE_LLM_URL").ok().filter(|u| !u.trim().is_empty());
    let kind = requested.unwrap_or(if configured.is_some() { OracleKind::Llm } else { OracleKind::Lexical });
    match kind {
        OracleKind::Lexical => Box::new(LexicalOracle::new()),
        OracleKind::Llm => Box::new(MissingLlm { url: configured }),
    }
}

/// Stands in for the language-model oracle in this version: every call fails, so the pipeline
/// answers from the embedded oracle and reports `degraded: true` with the reason.
#[derive(Debug)]
struct MissingLlm {
    url: Option<String>,
}

impl MissingLlm {
    fn reason(&self) -> OracleError {
        OracleError::Unavailable(match &self.url {
            Some(url) => format!("this build has no language-model client yet (RECONCILE_LLM_URL={url})"),
            None => "RECONCILE_LLM_URL is not set".into(),
        })
    }
}

impl Oracle for MissingLlm {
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
