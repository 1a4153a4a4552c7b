//! Choosing which candidate symbols a phrase means: the head word must match the candidate's
//! head concept; modifiers then raise, lower or veto the score.

use std::collections::HashMap;

use super::lexicon::{Lexicon, Modifier, Pos, WordClass, max_typos};
use super::tokens::{Piece, edit_distance, tokens, words_joining};
use super::{RESULT_PREFIX, WHOLE_STATE};
use crate::oracle::{Candidate, Choice, MatchKind};

/// Scores below this are no match.
pub(crate) const THRESHOLD: f32 = 0.5;
/// A skill must be named by a word of its action concept or a synonym: a verb merely in the same
/// WordNet group or one hop up (throw ~ put, 0.75) would make the robot claim skills it lacks.
pub(crate) const ACTION_THRESHOLD: f32 = 0.8;
/// Scores within this of the best tie.
pub(crate) const EPSILON: f32 = 0.03;
/// Weights of a candidate's descriptions, most specific first.
const DESCRIPTION_WEIGHTS: [f32; 3] = [1.0, 0.95, 0.85];
/// Weight of what a description says a thing holds or has ("can *of WD-40*", "unit *with
/// drawers*"): enough to name it when nothing names it better.
const CONTENT_WEIGHT: f32 = 0.65;
/// A phrase word that is one part of a candidate's compound name ("mobile" for "mobile phone")
/// names it this surely, when the word is no household noun of its own.
const PART_OF_NAME: f32 = 0.8;
/// A phrase's head that a candidate's name has among its words, when it names the candidate only
/// as a kind of its head (a hardcover is a book): enough to tell it from another book.
const SAID_IN_NAME: f32 = 0.06;
/// A bare noun fits a class this surely or more (its own head, a synonym, or its kind one step
/// down) names it as surely as any other such class.
const BARE_FIT: f32 = 0.9;
/// Weight of a verb that says what a skill changes (its PDDL effect), below its own name.
const RESULT_HEAD_WEIGHT: f32 = 0.95;
/// At most this many effects of a skill are read.
const MAX_RESULTS: usize = 8;
/// At most this many words of a phrase or description are looked at.
const MAX_PHRASE_WORDS: usize = 16;

/// A word of the person's phrase, looked up once.
#[derive(Debug)]
struct Probe {
    text: String,
    lemma: String,
    known: bool,
    /// A lexicon word an unknown word is probably a typo of.
    corrected: Option<String>,
    ancestors: HashMap<u32, u8>,
    corrected_ancestors: HashMap<u32, u8>,
    modifier: Option<Modifier>,
}

fn probe(lex: &Lexicon, word: &str, pos: Pos, cache: &mut HashMap<String, Option<String>>) -> Probe {
    let lemma = match pos {
        Pos::Verb => lex
            .base_form(word, Pos::Verb)
            .or_else(|| lex.wide_base_form(word, Pos::Verb))
            .unwrap_or_else(|| lex.lemma(word)),
        _ => lex.base_form(word, Pos::Noun).unwrap_or_else(|| lex.lemma(word)),
    };
    let known = lex.is_known_word(word) || lex.entry(&lemma).is_some();
    let corrected =
        if known { None } else { cache.entry(word.to_string()).or_insert_with(|| lex.correct(word)).clone() };
    let ancestors = lex.ancestor_map(&lemma, pos);
    let corrected_ancestors = corrected.as_deref().map(|c| lex.ancestor_map(c, pos)).unwrap_or_default();
    let modifier = lex.modifier(word).or_else(|| lex.modifier(&lemma));
    Probe { text: word.to_string(), lemma, known, corrected, ancestors, corrected_ancestors, modifier }
}

/// A word of a candidate, with the weight of where it came from.
#[derive(Debug, Clone)]
struct Term {
    lemma: String,
    raw: String,
    known: bool,
    weight: f32,
    /// From the symbol or the first description: the candidate's own kind.
    primary: bool,
    /// From what a description says the thing holds or has ("can *of WD-40*").
    content: bool,
    /// The only noun of its name, or a compound the lexicon knows: a kind the lexicon can
    /// compare ("thermos", not the "driver" of "impact driver").
    lone: bool,
    /// A noun before the head of its name ("fabric" of "fabric softener"): it names the thing
    /// only by itself, not by what is a kind of it (a towel is a fabric, not a softener).
    before_head: bool,
    /// A verb of what the skill changes (its effect), matched by [`Lexicon::result_similarity`].
    result: bool,
}

/// What a candidate offers to match against.
#[derive(Debug, Default)]
struct View {
    /// Head concepts (nouns for objects, verbs for actions).
    heads: Vec<Term>,
    /// Every word, for modifier agreement.
    words: Vec<Term>,
    modifiers: Vec<Modifier>,
    /// Action candidates: prepositions and nouns beside the verb (`in` of `place_in`).
    preps: Vec<String>,
    nouns: Vec<String>,
    /// Action candidates: the particles of the symbol's own words (`on` of `turn_on`, `up` of
    /// `hang_up`), and whether the symbol is only a verb with particles.
    particles: Vec<String>,
    only_particles: bool,
    /// Phrasal skills: the verb without its particles (`hang` of `hang_up`).
    base_verb: Option<String>,
    /// Action candidates: the skill's own verb is in no action concept (`glow` of `glow_on`).
    foreign_verb: bool,
    /// Action candidates: the words of what the skill makes true (`on charge` of
    /// `(on_charge ?g)`), content words lemmatised and particles apart.
    results: Vec<(Vec<String>, Vec<String>)>,
    /// Action candidates: whether the skill is a switch that makes a plain state true
    /// (`(shining ?l)`, `(playing ?g)`, and nothing else) or false: a state no particle relates
    /// and no action concept names, which "switch it on" or "turn it off" may mean.
    makes_state: bool,
    ends_state: bool,
    /// Action candidates: the value a skill leaves a two-valued state in, when its one effect is
    /// a state named by such a value (`(lamp_lit_on ?l)` added: `on` true; deleted: `on` false), as
    /// the positive value's word and whether it holds after the skill.
    state_values: Vec<(String, bool)>,
    /// Action candidates: the skill's one effect is a state of the whole thing, named by its
    /// type ([`WHOLE_STATE`]).
    whole_state: bool,
    /// Objects: nouns that make the candidate's own name a subkind (`hair` of "hair brush").
    noun_modifiers: Vec<String>,
}

/// Splits a run-together token into lexicon words (`pickupobject` -> pick up object).
fn segment(lex: &Lexicon, token: &str) -> Vec<String> {
    let n = token.len();
    if !(6..=40).contains(&n) || !token.is_ascii() || lex.is_known_word(token) {
        return vec![token.to_string()];
    }
    let piece_ok = |p: &str| {
        let short = lex.has_class(p, WordClass::Particle) || lex.has_class(p, WordClass::Prep);
        (p.len() >= 3 && lex.entry(p).is_some()) || (short && p.len() >= 2)
    };
    // best[i]: fewest pieces covering token[..i], with the previous cut.
    let mut best: Vec<Option<(usize, usize)>> = vec![None; n + 1];
    best[0] = Some((0, 0));
    for end in 1..=n {
        for start in 0..end {
            let Some((count, _)) = best[start] else {
                continue;
            };
            if piece_ok(&token[start..end]) && best[end].is_none_or(|(c, _)| count + 1 < c) {
                best[end] = Some((count + 1, start));
            }
        }
    }
    match best[n] {
        Some((count, _)) if count <= 3 => {
            let mut pieces = Vec::new();
            let mut end = n;
            while end > 0 {
                let Some((_, start)) = best[end] else { break };
                pieces.push(token[start..end].to_string());
                end = start;
            }
            pieces.reverse();
            pieces
        }
        _ => vec![token.to_string()],
    }
}

