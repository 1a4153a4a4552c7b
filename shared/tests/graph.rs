//! The action graph on classic planning domains: the applicable actions of each fixture problem
//! (checked by hand, in `assets/pddl/**/<problem>.expected.json`), and the query-time search
//! `Grounder::best` agreeing with brute force over the full graph.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::graph::{Grounder, State};
use reconcile_core::pddl::{parse_domain, parse_problem};
use std::path::Path;

fn load(domain: &Path, problem: &Path) -> (Grounder, State) {
    let domain = parse_domain(&std::fs::read_to_string(domain).unwrap()).unwrap();
    let problem = parse_problem(&std::fs::read_to_string(problem).unwrap()).unwrap();
    let grounder = Grounder::with_typed_objects(&domain, &problem.objects).unwrap();
    let state = grounder.state(&problem.init).unwrap();
    (grounder, state)
}

fn fixtures() -> Vec<(std::path::PathBuf, std::path::PathBuf, std::path::PathBuf)> {
    let mut found = Vec::new();
    let mut stack = vec![common::assets().join("pddl")];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if let Some(name) = path.file_name().and_then(|n| n.to_str())
                && let Some(stem) = name.strip_suffix(".expected.json")
            {
                found.push((dir.join("domain.pddl"), dir.join(format!("{stem}.pddl")), path.clone()));
            }
        }
    }
    found.sort();
    assert!(found.len() >= 6, "expected the classic fixtures, found {}", found.len());
    found
}

#[test]
fn applicable_actions_match_the_hand_checked_lists() {
    for (domain, problem, expected) in fixtures() {
        let (grounder, state) = load(&domain, &problem);
        let expected: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&expected).unwrap()).unwrap();
        let mut want: Vec<String> =
            expected["available"].as_array().unwrap().iter().map(|v| v.as_str().unwrap().to_owned()).collect();
        want.sort();
        assert_eq!(grounder.available_actions(&state), want, "{}", problem.display());
        let graph = grounder.full_graph(&state);
        assert_eq!(graph.available, want, "{}", problem.display());
        // Every blocked action has at least one unmet precondition, and none is listed twice.
        let mut all: Vec<&String> = graph.available.iter().chain(graph.blocked.iter().map(|(a, _)| a)).collect();
        assert!(graph.blocked.iter().all(|(_, unmet)| !unmet.is_empty()));
        let before = all.len();
        all.sort();
        all.dedup();
        assert_eq!(before, all.len(), "a ground action is listed twice in {}", problem.display());
    }
}

/// `best` with one parameter fixed finds the fewest unmet preconditions that brute force finds.
#[test]
fn best_agrees_with_brute_force() {
    for (domain, problem, _) in fixtures() {
        let (grounder, state) = load(&domain, &problem);
        check_best(&grounder, &state, &problem.display().to_string());
    }
    for name in ["kitchen", "living_room"] {
        let scene = common::scene(name);
        check_best(&scene.grounder, &scene.state, name);
    }
    let scene = reconcile_core::scene::build_scene(
        "generated.json",
        reconcile_core::synth::kitchen_world(60),
        &mut |f: &str| Err(f.to_owned()),
    )
    .unwrap();
    check_best(&scene.grounder, &scene.state, "generated");
}

