//! Deterministic narrowing for the `fused` strategy: a long candidate list is cut to a short
//! list before the one question is asked, ranked by the embedded lexical matcher.
//!
//! The ranking puts first what the embedded oracle itself chooses for the query's phrases, then
//! every candidate by the best lexical similarity of one of its words to one of the query's. It
//! is a recall filter, not a decision: the model still decides among what is shown.

use crate::lexical::{LexicalOracle, Lexicon, tokens};
use crate::oracle::{Candidate, Choice, MatchKind, Oracle};

/// Lists up to this long are shown whole.
pub const SHOW_ALL_UP_TO: usize = 24;
/// Longer lists are cut to this many.
pub const SHORTLIST: usize = 16;
/// The schema accepts every symbol of a list up to this long, shown or not; longer lists only
/// the shortlist.
pub const ENUM_ALL_UP_TO: usize = 64;

/// Words of a query that say nothing about objects or actions.
const FILLER: &[&str] = &[
    "why", "can", "cannot", "can't", "cant", "not", "you", "the", "a", "an", "i", "me", "my", "your", "what", "is",
    "it", "do", "does", "don't", "won't", "will", "would", "could", "please", "hey", "robot", "issue", "problem",
];

/// The indices of the candidates to show for `query`, in their original order.
pub fn shortlist(query: &str, kind: MatchKind, candidates: &[Candidate], lexical: &mut LexicalOracle) -> Vec<usize> {
    if candidates.len() <= SHOW_ALL_UP_TO {
        return (0..candidates.len()).collect();
    }
    let lexicon = Lexicon::embedded();
    let words: Vec<String> = tokens(query).into_iter().filter(|w| !FILLER.contains(&w.as_str())).take(24).collect();
    let mut score = vec![0.0f32; candidates.len()];
    // What the embedded matcher itself would choose for the query's phrases comes first.
    if let Ok(parts) = lexical.read_query(query) {
        let phrases: Vec<String> = match kind {
            MatchKind::Action => parts.action.into_iter().collect(),
            _ => parts.objects.into_iter().map(|p| p.text).collect(),
        };
        for phrase in phrases {
            let chosen = match lexical.choose(kind, &phrase, candidates) {
                Ok(Choice::One { index, .. }) => vec![index],
                Ok(Choice::Several(indices)) => indices,
                _ => Vec::new(),
            };
            for i in chosen.into_iter().filter(|&i| i < candidates.len()) {
                score[i] = 2.0;
            }
        }
    }
    for (i, candidate) in candidates.iter().enumerate() {
        let mut own: Vec<String> = tokens(&candidate.symbol);
        for d in &candidate.descriptions {
            own.extend(tokens(d));
        }
        let best = words
            .iter()
            .flat_map(|w| own.iter().map(move |o| (w, o)))
            .map(|(w, o)| lexicon.similarity(w, o))
            .fold(0.0f32, f32::max);
        score[i] = score[i].max(best);
    }
    let mut order: Vec<usize> = (0..candidates.len()).collect();
    // Stable: equal scores keep the list's order.
    order.sort_by(|&a, &b| score[b].total_cmp(&score[a]));
    order.truncate(SHORTLIST);
    order.sort_unstable();
    order
}

/// The symbols the schema accepts: all of them for a list up to [`ENUM_ALL_UP_TO`], else the
/// shown ones.
pub fn accepted<'a>(candidates: &'a [Candidate], shown: &[usize]) -> Vec<&'a str> {
    if candidates.len() <= ENUM_ALL_UP_TO {
        candidates.iter().map(|c| c.symbol.as_str()).collect()
    } else {
        shown.iter().map(|&i| candidates[i].symbol.as_str()).collect()
    }
}
