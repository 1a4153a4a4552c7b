//! Recovery case 2 (`D_SA`): the person says a state is different ("but the microwave is
//! open!"); the claim is grounded in the domain's predicates and the world model's ids only,
//! its contradictions are resolved by the domain's own structure, and the state is overwritten.

use super::{Exclusions, Outcome, RecoverOptions};
use crate::explain::class_candidates;
use crate::naming::{Namer, join_and};
use crate::oracle::{Candidate, Claim, MatchKind, ObjectPhrase, Oracle, OracleError, choose_checked};
use crate::pddl::Atom;
use crate::scene::Scene;
use crate::sexpr::parse_literal;
use crate::wire::{ChangeOp, Explanation, RecoveryCase, StateChange};

/// At most this many claims of one rebuttal are read.
const MAX_CLAIMS: usize = 8;

pub(crate) fn overwrite(
    scene: &Scene,
    explanation: &Explanation,
    rebuttal: &str,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
) -> Result<Outcome, OracleError> {
    let case = RecoveryCase::StateOverwrite;
    let parts = oracle.read_rebuttal(rebuttal)?;
    if parts.claims.is_empty() {
        return Ok(Outcome::refused(
            case,
            "I did not understand which state is different; you could say, for example, \"the microwave is open\""
                .into(),
        ));
    }
    let context = Context::new(scene, explanation);
    let namer = Namer::new(scene, options.explain.use_dictionary);
    let mut asserted: Vec<(Atom, bool)> = Vec::new();
    let mut problems: Vec<String> = Vec::new();
    for claim in parts.claims.iter().take(MAX_CLAIMS) {
        match ground_claim(scene, &context, claim, oracle, options, &namer)? {
            // A later clause that says the opposite of an earlier one about the same state
            // ("it isn't bolted, I slid the bolt back") is not read as a second claim.
            Ok(literal) => {
                if !asserted.iter().any(|(atom, _)| *atom == literal.0) {
                    asserted.push(literal);
                }
            }
            Err(problem) => problems.push(problem),
        }
    }
    if asserted.is_empty() {
        return Ok(Outcome::refused(case, format!("I left my model as it was: {}", join_and(&problems))));
    }
    // A rebuttal answers the explanation: when a claim says that a precondition the robot just
    // named as unmet holds, the other clauses are the person's evidence for it ("the light on
    // it is lit", "I undid it earlier") and add no states of their own.
    if asserted.iter().any(|literal| context.unmet.contains(literal)) {
        asserted.retain(|(atom, _)| context.mentions(atom));
    }

    let exclusions = Exclusions::new(&scene.domain, &scene.grounder, &scene.state);
    let mut atoms = scene.grounder.atoms(&scene.state);
    let mut changes: Vec<StateChange> = Vec::new();
    let mut said: Vec<String> = Vec::new();
    let mut implied: Vec<String> = Vec::new();
    let mut agreed: Vec<String> = Vec::new();
    let change =
        |op, atom: &Atom, reason: &str| StateChange { op, literal: atom.to_string(), reason: reason.to_owned() };
    for (atom, truth) in &asserted {
        let holds = atoms.contains(atom);
        if holds == *truth {
            agreed.push(namer.literal(atom, *truth));
            continue;
        }
        said.push(namer.literal(atom, *truth));
        if *truth {
            changes.push(change(ChangeOp::Add, atom, "asserted"));
            atoms.push(atom.clone());
            for conflict in exclusions.conflicts(atom, &atoms) {
                changes.push(change(ChangeOp::Del, &conflict, "implied"));
                let sentence = namer.literal(&conflict, false);
                if !said.contains(&sentence) && !implied.contains(&sentence) {
                    implied.push(sentence);
                }
                atoms.retain(|a| *a != conflict);
            }
        } else {
            let complement = exclusions.complement(atom, &atoms);
            changes.push(change(ChangeOp::Del, atom, "asserted"));
            atoms.retain(|a| a != atom);
            if let Some(other) = complement.filter(|c| !atoms.contains(c)) {
                changes.push(change(ChangeOp::Add, &other, "implied"));
                let sentence = namer.literal(&other, true);
                if !said.contains(&sentence) && !implied.contains(&sentence) {
                    implied.push(sentence);
                }
                atoms.push(other);
            }
        }
    }
    let mut text = String::new();
    if !said.is_empty() {
        text.push_str(&format!("Thanks, I have updated my model: {}", join_and(&said)));
        if !implied.is_empty() {
            text.push_str(&format!(", so {}", join_and(&implied)));
        }
        text.push('.');
    }
    if !agreed.is_empty() {
        text.push_str(&format!(" I already believed that {}.", join_and(&agreed)));
    }
    if !problems.is_empty() {
        text.push_str(&format!(" I did not change anything else: {}.", join_and(&problems)));
    }
    Ok(Outcome {
        case,
        state_changes: changes,
        added_instances: Vec::new(),
        movement_suggestion: None,
        explanation: text.trim().to_owned(),
        refusal: None,
        wanted: explanation.blocked_action.clone(),
    })
}

