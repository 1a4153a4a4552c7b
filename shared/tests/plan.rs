//! Enabling plans checked forward and against brute force: on small household problems and on
//! the classic fixtures, every plan found makes its target available step by step, no shorter
//! plan exists, and when none is found within the bound, brute force finds none either. The
//! relaxed lower bound never exceeds the length of a shortest plan found by brute force, and
//! pruning by it never changes an answer.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::alfred;
use reconcile_core::graph::relaxed::RelaxedBound;
use reconcile_core::graph::{GroundAction, Grounder, State};
use reconcile_core::pddl::{parse_domain, parse_problem};
use reconcile_core::plan::{Enabling, enabling_plan, enabling_plan_unpruned};
use std::collections::HashSet;

fn load(domain: &str, problem: &str) -> (Grounder, State) {
    let domain = parse_domain(domain).unwrap();
    let problem = parse_problem(problem).unwrap();
    let grounder = Grounder::with_typed_objects(&domain, &problem.objects).unwrap();
    let state = grounder.state(&problem.init).unwrap();
    (grounder, state)
}

fn parse_action(grounder: &Grounder, text: &str) -> GroundAction {
    let words: Vec<&str> = text.trim_matches(['(', ')']).split(' ').collect();
    grounder.ground(grounder.schema(words[0]).unwrap(), &words[1..]).unwrap()
}

/// The available actions by brute force: every grounding assessed.
fn all_available(grounder: &Grounder, state: &State) -> Vec<GroundAction> {
    grounder.exhaustive_graph(state).available.iter().map(|a| parse_action(grounder, a)).collect()
}

/// The length of a shortest enabling plan of at most `bound` steps, by breadth-first search
/// over all available actions (no relevance, no joins), with states compared by their atoms.
fn brute_force_length(grounder: &Grounder, state: &State, target: &GroundAction, bound: usize) -> Option<usize> {
    if grounder.assess(state, target).is_available() {
        return Some(0);
    }
    let mut seen: HashSet<Vec<String>> = HashSet::new();
    seen.insert(grounder.atoms(state).iter().map(ToString::to_string).collect());
    let mut layer = vec![state.clone()];
    for depth in 1..=bound {
        let mut next = Vec::new();
        for current in &layer {
            for action in all_available(grounder, current) {
                let after = grounder.apply(current, &action);
                if !seen.insert(grounder.atoms(&after).iter().map(ToString::to_string).collect()) {
                    continue;
                }
                if grounder.assess(&after, target).is_available() {
                    return Some(depth);
                }
                next.push(after);
            }
        }
        layer = next;
    }
    None
}

/// Every blocked action of the state (a sample of them, `every`-th) is checked.
fn check_plans(grounder: &Grounder, state: &State, bound: usize, every: usize, label: &str) -> (usize, usize) {
    let graph = grounder.exhaustive_graph(state);
    let (mut found, mut none) = (0, 0);
    for (text, _) in graph.blocked.iter().step_by(every) {
        let target = parse_action(grounder, text);
        let brute = brute_force_length(grounder, state, &target, bound);
        match enabling_plan(grounder, state, &target, bound) {
            Enabling::Available => panic!("{label}: {text} is blocked"),
            Enabling::Plan(plan) => {
                let mut current = state.clone();
                for step in &plan {
                    assert!(grounder.assess(&current, step).is_available(), "{label}: {text}: step {step:?}");
                    current = grounder.apply(&current, step);
                }
                assert!(grounder.assess(&current, &target).is_available(), "{label}: {text} after the plan");
                assert_eq!(Some(plan.len()), brute, "{label}: {text}: not a shortest plan");
                found += 1;
            }
            Enabling::NoneWithin(n) => {
                assert_eq!(n, bound);
                assert_eq!(brute, None, "{label}: {text}: brute force finds a plan");
                none += 1;
            }
        }
    }
    (found, none)
}

#[test]
fn household_plans_are_shortest_and_complete() {
    let (mut found, mut none) = (0, 0);
    for (objects, seed) in [(6, 1), (8, 2), (9, 5)] {
        let (grounder, state) = load(alfred::DOMAIN, &alfred::problem(objects, seed));
        let (f, n) = check_plans(&grounder, &state, 3, 7, &format!("household {objects}/{seed}"));
        found += f;
        none += n;
    }
    // Both answers occur, so both are checked.
    assert!(found > 0 && none > 0, "found {found}, none {none}");
}

#[test]
fn fixture_plans_are_shortest_and_complete() {
    for fixture in ["blocksworld", "gripper"] {
        let folder = common::assets().join("pddl").join(fixture);
        let domain = std::fs::read_to_string(folder.join("domain.pddl")).unwrap();
        let problem = std::fs::read_to_string(folder.join("p01.pddl")).unwrap();
        let (grounder, state) = load(&domain, &problem);
        check_plans(&grounder, &state, 3, 3, fixture);
    }
}