/// A verb for an action token: the token, a phrasal verb it runs together (`pickup`), or `None`.
fn verb_of(lex: &Lexicon, token: &str) -> Option<String> {
    if let Some(v) = lex.base_form(token, Pos::Verb) {
        return Some(v);
    }
    (2..token.len().saturating_sub(1)).find_map(|i| {
        let (a, b) = (token.get(..i)?, token.get(i..)?);
        let c = format!("{a}_{b}");
        lex.is_verb(&c).then_some(c)
    })
}

fn term(lex: &Lexicon, w: &str, pos: Pos, weight: f32) -> Term {
    let lemma = lex.base_form(w, pos).unwrap_or_else(|| lex.lemma(w));
    let known = lex.is_known_word(w);
    Term {
        lemma,
        raw: w.to_string(),
        known,
        weight,
        primary: false,
        content: false,
        lone: false,
        before_head: false,
        result: false,
    }
}

/// Joins adjacent words that form a known compound (`coffee mug` -> `coffee_mug`,
/// `pick up` -> `pick_up`).
fn compounds(lex: &Lexicon, ws: Vec<String>, pos: Pos) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < ws.len() {
        let mut joined = None;
        for n in [3usize, 2] {
            if i + n <= ws.len() {
                let mut parts = ws[i..i + n].to_vec();
                if let Some(last) = parts.last_mut() {
                    *last = lex.base_form(last, pos).unwrap_or_else(|| last.clone());
                }
                let c = parts.join("_");
                let first = lex.base_form(&ws[i], pos).unwrap_or_else(|| ws[i].clone());
                let c2 = std::iter::once(first).chain(ws[i + 1..i + n].iter().cloned()).collect::<Vec<_>>().join("_");
                // "put in" stays a verb and a role unless it names an action concept.
                let role = ws[i + n - 1].as_str();
                let role = lex.has_class(role, WordClass::Prep);
                let ok = |c: &str| match pos {
                    Pos::Verb if role => lex.is_action_word(c),
                    Pos::Verb => lex.is_verb(c),
                    _ => lex.is_noun(c),
                };
                // "tool box" is a toolbox, "tooth brush" a toothbrush.
                let closed = c.replace('_', "");
                // "beer glasses": the plural's regular singular, when its base form is a
                // lemma of another sense ("glasses").
                let singular = || {
                    let singulars = if pos == Pos::Noun { lex.regular_singulars(&ws[i + n - 1]) } else { Vec::new() };
                    singulars
                        .into_iter()
                        .flat_map(|s| {
                            let open =
                                ws[i..i + n - 1].iter().cloned().chain(std::iter::once(s.clone())).collect::<Vec<_>>();
                            let closed = open.concat();
                            // "beer glasses" are beer glasses, "tea cups" teacups.
                            let closed = (n == 2 && closed_compound(lex, &closed, &s)).then_some(closed);
                            std::iter::once(open.join("_")).chain(closed)
                        })
                        .find(|c| ok(c))
                };
                if ok(&c) {
                    joined = Some((c, n));
                } else if let Some(c) = singular() {
                    joined = Some((c, n));
                } else if ok(&c2) {
                    joined = Some((c2, n));
                } else if pos == Pos::Noun && n == 2 && ok(&closed) && closed_compound(lex, &closed, &ws[i + 1]) {
                    joined = Some((closed, n));
                }
                if joined.is_some() {
                    break;
                }
            }
        }
        match joined {
            Some((c, n)) => {
                out.push(c);
                i += n;
            }
            None => {
                out.push(ws[i].clone());
                i += 1;
            }
        }
    }
    out
}

/// Whether `closed` ("toolbox") is a kind of its last part (`box`): then "tool box" is one.
fn closed_compound(lex: &Lexicon, closed: &str, last: &str) -> bool {
    let last = lex.base_form(last, Pos::Noun).unwrap_or_else(|| last.to_string());
    last.len() >= 3 && closed.ends_with(&last) && lex.noun_relation(&lex.ancestor_map(&last, Pos::Noun), closed) >= 0.8
}

/// Content words of a text in chunks split at prepositions and breaks; articles and frame words
/// dropped (frame words that are household nouns, like `can`, kept).
fn chunks(lex: &Lexicon, text: &str) -> Vec<Vec<String>> {
    let mut out: Vec<Vec<String>> = vec![Vec::new()];
    let mut count = 0;
    let pieces = words_joining(text, &|w| lex.hyphen_compound(w));
    let mut i = 0;
    while i < pieces.len() {
        if count >= MAX_PHRASE_WORDS {
            break;
        }
        let Piece::Word(w) = &pieces[i] else {
            out.push(Vec::new());
            i += 1;
            continue;
        };
        // Multiword prepositions: "next to", "in front of", "on top of".
        let mut w = w.clone();
        i += 1;
        for n in [2usize, 1] {
            let joined: Option<Vec<&str>> = pieces.get(i..i + n).and_then(|ps| {
                ps.iter().map(|p| if let Piece::Word(x) = p { Some(x.as_str()) } else { None }).collect()
            });
            if let Some(rest) = joined {
                let candidate = format!("{w}_{}", rest.join("_"));
                if lex.has_class(&candidate, WordClass::Prep) {
                    w = candidate;
                    i += n;
                    break;
                }
            }
        }
        count += 1;
        if lex.has_class(&w, WordClass::Det) || lex.has_class(&w, WordClass::Conj) {
            continue;
        }
        let noun_or_verb = lex.entry(&lex.lemma(&w)).is_some_and(|e| !e.nouns.is_empty() || !e.verbs.is_empty());
        if lex.has_class(&w, WordClass::Prep) {
            out.push(vec![]);
            if let Some(c) = out.last_mut() {
                c.push(format!("@{w}"));
            }
            continue;
        }
        if lex.has_class(&w, WordClass::Frame) && !noun_or_verb {
            continue;
        }
        if let Some(c) = out.last_mut() {
            c.push(w);
        }
    }
    out.retain(|c| !c.is_empty());
    out
}

fn is_modifier_only(lex: &Lexicon, w: &str) -> bool {
    lex.is_modifier(w) && !lex.is_noun(&lex.lemma(w))
}

