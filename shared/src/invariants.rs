//! Mutual exclusions derived from the domain, as planners derive them: mutex groups found by
//! invariant synthesis in the style of Fast Downward's translator (Helmert, "Concise
//! finite-domain representations for PDDL planning tasks", 2009), simplified.
//!
//! A candidate group is a set of predicates, each with its arguments split into the group's
//! parameters and at most one counted argument. It claims that for every value of the
//! parameters, at most one of its atoms is true: `{(hand_empty), (grasped *)}` (the hand holds
//! at most one thing, or is empty), `{(open ?x), (closed ?x)}`. The claim is proved by induction
//! over the domain's actions: every add effect that can put a second atom into an instance must be
//! balanced by a delete effect of the same instance whose atom the precondition requires. A
//! candidate that fails on an action is refined by adding the predicate of one of that action's
//! deleted preconditions, as the translator does, and tried again.
//!
//! What is proved holds in every state reachable from a state that satisfies the groups, so the
//! groups are then checked against the state at hand ([`Invariants::new`]): a group that the
//! state already breaks is not one of this problem's invariants and is dropped.
//!
//! The simplifications keep it sound: only unconditional, top-level effects balance; an add
//! effect of a group's predicate inside a conditional or quantified effect refutes the group;
//! two add effects that may land in the same instance refute it.

use crate::pddl::{Atom, Condition, Domain, EffectItem, Term};
use std::collections::{BTreeSet, HashMap, HashSet, VecDeque};

/// How many candidate groups are tried at most: enough for every IPC domain's groups, and a
/// bound on the time a pathological domain can take.
const MAX_CANDIDATES: usize = 5_000;

/// One predicate of a mutex group.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Part {
    pub predicate: String,
    pub arity: usize,
    /// For each parameter of the group, the argument position that holds it; the position not
    /// listed (if any) is the counted one.
    pub positions: Vec<usize>,
}

impl Part {
    /// The group instance an atom of this part belongs to: its arguments at the parameters.
    fn instance<'t, X>(&self, args: &'t [X]) -> Vec<&'t X> {
        self.positions.iter().map(|&p| &args[p]).collect()
    }

    fn has_counted(&self) -> bool {
        self.positions.len() < self.arity
    }
}

/// A set of predicates of which at most one atom is true for each value of the parameters.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct MutexGroup {
    pub parameters: usize,
    /// Sorted by predicate; a predicate appears at most once.
    pub parts: Vec<Part>,
}

impl MutexGroup {
    fn part(&self, predicate: &str, arity: usize) -> Option<&Part> {
        self.parts.iter().find(|p| p.predicate == predicate && p.arity == arity)
    }

    /// One part and no counted argument: "at most one of one atom", which says nothing.
    fn is_trivial(&self) -> bool {
        self.parts.len() == 1 && !self.parts[0].has_counted()
    }

    /// The same group with its parts sorted and its parameters numbered in order of first use.
    fn canonical(mut self) -> MutexGroup {
        self.parts.sort();
        let mut renumber: Vec<Option<usize>> = vec![None; self.parameters];
        let mut next = 0;
        for part in &self.parts {
            let mut by_position: Vec<(usize, usize)> =
                part.positions.iter().enumerate().map(|(j, &pos)| (pos, j)).collect();
            by_position.sort_unstable();
            for (_, j) in by_position {
                if renumber[j].is_none() {
                    renumber[j] = Some(next);
                    next += 1;
                }
            }
        }
        for part in &mut self.parts {
            let mut positions = vec![0; part.positions.len()];
            for (j, &pos) in part.positions.iter().enumerate() {
                positions[renumber[j].unwrap_or(j)] = pos;
            }
            part.positions = positions;
        }
        self.parts.sort();
        self
    }
}

/// An atom of an action schema, with its terms.
type Lifted<'d> = (&'d str, &'d [Term]);

fn top_level_atoms<'d>(condition: &'d Condition, out: &mut Vec<Lifted<'d>>) {
    match condition {
        Condition::And(parts) => parts.iter().for_each(|p| top_level_atoms(p, out)),
        Condition::Atom { predicate, args } => out.push((predicate, args)),
        _ => {}
    }
}

/// The predicates added by effects nested in `when` or `forall`.
fn nested_adds<'d>(effects: &'d [EffectItem], nested: bool, out: &mut Vec<&'d str>) {
    for effect in effects {
        match effect {
            EffectItem::Add(a) if nested => out.push(&a.predicate),
            EffectItem::Add(_) | EffectItem::Del(_) => {}
            EffectItem::When { effects, .. } | EffectItem::Forall { effects, .. } => nested_adds(effects, true, out),
        }
    }
}

/// The terms of an atom, by reference.
fn terms(args: &[Term]) -> Vec<&Term> {
    args.iter().collect()
}

/// Whether two lists of terms may denote the same objects in some grounding.
fn unifiable(a: &[&Term], b: &[&Term]) -> bool {
    a.iter().zip(b).all(|(x, y)| match (x, y) {
        (Term::Const(c), Term::Const(d)) => c == d,
        _ => true,
    })
}

