//! The embedded lexicon: WordNet-derived synsets, morphology and hand-written household data,
//! parsed once from the text in `assets/lexicon/`, and the word similarities built on them.

use std::collections::{HashMap, HashSet};
use std::sync::OnceLock;

use super::tokens::edit_distance;

const WORDNET: &str = include_str!("../../../assets/lexicon/wordnet.tsv");
const WORDS: &str = include_str!("../../../assets/lexicon/words.txt");
const HOUSEHOLD: &str = include_str!("../../../assets/lexicon/household.tsv");

/// How far up the hypernym hierarchy similarity looks.
const MAX_HOPS: u8 = 6;
/// A result verb's senses that count for [`Lexicon::result_similarity`] (its commonest), and the
/// person's verb's.
const RESULT_SENSE_RANK: u8 = 2;
const RESULT_SAID_RANK: u8 = 8;
/// The senses of the verb said whose troponyms [`Lexicon::common_verb_similarity`] relates.
const MAIN_SENSE_RANK: u8 = 2;
/// The senses of a verb that [`Lexicon::common_verb_similarity`] compares.
const COMMON_SENSE_RANK: u8 = 3;

/// A part of speech of the lexicon.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Pos {
    Noun,
    Verb,
    Adjective,
}

/// A value of a modifier: a dimension (`colour`, `size`, `openness`...) and a value in it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Modifier {
    pub dimension: u16,
    pub value: u16,
    /// Whether the word is the canonical word of its value (`green`, not `olive`).
    pub canonical: bool,
}

#[derive(Debug, Default)]
struct Synset {
    pos: Option<Pos>,
    parents: Vec<u32>,
    links: Vec<u32>,
    generic: bool,
    /// Ancestors (self included, at 0) with their distance in hops.
    ancestors: Vec<(u32, u8)>,
}

/// How surely two words name one action concept: 0.92 times their memberships, when at least one
/// of them belongs to it directly (two derived memberships, fly and place both below "move", are
/// no match).
fn concept_similarity(a: &Entry, b: &Entry) -> f32 {
    let mut best = 0.0f32;
    for (ca, wa) in &a.concepts {
        for (cb, wb) in &b.concepts {
            if ca == cb && (*wa >= 1.0 || *wb >= 1.0) {
                best = best.max(0.92 * wa * wb);
            }
        }
    }
    best
}

/// What the lexicon knows of one lemma.
#[derive(Debug, Default, Clone)]
pub(crate) struct Entry {
    /// Synsets of the lemma with the lemma's sense rank in each.
    pub nouns: Vec<(u32, u8)>,
    pub verbs: Vec<(u32, u8)>,
    pub adjectives: Vec<(u32, u8)>,
    /// Senses from the wide vocabulary (whole WordNet files, `N`/`V` lines): they relate a word
    /// to others ("brolly" is an umbrella, "lower" is turning down) but make it no household
    /// noun or verb of the sentence reader.
    pub wide_nouns: Vec<(u32, u8)>,
    pub wide_verbs: Vec<(u32, u8)>,
    pub modifier: Option<Modifier>,
    /// Action concepts with a membership weight.
    pub concepts: Vec<(u16, f32)>,
}

/// Word classes of the query reader, from `household.tsv`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum WordClass {
    /// Linking verbs of a rebuttal: "the microwave *is* open".
    Copula,
    /// Words that only add emphasis to a rebuttal: "actually", "already".
    Filler,
    /// Words by which a person means the robot or its gripper: "you", "your hand".
    SelfRef,
    Frame,
    Det,
    Prep,
    Particle,
    Position,
    Generic,
    Conj,
    /// Light verbs whose object names the action: "*give* the table a wipe".
    Light,
    /// Nouns of amount that say how much: "turn it down a *bit*".
    Degree,
    /// Nouns of quantity before "of": "a *pair* of scissors".
    Partitive,
    /// Number words: "for *seven*".
    Number,
    /// Prepositions that only say where a thing is: "the cup *behind* the kettle".
    Locative,
    /// Parts a person names for the whole: "the *lid* is open".
    Part,
    /// Parts whose removal opens the whole: "take the *cap* off the bottle".
    Cover,
    /// Conjunctions of a clause about the circumstances: "... *when* I ask".
    Subordinate,
    /// Verbs of perceiving: "I can *see* it is on".
    Perceive,
    /// Nouns of a setting, a measure or a content of a thing, not a thing of their own: "turn
    /// the *volume* up on the radio", "read me a *chapter* of the book".
    Aspect,
    /// Verbs of putting that need a place said with them: "*set* the cup down", but "set the
    /// alarm" is no putting.
    Placing,
    /// The supply of power and what carries or switches it, which name a state of the world
    /// rather than a thing of their own: "the *power*'s on", "the extension *lead* is on".
    Supply,
    /// Parts of a person's body, which said with a possessive are the person's: "blow dry *my
    /// hair*".
    Body,
    /// Verbs that undo or end what another skill does: a skill named by one is not asked for
    /// unless one is said ("why won't it print?" is no `cancel_print`).
    Reversal,
}

/// The embedded lexicon (from `assets/lexicon/`).
#[derive(Debug, Default)]
pub struct Lexicon {
    entries: HashMap<String, Entry>,
    synsets: Vec<Synset>,
    exceptions: HashMap<String, Vec<String>>,
    known: HashSet<String>,
    classes: HashMap<String, Vec<WordClass>>,
    dimensions: Vec<String>,
    values: Vec<String>,
    concepts: Vec<String>,
    colour_dimension: Option<u16>,
    /// Lemmas with noun or verb senses, by length, for typo correction.
    by_length: Vec<Vec<String>>,
    /// The frame words, sorted.
    frame_words: Vec<String>,
    /// Verb synsets of the members of action concepts.
    concept_synsets: HashSet<u32>,
    /// Dimensions whose two values deny each other: (dimension, positive value, negative value).
    contraries: Vec<(u16, u16, u16)>,
    /// Dimensions whose two values deny each other but are read as said (`opposite` lines):
    /// full and empty.
    opposites: Vec<(u16, u16, u16)>,
}

