//! Where an object phrase says its thing is: "the glass I left by the kettle" is a glass, placed
//! *by* the kettle; "the book on the armchair" a book *on* the armchair. The pipeline resolves
//! the place with the world model's relations and the twin's positions to pick the instance.

use super::lexicon::{Lexicon, WordClass};
use super::tokens::{Piece, words};

/// An object phrase split at the preposition that places its thing.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place {
    /// The thing, without the relative clause that says who put it there ("glass").
    pub thing: String,
    /// The preposition, words joined by `_` ("by", "next_to", "on").
    pub preposition: String,
    /// The landmark, articles dropped ("kettle").
    pub landmark: String,
    /// Whether the preposition only says where, near or around ("by", "behind"), rather than
    /// what holds the thing ("on", "in", "from").
    pub nearby: bool,
}

/// Splits `text` at its first preposition after a word: `None` when it has none, or nothing on
/// either side.
pub fn place_of(text: &str) -> Option<Place> {
    let lex = Lexicon::embedded();
    let ws: Vec<String> = words(text)
        .into_iter()
        .filter_map(|p| match p {
            Piece::Word(w) => Some(w),
            Piece::Break | Piece::End => None,
        })
        .collect();
    for i in 1..ws.len() {
        for n in [3usize, 2, 1] {
            let Some(parts) = ws.get(i..i + n) else { continue };
            let preposition = parts.join("_");
            // "a cup of tea", "the mug with the handle", "a glass for the juice" say what it
            // is, not where.
            let placing =
                !matches!(preposition.as_str(), "of" | "with" | "without" | "for" | "to" | "towards" | "toward");
            if !placing || !lex.has_class(&preposition, WordClass::Prep) || lex.has_class(&preposition, WordClass::Det)
            {
                continue;
            }
            let thing = thing_words(lex, &ws[..i]);
            let landmark: Vec<&str> =
                ws[i + n..].iter().map(String::as_str).filter(|w| !lex.has_class(w, WordClass::Det)).collect();
            if thing.is_empty() || landmark.is_empty() {
                return None;
            }
            let nearby = lex.has_class(&preposition, WordClass::Locative);
            return Some(Place { thing: thing.join(" "), preposition, landmark: landmark.join(" "), nearby });
        }
    }
    None
}

/// The words of the thing before a relative clause: "glass I left" -> "glass", "mug you put"
/// -> "mug".
fn thing_words<'a>(lex: &Lexicon, ws: &'a [String]) -> Vec<&'a str> {
    let end = ws
        .iter()
        .skip(1)
        .position(|w| matches!(w.as_str(), "i" | "we" | "you" | "u" | "that" | "which" | "she" | "he" | "they"))
        .map_or(ws.len(), |at| at + 1);
    ws[..end].iter().map(String::as_str).filter(|w| !lex.has_class(w, WordClass::Det)).collect()
}
