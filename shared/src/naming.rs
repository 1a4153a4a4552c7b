//! Naming things the way a person would: "the green mug" for `mug_green$2`, "the thermos is not
//! grasped yet" for an unmet `(grasped thermos$3)`, "pour from the thermos into the green mug".
//!
//! Explanations never show raw ids. Names come from the scene's dictionary, the words of the
//! symbol when they are English (reordered: modifiers before the noun), or its description.
//! Sentences for predicates and actions come from `assets/language/`, with a generic fallback.

use crate::lexical::{self, Lexicon};
use crate::pddl::Atom;
use crate::scene::Scene;
use std::collections::HashMap;
use std::sync::OnceLock;

/// Sentences for predicates: name -> (when true, when false).
fn predicate_templates() -> &'static HashMap<String, (String, String)> {
    static TABLE: OnceLock<HashMap<String, (String, String)>> = OnceLock::new();
    TABLE.get_or_init(|| {
        parse_table(include_str!("../../assets/language/predicates.tsv"))
            .into_iter()
            .filter_map(|mut cols| {
                (cols.len() == 3).then(|| {
                    let negative = cols.pop().unwrap_or_default();
                    let positive = cols.pop().unwrap_or_default();
                    (cols.pop().unwrap_or_default(), (positive, negative))
                })
            })
            .collect()
    })
}

/// Phrases for actions: schema name -> phrase.
fn action_templates() -> &'static HashMap<String, String> {
    static TABLE: OnceLock<HashMap<String, String>> = OnceLock::new();
    TABLE.get_or_init(|| {
        parse_table(include_str!("../../assets/language/actions.tsv"))
            .into_iter()
            .filter_map(|mut cols| {
                (cols.len() == 2).then(|| {
                    let phrase = cols.pop().unwrap_or_default();
                    (cols.pop().unwrap_or_default(), phrase)
                })
            })
            .collect()
    })
}

fn parse_table(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map(|l| l.split('\t').map(|c| c.trim().to_owned()).collect())
        .collect()
}

/// Words English uses between a verb's objects; a schema name's other words that are among these
/// are placed between the arguments.
const PREPOSITIONS: &[&str] = &[
    "in", "into", "on", "onto", "from", "to", "with", "at", "out", "of", "off", "under", "over", "inside", "up", "down",
];

/// Names the symbols of one scene.
#[derive(Debug, Clone, Copy)]
pub struct Namer<'a> {
    scene: &'a Scene,
    use_dictionary: bool,
}

impl<'a> Namer<'a> {
    /// `use_dictionary: false` is experiment B2's ablation: uncommon symbols stay as they are.
    pub fn new(scene: &'a Scene, use_dictionary: bool) -> Self {
        Namer { scene, use_dictionary }
    }

    /// A class as a noun phrase without article: `mug_green` -> "green mug".
    pub fn class(&self, class: &str) -> String {
        if self.use_dictionary
            && let Some(plain) = self.scene.dictionary.get(class)
        {
            return plain.clone();
        }
        let words = lexical::tokens(class);
        let description = self.scene.class(class).and_then(|c| c.description.as_deref()).unwrap_or_default();
        // The order a person says them in, when the description says the same words together:
        // `lamp_floor` described as "floor lamp with a linen shade" is "the floor lamp".
        if let Some(said) = in_description_order(&words, description) {
            return said;
        }
        let lexicon = Lexicon::embedded();
        // A compound written head first, as symbols often are (`towel_bath`), said the way the
        // dictionary has it ("bath towel") when only that order is a word.
        if let [head, modifier] = words.as_slice()
            && lexicon.is_noun(&format!("{modifier}_{head}"))
            && !lexicon.is_noun(&format!("{head}_{modifier}"))
        {
            return format!("{modifier} {head}");
        }
        if !words.is_empty() && words.iter().all(|w| lexicon.is_known_word(w)) {
            return modifiers_first(&words, lexicon);
        }
        if let Some(description) = self.scene.class(class).and_then(|c| c.description.as_deref())
            && !description.trim().is_empty()
        {
            return description.trim().to_owned();
        }
        if words.is_empty() { class.to_owned() } else { words.join(" ") }
    }

    /// An object of the world (an instance or a constant) with its article: "the green mug".
    pub fn object(&self, id: &str) -> String {
        match self.scene.instance(id) {
            Some(instance) => format!("the {}", self.class(&instance.class)),
            None => {
                let words = lexical::tokens(id);
                if words.is_empty() {
                    format!("the {id}")
                } else {
                    format!("the {}", modifiers_first(&words, Lexicon::embedded()))
                }
            }
        }
    }

    /// A predicate or action symbol in words, through the dictionary when it has the symbol.
    pub fn symbol_words(&self, symbol: &str) -> String {
        if self.use_dictionary
            && let Some(plain) = self.scene.dictionary.get(symbol)
        {
            return plain.clone();
        }
        lexical::tokens(symbol).join(" ")
    }

