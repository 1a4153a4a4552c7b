//! Grounding by joins: the groundings of a schema whose preconditions hold, found as a
//! conjunctive query over the state's atoms instead of by trying every tuple of objects.
//!
//! One parameter is bound at a time. Its values come from the index of a positive atom of the
//! precondition that mentions it (the most selective one: the fewest atoms with the objects
//! bound so far, static predicates first on a tie), so a value the state does not support is
//! never tried. Every other condition (negative literals, equality, and the disjunctions and
//! quantifiers of `:adl`) is a filter, checked as soon as the parameters it mentions are bound.
//! Only a parameter that no positive atom mentions is enumerated over the objects of its type.
//!
//! The same search serves three callers, which differ in the order they bind parameters:
//! [`Order::Selective`] for the applicable actions (any order; the caller sorts), [`Order::Given`]
//! for [`Grounder::best`] (its historical order, so that among several available groundings it
//! returns the same one as before), and [`Order::Sorted`] for the pages of blocked actions (in
//! the order of their rendered names, so that a page can stop early).

use super::{Cond, Grounder, ObjectId, Schema, State, T};
use std::borrow::Cow;

/// In which order the search binds parameters and tries their values.
#[derive(Debug, Clone, Copy)]
pub(super) enum Order<'o> {
    /// The most selective parameter next: the fastest way to find all solutions.
    Selective,
    /// The parameters in this order; each value set is the smallest set of supporting values
    /// among the positive atoms that the parameter completes, in the state's order, or the
    /// parameter's objects in declaration order.
    Given(&'o [usize]),
    /// Parameters left to right, values in the order of these ranks (`inner` for all but the
    /// last parameter, `last` for the last): solutions come in the order of rendered names.
    Sorted { inner: &'o [u32], last: &'o [u32] },
}

/// One conjunctive query over one schema.
pub(super) struct Join<'a> {
    grounder: &'a Grounder,
    state: &'a State,
    schema: &'a Schema,
    /// Which precondition conjuncts must hold.
    required: &'a [bool],
    order: Order<'a>,
    binding: Vec<ObjectId>,
    bound: Vec<bool>,
    /// For each conjunct, how many of the parameters it mentions are still unbound.
    unbound_in: Vec<usize>,
    key: Vec<u32>,
    /// Object -> the generation in which it was last collected, to deduplicate value sets.
    seen: Vec<u32>,
    generation: u32,
}

impl<'a> Join<'a> {
    pub(super) fn new(
        grounder: &'a Grounder,
        state: &'a State,
        schema: usize,
        required: &'a [bool],
        order: Order<'a>,
    ) -> Self {
        let s = &grounder.schemas[schema];
        Join {
            grounder,
            state,
            schema: s,
            required,
            order,
            binding: grounder.new_binding(schema, &vec![0; s.params.len()]),
            bound: vec![false; s.params.len()],
            unbound_in: s.conjunct_params.iter().map(Vec::len).collect(),
            key: Vec::new(),
            seen: vec![0; grounder.object_count()],
            generation: 0,
        }
    }

    /// Calls `visit` with the arguments of every solution with `fixed[i]` in parameter `i`
    /// where given, until it returns `false`. Returns `false` if `visit` stopped the search.
    pub(super) fn run(&mut self, fixed: &[Option<ObjectId>], visit: &mut dyn FnMut(&[ObjectId]) -> bool) -> bool {
        // Conjuncts over no parameter at all (zero-arity predicates, constants).
        for c in 0..self.schema.conjuncts.len() {
            if self.unbound_in[c] == 0 && self.required[c] && !self.check(c) {
                return true;
            }
        }
        for (param, value) in fixed.iter().enumerate() {
            if let Some(value) = *value
                && param < self.bound.len()
                && !self.bind(param, value)
            {
                return true;
            }
        }
        self.descend(visit)
    }

    fn check(&mut self, conjunct: usize) -> bool {
        self.grounder.holds(&self.schema.conjuncts[conjunct], self.state, &mut self.binding, &mut self.key)
    }

