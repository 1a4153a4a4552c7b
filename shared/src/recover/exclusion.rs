//! Which literals cannot hold together, read from the domain's own actions, in two tiers.
//!
//! First the mutex groups that invariant synthesis proves from the domain
//! ([`crate::invariants`]), kept when the current state satisfies them: grasp needs an empty
//! hand, empties it no more, and grasps, and every other action that grasps or frees the hand
//! does the same, so `(hand_empty)` and the `(grasped ?o)` atoms form a group of which at most
//! one is true. What a group says holds in every state the robot can reach.
//!
//! Then the hints of single actions, which a domain often means but does not enforce: an action
//! that needs `Q`, deletes it and adds `P` says that `P` and `Q` exclude each other, for the
//! objects the action binds. Placing a grasped object on a surface says that an object on a
//! surface is not grasped, although grasping it does not delete `on`. A hint is kept only if the
//! current state never has both true at once.
//!
//! A person asserting "you are holding the thermos" then also makes `(hand_empty)` false (a
//! group) and `(on thermos$3 table$7)` false (a hint), and the change says both were implied.

use crate::graph::{Grounder, State};
use crate::invariants::Invariants;
use crate::pddl::{Atom, Condition, Domain, EffectItem, Term};

/// The exclusions of a domain that the state does not contradict.
#[derive(Debug, Clone, Default)]
pub struct Exclusions {
    invariants: Invariants,
    hints: Hints,
}

impl Exclusions {
    pub fn new(domain: &Domain, grounder: &Grounder, state: &State) -> Self {
        let atoms = grounder.atoms(state);
        Exclusions { invariants: Invariants::new(domain, &atoms), hints: Hints::new(domain, &atoms) }
    }

    /// The true atoms that must become false when `atom` becomes true.
    pub fn conflicts(&self, atom: &Atom, atoms: &[Atom]) -> Vec<Atom> {
        let mut out = self.invariants.mutex_with(atom, atoms);
        out.extend(self.hints.conflicts(atom, atoms));
        out.sort();
        out.dedup();
        out
    }

    /// For a denied atom, the atom that must then hold: the two exclude each other over the
    /// same arguments (open and closed), as a proved group of two or as hints both ways, and the
    /// state has exactly one of them true for every object it mentions either of.
    pub fn complement(&self, atom: &Atom, atoms: &[Atom]) -> Option<Atom> {
        let other = match self.invariants.partner(atom) {
            Some(other) => other.to_owned(),
            None => return self.hints.complement(atom, atoms),
        };
        exactly_one(atom, &other, atoms).then(|| Atom { predicate: other, args: atom.args.clone() })
    }
}

/// Whether every object with an atom of `atom`'s predicate or of `other` has exactly one.
fn exactly_one(atom: &Atom, other: &str, atoms: &[Atom]) -> bool {
    let mut subjects: Vec<&Vec<String>> =
        atoms.iter().filter(|a| a.predicate == other || a.predicate == atom.predicate).map(|a| &a.args).collect();
    subjects.sort();
    subjects.dedup();
    subjects.iter().all(|args| {
        let has = |p: &str| atoms.iter().any(|a| a.predicate == p && a.args == **args);
        has(other) != has(&atom.predicate)
    })
}

/// The hints of single actions that the state does not contradict.
#[derive(Debug, Clone, Default)]
struct Hints {
    rules: Vec<Rule>,
}

/// An argument of the excluded literal: a position of the excluding one, a constant, or any.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Slot {
    Position(usize),
    Constant(String),
    Any,
}

/// `when(args) => not excluded(slots)`.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Rule {
    when: String,
    when_arity: usize,
    excluded: String,
    slots: Vec<Slot>,
}

fn top_level_atoms(condition: &Condition, out: &mut Vec<(String, Vec<Term>)>) {
    match condition {
        Condition::And(parts) => parts.iter().for_each(|p| top_level_atoms(p, out)),
        Condition::Atom { predicate, args } => out.push((predicate.clone(), args.clone())),
        _ => {}
    }
}

