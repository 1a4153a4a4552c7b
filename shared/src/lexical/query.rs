//! Reading a query: the action phrase after the query frame, and the object phrases with the
//! prepositions that introduce them. The sentence that names the action is read: question frames
//! ("what keeps you from ...-ing"), particles wherever they stand ("turn the radio down"), a
//! verb's result ("prop it open"), light verbs ("give it a wipe"), and amounts, times and
//! partitives that are no objects ("a bit", "for seven", "a pair of").

use super::lexicon::{Lexicon, Pos, WordClass};
use super::tokens::{CLITIC_S, Piece, edit_distance, words_joining, words_keeping_clitic};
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

/// A noun's `'s` read as "is" or "has" ("the shredder's jammed full", "the key's been in it", "the
/// power's back on", "the battery's flat") or dropped as a possessive ("the dehumidifier's bucket",
/// "grandad's old fiddle"): it is a verb when the word after it is a participle, a particle or
/// preposition, "been", "not", or a word of a state that no noun follows.
pub(crate) fn resolve_clitics(lex: &Lexicon, pieces: Vec<Piece>) -> Vec<Piece> {
    let word = |i: usize| match pieces.get(i) {
        Some(Piece::Word(w)) => Some(w.as_str()),
        _ => None,
    };
    // A word that can only name a thing ("bucket", "glasses"), so a phrase goes on through it.
    let noun_only = |w: &str| {
        (lex.is_noun(&lex.lemma(w)) || lex.is_any_noun(&lex.lemma(w)))
            && !lex.is_adjective(w)
            && !lex.is_modifier(w)
            && ![
                WordClass::Prep,
                WordClass::Particle,
                WordClass::Filler,
                WordClass::Frame,
                WordClass::Conj,
                WordClass::Det,
            ]
            .into_iter()
            .any(|c| lex.has_class(w, c))
    };
    let mut out = Vec::with_capacity(pieces.len());
    for (i, piece) in pieces.iter().enumerate() {
        if !matches!(piece, Piece::Word(w) if w == CLITIC_S) {
            out.push(piece.clone());
            continue;
        }
        let Some(next) = word(i + 1) else {
            // "... the kettle's." is a possessive with nothing after it; nothing to read.
            continue;
        };
        let after_noun = word(i + 2).is_some_and(noun_only);
        let verb = if matches!(next, "been" | "got" | "gone") {
            Some("has")
        } else if matches!(next, "not" | "never" | "no")
            || lex.has_class(next, WordClass::Particle)
            || lex.has_class(next, WordClass::Prep)
            || lex.has_class(next, WordClass::Filler)
        {
            Some("is")
        } else if !after_noun && lex.base_form(next, Pos::Verb).is_some_and(|b| b != next) && !next.ends_with('s') {
            // "Dave's hooked the keg up": a participle with an object of its own is a perfect.
            let object = word(i + 2).is_some_and(|w| lex.has_class(w, WordClass::Det));
            Some(if object { "has" } else { "is" })
        } else if !after_noun && (lex.is_adjective(next) || lex.is_modifier(next)) {
            Some("is")
        } else {
            None
        };
        if let Some(verb) = verb {
            out.push(Piece::Word(verb.to_string()));
        } else if (lex.is_adjective(next) || lex.is_modifier(next))
            && word(i + 2).is_some_and(|w| noun_only(w) && !lex.has_class(w, WordClass::Part))
            && matches!(out.last(), Some(Piece::Word(w)) if !lex.has_class(w, WordClass::Det))
        {
            // "grandad's old fiddle": the owner before a described thing is not the thing, nor
            // a subject the description is said of.
            out.pop();
        }
    }
    out
}

/// The query's words in sentences (split at `. ? !`), each word classified.
fn classify(lex: &Lexicon, pieces: &[Piece]) -> Vec<Vec<Tok>> {
    let mut sentences: Vec<Vec<Tok>> = vec![Vec::new()];
    let mut i = 0;
    while i < pieces.len() {
        let w = match &pieces[i] {
            Piece::Word(w) => w,
            Piece::End => {
                sentences.push(Vec::new());
                i += 1;
                continue;
            }
            Piece::Break => {
                if let Some(s) = sentences.last_mut() {
                    s.push(Tok { text: String::new(), cls: Cls::Break, particle: false });
                }
                i += 1;
                continue;
            }
        };
        let Some(out) = sentences.last_mut() else { break };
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
                    _ => None,
                })
                .collect();
            if let Some(parts) = &parts
                && lex.has_class(&parts.join("_"), WordClass::Prep)
            {
                out.push(Tok { text: parts.join(" "), cls: Cls::Prep, particle: false });
                i += n;
                matched = true;
                break;
            }
            // "is the kit *on board*", "*of course*": an adverb of several words says where or
            // how, and names no thing.
            if let Some(parts) = parts
                && lex.has_class(&parts.join("_"), WordClass::Filler)
            {
                out.push(Tok { text: parts.join(" "), cls: Cls::Frame, particle: false });
                i += n;
                matched = true;
                break;
            }
        }
        if matched {
            continue;
        }
        let w = frame_typo(lex, w, out.last().map(|t| t.cls)).unwrap_or_else(|| w.clone());
        let has = |c| lex.has_class(&w, c);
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
        } else if has(WordClass::Filler) && !has(WordClass::Position) && !lex.is_noun(&lex.lemma(&w)) {
            // "the secateurs *yet*", "*just* pass me the trowel": an adverb of time or stance says
            // nothing of the thing or the action, and ends a phrase like a frame word.
            Cls::Frame
        } else {
            Cls::Content
        };
        out.push(Tok { text: w, cls, particle });
        i += 1;
    }
    sentences.retain(|s| !s.is_empty());
    sentences
}

