//! What would make a blocked action possible: the shortest sequence of actions, each available
//! when its turn comes, after which the blocked action is available ("I could grasp the thermos
//! first").
//!
//! The search is backward-chaining with iterative deepening: it picks an unmet precondition,
//! an action whose effect achieves it, makes that action possible the same way, and checks the
//! whole sequence forward by applying the effects. It grounds only the achievers of what is
//! unmet, never the whole graph, so it stays cheap on large worlds.

use crate::graph::{GroundAction, Grounder, State};

/// The shortest enabling sequence of at most `max_steps` actions, or `None` when there is none
/// within that many steps (or the target is already available: then `Some(vec![])`).
pub fn enabling_actions(
    grounder: &Grounder,
    state: &State,
    target: &GroundAction,
    max_steps: usize,
) -> Option<Vec<GroundAction>> {
    (0..=max_steps).find_map(|depth| search(grounder, state, target, depth, &mut Vec::new()))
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
