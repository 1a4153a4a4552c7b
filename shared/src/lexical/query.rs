//! Reading a query: the action phrase after the query frame, and the object phrases with the
//! prepositions that introduce them.

use super::lexicon::{Lexicon, Pos, WordClass};
use super::tokens::{Piece, words};
use crate::oracle::{ObjectPhrase, QueryParts};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Cls {
    Break,
    Frame,
    Det,
    Conj,
    Prep,
    Particle,
    Content,
}

#[derive(Debug)]
struct Tok {
    text: String,
    cls: Cls,
    /// A preposition that is also a verb particle (`on` in "turn on").
    particle: bool,
}

fn classify(lex: &Lexicon, pieces: &[Piece]) -> Vec<Tok> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < pieces.len() {
        let Piece::Word(w) = &pieces[i] else {
            out.push(Tok { text: String::new(), cls: Cls::Break, particle: false });
            i += 1;
            continue;
        };
        // Multiword prepositions: "out of", "on top of", "next to".
        let mut matched = false;
        for n in [3usize, 2] {
            if i + n > pieces.len() {
                continue;
            }
            let parts: Option<Vec<&str>> = pieces[i..i + n]
                .iter()
                .map(|p| match p {
                    Piece::Word(w) => Some(w.as_str()),
                    Piece::Break => None,
                })
                .collect();
            if let Some(parts) = parts
                && lex.has_class(&parts.join("_"), WordClass::Prep)
            {
                out.push(Tok { text: parts.join(" "), cls: Cls::Prep, particle: false });
                i += n;
                matched = true;
                break;
            }
        }
        if matched {
            continue;
        }
        let has = |c| lex.has_class(w, c);
        let particle = has(WordClass::Particle);
        let cls = if has(WordClass::Det) {
            Cls::Det
        } else if has(WordClass::Conj) {
            Cls::Conj
        } else if has(WordClass::Prep) {
            Cls::Prep
        } else if particle {
            Cls::Particle
        } else if has(WordClass::Frame) {
            Cls::Frame
        } else {
            Cls::Content
        };
        out.push(Tok { text: w.clone(), cls, particle });
        i += 1;
    }
    out
}

/// The verb lemma of a word, or the word.
fn verb_lemma(lex: &Lexicon, w: &str) -> String {
    lex.base_form(w, Pos::Verb).unwrap_or_else(|| w.to_string())
}

/// Whether `verb particle` is a known phrasal verb (`pick up`, `turn on`); `action_only` asks for
/// a member of an action concept (so that "put on the table" keeps its preposition).
fn phrasal(lex: &Lexicon, verb: &str, particle: &str, action_only: bool) -> bool {
    let compound = format!("{}_{particle}", verb_lemma(lex, verb));
    if action_only { lex.is_action_word(&compound) } else { lex.is_verb(&compound) }
}

#[derive(Debug, Default)]
struct Reader {
    action: Option<String>,
    action_verb: String,
    action_at: Option<usize>,
    objects: Vec<ObjectPhrase>,
    np: Vec<String>,
    np_has_noun: bool,
    in_np: bool,
    role: Option<String>,
}

impl Reader {
    fn flush(&mut self, lex: &Lexicon) {
        if !self.np.is_empty() {
            let positional =
                self.np.iter().all(|w| lex.has_class(w, WordClass::Position) || lex.has_class(w, WordClass::Generic));
            let text = self.np.join(" ");
            match (positional, self.objects.last_mut(), &self.role) {
                // "the mug on the left": the position belongs to the mug.
                (true, Some(prev), Some(role)) => {
                    prev.text = format!("{} {role} the {text}", prev.text);
                }
                _ => self.objects.push(ObjectPhrase { text, role: self.role.take() }),
            }
            self.role = None;
        }
        self.np.clear();
        self.np_has_noun = false;
        self.in_np = false;
    }
}

