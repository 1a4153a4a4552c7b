//! Grounding the model's reading in what the person wrote: every phrase an answer says it read
//! (an action, an object, a claimed state) must be in the person's text.
//!
//! The comparison is word by word, in order (a phrase may leave words out: "pick up" for "pick
//! the box up", "green mug" for "the big green mug"), after the normalisation the embedded
//! matcher applies: lower case, the same lemma ("apples" is "apple", "poured" is "pour"), or,
//! where the person's word is no English word the lexicon knows, a typo within the same small
//! edit distance (none up to 3 letters, 1 up to 7, else 2): "purple" for "purpel", but never
//! "pour" for "your" or "oven" for "open". A word
//! that is a robot symbol (`mug_green`, `thermos$3`) matches only itself, so a symbol offered
//! in the prompt cannot pass for the person's words, nor can a word copied from an example.

use crate::lexical::Lexicon;

/// The person's text, as words ready to be compared.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PersonText {
    words: Vec<Word>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
struct Word {
    text: String,
    lemma: String,
    /// An English word the lexicon knows (so not a typo).
    known: bool,
}

/// At most this many words of a text are compared (a query has at most 2,000 characters).
const MAX_WORDS: usize = 512;

impl PersonText {
    pub fn new(text: &str) -> PersonText {
        PersonText { words: words(text).into_iter().take(MAX_WORDS).map(Word::new).collect() }
    }

    /// Whether every word of `phrase` occurs in the text, in the phrase's order. An empty phrase
    /// is not grounded.
    pub fn contains(&self, phrase: &str) -> bool {
        let wanted: Vec<Word> = words(phrase).into_iter().map(Word::new).collect();
        if wanted.is_empty() {
            return false;
        }
        // The earliest match of each word leaves the most room for the rest.
        let mut next = 0;
        for word in &wanted {
            match self.words[next..].iter().position(|w| w.matches(word)) {
                Some(offset) => next += offset + 1,
                None => return false,
            }
        }
        true
    }
}

impl Word {
    fn new(text: String) -> Word {
        let lexicon = Lexicon::embedded();
        let symbol = is_symbol(&text);
        let lemma = if symbol { text.clone() } else { lexicon.lemma(&text) };
        let known = symbol || lexicon.is_known_word(&text);
        Word { text, lemma, known }
    }

    /// Whether `other`, a word of the model's, is this word of the person's.
    fn matches(&self, other: &Word) -> bool {
        if self.text == other.text {
            return true;
        }
        if is_symbol(&self.text) || is_symbol(&other.text) {
            return false;
        }
        if self.lemma == other.lemma {
            return true;
        }
        if self.known {
            return false;
        }
        let shorter = self.text.chars().count().min(other.text.chars().count());
        let max = max_typos(shorter);
        max > 0 && self.text.is_ascii() && other.text.is_ascii() && edit_distance(&self.text, &other.text, max) <= max
    }
}

/// Texts of more words than this get no phrase `enum` (the check of [`PersonText::contains`]
/// still applies): a query has at most 2,000 characters, but a question of a few dozen words is
/// what people say, and the list grows with the words.
const MAX_SPAN_WORDS: usize = 40;
/// The longest run of the person's words a phrase of the `enum` takes.
const MAX_SPAN_LEN: usize = 5;
/// The most words a two-word phrase may leave out between its words ("pick the box up").
const MAX_GAP: usize = 3;

/// The phrases a model may read in `text`, for the schema's `enum` of each phrase field, so that
/// a server that constrains its output by the schema (vLLM, llama-server, Ollama) can only write
/// the person's words: every run of one to five words, and every pair of words with up to three
/// left out between them (a verb and its particle around the object). Each is within
/// `max_chars`. `None` when the text has more than [`MAX_SPAN_WORDS`] words. Every phrase listed
/// is one [`PersonText::contains`] accepts.
pub fn phrase_spans(text: &str, max_chars: usize) -> Option<Vec<String>> {
    let words = words(text);
    if words.is_empty() || words.len() > MAX_SPAN_WORDS {
        return None;
    }
    let mut spans: Vec<String> = Vec::new();
    let mut push = |span: String| {
        if span.chars().count() <= max_chars && !spans.contains(&span) {
            spans.push(span);
        }
    };
    for start in 0..words.len() {
        for end in start + 1..=(start + MAX_SPAN_LEN).min(words.len()) {
            push(words[start..end].join(" "));
        }
        for gap in 1..=MAX_GAP {
            if let Some(last) = words.get(start + gap + 1) {
                push(format!("{} {last}", words[start]));
            }
        }
    }
    Some(spans)
}

/// A robot symbol rather than an English word.
fn is_symbol(word: &str) -> bool {
    word.contains(['_', '$'])
}

