//! Table tests of the harness: episode files, structured judging, aggregation, kappa, prompts
//! and the reading of model answers.

use super::*;
use crate::wire::{ChangeOp, Divergence, RecoveryCase};
use std::collections::BTreeMap;

fn expected(json: &str) -> Expected {
    serde_json::from_str(json).unwrap()
}

fn answer(divergence: Option<Divergence>) -> Answer {
    Answer { divergence, names_symbols: true, ..Answer::default() }
}

fn fields(verdict: &Verdict) -> Vec<&str> {
    verdict.differences.iter().map(|d| d.field.as_str()).collect()
}

#[test]
fn absent_fields_are_not_judged_and_null_must_be_null() {
    let check = |expected_json: &str, answer: Answer, want: &[&str]| {
        let verdict = judge(&expected(expected_json), &answer);
        assert_eq!(fields(&verdict), want, "{expected_json}");
    };
    let sa = Answer {
        divergence: Some(Divergence::SpecificAction),
        object_instance: Some("mug_green$2".into()),
        blocked_action: Some("(pour_from thermos$3 mug_green$2)".into()),
        unmet_preconditions: vec!["(grasped thermos$3)".into(), "(filled thermos$3)".into()],
        ..answer(None)
    };
    check(r#"{"divergence": "D_SA"}"#, sa.clone(), &[]);
    check(r#"{"divergence": "D_SO"}"#, sa.clone(), &["divergence"]);
    // Sets, case and spacing ignored.
    check(
        r#"{"divergence": "D_SA", "blocked_action": "( POUR_FROM thermos$3  mug_green$2 )",
            "unmet_preconditions": ["(filled thermos$3)", "(grasped   thermos$3)"]}"#,
        sa.clone(),
        &[],
    );
    check(r#"{"unmet_preconditions": ["(grasped thermos$3)"]}"#, sa.clone(), &["unmet_preconditions"]);
    check(r#"{"object_class": null}"#, sa.clone(), &[]);
    check(r#"{"object_instance": null}"#, sa.clone(), &["object_instance"]);
    check(r#"{"object_instance": "mug_green$8"}"#, sa, &["object_instance"]);
    // A clarifying question: divergence null, the candidates as a set.
    let question = Answer { candidates: vec!["mug_red".into(), "mug_green".into()], ..answer(None) };
    check(r#"{"divergence": null, "candidates": ["mug_green", "mug_red"]}"#, question.clone(), &[]);
    check(r#"{"divergence": null, "candidates": ["mug_green"]}"#, question, &["candidates"]);
    check(r#"{"divergence": null}"#, answer(Some(Divergence::False)), &["divergence"]);
}

fn recovery(outcome: Outcome, changes: &[(ChangeOp, &str)], added: &[&str]) -> RecoveryAnswer {
    RecoveryAnswer {
        case: match outcome {
            Outcome::StateOverwritten => RecoveryCase::StateOverwrite,
            Outcome::Unchanged => RecoveryCase::None,
            _ => RecoveryCase::ObjectLocalization,
        },
        outcome,
        state_changes: changes.iter().map(|(op, l)| (*op, (*l).to_owned())).collect(),
        added_instances: added.iter().map(|a| (*a).to_owned()).collect(),
        now_available: vec!["(place_in mug_green$2 microwave$5)".into()],
    }
}

#[test]
fn recoveries_are_judged_by_case_outcome_and_change() {
    let check = |expected_json: &str, got: Option<RecoveryAnswer>, want: &[&str]| {
        let answer = Answer { recovery: got, ..answer(Some(Divergence::SpecificAction)) };
        let verdict = judge(&expected(expected_json), &answer);
        assert_eq!(fields(&verdict), want, "{expected_json}");
    };
    let opened = recovery(
        Outcome::StateOverwritten,
        &[(ChangeOp::Add, "(open microwave$5)"), (ChangeOp::Del, "(closed microwave$5)")],
        &[],
    );
    let overwrite = r#"{"recovery": {"case": "state_overwrite", "outcome": "state_overwritten",
        "state_changes": [{"op": "del", "literal": "(closed microwave$5)"}, {"op": "add", "literal": "(open microwave$5)"}],
        "now_available": ["(place_in mug_green$2 microwave$5)"]}}"#;
    check(overwrite, Some(opened.clone()), &[]);
    // A missing implied change is a difference: the set must be equal.
    let half = recovery(Outcome::StateOverwritten, &[(ChangeOp::Add, "(open microwave$5)")], &[]);
    check(overwrite, Some(half), &["recovery.state_changes"]);
    check(overwrite, None, &["recovery"]);
    let refused = recovery(Outcome::Unchanged, &[], &[]);
    check(
        overwrite,
        Some(RecoveryAnswer { now_available: vec![], ..refused }),
        &["recovery.case", "recovery.outcome", "recovery.state_changes", "recovery.now_available"],
    );
    let moved = recovery(Outcome::VerifiedMovement, &[], &["mug_green$8", "banana$12"]);
    let movement = r#"{"recovery": {"case": "object_localization", "outcome": "verified_movement", "added_instance": "mug_green$8"}}"#;
    check(movement, Some(moved.clone()), &[]);
    check(
        r#"{"recovery": {"case": "object_localization", "outcome": "added_directly", "added_instance": "mug_green$9"}}"#,
        Some(moved),
        &["recovery.outcome", "recovery.added_instance"],
    );
    let direct = recovery(Outcome::AddedDirectly, &[], &["mug_lilac$10"]);
    check(
        r#"{"recovery": {"case": "object_localization", "outcome": "added_directly", "added_class": "mug_lilac"}}"#,
        Some(direct.clone()),
        &[],
    );
    check(
        r#"{"recovery": {"case": "object_localization", "outcome": "added_directly", "added_class": "mug"}}"#,
        Some(direct),
        &["recovery.added_class"],
    );
}

#[test]
fn the_naive_baseline_is_judged_on_what_it_can_know() {
    let naive = Answer {
        divergence: Some(Divergence::SpecificAction),
        recovery: Some(recovery(Outcome::StateOverwritten, &[], &[])),
        names_symbols: false,
        ..Answer::default()
    };
    let e = expected(
        r#"{"divergence": "D_SA", "blocked_action": "(x a)", "unmet_preconditions": ["(p a)"],
            "recovery": {"case": "state_overwrite", "outcome": "state_overwritten", "state_changes": [{"op": "add", "literal": "(p a)"}]}}"#,
    );
    assert!(judge(&e, &naive).correct());
    let wrong = Answer { divergence: Some(Divergence::GeneralAction), ..naive };
    assert_eq!(fields(&judge(&e, &wrong)), ["divergence"]);
}

#[test]
fn outcomes_are_read_from_recovery_reports() {
    use crate::wire::{MovementSuggestion, Recovery};
    let base = Recovery {
        case: RecoveryCase::ObjectLocalization,
        state_changes: vec![],
        added_instances: vec!["mug_green$8".into()],
        movement_suggestion: Some(MovementSuggestion {
            base_delta: [0.6, 1.3, 0.0],
            text: String::new(),
            verified: true,
        }),
        now_available: vec![],
        explanation: String::new(),
        accepted: true,
        refusal: None,
    };
    let check = |r: Recovery, want: Outcome| assert_eq!(outcome_of(&r), want);
    check(base.clone(), Outcome::VerifiedMovement);
    check(Recovery { movement_suggestion: None, ..base.clone() }, Outcome::AddedDirectly);
    check(Recovery { accepted: false, ..base.clone() }, Outcome::Unchanged);
    check(
        Recovery {
            added_instances: vec![],
            movement_suggestion: None,
            state_changes: vec![crate::wire::StateChange {
                op: ChangeOp::Add,
                literal: "(open microwave$5)".into(),
                reason: "asserted".into(),
            }],
            ..base
        },
        Outcome::StateOverwritten,
    );
}

fn record(unit: &str, episode: &str, run: usize, correct: bool, judge_label: Option<bool>) -> RunRecord {
    RunRecord {
        episode: episode.into(),
        unit: unit.into(),
        run,
        correct,
        differences: if correct {
            vec![]
        } else {
            vec![Difference { field: "divergence".into(), expected: "D_SA".into(), actual: "D_GO".into() }]
        },
        judge_label,
        reply: "reply".into(),
        degraded: false,
        fallback: None,
    }
}

#[test]
fn aggregation_counts_the_answers_that_fell_back_and_names_the_run_by_them() {
    let fell_back = |mut r: RunRecord| {
        r.degraded = true;
        r
    };
    let records = [
        fell_back(record("a", "a1", 1, true, None)),
        record("a", "a2", 1, false, None),
        fell_back(record("b", "b1", 1, false, None)),
    ];
    let report = aggregate(3, 1, &records, &setup());
    assert_eq!((report.units["a"].degraded, report.units["b"].degraded, report.overall.degraded), (1, 1, 2));
    assert_eq!(report.system, "test (2 of 3 answers fell back to the embedded matcher)");
    let all: Vec<RunRecord> = records.iter().cloned().map(fell_back).collect();
    assert_eq!(aggregate(3, 1, &all, &setup()).system, "test (every answer fell back to the embedded matcher)");
    let none: Vec<RunRecord> = records.iter().map(|r| RunRecord { degraded: false, ..r.clone() }).collect();
    let report = aggregate(3, 1, &none, &setup());
    assert_eq!((report.system.as_str(), report.overall.degraded), ("test", 0));
}

#[test]
fn aggregation_counts_the_fallbacks_by_cause_per_unit() {
    let fell_back = |mut r: RunRecord, cause: Option<&str>| {
        r.degraded = true;
        r.fallback = cause.map(str::to_owned);
        r
    };
    let records = [
        fell_back(record("a", "a1", 1, true, None), Some("deadline")),
        fell_back(record("a", "a2", 1, false, None), Some("deadline")),
        fell_back(record("a", "a3", 1, false, None), Some("ungrounded")),
        record("b", "b1", 1, true, None),
        fell_back(record("b", "b2", 1, true, None), None),
    ];
    let report = aggregate(5, 1, &records, &setup());
    let by = |pairs: &[(&str, usize)]| pairs.iter().map(|(c, n)| ((*c).to_owned(), *n)).collect::<BTreeMap<_, _>>();
    assert_eq!(report.units["a"].fallbacks, by(&[("deadline", 2), ("ungrounded", 1)]));
    assert_eq!(report.units["b"].fallbacks, by(&[("unknown", 1)]));
    assert_eq!(report.overall.fallbacks, by(&[("deadline", 2), ("ungrounded", 1), ("unknown", 1)]));
    // A unit none of whose answers fell back says nothing of causes, in JSON too.
    let clean = aggregate(1, 1, &[record("c", "c1", 1, true, None)], &setup());
    assert!(clean.overall.fallbacks.is_empty());
    assert!(!serde_json::to_string(&clean).unwrap().contains("fallbacks"));
}

fn setup() -> RunSetup {
    RunSetup { system: "test".into(), dictionary: true, deterministic: false }
}

#[test]
fn aggregation_counts_every_run_per_unit() {
    let records = [
        record("a", "a1", 1, true, None),
        record("a", "a2", 1, false, None),
        record("b", "b1", 1, true, None),
        record("a", "a1", 2, true, None),
        record("a", "a2", 2, true, None),
        record("b", "b1", 2, false, None),
    ];
    let report = aggregate(3, 2, &records, &setup());
    let score = |u: &str| {
        let s = &report.units[u];
        (s.episodes, s.n, s.correct, s.accuracy)
    };
    assert_eq!(score("a"), (2, 4, 3, 0.75));
    assert_eq!(score("b"), (1, 2, 1, 0.5));
    assert_eq!((report.overall.n, report.overall.correct), (6, 4));
    let failures: Vec<(&str, usize)> = report.failures.iter().map(|f| (f.episode.as_str(), f.run)).collect();
    assert_eq!(failures, [("a2", 1), ("b1", 2)]);
    assert!(report.judge.is_none());
    let json = serde_json::to_value(&report).unwrap();
    assert_eq!(json["episodes"], 3);
    assert_eq!(json["runs"], 2);
    assert_eq!(json["units"]["a"]["n"], 4);
    assert_eq!(json["failures"][0]["differences"][0]["field"], "divergence");
    assert_eq!(
        units_csv(&report),
        "unit,episodes,n,correct,accuracy\na,2,4,3,0.7500\nb,1,2,1,0.5000\noverall,3,6,4,0.6667\n"
    );
}

#[test]
fn aggregation_compares_the_two_judges() {
    let records = [
        record("a", "a1", 1, true, Some(true)),
        record("a", "a2", 1, false, Some(false)),
        record("a", "a3", 1, true, Some(false)),
        record("a", "a4", 1, false, None),
    ];
    let report = aggregate(4, 1, &records, &setup());
    let judge = report.judge.unwrap();
    assert_eq!((judge.labelled, judge.unparsed), (3, 1));
    assert!((judge.agreement - 2.0 / 3.0).abs() < 1e-9);
    assert!((judge.kappa.unwrap() - 0.4).abs() < 1e-9, "{:?}", judge.kappa);
    assert_eq!(report.units["a"].judge_accuracy, Some(1.0 / 3.0));
}

#[test]
fn cohen_kappa_table() {
    let check = |a: &[u8], b: &[u8], want: Option<f64>| {
        let a: Vec<bool> = a.iter().map(|x| *x == 1).collect();
        let b: Vec<bool> = b.iter().map(|x| *x == 1).collect();
        let got = cohen_kappa(&a, &b);
        match (got, want) {
            (Some(g), Some(w)) => assert!((g - w).abs() < 1e-9, "{a:?} {b:?}: {g} != {w}"),
            _ => assert_eq!(got, want, "{a:?} {b:?}"),
        }
    };
    check(&[1, 0, 1, 0], &[1, 0, 1, 0], Some(1.0));
    check(&[1, 0, 1, 0], &[0, 1, 0, 1], Some(-1.0));
    check(&[1, 1, 1], &[1, 1, 1], Some(1.0));
    // Wikipedia's example: 50 items, 20 yes/yes, 15 no/no, 5 yes/no, 10 no/yes: kappa 0.4.
    let mut a = Vec::new();
    let mut b = Vec::new();
    for (x, y, n) in [(1, 1, 20), (0, 0, 15), (1, 0, 5), (0, 1, 10)] {
        a.extend(std::iter::repeat_n(x, n));
        b.extend(std::iter::repeat_n(y, n));
    }
    check(&a, &b, Some(0.4));
    // Always-true rater against a mixed one: no agreement beyond chance.
    check(&[1, 1, 1, 1], &[1, 0, 1, 0], Some(0.0));
    check(&[], &[], None);
    check(&[1], &[1, 0], None);
}

#[test]
fn judge_answers_are_read_leniently_and_never_panic() {
    let check = |text: &str, want: Result<bool, ()>| {
        assert_eq!(parse_judge(text).map_err(|_| ()), want, "{text}");
    };
    check(r#"{"reasoning": "same cause", "label": true}"#, Ok(true));
    check("```json\n{\"reasoning\": \"names {another} object\", \"label\": false}\n```", Ok(false));
    check(r#"Sure. {"correct": "yes"}"#, Ok(true));
    check(r#"{"verdict": "incorrect"}"#, Ok(false));
    check("The reply is correct.\nLabel: TRUE", Ok(true));
    check(r#"{"label": 3}"#, Err(()));
    check("I cannot decide.", Err(()));
    check("{{{{", Err(()));
    check("", Err(()));
}

#[test]
fn naive_answers_are_read_into_unnamed_answers() {
    let check = |text: &str, want: Result<(Option<Divergence>, Option<Outcome>), ()>| {
        let got = parse_naive(text).map(|a| {
            assert!(!a.names_symbols);
            (a.divergence, a.recovery.map(|r| r.outcome))
        });
        assert_eq!(got.map_err(|_| ()), want, "{text}");
    };
    check(
        r#"{"divergence": "D_SA", "recovery": null, "explanation": "The door is closed."}"#,
        Ok((Some(Divergence::SpecificAction), None)),
    );
    check(
        r#"Here: {"divergence": "d-so", "recovery": "move", "explanation": "x"}"#,
        Ok((Some(Divergence::SpecificObject), Some(Outcome::VerifiedMovement))),
    );
    check(r#"{"divergence": "question", "recovery": "add"}"#, Ok((None, Some(Outcome::AddedDirectly))));
    check(
        r#"{"divergence": "FD", "recovery": "update state"}"#,
        Ok((Some(Divergence::False), Some(Outcome::StateOverwritten))),
    );
    check(r#"{"divergence": "maybe"}"#, Err(()));
    check(r#"{"divergence": "D_GO", "recovery": "teleport"}"#, Err(()));
    check("no json here", Err(()));
}

const EPISODE: &str = r#"{
  "format": "reconcile-episodes/1",
  "unit": "recovery_suggestion",
  "episodes": [{
    "id": "k1", "scene": "kitchen.json", "query": "Why won't you put the green mug in the microwave?",
    "rebuttal": "But the microwave is open!",
    "expected": {"divergence": "D_SA"},
    "reference": "The microwave is closed.",
    "reference_recovery": "Thanks, it is open now."
  }]
}"#;

#[test]
fn episode_files_are_checked() {
    let file = parse_episode_file("e.json", EPISODE).unwrap();
    assert_eq!(file.episodes[0].expected.divergence, Some(Some(Divergence::SpecificAction)));
    assert_eq!(file.episodes[0].expected.object_class, None);
    let check = |text: String, want: &str| {
        let error = parse_episode_file("e.json", &text).unwrap_err().to_string();
        assert!(error.contains(want), "{error}");
    };
    check(EPISODE.replace("reconcile-episodes/1", "other/2"), "unknown format `other/2`");
    check(EPISODE.replace(r#""divergence": "D_SA""#, ""), "judges nothing");
    check(
        EPISODE
            .replace(r#""rebuttal": "But the microwave is open!","#, "")
            .replace(r#""divergence": "D_SA""#, r#""recovery": {"case": "none", "outcome": "unchanged"}"#),
        "no rebuttal",
    );
    check(EPISODE.replace(r#""query""#, r#""qeury""#), "unknown field `qeury`");
    check(EPISODE.replace(r#""D_SA""#, r#""D_XX""#), "not a valid episode file");
}

#[test]
fn the_judge_prompt_carries_the_criteria_and_the_episode() {
    let file = parse_episode_file("e.json", EPISODE).unwrap();
    let prompt = judge_prompt(&file.episodes[0], "I believe the microwave is closed.");
    assert!(prompt.system.starts_with("You label the replies"), "{}", prompt.system);
    assert!(prompt.system.contains("same missing condition"));
    for part in [
        "The person asked: Why won't you put the green mug in the microwave?",
        "the person said: But the microwave is open!",
        "Reference answer: The microwave is closed.",
        "Reference answer to what the person said: Thanks, it is open now.",
        "I believe the microwave is closed.",
    ] {
        assert!(prompt.user.contains(part), "{part} not in {}", prompt.user);
    }
    assert!(!prompt.user.contains("{{"), "{}", prompt.user);
}

#[test]
fn templates_split_and_fill() {
    let p = prompt::render(
        "# System\n\nBe {{who}}.\n\n# User\n\nHi {{name}}\n{{empty}}\n\nBye",
        &[("who", "kind"), ("name", "Ada"), ("empty", "")],
    );
    assert_eq!(p.system, "Be kind.");
    assert_eq!(p.user, "Hi Ada\n\nBye");
}

#[test]
fn unreadable_answers_say_what_is_wrong() {
    assert_eq!(parse_judge(r#"{"label": 3}"#), Err(UnreadableAnswer::NotABoolean { key: "label", value: "3".into() }));
    assert_eq!(parse_judge("I cannot decide."), Err(UnreadableAnswer::NoLabel));
    assert_eq!(parse_naive("no object here").map(|_| ()), Err(UnreadableAnswer::NoJsonObject));
    assert_eq!(
        parse_naive(r#"{"divergence": "maybe"}"#).map(|_| ()),
        Err(UnreadableAnswer::UnknownDivergence("maybe".into()))
    );
    assert_eq!(
        parse_naive(r#"{"divergence": 7}"#).map(|_| ()),
        Err(UnreadableAnswer::NotAString("divergence", "7".into()))
    );
    assert_eq!(
        parse_naive(r#"{"divergence": "D_SA", "recovery": "teleport"}"#).map(|_| ()),
        Err(UnreadableAnswer::UnknownRecovery("teleport".into()))
    );
    assert_eq!(UnreadableAnswer::UnknownRecovery("teleport".into()).to_string(), "unknown recovery `teleport`");
}