/// A misspelt frame word ("wy", "yuo", "cna") at the start of a sentence or after another frame
/// word: a word the lexicon does not know, one edit from a frame word of three letters or more.
fn frame_typo(lex: &Lexicon, w: &str, prev: Option<Cls>) -> Option<String> {
    if !matches!(prev, None | Some(Cls::Frame) | Some(Cls::Break)) || w.len() < 2 || lex.is_known_word(w) {
        return None;
    }
    let mut found = lex.frame_words().filter(|f| f.len() >= 3 && edit_distance(w, f, 1) <= 1);
    match (found.next(), found.next()) {
        (Some(f), None) => Some(f.to_string()),
        _ => None,
    }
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

/// What one sentence says.
#[derive(Debug, Default)]
struct Reader {
    action: Option<String>,
    action_verb: String,
    action_at: Option<usize>,
    objects: Vec<ObjectPhrase>,
    /// Whether each object phrase began with `a`/`an` ("give the table *a wipe*").
    indefinite: Vec<bool>,
    /// Particles and results read after the verb ("turn the radio *down*", "prop it *open*").
    after: Vec<String>,
    np: Vec<String>,
    np_has_noun: bool,
    np_indefinite: bool,
    /// The phrase began with an article or another determiner.
    np_determined: bool,
    in_np: bool,
    role: Option<String>,
    /// In a part that names the thing again by a word of no kind ("..., *the one* with the bank
    /// stuff in"): its phrases describe the thing before.
    apposition: bool,
}

impl Reader {
    /// `verb`, at token `at`, is the request's action: the phrase read so far is closed first.
    fn take_action(&mut self, lex: &Lexicon, verb: &str, at: usize) {
        self.flush(lex);
        self.action = Some(verb.to_owned());
        self.action_verb = verb.to_owned();
        self.action_at = Some(at);
    }

    fn flush(&mut self, lex: &Lexicon) {
        let all = |class| self.np.iter().all(|w| lex.has_class(w, class));
        // "a bit", "for seven": an amount or a time, not an object.
        let number = |w: &String| lex.has_class(w, WordClass::Number) || w.chars().all(|c| c.is_ascii_digit());
        // "ten minutes ago", "last week", "two hours": a count or an order before a time.
        let time = self.np.last().is_some_and(|w| lex.has_class(w, WordClass::Degree))
            && self
                .np
                .iter()
                .all(|w| lex.has_class(w, WordClass::Degree) || number(w) || lex.has_class(w, WordClass::Position));
        let amount = all(WordClass::Degree) || self.np.iter().all(number) || time;
        // "put the drill on charge": a bare verb after a preposition, no thing of its own, goes
        // with the action.
        // "hang it out *to air*" is a purpose, not the action's word.
        if let ([word], Some(role), false, Some(_)) = (self.np.as_slice(), &self.role, self.np_determined, &self.action)
            && role != "to"
            && lex.base_form(word, Pos::Verb).is_some()
            && !lex.is_noun(&lex.lemma(word))
        {
            let word = word.clone();
            self.add_to_action(&word);
            self.np.clear();
            self.role = None;
        }
        if !self.np.is_empty() && !amount {
            let positional =
                self.np.iter().all(|w| lex.has_class(w, WordClass::Position) || lex.has_class(w, WordClass::Generic));
            let text = self.np.join(" ");
            let locative =
                self.role.as_deref().is_some_and(|r| lex.has_class(&r.replace(' ', "_"), WordClass::Locative));
            let generic = self.np.iter().all(|w| lex.has_class(w, WordClass::Generic));
            if generic && self.role.is_none() && self.np_determined && !self.objects.is_empty() {
                // "the envelope, *the one* with the bank stuff in": the same thing again.
                self.apposition = true;
                self.np.clear();
            }
            let describing = self.apposition && self.role.is_some();
            // The thing named again is the one the action takes, not a place of it.
            let described = self.objects.iter().rposition(|o| o.role.is_none()).filter(|_| describing);
            let target = match described {
                Some(i) => self.objects.get_mut(i),
                None => self.objects.last_mut(),
            };
            match (positional || locative || described.is_some(), target, &self.role) {
                _ if self.np.is_empty() => {}
                // "the mug on the left", "the drawers under the sink": where it is belongs to
                // the thing.
                (true, Some(prev), Some(role)) => {
                    prev.text = format!("{} {role} the {text}", prev.text);
                }
                _ => {
                    self.objects.push(ObjectPhrase { text, role: self.role.take() });
                    self.indefinite.push(self.np_indefinite);
                }
            }
            self.role = None;
        }
        self.np.clear();
        self.np_has_noun = false;
        self.np_indefinite = false;
        self.np_determined = false;
        self.in_np = false;
    }

    fn add_to_action(&mut self, word: &str) {
        if !self.after.iter().any(|w| w == word) {
            self.after.push(word.to_string());
        }
    }

    /// The action phrase: the verb, its particles and its result, in order.
    fn action_phrase(&self) -> Option<String> {
        let mut a = self.action.clone()?;
        for w in &self.after {
            if !a.split_whitespace().any(|x| x == w) {
                a.push(' ');
                a.push_str(w);
            }
        }
        Some(a)
    }
}

/// Whether the words from `idx` start an object phrase (and not only "a bit").
fn starts_np(lex: &Lexicon, toks: &[Tok], idx: usize) -> bool {
    let mut i = idx;
    while let Some(t) = toks.get(i) {
        match t.cls {
            Cls::Det => i += 1,
            Cls::Content | Cls::Frame if lex.has_class(&t.text, WordClass::Degree) => {
                // "a bit of the book" is a phrase; "a bit" alone is not.
                return toks.get(i + 1).is_some_and(|n| n.text == "of");
            }
            Cls::Content => return true,
            Cls::Frame => return i > idx && lex.is_noun(&lex.lemma(&t.text)),
            _ => return false,
        }
    }
    false
}

/// Whether the tokens between the action and `to` are all frame words naming a person ("what
/// is stopping *you* from").
fn person_between(lex: &Lexicon, toks: &[Tok], from: usize, to: usize) -> bool {
    let between = toks.get(from..to).unwrap_or(&[]);
    !between.is_empty()
        && between.iter().all(|t| t.cls == Cls::Frame)
        && between.iter().any(|t| lex.has_class(&t.text, WordClass::SelfRef) || t.text == "me" || t.text == "us")
}

/// A noun of the measure a container holds ("capful", "spoonfuls", "bucketful"): English makes
/// them with "-ful", and their phrase names the stuff after "of", like a partitive.
fn measure_noun(w: &str) -> bool {
    let stem = w.strip_suffix("fuls").or_else(|| w.strip_suffix("ful"));
    stem.is_some_and(|s| s.len() >= 3)
}

/// Object pronouns, which follow a verb.
const OBJECT_PRONOUNS: &[&str] = &["it", "them", "him", "her", "me", "us"];

/// The words of `text` as the sentence reader sees them, without those of a clause opened by a
/// subordinating word and a subject after other words of its sentence ("wash the lining *before I
/// cut it*"): what the person asks is in the main clause.
pub(crate) fn main_clause_words(lex: &Lexicon, text: &str) -> Vec<String> {
    let pieces = words_joining(text, &|w| lex.hyphen_compound(w));
    let mut out = Vec::new();
    let (mut in_sentence, mut skipping) = (false, false);
    for (i, piece) in pieces.iter().enumerate() {
        let Piece::Word(w) = piece else {
            if *piece == Piece::End {
                (in_sentence, skipping) = (false, false);
            }
            continue;
        };
        let subject_next = matches!(pieces.get(i + 1), Some(Piece::Word(n)) if CLAUSE_SUBJECTS.contains(&n.as_str()));
        if in_sentence && subject_next && lex.has_class(w, WordClass::Subordinate) {
            skipping = true;
        }
        in_sentence = true;
        if !skipping {
            out.push(w.clone());
        }
    }
    out
}

/// Subjects that open a subordinate clause ("when *I* ask", "before *it* gets dark").
const CLAUSE_SUBJECTS: &[&str] = &["i", "we", "you", "u", "he", "she", "they", "it"];

/// Verbs of a thing's wanting a gerund ("the shirt wants ironing").
const WANTING: &[&str] = &["want", "wants", "wanted", "need", "needs", "needed"];

/// Subject pronouns that open a relative clause after a noun.
const RELATIVE_SUBJECTS: &[&str] = &["i", "we", "you", "u", "he", "she", "they"];

/// The end of a relative clause at `idx` ("I left", "you put down"): a subject pronoun and a
/// verb, with its particles, followed by a place or nothing.
fn relative_clause(lex: &Lexicon, toks: &[Tok], idx: usize) -> Option<usize> {
    if !RELATIVE_SUBJECTS.contains(&toks.get(idx)?.text.as_str()) {
        return None;
    }
    let verb = toks.get(idx + 1)?;
    if verb.cls != Cls::Content || lex.base_form(&verb.text, Pos::Verb).is_none() {
        return None;
    }
    let mut end = idx + 2;
    while toks.get(end).is_some_and(|t| t.cls == Cls::Particle) {
        end += 1;
    }
    match toks.get(end) {
        None => Some(end),
        Some(t) if t.cls == Cls::Break || (t.cls == Cls::Prep || t.particle) => Some(end),
        _ => None,
    }
}

/// Reads one sentence.
fn read_sentence(lex: &Lexicon, toks: &[Tok]) -> Reader {
    let mut r = Reader::default();
    // What came before: Break/Frame/Conj mean a verb may follow.
    let mut prev = Cls::Break;
    // Words of a relative clause that are skipped ("the glass *I left* by the kettle").
    let mut skip_to = 0;
    for (idx, t) in toks.iter().enumerate() {
        if idx < skip_to {
            continue;
        }
        let next = toks.get(idx + 1);
        let just_after_action = r.action_at.is_some_and(|a| a + 1 == idx);
        // "switch the urn off *before it boils*": a subordinating word and a subject open a
        // clause of their own.
        let subordinate_next = next.is_some_and(|n| lex.has_class(&n.text, WordClass::Subordinate))
            && toks.get(idx + 2).is_some_and(|n| CLAUSE_SUBJECTS.contains(&n.text.as_str()) || n.cls == Cls::Det);
        let clause_ends = next.is_none_or(|n| matches!(n.cls, Cls::Break | Cls::Conj))
            || !starts_np(lex, toks, idx + 1)
            || subordinate_next;
        // "wash the lining *before I cut it*", "it won't come on *when I ask*": a clause opened by
        // a subordinating word and a subject says when or why, not what is asked; it gives
        // neither the action nor the object, unless the main clause has no action.
        // "hand us the fixative *before this charcoal smudges*": so does one whose subject is a
        // phrase, when the word is no preposition.
        if r.action.is_some()
            && lex.has_class(&t.text, WordClass::Subordinate)
            && next.is_some_and(|n| {
                CLAUSE_SUBJECTS.contains(&n.text.as_str()) || (t.cls == Cls::Content && n.cls == Cls::Det)
            })
        {
            break;
        }
        // "why won't the projector *come on*": a frame word that is a verb ("how come") with a
        // particle it makes a phrasal verb with, after another frame word, is the action.
        if t.cls == Cls::Frame
            && r.action.is_none()
            && (if r.in_np { r.np_has_noun } else { prev == Cls::Frame })
            && idx > 0
            && toks[idx - 1].text != "how"
            && next.is_some_and(|n| (n.cls == Cls::Particle || n.particle) && phrasal(lex, &t.text, &n.text, false))
        {
            r.take_action(lex, &t.text, idx);
            prev = Cls::Content;
            continue;
        }
        // "the ice pack wants wrapping", "these plants need watering": a thing that wants or
        // needs a gerund asks for the gerund's action on it.
        if r.action.is_none()
            && r.np_has_noun
            && WANTING.contains(&t.text.as_str())
            && let Some(n) = next
            && n.text.ends_with("ing")
            && lex.base_form(&n.text, Pos::Verb).is_some_and(|b| b != n.text)
        {
            r.flush(lex);
            r.take_action(lex, &n.text, idx + 1);
            skip_to = idx + 2;
            prev = Cls::Content;
            continue;
        }
        if not_working(lex, &r, toks, idx) {
            // "why isn't the pump running", "the tap's not working", "why's the heater not on":
            // to say a thing is not in its working state is to ask for what brings it about.
            r.take_action(lex, TURN_ON, idx);
            prev = Cls::Particle;
            continue;
        }
        if let Some(verb) = negated_verb(lex, &r, toks, idx) {
            // "why won't the printer print", "why isn't the kettle boiling", "why isn't the tray
            // warming up": the verb that the thing is said not to do is the action.
            r.take_action(lex, &verb, idx);
            prev = Cls::Content;
            continue;
        }
        match t.cls {
            Cls::Break | Cls::Conj => {
                r.flush(lex);
                r.role = None;
                r.apposition = false;
                // "you never hand me the laptop when I ask": the rest is the circumstances.
                if r.action.is_some() && lex.has_class(&t.text, WordClass::Subordinate) {
                    break;
                }
            }
            Cls::Det => {
                r.flush(lex);
                r.in_np = true;
                r.np_indefinite = matches!(t.text.as_str(), "a" | "an");
                r.np_determined = true;
            }
            // "the *back* door", "the *down* pipe": a particle right after a determiner, before
            // a noun, is a word of the phrase.
            // "for my *back*": so is one with nothing after it (no verb takes a particle after an
            // article or a possessive).
            Cls::Particle
                if r.in_np
                    && r.np_determined
                    && r.np.is_empty()
                    && next.is_none_or(|n| matches!(n.cls, Cls::Content | Cls::Break | Cls::Conj)) =>
            {
                r.np.push(t.text.clone());
            }
            Cls::Particle | Cls::Prep => {
                // "what is stopping you from grabbing it": the verb before "you from" is the
                // frame's, and the gerund after it is the action.
                if t.text == "from"
                    && r.np.is_empty()
                    && r.objects.is_empty()
                    && let Some(at) = r.action_at
                    && person_between(lex, toks, at + 1, idx)
                {
                    r = Reader::default();
                    prev = Cls::Frame;
                    continue;
                }
                // "I told you to bring it", "I've asked you to fetch it": the verb after
                // "you to" is the action asked for; what came before frames it. So is the verb
                // after "to" when what was read as the action is no verb ("why is it so *hard*
                // to lift the crate").
                if t.text == "to"
                    && r.action.is_some()
                    && idx > 0
                    && (matches!(toks[idx - 1].text.as_str(), "you" | "u")
                        || (r.objects.is_empty() && !is_verb_word(lex, &r.action_verb)))
                    && next.is_some_and(|n| n.cls == Cls::Content && lex.base_form(&n.text, Pos::Verb).is_some())
                {
                    r = Reader::default();
                    prev = Cls::Frame;
                    continue;
                }
                // "a couple of cups": the phrase goes on after "of".
                // "the door of the cabinet": a part of a thing stands for the thing.
                let part = r.np.last().is_some_and(|w| lex.has_class(w, WordClass::Part));
                if t.text == "of"
                    && !r.np.is_empty()
                    && (part
                        || r.np.iter().all(|w| lex.has_class(w, WordClass::Partitive) || measure_noun(w))
                        // "a shorter bit of the tape", "a big piece of cake".
                        || (r.np.last().is_some_and(|w| lex.has_class(w, WordClass::Partitive))
                            && r.np[..r.np.len() - 1].iter().all(|w| lex.is_modifier(w))))
                {
                    r.np.clear();
                    r.np_indefinite = false;
                    continue;
                }
                if just_after_action && (t.cls == Cls::Particle || t.particle) {
                    let action_only = t.cls == Cls::Prep;
                    if phrasal(lex, &r.action_verb, &t.text, action_only) || (t.cls == Cls::Particle && clause_ends) {
                        r.add_to_action(&t.text);
                        r.action_at = Some(idx);
                        continue;
                    }
                }
                // "pick the cup up", "turn the radio down a bit", "switch the lamp on": a
                // particle after the object, with no object of its own, is the verb's.
                // "get the envelope out, the one with the bank stuff *in*": a preposition left at
                // the end of a later part, after a phrase of its own, is that phrase's.
                let stranded = r.action_at.is_some_and(|a| toks[a..idx].iter().any(|w| w.cls == Cls::Break))
                    && r.in_np
                    && r.role.is_some();
                if r.action.is_some() && (t.cls == Cls::Particle || t.particle) && clause_ends && !stranded {
                    r.flush(lex);
                    r.add_to_action(&t.text);
                    r.role = None;
                    prev = Cls::Particle;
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
            Cls::Frame if participle_complement(lex, &mut r, toks, idx) => {}
            Cls::Frame => {
                // "let the ladder down", "let the dog out": "let" before a thing (not "let me",
                // "let us") is the verb of the request.
                if LET_VERBS.contains(&t.text.as_str())
                    && r.action.is_none()
                    && !r.in_np
                    && matches!(prev, Cls::Break | Cls::Frame | Cls::Conj)
                    && next.is_some_and(|n| n.cls == Cls::Det)
                {
                    r.take_action(lex, &t.text, idx);
                    prev = Cls::Content;
                    continue;
                }
                // "the glass I left by the kettle", "the mug you put behind the bread bin": a
                // relative clause of a pronoun and a verb says who put the thing where; the
                // place after it is the thing's.
                // "where's the roll of film *I left out*": also in a question with no verb of its
                // own, right after the thing's name.
                if let Some(end) = relative_clause(lex, toks, idx)
                    && (r.action.is_some() || r.in_np)
                    && r.np_has_noun
                {
                    r.flush(lex);
                    skip_to = end;
                    prev = Cls::Content;
                    continue;
                }
                if r.in_np && lex.is_noun(&lex.lemma(&t.text)) {
                    r.np.push(t.text.clone());
                    r.np_has_noun = true;
                    prev = Cls::Content;
                    continue;
                }
                r.flush(lex);
            }
            Cls::Content => {
                // "take hold of the shaker", "get hold of it": a verb, a noun and a preposition
                // that make one verb of the lexicon are the action.
                if just_after_action
                    && let Some(n) = next
                    && n.cls == Cls::Prep
                    && lex.is_any_verb(&format!(
                        "{}_{}_{}",
                        verb_lemma(lex, &r.action_verb),
                        t.text,
                        n.text.replace(' ', "_")
                    ))
                {
                    r.add_to_action(&t.text);
                    r.add_to_action(&n.text);
                    r.action_at = Some(idx + 1);
                    skip_to = idx + 2;
                    prev = Cls::Content;
                    continue;
                }
                if participle_complement(lex, &mut r, toks, idx) {
                    prev = Cls::Frame;
                    continue;
                }
                let verb_pos = !r.in_np && matches!(prev, Cls::Break | Cls::Frame | Cls::Conj);
                let noun = lex.base_form(&t.text, Pos::Noun).is_some();
                let verb = lex.base_form(&t.text, Pos::Verb).is_some();
                let next_starts_np = next.is_some_and(|n| matches!(n.cls, Cls::Det | Cls::Content));
                // "switch it off": an object pronoun after a word that may be a noun or a verb
                // makes it the verb.
                let next_particle =
                    next.is_some_and(|n| n.cls == Cls::Particle || OBJECT_PRONOUNS.contains(&n.text.as_str()));
                // "pick the bike up *and prop it* by the door": a verb after "and", with an object of
                // its own, asks for a second thing; the first request is the one answered.
                if r.action.is_some()
                    && prev == Cls::Conj
                    && verb
                    && r.objects.first().is_some_and(|o| o.role.is_none())
                    && next.is_some_and(|n| n.cls == Cls::Det || OBJECT_PRONOUNS.contains(&n.text.as_str()))
                {
                    break;
                }
                // "me mouth organ": a word that makes a compound noun with the next is no verb.
                let compound = next.is_some_and(|n| {
                    n.cls == Cls::Content && lex.is_any_noun(&format!("{}_{}", t.text, lex.lemma(&n.text)))
                });
                let take_verb = r.action.is_none()
                    && verb_pos
                    && !compound
                    && (if noun {
                        (verb && (prev != Cls::Break || next_starts_np || next_particle))
                            // "shred the envelope": a noun that is also a verb of the wide layer,
                            // before a determiner, is the verb of an imperative.
                            || (next.is_some_and(|n| n.cls == Cls::Det) && lex.wide_base_form(&t.text, Pos::Verb).is_some())
                    } else {
                        // A verb, or a word the lexicon does not know, in verb position.
                        verb || !lex.is_modifier(&t.text) || next_starts_np || next_particle
                    });
                if take_verb {
                    r.take_action(lex, &t.text, idx);
                } else {
                    // "the taper *lighter*": a word that is a thing's name, and a modifier only as
                    // an inflection (no adjective, value or position of its own), after a noun is
                    // the name's, not a result or a state.
                    let names_thing = r.in_np
                        && r.np_has_noun
                        && lex.is_any_noun(&t.text)
                        && !lex.is_adjective(&t.text)
                        && lex.modifier(&t.text).is_none()
                        && !lex.has_class(&t.text, WordClass::Position);
                    let modifier_only = lex.is_modifier(&t.text) && !noun && !names_thing;
                    let after_object = r.action.is_some() && (r.np_has_noun || (!r.in_np && !r.objects.is_empty()));
                    if after_object && modifier_only && clause_ends && verb {
                        // "prop the door open", "wipe it dry": the verb's result.
                        r.flush(lex);
                        r.add_to_action(&t.text);
                        prev = Cls::Particle;
                        continue;
                    }
                    // A past form of a verb ("got"), not a verb that may be a noun's second half
                    // ("jump leads", "bath mat").
                    let past = verb
                        && !noun
                        && lex.base_form(&t.text, Pos::Verb).is_some_and(|b| b != t.text)
                        && !t.text.ends_with('s');
                    // "my guitar *sounds* awful": a verb linking its subject to how it seems.
                    let linking = LINKING.contains(&t.text.as_str())
                        || (LINKING_PLURAL.contains(&t.text.as_str())
                            && r.np.last().is_some_and(|w| w.ends_with('s') && lex.lemma(w) != *w));
                    if r.np_has_noun && (modifier_only || past || linking) {
                        // "why is the drawer open", "where has my cup got to": a predicate
                        // ends the phrase.
                        r.flush(lex);
                        prev = Cls::Frame;
                        continue;
                    }
                    // "the passes *ten minutes ago*", "the kettle *yesterday*": a count or a time
                    // after the thing's name is when, not more of the name.
                    // A count is one only before a time ("grade three", "wd 40" are names).
                    let time = |w: &str| lex.has_class(w, WordClass::Degree) && !lex.has_class(w, WordClass::Partitive);
                    let count = lex.has_class(&t.text, WordClass::Number) || t.text.chars().all(|c| c.is_ascii_digit());
                    let when = (count && next.is_some_and(|n| time(&n.text))) || time(&t.text);
                    if r.np_has_noun && when {
                        r.flush(lex);
                        r.in_np = true;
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
    // "give it a polish": a thing (not a person) right after the light verb is given the action.
    let thing_after =
        r.action_at.and_then(|a| toks.get(a + 1)).is_some_and(|t| THING_PRONOUNS.contains(&t.text.as_str()));
    light_verb(lex, &mut r, thing_after);
    cover_removed(lex, &mut r);
    put_on(lex, &mut r);
    r
}

/// "put the radio on", "stick the telly off": a verb of putting with a thing (not a part) and
/// only "on" or "off" after it, at no place, is switching the thing on or off.
fn put_on(lex: &Lexicon, r: &mut Reader) {
    let ([only], [particle]) = (r.objects.as_slice(), r.after.as_slice()) else { return };
    let part =
        only.text.split_whitespace().last().is_some_and(|w| lex.is_part(w) || lex.has_class(w, WordClass::Cover));
    if lex.needs_place(&verb_lemma(lex, &r.action_verb))
        && matches!(particle.as_str(), "on" | "off")
        && only.role.is_none()
        && !part
    {
        r.action = Some(SWITCH_VERB.to_owned());
        r.action_verb = SWITCH_VERB.to_owned();
    }
}

/// The verb of switching a thing on or off.
const SWITCH_VERB: &str = "turn";

/// "take the cap off the bottle", "get the lid off the jar": removing a cover from a thing opens
/// the thing, so the action is opening it.
fn cover_removed(lex: &Lexicon, r: &mut Reader) {
    let (Some(first), Some(second)) = (r.objects.first(), r.objects.get(1)) else { return };
    let cover = first.role.is_none()
        && first.text.split_whitespace().last().is_some_and(|w| lex.has_class(w, WordClass::Cover));
    let removed =
        r.after.iter().any(|p| p == "off") || matches!(second.role.as_deref(), Some("off" | "from" | "off of"));
    if r.action.is_some() && cover && removed {
        r.objects.remove(0);
        r.indefinite.remove(0);
        if let Some(whole) = r.objects.first_mut() {
            whole.role = None;
        }
        r.action = Some(OPEN.to_string());
        r.action_verb = OPEN.to_string();
        r.after.clear();
    }
}

/// The action of removing a cover.
const OPEN: &str = "open";

/// "give the table a wipe", "have a look at the cup": a light verb whose indefinite object is
/// a verb of an action concept, or one the lexicon has no household noun for; that verb is the
/// action.
fn light_verb(lex: &Lexicon, r: &mut Reader, thing_after: bool) {
    let Some(verb) = &r.action else { return };
    if !lex.has_class(&verb_lemma(lex, verb), WordClass::Light) {
        return;
    }
    let found = r.objects.iter().zip(&r.indefinite).position(|(o, &indefinite)| {
        // "a good scrub", "a quick wipe": adjectives before the noun say how.
        let ws: Vec<&str> = o.text.split_whitespace().collect();
        let Some((&w, how)) = ws.split_last() else { return false };
        if !how.iter().all(|a| lex.is_adjective(a) || lex.is_modifier(a)) {
            return false;
        }
        let verb = lex.base_form(w, Pos::Verb).or_else(|| lex.wide_base_form(w, Pos::Verb));
        // A thing given it ("give *it* a polish") is given an action, whatever else the noun names.
        let action_noun =
            thing_after || verb.as_deref().is_some_and(|v| lex.is_action_word(v)) || !lex.is_noun(&lex.lemma(w));
        indefinite && o.role.is_none() && verb.is_some() && action_noun
    });
    // "give the rug a hoover": a thing given something is no recipient, so the second,
    // indefinite phrase that is also a verb is the action.
    let found = found.or_else(|| {
        let (Some(first), Some(second)) = (r.objects.first(), r.objects.get(1)) else { return None };
        // "give the shaker *a good rattle*": adjectives before the noun say how.
        let ws: Vec<&str> = second.text.split_whitespace().collect();
        let (&w, how) = ws.split_last()?;
        if !how.iter().all(|a| lex.is_adjective(a) || lex.is_modifier(a)) {
            return None;
        }
        let thing = first.text.split_whitespace().last().is_some_and(|h| lex.is_noun(&lex.lemma(h)));
        let doubled = first.role.is_none() && second.role.is_none() && r.indefinite.get(1) == Some(&true);
        (thing && doubled && lex.base_form(w, Pos::Verb).is_some()).then_some(1)
    });
    if let Some(i) = found {
        let o = r.objects.remove(i);
        r.indefinite.remove(i);
        let w = o.text.split_whitespace().last().unwrap_or_default().to_string();
        r.action = Some(w.clone());
        r.action_verb = w;
    }
}

/// Verbs of letting, frame words before a person ("let me") and verbs before a thing.
const LET_VERBS: &[&str] = &["let"];

/// Pronouns for a thing, not a person.
const THING_PRONOUNS: &[&str] = &["it", "them"];

/// Verbs of causing whose object's participle says what the thing is to do ("get the fan
/// *going*", "set the wheel *spinning*").
const CAUSATIVES: &[&str] = &["get", "set"];

/// Verbs of a machine's working: to get it doing so is to turn it on.
const OPERATING: &[&str] = &["go", "run", "work"];

/// The action of setting a machine working.
const TURN_ON: &str = "turn on";

/// Words that deny what follows them ("the pump is*n't* running", "it's *not* on"; the tokenizer
/// has made "won't" "will not").
const NEGATIONS: &[&str] = &["not", "never"];

/// A complaint that a thing is not working: with no action read yet, after a negation and a
/// phrase naming the thing, the clause ends in a participle of a verb of a machine's working
/// ("running", "going", "working") or in "on" ("why's the fan not on"). The bare verb after
/// a negation is the same ("the pump won't go"). Whether the word at `idx` ends such a clause.
fn not_working(lex: &Lexicon, r: &Reader, toks: &[Tok], idx: usize) -> bool {
    let t = &toks[idx];
    // "why isn't the printer *doing anything*": to do nothing is not to work.
    let nothing_done =
        matches!(t.text.as_str(), "doing" | "do") && toks.get(idx + 1).is_some_and(|n| n.text == "anything");
    let ends = toks.get(idx + 1 + usize::from(nothing_done)).is_none_or(|n| matches!(n.cls, Cls::Break | Cls::Conj));
    let thing = (r.in_np && r.np_has_noun) || (!r.in_np && r.objects.iter().any(|o| o.role.is_none()));
    if r.action.is_some() || !ends || !thing || idx == 0 {
        return false;
    }
    let negated = toks[..idx].iter().any(|w| NEGATIONS.contains(&w.text.as_str()));
    let bare_after_wont = NEGATIONS.contains(&toks[idx - 1].text.as_str());
    let working = if t.text == "on" || nothing_done {
        true
    } else if t.text.ends_with("ing") || bare_after_wont {
        let base = lex.base_form(&t.text, Pos::Verb).or_else(|| lex.wide_base_form(&t.text, Pos::Verb));
        base.is_some_and(|b| OPERATING.contains(&b.as_str()))
    } else {
        false
    };
    negated && working
}

/// Modal and auxiliary verbs before "not" ("won't", "doesn't", "can't"), after which the bare
/// verb is what the thing does not do.
const MODALS: &[&str] = &["will", "would", "can", "could", "does", "do", "did"];

/// "why won't the printer print", "why isn't the kettle boiling", "why isn't the car charging":
/// with no action read yet, after a negated modal (a bare verb) or a negated "is" (a participle)
/// and a phrase naming the thing, a verb that ends the clause (with its particles) is the action
/// asked for. Its lemma, when the word at `idx` is one.
fn negated_verb(lex: &Lexicon, r: &Reader, toks: &[Tok], idx: usize) -> Option<String> {
    let t = &toks[idx];
    if r.action.is_some() || !r.in_np || !r.np_has_noun || !matches!(t.cls, Cls::Content | Cls::Frame) {
        return None;
    }
    let mut end = idx + 1;
    while toks.get(end).is_some_and(|n| n.cls == Cls::Particle || n.particle) {
        end += 1;
    }
    if !toks.get(end).is_none_or(|n| matches!(n.cls, Cls::Break | Cls::Conj)) {
        return None;
    }
    let neg = toks[..idx].iter().rposition(|w| NEGATIONS.contains(&w.text.as_str()))?;
    let phrase = toks.get(neg + 1..idx)?;
    if phrase.is_empty() || !phrase.iter().all(|w| matches!(w.cls, Cls::Det | Cls::Content)) {
        return None;
    }
    let before = toks.get(neg.checked_sub(1)?)?.text.as_str();
    let base = lex.base_form(&t.text, Pos::Verb).or_else(|| lex.wide_base_form(&t.text, Pos::Verb))?;
    let bare = MODALS.contains(&before) && base == t.text;
    let participle = COPULAS.contains(&before) && t.text.ends_with("ing") && base != t.text;
    (bare || participle).then_some(base)
}

/// "get the fan going", "start the metronome ticking": a present participle at the end of a
/// clause, after the object of the action, says what the thing is to do, not which thing it is.
/// After a verb of causing it is the action ("going" is starting); after another verb it only
/// ends the object's phrase. Whether the word at `idx` was read so.
fn participle_complement(lex: &Lexicon, r: &mut Reader, toks: &[Tok], idx: usize) -> bool {
    let Some(t) = toks.get(idx) else { return false };
    if r.action.is_none() || !t.text.ends_with("ing") {
        return false;
    }
    let base = lex.base_form(&t.text, Pos::Verb).or_else(|| lex.wide_base_form(&t.text, Pos::Verb));
    let Some(base) = base.filter(|b| *b != t.text) else { return false };
    let ends = toks.get(idx + 1).is_none_or(|n| matches!(n.cls, Cls::Break | Cls::Conj | Cls::Prep));
    let after_pronoun = idx > 0 && THING_PRONOUNS.contains(&toks[idx - 1].text.as_str());
    let after_object = (r.in_np && r.np_has_noun) || after_pronoun;
    if !ends || !after_object || r.action_at.is_some_and(|a| a + 1 >= idx) {
        return false;
    }
    r.flush(lex);
    if CAUSATIVES.contains(&verb_lemma(lex, &r.action_verb).as_str()) {
        // "get it going", "get the pump running": to set it working is to turn it on.
        let verb = if OPERATING.contains(&base.as_str()) { TURN_ON.to_string() } else { base };
        r.action = Some(verb.clone());
        r.action_verb = verb;
        r.after.clear();
    }
    true
}

/// Reads the action and object phrases of `query`: the sentence that names the action gives
/// both, and another sentence the object when it names none ("Where is my cup? Why can't you
/// bring it?"); other sentences ("It's dark in here.") are about something else.
pub(crate) fn read(lex: &Lexicon, query: &str) -> QueryParts {
    let mut sentences: Vec<Reader> = Vec::new();
    let mut ranks: Vec<u8> = Vec::new();
    // Clauses opened by a subordinating word and a subject ("so I don't spill the milk"), and
    // questions of where a thing is ("where's the torch got to").
    let mut subordinate: Vec<bool> = Vec::new();
    let mut where_asked: Vec<bool> = Vec::new();
    let mut presence: Vec<bool> = Vec::new();
    let pieces = resolve_clitics(lex, words_keeping_clitic(query, &|w| lex.hyphen_compound(w)));
    for s in classify(lex, &pieces) {
        for clause in clauses(lex, &s) {
            let r = read_sentence(lex, clause);
            ranks.push(request_rank(lex, clause, &r));
            presence.push(presence_question(lex, clause, &r));
            subordinate.push(
                clause.first().is_some_and(|t| lex.has_class(&t.text, WordClass::Subordinate))
                    && clause.get(1).is_some_and(|t| CLAUSE_SUBJECTS.contains(&t.text.as_str())),
            );
            where_asked.push(clause.first().is_some_and(|t| t.text.starts_with("where")));
            sentences.push(r);
        }
    }
    // The clause that asks the robot for something: the first of the best rank.
    let best = ranks.iter().copied().max().unwrap_or(0);
    let main = (best > 0).then(|| ranks.iter().position(|&k| k == best)).flatten();
    // "Where's the punch gone? These sheets need to go in the binder.", "I've cut my thumb, is
    // the kit on board?": a question of where a thing is outranks what the person wants or has
    // done; a request put to the robot ("bring it here") outranks it.
    let asked = presence.iter().position(|&p| p).filter(|_| best <= 2);
    let main = if asked.is_some() { None } else { main };
    if let Some(i) = asked {
        where_asked = (0..sentences.len()).map(|k| k == i).collect();
    }
    let (action, mut objects) = match main {
        Some(main) => {
            let mut objects = sentences[main].objects.clone();
            if objects.is_empty() {
                // The nearest sentence with objects, earlier ones first.
                // A subordinate clause says why or when, not what "it" is.
                let other = (0..main)
                    .rev()
                    .chain(main + 1..sentences.len())
                    .find(|&i| !sentences[i].objects.is_empty() && !subordinate[i]);
                if let Some(i) = other {
                    objects = sentences[i].objects.clone();
                }
            }
            (sentences[main].action_phrase(), objects)
        }
        // "The cassette's filthy. Where's the degreaser?": with no request, the question where a
        // thing is names the object; the statements beside it do not.
        None if where_asked.iter().zip(&sentences).any(|(&w, r)| w && !r.objects.is_empty()) => {
            (None, sentences.into_iter().zip(where_asked).filter(|(_, w)| *w).flat_map(|(r, _)| r.objects).collect())
        }
        None => (None, sentences.into_iter().flat_map(|r| r.objects).collect()),
    };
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
            // "the bottle *of water*": the stuff a thing holds still says which thing it is.
            let mut kept: Vec<ObjectPhrase> = Vec::new();
            for p in objects {
                match kept.last_mut() {
                    Some(prev) if is_stuff(&p) && p.role.as_deref() == Some("of") && !is_stuff(prev) => {
                        prev.text = format!("{} of {}", prev.text, p.text);
                    }
                    _ if is_stuff(&p) => {}
                    _ => kept.push(p),
                }
            }
            objects = kept;
        }
    }
    QueryParts { action, objects }
}

/// The clauses of a sentence: a part after a comma or a dash that has a verb of its own ("It's
/// gloomy in here, *can you switch the lamp on*", "I'm looking for the can, *can't you grab it*") is a
/// clause; a part without one ("pass the trowel, *please*", "the mug, *the blue one*") goes on
/// the clause before it.
fn clauses<'a>(lex: &Lexicon, toks: &'a [Tok]) -> Vec<&'a [Tok]> {
    let mut out: Vec<&'a [Tok]> = Vec::new();
    let mut start = 0;
    let mut part = 0;
    for i in 0..=toks.len() {
        if i < toks.len() && toks[i].cls != Cls::Break {
            continue;
        }
        let segment = toks.get(part + 1..i).unwrap_or(&[]);
        // "..., there's a frost", "..., it's gone cold": a subject and a verb say something
        // of their own, even when the reader finds no action in it.
        let statement = segment.len() >= 2
            && STATEMENT_SUBJECTS.contains(&segment[0].text.as_str())
            && matches!(segment[1].cls, Cls::Frame | Cls::Content);
        // "I've cut my thumb, *is the kit on board*": a question of its own.
        let statement = statement || (part > start && asks_presence(lex, segment));
        // "..., the fish need a rest": a phrase, a verb and another phrase, read as two
        // phrases side by side with no preposition, are a clause, not another name of the thing.
        let reading = (part > start && i > part + 1).then(|| read_sentence(lex, segment));
        let statement = statement
            || reading.as_ref().is_some_and(|r| {
                segment.first().is_some_and(|t| t.cls == Cls::Det)
                    && r.action.is_none()
                    && r.objects.len() >= 2
                    && r.objects.iter().all(|o| o.role.is_none())
            });
        if reading.as_ref().is_some_and(|r| statement || r.action.is_some()) {
            out.push(&toks[start..part]);
            start = part + 1;
        }
        part = i;
    }
    out.push(&toks[start..]);
    out.retain(|c| !c.is_empty());
    out
}

/// Whether the first word of `w` is a verb the lexicon knows, in either layer.
fn is_verb_word(lex: &Lexicon, w: &str) -> bool {
    w.split_whitespace().next().is_some_and(|v| {
        lex.base_form(v, Pos::Verb).is_some() || lex.wide_base_form(v, Pos::Verb).is_some() || lex.is_verb(v)
    })
}

/// Forms of "be", after which a verb describes its subject.
const COPULAS: &[&str] = &["is", "are", "was", "were", "am", "be", "been", "being"];

/// Verbs that link a subject to how it seems ("it *looks* dirty", "it *sounds* awful").
const LINKING: &[&str] = &["looks", "sounds", "smells", "feels", "seems", "tastes", "looked", "sounded", "seemed"];

/// The same verbs after a plural subject ("the tyres *look* soft").
const LINKING_PLURAL: &[&str] = &["look", "sound", "smell", "feel", "seem", "taste"];

/// Forms of verbs of becoming, after which a word says what the subject becomes.
const BECOMING: &[&str] = &["going", "getting", "gone", "goes", "gets"];

/// Subjects that open a clause of their own after a comma or a dash.
const STATEMENT_SUBJECTS: &[&str] = &["there", "it", "i", "we", "he", "she", "they"];

/// How surely a clause asks the robot for an action: 0 without one; 1 when its "action" is no
/// verb ("it's *gloomy* in here", "that can is so *heavy*"), describes a thing ("the lamp is
/// *blinding*", "the bay tree *needs* a trim") or says what the person has done ("I *sent* it");
/// 2 when the person says what they
/// themselves do ("*I'm looking for* the can", "*I want* to water the ferns"); 3 when it is put to the robot
/// ("can't you grab it", "switch it off").
fn request_rank(lex: &Lexicon, toks: &[Tok], r: &Reader) -> u8 {
    let Some(at) = r.action_at else { return 0 };
    if r.action.is_none() {
        return 0;
    }
    let verb = &r.action_verb;
    if !is_verb_word(lex, verb) {
        return 1;
    }
    let before = toks.get(..at).unwrap_or(&[]);
    let subject = before.iter().rev().find(|t| matches!(t.text.as_str(), "i" | "we" | "you" | "u"));
    // "the lamp is *blinding*": a verb after "is" with no person says how a thing is.
    // So does a verb after one of becoming ("the milk's *going* warm").
    let described =
        before.last().is_some_and(|t| COPULAS.contains(&t.text.as_str()) || BECOMING.contains(&t.text.as_str()));
    // "*I sent* the passes an hour ago", "*I've cut* my thumb": what the person has done is
    // evidence for a request, not one.
    let done = before.last().is_some_and(|t| PERFECT.contains(&t.text.as_str()))
        || lex.base_form(verb, Pos::Verb).is_some_and(|b| b != *verb && !verb.ends_with("ing") && !verb.ends_with('s'));
    // "*these sheets* need to go in the binder", "*the bay tree* needs a trim": a clause whose
    // subject is a thing says how things are; a request's verb comes first or after a frame.
    let thing_subject = toks.first().is_some_and(|t| matches!(t.cls, Cls::Det | Cls::Content))
        && at > 0
        && before.iter().any(|t| t.cls == Cls::Content);
    // "the string *has gone* dead", "the point *has snapped* off": a thing's perfect says what
    // happened to it.
    let described = described || before.last().is_some_and(|t| PERFECT.contains(&t.text.as_str()));
    match subject.map(|t| t.text.as_str()) {
        Some("i" | "we") if done => 1,
        Some("i" | "we") => 2,
        None if described || thing_subject => 1,
        _ => 3,
    }
}

/// Auxiliaries of the perfect ("I've cut", "we had moved").
const PERFECT: &[&str] = &["have", "has", "had"];

/// Whether a clause asks where a thing is or whether it is here, with no action: "where's the
/// punch gone", "is the kit on board", "any pellets about". Such a question is the request
/// when the other clauses only say what the person wants or has done.
fn presence_question(lex: &Lexicon, toks: &[Tok], r: &Reader) -> bool {
    r.action.is_none() && !r.objects.is_empty() && asks_presence(lex, toks)
}

/// Whether the words open a question of where a thing is ("where ...", "is the ...", "are my
/// ...", "any ...").
fn asks_presence(lex: &Lexicon, toks: &[Tok]) -> bool {
    let (Some(first), Some(second)) = (toks.first(), toks.get(1)) else { return false };
    first.text.starts_with("where")
        || (matches!(first.text.as_str(), "is" | "are") && second.cls == Cls::Det)
        || (first.text == "any" && matches!(second.cls, Cls::Content) && lex.is_noun(&lex.lemma(&second.text)))
}

/// Kinds of stuff (mass nouns) that a query may name as the contents of an action.
const STUFF: &[&str] = &["beverage", "liquid", "fluid"];
/// How close a head noun must be to a kind of stuff: a hyponym a few levels down.
const STUFF_SIMILARITY: f32 = 0.7;