/// What the explanation already said: the likeliest subjects of a rebuttal.
struct Context {
    /// The unmet preconditions, as (atom, needed truth).
    unmet: Vec<(Atom, bool)>,
    /// The arguments of the blocked action.
    blocked_args: Vec<String>,
    /// Only the unmet states are candidates (a claim about a thing the robot does not know).
    only_unmet: bool,
}

impl Context {
    fn new(scene: &Scene, explanation: &Explanation) -> Self {
        let unmet = explanation
            .unmet_preconditions
            .iter()
            .filter_map(|u| parse_literal(u).ok())
            .map(|l| (l.atom, l.positive))
            .filter(|(a, _)| scene.grounder.check_atom(a).is_ok())
            .collect();
        let blocked_args = explanation
            .blocked_action
            .as_deref()
            .map(|b| b.trim_matches(['(', ')']).split_whitespace().skip(1).map(str::to_owned).collect())
            .unwrap_or_default();
        Context { unmet, blocked_args, only_unmet: false }
    }

    fn mentions(&self, atom: &Atom) -> bool {
        self.unmet.iter().any(|(a, _)| a == atom)
    }
}

/// The world-model instances a phrase may mean.
fn instances(
    scene: &Scene,
    phrase: &ObjectPhrase,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
) -> Result<Result<Vec<String>, String>, OracleError> {
    let candidates = class_candidates(scene, options.explain.use_dictionary);
    if candidates.is_empty() {
        return Ok(Err(format!("I know no objects, so not {}", phrase.text)));
    }
    let chosen = choose_checked(oracle, MatchKind::ObjectClass, &phrase.text, &candidates)?;
    let ids: Vec<String> = chosen
        .iter()
        .flat_map(|&i| scene.instances_of(&candidates[i].symbol).map(|inst| inst.id.clone()).collect::<Vec<_>>())
        .collect();
    if ids.is_empty() {
        return Ok(Err(format!("I don't know of any {} here", phrase.text)));
    }
    Ok(Ok(ids))
}

/// Whether a predicate's name has a word of the phrase (`cell_in` for "the spare cell"), a
/// plural said for a singular too ("the cells" for `cell_in`).
fn names_part(predicate: &str, phrase: &str) -> bool {
    let words = crate::lexical::tokens(predicate);
    let lexicon = crate::lexical::Lexicon::embedded();
    phrase.split_whitespace().any(|w| {
        let lemma = lexicon.lemma(w);
        words.iter().any(|p| p == w || *p == lemma)
    })
}

/// [`names_part`], or a word of the name said by the noun it is made from (`padlocked` for "the
/// padlock"), or a name's word that is a clipped form of the phrase's word (`combo` for "the
/// combination", `temp` for "the temperature").
fn names_state(predicate: &str, phrase: &str) -> bool {
    if names_part(predicate, phrase) {
        return true;
    }
    let words = crate::lexical::tokens(predicate);
    let lexicon = crate::lexical::Lexicon::embedded();
    let bases: Vec<String> = words.iter().filter_map(|p| lexicon.base_form(p, crate::lexical::Pos::Verb)).collect();
    phrase.split_whitespace().any(|w| {
        let lemma = lexicon.lemma(w);
        bases.contains(&lemma) || words.iter().any(|p| clipped(p, &lemma))
    })
}

/// Whether `short` is a clipped form of `word`: its beginning, or its beginning and a final
/// `-o` or `-y` ("combo" of "combination", "telly" is not: the stem must begin the word).
fn clipped(short: &str, word: &str) -> bool {
    let stem = short.strip_suffix(['o', 'y']).filter(|s| s.len() >= 3).unwrap_or(short);
    stem.len() >= 4 && word.len() >= stem.len() + 3 && word.starts_with(stem)
}

