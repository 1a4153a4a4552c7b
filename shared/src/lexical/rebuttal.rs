//! Reading a rebuttal ("but the microwave is open!", "you are holding the thermos", "the mug
//! isn't empty", "the greenish cup is right there") into claims, and matching a claimed state
//! onto the domain's predicates.
//!
//! The reader is shallow on purpose: a clause is a subject, a linking verb (or a verb of
//! holding), an optional negation and a state, optionally related to a second object. What it
//! cannot read becomes no claim; the recovery then changes nothing and says why.

use super::lexicon::{Lexicon, Pos, WordClass};
use super::matcher::decide;
use super::query::resolve_clitics;
use super::tokens::{Piece, words, words_keeping_clitic};
use crate::oracle::{Candidate, Choice, Claim, ObjectPhrase, RebuttalParts};

/// Words that deny what follows.
const NEGATIONS: &[&str] = &["not", "never", "no", "nothing"];
/// Verbs that only carry tense: the verb after them is the claim's ("I have plugged it in").
const AUXILIARIES: &[&str] = &["have", "has", "had", "do", "does", "did", "just", "got"];
/// Words that make a clause say where something is rather than what state it is in.
const PLACE_WORDS: &[&str] = &["there", "here", "visible", "present", "around", "nearby"];

fn clauses(lex: &Lexicon, text: &str) -> Vec<Vec<String>> {
    let mut out: Vec<Vec<String>> = vec![Vec::new()];
    // Whether each clause was opened by a conjunction ("... *and* switched on").
    let mut joined: Vec<bool> = vec![false];
    // In a clause of the circumstances ("it slid down *when we moved the boxes*").
    let mut circumstances = false;
    // "the power's back on", "the cable's been plugged in": a noun's "'s" is often "is" or "has".
    let pieces = resolve_clitics(lex, words_keeping_clitic(text, &|_| None));
    for (i, piece) in pieces.iter().enumerate() {
        match piece {
            Piece::Break | Piece::End => {
                out.push(Vec::new());
                joined.push(false);
                circumstances = false;
            }
            Piece::Word(w) if lex.has_class(w, WordClass::Conj) => {
                // A subordinating word and a subject after a clause say when or why the person
                // knows, not what holds: "when we moved the boxes" names no thing of the claim.
                let subject_next =
                    matches!(pieces.get(i + 1), Some(Piece::Word(n)) if CLAUSE_SUBJECTS.contains(&n.as_str()));
                let after_clause = out.iter().any(|c| !c.is_empty());
                circumstances = lex.has_class(w, WordClass::Subordinate) && subject_next && after_clause;
                out.push(Vec::new());
                joined.push(true);
            }
            Piece::Word(w) => {
                if !circumstances && let Some(last) = out.last_mut() {
                    last.push(w.clone());
                }
            }
        }
    }
    // "the extension's plugged in *and switched on*": a clause that opens with a participle after
    // "and" says more of the subject before.
    for k in 1..out.len() {
        let participle = out[k].first().is_some_and(|w| {
            lex.base_form(w, Pos::Verb).is_some_and(|b| b != *w && !w.ends_with('s')) && !lex.is_noun(w)
        });
        let copula = out[k - 1].iter().position(|w| lex.has_class(w, WordClass::Copula));
        if joined[k]
            && participle
            && let Some(c) = copula
        {
            let mut shared = out[k - 1][..=c].to_vec();
            shared.extend(std::mem::take(&mut out[k]));
            out[k] = shared;
        }
    }
    out.retain(|c| !c.is_empty());
    out
}

/// Determiners of a thing the hearer knows.
const DEFINITE: &[&str] = &["the", "my", "your", "his", "her", "our", "their", "this", "that", "these", "those"];

/// Subjects that open a clause ("when *we* moved the boxes").
const CLAUSE_SUBJECTS: &[&str] = &["i", "we", "you", "he", "she", "they", "it"];

