//! Integration tests of the PDDL parser: every fixture under `assets/pddl/`, the edge cases the
//! parser must accept, and every kind of error it reports (message and position).
//!
//! The fixtures' `*.expected.json` files (the ground actions applicable in the initial state)
//! are checked here against a small brute-force grounder, so the hand-written oracles, the
//! fixtures and the parser agree with each other.

#![expect(clippy::expect_used, reason = "tests fail loudly")] // Tests may fail loudly.

use std::collections::BTreeSet;
use std::path::PathBuf;

use expect_test::expect;
use reconcile_core::pddl::{
    Condition, Domain, EffectItem, PddlError, Problem, Term, TypedName, parse_domain, parse_problem,
};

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

// ---------------------------------------------------------------------------------------------
// Accepted features, one `check` per feature.

const BW: &str = "(define (domain bw) (:requirements :strips)
  (:predicates (on ?x ?y) (clear ?x) (handempty))
  (:action unstack :parameters (?x ?y)
    :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (not (on ?x ?y)) (clear ?y))))";

/// Parses `text` as a domain and hands it to `test`.
fn check(text: &str, test: impl FnOnce(&Domain)) {
    test(&domain(text));
}

/// `text` must fail with `(line, column)` and a message containing every piece of `needles`.
fn check_err(result: Result<impl std::fmt::Debug, PddlError>, line: usize, column: usize, needles: &[&str]) {
    let err = match result {
        Ok(v) => panic!("expected an error at {line}:{column}, got {v:?}"),
        Err(e) => e,
    };
    for needle in needles {
        assert!(err.message.contains(needle), "message {:?} should contain {needle:?}", err.message);
    }
    assert_eq!((err.line, err.column), (line, column), "position of: {err}");
    assert!(err.to_string().starts_with(&format!("line {line}, column {column}: ")));
}

#[test]
fn untyped_domain_gives_object_types_and_and_lists() {
    check(BW, |d| {
        assert_eq!(d.requirements, [":strips"]);
        assert!(d.types.is_empty());
        let a = d.action("unstack").expect("unstack");
        assert_eq!(a.parameters, [tn("x", &["object"]), tn("y", &["object"])]);
        assert_eq!(
            a.precondition,
            Condition::And(vec![atom("on", &["?x", "?y"]), atom("clear", &["?x"]), atom("handempty", &[])])
        );
        assert_eq!(d.predicate("handempty").map(|p| p.parameters.len()), Some(0));
    });
}

