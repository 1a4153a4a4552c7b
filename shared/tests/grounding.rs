//! Grounding by joins checked against brute force: on the generated household problem (the
//! ALFRED-scale fixture, at small sizes and along walks of applied actions), and on random small
//! domains and states from a seeded generator. Also the paged listing of blocked actions.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use reconcile_core::alfred::{self, Rng};
use reconcile_core::graph::{ActionGraph, GraphPage, GroundAction, Grounder, State};
use reconcile_core::pddl::{parse_domain, parse_problem};

fn load(domain: &str, problem: &str) -> (Grounder, State) {
    let domain = parse_domain(domain).unwrap_or_else(|e| panic!("{e}\n{domain}"));
    let problem = parse_problem(problem).unwrap_or_else(|e| panic!("{e}\n{problem}"));
    let grounder = Grounder::with_typed_objects(&domain, &problem.objects).unwrap();
    let state = grounder.state(&problem.init).unwrap();
    (grounder, state)
}

fn household(objects: usize, seed: u64) -> (Grounder, State) {
    load(alfred::DOMAIN, &alfred::problem(objects, seed))
}

/// Whether a rendered unmet precondition mentions static predicates (and equality) only.
fn is_static_text(grounder: &Grounder, text: &str) -> bool {
    const KEYWORDS: &[&str] = &["not", "=", "and", "or", "imply", "exists", "forall"];
    text.split('(')
        .skip(1)
        .filter_map(|part| part.split([' ', ')']).next())
        .filter(|head| !head.is_empty() && !head.starts_with('?') && !KEYWORDS.contains(head))
        .all(|head| grounder.is_static(head))
}

/// The blocked actions a page may list, by brute force: those with no static unmet precondition.
fn listable(grounder: &Grounder, exhaustive: &ActionGraph) -> Vec<(String, Vec<String>)> {
    exhaustive.blocked.iter().filter(|(_, unmet)| !unmet.iter().any(|u| is_static_text(grounder, u))).cloned().collect()
}

/// The joins agree with brute force on everything the graph says, and pages slice the list.
fn check_against_brute_force(grounder: &Grounder, state: &State, label: &str) {
    let exhaustive = grounder.exhaustive_graph(state);
    assert_eq!(grounder.available_actions(state), exhaustive.available, "{label}");
    let total = (exhaustive.available.len() + exhaustive.blocked.len()) as u64;
    assert_eq!(grounder.grounding_count(), total, "{label}");
    let listable = listable(grounder, &exhaustive);
    let graph = grounder.full_graph(state);
    assert_eq!(graph.available, exhaustive.available, "{label}");
    assert_eq!(graph.blocked, listable, "{label}");
    assert_eq!(graph.omitted, total - (graph.available.len() + graph.blocked.len()) as u64, "{label}");
    for (offset, limit) in [(0, 1), (3, 5), (listable.len().saturating_sub(2), 10), (listable.len() + 4, 3)] {
        let page = grounder.graph(state, GraphPage { offset, limit });
        let want: Vec<_> = listable.iter().skip(offset).take(limit).cloned().collect();
        assert_eq!(page.blocked, want, "{label} offset {offset} limit {limit}");
        assert_eq!(page.omitted, total - (page.available.len() + want.len()) as u64, "{label}");
    }
    // With objects fixed: the involving list, and `best` with no budget, against brute force.
    for object in (0..grounder.object_count() as u32).step_by(3) {
        let name = grounder.object_name(object).to_owned();
        let want: Vec<String> = exhaustive
            .available
            .iter()
            .filter(|a| a.trim_matches(['(', ')']).split(' ').skip(1).any(|x| x == name))
            .cloned()
            .collect();
        assert_eq!(grounder.available_involving(state, &[object]), want, "{label} involving {name}");
        for schema in 0..grounder.schema_count() {
            for position in grounder.parameters_accepting(schema, object) {
                let mut fixed = vec![None; position + 1];
                fixed[position] = Some(object);
                let found = grounder.best(state, schema, &fixed, 0);
                let schema_name = grounder.schema_name(schema);
                let any = exhaustive.available.iter().any(|a| {
                    let words: Vec<&str> = a.trim_matches(['(', ')']).split(' ').collect();
                    words[0] == schema_name && words[position + 1] == name
                });
                assert_eq!(found.is_some(), any, "{label} {schema_name} {name}@{position}");
                if let Some(found) = found {
                    assert!(grounder.assess(state, &found.action).is_available(), "{label}");
                    assert_eq!(found.action.args[position], object);
                }
            }
        }
    }
}

