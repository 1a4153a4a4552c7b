//! What would make a blocked action possible: the shortest sequence of actions, each available
//! when its turn comes, after which the blocked action is available ("I could grasp the thermos
//! first"), or the word that there is none within the bound.
//!
//! Two searches. The first guesses by backward chaining with iterative deepening: it picks an
//! unmet precondition, an action whose effect achieves it, makes that action possible the same
//! way, and checks the whole sequence forward by applying the effects. It grounds only the
//! achievers of what is unmet, so it is cheap, and it finds the usual plans (grasp the thermos
//! first), but it tries one grounding per achiever, so it can miss a plan. The second is
//! complete: a breadth-first search over states, whose successors are the available actions
//! of the relevant schemas only ([`Grounder::relevant_schemas`]), found by the join grounder,
//! with the last step restricted to the schemas that change an unmet precondition. It runs only
//! up to one step fewer than the guess, so a plan is returned only when no shorter one exists,
//! and when the guess found nothing it proves that nothing exists within the bound.
//!
//! Both are cut short by a relaxed lower bound on the steps still needed ([`RelaxedBound`]):
//! when it exceeds the bound at the start, there is no plan and neither search runs; the guess
//! starts at that many steps; and the breadth-first search drops every state from which the
//! bound says the steps left cannot suffice. The bound never exceeds the length of a real
//! plan, so only states from which no plan fits are dropped, and the answer, including which of
//! several shortest plans is returned, is the one the searches give without it
//! ([`enabling_plan_unpruned`]).

use crate::graph::relaxed::RelaxedBound;
use crate::graph::{GroundAction, Grounder, ObjectId, State, StateDifference};
use std::collections::{HashMap, HashSet};

/// A schema with some of its parameters fixed.
type PartialAction = (usize, Vec<Option<ObjectId>>);

/// What would make an action possible.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Enabling {
    /// It is available already.
    Available,
    /// A shortest sequence of actions (never empty), each available in turn, after which it is.
    Plan(Vec<GroundAction>),
    /// No sequence of at most this many actions makes it available.
    NoneWithin(usize),
}

/// The shortest enabling sequence of at most `max_steps` actions, or `None` when there is none
/// within that many steps (or the target is already available: then `Some(vec![])`).
pub fn enabling_actions(
    grounder: &Grounder,
    state: &State,
    target: &GroundAction,
    max_steps: usize,
) -> Option<Vec<GroundAction>> {
    match enabling_plan(grounder, state, target, max_steps) {
        Enabling::Available => Some(Vec::new()),
        Enabling::Plan(plan) => Some(plan),
        Enabling::NoneWithin(_) => None,
    }
}

/// What would make `target` available within `max_steps` actions: see [`Enabling`].
pub fn enabling_plan(grounder: &Grounder, state: &State, target: &GroundAction, max_steps: usize) -> Enabling {
    plan_with(grounder, state, target, max_steps, true)
}

/// [`enabling_plan`] without the relaxed lower bound: the same answer, found the slow way. The
/// reference the pruning is tested against.
pub fn enabling_plan_unpruned(grounder: &Grounder, state: &State, target: &GroundAction, max_steps: usize) -> Enabling {
    plan_with(grounder, state, target, max_steps, false)
}

fn plan_with(grounder: &Grounder, state: &State, target: &GroundAction, max_steps: usize, prune: bool) -> Enabling {
    let assessment = grounder.assess(state, target);
    if assessment.is_available() {
        return Enabling::Available;
    }
    if grounder.blocked_for_ever(&assessment) {
        return Enabling::NoneWithin(max_steps);
    }
    let mut relaxed = prune.then(|| RelaxedBound::new(grounder, target));
    // No plan is shorter than the relaxed bound: beyond the bound, there is none at all.
    let least = relaxed.as_mut().map_or(1, |r| r.steps(state, max_steps));
    if least > max_steps {
        return Enabling::NoneWithin(max_steps);
    }
    let guess = (least.max(1)..=max_steps).find_map(|depth| search(grounder, state, target, depth, &mut Vec::new()));
    let bound = guess.as_ref().map_or(max_steps, |plan| plan.len() - 1);
    let shorter =
        if bound < least { None } else { breadth_first_with(grounder, state, target, bound, relaxed.as_mut()) };
    match (shorter, guess) {
        (Some(shorter), _) => Enabling::Plan(shorter),
        (None, Some(plan)) => Enabling::Plan(plan),
        (None, None) => Enabling::NoneWithin(max_steps),
    }
}

/// A shortest plan of at most `max_steps` actions after which `target` is available, by
/// breadth-first search over the states the relevant available actions lead to, without the
/// states from which the relaxed bound says the steps left cannot suffice. Among plans of the
/// same length, the first in the order of schemas, then of arguments.
pub fn breadth_first(
    grounder: &Grounder,
    state: &State,
    target: &GroundAction,
    max_steps: usize,
) -> Option<Vec<GroundAction>> {
    breadth_first_with(grounder, state, target, max_steps, Some(&mut RelaxedBound::new(grounder, target)))
}

