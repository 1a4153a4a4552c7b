//! The semantic-matching interface (the paper's "oracle"): reading a query, and choosing which
//! of the robot's symbols a phrase of the person's means.
//!
//! The explanation pipeline ([`crate::explain`]) asks only these questions, so an embedded matcher
//! ([`crate::lexical`]) and a language model (in the backend) are interchangeable. An oracle is
//! untrusted: the pipeline checks every index it returns against the candidates it offered.

use thiserror::Error;

pub use crate::llm::ImageLocation;

/// An object phrase read from a query, with the words that introduced it.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ObjectPhrase {
    /// The phrase as the person wrote it, adjectives included, articles dropped: `"greenish cup"`.
    pub text: String,
    /// The preposition right before the phrase, lower case, if any: `"into"`, `"from"`, `"with"`.
    pub role: Option<String>,
}

/// What the oracle read from a query.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct QueryParts {
    /// The action phrase as written (`"pick up"`, `"pour"`), `None` when the query names no action.
    pub action: Option<String>,
    /// The object phrases in the order they appear; empty when the query names no object.
    pub objects: Vec<ObjectPhrase>,
}

/// Which of the robot's models a choice is made in; oracles may weigh evidence differently.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MatchKind {
    /// Step 1: classes of the object database.
    ObjectClass,
    /// Steps 2 and 4: action schemas (the robot's skills).
    Action,
    /// Step 3: instances of the world model.
    Instance,
    /// Recovery: which state (predicate and polarity) a phrase of a rebuttal asserts. Candidates
    /// are `predicate` (true) or `not predicate` (false), described in words ("is open").
    State,
}

/// One symbol the phrase may mean, with the English the robot has for it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Candidate {
    /// The robot's symbol: `mug_green`, `pour_from`, `mug_green$2`.
    pub symbol: String,
    /// English for the symbol, most specific first: a dictionary translation, a description,
    /// the PDDL type. The symbol itself is always matched too.
    pub descriptions: Vec<String>,
}

impl Candidate {
    pub fn new(symbol: impl Into<String>) -> Self {
        Candidate { symbol: symbol.into(), descriptions: Vec::new() }
    }

    pub fn described(mut self, description: impl Into<String>) -> Self {
        self.descriptions.push(description.into());
        self
    }
}

/// One thing a rebuttal asserts: "the microwave is open", "the mug isn't empty", "you are holding
/// the thermos" (subject: the thermos, state: "holding").
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Claim {
    /// The object whose state is asserted; `None` for the robot itself ("your hand is empty")
    /// or when the rebuttal names none ("but it is open!").
    pub subject: Option<ObjectPhrase>,
    /// The state as written, without the negation: "open", "holding", "empty", "in".
    pub state: String,
    /// Whether the person denies the state ("isn't closed", "is not there").
    pub negated: bool,
    /// A second object the state relates the subject to: "the mug is in *the microwave*".
    pub other: Option<ObjectPhrase>,
    /// The claim is about the robot itself: "*your hand* is empty", "*you* are stuck".
    pub robot: bool,
}

/// What an oracle read from a rebuttal.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct RebuttalParts {
    /// The states asserted, in order.
    pub claims: Vec<Claim>,
    /// Every object phrase of the rebuttal ("the greenish cup is right there!").
    pub objects: Vec<ObjectPhrase>,
}

/// The oracle's answer to "which of these does the phrase mean?".
#[derive(Debug, Clone, PartialEq)]
pub enum Choice {
    /// One candidate (its index in the slice offered) fits best, with a confidence in `0..=1`.
    One { index: usize, confidence: f32 },
    /// Several candidates fit equally well; the person must say which is meant.
    Several(Vec<usize>),
    /// None of the candidates is what the phrase means.
    NoMatch,
}

/// Why an oracle could not answer. The pipeline answers from the embedded oracle instead and
/// reports `degraded: true` with this reason.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum OracleError {
    #[error("the language model could not be reached: {0}")]
    Unavailable(String),
    #[error("the language model's answer did not validate: {0}")]
    InvalidAnswer(String),
}