#[test]
fn kitchen_plans_are_shortest_and_complete() {
    let scene = common::scene("kitchen");
    let (found, _) = check_plans(&scene.grounder, &scene.state, 3, 1, "kitchen");
    assert!(found > 0);
    // After grasping the apple, pouring needs the hand freed first: two steps at least.
    let grasp = parse_action(&scene.grounder, "(grasp red_apple$1)");
    let state = scene.grounder.apply(&scene.state, &grasp);
    let pour = parse_action(&scene.grounder, "(pour_from thermos$3 mug_green$2)");
    match enabling_plan(&scene.grounder, &state, &pour, 3) {
        Enabling::Plan(plan) => assert_eq!(plan.len(), 2, "{plan:?}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(enabling_plan(&scene.grounder, &state, &pour, 1), Enabling::NoneWithin(1));
}

/// For every blocked action of the state (every `every`-th): the relaxed bound, with each cap
/// up to `bound`, is at most the brute-force length of a shortest plan, and the plan found with
/// pruning is the very plan found without. Returns how often the bound alone proved that no
/// plan fits within a cap.
fn check_bound(grounder: &Grounder, state: &State, bound: usize, every: usize, label: &str) -> usize {
    let graph = grounder.exhaustive_graph(state);
    let mut proved = 0;
    for (text, _) in graph.blocked.iter().step_by(every) {
        let target = parse_action(grounder, text);
        let shortest = brute_force_length(grounder, state, &target, bound);
        let mut relaxed = RelaxedBound::new(grounder, &target);
        for cap in 0..=bound {
            let least = relaxed.steps(state, cap);
            assert!(least <= cap + 1, "{label}: {text}: bound {least} above cap {cap} + 1");
            if let Some(length) = shortest.filter(|&n| n <= cap) {
                assert!(least <= length, "{label}: {text}: bound {least} with cap {cap}, but a plan of {length}");
            } else if least > cap {
                proved += 1;
            }
        }
        assert_eq!(
            enabling_plan(grounder, state, &target, bound),
            enabling_plan_unpruned(grounder, state, &target, bound),
            "{label}: {text}: pruning changed the answer"
        );
    }
    proved
}

/// The states one available action away from `state` (every `every`-th), where the search
/// asks for the bound as often as in the state it starts from.
fn successors(grounder: &Grounder, state: &State, every: usize) -> Vec<State> {
    all_available(grounder, state).iter().step_by(every).map(|a| grounder.apply(state, a)).collect()
}

#[test]
fn relaxed_bound_is_admissible_and_pruning_changes_nothing() {
    let mut proved = 0;
    for (objects, seed) in [(6, 1), (7, 3), (8, 2), (9, 5), (10, 11)] {
        let (grounder, state) = load(alfred::DOMAIN, &alfred::problem(objects, seed));
        let label = format!("household {objects}/{seed}");
        proved += check_bound(&grounder, &state, 3, 5, &label);
        for (i, next) in successors(&grounder, &state, 2).iter().enumerate() {
            proved += check_bound(&grounder, next, 3, 11, &format!("{label}, successor {i}"));
        }
    }
    // The bound is not vacuous: it alone settles some of the questions.
    assert!(proved > 0);
}

#[test]
fn relaxed_bound_is_admissible_on_the_fixtures_and_the_kitchen() {
    for fixture in ["blocksworld", "gripper"] {
        let folder = common::assets().join("pddl").join(fixture);
        let domain = std::fs::read_to_string(folder.join("domain.pddl")).unwrap();
        let problem = std::fs::read_to_string(folder.join("p01.pddl")).unwrap();
        let (grounder, state) = load(&domain, &problem);
        check_bound(&grounder, &state, 3, 3, fixture);
    }
    let scene = common::scene("kitchen");
    check_bound(&scene.grounder, &scene.state, 3, 1, "kitchen");
    for (i, next) in successors(&scene.grounder, &scene.state, 1).iter().enumerate() {
        check_bound(&scene.grounder, next, 3, 2, &format!("kitchen, successor {i}"));
    }
}

/// The bench's hard case: filling the kettle of the household of 250 objects takes more than
/// three steps, and the relaxed bound shows it without a search.
#[test]
fn the_household_kettle_is_settled_by_the_bound_alone() {
    let (grounder, state) = load(alfred::DOMAIN, &alfred::problem(250, 7));
    let world = alfred::world(250, 7);
    let kettle = world.objects.iter().find(|(_, ty)| ty == "pot").unwrap().0.replace('$', "-");
    let kettle = grounder.object(&kettle).unwrap();
    let fill = grounder.schema("fill").unwrap();
    let target = grounder.best(&state, fill, &[None, Some(kettle)], 5).unwrap().action;
    assert!(RelaxedBound::new(&grounder, &target).steps(&state, 3) > 3);
    assert_eq!(enabling_plan(&grounder, &state, &target, 3), Enabling::NoneWithin(3));
    assert_eq!(enabling_plan_unpruned(&grounder, &state, &target, 3), Enabling::NoneWithin(3));
}