/// Reads a candidate's symbol and descriptions.
fn view(lex: &Lexicon, kind: MatchKind, c: &Candidate) -> View {
    let mut v = View::default();
    let mut sym: Vec<String> = Vec::new();
    // Run-together names split into words (`duskbeam` -> dusk beam), kept whole as well.
    let mut run_together: Vec<String> = Vec::new();
    for t in tokens(&c.symbol).into_iter().take(MAX_PHRASE_WORDS) {
        let pieces = segment(lex, &t);
        if pieces.len() > 1 {
            run_together.push(t);
        }
        sym.extend(pieces);
    }
    if kind == MatchKind::Action {
        let is_particle = |w: &String| lex.has_class(w, WordClass::Particle) || lex.has_class(w, WordClass::Prep);
        v.particles = sym.iter().skip(1).filter(|w| is_particle(w)).cloned().collect();
        v.only_particles = sym.len() > 1 && sym.iter().skip(1).all(is_particle);

        let raw = sym.clone();
        let sym = compounds(lex, sym, Pos::Verb);
        read_action_words(lex, &mut v, &sym, 1.0);
        v.foreign_verb = v.heads.first().is_some_and(|t| lex.concepts(&t.lemma).is_empty());
        // A phrasal skill (`hang_up`) is also named by its verb alone: "hang the towel back on
        // the rail".
        if v.only_particles && sym.len() < raw.len() {
            v.base_verb = raw.first().and_then(|w| lex.base_form(w, Pos::Verb));
        }
        // A skill named by a manner and a result (`pull_shut`, `wipe_dry`) is also named by the
        // result: "close the curtains" is `pull_shut`.
        if let Some(result) = raw.iter().skip(1).find(|w| !is_particle(w) && result_verb(lex, w).is_some())
            && raw.len() == 2
            && let Some(verb) = result_verb(lex, result)
        {
            v.heads.push(Term {
                lemma: verb,
                raw: result.clone(),
                known: true,
                weight: 1.0,
                primary: false,
                content: false,
                lone: false,
                before_head: false,
                result: false,
            });
            let result_lemma = lex.lemma(result);
            v.nouns.retain(|n| *n != result_lemma);
        }
        v.whole_state = c.descriptions.iter().any(|d| d == WHOLE_STATE);
        let results = c.descriptions.iter().filter(|d| *d != WHOLE_STATE);
        for d in results.filter_map(|d| d.strip_prefix(RESULT_PREFIX)).take(MAX_RESULTS) {
            read_result_words(lex, &mut v, d);
        }
        let plain = c.descriptions.iter().filter(|d| !d.starts_with(RESULT_PREFIX));
        for (i, d) in plain.enumerate().take(8) {
            let w = DESCRIPTION_WEIGHTS.get(i).copied().unwrap_or(0.8) * 0.95;
            let ws: Vec<String> = chunks(lex, d).into_iter().flatten().collect();
            let ws = compounds(lex, ws, Pos::Verb);
            read_action_words(lex, &mut v, &ws, w);
        }
        return v;
    }
    let mut sym = compounds(lex, sym, Pos::Noun);
    // Symbols put the modifier last: `bottle_water` is a water bottle.
    if let [a, b] = sym.as_slice() {
        let reversed = format!("{b}_{a}");
        if lex.is_noun(&reversed) {
            sym = vec![reversed];
        }
    }
    read_name_words(lex, &mut v, &sym, 1.0, 0.8, true);
    // "the Duskbeam" for a `duskbeam_torch`: a brand's run-together name said alone names
    // the thing, as a noun before the head would.
    for whole in &run_together {
        let mut t = term(lex, whole, Pos::Noun, 0.8);
        t.before_head = sym.last().is_some_and(|last| !whole.ends_with(last.as_str()));
        v.heads.push(t.clone());
        v.words.push(t);
    }
    for t in &mut v.heads {
        t.primary = true;
    }
    v.noun_modifiers = noun_modifiers(lex, &sym);
    for (i, d) in c.descriptions.iter().enumerate().take(8) {
        let w = DESCRIPTION_WEIGHTS.get(i).copied().unwrap_or(0.8);
        let cs = chunks(lex, d);
        // "pair of glasses": the first chunk names only an amount, the thing is after "of".
        let partitive = cs.first().is_some_and(|c| {
            c.iter().all(|x| lex.has_class(x, WordClass::Partitive)) && cs.get(1).is_some_and(|n| n[0] == "@of")
        });
        for (k, chunk) in cs.into_iter().enumerate() {
            let introduced = chunk.first().and_then(|x| x.strip_prefix('@')).map(str::to_string);
            let chunk: Vec<String> = chunk.into_iter().filter(|x| !x.starts_with('@')).collect();
            let chunk = compounds(lex, chunk, Pos::Noun);
            if k == 0 || (partitive && k == 1) {
                let from = v.heads.len();
                read_object_words(lex, &mut v, &chunk, w, 0.6 * w);
                if i == 0 {
                    for t in &mut v.heads[from..] {
                        t.primary = true;
                    }
                    v.noun_modifiers.extend(noun_modifiers(lex, &chunk));
                }
            } else if matches!(introduced.as_deref(), Some("of" | "with")) {
                // "can of WD-40", "unit with drawers": what it holds or has names it too, weakly.
                let from = v.heads.len();
                read_object_words(lex, &mut v, &chunk, CONTENT_WEIGHT * w, CONTENT_WEIGHT * w);
                for t in &mut v.heads[from..] {
                    t.content = true;
                }
            } else {
                for x in &chunk {
                    v.words.push(term(lex, x, Pos::Noun, 0.6 * w));
                }
            }
        }
    }
    v
}

/// The nouns before the head of a name ("hair" of "hair brush"), which make it a subkind.
fn noun_modifiers(lex: &Lexicon, ws: &[String]) -> Vec<String> {
    let nouns: Vec<&String> = ws
        .iter()
        .filter(|w| lex.modifier(w).is_none() && lex.is_noun(&lex.lemma(w)) && !lex.has_class(w, WordClass::Generic))
        .collect();
    nouns.iter().take(nouns.len().saturating_sub(1)).map(|w| lex.lemma(w)).collect()
}

fn read_object_words(lex: &Lexicon, v: &mut View, ws: &[String], head_w: f32, other_w: f32) {
    read_name_words(lex, v, ws, head_w, other_w, false);
}

fn read_name_words(lex: &Lexicon, v: &mut View, ws: &[String], head_w: f32, other_w: f32, symbol: bool) {
    let nouns: Vec<&String> =
        ws.iter().filter(|w| !is_modifier_only(lex, w) && !lex.has_class(w, WordClass::Position)).collect();
    let non_mod: Vec<&String> = nouns.iter().copied().filter(|w| lex.modifier(w).is_none()).collect();
    // `bench_light`: the last word of a symbol is its head when it is a household noun as well
    // as a modifier (not a colour, which symbols put last: `mug_blue`). Descriptions keep the
    // modifier reading, which ties "the light" between a "ceiling light" and a "reading lamp".
    let noun_last = ws.last().filter(|w| {
        symbol
            && ws.len() > 1
            && nouns.contains(w)
            && lex.is_noun(&lex.lemma(w))
            && lex.modifier(w).is_some_and(|m| !lex.is_colour_dimension(m.dimension))
    });
    let head = noun_last.or(non_mod.last().copied()).or(nouns.last().copied()).or(ws.last());
    let lone = non_mod.len() <= 1;
    for w in ws {
        let is_head = Some(w) == head;
        if !is_head && let Some(m) = lex.modifier(w) {
            v.modifiers.push(m);
        }
        let mut t = term(lex, w, Pos::Noun, if is_head { head_w } else { other_w });
        t.lone = lone;
        t.before_head = !is_head;
        if is_head || nouns.contains(&w) {
            v.heads.push(t.clone());
        }
        v.words.push(t);
    }
}

fn read_action_words(lex: &Lexicon, v: &mut View, ws: &[String], weight: f32) {
    let mut verb_found = false;
    for w in ws {
        let w = w.trim_start_matches('@');
        if !verb_found && let Some(verb) = verb_of(lex, w) {
            v.heads.push(Term {
                lemma: verb,
                raw: w.to_string(),
                known: true,
                weight,
                primary: false,
                content: false,
                lone: false,
                before_head: false,
                result: false,
            });
            verb_found = true;
            continue;
        }
        if lex.has_class(w, WordClass::Prep) || lex.has_class(w, WordClass::Particle) {
            v.preps.push(w.to_string());
        } else if !lex.has_class(w, WordClass::Generic) {
            v.nouns.push(lex.lemma(w));
        }
        v.words.push(term(lex, w, Pos::Noun, weight));
    }
    if !verb_found && let Some(first) = ws.first() {
        v.heads.push(term(lex, first.trim_start_matches('@'), Pos::Verb, weight));
    }
}

