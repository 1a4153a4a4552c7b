//! The explanation pipeline's logic, with a scripted oracle so that what is tested is the search
//! in the robot's models, not language matching (that is `lexical.rs` and `explain.rs`).
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

mod common;

use reconcile_core::explain::{ExplainOptions, QueryError, explain, explain_answered};
use reconcile_core::oracle::{
    Candidate, Choice, MatchKind, ObjectPhrase, Oracle, OracleError, QueryParts, RebuttalParts,
};
use reconcile_core::wire::{Divergence, Explanation};
use std::collections::HashMap;

/// Reads a query as `action | object | role:object ...` and maps phrases to symbols by table.
struct Scripted {
    symbols: HashMap<&'static str, Vec<&'static str>>,
    fail: Option<OracleError>,
    bogus_index: bool,
}

impl Scripted {
    fn new(table: &[(&'static str, &[&'static str])]) -> Self {
        Scripted { symbols: table.iter().map(|(k, v)| (*k, v.to_vec())).collect(), fail: None, bogus_index: false }
    }
}

impl Oracle for Scripted {
    fn name(&self) -> &str {
        "scripted"
    }

    fn read_query(&mut self, query: &str) -> Result<QueryParts, OracleError> {
        if let Some(e) = &self.fail {
            return Err(e.clone());
        }
        let mut parts = query.split('|').map(str::trim);
        let action = parts.next().filter(|a| !a.is_empty()).map(str::to_owned);
        let objects = parts
            .map(|p| match p.split_once(':') {
                Some((role, text)) => ObjectPhrase { text: text.to_owned(), role: Some(role.to_owned()) },
                None => ObjectPhrase { text: p.to_owned(), role: None },
            })
            .collect();
        Ok(QueryParts { action, objects })
    }

    fn choose(&mut self, _kind: MatchKind, phrase: &str, candidates: &[Candidate]) -> Result<Choice, OracleError> {
        if self.bogus_index {
            return Ok(Choice::One { index: candidates.len() + 7, confidence: 1.0 });
        }
        // An action phrase may carry the objects' prepositions ("put in"): the verb decides here.
        let wanted = self
            .symbols
            .get(phrase)
            .or_else(|| phrase.split_whitespace().next().and_then(|verb| self.symbols.get(verb)))
            .cloned()
            .unwrap_or_default();
        let found: Vec<usize> = candidates
            .iter()
            .enumerate()
            .filter(|(_, c)| wanted.contains(&c.symbol.as_str()))
            .map(|(i, _)| i)
            .collect();
        Ok(match found.as_slice() {
            [] => Choice::NoMatch,
            [one] => Choice::One { index: *one, confidence: 1.0 },
            _ => Choice::Several(found),
        })
    }

    fn read_rebuttal(&mut self, _rebuttal: &str) -> Result<RebuttalParts, OracleError> {
        Ok(RebuttalParts::default())
    }
}

fn kitchen_oracle() -> Scripted {
    Scripted::new(&[
        ("grasp", &["grasp"]),
        ("pour", &["pour_from"]),
        ("open", &["open"]),
        ("put", &["place", "place_in"]),
        ("cut", &["slice"]),
        ("fly", &[]),
        ("apple", &["red_apple", "apple_green"]),
        ("red apple", &["red_apple"]),
        ("green mug", &["mug_green"]),
        ("mug", &["mug_green", "mug_red", "mug_blue", "mug_lilac"]),
        ("purple mug", &["mug_lilac"]),
        ("thermos", &["thermos"]),
        ("water bottle", &["water_bottle"]),
        ("drawer", &["drawer"]),
        ("microwave", &["microwave"]),
        ("kitchen cabinet", &["ikea_bagganas"]),
        ("bread", &["bread_loaf"]),
    ])
}

struct Want {
    divergence: Option<Divergence>,
    action: Option<&'static str>,
    class: Option<&'static str>,
    instance: Option<&'static str>,
    blocked: Option<&'static str>,
    unmet: &'static [&'static str],
}

fn run(query: &str) -> Explanation {
    let scene = common::scene("kitchen");
    explain(&scene, query, &mut kitchen_oracle(), ExplainOptions::default()).unwrap()
}