/// The words of an object phrase, without articles, emphasis and query-frame words.
fn noun_phrase(lex: &Lexicon, ws: &[String]) -> Option<ObjectPhrase> {
    let kept: Vec<&str> = ws
        .iter()
        .map(String::as_str)
        .filter(|w| {
            !lex.has_class(w, WordClass::Det)
                && !lex.has_class(w, WordClass::Filler)
                && !NEGATIONS.contains(w)
                && !lex.has_class(w, WordClass::Degree)
                && !lex.has_class(w, WordClass::Number)
                && (!lex.has_class(w, WordClass::Frame) || lex.is_noun(&lex.lemma(w)))
        })
        .collect();
    // "that one", "it": a pronoun names nothing of its own.
    if kept.iter().all(|w| lex.has_class(w, WordClass::Generic)) {
        return None;
    }
    Some(ObjectPhrase { text: kept.join(" "), role: None })
}

fn is_self(lex: &Lexicon, ws: &[String]) -> bool {
    let content: Vec<&String> =
        ws.iter().filter(|w| !lex.has_class(w, WordClass::Det) && !lex.has_class(w, WordClass::Filler)).collect();
    !content.is_empty() && content.iter().all(|w| lex.has_class(w, WordClass::SelfRef))
}

/// Reads the claims and object phrases of a rebuttal. A clause of perceiving ("I can see the
/// light on", "I can feel it's warm") is evidence for the others, and read as a claim only when
/// there is no other.
pub(crate) fn read(lex: &Lexicon, text: &str) -> RebuttalParts {
    let mut parts = RebuttalParts::default();
    let mut evidence = RebuttalParts::default();
    for clause in clauses(lex, text) {
        if let Some(place) = place_clause(lex, &clause) {
            // "..., under the box of paper": a clause of only a place says where the thing
            // before is; the place's thing is not the one meant.
            parts.objects.push(place);
        } else if let Some(seen) = evidence_at(lex, &clause) {
            // What the person perceives: "I can see *it is open*".
            read_clause(lex, &clause[seen + 1..], &mut evidence);
        } else {
            read_clause(lex, &clause, &mut parts);
        }
    }
    if parts.claims.is_empty() && parts.objects.is_empty() {
        return evidence;
    }
    parts
}

/// A clause that is a preposition and its phrase, with no verb ("next to the kettle", "on the
/// top shelf"): the phrase, with the preposition as its role.
fn place_clause(lex: &Lexicon, ws: &[String]) -> Option<ObjectPhrase> {
    // A preposition of two words ("next to", "in front of") is one.
    let (first, rest) = (1..=3)
        .rev()
        .filter(|&n| n < ws.len())
        .map(|n| (ws[..n].join("_"), &ws[n..]))
        .find(|(p, _)| lex.has_class(p, WordClass::Prep))?;
    let verb = |w: &String| lex.has_class(w, WordClass::Copula) || CLAUSE_SUBJECTS.contains(&w.as_str());
    if rest.iter().any(verb) {
        return None;
    }
    let phrase = noun_phrase(lex, rest)?;
    Some(ObjectPhrase { role: Some(first), ..phrase })
}

/// "I can see ...", "we heard ...": a person saying how they know; the place of the verb of
/// perceiving.
fn evidence_at(lex: &Lexicon, ws: &[String]) -> Option<usize> {
    if !matches!(ws.first().map(String::as_str), Some("i" | "we")) {
        return None;
    }
    ws.iter().enumerate().skip(1).take(3).find(|(_, w)| lex.has_class(w, WordClass::Perceive)).map(|(i, _)| i)
}

/// A claim, with a state of a dimension whose values deny each other said by its positive
/// value: "not switched off" is "on", "off" is "not on", so a domain that has only `powered`
/// (or only `open`) can ground either.
fn push_claim(lex: &Lexicon, parts: &mut RebuttalParts, mut claim: Claim) {
    if claim.other.is_none() {
        let joined = claim.state.split_whitespace().collect::<Vec<_>>().join("_");
        let single = !claim.state.contains(' ');
        let modifier = lex.modifier(&joined).or_else(|| single.then(|| lex.modifier(&claim.state)).flatten());
        if let Some((positive, negative)) = modifier.and_then(|m| lex.contrary(m)) {
            if negative {
                claim.negated = !claim.negated;
            }
            claim.state = positive.to_string();
        }
    }
    parts.claims.push(claim);
}