impl Hints {
    fn new(domain: &Domain, atoms: &[Atom]) -> Self {
        let mut rules: Vec<Rule> = Vec::new();
        for action in &domain.actions {
            let mut needs = Vec::new();
            top_level_atoms(&action.precondition, &mut needs);
            let adds: Vec<_> =
                action.effects.iter().filter_map(|e| if let EffectItem::Add(a) = e { Some(a) } else { None }).collect();
            let dels: Vec<_> =
                action.effects.iter().filter_map(|e| if let EffectItem::Del(a) = e { Some(a) } else { None }).collect();
            for add in &adds {
                for del in &dels {
                    if !needs.iter().any(|(p, args)| *p == del.predicate && *args == del.args)
                        || add.predicate == del.predicate && add.args == del.args
                    {
                        continue;
                    }
                    let mut slots = Vec::new();
                    let mut complete = true;
                    for term in &del.args {
                        match term {
                            Term::Const(c) => slots.push(Slot::Constant(c.clone())),
                            Term::Var(v) => match add.args.iter().position(|t| *t == Term::Var(v.clone())) {
                                Some(i) => slots.push(Slot::Position(i)),
                                None => {
                                    // A variable the added literal does not fix: only a literal
                                    // with no arguments (an empty hand) may exclude all of them.
                                    complete = false;
                                    slots.push(Slot::Any);
                                }
                            },
                        }
                    }
                    if !complete && !add.args.is_empty() {
                        continue;
                    }
                    let rule = Rule {
                        when: add.predicate.clone(),
                        when_arity: add.args.len(),
                        excluded: del.predicate.clone(),
                        slots,
                    };
                    if !rules.contains(&rule) {
                        rules.push(rule);
                    }
                }
            }
        }
        rules.retain(|rule| {
            atoms.iter().filter(|a| a.predicate == rule.when).all(|a| excluded_by(rule, a, atoms).is_empty())
        });
        Hints { rules }
    }

    /// The true atoms that must become false when `atom` becomes true.
    fn conflicts(&self, atom: &Atom, atoms: &[Atom]) -> Vec<Atom> {
        let mut out: Vec<Atom> = Vec::new();
        for rule in &self.rules {
            // `atom` excludes ...
            if rule.when == atom.predicate && rule.when_arity == atom.args.len() {
                out.extend(excluded_by(rule, atom, atoms));
            }
            // ... and is excluded by.
            if rule.excluded == atom.predicate && rule.slots.len() == atom.args.len() {
                for candidate in atoms.iter().filter(|a| a.predicate == rule.when && a.args.len() == rule.when_arity) {
                    if excluded_by(rule, candidate, std::slice::from_ref(atom)).contains(atom) {
                        out.push(candidate.clone());
                    }
                }
            }
        }
        out.retain(|a| a != atom);
        out.sort();
        out.dedup();
        out
    }

    /// For a denied atom, the atom that must then hold: the pair excludes each other both ways
    /// over the same arguments (open and closed), and the state has exactly one of them true
    /// for every object it mentions either of.
    fn complement(&self, atom: &Atom, atoms: &[Atom]) -> Option<Atom> {
        let identity = |r: &Rule| {
            r.slots.iter().enumerate().all(|(i, s)| *s == Slot::Position(i)) && r.slots.len() == r.when_arity
        };
        let partner = self.rules.iter().find(|r| {
            r.excluded == atom.predicate
                && identity(r)
                && r.when_arity == atom.args.len()
                && self
                    .rules
                    .iter()
                    .any(|back| back.when == atom.predicate && back.excluded == r.when && identity(back))
        })?;
        let other = &partner.when;
        exactly_one(atom, other, atoms).then(|| Atom { predicate: other.clone(), args: atom.args.clone() })
    }
}

/// The true atoms among `atoms` that `rule` says `when` excludes.
fn excluded_by(rule: &Rule, when: &Atom, atoms: &[Atom]) -> Vec<Atom> {
    atoms
        .iter()
        .filter(|a| {
            a.predicate == rule.excluded
                && a.args.len() == rule.slots.len()
                && rule.slots.iter().zip(&a.args).all(|(slot, arg)| match slot {
                    Slot::Position(i) => when.args.get(*i) == Some(arg),
                    Slot::Constant(c) => c == arg,
                    Slot::Any => true,
                })
        })
        .cloned()
        .collect()
}