/// The verbs that say a skill's result (`inflated` -> inflate, `not locked` -> unlock, `on charge`
/// -> charge): the inflected verbs among the predicate's words, else its last word when it is a
/// verb; for a deleted predicate, the opposite of a state word that has one (`not drawer open`
/// -> close). They name the skill a little less surely than its own name.
fn read_result_words(lex: &Lexicon, v: &mut View, text: &str) {
    let (only, text) = match text.strip_prefix("only ") {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let (deleted, text) = match text.strip_prefix("not ") {
        Some(rest) => (true, rest),
        None => (false, text),
    };
    let ws: Vec<String> = tokens(text).into_iter().take(MAX_PHRASE_WORDS).collect();
    let is_particle = |w: &str| lex.has_class(w, WordClass::Particle) || lex.has_class(w, WordClass::Prep);
    if !deleted {
        let content: Vec<String> = ws.iter().filter(|w| !is_particle(w)).map(|w| lex.lemma(w)).collect();
        let particles: Vec<String> = ws.iter().filter(|w| is_particle(w)).cloned().collect();
        if !content.is_empty() {
            v.results.push((content, particles));
        }
    }
    let plain = only
        && !ws.is_empty()
        && !ws.iter().any(|w| is_particle(w))
        && ws.iter().all(|w| {
            let verb = lex.base_form(w, Pos::Verb).unwrap_or_else(|| w.clone());
            lex.concepts(&verb).is_empty() && lex.modifier(w).is_none_or(|m| lex.opposite_value(m).is_none())
        });
    if plain && deleted {
        v.ends_state = true;
    } else if plain {
        v.makes_state = true;
    }
    // `lamp_lit_on`, `fan_off`: a state named by a value of a two-valued dimension; "switch it
    // off" leaves it off whatever the skill is called.
    if only
        && ws.len() >= 2
        && let Some(last) = ws.last()
        && let Some((positive, negative)) = lex.modifier(last).and_then(|m| lex.contrary(m))
    {
        v.state_values.push((positive.to_string(), negative == deleted));
    }
    let mut verbs: Vec<(String, String)> = Vec::new();
    if deleted {
        for w in &ws {
            let opposite = lex.modifier(w).and_then(|m| lex.opposite_value(m)).map(str::to_string);
            if let Some(o) = opposite
                && let Some(verb) = lex.base_form(&o, Pos::Verb)
            {
                verbs.push((verb, w.clone()));
            }
        }
    } else {
        for w in ws.iter().filter(|w| !is_particle(w)) {
            if let Some(verb) = lex.base_form(w, Pos::Verb).or_else(|| lex.wide_base_form(w, Pos::Verb))
                && verb != *w
            {
                verbs.push((verb, w.clone()));
            }
        }
        if verbs.is_empty()
            && let Some(last) = ws.iter().rev().find(|w| !is_particle(w))
            && let Some(verb) = lex.base_form(last, Pos::Verb).or_else(|| result_verb(lex, last))
        {
            verbs.push((verb, last.clone()));
        }
    }
    for (lemma, raw) in verbs {
        if v.heads.iter().any(|t| t.lemma == lemma) {
            continue;
        }
        v.heads.push(Term {
            lemma,
            raw,
            known: true,
            weight: RESULT_HEAD_WEIGHT,
            primary: false,
            content: false,
            lone: false,
            before_head: false,
            result: true,
        });
    }
}

/// How well a probe word matches a candidate term, before the term's weight.
fn word_score(lex: &Lexicon, p: &Probe, t: &Term, pos: Pos) -> f32 {
    if p.lemma == t.lemma || p.text == t.raw || p.text == t.lemma {
        return 1.0;
    }
    if t.result {
        return lex.result_similarity(&p.lemma, &t.lemma);
    }
    let relation = |anc: &HashMap<u32, u8>, lemma: &str| match pos {
        Pos::Verb => lex.verb_similarity(lemma, &t.lemma),
        _ => lex.noun_relation(anc, &t.lemma),
    };
    let mut best = relation(&p.ancestors, &p.lemma);
    // "the mobile" for a mobile phone, "the Billy" for a Billy bookcase: one part of a compound
    // name, when that word names no household thing of its own.
    if pos == Pos::Noun && t.lemma.contains('_') {
        if t.lemma.rsplit('_').next() == Some(p.lemma.as_str()) {
            // "the rail" for a towel rail: the compound's head, a kind of it.
            best = best.max(0.9);
        } else if !lex.is_noun(&p.lemma) && t.lemma.split('_').any(|x| x == p.lemma) {
            best = best.max(PART_OF_NAME);
        }
    }
    // "the book" for a hymn book, which the lexicon closes into `hymnbook`: the last word of
    // a closed compound that is a kind of that word names it as its head would.
    if pos == Pos::Noun
        && best < 0.9
        && t.raw.len() > p.lemma.len() + 2
        && t.raw.ends_with(p.lemma.as_str())
        && closed_compound(lex, &t.raw, &p.lemma)
    {
        best = 0.9;
    }
    // Typos: only when one side is not a known word, so known different lemmas never match.
    if !p.known || !t.known {
        let n = p.text.chars().count().min(t.raw.chars().count());
        let max = max_typos(n);
        if max > 0 {
            let mut d = edit_distance(&p.text, &t.raw, max).min(edit_distance(&p.text, &t.lemma, max));
            // "swich on" for `switch_on`: the verb of a phrasal skill.
            if pos == Pos::Verb
                && let Some((verb, _)) = t.lemma.split_once('_')
            {
                d = d.min(edit_distance(&p.text, verb, max));
            }
            if d <= max {
                best = best.max(0.85 - 0.07 * (d as f32 - 1.0));
            }
        }
    }
    if let Some(c) = &p.corrected {
        if *c == t.lemma {
            best = best.max(0.85);
        } else {
            best = best.max(0.9 * relation(&p.corrected_ancestors, c));
        }
    }
    best
}

/// The phrase of an object: head word and modifiers.
#[derive(Debug)]
struct ObjectPhrase {
    head: Option<Probe>,
    modifiers: Vec<Probe>,
    /// How many of the modifiers come before the head ("toilet" of "toilet brush"); the others
    /// are from its prepositional phrases ("under the sink").
    before_head: usize,
}

fn object_phrase(lex: &Lexicon, phrase: &str, cache: &mut HashMap<String, Option<String>>) -> ObjectPhrase {
    let cs = chunks(lex, phrase);
    let mut head = None;
    let mut modifiers = Vec::new();
    let mut before_head = 0;
    for (k, chunk) in cs.into_iter().enumerate() {
        let chunk: Vec<String> = chunk.into_iter().filter(|x| !x.starts_with('@')).collect();
        let chunk = compounds(lex, chunk, Pos::Noun);
        let mut ws: Vec<&String> = chunk.iter().collect();
        if k == 0
            && head.is_none()
            && let Some(last) = ws.last().copied()
        {
            let generic = lex.has_class(last, WordClass::Generic);
            let position = lex.has_class(last, WordClass::Position);
            let number = last.chars().all(|c| c.is_ascii_digit()) || lex.has_class(last, WordClass::Number);
            if number && let Some(at) = ws.iter().rposition(|x| !x.chars().all(|c| c.is_ascii_digit())) {
                // "WD 40": the name is before the number.
                head = Some(probe(lex, ws[at], Pos::Noun, cache));
                ws.remove(at);
            } else if generic || position || is_modifier_only(lex, last) {
                if generic {
                    ws.pop();
                }
            } else {
                head = Some(probe(lex, last, Pos::Noun, cache));
                ws.pop();
            }
        }
        for w in ws {
            if !lex.has_class(w, WordClass::Generic) {
                modifiers.push(probe(lex, w, Pos::Adjective, cache));
            }
        }
        if k == 0 {
            before_head = modifiers.len();
        }
    }
    ObjectPhrase { head, modifiers, before_head }
}

fn score_object(lex: &Lexicon, p: &ObjectPhrase, v: &View) -> f32 {
    // How well the head names the candidate's own kind: 0.95 and more for the kind itself, less
    // for a subkind of what was said.
    let mut head_exact = 0.0f32;
    // Whether the head is said in the candidate's own words (its lemma, or the head of a
    // compound name: "net" of `fishing_net`), not only related to one of them through WordNet.
    let head_said = || p.head.as_ref().is_some_and(|h| head_said_in(lex, h, v));
    // "the board game" for a type `boardgame`, "the wall box" for a `wallbox`: the phrase's
    // words run together are a head word of the candidate.
    let run_together = p.before_head > 0
        && p.head.as_ref().is_some_and(|h| {
            let closed: String =
                p.modifiers[..p.before_head].iter().map(|m| m.text.as_str()).chain([h.text.as_str()]).collect();
            v.heads.iter().any(|t| !t.before_head && !t.content && t.raw == closed)
        });
    let mut score = match &p.head {
        Some(h) => {
            // A candidate whose own kind is a known, different noun (a thermos, for "mug") is
            // not rescued by a general type among its descriptions ("container").
            let mut own_known = false;
            let mut own_best = 0.0f32;
            let mut best = 0.0f32;
            let mut best_content = 0.0f32;
            // The phrase's noun is the very head of a name, a description or the type (the
            // scene says the thing is one), not a more general type that rescues it.
            let mut said_kind = 0.0f32;
            // "a tin", "the scissors": a bare noun names alike every class whose name, a
            // description or the type it heads, or that is a kind of it one step down
            // (wellington boots for "boots"), wherever the word came from.
            // So does a phrase all of whose words before the head are the candidate's own
            // ("the board game" for a type `boardgame` and for a "scrabble board game").
            let all_said = p.before_head == p.modifiers.len()
                && p.modifiers
                    .iter()
                    .all(|m| m.modifier.is_none() && v.words.iter().any(|t| t.lemma == m.lemma || t.raw == m.text));
            let bare = p.modifiers.is_empty() || all_said;
            for t in &v.heads {
                let s = word_score(lex, h, t, Pos::Noun);
                let s = if t.before_head && s < 0.85 { 0.0 } else { s };
                if t.primary {
                    // The head of its own name, a noun of either layer ("guitar" of "acoustic
                    // guitar", "ukulele"): a tambourine is an instrument but not this one.
                    own_known |= (t.lone || !t.before_head) && lex.is_any_noun(&t.lemma);
                    own_best = own_best.max(s);
                }
                let head_fit = !t.content && !t.before_head;
                // A kind one step down only when its noun has that one sense (`shears`,
                // `wellington_boot`; a `cage` may be a hockey net).
                let one_sense = || lex.entry(&t.lemma).is_some_and(|e| e.nouns.len() + e.wide_nouns.len() == 1);
                let fits = s >= 0.95 || (s >= BARE_FIT && one_sense());
                let weighted = if bare && head_fit && fits { 1.0 } else { s * t.weight };
                if t.content {
                    best_content = best_content.max(weighted);
                } else {
                    best = best.max(weighted);
                }
                if head_fit && s >= 0.95 {
                    said_kind = said_kind.max(weighted);
                }
                if t.primary && s * t.weight > head_exact {
                    head_exact = s * t.weight;
                }
            }
            // What the thing holds or has ("drawers") is specific: no general type rescued it.
            let named = if own_known && own_best < THRESHOLD { said_kind } else { best };
            // "the hardcover" of a "blue hardcover book" beside a "red paperback book": a subkind
            // of the head said in the very words of one candidate's name names that one.
            let said = named < 0.95
                && h.modifier.is_none()
                && v.words.iter().any(|t| t.before_head && (t.lemma == h.lemma || t.raw == h.text));
            let score = named.max(best_content) + if said && named >= THRESHOLD { SAID_IN_NAME } else { 0.0 };
            if run_together { score.max(1.0) } else { score }
        }
        None => 0.6,
    };
    if score < THRESHOLD {
        return 0.0;
    }
    // Without a head noun ("the green one") only agreeing modifiers can make a match; a phrase
    // none of whose words fits the candidate must not match every candidate alike.
    let mut agreed = p.head.is_some();
    for (i, m) in p.modifiers.iter().enumerate() {
        if let Some(pm) = m.modifier {
            let same_dim: Vec<&Modifier> = v.modifiers.iter().filter(|cm| cm.dimension == pm.dimension).collect();
            if same_dim.is_empty() {
                let present = v.words.iter().any(|t| t.lemma == m.lemma);
                agreed |= present;
                score += if present { 0.08 } else { -0.04 };
            } else if same_dim.iter().any(|cm| cm.value == pm.value) {
                let exact = v.words.iter().any(|t| t.raw == m.text || t.lemma == m.lemma);
                agreed = true;
                score += if exact { 0.12 } else { 0.1 };
            } else if lex.is_colour_dimension(pm.dimension) {
                return 0.0;
            } else {
                score -= 0.3;
            }
        } else {
            let mut best = v.words.iter().map(|t| word_score(lex, m, t, Pos::Noun)).fold(0.0, f32::max);
            if run_together && i < p.before_head {
                best = 1.0;
            }
            // "the herb seedling" for a basil seedling: a noun before the head that is the
            // candidate's own such noun or a kind one step above it (basil is a herb).
            if best < 0.5
                && i < p.before_head
                && p.head.is_some()
                && lex.is_noun(&m.lemma)
                && !v.noun_modifiers.is_empty()
            {
                let above = lex.ancestor_map(&m.lemma, Pos::Noun);
                let kind = v.noun_modifiers.iter().map(|n| lex.noun_relation(&above, n)).fold(0.0f32, f32::max);
                if kind >= 0.9 {
                    best = kind;
                }
            }
            // "the toilet brush" is not the hair brush nor the toothbrush: a noun that makes
            // the phrase a subkind, when the candidate is another subkind of the same head.
            // An adjective as well ("spare", "crystal") may only say how the thing is.
            let subkind = i < p.before_head
                && p.head.is_some()
                && best < 0.5
                && lex.is_noun(&m.lemma)
                && !lex.is_adjective(&m.text)
                && lex.modifier(&m.text).is_none();
            if subkind && (head_exact < 0.95 || !v.noun_modifiers.is_empty()) {
                return 0.0;
            }
            // "the foam roller" is not a machine, "the Giffin grip" not a bag: a word before the
            // head that names nothing of the candidate (a name, a material, another thing) makes
            // the phrase a kind of its own, which a head related to the candidate only through
            // WordNet (another sense, a hypernym) does not reach. A head said in the candidate's
            // words keeps it ("my gel cushion" is the pressure cushion).
            let in_compound = || v.words.iter().any(|t| t.lemma.split('_').any(|x| x == m.lemma || x == m.text));
            if i < p.before_head && best < 0.5 && names_a_kind(lex, m) && !in_compound() && !head_said() {
                return 0.0;
            }
            agreed |= best >= 0.85;
            score += if best >= 0.85 { 0.1 } else { -0.04 };
        }
    }
    if agreed { score } else { 0.0 }
}

/// Whether the phrase's head is one of the candidate's own head words: the same lemma or text,
/// the head of a compound name (`fishing_net` for "net"), or a word of its run-together name; an
/// unknown head (a typo, a brand) counts as said, as word scores already weigh it.
fn head_said_in(lex: &Lexicon, h: &Probe, v: &View) -> bool {
    if !h.known || h.corrected.is_some() {
        return true;
    }
    // "the telly" for a television, "the loo" for a toilet: a main sense of the head is the
    // candidate's own head's (an alias, a plain synonym), not a rare one ("grip" for a bag).
    if v.heads.iter().any(|t| !t.before_head && !t.content && lex.main_sense_is(&h.lemma, &t.lemma)) {
        return true;
    }
    let said = |t: &Term| {
        t.lemma == h.lemma
            || t.raw == h.text
            || t.lemma.rsplit('_').next() == Some(h.lemma.as_str())
            || lex.lemma(&t.raw) == h.lemma
    };
    // A word before the head of a name counts when it is a kind of that head ("LP" of "vinyl LP
    // record"), not when it only says what the thing is for ("board" of "board game").
    v.heads.iter().any(|t| {
        said(t)
            && (!t.before_head
                || v.heads.iter().any(|o| !o.before_head && word_score(lex, h, o, Pos::Noun) >= THRESHOLD))
    })
}

/// Whether a word before the head says what kind of thing it is (a noun, a name, an unknown
/// word), not how it is (an adjective, a colour, a state, a number).
fn names_a_kind(lex: &Lexicon, m: &Probe) -> bool {
    m.modifier.is_none()
        && !lex.is_adjective(&m.text)
        && !lex.is_adjective(&m.lemma)
        && !lex.has_class(&m.text, WordClass::Number)
        && !m.text.chars().any(|c| c.is_ascii_digit())
}

/// The verb a result word names: `shut` -> shut, `open` -> open, `dry` -> dry; a state word
/// must also be a verb of the lexicon.
fn result_verb(lex: &Lexicon, w: &str) -> Option<String> {
    (lex.is_modifier(w) || lex.is_verb(w)).then(|| lex.base_form(w, Pos::Verb)).flatten()
}

/// One reading of an action phrase: a verb (alone, with a particle it forms a phrasal verb with,
/// or the verb's result), and the particles and nouns left beside it.
#[derive(Debug)]
struct ActionReading {
    head: Probe,
    weight: f32,
    preps: Vec<String>,
    nouns: Vec<String>,
}

/// The readings of an action phrase, and its particles: "hang back up" is `hang` with `back up`,
/// `hang_up` with `back`, and `hang_back` with `up`; "prop open" is `prop`, or `open` (its result)
/// a little less.
fn action_phrase(
    lex: &Lexicon,
    phrase: &str,
    cache: &mut HashMap<String, Option<String>>,
) -> (Vec<ActionReading>, Vec<String>) {
    let ws: Vec<String> = chunks(lex, phrase).into_iter().flatten().collect();
    let ws: Vec<String> = ws.into_iter().map(|w| w.trim_start_matches('@').to_string()).collect();
    let is_prep = |w: &str| lex.has_class(w, WordClass::Prep) || lex.has_class(w, WordClass::Particle);
    let Some(at) = ws.iter().position(|w| !is_prep(w)) else {
        return (Vec::new(), Vec::new());
    };
    let verb = &ws[at];
    let rest: Vec<&String> = ws.iter().skip(at + 1).collect();
    let preps: Vec<String> = rest.iter().filter(|w| is_prep(w)).map(|w| (*w).clone()).collect();
    let nouns: Vec<String> = rest.iter().filter(|w| !is_prep(w)).map(|w| lex.lemma(w)).collect();
    let mut readings = vec![ActionReading {
        head: probe(lex, verb, Pos::Verb, cache),
        weight: 1.0,
        preps: preps.clone(),
        nouns: nouns.clone(),
    }];
    let lemma = lex.base_form(verb, Pos::Verb).unwrap_or_else(|| verb.clone());
    for p in &preps {
        let compound = format!("{lemma}_{p}");
        if lex.is_any_verb(&compound) {
            let others: Vec<String> = preps.iter().filter(|x| *x != p).cloned().collect();
            readings.push(ActionReading {
                head: probe(lex, &compound, Pos::Verb, cache),
                weight: 1.0,
                preps: others,
                nouns: nouns.clone(),
            });
        }
    }
    // "Undo the lock", "undo the zip": the verb that reverses the noun's own verb (`unlock`,
    // `unzip`), when the lexicon has it; the noun is then no result of its own.
    let mut reversed: Vec<usize> = Vec::new();
    if lemma == "undo" {
        for (i, n) in rest.iter().filter(|w| !is_prep(w)).enumerate() {
            let un = format!("un{}", lex.lemma(n));
            if lex.is_any_verb(&un) {
                let others: Vec<String> =
                    nouns.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, x)| x.clone()).collect();
                readings.push(ActionReading {
                    head: probe(lex, &un, Pos::Verb, cache),
                    weight: 1.0,
                    preps: preps.clone(),
                    nouns: others,
                });
                reversed.push(i);
            }
        }
    }
    for (i, n) in rest.iter().filter(|w| !is_prep(w)).enumerate() {
        if reversed.contains(&i) {
            continue;
        }
        if let Some(result) = result_verb(lex, n) {
            let others: Vec<String> =
                nouns.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, x)| x.clone()).collect();
            readings.push(ActionReading {
                head: probe(lex, &result, Pos::Verb, cache),
                weight: RESULT_WEIGHT,
                preps: preps.clone(),
                nouns: others,
            });
        }
    }
    (readings, preps)
}