fn ids(field: Option<&str>) -> Vec<u32> {
    field.map(|f| f.split_whitespace().filter_map(|x| x.parse().ok()).collect()).unwrap_or_default()
}

impl Lexicon {
    /// The lexicon compiled into the binary.
    pub fn embedded() -> &'static Lexicon {
        static LEXICON: OnceLock<Lexicon> = OnceLock::new();
        LEXICON.get_or_init(|| Lexicon::parse(WORDNET, WORDS, HOUSEHOLD))
    }

    /// Parses the embedded text anew, as [`Lexicon::embedded`] does once per process (or page):
    /// for measuring what loading the lexicon costs.
    pub fn parse_embedded() -> Lexicon {
        Lexicon::parse(WORDNET, WORDS, HOUSEHOLD)
    }

    /// The embedded data's files and their sizes in bytes.
    pub fn embedded_sizes() -> [(&'static str, usize); 3] {
        [("wordnet.tsv", WORDNET.len()), ("words.txt", WORDS.len()), ("household.tsv", HOUSEHOLD.len())]
    }

    /// Builds a lexicon from the text of `wordnet.tsv`, `words.txt` and `household.tsv`.
    /// Malformed lines are skipped.
    pub fn parse(wordnet: &str, words: &str, household: &str) -> Lexicon {
        let mut lex = Lexicon::default();
        for line in wordnet.lines() {
            let f: Vec<&str> = line.split('\t').collect();
            match f.first().copied() {
                Some(kind @ ("n" | "v" | "a" | "N" | "V")) if f.len() >= 5 => {
                    let Ok(id) = f[1].parse::<u32>() else {
                        continue;
                    };
                    let pos = match kind {
                        "n" | "N" => Pos::Noun,
                        "v" | "V" => Pos::Verb,
                        _ => Pos::Adjective,
                    };
                    let wide = matches!(kind, "N" | "V");
                    let idx = id as usize;
                    if lex.synsets.len() <= idx {
                        lex.synsets.resize_with(idx + 1, Synset::default);
                    }
                    let s = &mut lex.synsets[idx];
                    s.pos = Some(pos);
                    s.parents = ids(f.get(4).copied());
                    s.links = ids(f.get(5).copied());
                    for w in f[3].split_whitespace() {
                        let (word, rank) = w.rsplit_once('/').unwrap_or((w, "99"));
                        let rank = rank.parse::<u8>().unwrap_or(99);
                        let e = lex.entries.entry(word.to_string()).or_default();
                        let list = match (pos, wide) {
                            (Pos::Noun, false) => &mut e.nouns,
                            (Pos::Verb, false) => &mut e.verbs,
                            (Pos::Noun, true) => &mut e.wide_nouns,
                            (Pos::Verb, true) => &mut e.wide_verbs,
                            (Pos::Adjective, _) => &mut e.adjectives,
                        };
                        list.push((id, rank));
                    }
                }
                Some("x") if f.len() >= 4 => {
                    lex.exceptions.entry(f[2].to_string()).or_default().push(f[3].to_string());
                }
                _ => {}
            }
        }
        for e in lex.entries.values_mut() {
            e.nouns.sort_by_key(|x| x.1);
            e.verbs.sort_by_key(|x| x.1);
            e.adjectives.sort_by_key(|x| x.1);
            e.wide_nouns.sort_by_key(|x| x.1);
            e.wide_verbs.sort_by_key(|x| x.1);
        }
        for w in words.lines() {
            let w = w.trim();
            if !w.is_empty() && !w.starts_with('#') {
                lex.known.insert(w.to_string());
            }
        }
        lex.read_household(household);
        lex.compute_ancestors();
        let mut by_length: Vec<Vec<String>> = vec![Vec::new(); 32];
        for (w, e) in &lex.entries {
            if (!e.nouns.is_empty() || !e.verbs.is_empty()) && w.len() < 32 && !w.contains('_') {
                by_length[w.len()].push(w.clone());
            }
        }
        for l in &mut by_length {
            l.sort();
        }
        lex.by_length = by_length;
        let mut frame: Vec<String> =
            lex.classes.iter().filter(|(_, c)| c.contains(&WordClass::Frame)).map(|(w, _)| w.clone()).collect();
        frame.sort();
        lex.frame_words = frame;
        lex.concept_synsets = lex
            .entries
            .values()
            .filter(|e| e.concepts.iter().any(|c| c.1 >= 1.0))
            .flat_map(|e| e.verbs.iter().map(|v| v.0))
            .collect();
        lex
    }

    fn read_household(&mut self, text: &str) {
        let mut isa: Vec<(String, String)> = Vec::new();
        let mut aliases: Vec<(String, String)> = Vec::new();
        let mut modifier_words: Vec<(String, Modifier)> = Vec::new();
        for line in text.lines() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let f: Vec<&str> = line.split_whitespace().collect();
            match f[0] {
                "value" if f.len() >= 3 => {
                    let dim = intern(&mut self.dimensions, f[1]);
                    let value = intern(&mut self.values, f[2]);
                    if f[1] == "colour" {
                        self.colour_dimension = Some(dim);
                    }
                    for w in std::iter::once(f[2]).chain(f[3..].iter().copied()) {
                        let m = Modifier { dimension: dim, value, canonical: w == f[2] };
                        let e = self.entries.entry(w.to_string()).or_default();
                        if e.modifier.is_none() {
                            e.modifier = Some(m);
                        }
                    }
                    modifier_words.push((f[2].to_string(), Modifier { dimension: dim, value, canonical: false }));
                }
                "action" if f.len() >= 3 => {
                    let c = intern(&mut self.concepts, f[1]);
                    for w in &f[2..] {
                        let e = self.entries.entry((*w).to_string()).or_default();
                        if !e.concepts.iter().any(|x| x.0 == c) {
                            e.concepts.push((c, 1.0));
                        }
                    }
                }
                "isa" if f.len() >= 3 => isa.push((f[1].to_string(), f[2].to_string())),
                "alias" if f.len() >= 3 => {
                    aliases.extend(f[2..].iter().map(|standard| (f[1].to_string(), (*standard).to_string())));
                }
                "contrary" if f.len() >= 4 => {
                    let dim = intern(&mut self.dimensions, f[1]);
                    let positive = intern(&mut self.values, f[2]);
                    let negative = intern(&mut self.values, f[3]);
                    self.contraries.push((dim, positive, negative));
                }
                "opposite" if f.len() >= 4 => {
                    let dim = intern(&mut self.dimensions, f[1]);
                    let positive = intern(&mut self.values, f[2]);
                    let negative = intern(&mut self.values, f[3]);
                    self.opposites.push((dim, positive, negative));
                }
                kind => {
                    let class = match kind {
                        "frame" => WordClass::Frame,
                        "copula" => WordClass::Copula,
                        "filler" => WordClass::Filler,
                        "self" => WordClass::SelfRef,
                        "det" => WordClass::Det,
                        "prep" => WordClass::Prep,
                        "particle" => WordClass::Particle,
                        "position" => WordClass::Position,
                        "generic" => WordClass::Generic,
                        "conj" => WordClass::Conj,
                        "light" => WordClass::Light,
                        "degree" => WordClass::Degree,
                        "partitive" => WordClass::Partitive,
                        "number" => WordClass::Number,
                        "locative" => WordClass::Locative,
                        "part" => WordClass::Part,
                        "cover" => WordClass::Cover,
                        "subordinate" => WordClass::Subordinate,
                        "perceive" => WordClass::Perceive,
                        "aspect" => WordClass::Aspect,
                        "placing" => WordClass::Placing,
                        "supply" => WordClass::Supply,
                        "body" => WordClass::Body,
                        "reversal" => WordClass::Reversal,
                        _ => continue,
                    };
                    for w in &f[1..] {
                        let classes = self.classes.entry((*w).to_string()).or_default();
                        if !classes.contains(&class) {
                            classes.push(class);
                        }
                    }
                }
            }
        }
        // A regional or colloquial name relates to what its standard words name.
        for (word, standard) in aliases {
            let Some(senses) = self
                .entries
                .get(&standard)
                .map(|e| e.nouns.iter().chain(&e.wide_nouns).map(|(s, _)| (*s, 1u8)).collect::<Vec<_>>())
            else {
                continue;
            };
            let e = self.entries.entry(word).or_default();
            for sense in senses {
                if !e.nouns.iter().chain(&e.wide_nouns).any(|(s, _)| *s == sense.0) {
                    e.wide_nouns.insert(0, sense);
                }
            }
        }
        // Satellites of a canonical modifier's first adjective sense share its value.
        for (word, m) in modifier_words {
            let Some(first) = self.entries.get(&word).and_then(|e| e.adjectives.first().copied()) else {
                continue;
            };
            let mut synsets = vec![first.0];
            if let Some(s) = self.synsets.get(first.0 as usize) {
                synsets.extend(s.links.iter().copied());
            }
            let members: Vec<String> = self
                .entries
                .iter()
                .filter(|(_, e)| e.adjectives.iter().any(|(s, _)| synsets.contains(s)))
                .map(|(w, _)| w.clone())
                .collect();
            for w in members {
                if let Some(e) = self.entries.get_mut(&w)
                    && e.modifier.is_none()
                    && !w.contains('_')
                {
                    e.modifier = Some(m);
                }
            }
        }
        // WordNet synonyms of an action concept's member join the concept (weaker) when the
        // shared synset is one of their own first senses.
        let mut joins: Vec<(String, u16)> = Vec::new();
        let mut synset_words: HashMap<u32, Vec<(String, u8)>> = HashMap::new();
        for (w, e) in &self.entries {
            for (s, r) in &e.verbs {
                synset_words.entry(*s).or_default().push((w.clone(), *r));
            }
        }
        for e in self.entries.values() {
            for (c, weight) in &e.concepts {
                if *weight < 1.0 {
                    continue;
                }
                for (s, rank) in &e.verbs {
                    if *rank > 8 {
                        continue;
                    }
                    for (w, r) in synset_words.get(s).into_iter().flatten() {
                        if *r <= 2 {
                            joins.push((w.clone(), *c));
                        }
                    }
                }
            }
        }
        // A verb whose first sense is directly below a member's sense joins too (snatch, seize).
        let mut members: HashMap<u32, Vec<u16>> = HashMap::new();
        for (w, e) in &self.entries {
            for (c, weight) in &e.concepts {
                if *weight < 1.0 {
                    continue;
                }
                for (s, rank) in &e.verbs {
                    if *rank <= 8 && !w.is_empty() {
                        members.entry(*s).or_default().push(*c);
                    }
                }
            }
        }
        let mut below: Vec<(String, u16)> = Vec::new();
        for (w, e) in &self.entries {
            for (s, rank) in &e.verbs {
                if *rank > 2 {
                    continue;
                }
                for p in self.synsets.get(*s as usize).map(|x| x.parents.as_slice()).unwrap_or(&[]) {
                    for c in members.get(p).into_iter().flatten() {
                        below.push((w.clone(), *c));
                    }
                }
            }
        }
        for (w, c) in below {
            if let Some(e) = self.entries.get_mut(&w) {
                add_concept(e, c, 0.8);
            }
        }
        for (w, c) in joins {
            if let Some(e) = self.entries.get_mut(&w) {
                add_concept(e, c, 0.85);
            }
        }
        // Generic synsets: those with a generic word.
        let generic: Vec<u32> = self
            .classes
            .iter()
            .filter(|(_, c)| c.contains(&WordClass::Generic))
            .filter_map(|(w, _)| self.entries.get(w))
            .flat_map(|e| e.nouns.iter().map(|x| x.0))
            .collect();
        for g in generic {
            if let Some(s) = self.synsets.get_mut(g as usize) {
                s.generic = true;
            }
        }
        // Everyday is-a links: each noun sense of the word gets the parent's first sense in the
        // same lexicographer file, or its first sense.
        for (child, parent) in isa {
            let Some(p) = self.entries.get(&parent).and_then(|e| e.nouns.first()).map(|x| x.0) else {
                continue;
            };
            let children: Vec<u32> =
                self.entries.get(&child).map(|e| e.nouns.iter().map(|x| x.0).collect()).unwrap_or_default();
            for c in children.into_iter().take(2) {
                if c != p
                    && let Some(s) = self.synsets.get_mut(c as usize)
                    && !s.parents.contains(&p)
                {
                    s.parents.push(p);
                }
            }
        }
    }

    fn compute_ancestors(&mut self) {
        let n = self.synsets.len();
        let mut all = Vec::with_capacity(n);
        for id in 0..n {
            let mut anc: Vec<(u32, u8)> = vec![(id as u32, 0)];
            let mut frontier = vec![id as u32];
            for hop in 1..=MAX_HOPS {
                let mut next = Vec::new();
                for s in &frontier {
                    for p in self.synsets.get(*s as usize).map(|s| s.parents.as_slice()).unwrap_or(&[]) {
                        if !anc.iter().any(|a| a.0 == *p) {
                            anc.push((*p, hop));
                            next.push(*p);
                        }
                    }
                }
                if next.is_empty() {
                    break;
                }
                frontier = next;
            }
            all.push(anc);
        }
        for (s, anc) in self.synsets.iter_mut().zip(all) {
            s.ancestors = anc;
        }
    }

    pub(crate) fn entry(&self, lemma: &str) -> Option<&Entry> {
        self.entries.get(lemma)
    }

    /// The lexicon's compound for a hyphenated word: the word as written ("clip-on", "t-shirt"),
    /// with its parts joined as compounds are ("tee_shirt"), or, when every part is itself a
    /// known word, run together ("blow-up" is "blowup"; "co-op" is not "coop"). None when the
    /// lexicon has none of them: the word is read as its parts.
    pub(crate) fn hyphen_compound(&self, word: &str) -> Option<String> {
        let known = |w: &str| self.lemma(w) != w || self.entries.contains_key(w);
        let parts_known = word.split('-').all(|p| p.len() > 1 && self.is_known_word(p));
        let mut forms = vec![word.to_string(), word.replace('-', "_")];
        if parts_known {
            forms.push(word.replace('-', ""));
        }
        forms.into_iter().find(|f| known(f))
    }

    pub(crate) fn has_class(&self, word: &str, class: WordClass) -> bool {
        self.classes.get(word).is_some_and(|c| c.contains(&class))
    }

    /// The words of the query frame ("why", "could", "you"), for reading their typos.
    pub(crate) fn frame_words(&self) -> impl Iterator<Item = &str> {
        self.frame_words.iter().map(String::as_str)
    }

    pub(crate) fn is_colour_dimension(&self, dim: u16) -> bool {
        self.colour_dimension == Some(dim)
    }

    /// The base form of `word` as a `pos` the lexicon knows (WordNet's morphy: exceptions, then
    /// suffix rules), or `None`.
    pub fn base_form(&self, word: &str, pos: Pos) -> Option<String> {
        let has = |w: &str| {
            self.entries.get(w).is_some_and(|e| match pos {
                Pos::Noun => !e.nouns.is_empty(),
                Pos::Verb => !e.verbs.is_empty() || !e.concepts.is_empty(),
                Pos::Adjective => !e.adjectives.is_empty() || e.modifier.is_some(),
            })
        };
        if has(word) {
            return Some(word.to_string());
        }
        if let Some(bases) = self.exceptions.get(word)
            && let Some(b) = bases.iter().find(|b| has(b))
        {
            return Some(b.clone());
        }
        let rules: &[(&str, &str)] = match pos {
            Pos::Noun => &[
                ("ies", "y"),
                ("ses", "s"),
                ("xes", "x"),
                ("zes", "z"),
                ("ches", "ch"),
                ("shes", "sh"),
                ("men", "man"),
                ("ves", "f"),
                ("ves", "fe"),
                ("s", ""),
            ],
            Pos::Verb => {
                &[("ies", "y"), ("es", "e"), ("es", ""), ("s", ""), ("ed", "e"), ("ed", ""), ("ing", "e"), ("ing", "")]
            }
            Pos::Adjective => &[("er", ""), ("est", ""), ("er", "e"), ("est", "e")],
        };
        for (suffix, repl) in rules {
            if let Some(stem) = word.strip_suffix(suffix)
                && stem.len() >= 2
            {
                let cand = format!("{stem}{repl}");
                if has(&cand) {
                    return Some(cand);
                }
                // Doubled consonant: "dropped" -> "drop", "bigger" -> "big".
                if repl.is_empty() && matches!(pos, Pos::Verb | Pos::Adjective) {
                    let b = stem.as_bytes();
                    if b.len() >= 3 && b[b.len() - 1] == b[b.len() - 2] {
                        let cand = &stem[..stem.len() - 1];
                        if has(cand) {
                            return Some(cand.to_string());
                        }
                    }
                }
            }
        }
        None
    }

    /// The singulars a plural noun may have by the suffix rules alone, even when the plural is
    /// a lemma of its own ("glasses" is also spectacles; "beer glasses" are beer glasses).
    pub(crate) fn regular_singulars(&self, word: &str) -> Vec<String> {
        const RULES: &[(&str, &str)] =
            &[("ies", "y"), ("ses", "s"), ("xes", "x"), ("ches", "ch"), ("shes", "sh"), ("s", "")];
        RULES
            .iter()
            .filter_map(|(suffix, repl)| {
                word.strip_suffix(suffix).filter(|s| s.len() >= 2).map(|s| format!("{s}{repl}"))
            })
            .filter(|c| c != word)
            .collect()
    }

    /// The lemma of `word` (lower case): its base form as a noun, else as a verb, else as an
    /// adjective, else the word itself.
    pub fn lemma(&self, word: &str) -> String {
        let w = word.to_lowercase();
        if self.entries.contains_key(&w) || self.classes.contains_key(&w) {
            return w;
        }
        self.base_form(&w, Pos::Noun)
            .or_else(|| self.base_form(&w, Pos::Verb))
            .or_else(|| self.base_form(&w, Pos::Adjective))
            .or_else(|| self.wide_base_form(&w, Pos::Noun))
            .or_else(|| self.wide_base_form(&w, Pos::Verb))
            .unwrap_or(w)
    }

    /// The base form of `word` in the wide vocabulary only ("brollies" -> brolly, "hoovering"
    /// -> hoover), for relating words the household selection does not have.
    pub(crate) fn wide_base_form(&self, word: &str, pos: Pos) -> Option<String> {
        let has = |w: &str| {
            self.entries.get(w).is_some_and(|e| match pos {
                Pos::Noun => !e.wide_nouns.is_empty(),
                Pos::Verb => !e.wide_verbs.is_empty(),
                Pos::Adjective => false,
            })
        };
        if has(word) {
            return Some(word.to_string());
        }
        if let Some(b) = self.exceptions.get(word).and_then(|bases| bases.iter().find(|b| has(b))) {
            return Some(b.clone());
        }
        let rules: &[(&str, &str)] = match pos {
            Pos::Noun => &[("ies", "y"), ("ses", "s"), ("xes", "x"), ("ches", "ch"), ("shes", "sh"), ("s", "")],
            Pos::Verb => {
                &[("ies", "y"), ("es", "e"), ("es", ""), ("s", ""), ("ed", "e"), ("ed", ""), ("ing", "e"), ("ing", "")]
            }
            Pos::Adjective => &[],
        };
        rules.iter().find_map(|(suffix, repl)| {
            let stem = word.strip_suffix(suffix).filter(|s| s.len() >= 2)?;
            let cand = format!("{stem}{repl}");
            has(&cand).then_some(cand)
        })
    }

    /// Whether `word` is an English word the lexicon knows (any WordNet lemma that is sense-tagged,
    /// a verb, or household vocabulary; inflected forms too; function words of the query frame).
    pub fn is_known_word(&self, word: &str) -> bool {
        let w = word.to_lowercase();
        if w.is_empty() {
            return false;
        }
        if self.known.contains(&w) || self.entries.contains_key(&w) || self.classes.contains_key(&w) {
            return true;
        }
        if self.exceptions.get(&w).is_some_and(|b| b.iter().any(|b| self.known.contains(b))) {
            return true;
        }
        let stems: [(&str, &str); 8] =
            [("ies", "y"), ("es", ""), ("s", ""), ("ed", ""), ("ed", "e"), ("ing", ""), ("ing", "e"), ("ish", "")];
        stems.iter().any(|(suffix, repl)| {
            w.strip_suffix(suffix).filter(|s| s.len() >= 2).is_some_and(|s| self.known.contains(&format!("{s}{repl}")))
        }) || self.modifier(&w).is_some()
    }

    /// The modifier value of `word`, with the `-ish`/`-y` colour rule (greenish, greeny, reddish,
    /// bluish).
    pub fn modifier(&self, word: &str) -> Option<Modifier> {
        if let Some(m) = self.entries.get(word).and_then(|e| e.modifier) {
            return Some(m);
        }
        for suffix in ["ish", "y"] {
            let Some(stem) = word.strip_suffix(suffix) else {
                continue;
            };
            if stem.len() < 2 {
                continue;
            }
            let b = stem.as_bytes();
            let mut cands = vec![stem.to_string(), format!("{stem}e")];
            if b.len() >= 3 && b[b.len() - 1] == b[b.len() - 2] {
                cands.push(stem[..stem.len() - 1].to_string());
            }
            for c in cands {
                if let Some(m) = self.entries.get(&c).and_then(|e| e.modifier)
                    && self.is_colour_dimension(m.dimension)
                {
                    return Some(Modifier { canonical: false, ..m });
                }
            }
        }
        None
    }

    /// Whether `word` is a modifier (colour, size, material, state...) that English puts before
    /// a noun.
    pub fn is_modifier(&self, word: &str) -> bool {
        let w = word.to_lowercase();
        self.modifier(&w).is_some()
            || self.has_class(&w, WordClass::Position)
            || self.base_form(&w, Pos::Adjective).is_some_and(|b| self.modifier(&b).is_some())
    }

    /// For a value of a dimension whose two values deny each other (on and off): the positive
    /// value's word, and whether `m` is the negative one.
    pub(crate) fn contrary(&self, m: Modifier) -> Option<(&str, bool)> {
        let (_, positive, negative) = self.contraries.iter().find(|(d, _, _)| *d == m.dimension)?;
        let word = self.values.get(*positive as usize)?.as_str();
        if m.value == *positive {
            Some((word, false))
        } else if m.value == *negative {
            Some((word, true))
        } else {
            None
        }
    }

    /// For a value of a dimension whose two values deny each other, the other value's name
    /// (`closed` for `open`, `unlocked` for `locked`).
    pub(crate) fn opposite_value(&self, m: Modifier) -> Option<&str> {
        let (_, positive, negative) =
            self.contraries.iter().chain(&self.opposites).find(|(d, _, _)| *d == m.dimension)?;
        let other = if m.value == *positive {
            *negative
        } else if m.value == *negative {
            *positive
        } else {
            return None;
        };
        self.values.get(other as usize).map(String::as_str)
    }

    /// Whether `word` names a value of a dimension whose two values deny each other (`on`,
    /// `off`, `open`, `closed`).
    pub(crate) fn is_contrary_value(&self, word: &str) -> bool {
        self.contraries.iter().any(|(_, p, n)| {
            self.values.get(*p as usize).is_some_and(|v| v == word)
                || self.values.get(*n as usize).is_some_and(|v| v == word)
        })
    }

    /// The name of a modifier's dimension and value: `("colour", "green")`.
    pub fn modifier_name(&self, m: Modifier) -> (&str, &str) {
        (
            self.dimensions.get(m.dimension as usize).map_or("", String::as_str),
            self.values.get(m.value as usize).map_or("", String::as_str),
        )
    }

    /// Whether `word` names a setting, a measure or a content of a thing ("volume", "speed",
    /// "chapter"), which a phrase means of the thing it belongs to.
    pub fn is_aspect(&self, word: &str) -> bool {
        self.has_class(word, WordClass::Aspect) || self.has_class(&self.lemma(word), WordClass::Aspect)
    }

    /// Whether `word` is a preposition that introduces a role ("with", "of", "under").
    pub fn is_preposition(&self, word: &str) -> bool {
        self.has_class(word, WordClass::Prep)
    }

    /// Whether `word` names a part a person names for the whole ("lid", "door").
    pub fn is_part(&self, word: &str) -> bool {
        self.has_class(word, WordClass::Part) || self.has_class(&self.lemma(word), WordClass::Part)
    }

    /// Whether `lemma` is a verb of putting that needs a place said with it ("put", "set"):
    /// without a place or a particle it means something else ("set the alarm for seven").
    pub fn needs_place(&self, lemma: &str) -> bool {
        self.has_class(lemma, WordClass::Placing)
    }

    /// Whether `word` is a word of content (no article, pronoun, preposition, particle,
    /// conjunction or other word of the query's frame).
    pub(crate) fn is_content_word(&self, word: &str) -> bool {
        use WordClass::*;
        ![Copula, Filler, SelfRef, Frame, Det, Prep, Particle, Conj, Subordinate, Degree, Generic, Number, Position]
            .iter()
            .any(|c| self.has_class(word, *c))
    }

    /// Whether the lexicon has `lemma` as a noun (household senses).
    pub fn is_noun(&self, lemma: &str) -> bool {
        self.entries.get(lemma).is_some_and(|e| !e.nouns.is_empty())
    }

    /// Whether the lexicon has `lemma` as a noun of either layer (`ukulele` is only in the wide
    /// vocabulary).
    pub fn is_any_noun(&self, lemma: &str) -> bool {
        self.entries.get(lemma).is_some_and(|e| !e.nouns.is_empty() || !e.wide_nouns.is_empty())
    }

    /// Whether the lexicon has `lemma` as an adjective ("good", "proper").
    pub fn is_adjective(&self, lemma: &str) -> bool {
        self.entries.get(lemma).is_some_and(|e| !e.adjectives.is_empty())
    }

    /// Whether the lexicon has `lemma` as a verb of either layer (`blow_up` is only in the wide
    /// vocabulary).
    pub fn is_any_verb(&self, lemma: &str) -> bool {
        self.entries
            .get(lemma)
            .is_some_and(|e| !e.verbs.is_empty() || !e.wide_verbs.is_empty() || !e.concepts.is_empty())
    }

    /// Whether the lexicon has `lemma` as a manipulation verb or an action-concept member.
    pub fn is_verb(&self, lemma: &str) -> bool {
        self.entries.get(lemma).is_some_and(|e| !e.verbs.is_empty() || !e.concepts.is_empty())
    }

    /// The action concepts `lemma` belongs to (`grab` -> `grasp`), with membership weights.
    pub fn concepts(&self, lemma: &str) -> Vec<(&str, f32)> {
        self.entries
            .get(lemma)
            .map(|e| {
                e.concepts
                    .iter()
                    .filter_map(|(c, w)| self.concepts.get(*c as usize).map(|n| (n.as_str(), *w)))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Whether `lemma` is listed in an action concept of `household.tsv` (not only joined).
    pub fn is_action_word(&self, lemma: &str) -> bool {
        self.entries.get(lemma).is_some_and(|e| e.concepts.iter().any(|c| c.1 >= 1.0))
    }

    /// Whether `lemma` is a verb of manner of an action concept: one of its senses is at most two
    /// hops below a sense of a concept's member ("pop" and "stick" are kinds of putting).
    pub fn is_manner_of_action(&self, lemma: &str) -> bool {
        let Some(e) = self.entries.get(lemma) else { return false };
        e.verbs.iter().any(|(s, _)| {
            self.synsets.get(*s as usize).is_some_and(|syn| {
                syn.ancestors.iter().any(|(a, h)| (1..=2).contains(h) && self.concept_synsets.contains(a))
            })
        })
    }

    /// A known noun or verb lemma within the typo distance of an unknown `word`, if exactly one
    /// is nearest.
    pub fn correct(&self, word: &str) -> Option<String> {
        let n = word.chars().count();
        let max = max_typos(n);
        if max == 0 || !word.is_ascii() {
            return None;
        }
        let mut best: Option<(usize, &String)> = None;
        let mut tie = false;
        for len in n.saturating_sub(max)..=(n + max).min(31) {
            for cand in self.by_length.get(len).into_iter().flatten() {
                let d = edit_distance(word, cand, max);
                if d > max {
                    continue;
                }
                match best {
                    Some((bd, _)) if d > bd => {}
                    Some((bd, _)) if d == bd => tie = true,
                    _ => {
                        best = Some((d, cand));
                        tie = false;
                    }
                }
            }
        }
        match best {
            Some((_, w)) if !tie => Some(w.clone()),
            _ => None,
        }
    }

    /// Whether a noun sense of `lemma` is a kind of a noun sense of `general` (or one of them).
    pub fn is_kind_of(&self, lemma: &str, general: &str) -> bool {
        let generals: Vec<u32> =
            self.ancestor_map(general, Pos::Noun).into_iter().filter(|(_, h)| *h == 0).map(|(s, _)| s).collect();
        self.ancestor_map(lemma, Pos::Noun).keys().any(|s| generals.contains(s))
    }

    /// The ancestor map of a lemma's senses of `pos`: synset -> hops (min over senses).
    pub(crate) fn ancestor_map(&self, lemma: &str, pos: Pos) -> HashMap<u32, u8> {
        let mut map = HashMap::new();
        let Some(e) = self.entries.get(lemma) else {
            return map;
        };
        let senses =
            if pos == Pos::Noun { e.nouns.iter().chain(&e.wide_nouns) } else { e.verbs.iter().chain(&e.wide_verbs) };
        for (s, _) in senses {
            for (a, h) in self.synsets.get(*s as usize).map(|s| s.ancestors.as_slice()).unwrap_or(&[]) {
                let slot = map.entry(*a).or_insert(u8::MAX);
                *slot = (*slot).min(*h);
            }
        }
        map
    }

    /// Similarity of a phrase's noun (given by its [`Lexicon::ancestor_map`]) to a candidate's
    /// noun lemma, from the hypernym hierarchy: same synset 0.95; the phrase word more general
    /// (`container` for a mug) 0.9 minus 0.07 a hop; more specific (`coffee mug` for a mug) 0.85
    /// minus 0.07 a hop; co-hyponyms (`pineapple`, `apple`) at most 0.35, below any match.
    pub(crate) fn noun_relation(&self, phrase: &HashMap<u32, u8>, candidate: &str) -> f32 {
        let Some(e) = self.entries.get(candidate) else {
            return 0.0;
        };
        let mut best = 0.0f32;
        for (s, _) in e.nouns.iter().chain(&e.wide_nouns) {
            let Some(syn) = self.synsets.get(*s as usize) else {
                continue;
            };
            for (a, j) in &syn.ancestors {
                let Some(i) = phrase.get(a).copied() else {
                    continue;
                };
                let generic = self.synsets.get(*a as usize).is_some_and(|s| s.generic);
                let score = match (i, *j) {
                    (0, 0) => 0.95,
                    _ if generic => 0.0,
                    (0, j) => 0.9 - 0.07 * f32::from(j - 1),
                    (i, 0) => 0.85 - 0.07 * f32::from(i - 1),
                    (i, j) => (0.35 - 0.05 * f32::from(i + j - 2)).max(0.05),
                };
                best = best.max(score);
            }
        }
        best
    }

    /// Whether a sense of the verb `a` is directly below a sense of the verb `b` ("kill" the
    /// light is a way to switch it off).
    pub fn is_troponym_of(&self, a: &str, b: &str) -> bool {
        let (Some(ea), Some(eb)) = (self.entries.get(a), self.entries.get(b)) else {
            return false;
        };
        ea.verbs.iter().chain(&ea.wide_verbs).any(|(sa, _)| {
            self.synsets
                .get(*sa as usize)
                .is_some_and(|syn| eb.verbs.iter().chain(&eb.wide_verbs).any(|(sb, _)| syn.parents.contains(sb)))
        })
    }

    /// Similarity of two verb lemmas: action concept (0.92 times the memberships), same
    /// synset 0.85, verb group 0.75, direct hypernym or troponym 0.75 less 0.1 a hop (two at most).
    pub fn verb_similarity(&self, a: &str, b: &str) -> f32 {
        if a == b {
            return 1.0;
        }
        let (Some(ea), Some(eb)) = (self.entries.get(a), self.entries.get(b)) else {
            return 0.0;
        };
        let mut best = concept_similarity(ea, eb);
        for (sa, _) in ea.verbs.iter().chain(&ea.wide_verbs) {
            let Some(syn_a) = self.synsets.get(*sa as usize) else {
                continue;
            };
            for (sb, _) in eb.verbs.iter().chain(&eb.wide_verbs) {
                let Some(syn_b) = self.synsets.get(*sb as usize) else {
                    continue;
                };
                if sa == sb {
                    best = best.max(0.85);
                } else if syn_a.links.contains(sb) || syn_b.links.contains(sa) {
                    best = best.max(0.75);
                } else {
                    let up = |x: &Synset, y: u32| x.ancestors.iter().find(|(s, h)| *s == y && *h <= 2).map(|(_, h)| *h);
                    if let Some(h) = up(syn_a, *sb).or_else(|| up(syn_b, *sa)) {
                        best = best.max(0.75 - 0.1 * f32::from(h - 1));
                    }
                }
            }
        }
        best
    }

    /// How surely a person's verb names a skill's result verb (`inflate` of `(inflated ?b)`):
    /// the same lemma 1, an action concept as in [`Lexicon::verb_similarity`], a shared synset
    /// 0.9 only when it is one of the result verb's two commonest senses and not a rare sense
    /// of the person's verb (blow up ~ inflate, not make ~ hold).
    pub fn result_similarity(&self, said: &str, result: &str) -> f32 {
        if said == result {
            return 1.0;
        }
        let (Some(ea), Some(eb)) = (self.entries.get(said), self.entries.get(result)) else {
            return 0.0;
        };
        let mut best = concept_similarity(ea, eb);
        let common = ea.verbs.iter().chain(&ea.wide_verbs).any(|(sa, ra)| {
            *ra <= RESULT_SAID_RANK
                && eb.verbs.iter().chain(&eb.wide_verbs).any(|(sb, rb)| sa == sb && *rb <= RESULT_SENSE_RANK)
        });
        if common {
            best = best.max(0.9);
        }
        best
    }

    /// [`Lexicon::verb_similarity`] over the two verbs' commonest senses only (sense rank at
    /// most 3 of both), without action concepts: "open" and "unlatch", not "make" and "raise".
    /// Not symmetric: `a` is the verb said, `b` the skill's, which may be one hop below `a`.
    pub fn common_verb_similarity(&self, a: &str, b: &str) -> f32 {
        let (Some(ea), Some(eb)) = (self.entries.get(a), self.entries.get(b)) else {
            return 0.0;
        };
        let mut best = 0.0f32;
        let common = |e: &Entry| -> Vec<(u32, u8)> {
            e.verbs.iter().chain(&e.wide_verbs).filter(|(_, r)| *r <= COMMON_SENSE_RANK).copied().collect()
        };
        for (sa, rank_a) in common(ea) {
            let Some(syn_a) = self.synsets.get(sa as usize) else { continue };
            for (sb, _) in common(eb) {
                let Some(syn_b) = self.synsets.get(sb as usize) else { continue };
                // `b` one hop below one of the main senses of `a` ("open" said for `unlatch`);
                // not `a` below `b` ("unlock" asks more than a skill that only opens does), nor
                // below a rarer sense of `a` ("fill up" a hole is not filling a sink).
                let below = syn_b.parents.contains(&sa) && rank_a <= MAIN_SENSE_RANK;
                if sa == sb {
                    best = best.max(0.85);
                } else if syn_a.links.contains(&sb) || syn_b.links.contains(&sa) || below {
                    // The same verb group, or `b` just below `a`.
                    best = best.max(0.75);
                }
            }
        }
        best
    }

    /// Whether one of the two commonest noun senses of `a` is a noun sense of `b` ("telly" and
    /// "television"; not "grip", whose bag sense is a rare one).
    pub(crate) fn main_sense_is(&self, a: &str, b: &str) -> bool {
        let (Some(ea), Some(eb)) = (self.entries.get(a), self.entries.get(b)) else {
            return false;
        };
        ea.nouns
            .iter()
            .chain(&ea.wide_nouns)
            .filter(|(_, r)| *r <= MAIN_NOUN_SENSE_RANK)
            .any(|(s, _)| eb.nouns.iter().chain(&eb.wide_nouns).any(|(x, _)| x == s))
    }

    /// Similarity of two nouns in `0..=1` (1 for the same lemma); see [`Lexicon::noun_relation`].
    pub fn noun_similarity(&self, a: &str, b: &str) -> f32 {
        let (a, b) = (self.lemma(a), self.lemma(b));
        if a == b {
            return 1.0;
        }
        self.noun_relation(&self.ancestor_map(&a, Pos::Noun), &b)
    }

    /// Similarity of two words in `0..=1`: the best of their noun and verb similarities.
    pub fn similarity(&self, a: &str, b: &str) -> f32 {
        let verb = match (self.base_form(&a.to_lowercase(), Pos::Verb), self.base_form(&b.to_lowercase(), Pos::Verb)) {
            (Some(x), Some(y)) => self.verb_similarity(&x, &y),
            _ => 0.0,
        };
        self.noun_similarity(a, b).max(verb)
    }
}

/// How many typos a word of `n` letters may have: 1 from 4 letters, 2 from 8.
/// The rarest sense rank of a noun that [`Lexicon::main_sense_is`] counts.
const MAIN_NOUN_SENSE_RANK: u8 = 2;

pub(crate) fn max_typos(n: usize) -> usize {
    match n {
        0..=3 => 0,
        4..=7 => 1,
        _ => 2,
    }
}

fn add_concept(e: &mut Entry, c: u16, weight: f32) {
    match e.concepts.iter_mut().find(|x| x.0 == c) {
        Some(x) => x.1 = x.1.max(weight),
        None => e.concepts.push((c, weight)),
    }
}

fn intern(list: &mut Vec<String>, s: &str) -> u16 {
    if let Some(i) = list.iter().position(|x| x == s) {
        return i as u16;
    }
    list.push(s.to_string());
    (list.len() - 1) as u16
}