/// [`breadth_first`], dropping the states from which `relaxed` says the steps left do not
/// suffice (none dropped without it).
fn breadth_first_with(
    grounder: &Grounder,
    state: &State,
    target: &GroundAction,
    max_steps: usize,
    mut relaxed: Option<&mut RelaxedBound<'_>>,
) -> Option<Vec<GroundAction>> {
    if max_steps == 0 {
        return None;
    }
    let relevant = grounder.relevant_schemas(target.schema);
    let mut seen: HashSet<StateDifference> = HashSet::from([state.difference()]);
    let mut last_steps: HashMap<Vec<usize>, Vec<PartialAction>> = HashMap::new();
    let mut layer: Vec<(State, Vec<GroundAction>)> = vec![(state.clone(), Vec::new())];
    for depth in 0..max_steps {
        let last_step = depth + 1 == max_steps;
        let mut next = Vec::new();
        for (current, plan) in &layer {
            let mut actions: Vec<GroundAction> = Vec::new();
            if last_step {
                // The last step must make every precondition still unmet true: the first one
                // says which actions may.
                let assessment = grounder.assess(current, target);
                if grounder.blocked_for_ever(&assessment) {
                    continue;
                }
                // The target is fixed, so which actions may be last depends only on which of its
                // preconditions are unmet: computed once for each such set.
                let last = last_steps.entry(assessment.unmet.clone()).or_insert_with(|| {
                    grounder.last_step_candidates(&assessment).unwrap_or_else(|| {
                        let useful = grounder.schemas_changing_unmet(&assessment);
                        (0..grounder.schema_count()).filter(|&s| useful[s]).map(|s| (s, Vec::new())).collect()
                    })
                });
                for (schema, fixed) in last.iter() {
                    actions.extend(grounder.applicable(current, *schema, fixed));
                }
            } else {
                for schema in (0..grounder.schema_count()).filter(|&s| relevant[s]) {
                    actions.extend(grounder.applicable(current, schema, &[]));
                }
            }
            actions.sort_by(|a, b| (a.schema, &a.args).cmp(&(b.schema, &b.args)));
            actions.dedup();
            {
                for action in actions {
                    let after = grounder.apply(current, &action);
                    if !seen.insert(after.difference()) {
                        continue;
                    }
                    let mut longer = plan.clone();
                    longer.push(action);
                    if grounder.assess(&after, target).is_available() {
                        return Some(longer);
                    }
                    let left = max_steps - depth - 1;
                    if !last_step && relaxed.as_mut().is_none_or(|r| r.steps(&after, left) <= left) {
                        next.push((after, longer));
                    }
                }
            }
        }
        if next.is_empty() {
            return None;
        }
        layer = next;
    }
    None
}

fn search(
    grounder: &Grounder,
    state: &State,
    target: &GroundAction,
    depth: usize,
    pursuing: &mut Vec<GroundAction>,
) -> Option<Vec<GroundAction>> {
    let assessment = grounder.assess(state, target);
    if assessment.is_available() {
        return Some(Vec::new());
    }
    if depth == 0 {
        return None;
    }
    let unmet = grounder.unmet_conditions(&assessment);
    // Each unmet condition must be a literal, or a disjunction of literals (any one will do); a
    // quantified condition has no single achiever to chain on.
    if unmet.iter().any(|u| u.literal.is_none() && u.alternatives.is_empty()) {
        return None;
    }
    let goals: Vec<(crate::pddl::Atom, bool)> =
        unmet.iter().flat_map(|u| u.literal.clone().into_iter().chain(u.alternatives.iter().cloned())).collect();
    pursuing.push(target.clone());
    let mut found = None;
    'goals: for (atom, positive) in &goals {
        for (schema, fixed) in grounder.achievers(atom, *positive) {
            let Some(achiever) = grounder.best(state, schema, &fixed, depth - 1) else { continue };
            let step = achiever.action;
            if pursuing.contains(&step) {
                continue;
            }
            let Some(before) = search(grounder, state, &step, depth - 1, pursuing) else { continue };
            if before.len() + 1 > depth {
                continue;
            }
            let mut next = state.clone();
            for action in before.iter().chain(std::iter::once(&step)) {
                next = grounder.apply(&next, action);
            }
            if grounder.holds_atom(&next, atom) != *positive {
                continue;
            }
            let remaining = depth - before.len() - 1;
            if let Some(after) = search(grounder, &next, target, remaining, pursuing) {
                let mut plan = before;
                plan.push(step);
                plan.extend(after);
                found = Some(plan);
                break 'goals;
            }
        }
    }
    pursuing.pop();
    found
}

/// Whether the action is already done as far as the robot knows: its effects on its own
/// objects (not shared ones such as an empty hand) already hold, so there is nothing to enable.
/// An action with no effect on its objects (handing over, wiping) is never "already done".
pub fn already_done(grounder: &Grounder, state: &State, action: &GroundAction) -> bool {
    let names: Vec<&str> = action.args.iter().map(|&a| grounder.object_name(a)).collect();
    let own = |atom: &crate::pddl::Atom| atom.args.iter().any(|a| names.contains(&a.as_str()));
    let (adds, dels) = grounder.effects(state, action);
    let adds: Vec<_> = adds.into_iter().filter(|a| own(a)).collect();
    !adds.is_empty()
        && adds.iter().all(|a| grounder.holds_atom(state, a))
        && dels.iter().filter(|d| own(d) && !adds.contains(d)).all(|d| !grounder.holds_atom(state, d))
}