/// Applies `steps` available actions chosen by `rng`, checking the joins at every state.
fn walk(grounder: &Grounder, mut state: State, rng: &mut Rng, steps: usize, label: &str) {
    for step in 0..steps {
        check_against_brute_force(grounder, &state, &format!("{label} step {step}"));
        let actions: Vec<GroundAction> =
            (0..grounder.schema_count()).flat_map(|s| grounder.applicable(&state, s, &[])).collect();
        if actions.is_empty() {
            break;
        }
        let action = &actions[rng.below(actions.len())];
        state = grounder.apply(&state, action);
    }
}

#[test]
fn the_household_fixture_agrees_with_brute_force_at_small_sizes() {
    for (objects, seed) in [(6, 1), (10, 2), (14, 3), (18, 4)] {
        let (grounder, state) = household(objects, seed);
        let mut rng = Rng::new(seed);
        walk(&grounder, state, &mut rng, 8, &format!("household {objects}/{seed}"));
    }
}

#[test]
fn the_household_fixture_is_deterministic_and_at_scale() {
    assert_eq!(alfred::problem(250, 7), alfred::problem(250, 7));
    assert_ne!(alfred::problem(250, 7), alfred::problem(250, 8));
    let domain = parse_domain(alfred::DOMAIN).unwrap();
    assert_eq!(domain.actions.len(), 20);
    assert_eq!(domain.actions.iter().map(|a| a.parameters.len()).max(), Some(5));
    let (grounder, state) = household(250, 7);
    assert_eq!(grounder.object_count(), 251, "250 objects and the constant `robot`");
    // The robot starts where the first receptacles are: it can do things there.
    let available = grounder.available_actions(&state);
    assert!(available.iter().any(|a| a.starts_with("(goto robot ")), "{available:?}");
    assert!(available.iter().any(|a| a.starts_with("(pickup-from-")), "{available:?}");
    // Every available action is available, one by one.
    for a in &available {
        let words: Vec<&str> = a.trim_matches(['(', ')']).split(' ').collect();
        let action = grounder.ground(grounder.schema(words[0]).unwrap(), &words[1..]).unwrap();
        assert!(grounder.assess(&state, &action).is_available(), "{a}");
    }
    // A page of blocked actions, and the count of those left out.
    let page = grounder.graph(&state, GraphPage { offset: 0, limit: 50 });
    assert_eq!(page.blocked.len(), 50);
    assert!(page.blocked.windows(2).all(|w| w[0].0 < w[1].0));
    assert_eq!(page.omitted, grounder.grounding_count() - (available.len() + 50) as u64);
    let scene = reconcile_core::scene::build_scene("household.json", alfred::scene(250, 7), &mut |f: &str| {
        Err(format!("no file {f}"))
    })
    .unwrap();
    let from_scene: Vec<String> =
        scene.grounder.available_actions(&scene.state).iter().map(|a| a.replace('$', "-")).collect();
    assert_eq!(from_scene, available);
}