fn check(query: &str, want: Want) -> Explanation {
    let e = run(query);
    assert_eq!(e.divergence, want.divergence, "{query}: {}", e.explanation);
    assert_eq!(e.action.as_deref(), want.action, "{query}");
    assert_eq!(e.object_class.as_deref(), want.class, "{query}");
    assert_eq!(e.object_instance.as_deref(), want.instance, "{query}");
    assert_eq!(e.blocked_action.as_deref(), want.blocked, "{query}");
    assert_eq!(e.unmet_preconditions, want.unmet, "{query}");
    assert_eq!(e.oracle, "scripted");
    assert!(!e.degraded);
    assert!(!e.explanation.contains('$'), "{query}: raw id in {:?}", e.explanation);
    e
}

const NONE: Want = Want { divergence: None, action: None, class: None, instance: None, blocked: None, unmet: &[] };

#[test]
fn the_five_divergences() {
    check("grasp | pineapple", Want { divergence: Some(Divergence::GeneralObject), ..NONE });
    check(
        "grasp | purple mug",
        Want { divergence: Some(Divergence::SpecificObject), action: Some("grasp"), class: Some("mug_lilac"), ..NONE },
    );
    check(
        "cut | red apple",
        Want {
            divergence: Some(Divergence::GeneralAction),
            action: Some("slice"),
            class: Some("red_apple"),
            instance: Some("red_apple$1"),
            ..NONE
        },
    );
    let e = check(
        "pour | into:green mug",
        Want {
            divergence: Some(Divergence::SpecificAction),
            action: Some("pour_from"),
            class: Some("mug_green"),
            instance: Some("mug_green$2"),
            blocked: Some("(pour_from thermos$3 mug_green$2)"),
            unmet: &["(grasped thermos$3)"],
        },
    );
    assert_eq!(e.enabling_actions, ["(grasp thermos$3)"]);
    assert_eq!(
        e.explanation,
        "I can't pour from the thermos into the green mug because I believe the thermos is not grasped yet. I could grasp the thermos first."
    );
    let e = check(
        "grasp | red apple",
        Want {
            divergence: Some(Divergence::False),
            action: Some("grasp"),
            class: Some("red_apple"),
            instance: Some("red_apple$1"),
            ..NONE
        },
    );
    assert_eq!(e.available_action.as_deref(), Some("(grasp red_apple$1)"));
}

#[test]
fn the_order_of_the_flowchart() {
    // A known class without an instance is D_SO even for an action the robot lacks (step 3
    // comes before step 4).
    check("fly | purple mug", Want { divergence: Some(Divergence::SpecificObject), class: Some("mug_lilac"), ..NONE });
    // An unknown object is D_GO before anything else.
    check("fly | pineapple", Want { divergence: Some(Divergence::GeneralObject), ..NONE });
    // No known action, but the object is there: not trained.
    check(
        "fly | red apple",
        Want {
            divergence: Some(Divergence::GeneralAction),
            class: Some("red_apple"),
            instance: Some("red_apple$1"),
            ..NONE
        },
    );
    // A source object without an instance is D_SO too.
    check(
        "pour | from:water bottle | into:green mug",
        Want {
            divergence: Some(Divergence::SpecificObject),
            action: Some("pour_from"),
            class: Some("water_bottle"),
            ..NONE
        },
    );
}

#[test]
fn already_done_and_blocked_by_state() {
    let e = check(
        "open | drawer",
        Want {
            divergence: Some(Divergence::SpecificAction),
            action: Some("open"),
            class: Some("drawer"),
            instance: Some("drawer$4"),
            blocked: Some("(open drawer$4)"),
            unmet: &["(closed drawer$4)"],
        },
    );
    assert!(e.enabling_actions.is_empty(), "{:?}", e.enabling_actions);
    assert!(e.explanation.contains("already"), "{}", e.explanation);
    check(
        "put | green mug | in:microwave",
        Want {
            divergence: Some(Divergence::SpecificAction),
            action: Some("place_in"),
            class: Some("mug_green"),
            instance: Some("mug_green$2"),
            blocked: Some("(place_in mug_green$2 microwave$5)"),
            unmet: &["(open microwave$5)"],
        },
    );
}

