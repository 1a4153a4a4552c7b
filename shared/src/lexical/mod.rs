//! The embedded `lexical` oracle: a data-driven matcher of everyday English onto robot symbols.

use crate::oracle::{Candidate, Choice, MatchKind, Oracle, OracleError, QueryParts};

/// The embedded lexicon (from `assets/lexicon/`).
#[derive(Debug, Default)]
pub struct Lexicon {}

impl Lexicon {
    /// The lexicon compiled into the binary.
    pub fn embedded() -> &'static Lexicon {
        static LEXICON: Lexicon = Lexicon {};
        &LEXICON
    }

    /// Whether `word` is a modifier (colour, size, material...) that English puts before a noun.
    pub fn is_modifier(&self, _word: &str) -> bool {
        false
    }

    /// Whether `word` is an English word of the lexicon.
    pub fn is_known_word(&self, _word: &str) -> bool {
        true
    }
}

/// The words of a robot symbol, lower case, without the `$n` instance suffix.
pub fn tokens(symbol: &str) -> Vec<String> {
    let base = symbol.split('$').next().unwrap_or(symbol);
    base.split(|c: char| !c.is_alphanumeric()).filter(|t| !t.is_empty()).map(str::to_lowercase).collect()
}

/// The embedded oracle.
#[derive(Debug, Default)]
pub struct LexicalOracle {}

impl LexicalOracle {
    pub fn new() -> Self {
        LexicalOracle {}
    }
}

impl Oracle for LexicalOracle {
    fn name(&self) -> &str {
        "lexical"
    }

    fn read_query(&mut self, _query: &str) -> Result<QueryParts, OracleError> {
        Ok(QueryParts::default())
    }

    fn choose(&mut self, _kind: MatchKind, _phrase: &str, _candidates: &[Candidate]) -> Result<Choice, OracleError> {
        Ok(Choice::NoMatch)
    }
}