/// Random small domains: types, predicates of arity 0 to 3, schemas of 0 to 4 parameters with
/// positive and negative literals, equality, disjunction, quantifiers and constants.
fn random_domain(rng: &mut Rng) -> (String, String) {
    let types = ["ta", "tb", "tc"];
    let predicates: Vec<(String, Vec<&str>)> = (0..rng.below(4) + 2)
        .map(|p| {
            let arity = rng.below(4);
            (format!("p{p}"), (0..arity).map(|_| types[rng.below(3)]).collect())
        })
        .collect();
    let mut domain = String::from(
        "(define (domain random)\n (:requirements :adl :typing :equality)\n (:types ta tb - object tc - ta)\n (:constants k - ta)\n (:predicates",
    );
    for (name, args) in &predicates {
        domain.push_str(&format!(
            " ({name}{})",
            args.iter().enumerate().map(|(i, t)| format!(" ?x{i} - {t}")).collect::<String>()
        ));
    }
    domain.push(')');
    for a in 0..rng.below(3) + 1 {
        let params: Vec<&str> = (0..rng.below(5)).map(|_| types[rng.below(3)]).collect();
        // A term that fits type `ty`: a parameter of a compatible type, or the constant.
        let term = |ty: &str, rng: &mut Rng, quantified: Option<(&str, &str)>| -> Option<String> {
            let mut options: Vec<String> = params
                .iter()
                .enumerate()
                .filter(|(_, t)| **t == ty || (ty == "ta" && **t == "tc"))
                .map(|(i, _)| format!("?v{i}"))
                .collect();
            if ty == "ta" {
                options.push("k".to_owned());
            }
            if let Some((q, qt)) = quantified
                && (qt == ty || (ty == "ta" && qt == "tc"))
            {
                options.push(q.to_owned());
                options.push(q.to_owned());
            }
            (!options.is_empty()).then(|| options[rng.below(options.len())].clone())
        };
        let literal = |rng: &mut Rng, quantified: Option<(&str, &str)>| -> Option<String> {
            let (name, args) = &predicates[rng.below(predicates.len())];
            let args: Option<Vec<String>> = args.iter().map(|t| term(t, rng, quantified)).collect();
            let atom = format!("({name}{})", args?.iter().map(|a| format!(" {a}")).collect::<String>());
            Some(if rng.chance(30) { format!("(not {atom})") } else { atom })
        };
        let mut conjuncts = Vec::new();
        for _ in 0..rng.below(4) {
            match rng.below(10) {
                0 if params.len() >= 2 => conjuncts.push(format!("(not (= ?v0 ?v{}))", params.len() - 1)),
                1 => {
                    if let (Some(a), Some(b)) = (literal(rng, None), literal(rng, None)) {
                        conjuncts.push(format!("(or {a} {b})"));
                    }
                }
                2 => {
                    let qt = types[rng.below(3)];
                    if let Some(body) = literal(rng, Some(("?q", qt))) {
                        let head = if rng.chance(50) { "exists" } else { "forall" };
                        conjuncts.push(format!("({head} (?q - {qt}) {body})"));
                    }
                }
                _ => conjuncts.extend(literal(rng, None)),
            }
        }
        let mut effects = Vec::new();
        for _ in 0..rng.below(3) + 1 {
            if let Some(l) = literal(rng, None) {
                effects.push(l);
            }
        }
        domain.push_str(&format!(
            "\n (:action a{a} :parameters ({}) :precondition (and {}) :effect (and {}))",
            params.iter().enumerate().map(|(i, t)| format!("?v{i} - {t} ")).collect::<String>(),
            conjuncts.join(" "),
            effects.join(" ")
        ));
    }
    domain.push_str(")\n");
    let objects: Vec<(String, &str)> = (0..rng.below(4) + 2).map(|o| (format!("o{o}"), types[rng.below(3)])).collect();
    let mut problem = String::from("(define (problem r) (:domain random) (:objects");
    for (name, ty) in &objects {
        problem.push_str(&format!(" {name} - {ty}"));
    }
    problem.push_str(") (:init");
    let all: Vec<(&str, &str)> = objects.iter().map(|(n, t)| (n.as_str(), *t)).chain([("k", "ta")]).collect();
    let fits = |have: &str, want: &str| have == want || (want == "ta" && have == "tc");
    for (name, args) in &predicates {
        for _ in 0..3 {
            let chosen: Option<Vec<&str>> = args
                .iter()
                .map(|t| {
                    let options: Vec<&str> = all.iter().filter(|(_, ot)| fits(ot, t)).map(|(n, _)| *n).collect();
                    (!options.is_empty()).then(|| options[rng.below(options.len())])
                })
                .collect();
            if let Some(chosen) = chosen
                && rng.chance(60)
            {
                problem.push_str(&format!(" ({name}{})", chosen.iter().map(|a| format!(" {a}")).collect::<String>()));
            }
        }
    }
    problem.push_str(") (:goal (and)))");
    (domain, problem)
}

#[test]
fn joins_agree_with_brute_force_on_random_domains() {
    let mut rng = Rng::new(2026);
    for case in 0..300 {
        let (domain, problem) = random_domain(&mut rng);
        let (grounder, state) = load(&domain, &problem);
        walk(&grounder, state, &mut rng, 3, &format!("case {case}\n{domain}\n{problem}"));
    }
}

/// On the scenes and fixtures of `assets/`, the joins agree with brute force, and the default
/// graph of the kitchen (no static preconditions) is complete, as it always was. The living
/// room's `within_reach` is static: what it blocks is counted in `omitted` instead.
#[test]
fn the_shipped_scenes_and_fixtures_agree_with_brute_force() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets");
    for (name, complete) in [("kitchen", true), ("living_room", false), ("breakfast", true)] {
        let folder = root.join("scenes");
        let text = std::fs::read_to_string(folder.join(format!("{name}.json"))).unwrap();
        let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
        let scene = reconcile_core::scene::load_scene(name, &text, &mut read).unwrap();
        check_against_brute_force(&scene.grounder, &scene.state, name);
        let graph = scene.grounder.full_graph(&scene.state);
        let exhaustive = scene.grounder.exhaustive_graph(&scene.state);
        let same = (graph.available, graph.blocked, graph.omitted) == (exhaustive.available, exhaustive.blocked, 0);
        assert_eq!(same, complete, "{name}");
    }
    for fixture in ["blocksworld", "gripper", "logistics", "household"] {
        let folder = root.join("pddl").join(fixture);
        let (grounder, state) = load(
            &std::fs::read_to_string(folder.join("domain.pddl")).unwrap(),
            &std::fs::read_to_string(folder.join("p01.pddl")).unwrap(),
        );
        let mut rng = Rng::new(5);
        walk(&grounder, state, &mut rng, 4, fixture);
    }
}