/// A skill's particle said in the phrase raises its score; another particle said instead lowers it.
const PARTICLE_SAID: f32 = 0.03;
const PARTICLE_MISSING: f32 = 0.05;
/// The verb of a phrasal skill alone names the skill this surely.
const BASE_VERB_WEIGHT: f32 = 0.88;
/// A verb's result ("prop it *open*") names the action a little less surely than the verb.
const RESULT_WEIGHT: f32 = 0.95;
/// Skills within this of the best action are all offered: the pipeline keeps those that apply
/// to the objects named ("open the curtains" may be `open` or `pull_open`).
const ACTION_MARGIN: f32 = 0.09;
/// Only skills named this surely are offered beside the best (a concept's member or better).
const NEAR_FLOOR: f32 = 0.86;
/// A skill's result said in so many words names it like its own name with its particle.
const RESULT_SAID_SCORE: f32 = 1.1;
/// A skill no word names is chosen by meaning alone from this similarity, when the next skill
/// is this much further.
const LOOSE_THRESHOLD: f32 = 0.7;
const LOOSE_MARGIN: f32 = 0.05;
/// How near a phrasal verb of switching on or off ("turn it on") is to a skill that makes a
/// plain state true or false.
const STATE_GUESS: f32 = 0.72;
/// A choice by meaning alone is reported with its similarity times this: a guess.
const GUESS_FACTOR: f32 = 0.4;
/// A preposition of the skill's name said in the phrase ("put it *in*" for `place_in`).
const PREP_SAID: f32 = 0.1;