/// Reads the action and object phrases of `query`.
pub(crate) fn read(lex: &Lexicon, query: &str) -> QueryParts {
    let toks = classify(lex, &words(query));
    let mut r = Reader::default();
    // What came before: Break/Frame/Conj mean a verb may follow.
    let mut prev = Cls::Break;
    for (idx, t) in toks.iter().enumerate() {
        let next = toks.get(idx + 1);
        let just_after_action = r.action_at.is_some_and(|a| a + 1 == idx);
        match t.cls {
            Cls::Break => {
                r.flush(lex);
                r.role = None;
            }
            Cls::Conj => {
                r.flush(lex);
                r.role = None;
            }
            Cls::Det => {
                r.flush(lex);
                r.in_np = true;
            }
            Cls::Particle | Cls::Prep => {
                if just_after_action && (t.cls == Cls::Particle || t.particle) {
                    let action_only = t.cls == Cls::Prep;
                    if phrasal(lex, &r.action_verb, &t.text, action_only) {
                        if let Some(a) = &mut r.action {
                            a.push(' ');
                            a.push_str(&t.text);
                        }
                        r.action_at = Some(idx);
                        continue;
                    }
                }
                if t.cls == Cls::Particle {
                    // "pick the cup up"
                    if r.action.is_some()
                        && r.in_np
                        && phrasal(lex, &r.action_verb, &t.text, false)
                        && let Some(a) = &mut r.action
                        && !a.contains(' ')
                    {
                        a.push(' ');
                        a.push_str(&t.text);
                    }
                    r.flush(lex);
                    continue;
                }
                // "unable to grasp": the infinitive marker.
                if t.text == "to" && r.action.is_none() && !r.in_np && next.is_some_and(|n| n.cls == Cls::Content) {
                    prev = Cls::Frame;
                    continue;
                }
                r.flush(lex);
                // "what's wrong with the apple": a preposition of the frame is no role.
                r.role = if prev == Cls::Frame && r.action.is_none() { None } else { Some(t.text.clone()) };
            }
            Cls::Frame => {
                if r.in_np && lex.is_noun(&lex.lemma(&t.text)) {
                    r.np.push(t.text.clone());
                    r.np_has_noun = true;
                    prev = Cls::Content;
                    continue;
                }
                r.flush(lex);
            }
            Cls::Content => {
                let verb_pos = !r.in_np && matches!(prev, Cls::Break | Cls::Frame | Cls::Conj);
                let noun = lex.base_form(&t.text, Pos::Noun).is_some();
                let verb = lex.base_form(&t.text, Pos::Verb).is_some();
                let next_starts_np = next.is_some_and(|n| matches!(n.cls, Cls::Det | Cls::Content));
                let next_particle = next.is_some_and(|n| n.cls == Cls::Particle);
                let take_verb = r.action.is_none()
                    && verb_pos
                    && (if noun {
                        verb && (prev != Cls::Break || next_starts_np || next_particle)
                    } else {
                        // A verb, or a word the lexicon does not know, in verb position.
                        verb || !lex.is_modifier(&t.text) || next_starts_np || next_particle
                    });
                if take_verb {
                    r.flush(lex);
                    r.action = Some(t.text.clone());
                    r.action_verb = t.text.clone();
                    r.action_at = Some(idx);
                } else {
                    let modifier_only = lex.is_modifier(&t.text) && !noun;
                    if r.np_has_noun && modifier_only {
                        // "why is the drawer open": a predicate adjective ends the phrase.
                        r.flush(lex);
                        prev = Cls::Frame;
                        continue;
                    }
                    r.np.push(t.text.clone());
                    r.in_np = true;
                    r.np_has_noun |= !modifier_only;
                }
            }
        }
        prev = t.cls;
    }
    r.flush(lex);
    let mut objects = r.objects;
    // "pour some coffee into my cup": a drink or a liquid is what the action moves, not an object
    // the robot must know, when another object is named.
    if objects.len() > 1 {
        let is_stuff = |p: &ObjectPhrase| {
            p.text.split_whitespace().last().is_some_and(|head| {
                let head = lex.lemma(head);
                STUFF.iter().any(|kind| head != *kind && lex.noun_similarity(&head, kind) >= STUFF_SIMILARITY)
                    || STUFF.contains(&head.as_str())
            })
        };
        if objects.iter().any(|p| !is_stuff(p)) {
            objects.retain(|p| !is_stuff(p));
        }
    }
    QueryParts { action: r.action, objects }
}

/// Kinds of stuff (mass nouns) that a query may name as the contents of an action.
const STUFF: &[&str] = &["beverage", "liquid", "fluid"];
/// How close a head noun must be to a kind of stuff: a hyponym a few levels down.
const STUFF_SIMILARITY: f32 = 0.7;