/// Particles of position that say whether a state named by its thing holds: "the child lock is
/// on", "the batteries are in", "I've taken the padlock off". A closed class of English.
const HOLDING: &[&str] = &["on", "in", "up", "across"];
const NOT_HOLDING: &[&str] = &["off", "out", "down", "away"];

/// A state named by a noun: the claim's thing names a word of a predicate ("the child lock" of
/// `child_lock`, "the socket" of `socket_live`) and its state only says whether it holds: a
/// particle of position ("on", "off", "plugged in", "taken off") or the predicate's other word
/// ("the combination's not set" of `combo_set`). The literal among `literals` whose predicate
/// the phrase names, an unmet precondition first; `None` when the state says no such thing or
/// the phrase names no one literal.
fn named_state(context: &Context, phrase: &str, claim: &Claim, literals: &[Atom]) -> Option<(Atom, bool)> {
    let lexicon = crate::lexical::Lexicon::embedded();
    let last = claim.state.split_whitespace().last()?;
    let value = |w: &str| lexicon.modifier(w).map(|m| lexicon.modifier_name(m));
    let said = |predicate: &str| {
        // A predicate said by a state word of its own of a dimension no particle says ("open"
        // of `drawer_open`; "on" and "off" are values of power) is not said by a particle ("the
        // drawer's out" may be a drawer taken out).
        let particle_dimension =
            |d: &str| HOLDING.iter().chain(NOT_HOLDING).any(|p| value(p).is_some_and(|(pd, _)| pd == d));
        let own: Vec<(&str, &str)> = crate::lexical::tokens(predicate).iter().filter_map(|p| value(p)).collect();
        let particle = HOLDING.contains(&last) || NOT_HOLDING.contains(&last);
        if particle && !own.is_empty() && !own.iter().any(|(d, _)| particle_dimension(d)) {
            return None;
        }
        if HOLDING.contains(&last) {
            Some(true)
        } else if NOT_HOLDING.contains(&last) {
            Some(false)
        } else {
            // The predicate's other word ("set" of `combo_set`), or the thing that is in or at
            // the claim's thing ("there's power to the bar" of `bar_power`).
            let words = crate::lexical::tokens(predicate);
            let named = claim.state.split_whitespace().any(|w| {
                let lemma = lexicon.lemma(w);
                words.iter().any(|p| p == w || *p == lemma)
            });
            if named {
                return Some(true);
            }
            // A value of the same dimension as a word of the predicate ("lit" of
            // `taper_burning`, both "on"), or its other value ("unlit").
            claim.state.split_whitespace().filter_map(value).find_map(|(dimension, said)| {
                words.iter().filter_map(|p| value(p)).find(|(d, _)| *d == dimension).map(|(_, v)| v == said)
            })
        }
    };
    let named: Vec<(&Atom, bool)> = literals
        .iter()
        .filter(|a| names_state(&a.predicate, phrase))
        .filter_map(|a| said(&a.predicate).map(|holds| (a, holds)))
        .collect();
    let unmet: Vec<(&Atom, bool)> = named.iter().copied().filter(|(a, _)| context.mentions(a)).collect();
    let (atom, holds) = match (unmet.as_slice(), named.as_slice()) {
        ([one], _) | ([], [one]) => *one,
        _ => return None,
    };
    Some((atom.clone(), holds != claim.negated))
}

/// A claim grounded against only the `unmet` states given (none: no literal), kept when it is
/// one of them: how a claim about a thing the robot does not know can still answer the
/// explanation.
fn ground_on(
    scene: &Scene,
    unmet: Vec<(Atom, bool)>,
    blocked_args: Vec<String>,
    claim: &Claim,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
    namer: &Namer<'_>,
) -> Result<Option<(Atom, bool)>, OracleError> {
    if unmet.is_empty() {
        return Ok(None);
    }
    let context = Context { unmet, blocked_args, only_unmet: true };
    Ok(match ground_claim(scene, &context, claim, oracle, options, namer)? {
        Ok(found) if context.mentions(&found.0) => Some(found),
        _ => None,
    })
}