    /// The verb of an action schema: `pour_from` -> "pour", and a phrasal verb whole: `pick_up`
    /// -> "pick up".
    pub fn verb(&self, schema: &str) -> String {
        if let Some(phrase) = action_templates().get(schema) {
            return phrase.split_whitespace().take_while(|w| !w.starts_with('{')).collect::<Vec<_>>().join(" ");
        }
        let words = lexical::tokens(schema);
        match words.as_slice() {
            [verb, particle]
                if PARTICLES.contains(&particle.as_str())
                    && Lexicon::embedded().is_verb(&format!("{verb}_{particle}")) =>
            {
                format!("{verb} {particle}")
            }
            _ => words.first().cloned().unwrap_or_else(|| schema.to_owned()),
        }
    }

    /// A ground action in words: `(pour_from thermos$3 mug_green$2)` -> "pour from the thermos
    /// into the green mug".
    pub fn action(&self, schema: &str, args: &[&str]) -> String {
        let names: Vec<String> = args.iter().map(|a| self.object(a)).collect();
        if let Some(template) = action_templates().get(schema) {
            return fill(template, &names);
        }
        let words = lexical::tokens(schema);
        let Some((verb, rest)) = words.split_first() else { return schema.to_owned() };
        if let Some(phrase) = phrasal_action(verb, rest, &names) {
            return phrase;
        }
        if names.is_empty()
            && let Some(phrase) = device_action(&words)
        {
            return phrase;
        }
        let mut phrase = vec![verb.clone()];
        let mut names = names.into_iter();
        if let Some(first) = names.next() {
            // Words of the name that are not prepositions are its object: open_door -> "open door".
            let (preps, nouns): (Vec<&String>, Vec<&String>) =
                rest.iter().partition(|w| PREPOSITIONS.contains(&w.as_str()));
            phrase.extend(nouns.into_iter().cloned());
            phrase.push(first);
            for (i, name) in names.enumerate() {
                if let Some(prep) = preps.get(i) {
                    phrase.push((*prep).clone());
                } else if i == 0 {
                    phrase.push("with".to_owned());
                }
                phrase.push(name);
            }
        } else {
            phrase.extend(rest.iter().cloned());
        }
        phrase.join(" ")
    }

    /// What a predicate says of its subject, in words without the objects: `(open, true)` ->
    /// "is open", and the opposite when English has a word for it (`open` false -> "is closed";
    /// `None` for "is not grasped yet"). For matching a person's words onto predicates.
    pub fn state_phrases(&self, predicate: &str) -> (String, Option<String>) {
        let strip = |t: &str| {
            t.split_whitespace().filter(|w| !(w.starts_with('{') && w.ends_with('}'))).collect::<Vec<_>>().join(" ")
        };
        if let Some((positive, negative)) = predicate_templates().get(predicate) {
            let negative = strip(negative);
            let distinct = !negative.split_whitespace().any(|w| w == "not");
            return (strip(positive), distinct.then_some(negative));
        }
        (format!("is {}", self.symbol_words(predicate)), None)
    }

    /// A ground literal as a clause: `(grasped thermos$3)` true -> "the thermos is grasped",
    /// false -> "the thermos is not grasped yet".
    pub fn literal(&self, atom: &Atom, truth: bool) -> String {
        let names: Vec<String> = atom.args.iter().map(|a| self.object(a)).collect();
        if let Some((positive, negative)) = predicate_templates().get(&atom.predicate) {
            return fill(if truth { positive } else { negative }, &names);
        }
        let words = self.symbol_words(&atom.predicate);
        let words = words.strip_prefix("is ").unwrap_or(&words).to_owned();
        let not = if truth { "" } else { "not " };
        match names.as_slice() {
            [] => {
                if let Some(clause) = device_state(&atom.predicate, truth) {
                    clause
                } else if truth {
                    format!("{words} holds")
                } else {
                    format!("{words} does not hold")
                }
            }
            [subject] => format!("{subject} is {not}{words}"),
            [subject, rest @ ..] => format!("{subject} is {not}{words} {}", rest.join(" and ")),
        }
    }
}

/// A phrasal skill (`pick_up`, `put_back`, `hang_up`, `turn_down`) said as English puts a
/// phrasal verb with its objects: the particle after the first ("pick the book up"), the second
/// where the particle puts it ("from the armchair", "out of the machine", "on the shelf").
fn phrasal_action(verb: &str, rest: &[String], names: &[String]) -> Option<String> {
    let [particle] = rest else { return None };
    if !PARTICLES.contains(&particle.as_str()) || !Lexicon::embedded().is_verb(&format!("{verb}_{particle}")) {
        return None;
    }
    let (first, others) = names.split_first()?;
    let mut phrase = format!("{verb} {first} {particle}");
    for (i, other) in others.iter().enumerate() {
        let joint = match (i, particle.as_str()) {
            (0, "up" | "down") => "from",
            (0, "out") => "of",
            (0, "off") => "",
            (0, _) => "on",
            _ => "and",
        };
        if !joint.is_empty() {
            phrase.push(' ');
            phrase.push_str(joint);
        }
        phrase.push(' ');
        phrase.push_str(other);
    }
    Some(phrase)
}