#[test]
fn queries_without_object_or_action() {
    // No object: any grounding of the skill.
    check("grasp", Want { divergence: Some(Divergence::False), action: Some("grasp"), ..NONE });
    check(
        "pour",
        Want {
            divergence: Some(Divergence::SpecificAction),
            action: Some("pour_from"),
            blocked: Some("(pour_from thermos$3 mug_green$2)"),
            unmet: &["(grasped thermos$3)"],
            ..NONE
        },
    );
    check("fly", Want { divergence: Some(Divergence::GeneralAction), ..NONE });
    // No action: a question back, offering what is possible.
    let e = check(" | red apple", Want { class: Some("red_apple"), ..NONE });
    assert!(e.candidates.contains(&"(grasp red_apple$1)".to_owned()), "{:?}", e.candidates);
    assert!(e.explanation.starts_with("What would you like me to do with the red apple?"), "{}", e.explanation);
    // Choosing one of the offers answers it.
    let scene = common::scene("kitchen");
    let choice = vec!["(grasp red_apple$1)".to_owned()];
    let e =
        explain_answered(&scene, " | red apple", &choice, &mut kitchen_oracle(), ExplainOptions::default()).unwrap();
    assert_eq!(e.divergence, Some(Divergence::False), "{}", e.explanation);
    assert_eq!(e.available_action.as_deref(), Some("(grasp red_apple$1)"));
    assert_eq!(e.object_instance.as_deref(), Some("red_apple$1"));
    assert!(!e.explanation.contains('$'), "{}", e.explanation);
}

#[test]
fn ambiguity() {
    // "the mug" among four mug classes, one observed: that one.
    check(
        "grasp | mug",
        Want {
            divergence: Some(Divergence::False),
            action: Some("grasp"),
            class: Some("mug_green"),
            instance: Some("mug_green$2"),
            ..NONE
        },
    );
    // "the apple": red and green apples known, only the red one observed.
    check(
        "grasp | apple",
        Want {
            divergence: Some(Divergence::False),
            action: Some("grasp"),
            class: Some("red_apple"),
            instance: Some("red_apple$1"),
            ..NONE
        },
    );
}

#[test]
fn ambiguity_between_observed_classes_asks() {
    let mut scene = common::scene("kitchen");
    scene.file.world_model.instances.push(reconcile_core::scene::InstanceEntry {
        id: "mug_red$9".into(),
        class: "mug_red".into(),
        extra: Default::default(),
    });
    let folder = common::assets().join("scenes");
    let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
    let scene = reconcile_core::scene::build_scene("kitchen.json", scene.file, &mut read).unwrap();
    let e = explain(&scene, "grasp | mug", &mut kitchen_oracle(), ExplainOptions::default()).unwrap();
    assert_eq!(e.divergence, None);
    assert_eq!(e.candidates, ["mug_green", "mug_red"]);
    assert_eq!(e.explanation, "Which mug do you mean: the green mug or the red mug?");

    // Answering the question continues the same turn.
    let answered = |answers: &[&str]| {
        let answers: Vec<String> = answers.iter().map(|a| a.to_string()).collect();
        explain_answered(&scene, "grasp | mug", &answers, &mut kitchen_oracle(), ExplainOptions::default()).unwrap()
    };
    let e = answered(&["mug_red"]);
    assert_eq!(e.divergence, Some(Divergence::False), "{}", e.explanation);
    assert_eq!(e.object_class.as_deref(), Some("mug_red"));
    assert_eq!(e.object_instance.as_deref(), Some("mug_red$9"));
    assert!(e.trace.iter().any(|t| t.finding == "the person chose mug_red for \"mug\""), "{:?}", e.trace);
    // An answer the question did not offer picks nothing: the question is asked again.
    for stale in [&["mug_blue"][..], &["pineapple"], &["(grasp red_apple$1)"]] {
        let e = answered(stale);
        assert_eq!(e.divergence, None, "{stale:?}: {}", e.explanation);
        assert_eq!(e.candidates, ["mug_green", "mug_red"]);
        assert!(e.trace.iter().any(|t| t.finding.contains("fits no question asked: ignored")), "{:?}", e.trace);
    }
    // The first answer that fits is taken.
    assert_eq!(answered(&["mug_blue", "mug_green"]).object_instance.as_deref(), Some("mug_green$2"));
}