/// The best score of a phrase's readings for a skill; when no reading names the skill, a verb
/// of manner no action concept lists (a kind of putting or moving) with exactly the skill's
/// particles ("pop the heater on" for `switch_on`) is as good as the threshold.
fn score_readings(lex: &Lexicon, all: &[ActionReading], particles: &[String], v: &View) -> ActionScore {
    // "switch the torch on" is the phrasal verb `switch_on`, not the verb `switch` (to exchange)
    // of a skill named by a verb and its own object (`swap_cell`): when the phrase's verb and
    // an on/off particle make a phrasal verb of the lexicon, the verb alone does not name a
    // skill whose own object the phrase does not say.
    let switched = |r: &ActionReading| {
        r.head
            .lemma
            .rsplit_once('_')
            .is_some_and(|(_, p)| lex.is_contrary_value(p) && !v.particles.iter().any(|x| x == p))
    };
    let own_object_unsaid = !v.nouns.is_empty() && all.iter().all(|r| !v.nouns.iter().any(|n| r.nouns.contains(n)));
    let bare_dropped = own_object_unsaid && all.len() > 1 && all.iter().skip(1).any(switched);
    let readings: Vec<&ActionReading> =
        all.iter().enumerate().filter(|(i, _)| !(bare_dropped && *i == 0)).map(|(_, r)| r).collect();
    let readings = readings.as_slice();
    let best = readings
        .iter()
        .map(|r| r.weight * score_action(lex, &r.head, &r.preps, &r.nouns, v, true))
        .fold(0.0f32, f32::max);
    // The particles of the skill's phrasal verb (those beside it are scored by `score_action`).
    let mut mine: Vec<&str> =
        v.particles.iter().filter(|p| !v.preps.contains(p)).map(|p| same_preposition(p)).collect();
    let mut said: Vec<&str> = particles.iter().map(|p| same_preposition(p)).collect();
    mine.sort_unstable();
    said.sort_unstable();
    said.dedup();
    let agreement = match (mine.is_empty(), said.is_empty()) {
        (false, false) => Some(mine.iter().all(|p| said.contains(p))),
        _ => None,
    };
    let mut phrasal = 0.0f32;
    if let Some(base) = &v.base_verb {
        // The verb of a phrasal skill with the skill's particles is the skill ("get it out of the
        // box" is `take_out`); without them, less surely.
        let all_said = mine.iter().all(|p| said.contains(p));
        let weight = if all_said { 1.0 } else { BASE_VERB_WEIGHT };
        for r in readings {
            let s = if r.head.lemma == *base { 1.0 } else { lex.verb_similarity(&r.head.lemma, base) };
            if s >= ACTION_THRESHOLD {
                let said_bonus = if all_said { PARTICLE_SAID } else { 0.0 };
                phrasal = phrasal.max(s * weight * r.weight + said_bonus);
            }
        }
    }
    // The skill's result said in so many words ("put the phone *on charge*" for a skill that
    // makes `(on_charge ?g)`): as sure as its own name with its particle.
    // Its particles too ("*on* charge"), or the noun alone ("put charge"), a little less.
    // Not a result with no particle, named by a verb of its own ("*cut* the tape" is not
    // `tape_up`, which makes `(taped ?c)`): only a light verb or one of putting says it so.
    let light = |r: &ActionReading| {
        let verb = r.head.lemma.as_str();
        lex.has_class(verb, WordClass::Light) || lex.has_class(verb, WordClass::Placing)
    };
    let result_said = readings
        .first()
        .map(|r| {
            v.results
                .iter()
                .filter(|(content, parts)| {
                    content.iter().all(|c| r.nouns.contains(c)) && (!parts.is_empty() || light(r))
                })
                .map(|(_, parts)| {
                    let all = parts.iter().all(|p| said.contains(&same_preposition(p)));
                    // "Take the cushion *off*" is not `replace_cushion`, which makes `(cushion_on
                    // ?l)`: the opposite particle said.
                    let denied = parts.iter().any(|p| {
                        opposite_particle(lex, same_preposition(p)).is_some_and(|o| said.contains(&o.as_str()))
                    });
                    if denied {
                        0.0
                    } else if all {
                        RESULT_SAID_SCORE
                    } else {
                        RESULT_SAID_SCORE - PREP_SAID
                    }
                })
                .fold(0.0f32, f32::max)
        })
        .unwrap_or(0.0);
    let best = best.max(result_said);
    // How surely the skill's own name or description (not only its result) names it.
    let own = readings
        .iter()
        .map(|r| r.weight * score_action(lex, &r.head, &r.preps, &r.nouns, v, false))
        .fold(phrasal, f32::max)
        .max(result_said);
    let scored = |score: f32| ActionScore { score, agreement, loose: 0.0, own: own.min(score) };
    if best >= ACTION_THRESHOLD {
        // The skill's own particles said, or others said instead: "take it out" is `take_out`
        // rather than `pick_up`.
        let particles: f32 = mine
            .iter()
            .map(|p| {
                if said.contains(p) {
                    PARTICLE_SAID
                } else if said.is_empty() {
                    0.0
                } else {
                    -PARTICLE_MISSING
                }
            })
            .sum();
        return scored((best + particles).max(phrasal));
    }
    if phrasal >= ACTION_THRESHOLD {
        return scored(phrasal);
    }
    let manner = readings
        .first()
        .is_some_and(|r| lex.concepts(&r.head.lemma).is_empty() && lex.is_manner_of_action(&r.head.lemma));
    // A skill named by a verb of the room's own and a state particle (`glow_on`, `lamp_off`):
    // any verb with exactly that particle ("switch the night light on", "put the lamp on").
    let own: Vec<&str> = v.particles.iter().map(|p| same_preposition(p)).collect();
    let phrasal_said = readings.iter().any(|r| own.iter().all(|p| r.head.lemma.ends_with(&format!("_{p}"))));
    let state = v.foreign_verb
        && v.only_particles
        && !own.is_empty()
        && phrasal_said
        && own.iter().all(|p| lex.is_contrary_value(p) && said.contains(p));
    // "Switch the lamp off" for `lamp_down`, whose one effect deletes `(lamp_lit_on ?l)`: the
    // particle says the value the skill leaves the state in.
    // Only a particle of a phrasal verb ("switch off", "put on"), not a preposition of the
    // object ("write *on* the notepad").
    let value_said = said.iter().any(|p| {
        readings.iter().any(|r| r.head.lemma.ends_with(&format!("_{p}")))
            && lex.modifier(p).and_then(|m| lex.contrary(m)).is_some_and(|(positive, negative)| {
                v.state_values.iter().any(|(value, holds)| value == positive && *holds != negative)
            })
    });
    let state = state || value_said;
    let by_particle = state || (manner && v.only_particles && !mine.is_empty() && mine == said);
    // "Switch the strip light on" for `illuminate`, which makes `(shining ?l)`: a guess.
    let state_said = readings.iter().any(|r| {
        r.head.lemma.rsplit_once('_').is_some_and(|(_, p)| match p {
            "on" => v.makes_state && !v.ends_state,
            "off" => v.ends_state && !v.makes_state,
            _ => false,
        })
    });
    // A particle of the skill's own that is no value of on and off (`lantern_up`) does not
    // keep "turn it on" from meaning it.
    let no_switch_particle = v.particles.iter().all(|p| !matches!(same_preposition(p), "on" | "off"));
    let guess = if state_said && no_switch_particle { STATE_GUESS } else { 0.0 };
    // "Switch the printer on" for `printer_power_on`, whose one effect makes `(printer_on ?r)`
    // true: the value said is the state the skill leaves, surer than a verb that only a concept
    // relates (`start_print` for "switch on").
    let sure = if value_said && v.whole_state { VALUE_SAID_SCORE } else { ACTION_THRESHOLD };
    ActionScore {
        score: if by_particle { sure } else { 0.0 },
        agreement,
        loose: loose(lex, all, v).max(guess),
        own: if state { sure } else { 0.0 },
    }
}