/// A skill without parameters, the room's own device: `fan_off` -> "switch the fan off",
/// `start_suction` -> "start the suction". `None` when the name is not of either shape.
fn device_action(words: &[String]) -> Option<String> {
    let lexicon = Lexicon::embedded();
    let (last, before) = words.split_last()?;
    // Words that are no verb and no particle: the device's name, known to the lexicon or not.
    let nouns =
        |ws: &[String]| !ws.is_empty() && ws.iter().all(|w| !lexicon.is_verb(w) && !PARTICLES.contains(&w.as_str()));
    // Not a phrasal verb of its own (`switch_off`).
    if matches!(last.as_str(), "on" | "off") && names_a_thing(before) && !lexicon.is_verb(&words.join("_")) {
        return Some(format!("switch the {} {last}", before.join(" ")));
    }
    let (verb, rest) = words.split_first()?;
    (lexicon.is_verb(verb) && nouns(rest) && !rest.iter().any(|w| PARTICLES.contains(&w.as_str())))
        .then(|| format!("{verb} the {}", rest.join(" ")))
}

/// Whether the words of a symbol before its last name a thing: no particle, and no verb said
/// with an object (`fan` of `fan_off`, not `turn fan` of `turn_fan_off`).
fn names_a_thing(words: &[String]) -> bool {
    !words.is_empty()
        && !words.iter().any(|w| PARTICLES.contains(&w.as_str()))
        && (words.len() == 1 || !Lexicon::embedded().is_verb(&words[0]))
}

/// A predicate without arguments that names a device and its state: `(suction_on)` -> "the
/// suction is on", `(fan_running)` false -> "the fan is not running".
fn device_state(predicate: &str, truth: bool) -> Option<String> {
    let lexicon = Lexicon::embedded();
    let words = lexical::tokens(predicate);
    let (state, device) = words.split_last()?;
    let stative = matches!(state.as_str(), "on" | "off" | "up" | "down" | "open" | "shut")
        || state.ends_with("ing")
        || lexicon.is_adjective(state)
        || lexicon.is_modifier(state);
    if !names_a_thing(device) || !stative {
        return None;
    }
    let head = device.last()?;
    let plural = head.len() > 3
        && head.ends_with('s')
        && !head.ends_with("ss")
        && (lexicon.base_form(head, crate::lexical::Pos::Noun).is_some_and(|base| base != *head)
            || lexicon.is_known_word(&head[..head.len() - 1]));
    let be = match (plural, truth) {
        (false, true) => "is",
        (false, false) => "is not",
        (true, true) => "are",
        (true, false) => "are not",
    };
    Some(format!("the {} {be} {state}", device.join(" ")))
}

/// Verb particles a phrasal skill's name may end in.
const PARTICLES: &[&str] = &["up", "down", "out", "off", "on", "in", "back", "away", "over"];

fn fill(template: &str, names: &[String]) -> String {
    let mut out = template.to_owned();
    for (i, name) in names.iter().enumerate() {
        out = out.replace(&format!("{{{i}}}"), name);
    }
    out
}

/// "mug green" -> "green mug": modifiers move before the other words, keeping their order.
/// The words of a symbol as a run of its description holds them, in the description's order
/// (and as it writes them), if some run of as many words is the same words in another order or
/// in the same one.
fn in_description_order(words: &[String], description: &str) -> Option<String> {
    if words.len() < 2 {
        return None;
    }
    let said: Vec<&str> = description.split_whitespace().collect();
    let key = |w: &str| w.trim_matches(|c: char| !c.is_alphanumeric()).to_lowercase();
    let mut wanted: Vec<String> = words.iter().map(|w| w.to_lowercase()).collect();
    wanted.sort();
    said.windows(words.len()).find_map(|window| {
        let mut found: Vec<String> = window.iter().map(|w| key(w)).collect();
        found.sort();
        (found == wanted).then(|| window.iter().map(|w| key(w)).collect::<Vec<_>>().join(" "))
    })
}

fn modifiers_first(words: &[String], lexicon: &Lexicon) -> String {
    let (modifiers, rest): (Vec<&String>, Vec<&String>) = words.iter().partition(|w| lexicon.is_modifier(w));
    modifiers.into_iter().chain(rest).cloned().collect::<Vec<_>>().join(" ")
}

/// Joins clauses as English does: "a", "a and b", "a, b and c".
pub fn join_and(parts: &[String]) -> String {
    match parts {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

/// Capitalises the first letter of a sentence.
pub fn capitalise(sentence: &str) -> String {
    let mut chars = sentence.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}