/// One claim as a literal over the scene's predicates and ids, or why it cannot be. A state of
/// a dimension whose two values deny each other is read as said (the reader says it by the
/// positive value: "the lid's off" is "not on"), else, when only that answers the explanation, by
/// the other value, of a predicate named by it: "off" of `lid_off`.
fn ground_claim(
    scene: &Scene,
    context: &Context,
    claim: &Claim,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
    namer: &Namer<'_>,
) -> Result<Result<(Atom, bool), String>, OracleError> {
    let found = ground_said(scene, context, claim, oracle, options, namer)?;
    if matches!(&found, Ok(literal) if context.unmet.contains(literal)) {
        return Ok(found);
    }
    let Some(contrary) = contrary_claim(claim) else { return Ok(found) };
    // A predicate named by the other value or by a word of the same value ("shut" of
    // `kiln_shut` for "closed").
    let lexicon = crate::lexical::Lexicon::embedded();
    let word = contrary.state.split_whitespace().last().unwrap_or_default();
    let value = lexicon.modifier(word).map(|m| lexicon.modifier_name(m));
    let named_by = |atom: &Atom| {
        crate::lexical::tokens(&atom.predicate)
            .iter()
            .any(|t| t == word || (value.is_some() && lexicon.modifier(t).map(|m| lexicon.modifier_name(m)) == value))
    };
    // A claim that grounds as said in nothing, said by the other value of a predicate named by
    // that value ("the bucket's full" of `bucket_empty`, "the cover's off" of `cover_on`), means
    // that predicate, whether or not it answers the explanation.
    let unfound = found.is_err();
    Ok(match ground_said(scene, context, &contrary, oracle, options, namer)? {
        Ok(literal) if (unfound || context.unmet.contains(&literal)) && named_by(&literal.0) => Ok(literal),
        _ => found,
    })
}

/// The claim said by the other value of its state's two ("not on" as "off"; "the cover off" as
/// not "the cover on"), or `None`.
fn contrary_claim(claim: &Claim) -> Option<Claim> {
    if claim.other.is_some() {
        return None;
    }
    let lexicon = crate::lexical::Lexicon::embedded();
    let (before, last) = match claim.state.rsplit_once(' ') {
        Some((before, last)) => (Some(before), last),
        None => (None, claim.state.as_str()),
    };
    let other = lexicon.opposite_value(lexicon.modifier(last)?)?;
    let state = before.map_or_else(|| other.to_owned(), |b| format!("{b} {other}"));
    Some(Claim { state, negated: !claim.negated, ..claim.clone() })
}