fn check_best(grounder: &Grounder, state: &State, label: &str) {
    {
        let problem = std::path::Path::new(label);
        let graph = grounder.exhaustive_graph(state);
        let unmet_of = |action: &str| -> usize {
            if graph.available.iter().any(|a| a == action) {
                return 0;
            }
            graph.blocked.iter().find(|(a, _)| a == action).map(|(_, u)| u.len()).unwrap()
        };
        for schema in 0..grounder.schema_count() {
            let name = grounder.schema_name(schema).to_owned();
            let groundings: Vec<&String> = graph
                .available
                .iter()
                .chain(graph.blocked.iter().map(|(a, _)| a))
                .filter(|a| a.trim_start_matches('(').split([' ', ')']).next() == Some(&name))
                .collect();
            // Unconstrained.
            let brute = groundings.iter().map(|a| unmet_of(a)).min();
            let found = grounder.best(state, schema, &[], usize::MAX).map(|a| a.unmet.len());
            assert_eq!(found, brute, "{} {name}", problem.display());
            // With each object fixed in each position.
            for object in 0..grounder.object_count() as u32 {
                for position in grounder.parameters_accepting(schema, object) {
                    let object_name = grounder.object_name(object).to_owned();
                    let brute = groundings
                        .iter()
                        .filter(|a| {
                            a.trim_matches(['(', ')']).split(' ').nth(position + 1) == Some(object_name.as_str())
                        })
                        .map(|a| unmet_of(a))
                        .min();
                    let mut fixed = vec![None; position + 1];
                    fixed[position] = Some(object);
                    let found = grounder.best(state, schema, &fixed, usize::MAX);
                    assert_eq!(
                        found.as_ref().map(|a| a.unmet.len()),
                        brute,
                        "{} {name} {object_name}@{position}",
                        problem.display()
                    );
                    if let Some(found) = found {
                        let rendered = grounder.render_action(&found.action);
                        assert_eq!(unmet_of(&rendered), found.unmet.len(), "{rendered}");
                        assert_eq!(
                            grounder.render_unmet(&found),
                            grounder.render_unmet(&grounder.assess(state, &found.action))
                        );
                    }
                    // Available only when brute force has one with nothing unmet.
                    let available = grounder.best(state, schema, &fixed, 0).is_some();
                    assert_eq!(available, brute == Some(0), "{} {name} {object_name}@{position}", problem.display());
                }
            }
        }
    }
}

#[test]
fn effects_apply_deletions_before_additions() {
    let (grounder, state) = load(
        &common::assets().join("pddl/blocksworld/domain.pddl"),
        &common::assets().join("pddl/blocksworld/p01.pddl"),
    );
    let available = grounder.available_actions(&state);
    let first = &available[0];
    let words: Vec<&str> = first.trim_matches(['(', ')']).split(' ').collect();
    let schema = grounder.schema(words[0]).unwrap();
    let action = grounder.ground(schema, &words[1..]).unwrap();
    let next = grounder.apply(&state, &action);
    let (adds, dels) = grounder.effects(&state, &action);
    for a in &adds {
        assert!(grounder.holds_atom(&next, a), "{a} should hold after {first}");
    }
    for d in dels.iter().filter(|d| !adds.contains(d)) {
        assert!(!grounder.holds_atom(&next, d), "{d} should not hold after {first}");
    }
}

/// States made by `apply` (which share atoms with their predecessor) answer exactly as states
/// built from scratch, along a walk of available actions in every fixture.
#[test]
fn applied_states_equal_fresh_ones() {
    for (domain, problem, _) in fixtures() {
        let (grounder, mut state) = load(&domain, &problem);
        for step in 0..12 {
            let available = grounder.available_actions(&state);
            let Some(chosen) = available.get((step * 7) % available.len().max(1)) else { break };
            let words: Vec<&str> = chosen.trim_matches(['(', ')']).split(' ').collect();
            let schema = grounder.schema(words[0]).unwrap();
            let action = grounder.ground(schema, &words[1..]).unwrap();
            state = grounder.apply(&state, &action);
            let fresh = grounder.state(&grounder.atoms(&state)).unwrap();
            assert_eq!(state.len(), fresh.len(), "{} after {chosen}", problem.display());
            assert_eq!(
                grounder.full_graph(&state),
                grounder.full_graph(&fresh),
                "{} after {chosen}",
                problem.display()
            );
            for s in 0..grounder.schema_count() {
                let a = grounder.best(&state, s, &[], usize::MAX).map(|a| a.unmet.len());
                let b = grounder.best(&fresh, s, &[], usize::MAX).map(|a| a.unmet.len());
                assert_eq!(a, b, "{} after {chosen}", problem.display());
            }
        }
    }
}