/// A phrasal verb of switching whose particle is the value a skill's one state of the whole
/// thing is left in ("switch it *on*" for `(printer_on ?r)` made true) names the skill this
/// surely: above an action concept's member (0.92).
const VALUE_SAID_SCORE: f32 = 0.95;

/// The particle that says the other way: "off" of "on" (a two-valued dimension of the lexicon),
/// "down" of "up", "out" of "in".
fn opposite_particle(lex: &Lexicon, p: &str) -> Option<String> {
    if let Some(o) = lex.modifier(p).and_then(|m| lex.opposite_value(m)) {
        return Some(o.to_string());
    }
    [("up", "down"), ("in", "out")]
        .iter()
        .find_map(|&(a, b)| if a == p { Some(b) } else { (b == p).then_some(a) })
        .map(str::to_string)
}

/// A skill's score for a phrase, and whether the phrase said the particles of the skill's
/// phrasal verb (`None` when one of the two has none).
#[derive(Debug, Clone, Copy)]
struct ActionScore {
    score: f32,
    agreement: Option<bool>,
    /// When nothing names the skill: how near the phrase's verb is to the skill's own verb or
    /// result by meaning alone (a verb group, one hop of hypernymy: "open" for `unlatch`).
    loose: f32,
    /// How surely the skill's own name names it, not only what it changes.
    own: f32,
}

/// The best head similarity of a phrase's readings to a skill's verbs, for the skill that no
/// word names: used only when it is clearly the nearest of the skills offered.
fn loose(lex: &Lexicon, readings: &[ActionReading], v: &View) -> f32 {
    readings
        .iter()
        .flat_map(|r| {
            v.heads.iter().map(move |t| {
                let s = if t.result || r.head.lemma == t.lemma {
                    word_score(lex, &r.head, t, Pos::Verb)
                } else {
                    lex.common_verb_similarity(&r.head.lemma, &t.lemma)
                };
                r.weight * s * t.weight
            })
        })
        .fold(0.0f32, f32::max)
}

fn score_action(lex: &Lexicon, head: &Probe, preps: &[String], nouns: &[String], v: &View, results: bool) -> f32 {
    let mut score = v
        .heads
        .iter()
        .filter(|t| results || !t.result)
        .map(|t| word_score(lex, head, t, Pos::Verb) * t.weight)
        .fold(0.0, f32::max);
    if score < ACTION_THRESHOLD {
        return 0.0;
    }
    let same = same_preposition;
    let preps: Vec<&str> = preps.iter().map(|p| same(p)).collect();
    for p in &v.preps {
        if preps.contains(&same(p)) {
            score += PREP_SAID;
        } else if !preps.is_empty() {
            score -= 0.1;
        }
    }
    for n in &v.nouns {
        if nouns.contains(n) {
            score += 0.05;
        } else {
            score -= 0.02;
        }
    }
    for n in nouns {
        if !v.nouns.contains(n) && !v.words.iter().any(|t| &t.lemma == n) {
            score -= 0.01;
        }
    }
    score
}