/// Why a candidate is not a group: refuted outright, or with refinements worth trying.
enum Failure {
    Refuted,
    Refine(Vec<MutexGroup>),
}

/// The domain's mutex groups (trivial ones left out), proved from its actions alone.
pub fn synthesize(domain: &Domain) -> Vec<MutexGroup> {
    let mut added: BTreeSet<(&str, usize)> = BTreeSet::new();
    for action in &domain.actions {
        collect_adds(&action.effects, &mut added);
    }
    let mut queue: VecDeque<MutexGroup> = VecDeque::new();
    for &(predicate, arity) in &added {
        let all: Vec<usize> = (0..arity).collect();
        let mut starts = vec![all.clone()];
        starts.extend((0..arity).map(|counted| all.iter().copied().filter(|&p| p != counted).collect()));
        for positions in starts {
            let parameters = positions.len();
            queue.push_back(
                MutexGroup { parameters, parts: vec![Part { predicate: predicate.to_owned(), arity, positions }] }
                    .canonical(),
            );
        }
    }
    let mut seen: HashSet<MutexGroup> = queue.iter().cloned().collect();
    let mut groups = Vec::new();
    let mut tried = 0;
    while let Some(candidate) = queue.pop_front() {
        tried += 1;
        if tried > MAX_CANDIDATES {
            break;
        }
        match prove(domain, &candidate) {
            Ok(()) => groups.push(candidate),
            Err(Failure::Refuted) => {}
            Err(Failure::Refine(refinements)) => {
                for refined in refinements {
                    let refined = refined.canonical();
                    if seen.insert(refined.clone()) {
                        queue.push_back(refined);
                    }
                }
            }
        }
    }
    // A group contained in a larger proved one says nothing more.
    groups.retain(|g| !g.is_trivial());
    let mut kept: Vec<MutexGroup> = Vec::new();
    groups.sort_by_key(|g| std::cmp::Reverse(g.parts.len()));
    for group in groups {
        if !kept.iter().any(|k| subsumes(k, &group)) {
            kept.push(group);
        }
    }
    kept.sort();
    kept
}

/// Whether `big` has every part of `small`, with the same parameters.
fn subsumes(big: &MutexGroup, small: &MutexGroup) -> bool {
    big.parameters == small.parameters && small.parts.iter().all(|p| big.parts.contains(p))
}

fn collect_adds<'d>(effects: &'d [EffectItem], out: &mut BTreeSet<(&'d str, usize)>) {
    for effect in effects {
        match effect {
            EffectItem::Add(a) => {
                out.insert((&a.predicate, a.args.len()));
            }
            EffectItem::Del(_) => {}
            EffectItem::When { effects, .. } | EffectItem::Forall { effects, .. } => collect_adds(effects, out),
        }
    }
}

/// Checks every action against the candidate.
fn prove(domain: &Domain, group: &MutexGroup) -> Result<(), Failure> {
    for action in &domain.actions {
        let mut needs = Vec::new();
        top_level_atoms(&action.precondition, &mut needs);
        let mut nested = Vec::new();
        nested_adds(&action.effects, false, &mut nested);
        if nested.iter().any(|p| group.parts.iter().any(|part| part.predicate == *p)) {
            return Err(Failure::Refuted);
        }
        let adds: Vec<Lifted> = action
            .effects
            .iter()
            .filter_map(|e| if let EffectItem::Add(a) = e { Some((a.predicate.as_str(), &a.args[..])) } else { None })
            .collect();
        let dels: Vec<Lifted> = action
            .effects
            .iter()
            .filter_map(|e| if let EffectItem::Del(a) = e { Some((a.predicate.as_str(), &a.args[..])) } else { None })
            .collect();
        let required = |atom: &Lifted| needs.iter().any(|n| n.0 == atom.0 && n.1 == atom.1);
        // The add effects that may raise an instance's count: those not already true.
        let raising: Vec<(usize, &Part, Vec<&Term>)> = adds
            .iter()
            .enumerate()
            .filter(|(_, a)| !required(a))
            .filter_map(|(i, a)| group.part(a.0, a.1.len()).map(|part| (i, part, part.instance(a.1))))
            .collect();
        // Each raising add needs a deleted precondition in its instance (candidates first).
        let candidates: Vec<Vec<&Lifted>> = raising
            .iter()
            .map(|(_, _, instance)| {
                dels.iter()
                    .filter(|d| {
                        required(d) && group.part(d.0, d.1.len()).is_some_and(|part| part.instance(d.1) == *instance)
                    })
                    .collect()
            })
            .collect();
        let mut balancing: Vec<&Lifted> = Vec::new();
        for (n, (i, _, instance)) in raising.iter().enumerate() {
            // The deleted atom must really go. Another add may put it back only in a grounding
            // that needs two atoms of the instance true before (that add's own balancing delete,
            // of another predicate, and this one), which the group excludes.
            let balanced = candidates[n].iter().copied().find(|d| {
                adds.iter().enumerate().all(|(j, a)| {
                    j == *i
                        || a.0 != d.0
                        || !unifiable(&terms(a.1), &terms(d.1))
                        || raising
                            .iter()
                            .position(|(k, _, _)| k == &j)
                            .is_some_and(|m| candidates[m].iter().any(|e| e.0 != d.0))
                })
            });
            match balanced {
                Some(d) => balancing.push(d),
                None => return Err(Failure::Refine(refinements(group, instance, &dels, &required))),
            }
        }
        // Two raising adds that may land in one instance would raise it by two, unless that
        // grounding needs two atoms of the instance true before (their balancing deletes, of
        // different predicates), which the group excludes: then it never happens.
        for (n, (i, _, instance)) in raising.iter().enumerate() {
            for (m, (j, _, other)) in raising.iter().enumerate().skip(n + 1) {
                if adds[*i] != adds[*j] && unifiable(instance, other) && balancing[n].0 == balancing[m].0 {
                    return Err(Failure::Refuted);
                }
            }
        }
    }
    Ok(())
}