    /// Binds `param` and checks the required conjuncts it completes. On failure nothing stays
    /// bound.
    fn bind(&mut self, param: usize, value: ObjectId) -> bool {
        self.binding[param] = value;
        self.bound[param] = true;
        let mut holds = true;
        for &c in &self.schema.param_conjuncts[param] {
            self.unbound_in[c] -= 1;
            if holds && self.unbound_in[c] == 0 && self.required[c] && !self.check(c) {
                holds = false;
            }
        }
        if holds && matches!(self.order, Order::Sorted { .. }) {
            holds = self.consistent_ahead(param);
        }
        if !holds {
            self.unbind(param);
        }
        holds
    }

    fn unbind(&mut self, param: usize) {
        self.bound[param] = false;
        for &c in &self.schema.param_conjuncts[param] {
            self.unbound_in[c] += 1;
        }
    }

    /// Forward checking for the sorted search, which cannot choose its order: every required
    /// positive atom that `param` takes part in, not yet complete, still has a matching atom.
    fn consistent_ahead(&mut self, param: usize) -> bool {
        let schema = self.schema;
        schema.param_conjuncts[param].iter().all(|&c| {
            if !self.required[c] || self.unbound_in[c] == 0 {
                return true;
            }
            match &schema.conjuncts[c] {
                Cond::Atom(p, args) => self.matching_atoms(*p, args).next().is_some(),
                _ => true,
            }
        })
    }

    fn descend(&mut self, visit: &mut dyn FnMut(&[ObjectId]) -> bool) -> bool {
        let Some((param, values)) = self.next_parameter() else {
            return visit(&self.binding[..self.bound.len()]);
        };
        let alternatives = &self.schema.params[param];
        for value in values.iter().copied() {
            if !self.grounder.fits(value, alternatives) || !self.bind(param, value) {
                continue;
            }
            let go_on = self.descend(visit);
            self.unbind(param);
            if !go_on {
                return false;
            }
        }
        true
    }

    /// The parameter to bind next and the values to try, or `None` when all are bound.
    fn next_parameter(&mut self) -> Option<(usize, Cow<'a, [ObjectId]>)> {
        match self.order {
            Order::Given(order) => {
                let param = order.iter().copied().find(|&p| !self.bound[p])?;
                let values = self
                    .smallest_completed_support(param)
                    .map_or_else(|| self.grounder.candidates_of(&self.schema.params[param]), Cow::Owned);
                Some((param, values))
            }
            Order::Sorted { inner, last } => {
                let param = (0..self.bound.len()).find(|&p| !self.bound[p])?;
                let rank = if param + 1 == self.bound.len() { last } else { inner };
                let mut values = match self.smallest_completed_support(param) {
                    Some(values) => values,
                    None => self.grounder.candidates_of(&self.schema.params[param]).into_owned(),
                };
                values.sort_unstable_by_key(|&v| rank[v as usize]);
                Some((param, Cow::Owned(values)))
            }
            Order::Selective => {
                let (param, atom) = self.most_selective()?;
                let values = match atom {
                    Some(c) => Cow::Owned(self.values_from(c, param)),
                    None => self.grounder.candidates_of(&self.schema.params[param]),
                };
                Some((param, values))
            }
        }
    }

    /// Among the required positive atoms that `param` completes (every other parameter in them
    /// is bound), the values of `param` that make one true, for the atom with the fewest; `None`
    /// when `param` completes no such atom.
    fn smallest_completed_support(&mut self, param: usize) -> Option<Vec<ObjectId>> {
        let schema = self.schema;
        let mut smallest: Option<Vec<ObjectId>> = None;
        for &c in &schema.param_conjuncts[param] {
            if !self.required[c] || self.unbound_in[c] != 1 || !matches!(schema.conjuncts[c], Cond::Atom(..)) {
                continue;
            }
            let values = self.values_from(c, param);
            if smallest.as_ref().is_none_or(|s| values.len() < s.len()) {
                smallest = Some(values);
            }
        }
        smallest
    }