/// The words of a text: lower case, split at anything but letters, digits, `_`, `$` and inner
/// apostrophes; a possessive `'s` dropped.
pub fn words(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_alphanumeric() || matches!(c, '_' | '$' | '\'' | '’')))
        .map(|w| w.trim_matches(['\'', '’']).to_lowercase())
        .map(|w| w.strip_suffix("'s").or_else(|| w.strip_suffix("’s")).map(str::to_owned).unwrap_or(w))
        .filter(|w| !w.is_empty())
        .collect()
}

/// The typos allowed in a word of `letters` letters, as the embedded matcher allows them.
fn max_typos(letters: usize) -> usize {
    match letters {
        0..=3 => 0,
        4..=7 => 1,
        _ => 2,
    }
}

/// The optimal-string-alignment distance of two words (insertions, deletions, substitutions and
/// transpositions of neighbours), or `max + 1` when it is above `max`.
fn edit_distance(a: &str, b: &str, max: usize) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    if a.len().abs_diff(b.len()) > max {
        return max + 1;
    }
    let width = b.len() + 1;
    let mut before: Vec<usize> = vec![0; width];
    let mut previous: Vec<usize> = (0..width).collect();
    let mut current = vec![0; width];
    for i in 1..=a.len() {
        current[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut d = (previous[j] + 1).min(current[j - 1] + 1).min(previous[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d = d.min(before[j - 2] + 1);
            }
            current[j] = d;
        }
        std::mem::swap(&mut before, &mut previous);
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()].min(max + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(text: &str, phrase: &str, expected: bool) {
        assert_eq!(PersonText::new(text).contains(phrase), expected, "{phrase:?} in {text:?}");
    }

    #[test]
    fn phrases_must_be_in_the_persons_text() {
        let query = "Why can't you grasp the purple mug?";
        check(query, "grasp", true);
        check(query, "purple mug", true);
        check(query, "Purple Mug", true);
        check(query, "mug", true);
        // Read elsewhere: another verb, a colour from an example, a symbol, a reordering.
        check(query, "pour", false);
        check(query, "lilac mug", false);
        check(query, "mug_lilac", false);
        check(query, "mug purple", false);
        check(query, "", false);
        check("Why can't you pour into the green mug?", "greenish cup", false);
        check("Why can't you pour into the green mug?", "mug_green", false);
        check("Why can't you pour into the green mug?", "green mug", true);
        // Left-out words, inflection and typos, as the embedded matcher reads them.
        check("why won't you pick the box up", "pick up", true);
        check("Why can't you grasp the big, green mug?", "green mug", true);
        check("why not slice the apples", "apple", true);
        check("why can't you slice the apple", "apples", true);
        check("you poured nothing", "pour", true);
        check("why can't you grasp the purpel mug", "purple mug", true);
        check("why can't you grasp the mgu", "mug", false);
        check("the robot's gripper is empty", "robot gripper", true);
        check("grasp thermos$3", "thermos$3", true);
        check("grasp the thermos", "thermos$3", false);
        // A typo is the person's: a word the lexicon knows is never taken for another.
        check("Why can't you grasp your purple mug?", "pour", false);
        check("But the microwave is open!", "oven", false);
        check("But the microwave is opne!", "open", true);
    }

    #[test]
    fn the_phrase_enum_holds_the_persons_words_and_only_them() {
        let text = "Why won't you pick the box up?";
        let spans = phrase_spans(text, 60).unwrap();
        for wanted in ["pick", "pick up", "box", "the box", "pick the box up", "why won't you pick the"] {
            assert!(spans.iter().any(|s| s == wanted), "{wanted:?} in {spans:?}");
        }
        for unwanted in ["pick box up", "up", "box pick", "put", "crate"] {
            assert_eq!(spans.iter().any(|s| s == unwanted), unwanted == "up", "{unwanted:?} in {spans:?}");
        }
        // Every phrase listed passes the grounding check, and none is listed twice.
        let person = PersonText::new(text);
        assert!(spans.iter().all(|s| person.contains(s)));
        let mut sorted = spans.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), spans.len());
        // Bounded: a long text has no enum, a long run is cut by characters.
        assert!(phrase_spans(&"word ".repeat(41), 60).is_none());
        assert!(phrase_spans("", 60).is_none());
        assert!(phrase_spans("extraordinarily incomprehensible", 20).unwrap().iter().all(|s| s.len() <= 20));
        assert_eq!(phrase_spans("the robot's gripper", 60).unwrap()[..3], ["the", "the robot", "the robot gripper"]);
    }

    #[test]
    fn edit_distance_counts_transpositions_once() {
        assert_eq!(edit_distance("purple", "purpel", 2), 1);
        assert_eq!(edit_distance("green", "greenish", 2), 3);
        assert_eq!(edit_distance("mug", "mug", 0), 0);
        assert_eq!(edit_distance("kitten", "sitting", 5), 3);
    }
}