/// The candidates that add the predicate of one of the action's deleted preconditions, placed
/// so that it would balance an add effect in `instance`.
fn refinements(
    group: &MutexGroup,
    instance: &[&Term],
    dels: &[Lifted],
    required: &dyn Fn(&Lifted) -> bool,
) -> Vec<MutexGroup> {
    let mut out = Vec::new();
    for d in dels.iter().filter(|d| required(d)) {
        if group.parts.iter().any(|p| p.predicate == d.0) {
            continue;
        }
        let mut positions = Vec::new();
        for term in instance {
            match term {
                Term::Var(_) => match d.1.iter().enumerate().position(|(k, t)| t == *term && !positions.contains(&k)) {
                    Some(k) => positions.push(k),
                    None => break,
                },
                Term::Const(_) => break,
            }
        }
        if positions.len() == instance.len() && d.1.len() - positions.len() <= 1 {
            let mut refined = group.clone();
            refined.parts.push(Part { predicate: d.0.to_owned(), arity: d.1.len(), positions });
            out.push(refined);
        }
    }
    out
}

/// The mutex groups of a domain that a state satisfies: the problem's invariants.
#[derive(Debug, Clone, Default)]
pub struct Invariants {
    groups: Vec<MutexGroup>,
}

impl Invariants {
    /// The groups of `domain` that `atoms` (the true atoms of a state) satisfy.
    pub fn new(domain: &Domain, atoms: &[Atom]) -> Self {
        let mut groups = synthesize(domain);
        groups.retain(|g| broken(g, atoms).is_empty());
        Invariants { groups }
    }

    pub fn groups(&self) -> &[MutexGroup] {
        &self.groups
    }

    /// The sets of true atoms that break one of the groups (two or more in one instance): empty
    /// for a state that satisfies the invariants.
    pub fn violations(&self, atoms: &[Atom]) -> Vec<Vec<Atom>> {
        self.groups.iter().flat_map(|g| broken(g, atoms)).collect()
    }

    /// The true atoms, other than `atom`, that share a group instance with it: those that must
    /// be false when it is true. Sorted.
    pub fn mutex_with(&self, atom: &Atom, atoms: &[Atom]) -> Vec<Atom> {
        let mut out = Vec::new();
        for group in &self.groups {
            let Some(part) = group.part(&atom.predicate, atom.args.len()) else { continue };
            let instance = part.instance(&atom.args);
            out.extend(
                atoms
                    .iter()
                    .filter(|a| *a != atom)
                    .filter(|a| group.part(&a.predicate, a.args.len()).is_some_and(|p| p.instance(&a.args) == instance))
                    .cloned(),
            );
        }
        out.sort();
        out.dedup();
        out
    }

    /// The groups of exactly two predicates over the same arguments, none counted (`open` and
    /// `closed`): for `atom`'s predicate, the other one.
    pub fn partner(&self, atom: &Atom) -> Option<&str> {
        self.groups.iter().find_map(|g| match g.parts.as_slice() {
            [a, b] if !a.has_counted() && !b.has_counted() && a.positions == b.positions && a.arity == b.arity => {
                if a.predicate == atom.predicate && a.arity == atom.args.len() {
                    Some(b.predicate.as_str())
                } else if b.predicate == atom.predicate && b.arity == atom.args.len() {
                    Some(a.predicate.as_str())
                } else {
                    None
                }
            }
            _ => None,
        })
    }
}

/// The instances of `group` with two or more true atoms among `atoms`.
fn broken(group: &MutexGroup, atoms: &[Atom]) -> Vec<Vec<Atom>> {
    let mut instances: HashMap<Vec<&String>, Vec<Atom>> = HashMap::new();
    for atom in atoms {
        if let Some(part) = group.part(&atom.predicate, atom.args.len()) {
            instances.entry(part.instance(&atom.args)).or_default().push(atom.clone());
        }
    }
    let mut out: Vec<Vec<Atom>> = instances.into_values().filter(|a| a.len() > 1).collect();
    out.iter_mut().for_each(|a| a.sort());
    out.sort();
    out
}