    /// The unbound parameter with the fewest candidate values, and the positive atom to take
    /// them from (`None`: no positive atom mentions it, so its objects by type).
    fn most_selective(&self) -> Option<(usize, Option<usize>)> {
        let schema = self.schema;
        let mut best: Option<(usize, bool, usize, Option<usize>)> = None;
        for param in (0..self.bound.len()).filter(|&p| !self.bound[p]) {
            for &c in &schema.param_conjuncts[param] {
                let Cond::Atom(p, args) = &schema.conjuncts[c] else { continue };
                if !self.required[c] {
                    continue;
                }
                let estimate = self.estimate(*p, args);
                // Static atoms first on a tie: they are folded in before the state's own.
                let candidate = (estimate, !schema.static_conjunct[c], param, Some(c));
                if best.as_ref().is_none_or(|b| (candidate.0, candidate.1) < (b.0, b.1)) {
                    best = Some(candidate);
                }
            }
        }
        if let Some((_, _, param, atom)) = best {
            return Some((param, atom));
        }
        // Only parameters that no positive atom binds are left: by type, fewest first.
        (0..self.bound.len())
            .filter(|&p| !self.bound[p])
            .min_by_key(|&p| self.grounder.candidate_count(&schema.params[p]))
            .map(|p| (p, None))
    }

    /// How many atoms of `predicate` match the objects bound so far, at most.
    fn estimate(&self, predicate: u32, args: &[T]) -> usize {
        let mut estimate = self.state.count_predicate(predicate);
        for (position, arg) in args.iter().enumerate() {
            if let Some(object) = self.bound_value(arg) {
                estimate = estimate.min(self.state.count_argument(predicate, position as u32, object));
            }
        }
        estimate
    }

    fn bound_value(&self, arg: &T) -> Option<ObjectId> {
        match arg {
            T::Obj(o) => Some(*o),
            T::Var(v) if *v < self.bound.len() && self.bound[*v] => Some(self.binding[*v]),
            T::Var(_) => None,
        }
    }

    /// The atoms of the state that match `(predicate args)` at the bound arguments, found through
    /// the most selective bound object's index (or the predicate's, when none is bound).
    fn matching_atoms(&self, predicate: u32, args: &'a [T]) -> impl Iterator<Item = &'a [u32]> + '_ {
        let mut selective: Option<(usize, u32, ObjectId)> = None;
        for (position, arg) in args.iter().enumerate() {
            if let Some(object) = self.bound_value(arg) {
                let count = self.state.count_argument(predicate, position as u32, object);
                if selective.is_none_or(|(c, _, _)| count < c) {
                    selective = Some((count, position as u32, object));
                }
            }
        }
        let atoms: Box<dyn Iterator<Item = &'a [u32]> + '_> = match selective {
            Some((_, position, object)) => {
                Box::new(self.state.with_argument(predicate, position, object).map(|k| &k[..]))
            }
            None => Box::new(self.state.with_predicate(predicate).map(|k| &k[..])),
        };
        atoms.filter(move |key| {
            args.iter().enumerate().all(|(i, a)| self.bound_value(a).is_none_or(|o| o == key[i + 1]))
        })
    }

    /// The values of `param` in the state's atoms that match conjunct `c`, a positive atom,
    /// given the bindings so far, without repeats, in the state's order.
    fn values_from(&mut self, c: usize, param: usize) -> Vec<ObjectId> {
        let Cond::Atom(predicate, args) = &self.schema.conjuncts[c] else { return Vec::new() };
        self.generation = self.generation.wrapping_add(1);
        if self.generation == 0 {
            self.seen.iter_mut().for_each(|s| *s = 0);
            self.generation = 1;
        }
        let positions: Vec<usize> =
            args.iter().enumerate().filter(|(_, a)| matches!(a, T::Var(v) if *v == param)).map(|(i, _)| i).collect();
        let Some(&first) = positions.first() else { return Vec::new() };
        let generation = self.generation;
        let mut values = Vec::new();
        let mut seen = std::mem::take(&mut self.seen);
        {
            let atoms = self.matching_atoms(*predicate, args);
            for key in atoms {
                let value = key[first + 1];
                // A parameter repeated in the atom (`(on ?x ?x)`) must be the same object.
                if positions.iter().all(|&i| key[i + 1] == value) && seen[value as usize] != generation {
                    seen[value as usize] = generation;
                    values.push(value);
                }
            }
        }
        self.seen = seen;
        values
    }
}
