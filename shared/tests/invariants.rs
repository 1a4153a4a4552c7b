//! Mutex groups synthesised from the domain: the ones a planner finds in the classic domains
//! and the kitchen, and no reachable state breaking any of them (random walks on the fixtures
//! and the household problem).
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::alfred::{self, Rng};
use reconcile_core::graph::{GroundAction, Grounder};
use reconcile_core::invariants::{Invariants, MutexGroup, synthesize};
use reconcile_core::pddl::{Domain, parse_domain, parse_problem};

/// A group as text: `{(hand_empty), (grasped *)}`, parameters as `?0`, `?1`.
fn show(group: &MutexGroup) -> String {
    let parts: Vec<String> = group
        .parts
        .iter()
        .map(|p| {
            let args: Vec<String> = (0..p.arity)
                .map(|pos| p.positions.iter().position(|&q| q == pos).map_or("*".to_owned(), |j| format!("?{j}")))
                .collect();
            if args.is_empty() { format!("({})", p.predicate) } else { format!("({} {})", p.predicate, args.join(" ")) }
        })
        .collect();
    format!("{{{}}}", parts.join(", "))
}

fn fixture_domain(name: &str) -> Domain {
    parse_domain(&std::fs::read_to_string(common::assets().join("pddl").join(name).join("domain.pddl")).unwrap())
        .unwrap()
}

#[test]
fn the_groups_planners_find() {
    let groups: Vec<String> = synthesize(&fixture_domain("blocksworld")).iter().map(show).collect();
    println!("{groups:?}");
    // The hand holds one block or is empty; a block is on one thing, on the table, or held; a
    // block has one thing on it, is clear, or is held.
    assert!(groups.iter().any(|g| g.contains("(handempty)") && g.contains("(holding *)")), "{groups:?}");
    assert!(
        groups.iter().any(|g| g.contains("(on ?0 *)") && g.contains("(ontable ?0)") && g.contains("(holding ?0)")),
        "{groups:?}"
    );
    let kitchen = common::scene("kitchen");
    let groups: Vec<String> = synthesize(&kitchen.domain).iter().map(show).collect();
    assert!(groups.contains(&"{(closed ?0), (open ?0)}".to_owned()), "{groups:?}");
    assert!(groups.contains(&"{(grasped *), (hand_empty)}".to_owned()), "{groups:?}");
    // `in` is added without deleting anything: no group claims an object is in one place.
    assert!(!groups.iter().any(|g| g.contains("(in ")), "{groups:?}");
}

#[test]
fn the_state_checks_the_groups() {
    let kitchen = common::scene("kitchen");
    let atoms = kitchen.grounder.atoms(&kitchen.state);
    let invariants = Invariants::new(&kitchen.domain, &atoms);
    assert!(invariants.violations(&atoms).is_empty());
    let mut broken = atoms.clone();
    broken.push(reconcile_core::pddl::Atom::new("grasped", ["thermos$3"]));
    assert_eq!(invariants.violations(&broken).len(), 1, "grasping with the hand empty");
    // A state that already breaks a group drops it.
    let dropped = Invariants::new(&kitchen.domain, &broken);
    assert_eq!(dropped.groups().len() + 1, invariants.groups().len());
}

/// Applies random available actions; no state on the way breaks a group of the initial state.
fn walk(domain: &Domain, grounder: &Grounder, state: reconcile_core::graph::State, steps: usize, seed: u64) {
    let invariants = Invariants::new(domain, &grounder.atoms(&state));
    let mut rng = Rng::new(seed);
    let mut state = state;
    for step in 0..steps {
        let atoms = grounder.atoms(&state);
        assert!(invariants.violations(&atoms).is_empty(), "step {step}: {:?}", invariants.violations(&atoms));
        let actions: Vec<GroundAction> =
            (0..grounder.schema_count()).flat_map(|s| grounder.applicable(&state, s, &[])).collect();
        if actions.is_empty() {
            break;
        }
        state = grounder.apply(&state, &actions[rng.below(actions.len())]);
    }
}

#[test]
fn no_reachable_state_breaks_a_group() {
    for fixture in ["blocksworld", "gripper", "logistics", "household"] {
        let domain = fixture_domain(fixture);
        let text = std::fs::read_to_string(common::assets().join("pddl").join(fixture).join("p01.pddl")).unwrap();
        let problem = parse_problem(&text).unwrap();
        let grounder = Grounder::with_typed_objects(&domain, &problem.objects).unwrap();
        let state = grounder.state(&problem.init).unwrap();
        walk(&domain, &grounder, state, 40, 3);
    }
    let domain = parse_domain(alfred::DOMAIN).unwrap();
    assert!(!synthesize(&domain).is_empty());
    for seed in 0..4 {
        let problem = parse_problem(&alfred::problem(40, seed)).unwrap();
        let grounder = Grounder::with_typed_objects(&domain, &problem.objects).unwrap();
        let state = grounder.state(&problem.init).unwrap();
        walk(&domain, &grounder, state, 60, seed);
    }
}