/// "into" is "in" and "onto" is "on" for a skill's name (place_in, put_on).
fn same_preposition(p: &str) -> &str {
    match p {
        "into" | "inside" | "inside_of" => "in",
        "onto" | "on_top_of" => "on",
        "out_of" | "off_of" => "out",
        other => other,
    }
}

/// Candidate analyses remembered across calls: a robot offers the same classes and skills to
/// every query, so each is read once.
#[derive(Debug, Default)]
pub(crate) struct ViewCache {
    views: HashMap<(MatchKind, String, Vec<String>), View>,
}

/// How many candidate analyses a cache keeps before it starts over.
const MAX_VIEWS: usize = 4096;

impl ViewCache {
    fn get(&mut self, lex: &Lexicon, kind: MatchKind, c: &Candidate) -> &View {
        if self.views.len() >= MAX_VIEWS {
            self.views.clear();
        }
        self.views.entry((kind, c.symbol.clone(), c.descriptions.clone())).or_insert_with(|| view(lex, kind, c))
    }
}

/// Chooses which candidates `phrase` means.
pub(crate) fn choose(
    lex: &Lexicon,
    kind: MatchKind,
    phrase: &str,
    candidates: &[Candidate],
    cache: &mut HashMap<String, Option<String>>,
    views: &mut ViewCache,
) -> Choice {
    let mut scores: Vec<f32> = Vec::with_capacity(candidates.len());
    if kind == MatchKind::Action {
        let (readings, particles) = action_phrase(lex, phrase, cache);
        if readings.is_empty() {
            return Choice::NoMatch;
        }
        let scored: Vec<ActionScore> =
            candidates.iter().map(|c| score_readings(lex, &readings, &particles, views.get(lex, kind, c))).collect();
        return decide_action(&scored);
    } else {
        let p = object_phrase(lex, phrase, cache);
        if p.head.is_none() && p.modifiers.is_empty() {
            return Choice::NoMatch;
        }
        for c in candidates {
            scores.push(score_object(lex, &p, views.get(lex, kind, c)));
        }
        // "the cabinet doors", "the dresser handle": a part that names no candidate of its
        // own stands for the whole the noun before it names.
        if matches!(decide(&scores), Choice::NoMatch)
            && let Some(whole) = whole_of_part(lex, &p, cache)
        {
            scores = candidates.iter().map(|c| score_object(lex, &whole, views.get(lex, kind, c))).collect();
        }
        // "the drawers", "the glasses": a plural whose base form is a lemma of another sense
        // (underwear, spectacles) that names no candidate names what its regular singular does.
        if matches!(decide(&scores), Choice::NoMatch)
            && let Some(singular) = regular_singular_head(lex, &p, cache)
        {
            scores = candidates.iter().map(|c| score_object(lex, &singular, views.get(lex, kind, c))).collect();
        }
    }
    decide(&scores)
}

/// The phrase with its head read as the regular singular of a plural that is a lemma of its own
/// ("drawers" as "drawer"), when that singular is a household noun; the other words as they were.
fn regular_singular_head(
    lex: &Lexicon,
    p: &ObjectPhrase,
    cache: &mut HashMap<String, Option<String>>,
) -> Option<ObjectPhrase> {
    let head = p.head.as_ref()?;
    if head.lemma != head.text {
        return None;
    }
    let singular = lex.regular_singulars(&head.text).into_iter().find(|s| *s != head.lemma && lex.is_noun(s))?;
    let modifiers = p.modifiers.iter().map(|m| probe(lex, &m.text, Pos::Adjective, cache)).collect();
    Some(ObjectPhrase { head: Some(probe(lex, &singular, Pos::Noun, cache)), modifiers, before_head: p.before_head })
}

/// The phrase of the whole a part belongs to: the noun before a part word (`part` in the
/// lexicon) that heads the phrase, with the other words as they were.
fn whole_of_part(lex: &Lexicon, p: &ObjectPhrase, cache: &mut HashMap<String, Option<String>>) -> Option<ObjectPhrase> {
    let head = p.head.as_ref()?;
    if !(lex.has_class(&head.lemma, WordClass::Part) || lex.has_class(&head.text, WordClass::Part)) {
        return None;
    }
    let at = p.before_head.checked_sub(1)?;
    let noun = p.modifiers.get(at)?;
    if noun.modifier.is_some() || (noun.known && !lex.is_noun(&noun.lemma)) {
        return None;
    }
    let mut modifiers: Vec<Probe> = Vec::new();
    let mut whole = None;
    for (i, m) in p.modifiers.iter().enumerate() {
        if i == at {
            whole = Some(probe(lex, &m.text, Pos::Noun, cache));
        } else {
            modifiers.push(probe(lex, &m.text, Pos::Adjective, cache));
        }
    }
    Some(ObjectPhrase { head: whole, modifiers, before_head: at })
}

/// The best skill, and every skill close to it; when the best one's particles were said
/// ("take it *out*" for `take_out`), not those whose own particles were not (`pick_up`).
fn decide_action(scored: &[ActionScore]) -> Choice {
    let mut scores: Vec<f32> = scored.iter().map(|s| s.score).collect();
    let best = scores.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    // A skill named by its own words goes before those that only make what the verb says
    // (`grasp` before `take_out`, which also leaves the thing grasped).
    if scored.iter().any(|s| s.own >= ACTION_THRESHOLD && s.own >= best - ACTION_MARGIN) {
        for (score, s) in scores.iter_mut().zip(scored) {
            *score = if s.own >= ACTION_THRESHOLD { s.own } else { 0.0 };
        }
    }
    let best = scores.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    if best.is_nan() || best < ACTION_THRESHOLD {
        // No skill is named: the one clearly nearest by meaning, if any.
        let mut order: Vec<usize> = (0..scored.len()).collect();
        order.sort_by(|&a, &b| scored[b].loose.total_cmp(&scored[a].loose));
        return match order.as_slice() {
            [first, rest @ ..]
                if scored[*first].loose >= LOOSE_THRESHOLD
                    && rest.first().is_none_or(|s| scored[*s].loose + LOOSE_MARGIN <= scored[*first].loose) =>
            {
                // Below the pipeline's confidence of a guess (0.4).
                Choice::One { index: *first, confidence: scored[*first].loose * GUESS_FACTOR }
            }
            _ => Choice::NoMatch,
        };
    }
    let said = scored.iter().any(|s| s.score >= best - ACTION_MARGIN && s.agreement == Some(true));
    let near: Vec<usize> = (0..scores.len())
        .filter(|&i| scores[i] >= NEAR_FLOOR && scores[i] >= best - ACTION_MARGIN)
        .filter(|&i| !(said && scored[i].agreement == Some(false)))
        .collect();
    match near.as_slice() {
        [_, _, ..] => Choice::Several(near),
        [one] if scores[*one] < best => {
            let mut kept = vec![0.0; scores.len()];
            kept[*one] = scores[*one];
            decide(&kept)
        }
        _ => decide(&scores),
    }
}

/// One clear best, a tie, or nothing above the threshold.
pub(crate) fn decide(scores: &[f32]) -> Choice {
    let best = scores.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    if best.is_nan() || best < THRESHOLD {
        return Choice::NoMatch;
    }
    let top: Vec<usize> = (0..scores.len()).filter(|&i| scores[i] >= best - EPSILON).collect();
    if top.len() > 1 {
        return Choice::Several(top);
    }
    let second = scores
        .iter()
        .enumerate()
        .filter(|(i, _)| Some(i) != top.first())
        .map(|(_, s)| *s)
        .fold(0.0f32, f32::max)
        .max(0.0);
    let margin = (best - second).clamp(0.0, 1.0);
    let confidence = best.min(1.0) * (0.6 + 0.4 * (margin / 0.3).min(1.0));
    match top.first() {
        Some(&index) => Choice::One { index, confidence: confidence.clamp(0.0, 1.0) },
        None => Choice::NoMatch,
    }
}