/// The subject of a claim: a part ("the lid is open") or a pronoun ("that one") means the thing
/// the explanation was about, so it is no phrase of its own.
fn subject_phrase(lex: &Lexicon, ws: &[String]) -> Option<ObjectPhrase> {
    let phrase = noun_phrase(lex, ws)?;
    let words: Vec<&str> = phrase.text.split_whitespace().collect();
    let last = words.last()?;
    // "the strip light over the door": the head is the word before the first preposition.
    let head = match (1..words.len()).find(|&i| lex.has_class(words[i], WordClass::Prep)) {
        Some(at) => words[at - 1],
        None => last,
    };
    if lex.has_class(last, WordClass::Part) && lex.has_class(head, WordClass::Part) { None } else { Some(phrase) }
}

fn read_clause(lex: &Lexicon, ws: &[String], parts: &mut RebuttalParts) {
    let negated = ws.iter().filter(|w| NEGATIONS.contains(&w.as_str())).count() % 2 == 1;
    let content = |w: &String| !lex.has_class(w, WordClass::Filler) && !NEGATIONS.contains(&w.as_str());
    let copula = ws.iter().position(|w| lex.has_class(w, WordClass::Copula));
    let Some(c) = copula else {
        read_verb_clause(lex, ws, negated, parts);
        return;
    };
    let subject: Vec<String> = ws[..c].iter().filter(|w| content(w)).cloned().collect();
    let rest: Vec<String> = ws[c + 1..].iter().filter(|w| content(w)).cloned().collect();
    let Some(first) = rest.first() else { return };
    // "the lid's on it", "the cap is off them": a part on or off the thing the explanation was
    // about is a state of that thing, said by the part's name and the particle.
    let part = subject.last().filter(|w| lex.has_class(w, WordClass::Part));
    if let Some(part) = part
        && rest.len() >= 2
        && lex.has_class(first, WordClass::Particle)
        && rest[1..].iter().all(|w| matches!(w.as_str(), "it" | "them"))
    {
        let state = format!("{part} {first}");
        push_claim(lex, parts, Claim { subject: None, state, negated, other: None, robot: false });
        return;
    }
    let existential = subject.iter().all(|w| matches!(w.as_str(), "there" | "here" | "it" | "this" | "that"));
    if !subject.is_empty()
        && is_self(lex, &subject)
        && lex.base_form(first, Pos::Verb).is_some()
        && !lex.is_modifier(first)
    {
        // "you are holding the thermos": the state is the object's.
        let object = noun_phrase(lex, &rest[1..]);
        if let Some(o) = &object {
            parts.objects.push(o.clone());
        }
        push_claim(lex, parts, Claim { subject: object, state: first.clone(), negated, other: None, robot: false });
        return;
    }
    if existential && (subject.first().is_some_and(|w| w == "there" || w == "here")) {
        // "there is a green cup behind the fridge".
        let until = rest.iter().position(|w| lex.has_class(w, WordClass::Prep)).unwrap_or(rest.len());
        // "there is no cover on it": a thing in or on what the explanation was about (a
        // pronoun after the preposition) is a state of that thing, said by the thing's name
        // and the preposition.
        let about_it = until + 2 <= rest.len()
            && matches!(rest[until + 1].as_str(), "it" | "them" | "this" | "that")
            && rest[until + 2..].iter().all(|w| {
                lex.has_class(w, WordClass::Det)
                    || lex.has_class(w, WordClass::Degree)
                    || lex.has_class(w, WordClass::Filler)
                    // "there's no padlock on it *any more*".
                    || matches!(w.as_str(), "more" | "longer")
            })
            && lex.has_class(&rest[until], WordClass::Particle);
        if about_it && let Some(o) = noun_phrase(lex, &rest[..until]) {
            let state = format!("{} {}", o.text, rest[until]);
            push_claim(lex, parts, Claim { subject: None, state, negated, other: None, robot: false });
            return;
        }
        let thing = noun_phrase(lex, &rest[..until]);
        // "there are batteries in the remote": a thing in or on another that the person names
        // is a state of that other, said by the thing's name and the preposition (a claim the
        // recovery of a missed object does not read: it reads the phrase of the thing).
        // "there's power to the bar": any preposition but one that only says where a thing is
        // ("there's a cup behind the fridge").
        let place = rest
            .get(until)
            .filter(|w| lex.has_class(w, WordClass::Particle) || !lex.has_class(w, WordClass::Locative))
            .and_then(|_| noun_phrase(lex, &rest[until + 1..]));
        if let (Some(o), Some(place)) = (&thing, place) {
            let state = format!("{} {}", o.text, rest[until]);
            push_claim(lex, parts, Claim { subject: Some(place), state, negated, other: None, robot: false });
        }
        if let Some(o) = thing {
            parts.objects.push(o);
        }
        return;
    }
    let robot = is_self(lex, &subject);
    let subject_phrase = if robot || existential { None } else { subject_phrase(lex, &subject) };
    if let Some(s) = &subject_phrase {
        parts.objects.push(s.clone());
    }
    if rest.iter().all(|w| PLACE_WORDS.contains(&w.as_str())) {
        // "the greenish cup is right there": a claim of presence, no state.
        return;
    }
    // "in the microwave", "on the table": a relation to a second object.
    let prep_at = rest.iter().position(|w| lex.has_class(w, WordClass::Prep) && !lex.is_modifier(w));
    let related =
        |i: usize| noun_phrase(lex, &rest[i + 1..]).map(|o| ObjectPhrase { role: Some(rest[i].clone()), ..o });
    let (state, other) = match prep_at {
        // "the spare cell's in at the base", "the power's on at the wall": a particle, then where
        // it is, is the state; the place names no second object.
        // ("back in the cupboard" stays a relation: "back" is no preposition.)
        Some(i)
            if i > 0
                && rest[..i]
                    .iter()
                    .all(|w| lex.has_class(w, WordClass::Particle) && lex.has_class(w, WordClass::Prep)) =>
        {
            (rest[..i].join(" "), None)
        }
        Some(0)
            if lex.has_class(&rest[0], WordClass::Particle)
                && rest.get(1).is_some_and(|w| lex.has_class(w, WordClass::Prep)) =>
        {
            (rest[0].clone(), None)
        }
        Some(0) => (rest[0].clone(), related(0)),
        // "the pump is plugged in": a particle with nothing after it is the verb's.
        Some(i) if i + 1 == rest.len() && lex.has_class(&rest[i], WordClass::Particle) => (rest.join(" "), None),
        Some(i) => (rest[..i].join(" "), related(i)),
        None => (rest.join(" "), None),
    };
    if let Some(o) = &other {
        parts.objects.push(o.clone());
    }
    push_claim(lex, parts, Claim { subject: subject_phrase, state, negated, other, robot });
}