#[test]
fn blocksworld_snapshot() {
    let d = domain(&asset("blocksworld/domain.pddl"));
    let a = d.action("stack").expect("stack");
    expect![[r#"
        ActionSchema {
            name: "stack",
            parameters: [
                TypedName {
                    name: "x",
                    types: [
                        "block",
                    ],
                },
                TypedName {
                    name: "y",
                    types: [
                        "block",
                    ],
                },
            ],
            precondition: And(
                [
                    Atom {
                        predicate: "holding",
                        args: [
                            Var(
                                "x",
                            ),
                        ],
                    },
                    Atom {
                        predicate: "clear",
                        args: [
                            Var(
                                "y",
                            ),
                        ],
                    },
                ],
            ),
            effects: [
                Del(
                    AtomTemplate {
                        predicate: "holding",
                        args: [
                            Var(
                                "x",
                            ),
                        ],
                    },
                ),
                Del(
                    AtomTemplate {
                        predicate: "clear",
                        args: [
                            Var(
                                "y",
                            ),
                        ],
                    },
                ),
                Add(
                    AtomTemplate {
                        predicate: "clear",
                        args: [
                            Var(
                                "x",
                            ),
                        ],
                    },
                ),
                Add(
                    AtomTemplate {
                        predicate: "handempty",
                        args: [],
                    },
                ),
                Add(
                    AtomTemplate {
                        predicate: "on",
                        args: [
                            Var(
                                "x",
                            ),
                            Var(
                                "y",
                            ),
                        ],
                    },
                ),
            ],
        }
    "#]]
    .assert_debug_eq(a);
}

#[test]
fn type_hierarchy_several_levels_and_implicit_parents() {
    let d = domain(&asset("logistics/domain.pddl"));
    assert_eq!(d.types["truck"], ["vehicle"]);
    assert_eq!(d.types["vehicle"], ["physobj"]);
    assert_eq!(d.types["city"], ["object"]);
    let ancestors: Vec<String> = d.type_ancestors("truck").into_iter().collect();
    assert_eq!(ancestors, ["object", "physobj", "truck", "vehicle"]);
    // Out of order, and a parent never declared itself.
    check("(define (domain t) (:requirements :typing) (:types dog - mammal mammal - animal thing))", |d| {
        assert_eq!(d.types["dog"], ["mammal"]);
        assert_eq!(d.types["mammal"], ["animal"]);
        assert_eq!(d.types["animal"], ["object"]);
        assert_eq!(d.types["thing"], ["object"]);
    });
}

#[test]
fn either_in_predicates_parameters_constants_and_objects() {
    let d = domain(&asset("edge/either/domain.pddl"));
    assert_eq!(d.predicate("likes").expect("likes").parameters[0], tn("a", &["mammal", "bird"]));
    assert_eq!(d.action("feed").expect("feed").parameters[0], tn("a", &["dog", "parrot"]));
    assert_eq!(d.constants, [tn("kibble", &["food"]), tn("rex", &["dog"])]);
    let p = problem(&asset("edge/either/p01.pddl"));
    assert!(p.objects.contains(&tn("hybrid", &["cat", "parrot"])));
    check("(define (domain e) (:types a b) (:constants k - (either a b)))", |d| {
        assert_eq!(d.constants, [tn("k", &["a", "b"])]);
    });
}

#[test]
fn negative_preconditions_equality_and_constants() {
    let d = domain(&asset("household/domain.pddl"));
    let go = d.action("gotolocation").expect("gotolocation");
    assert_eq!(
        go.precondition,
        Condition::And(vec![
            atom("atlocation", &["?a", "?from"]),
            Condition::Not(Box::new(Condition::Equal(term("?from"), term("?to")))),
        ])
    );
    let clean = d.action("cleanobject").expect("cleanobject");
    let Condition::And(parts) = &clean.precondition else { panic!("an and") };
    assert_eq!(parts[1], atom("objectatlocation", &["sink", "?l"]));
    assert!(matches!(&parts[4], Condition::Forall { variables, .. } if variables == &[tn("x", &["item"])]));
    let pick = d.action("pickupobject").expect("pickupobject");
    let Condition::And(parts) = &pick.precondition else { panic!("an and") };
    assert_eq!(
        parts[4],
        Condition::Or(vec![Condition::Not(Box::new(atom("openable", &["?r"]))), atom("opened", &["?r"])])
    );
    let put = d.action("putobject").expect("putobject");
    let Condition::And(parts) = &put.precondition else { panic!("an and") };
    assert!(matches!(parts[3], Condition::Imply(..)));
    let slice = d.action("sliceobject").expect("sliceobject");
    let Condition::And(parts) = &slice.precondition else { panic!("an and") };
    assert!(matches!(&parts[4], Condition::Exists { variables, .. } if variables == &[tn("k", &["item"])]));
}

#[test]
fn conditional_and_forall_effects() {
    let d = domain(&asset("household/domain.pddl"));
    let toggle = d.action("toggleobject").expect("toggleobject");
    assert_eq!(toggle.parameters[2], tn("o", &["item", "appliance"]));
    assert_eq!(toggle.effects.len(), 3);
    assert_eq!(
        toggle.effects[0],
        EffectItem::When {
            condition: atom("istoggled", &["?o"]),
            effects: vec![EffectItem::Del(reconcile_core::pddl::AtomTemplate {
                predicate: "istoggled".into(),
                args: vec![term("?o")],
            })],
        }
    );
    let EffectItem::Forall { variables, effects } = &toggle.effects[2] else { panic!("a forall") };
    assert_eq!(variables, &[tn("x", &["item"])]);
    assert!(matches!(&effects[0], EffectItem::When { condition: Condition::And(c), .. } if c.len() == 3));
}

#[test]
fn mixed_case_touching_parens_zero_arity_and_action_costs() {
    let d = domain(&asset("edge/switches/domain.pddl"));
    assert_eq!(d.name, "switches");
    assert_eq!(d.requirements, [":strips", ":negative-preconditions", ":equality", ":action-costs"]);
    assert_eq!(d.constants, [tn("main", &["object"])]);
    let up = d.action("power-up").expect("power-up");
    assert!(up.parameters.is_empty());
    assert_eq!(up.precondition, Condition::Not(Box::new(atom("power-on", &[]))));
    // `(increase (total-cost) 5)` is dropped.
    assert_eq!(
        up.effects,
        [EffectItem::Add(reconcile_core::pddl::AtomTemplate { predicate: "power-on".into(), args: vec![] })]
    );
    let on = d.action("flip-on").expect("flip-on");
    assert_eq!(on.parameters, [tn("s", &["object"])]);
    assert_eq!(
        on.precondition,
        Condition::And(vec![
            atom("power-on", &[]),
            atom("switch", &["?s"]),
            Condition::Not(Box::new(atom("on", &["?s"])))
        ])
    );
    assert_eq!(d.action("reset").expect("reset").precondition, Condition::True);
    assert_eq!(d.action("touch").expect("touch").precondition, Condition::True);
    assert_eq!(d.action("flip-off").expect("flip-off").effects.len(), 1);
    let p = problem(&asset("edge/switches/p01.pddl"));
    assert_eq!(p.objects, [tn("s1", &["object"]), tn("s2", &["object"])]);
    assert!(p.init.iter().all(|a| a.predicate != "="), "numeric init dropped");
    assert_eq!(p.init[1], reconcile_core::pddl::Atom::new("switch", ["s2"]));
}

#[test]
fn trivial_nesting_is_flattened_but_and_lists_kept() {
    let text = "(define (domain f) (:predicates (p) (q) (r))
      (:action a :parameters () :precondition (and (and (p) (and)) (and (q) (r))) :effect (and (and (p)) ()))
      (:action b :parameters () :precondition (and (p)) :effect ())
      (:action c :parameters () :precondition (and) :effect (and)))";
    check(text, |d| {
        assert_eq!(d.actions[0].precondition, Condition::And(vec![atom("p", &[]), atom("q", &[]), atom("r", &[])]));
        assert_eq!(d.actions[0].effects.len(), 1);
        assert_eq!(d.actions[1].precondition, atom("p", &[]));
        assert!(d.actions[1].effects.is_empty());
        assert_eq!(d.actions[2].precondition, Condition::True);
    });
}

#[test]
fn sections_and_action_keys_in_any_order_and_comments() {
    let text = "; leading comment\n(define (domain o) ; here too\n (:predicates (p ?x)) (:constants c)\n\
      (:action a :effect (p ?x) :parameters (?x) :precondition (not (= ?x c))))";
    check(text, |d| {
        assert_eq!(d.constants, [tn("c", &["object"])]);
        let a = &d.actions[0];
        assert_eq!(a.parameters, [tn("x", &["object"])]);
        assert_eq!(a.precondition, Condition::Not(Box::new(Condition::Equal(term("?x"), term("c")))));
    });
}

#[test]
fn problems_without_goal_objects_and_with_metric() {
    let p = problem("(define (problem q) (:domain d) (:init (p A) (p a) (not (p b)) (= (f) 3)))");
    assert_eq!(p.domain_name, "d");
    assert!(p.objects.is_empty());
    assert_eq!(p.init, [reconcile_core::pddl::Atom::new("p", ["a"])]);
    assert_eq!(p.goal, None);
    let p = problem(&asset("blocksworld/p01.pddl"));
    assert_eq!(p.name, "blocks-3-0");
    assert_eq!(p.goal, Some(Condition::And(vec![atom("on", &["a", "b"]), atom("on", &["b", "c"])])));
}

// ---------------------------------------------------------------------------------------------
// Errors: message and position.

#[test]
fn semantic_errors_in_domains() {
    // Undeclared predicate.
    check_err(
        parse_domain(
            "(define (domain d) (:predicates (clear ?x))\n(:action pick-up :parameters (?x)\n  :precondition (clear ?x) :effect (holding ?x)))",
        ),
        3,
        36,
        &["predicate `holding` is used in action `pick-up` but not declared in (:predicates ...)"],
    );
    // Wrong arity.
    check_err(
        parse_domain(
            "(define (domain d) (:predicates (on ?x ?y))\n(:action a :parameters (?x)\n  :precondition (on ?x) :effect ()))",
        ),
        3,
        17,
        &["predicate `on` takes 2 arguments but is given 1 in action `a`"],
    );
    // Undeclared types: in a parameter, a predicate, a constant, a quantifier.
    check_err(
        parse_domain("(define (domain d) (:types block)\n(:action a :parameters (?x - blok) :effect ()))"),
        2,
        30,
        &["type `blok` is used in action `a` but not declared in (:types ...)"],
    );
    check_err(
        parse_domain("(define (domain d) (:types block)\n(:predicates (on ?x - block ?y - table)))"),
        2,
        34,
        &["type `table` is used in the declaration of predicate `on`", "(:types ...)"],
    );
    check_err(
        parse_domain("(define (domain d) (:constants k - thing))"),
        1,
        36,
        &["type `thing` is used in the (:constants ...) section"],
    );
    check_err(
        parse_domain(
            "(define (domain d) (:types a) (:predicates (p ?x))\n(:action z :parameters () :precondition (forall (?y - b) (p ?y))))",
        ),
        2,
        55,
        &["type `b` is used in action `z`"],
    );
    // Undeclared variable.
    check_err(
        parse_domain(
            "(define (domain d) (:predicates (p ?x))\n(:action a :parameters (?x)\n  :precondition (p ?x) :effect (not (p ?y))))",
        ),
        3,
        40,
        &["variable `?y` is used in action `a` but is not one of its parameters"],
    );
    // Undeclared constant.
    check_err(
        parse_domain("(define (domain d) (:predicates (p ?x))\n(:action a :parameters () :precondition (p table)))"),
        2,
        44,
        &["constant `table` is used in action `a` but not declared in (:constants ...)"],
    );
    // Duplicate action, predicate, parameter, constant, section.
    check_err(
        parse_domain(
            "(define (domain d) (:predicates (p))\n(:action a :parameters () :effect (p))\n  (:action a :parameters () :effect (p)))",
        ),
        3,
        3,
        &["action `a` is defined twice; the first definition is at line 2, column 1"],
    );
    check_err(
        parse_domain("(define (domain d) (:predicates (p) (q) (p ?x)))"),
        1,
        41,
        &["predicate `p` is declared twice"],
    );
    check_err(
        parse_domain("(define (domain d) (:predicates (p ?x))\n(:action a :parameters (?x ?x) :effect (p ?x)))"),
        2,
        28,
        &["parameter `?x` of action `a` is declared twice"],
    );
    check_err(parse_domain("(define (domain d) (:constants a b a))"), 1, 36, &["constant `a` is declared twice"]);
    // A type hierarchy with a cycle, named from the first type of it.
    check_err(
        parse_domain("(define (domain d) (:requirements :typing) (:types a - b b - a))"),
        1,
        52,
        &["the type hierarchy has a cycle: `a` is a subtype of `b` is a subtype of `a`"],
    );
    check_err(
        parse_domain("(define (domain d) (:requirements :typing) (:types c - c))"),
        1,
        52,
        &["cycle: `c` is a subtype of `c`"],
    );
    check_err(
        parse_domain("(define (domain d) (:requirements :typing) (:types mug - cup cup - vessel vessel - mug plate))"),
        1,
        58,
        &["cycle: `cup` is a subtype of `vessel` is a subtype of `mug` is a subtype of `cup`"],
    );
    check_err(
        parse_domain("(define (domain d) (:predicates (p))\n (:predicates (q)))"),
        2,
        2,
        &["a second `(:predicates ...)` section; the first is at line 1, column 20"],
    );
}

#[test]
fn syntax_errors() {
    check_err(parse_domain(""), 1, 1, &["the text holds no PDDL"]);
    check_err(parse_domain("  ; only a comment\n"), 1, 1, &["the text holds no PDDL"]);
    check_err(parse_domain("(define (domain d)\n  (:predicates (p))"), 1, 1, &["this `(` is never closed"]);
    check_err(parse_domain("(define (domain d)))"), 1, 20, &["this `)` closes nothing"]);
    check_err(parse_domain("hello"), 1, 1, &["expected `(define (domain NAME) ...)`"]);
    check_err(parse_domain("(define (domain d)) (define (domain e))"), 1, 21, &["unexpected text after the end"]);
    check_err(
        parse_domain("(define (problem p) (:domain d))"),
        1,
        10,
        &["this is a `problem` definition, but a domain was expected"],
    );
    check_err(
        parse_domain("(define (domain d) (:requirements :strips :magic))"),
        1,
        43,
        &["unknown requirement `:magic`"],
    );
    check_err(parse_domain("(define (domain d) (:stuff))"), 1, 20, &["unknown domain section `(:stuff ...)`"]);
    check_err(parse_domain("(define (domain d) (:durative-action a))"), 1, 20, &["not supported"]);
    check_err(
        parse_domain(
            "(define (domain d) (:predicates (p ?x))\n(:action a :parameters (?x) :precondition (p ?x) :vars (?y)))",
        ),
        2,
        50,
        &["unexpected `:vars` in action `a`"],
    );
    check_err(
        parse_domain("(define (domain d) (:predicates (p ?x))\n(:action a :parameters (?x) :effect))"),
        2,
        29,
        &["`:effect` in action `a` has no value"],
    );
    // A token the crate's grammar refuses, located at the token.
    check_err(
        parse_domain(
            "(define (domain d) (:predicates (p ?x))\n(:action a :parameters (?x)\n  :precondition (and (p ?x) (p $y))))",
        ),
        3,
        32,
        &["cannot read an atom in action `a`"],
    );
    check_err(
        parse_domain(
            "(define (domain d) (:predicates (p ?x))\n(:action a :parameters (?x)\n  :precondition (not (p ?x) (p ?x))))",
        ),
        3,
        17,
        &["expected `(not CONDITION)` in action `a`"],
    );
    check_err(
        parse_domain(
            "(define (domain d) (:functions (fuel)) (:predicates (p))\n(:action a :parameters () :precondition (> (fuel) 1)))",
        ),
        2,
        41,
        &["numeric comparisons are not supported"],
    );
    check_err(
        parse_domain("(define (domain d) (:predicates (p ?x))\n(:action a :parameters (?x) :precondition (p (f ?x))))"),
        2,
        46,
        &["an argument of `(p ...)` in action `a` is in parentheses"],
    );
}

#[test]
fn problem_errors() {
    check_err(parse_problem("(define (problem p) (:init))"), 1, 1, &["the problem has no `(:domain NAME)` section"]);
    check_err(
        parse_problem("(define (problem p) (:domain d) (:objects a b a))"),
        1,
        47,
        &["object `a` is declared twice"],
    );
    check_err(
        parse_problem("(define (problem p) (:domain d) (:init (p (q))))"),
        1,
        40,
        &["cannot read the (:init ...) section", "at `(p`"],
    );
    check_err(
        parse_problem("(define (problem p) (:domain d) (:goal (p) (q)))"),
        1,
        33,
        &["expected `(:goal CONDITION)`"],
    );
    check_err(parse_problem("(define (domain d))"), 1, 10, &["a problem was expected"]);
}

#[test]
fn never_panics_on_junk_huge_or_deep_input() {
    // 200 kB of junk: printable noise with unbalanced parentheses.
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let alphabet = b"()()abc?-;: \n\t$=0123456789xyz(";
    let junk: String = (0..200_000)
        .map(|_| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            alphabet[(seed % alphabet.len() as u64) as usize] as char
        })
        .collect();
    assert!(parse_domain(&junk).is_err());
    assert!(parse_problem(&junk).is_err());
    // Balanced junk inside a definition.
    let balanced = format!(
        "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (and {}) ))",
        "(p) (or (p) (q $)) ".repeat(5_000)
    );
    assert!(parse_domain(&balanced).is_err());
    // Deep nesting, both inside and beyond the limit.
    for depth in [20, 29, 30, 40, 10_000, 200_000] {
        let body = format!("{}(p){}", "(not ".repeat(depth), ")".repeat(depth));
        let text = format!("(define (domain d) (:predicates (p)) (:action a :parameters () :precondition {body}))");
        let result = parse_domain(&text);
        if depth <= 29 {
            assert!(result.is_ok(), "depth {depth}: {result:?}");
        } else {
            check_err(result, 1, 228, &["nested more than 32 deep"]);
        }
    }
    let deep = "(".repeat(100_000);
    check_err(parse_domain(&deep), 1, 33, &["nested more than 32 deep"]);
    let many = ")".repeat(100_000);
    check_err(parse_problem(&many), 1, 1, &["closes nothing"]);
}

#[test]
fn type_names_that_start_with_object_are_not_cut() {
    check("(define (domain d) (:types objectlike) (:predicates (p ?x - objectlike)))", |d| {
        assert_eq!(d.predicates[0].parameters, [tn("x", &["objectlike"])]);
    });
    let p = problem("(define (problem q) (:domain d) (:objects a - objectlike b))");
    assert_eq!(p.objects, [tn("a", &["objectlike"]), tn("b", &["object"])]);
}