#[test]
fn answers_are_bounded() {
    let scene = common::scene("kitchen");
    let many: Vec<String> = (0..9).map(|i| format!("mug_{i}")).collect();
    let e = explain_answered(&scene, "grasp | mug", &many, &mut kitchen_oracle(), ExplainOptions::default());
    assert_eq!(e, Err(QueryError::TooManyAnswers { count: 9 }));
    let long = vec!["m".repeat(500)];
    let e = explain_answered(&scene, "grasp | mug", &long, &mut kitchen_oracle(), ExplainOptions::default());
    assert_eq!(e, Err(QueryError::AnswerTooLong { length: 500 }));
}

#[test]
fn several_instances_blocked_differently_asks() {
    let mut scene = common::scene("kitchen");
    scene.file.world_model.instances.push(reconcile_core::scene::InstanceEntry {
        id: "mug_green$9".into(),
        class: "mug_green".into(),
        extra: Default::default(),
    });
    // The second green mug is already filled: pouring into it is blocked by more.
    scene.file.world_model.state.push("(filled mug_green$9)".into());
    let folder = common::assets().join("scenes");
    let mut read = |f: &str| std::fs::read_to_string(folder.join(f)).map_err(|e| e.to_string());
    let scene = reconcile_core::scene::build_scene("kitchen.json", scene.file, &mut read).unwrap();
    let e = explain(&scene, "pour | into:green mug", &mut kitchen_oracle(), ExplainOptions::default()).unwrap();
    assert_eq!(e.divergence, None, "{}", e.explanation);
    assert_eq!(e.candidates, ["mug_green$2", "mug_green$9"]);
    // The person says which: the explanation is about that one.
    for (answer, unmet) in [
        ("mug_green$2", &["(grasped thermos$3)"][..]),
        ("mug_green$9", &["(grasped thermos$3)", "(not (filled mug_green$9))"]),
    ] {
        let e = explain_answered(
            &scene,
            "pour | into:green mug",
            &[answer.to_owned()],
            &mut kitchen_oracle(),
            ExplainOptions::default(),
        )
        .unwrap();
        assert_eq!(e.divergence, Some(Divergence::SpecificAction), "{answer}: {}", e.explanation);
        assert_eq!(e.object_instance.as_deref(), Some(answer));
        assert_eq!(e.unmet_preconditions, unmet, "{answer}");
    }
    // Grasping either is possible: no question needed.
    let e = explain(&scene, "grasp | green mug", &mut kitchen_oracle(), ExplainOptions::default()).unwrap();
    assert_eq!(e.divergence, Some(Divergence::False));
}

#[test]
fn a_failing_oracle_degrades_to_the_embedded_one() {
    let scene = common::scene("kitchen");
    let mut oracle = kitchen_oracle();
    oracle.fail = Some(OracleError::Unavailable("connection refused".into()));
    let e = explain(&scene, "Why can't you grasp the apple?", &mut oracle, ExplainOptions::default()).unwrap();
    assert!(e.degraded);
    assert_eq!(e.oracle, "lexical");
    assert_eq!(e.degraded_reason.as_deref(), Some("the language model could not be reached: connection refused"));
}

#[test]
fn an_oracle_answering_an_unknown_index_is_not_trusted() {
    let scene = common::scene("kitchen");
    let mut oracle = kitchen_oracle();
    oracle.bogus_index = true;
    let e = explain(&scene, "grasp | red apple", &mut oracle, ExplainOptions::default()).unwrap();
    assert!(e.degraded);
    assert!(e.degraded_reason.unwrap().contains("did not validate"));
}

#[test]
fn bad_queries_are_refused() {
    let scene = common::scene("kitchen");
    assert_eq!(explain(&scene, "  ", &mut kitchen_oracle(), ExplainOptions::default()), Err(QueryError::Empty));
    let long = "a".repeat(200_000);
    assert_eq!(
        explain(&scene, &long, &mut kitchen_oracle(), ExplainOptions::default()),
        Err(QueryError::TooLong { length: 200_000 })
    );
}

#[test]
fn the_trace_follows_the_flowchart() {
    let e = run("pour | into:green mug");
    let steps: Vec<u8> = e.trace.iter().map(|t| t.step).collect();
    assert_eq!(steps.first(), Some(&0));
    assert!(steps.windows(2).all(|w| w[0] <= w[1]), "{steps:?}");
    assert_eq!(steps.last(), Some(&4));
}