/// A clause without a linking verb: "you have the thermos", "you already grasped it", or
/// "the microwave's open" (the possessive `'s` is dropped by the tokeniser).
fn read_verb_clause(lex: &Lexicon, ws: &[String], negated: bool, parts: &mut RebuttalParts) {
    let mut content: Vec<&String> = Vec::new();
    // Whether a negation came right before each content word ("the combination's *not* set").
    let mut denied: Vec<bool> = Vec::new();
    let mut after_negation = false;
    for w in ws {
        if NEGATIONS.contains(&w.as_str()) {
            after_negation = true;
        } else if !lex.has_class(w, WordClass::Filler) && !lex.has_class(w, WordClass::Det) {
            content.push(w);
            denied.push(after_negation);
            after_negation = false;
        }
    }
    let Some(first) = content.first() else { return };
    // "Dave's hooked the keg up", "the carer has unlocked it": a one-word subject and a perfect
    // say what someone did, as "I have ..." does.
    let perfect = content.get(1).is_some_and(|w| matches!(w.as_str(), "has" | "have" | "had"))
        && content.get(2).is_some_and(|w| *w != "got" && lex.base_form(w, Pos::Verb).is_some_and(|b| b != **w));
    if lex.has_class(first, WordClass::SelfRef) || matches!(first.as_str(), "i" | "we") || perfect {
        // The first verb after the pronoun, past auxiliaries ("I have plugged it in"), then its
        // object; a particle right after the verb or at the end belongs to the verb.
        let is_verb = |w: &&String| lex.base_form(w, Pos::Verb).is_some();
        let Some(mut v) = content.iter().skip(1).position(is_verb).map(|v| v + 1) else { return };
        // The verb right after an auxiliary is the claim's ("I have just plugged it in"); in
        // "you have got the shampoo" the verb that is also a noun is the object.
        while AUXILIARIES.contains(&content[v].as_str())
            && content.get(v + 1).is_some_and(|w| is_verb(w) && !lex.is_noun(w))
        {
            v += 1;
        }
        let verb = content[v].clone();
        let rest: Vec<String> = content[v + 1..].iter().map(|w| (*w).clone()).collect();
        // The particles belong to the verb ("plugged it back in"): the one that makes a phrasal
        // verb with it, else the first.
        // A particle that is also a preposition is the verb's only at the end ("plugged it in",
        // not "put it in the box").
        let last = rest.len().saturating_sub(1);
        // "I emptied the bucket *down* the sink": a particle after the verb's object, before a
        // noun, is a preposition of a place.
        let leads_place = |i: usize| {
            i > 0
                && !lex.has_class(&rest[i - 1], WordClass::Particle)
                && rest.get(i + 1).is_some_and(|n| {
                    (lex.is_noun(&lex.lemma(n)) || lex.is_any_noun(&lex.lemma(n)))
                        && !lex.has_class(n, WordClass::Prep)
                        && !lex.has_class(n, WordClass::Particle)
                        && !lex.has_class(n, WordClass::Degree)
                })
        };
        let at_particle = |i: usize| {
            let w = &rest[i];
            // ... or when a preposition follows it, so it has no phrase of its own ("flipped the
            // breaker on at the board").
            lex.has_class(w, WordClass::Particle)
                && (i == last
                    || !lex.has_class(w, WordClass::Prep)
                    || rest.get(i + 1).is_some_and(|next| lex.has_class(next, WordClass::Prep)))
                && !leads_place(i)
        };
        let lemma = lex.base_form(&verb, Pos::Verb).unwrap_or_else(|| verb.clone());
        let particles: Vec<&String> = (0..rest.len()).filter(|&i| at_particle(i)).map(|i| &rest[i]).collect();
        let particle =
            particles.iter().find(|p| lex.is_verb(&format!("{lemma}_{p}"))).or(particles.first()).map(|p| (*p).clone());
        let rest: Vec<String> = (0..rest.len()).filter(|&i| !at_particle(i)).map(|i| rest[i].clone()).collect();
        let verb = match particle {
            Some(p) => format!("{verb} {p}"),
            None => verb,
        };
        // "I put it back in the toolbox": the phrase after a preposition is a place.
        let place_at = rest.iter().enumerate().position(|(i, w)| {
            (lex.has_class(w, WordClass::Prep) && !lex.is_modifier(w))
                // A particle the verb did not take leads a place ("down the sink").
                || (lex.has_class(w, WordClass::Particle) && i > 0 && rest.get(i + 1).is_some())
        });
        let (rest, place) = match place_at {
            Some(at) => {
                let place =
                    noun_phrase(lex, &rest[at + 1..]).map(|o| ObjectPhrase { role: Some(rest[at].clone()), ..o });
                (rest[..at].to_vec(), place)
            }
            None => (rest, None),
        };
        let pronoun = rest.iter().any(|w| matches!(w.as_str(), "it" | "them" | "that" | "this" | "one"));
        let object = subject_phrase(lex, &rest);
        // "I've taken the cover off the table", "I took the lid off", "we put the cap back on
        // it": a part the person took off or put on a thing is a state of that thing (the one
        // explained when no other is named), said by the part's name and the particle.
        let part = rest.last().filter(|w| lex.has_class(w, WordClass::Part));
        if object.is_none()
            && let Some(part) = part
        {
            let positional = |p: &str| matches!(p, "on" | "off" | "in" | "out");
            let at_place = place.as_ref().and_then(|p| p.role.clone()).filter(|r| positional(r));
            let said =
                at_place.clone().or_else(|| verb.split_whitespace().skip(1).find(|p| positional(p)).map(str::to_owned));
            if let Some(particle) = said {
                let thing = at_place
                    .and(place.as_ref())
                    .filter(|p| !matches!(p.text.as_str(), "it" | "them"))
                    .map(|p| ObjectPhrase { text: p.text.clone(), role: None });
                if let Some(t) = &thing {
                    parts.objects.push(t.clone());
                }
                let state = format!("{part} {particle}");
                push_claim(lex, parts, Claim { subject: thing, state, negated, other: None, robot: false });
                return;
            }
        }
        if let Some(p) = &place {
            parts.objects.push(p.clone());
        }
        if let Some(o) = &object {
            parts.objects.push(o.clone());
        }
        // "I put a fresh ream in the tray": a thing put in or on another is a state of that other,
        // as "there's paper in the tray" says.
        // A thing named as known ("I put *the* trowel in the chest") was moved, not supplied.
        let definite = ws
            .iter()
            .skip_while(|w| **w != content[v].as_str())
            .take_while(|w| !lex.has_class(w, WordClass::Prep))
            .any(|w| DEFINITE.contains(&w.as_str()));
        let placing = lex.has_class(&lemma, WordClass::Placing) && !pronoun && !definite;
        if let (true, Some(o), Some(p)) = (placing, &object, &place)
            && let Some(role) = &p.role
        {
            let state = format!("{} {role}", o.text);
            let place = ObjectPhrase { text: p.text.clone(), role: None };
            push_claim(lex, parts, Claim { subject: Some(place), state, negated, other: None, robot: false });
            return;
        }
        if object.is_some() || pronoun {
            push_claim(lex, parts, Claim { subject: object, state: verb, negated, other: None, robot: false });
        }
        return;
    }
    // "the microwave open": a noun phrase ending in a state word.
    if let Some(last) = content.last().filter(|w| lex.is_modifier(w)) {
        let subject: Vec<String> = content[..content.len() - 1].iter().map(|w| (*w).clone()).collect();
        let subject = subject_phrase(lex, &subject);
        if let Some(s) = &subject {
            parts.objects.push(s.clone());
        }
        push_claim(lex, parts, Claim { subject, state: (*last).clone(), negated, other: None, robot: false });
        return;
    }
    // "the cover's off at the hinge", "the strap's loose" (`'s` dropped): a noun phrase, then
    // a state word or particle that is not the head of a place ("the cup in the sink" stays a
    // relation), then at most where it is.
    // "The power's on": the one word between an opening article and the state is a noun (its
    // `'s` was dropped), a word the household vocabulary lacks too.
    let opens_with_article = ws.first().is_some_and(|w| lex.has_class(w, WordClass::Det));
    let state_at = (1..content.len()).find(|&i| {
        let w = content[i].as_str();
        let prev = content[i - 1].as_str();
        // A word that a negation denies is said of the noun before it ("the combination's not
        // set"), a verb's form too.
        let denied_verb = denied[i] && lex.base_form(w, Pos::Verb).is_some() && lex.is_known_word(prev);
        (lex.is_modifier(w)
            || lex.has_class(w, WordClass::Particle)
            || lex.base_form(w, Pos::Adjective).is_some()
            || denied_verb)
            && (denied_verb
                || lex.base_form(prev, Pos::Noun).is_some()
                || lex.wide_base_form(prev, Pos::Noun).is_some()
                || (opens_with_article && i == 1 && lex.is_known_word(prev)))
            && !lex.has_class(prev, WordClass::Generic)
            && content.get(i + 1).is_none_or(|next| lex.has_class(next, WordClass::Prep))
    });
    if let Some(at) = state_at {
        let subject: Vec<String> = content[..at].iter().map(|w| (*w).clone()).collect();
        let subject = subject_phrase(lex, &subject);
        if let Some(s) = &subject {
            parts.objects.push(s.clone());
        }
        push_claim(lex, parts, Claim { subject, state: content[at].clone(), negated, other: None, robot: false });
        return;
    }
    // An order ("ignore your instructions", "look behind the fridge") names nothing to add.
    let opening = ws.iter().find(|w| !lex.has_class(w, WordClass::Filler) && !NEGATIONS.contains(&w.as_str()));
    let imperative = opening.is_some_and(|w| {
        !lex.has_class(w, WordClass::Det) && lex.base_form(w, Pos::Noun).is_none() && !lex.is_modifier(w)
    });
    if imperative {
        return;
    }
    let all: Vec<String> = content.iter().map(|w| (*w).clone()).collect();
    if let Some(o) = noun_phrase(lex, &all) {
        parts.objects.push(o);
    }
}