/// A semantic matcher. Implementations may keep state (counters, caches), hence `&mut self`.
pub trait Oracle {
    /// The name reported in the `oracle` field of an explanation: `lexical`, `llm`, ...
    fn name(&self) -> &str;

    /// Reads the action and object phrases from a query.
    fn read_query(&mut self, query: &str) -> Result<QueryParts, OracleError>;

    /// Chooses which candidates `phrase` means. `candidates` is never empty.
    fn choose(&mut self, kind: MatchKind, phrase: &str, candidates: &[Candidate]) -> Result<Choice, OracleError>;

    /// Reads the claims and object phrases of a rebuttal.
    fn read_rebuttal(&mut self, rebuttal: &str) -> Result<RebuttalParts, OracleError>;

    /// Whether the oracle reads a text word by word, as the embedded matcher does. The pipeline
    /// then helps it with what a reader of the whole sentence weighs itself: a lone verb read as
    /// an object phrase, a purpose or a source that is no object acted on, the skills that can
    /// take the object offered first, the instance a second object picks. A language model
    /// (the default) is offered every candidate and left to weigh them.
    fn reads_word_by_word(&self) -> bool {
        false
    }

    /// Whether the oracle can look at a camera image ([`Oracle::locate_in`]). The embedded
    /// matcher reads text only.
    fn sees_images(&self) -> bool {
        false
    }

    /// Where the camera frame shows the object `phrase` means, `Ok(None)` when it is not in it
    /// (or the oracle cannot see images). The answer is only a claim: the caller checks it.
    fn locate_in(&mut self, phrase: &str, frame: &CameraFrame) -> Result<Option<ImageLocation>, OracleError> {
        let _ = (phrase, frame);
        Ok(None)
    }
}

/// A picture the robot's camera took, for the camera question of recovery: the image's bytes,
/// its media type (`image/jpeg`, ...) and, when known, the robot's base pose `[x, y, yaw_degrees]`
/// when it took it. The shell fills it from the robot link's latest frame (or a file).
#[derive(Clone, PartialEq)]
pub struct CameraFrame {
    pub media_type: String,
    pub data: Vec<u8>,
    pub base: Option<[f64; 3]>,
}

impl CameraFrame {
    /// Whether the frame is a JPEG image, the one kind the camera question sends.
    pub fn is_jpeg(&self) -> bool {
        crate::llm::questions::is_jpeg(&self.data)
    }
}

impl std::fmt::Debug for CameraFrame {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CameraFrame")
            .field("media_type", &self.media_type)
            .field("bytes", &self.data.len())
            .field("base", &self.base)
            .finish()
    }
}

/// Asks `oracle` which candidates `phrase` means and checks the answer: the indices chosen,
/// sorted (empty for no match), or `InvalidAnswer` when an index names no candidate offered.
/// Every caller in the core asks through this, so no unchecked answer is ever used.
pub fn choose_checked(
    oracle: &mut dyn Oracle,
    kind: MatchKind,
    phrase: &str,
    candidates: &[Candidate],
) -> Result<Vec<usize>, OracleError> {
    if candidates.is_empty() {
        return Ok(Vec::new());
    }
    checked(oracle.choose(kind, phrase, candidates)?, candidates.len())
}

/// The indices of a choice among `offered` candidates, sorted (empty for no match), or
/// `InvalidAnswer` when an index names no candidate offered: the check of [`choose_checked`], for
/// a caller that looks at the choice itself first (its confidence).
pub fn checked(choice: Choice, offered: usize) -> Result<Vec<usize>, OracleError> {
    let valid = |i: usize| {
        if i < offered {
            Ok(i)
        } else {
            Err(OracleError::InvalidAnswer(format!("{} {i} of {offered}", crate::llm::CHOSE_CANDIDATE)))
        }
    };
    Ok(match choice {
        Choice::One { index, .. } => vec![valid(index)?],
        Choice::Several(indices) => {
            let mut checked = indices.into_iter().map(valid).collect::<Result<Vec<_>, _>>()?;
            checked.sort_unstable();
            checked.dedup();
            checked
        }
        Choice::NoMatch => Vec::new(),
    })
}