/// [`ground_claim`] for the state as said.
fn ground_said(
    scene: &Scene,
    context: &Context,
    claim: &Claim,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
    namer: &Namer<'_>,
) -> Result<Result<(Atom, bool), String>, OracleError> {
    let grounder = &scene.grounder;
    let subjects = match &claim.subject {
        Some(phrase) => match instances(scene, phrase, oracle, options)? {
            Ok(ids) => ids,
            Err(problem) => {
                if claim.other.is_none() {
                    // "The wall socket is on" for an unmet `(mains_on)`: a thing the robot does
                    // not know may carry a state of the world that has no object.
                    // "The socket's on" for an unmet `(socket_live)`: the thing names the state.
                    let unmet: Vec<Atom> = context
                        .unmet
                        .iter()
                        .map(|(a, _)| a.clone())
                        .filter(|a| a.args.iter().all(|x| context.blocked_args.contains(x)))
                        .collect();
                    if let Some(found) = named_state(context, &phrase.text, claim, &unmet) {
                        return Ok(Ok(found));
                    }
                    let world: Vec<(Atom, bool)> =
                        context.unmet.iter().filter(|(a, _)| a.args.is_empty()).cloned().collect();
                    let general = Claim { subject: None, ..claim.clone() };
                    // A state said by a word of its family only ("on" of `mains_live`) is the
                    // world's when the thing is the supply itself ("the power's on").
                    let lexicon = crate::lexical::Lexicon::embedded();
                    let supply =
                        phrase.text.split_whitespace().any(|w| lexicon.has_class(w, crate::lexical::WordClass::Supply));
                    if let Some(found) = ground_on(scene, world, Vec::new(), &general, oracle, options, namer)?
                        && (supply || names_part(&found.0.predicate, &claim.state))
                    {
                        return Ok(Ok(found));
                    }
                    // "The spare cell is in" for an unmet `(cell_in ...)` of the blocked action: a
                    // thing the robot does not know may be a part of the thing the explanation
                    // was about, its name a word of the unmet state's predicate; the state is then
                    // said by the part's name and the claimed state together.
                    let parts: Vec<(Atom, bool)> = context
                        .unmet
                        .iter()
                        .filter(|(a, _)| !a.args.is_empty() && a.args.iter().all(|x| context.blocked_args.contains(x)))
                        .filter(|(a, _)| names_part(&a.predicate, &phrase.text))
                        .cloned()
                        .collect();
                    let general =
                        Claim { subject: None, state: format!("{} {}", phrase.text, claim.state), ..claim.clone() };
                    let blocked_args = context.blocked_args.clone();
                    if let Some(found) = ground_on(scene, parts, blocked_args, &general, oracle, options, namer)? {
                        return Ok(Ok(found));
                    }
                }
                return Ok(Err(problem));
            }
        },
        None => Vec::new(),
    };
    // "The enlarger's lamp is on" for an unmet `(lamp_lit enlarger$1)` when the words mean
    // another thing (a lamp): a phrase that names an unmet state of the blocked action's
    // objects, with a state that only says whether it holds, and whose other words name the
    // blocked action's object, means that state.
    if claim.other.is_none()
        && let Some(phrase) = &claim.subject
        && !subjects.iter().any(|s| context.blocked_args.contains(s))
    {
        let unmet: Vec<Atom> = context
            .unmet
            .iter()
            .map(|(a, _)| a.clone())
            .filter(|a| !a.args.is_empty() && a.args.iter().all(|x| context.blocked_args.contains(x)))
            .collect();
        if let Some(found) = named_state(context, &phrase.text, claim, &unmet) {
            let owner: Vec<&str> =
                phrase.text.split_whitespace().filter(|w| !names_state(&found.0.predicate, w)).collect();
            let owner = ObjectPhrase { text: owner.join(" "), role: None };
            if !owner.text.is_empty()
                && let Ok(ids) = instances(scene, &owner, oracle, options)?
                && ids.iter().any(|id| found.0.args.contains(id))
            {
                return Ok(Ok(found));
            }
        }
    }
    // "It's full to the line", "the power's on at the wall": a state said before a phrase that
    // relates it to nothing (no subject, or a thing the robot does not know) is a state of its
    // own; the phrase only says how or where.
    let own_state = claim.other.as_ref().and_then(|p| p.role.as_deref()).is_some_and(|role| claim.state != role);
    let own = Claim { other: None, ..claim.clone() };
    if own_state && claim.subject.is_none() {
        return ground_said(scene, context, &own, oracle, options, namer);
    }
    let others = match &claim.other {
        Some(phrase) => match instances(scene, phrase, oracle, options)? {
            Ok(ids) => ids,
            Err(_) if own_state => return ground_said(scene, context, &own, oracle, options, namer),
            Err(problem) => return Ok(Err(problem)),
        },
        None => Vec::new(),
    };
    // Every literal the claim could be: predicates whose arguments the subject (and the other
    // object) fill by type. Without a subject ("but it is open", "your hand is empty"): the
    // predicates without arguments, and those over the blocked action's objects.
    let mut literals: Vec<Atom> = Vec::new();
    let fits = |atom: &Atom| grounder.check_atom(atom).is_ok();
    for predicate in &scene.domain.predicates {
        let arity = predicate.parameters.len();
        let mut push = |args: Vec<String>| {
            let atom = Atom { predicate: predicate.name.clone(), args };
            if fits(&atom) && !literals.contains(&atom) {
                literals.push(atom);
            }
        };
        match (arity, claim.subject.is_some(), claim.other.is_some()) {
            // "It's on!" about the glue gun the explanation was about: a state of the room only
            // when the explanation named that state, or named none of the room's and was about
            // no object.
            (0, false, false)
                if context.unmet.iter().any(|(a, _)| a.predicate == predicate.name)
                    || (context.blocked_args.is_empty() && !context.unmet.iter().any(|(a, _)| a.args.is_empty())) =>
            {
                push(Vec::new())
            }
            (1, true, false) => subjects.iter().for_each(|s| push(vec![s.clone()])),
            // "your hand is empty" is about the robot, not about the objects.
            (1, false, false) if !claim.robot => context.blocked_args.iter().for_each(|s| push(vec![s.clone()])),
            (2, true, true) => {
                for s in &subjects {
                    for o in &others {
                        push(vec![s.clone(), o.clone()]);
                    }
                }
            }
            _ => {}
        }
    }
    if context.only_unmet {
        literals.retain(|a| context.mentions(a));
    }
    let about = claim.subject.as_ref().map_or("it".to_owned(), |p| format!("the {}", p.text));
    if literals.is_empty() {
        return Ok(Err(format!("nothing I know of can be \"{}\" about {about}", claim.state)));
    }
    // The states those literals can be in, as the oracle's candidates.
    let mut predicates: Vec<&str> = literals.iter().map(|a| a.predicate.as_str()).collect();
    predicates.sort_unstable();
    predicates.dedup();
    let mut candidates: Vec<(Candidate, String, bool)> = Vec::new();
    for predicate in predicates {
        let (positive, negative) = namer.state_phrases(predicate);
        candidates.push((Candidate::new(predicate).described(positive), predicate.to_owned(), true));
        if let Some(negative) = negative {
            candidates.push((
                Candidate::new(format!("not {predicate}")).described(negative),
                predicate.to_owned(),
                false,
            ));
        }
    }
    let offered: Vec<Candidate> = candidates.iter().map(|(c, _, _)| c.clone()).collect();
    let chosen = choose_checked(oracle, MatchKind::State, &claim.state, &offered)?;
    // A rebuttal answers the explanation: a thing that names an unmet precondition's predicate
    // ("the hasp" of `hasp_fastened`, "the gas" of a world state `gas_on` when the gas hob is a
    // known thing), with a state that only says whether it holds ("isn't done up", "is on"),
    // means that precondition, before a state of the thing's own that the words also fit.
    let answering = |literal: &(Atom, bool)| context.mentions(&literal.0);
    let unmet_named: Vec<Atom> =
        context.unmet.iter().map(|(a, _)| a.clone()).filter(|a| a.args.is_empty() || literals.contains(a)).collect();
    let named = claim.subject.as_ref().and_then(|phrase| named_state(context, &phrase.text, claim, &unmet_named));
    if let Some(found) = named.filter(answering) {
        let chosen_answers = chosen.iter().any(|&i| {
            let (_, predicate, truth) = &candidates[i];
            literals.iter().any(|a| a.predicate == *predicate && answering(&(a.clone(), *truth)))
        });
        if !chosen_answers {
            return Ok(Ok(found));
        }
    }
    if chosen.is_empty()
        && let Some(phrase) = &claim.subject
        && let Some(found) = named_state(context, &phrase.text, claim, &literals)
    {
        return Ok(Ok(found));
    }
    // "It's on, you can hear it whirring" for an unmet `(fan_spinning)`: "on" or "off" said of
    // the thing the explanation was about, which has one unmet state, is that state.
    if chosen.is_empty()
        && claim.subject.is_none()
        && claim.other.is_none()
        && !claim.robot
        && let [(atom, _)] = context.unmet.as_slice()
        && matches!(claim.state.trim(), "on" | "off")
    {
        let on = claim.state.trim() == "on";
        return Ok(Ok((atom.clone(), on != claim.negated)));
    }
    if chosen.is_empty() {
        return Ok(Err(format!("I know no state \"{}\" for {about}", claim.state)));
    }
    // Each chosen state with the literals it fits; the explanation's unmet preconditions first.
    let mut options_found: Vec<(Atom, bool)> = Vec::new();
    for &i in &chosen {
        let (_, predicate, truth) = &candidates[i];
        let truth = *truth != claim.negated;
        for atom in literals.iter().filter(|a| a.predicate == *predicate) {
            options_found.push((atom.clone(), truth));
        }
    }
    let preferred: Vec<(Atom, bool)> = options_found.iter().filter(|(a, _)| context.mentions(a)).cloned().collect();
    let pick = if preferred.len() == 1 { preferred } else { options_found };
    match pick.as_slice() {
        [one] => Ok(Ok(one.clone())),
        [] => Ok(Err(format!("I know no state \"{}\" for {about}", claim.state))),
        several => {
            let described: Vec<String> = several.iter().map(|(a, t)| namer.literal(a, *t)).collect();
            Ok(Err(format!("I am not sure whether you mean that {}", described.join(" or that "))))
        }
    }
}