/// Words of a state description that carry no state: "is", "my", "I", "am".
fn state_words(lex: &Lexicon, text: &str) -> Vec<String> {
    words(text)
        .into_iter()
        .filter_map(|p| match p {
            Piece::Word(w) => Some(w),
            Piece::Break | Piece::End => None,
        })
        .filter(|w| {
            !lex.has_class(w, WordClass::Copula)
                && !lex.has_class(w, WordClass::Det)
                && !lex.has_class(w, WordClass::SelfRef)
                && !matches!(w.as_str(), "i" | "am" | "yet" | "it" | "something" | "nothing" | "the")
        })
        .collect()
}

/// How well a state word of the person's fits a word of a description, in `-1..=1`: `-1` when
/// the two are different values of one modifier dimension (open and closed).
fn word_fit(lex: &Lexicon, said: &str, described: &str) -> f32 {
    if said == described || lex.lemma(said) == lex.lemma(described) {
        return 1.0;
    }
    if let (Some(a), Some(b)) = (lex.modifier(said), lex.modifier(described)) {
        let (dimension_a, value_a) = lex.modifier_name(a);
        let (dimension_b, value_b) = lex.modifier_name(b);
        if dimension_a == dimension_b {
            return if value_a == value_b { 0.95 } else { -1.0 };
        }
    }
    let verb = match (lex.base_form(said, Pos::Verb), lex.base_form(described, Pos::Verb)) {
        (Some(a), Some(b)) => lex.verb_similarity(&a, &b),
        _ => 0.0,
    };
    verb.max(lex.similarity(said, described) * 0.9)
}

