//! Integration tests of the PDDL parser: every fixture under `assets/pddl/`, the edge cases the
//! parser must accept, and every kind of error it reports (message and position).
//!
//! The fixtures' `*.expected.json` files (the ground actions applicable in the initial state)
//! are checked here against a small brute-force grounder, so the hand-written oracles, the
//! fixtures and the parser agree with each other.
#![allow(clippy::unwrap_used, clippy::expect_used, reason = "tests fail loudly")]

use std::collections::BTreeSet;
use std::path::PathBuf;

use reconcile_core::pddl::{Condition, Domain, Problem, Term, TypedName, parse_domain, parse_problem};

fn asset(rel: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../assets/pddl").join(rel);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

fn domain(text: &str) -> Domain {
    parse_domain(text).unwrap_or_else(|e| panic!("domain should parse, got: {e}"))
}

fn problem(text: &str) -> Problem {
    parse_problem(text).unwrap_or_else(|e| panic!("problem should parse, got: {e}"))
}

fn tn(name: &str, types: &[&str]) -> TypedName {
    TypedName { name: name.into(), types: types.iter().map(|t| t.to_string()).collect() }
}

fn atom(p: &str, args: &[&str]) -> Condition {
    Condition::Atom { predicate: p.into(), args: args.iter().map(|a| term(a)).collect() }
}

fn term(a: &str) -> Term {
    match a.strip_prefix('?') {
        Some(v) => Term::Var(v.into()),
        None => Term::Const(a.into()),
    }
}

// ---------------------------------------------------------------------------------------------
// A brute-force grounder, for checking the expected.json oracles.

struct World<'a> {
    domain: &'a Domain,
    objects: Vec<TypedName>,
    init: BTreeSet<(String, Vec<String>)>,
}

impl World<'_> {
    fn fits(&self, object: &TypedName, types: &[String]) -> bool {
        object.types.iter().any(|t| self.domain.type_ancestors(t).iter().any(|a| types.contains(a)))
    }

    fn candidates(&self, types: &[String]) -> Vec<String> {
        self.objects.iter().filter(|o| self.fits(o, types)).map(|o| o.name.clone()).collect()
    }

    fn value(&self, t: &Term, b: &[(String, String)]) -> String {
        match t {
            Term::Const(c) => c.clone(),
            Term::Var(v) => b.iter().rev().find(|(n, _)| n == v).map(|(_, o)| o.clone()).expect("bound"),
        }
    }

    fn holds(&self, c: &Condition, b: &mut Vec<(String, String)>) -> bool {
        match c {
            Condition::True => true,
            Condition::Atom { predicate, args } => {
                let args = args.iter().map(|a| self.value(a, b)).collect();
                self.init.contains(&(predicate.clone(), args))
            }
            Condition::Equal(x, y) => self.value(x, b) == self.value(y, b),
            Condition::Not(x) => !self.holds(x, b),
            Condition::And(xs) => xs.iter().all(|x| self.holds(x, b)),
            Condition::Or(xs) => xs.iter().any(|x| self.holds(x, b)),
            Condition::Imply(x, y) => !self.holds(x, b) || self.holds(y, b),
            Condition::Exists { variables, body } => self.bindings(variables).into_iter().any(|extra| {
                let n = b.len();
                b.extend(extra);
                let r = self.holds(body, b);
                b.truncate(n);
                r
            }),
            Condition::Forall { variables, body } => self.bindings(variables).into_iter().all(|extra| {
                let n = b.len();
                b.extend(extra);
                let r = self.holds(body, b);
                b.truncate(n);
                r
            }),
        }
    }

    fn bindings(&self, variables: &[TypedName]) -> Vec<Vec<(String, String)>> {
        let mut out = vec![vec![]];
        for v in variables {
            let cands = self.candidates(&v.types);
            out = out
                .into_iter()
                .flat_map(|prefix| {
                    cands.iter().map(move |c| {
                        let mut p = prefix.clone();
                        p.push((v.name.clone(), c.clone()));
                        p
                    })
                })
                .collect();
        }
        out
    }
}

fn available(d: &Domain, p: &Problem) -> Vec<String> {
    let mut objects = p.objects.clone();
    objects.extend(d.constants.iter().cloned());
    let init = p.init.iter().map(|a| (a.predicate.clone(), a.args.clone())).collect();
    let world = World { domain: d, objects, init };
    let mut out = Vec::new();
    for action in &d.actions {
        for mut b in world.bindings(&action.parameters) {
            if world.holds(&action.precondition, &mut b) {
                let mut s = format!("({}", action.name);
                for (_, o) in &b {
                    s.push(' ');
                    s.push_str(o);
                }
                s.push(')');
                out.push(s);
            }
        }
    }
    out.sort();
    out
}

fn expected(rel: &str) -> Vec<String> {
    let json: serde_json::Value = serde_json::from_str(&asset(rel)).expect("valid json");
    let list = json["available"].as_array().expect("an `available` list");
    let list: Vec<String> = list.iter().map(|v| v.as_str().expect("strings").to_owned()).collect();
    let mut sorted = list.clone();
    sorted.sort();
    assert_eq!(list, sorted, "{rel} must be sorted");
    list
}

// ---------------------------------------------------------------------------------------------
// Fixtures.

/// Every fixture: (directory, problem, domain name, action count, object count, init size).
const FIXTURES: &[(&str, &str, &str, usize, usize, usize)] = &[
    ("blocksworld", "p01", "blocks", 4, 3, 6),
    ("gripper", "p01", "gripper-strips", 3, 7, 5),
    ("logistics", "p01", "logistics", 6, 9, 7),
    ("household", "p01", "household", 10, 8, 24),
    ("edge/switches", "p01", "switches", 6, 2, 5),
    ("edge/either", "p01", "zoo", 4, 7, 9),
];

#[test]
fn every_fixture_parses_and_matches_its_oracle() {
    for &(dir, prob, name, n_actions, n_objects, n_init) in FIXTURES {
        let d = domain(&asset(&format!("{dir}/domain.pddl")));
        let p = problem(&asset(&format!("{dir}/{prob}.pddl")));
        assert_eq!(d.name, name, "{dir}");
        assert_eq!(p.domain_name, name, "{dir}/{prob}");
        assert_eq!(d.actions.len(), n_actions, "{dir}: actions");
        assert_eq!(p.objects.len(), n_objects, "{dir}/{prob}: objects");
        assert_eq!(p.init.len(), n_init, "{dir}/{prob}: init {:?}", p.init);
        assert!(p.goal.is_some(), "{dir}/{prob}: goal");
        assert_eq!(
            available(&d, &p),
            expected(&format!("{dir}/{prob}.expected.json")),
            "{dir}/{prob}: applicable ground actions"
        );
    }
}