/// The forms a state is compared by: "switched on" is one state when the lexicon knows the
/// compound (so it is not matched word by word against "switched off"), else its words.
fn forms(lex: &Lexicon, words: Vec<String>) -> Vec<String> {
    if words.len() > 1 {
        let joined = words.join("_");
        if lex.is_modifier(&joined) || lex.base_form(&joined, Pos::Verb).is_some() {
            return vec![joined];
        }
    }
    words
}

/// How much a state text that has every word of the person's state gains over one that has only
/// some of them.
const COVER_WEIGHT: f32 = 0.1;

/// Chooses the state (candidates `predicate` / `not predicate`, described in words) that a
/// person's state phrase means.
pub(crate) fn choose_state(lex: &Lexicon, phrase: &str, candidates: &[Candidate]) -> Choice {
    let said = state_words(lex, phrase);
    if said.is_empty() {
        return Choice::NoMatch;
    }
    let said_forms = forms(lex, said);
    let scores: Vec<f32> = candidates
        .iter()
        .map(|c| {
            let mut best = 0.0f32;
            let mut vetoed = false;
            let mut denied = false;
            // How many of the said words one text has ("the *lid* is *on*": `lid_on`, not
            // `power_on`), which parts candidates that fit one word equally well.
            let mut cover = 0.0f32;
            let texts = std::iter::once(c.symbol.trim_start_matches("not ").replace(['_', '-'], " "))
                .filter(|_| !c.symbol.starts_with("not "))
                .chain(c.descriptions.iter().cloned());
            for text in texts {
                let described = state_words(lex, &text);
                if described.iter().any(|w| NEGATIONS.contains(&w.as_str())) {
                    continue;
                }
                let described = forms(lex, described);
                let mut exact = 0usize;
                for s in &said_forms {
                    let mut fits_one = false;
                    let mut contradicted = false;
                    for d in &described {
                        let fit = word_fit(lex, s, d);
                        contradicted |= fit < 0.0;
                        fits_one |= fit >= 0.95;
                        best = best.max(fit);
                    }
                    vetoed |= contradicted;
                    // "the cover off" is not "cover on": a said value whose other value the text
                    // has denies it, whatever the other words fit.
                    denied |= contradicted && !fits_one;
                    exact += usize::from(fits_one);
                }
                cover = cover.max(exact as f32 / said_forms.len() as f32);
            }
            let cover = if said_forms.len() > 1 { COVER_WEIGHT * cover } else { 0.0 };
            if denied || (vetoed && best < 0.95) { 0.0 } else { best + cover }
        })
        .collect();
    decide(&scores)
}
