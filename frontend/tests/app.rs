//! The web app in a real browser (wasm-bindgen-test, headless Chromium): components mounted into
//! fresh elements on fake browser services and a fake server that answers with the core, and the
//! pure logic beneath them (badge words, backoff, naming the choices, the JSON Lines export).
#![expect(clippy::unwrap_used, clippy::expect_used, reason = "tests fail loudly")]

use leptos::prelude::*;
use reconcile_core::lexical::LexicalOracle;
use reconcile_core::recover::{RecoverOptions, recover_answered};
use reconcile_core::wire::{ConversationTurn, Divergence, TurnKind};
use reconcile_frontend::client::{Api, ClientError, HttpClient};
use reconcile_frontend::commands;
use reconcile_frontend::export::conversation_jsonl;
use reconcile_frontend::live::backoff_sequence;
use reconcile_frontend::local::scene_of;
use reconcile_frontend::services::{Heard, KeyValueStore, StreamSignal};
use reconcile_frontend::speech::{SPEECH_KEY, speech_default};
use reconcile_frontend::store::{
    Asked, ConnectionStoreFields, PageStoreFields, Rebuttal, RebuttalOutcome, Reply, StreamState, Turn,
};
use reconcile_frontend::ui::app::{Shell, SpeechSwitch};
use reconcile_frontend::ui::conversation::{LATER_WORDS, ON_TABLET_WORDS, Transcript};
use reconcile_frontend::words::{Typed, badge_words, candidate_labels, thousands, typed_problem};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

mod support;
use support::*;

// ----- pure logic ------------------------------------------------------------------------------

#[wasm_bindgen_test]
fn badge_words_name_each_divergence() {
    let table = [
        (Divergence::GeneralObject, "I don't know this object"),
        (Divergence::False, "I can, after all"),
        (Divergence::SpecificObject, "I haven't seen it"),
        (Divergence::SpecificAction, "something is in the way"),
        (Divergence::GeneralAction, "I wasn't trained for this"),
    ];
    for (divergence, words) in table {
        assert_eq!(badge_words(divergence), words, "{divergence}");
    }
}

#[wasm_bindgen_test]
fn what_cannot_be_sent_is_said_in_words_with_the_limit() {
    assert_eq!(typed_problem("Why can't you grasp the mug?", Typed::Question), None);
    assert_eq!(typed_problem("  \n ", Typed::Question).as_deref(), Some("Please type or say a question first."));
    assert_eq!(typed_problem("", Typed::Rebuttal).as_deref(), Some("Please say what is not right first."));
    let pasted = "a".repeat(200_000);
    let said = typed_problem(&pasted, Typed::Question).unwrap();
    assert!(said.starts_with("That is 200,000 characters long. A question can be at most 2,000"), "{said}");
    assert!(typed_problem(&"b".repeat(2001), Typed::Rebuttal).unwrap().contains("What you tell the robot can be"));
    assert_eq!(typed_problem(&"c".repeat(2000), Typed::Rebuttal), None);
    assert_eq!([thousands(0), thousands(999), thousands(1000), thousands(1234567)], ["0", "999", "1,000", "1,234,567"]);
}

#[wasm_bindgen_test]
fn backoff_doubles_from_one_second_to_thirty() {
    assert_eq!(backoff_sequence(8), [1000, 2000, 4000, 8000, 16000, 30000, 30000, 30000]);
}

#[wasm_bindgen_test]
fn speech_is_on_by_default_only_on_the_tablet_and_then_as_chosen() {
    let table = [
        (None, true, true),
        (None, false, false),
        (Some("off"), true, false),
        (Some("on"), false, true),
        (Some("garbage"), false, false),
    ];
    for (stored, touch, expected) in table {
        assert_eq!(speech_default(stored, touch), expected, "stored {stored:?}, touch layout {touch}");
    }
}

#[wasm_bindgen_test]
fn choices_are_named_in_words_and_twins_told_apart() {
    let mut file = kitchen_file();
    // A second green mug, on the table but not known to be clean.
    file.world_model.instances.push(serde_json::from_str(r#"{"id": "mug_green$9", "class": "mug_green"}"#).unwrap());
    file.world_model.state.push("(on mug_green$9 table$7)".into());
    let mut report = kitchen_report("local", true);
    report.scene = file;
    let scene = scene_of(&report).unwrap();
    let labels = candidate_labels(
        &scene,
        &["mug_green".into(), "mug_red".into(), "(grasp red_apple$1)".into(), "thermos$3".into()],
    );
    assert_eq!(labels, ["The green mug", "The red mug", "Grasp the red apple", "The thermos"]);
    let twins = candidate_labels(&scene, &["mug_green$2".into(), "mug_green$9".into()]);
    assert_eq!(twins, ["The green mug, which is clean", "The green mug (number 2)"]);
    assert!(twins.iter().all(|l| !l.contains('$')));
}

#[wasm_bindgen_test]
fn the_conversation_log_has_one_wire_turn_per_request() {
    let question = explained("the green mug");
    assert!(question.divergence.is_none() && !question.candidates.is_empty(), "{question:?}");
    let blocked = explained("Why can't you pour into the green mug?");
    let report = recover_answered(
        &kitchen(),
        "Why can't you pour into the green mug?",
        &[],
        "But you are holding the thermos!",
        &mut LexicalOracle::new(),
        &RecoverOptions::default(),
    )
    .unwrap()
    .report;
    let first_choice = question.candidates[0].clone();
    let turns = vec![
        Turn {
            answers: vec![first_choice.clone()],
            asked: vec![Asked { explanation: question.clone(), on_tablet: false, choice: first_choice.clone() }],
            ..answered(1, "the green mug", blocked.clone())
        },
        Turn {
            rebuttals: vec![
                Rebuttal {
                    id: 3,
                    text: "But you are holding the thermos!".into(),
                    at: "2026-01-01T00:01:00Z".into(),
                    outcome: RebuttalOutcome::Done(Box::new(report.clone())),
                },
                Rebuttal {
                    id: 4,
                    text: "still waiting".into(),
                    at: "2026-01-01T00:02:00Z".into(),
                    outcome: RebuttalOutcome::Pending,
                },
            ],
            ..answered(2, "Why can't you pour into the green mug?", blocked.clone())
        },
        Turn { reply: Reply::Pending, ..answered(5, "not answered yet", blocked.clone()) },
    ];
    let text = conversation_jsonl(&turns, "operator");
    let lines: Vec<ConversationTurn> = text.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 4, "{text}");
    assert_eq!(lines.iter().map(|l| l.id).collect::<Vec<_>>(), [1, 2, 3, 4]);
    assert_eq!(lines[0].answers, Vec::<String>::new());
    assert_eq!(lines[0].explanation, question);
    assert_eq!(lines[1].answers, [first_choice]);
    assert_eq!(lines[2].kind, TurnKind::Explain);
    assert_eq!(lines[3].kind, TurnKind::Recover);
    assert_eq!(lines[3].rebuttal.as_deref(), Some("But you are holding the thermos!"));
    assert_eq!(lines[3].recovery.as_ref(), Some(&report.recovery));
    assert!(lines.iter().all(|l| l.who == "operator"));
    assert!(text.ends_with('\n'));
}

#[wasm_bindgen_test]
fn the_event_stream_carries_the_token_as_a_query_parameter() {
    let client = HttpClient::new("");
    assert_eq!(client.events_url(), "/api/events");
    client.set_token(Some("s3cret &=".into()));
    assert_eq!(client.events_url(), "/api/events?access_token=s3cret%20%26%3D");
}

// ----- components ------------------------------------------------------------------------------

#[wasm_bindgen_test]
async fn the_transcript_is_a_log_with_badges_in_words() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Transcript /> });
    commands::adopt_scene(ctx, kitchen_report("local", true)).unwrap();
    let queries = [
        "Why can't you grasp the pineapple?",
        "Why can you not grasp the apple?",
        "Why can you not grasp the purple mug?",
        "Why can't you pour into the green mug?",
        "Why can't you cut the apple?",
    ];
    let turns: Vec<Turn> = queries.iter().enumerate().map(|(i, q)| answered(i as u64 + 1, q, explained(q))).collect();
    ctx.store.conversation().set(turns);
    settle().await;
    let log = all(&root, "[role=log]");
    assert_eq!(log.len(), 1, "one transcript with role=log");
    assert_eq!(log[0].tag_name().to_lowercase(), "ol");
    assert_eq!(
        texts(&root, ".badge"),
        [
            "I don't know this object",
            "I can, after all",
            "I haven't seen it",
            "something is in the way",
            "I wasn't trained for this"
        ]
    );
    let shown = log[0].text_content().unwrap();
    for raw in ["D_GO", "D_SO", "D_SA", "D_GA", "FD", "$", "(grasp"] {
        assert!(!shown.contains(raw), "the conversation shows `{raw}`: {shown}");
    }
    // What would make pouring possible, as numbered steps.
    assert_eq!(texts(&root, "ol.steps li"), ["Grasp the thermos"]);
}

#[wasm_bindgen_test]
async fn a_choice_is_a_button_in_words_and_continues_the_same_turn() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    ask(&root, "the green mug").await;
    let asked = fakes.server.explains.borrow().clone();
    assert_eq!(asked.len(), 1);
    let candidates = ctx.store.with_untracked(|p| p.current_explanation().unwrap().candidates.clone());
    assert!(candidates.len() > 1, "the robot asks back: {candidates:?}");
    let choices = all(&root, ".choices button");
    assert_eq!(choices.len(), candidates.len());
    let names: Vec<String> = choices.iter().map(|b| b.text_content().unwrap()).collect();
    assert!(names.iter().all(|n| !n.contains('$') && !n.contains('(')), "choices in words: {names:?}");
    assert!(names.iter().any(|n| n == "Grasp the green mug"), "{names:?}");
    let index = names.iter().position(|n| n == "Grasp the green mug").unwrap();
    choices[index].click();
    settle().await;
    let requests = fakes.server.explains.borrow().clone();
    assert_eq!(requests.len(), 2);
    assert_eq!(requests[1].query, "the green mug");
    assert_eq!(requests[1].answers, [candidates[index].clone()]);
    assert_eq!(all(&root, "li.turn").len(), 1, "the same turn continues");
    assert_eq!(texts(&root, ".person p"), ["the green mug", "Grasp the green mug"]);
    assert_eq!(texts(&root, ".badge"), ["I can, after all"]);
}

#[wasm_bindgen_test]
async fn a_viewer_gets_no_rebuttal_box_and_no_undo_but_an_operator_does() {
    for (role, may_change) in [("viewer", false), ("operator", true)] {
        let fakes = Fakes::new(kitchen_report(role, may_change));
        let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
        commands::start(ctx);
        settle().await;
        ask(&root, "Why can't you pour into the green mug?").await;
        assert_eq!(texts(&root, ".badge"), ["something is in the way"], "{role}");
        let rebuttal = labelled_field(&root, "That's not right because...");
        let undo = all(&root, "button").into_iter().find(|b| b.text_content().unwrap().starts_with("Undo"));
        assert_eq!(rebuttal.is_some(), may_change, "{role}: the rebuttal box");
        assert_eq!(undo.is_some(), may_change, "{role}: Undo");
        assert!(texts(&root, ".role").iter().any(|r| r.starts_with(if may_change { "Operator" } else { "Viewer" })));
    }
}

#[wasm_bindgen_test]
async fn only_the_newest_answer_holds_a_rebuttal_box_open() {
    let fakes = Fakes::new(kitchen_report("operator", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    let boxes = |root: &web_sys::HtmlElement| all(root, "form.rebut").len();
    ask(&root, "Why can't you pour into the green mug?").await;
    assert_eq!((boxes(&root), button(&root, "Correct this answer").is_some()), (1, false));
    ask(&root, "Why can't you grasp the thermos?").await;
    assert_eq!(texts(&root, ".badge").len(), 2, "two answers");
    // One open box, under the newest answer; the earlier answer offers its own.
    assert_eq!(boxes(&root), 1);
    let turns = all(&root, "li.turn");
    assert_eq!(all(&turns[1], "form.rebut").len(), 1, "the newest answer's box");
    button(&turns[0], "Correct this answer").expect("the earlier answer offers a box").click();
    settle().await;
    assert_eq!((boxes(&root), all(&turns[0], "form.rebut").len()), (2, 1));
    assert!(button(&root, "Correct this answer").is_none());
    // A box the person typed in stays, with their words, when another answer comes.
    let newest = all(&turns[1], "textarea").pop().unwrap();
    type_into(&newest, "But you are holding");
    settle().await;
    ask(&root, "Why can't you open the microwave?").await;
    let turns = all(&root, "li.turn");
    assert_eq!(turns.len(), 3);
    let kept = all(&turns[1], "textarea").pop().expect("the typed-in box stays open");
    assert_eq!(
        wasm_bindgen::JsCast::unchecked_into::<web_sys::HtmlTextAreaElement>(kept).value(),
        "But you are holding"
    );
    assert_eq!(boxes(&root), 3, "the opened, the typed-in and the newest");
}

#[wasm_bindgen_test]
async fn a_rebuttal_is_previewed_on_the_tablet_then_sent() {
    let fakes = Fakes::new(kitchen_report("operator", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    ask(&root, "Why can't you pour into the green mug?").await;
    let field = labelled_field(&root, "That's not right because...").unwrap();
    type_into(&field, "But you are holding the thermos!");
    fakes.timer.fire(0);
    settle().await;
    let preview = texts(&root, ".preview li").join(" ");
    assert!(preview.contains("the thermos is grasped"), "{preview}");
    assert!(fakes.server.recovers.borrow().is_empty(), "a preview sends nothing");
    button(&root, "Tell the robot").unwrap().click();
    settle().await;
    assert_eq!(fakes.server.recovers.borrow().len(), 1);
    assert_eq!(fakes.server.recovers.borrow()[0].rebuttal, "But you are holding the thermos!");
    let changed = texts(&root, ".recovery .facts li");
    assert!(changed.iter().any(|c| c == "The thermos is grasped"), "{changed:?}");
    assert!(texts(&root, ".recovery .badge").contains(&"I've updated my model".to_owned()));
}

#[wasm_bindgen_test]
async fn the_speech_switch_is_remembered() {
    let mut fakes = Fakes::new(kitchen_report("local", true));
    fakes.touch_layout = true;
    let (root, _) = mount_with(fakes.services(), || view! { <SpeechSwitch /> });
    let switch = all(&root, "[role=switch]").pop().expect("a switch");
    assert_eq!(switch.get_attribute("aria-checked").as_deref(), Some("true"), "on by default on the tablet");
    switch.click();
    settle().await;
    assert_eq!(switch.get_attribute("aria-checked").as_deref(), Some("false"));
    assert_eq!(fakes.local.get(SPEECH_KEY).as_deref(), Some("off"));
    // A new page on the same storage starts switched off.
    let (again, _) = mount_with(fakes.services(), || view! { <SpeechSwitch /> });
    let switch = all(&again, "[role=switch]").pop().unwrap();
    assert_eq!(switch.get_attribute("aria-checked").as_deref(), Some("false"));
}

#[wasm_bindgen_test]
async fn answers_are_read_aloud_when_speech_is_on() {
    let mut fakes = Fakes::new(kitchen_report("local", true));
    fakes.touch_layout = true;
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    ask(&root, "Why can you not grasp the apple?").await;
    let spoken = fakes.speaker.spoken.borrow().clone();
    assert_eq!(spoken.len(), 1);
    assert!(spoken[0].starts_with("Actually, I can grasp"), "{spoken:?}");
    commands::set_speech(ctx, false);
    ask(&root, "Why can you not grasp the apple?").await;
    assert_eq!(fakes.speaker.spoken.borrow().len(), 1, "nothing read with speech off");
}

#[wasm_bindgen_test]
async fn the_microphone_is_hidden_without_speech_recognition_and_asks_with_it() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, _) = mount_with(fakes.services(), || view! { <Shell /> });
    assert!(button(&root, "Speak").is_none());

    let mut fakes = Fakes::new(kitchen_report("local", true));
    fakes.listener = Rc::new(FakeListener { available: true, report: RefCell::new(None) });
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    button(&root, "Speak").expect("a microphone button").click();
    let heard = fakes.listener.report.borrow().clone().expect("listening");
    heard(Heard::Words { text: "why can't you pour into the green".into(), is_final: false });
    heard(Heard::Words { text: "why can't you pour into the green mug".into(), is_final: true });
    settle().await;
    let asked = fakes.server.explains.borrow().clone();
    assert_eq!(asked.len(), 1);
    assert_eq!(asked[0].query, "why can't you pour into the green mug");
}

#[wasm_bindgen_test]
async fn offline_answers_come_from_the_tablet_and_say_so() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    fakes.server.online.set(false);
    ask(&root, "Why can't you pour into the green mug?").await;
    assert_eq!(texts(&root, ".badge"), ["something is in the way"]);
    assert_eq!(texts(&root, ".on-tablet"), [ON_TABLET_WORDS]);
    let banner = texts(&root, ".banner").join(" ");
    assert!(banner.contains("The robot's server can't be reached"), "{banner}");
    // No rebuttal can be applied while offline: the server is the only writer.
    let field = labelled_field(&root, "That's not right because...").unwrap();
    type_into(&field, "But you are holding the thermos!");
    button(&root, "Tell the robot").unwrap().click();
    settle().await;
    let failed = texts(&root, ".recovery, .failed").join(" ");
    assert!(failed.contains("nothing was changed"), "{failed}");
    assert!(button(&root, "Try again").is_some());
    // Back online, the server answers again and nothing is marked.
    fakes.server.online.set(true);
    ask(&root, "Why can you not grasp the apple?").await;
    assert_eq!(texts(&root, ".on-tablet").len(), 1, "only the offline answer is marked");
}

#[wasm_bindgen_test]
async fn a_failed_request_says_so_and_offers_try_again() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    *fakes.server.fail_next.borrow_mut() =
        Some(ClientError::Server { status: 503, message: "the server is busy; try again in a moment".into() });
    ask(&root, "Why can't you pour into the green mug?").await;
    let failed = texts(&root, ".failed p").join(" ");
    assert!(failed.contains("the server is busy"), "{failed}");
    button(&root, "Try again").expect("Try again").click();
    settle().await;
    assert_eq!(texts(&root, ".badge"), ["something is in the way"]);
    assert_eq!(fakes.server.explains.borrow().len(), 2);
}

#[wasm_bindgen_test]
async fn the_event_stream_reconnects_with_backoff_and_then_reloads() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    assert_eq!(root.get_attribute("data-ready"), None);
    assert_eq!(all(&root, ".app[data-ready=true]").len(), 1, "ready once the scene has loaded");
    assert_eq!(fakes.events.count(), 1);
    fakes.events.send(StreamSignal::Open);
    settle().await;
    assert_eq!(fakes.server.count("scene"), 1, "the first open reloads nothing");
    for attempt in 1..=4u32 {
        fakes.events.send(StreamSignal::Error);
        settle().await;
        let state = ctx.store.connection().stream().get_untracked();
        assert_eq!(state, StreamState::Reconnecting { attempt, delay_ms: 1000 << (attempt - 1) });
        assert_eq!(fakes.events.count(), attempt as usize, "no reconnection before the delay");
        fakes.timer.fire(1000);
        settle().await;
        assert_eq!(fakes.events.count(), attempt as usize + 1);
    }
    assert_eq!(fakes.timer.reconnect_delays(), [1000, 2000, 4000, 8000]);
    fakes.events.send(StreamSignal::Open);
    settle().await;
    assert_eq!(ctx.store.connection().stream().get_untracked(), StreamState::Open);
    assert_eq!(
        [fakes.server.count("scene"), fakes.server.count("actions"), fakes.server.count("history")],
        [2, 2, 2],
        "reloaded after reconnecting"
    );
    // The backoff starts again from one second.
    fakes.events.send(StreamSignal::Error);
    settle().await;
    assert_eq!(fakes.timer.reconnect_delays().last(), Some(&1000));
}

#[wasm_bindgen_test]
async fn a_change_event_updates_the_world_and_reloads_the_model() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    fakes.events.send(StreamSignal::Open);
    let mut world = commands::world_of(&kitchen_report("local", true));
    world.state.retain(|s| s != "(closed microwave$5)");
    world.state.push("(open microwave$5)".into());
    // The server's scene is the changed one from now on.
    {
        let mut report = fakes.server.report.borrow_mut();
        report.model_version = 1;
        report.scene.world_model.state = world.state.clone();
    }
    let event = serde_json::json!({
        "type": "change",
        "model_version": 1,
        "change": {
            "id": 1, "kind": "recovery", "who": "operator", "at": "2026-01-01T00:00:00Z",
            "query": "Why won't you put the green mug in the microwave?", "rebuttal": "But the microwave is open!",
            "state_changes": [
                {"op": "del", "literal": "(closed microwave$5)", "reason": "implied"},
                {"op": "add", "literal": "(open microwave$5)", "reason": "asserted"}
            ],
            "added_instances": [], "state_before": [], "state_after": []
        },
        "world": world,
    });
    fakes.events.send(StreamSignal::Event { name: "change".into(), data: event.to_string() });
    settle().await;
    let world_text = texts(&root, ".world li").join(" ");
    assert!(world_text.contains("The microwave: is open"), "{world_text}");
    let history = texts(&root, ".history li").join(" ");
    assert!(history.contains("the microwave is open"), "{history}");
    assert!(history.contains("But the microwave is open!"), "{history}");
    assert_eq!(fakes.server.count("scene"), 2, "the scene is fetched again");
    assert_eq!(fakes.server.count("actions"), 2, "the action graph is fetched again");
    // A scene report from before the change, arriving late, changes nothing.
    commands::adopt_scene(ctx, kitchen_report("local", true)).unwrap();
    settle().await;
    assert!(texts(&root, ".world li").join(" ").contains("The microwave: is open"));
}

/// A robot change that overrode a person's correction says so in the history, in words.
#[wasm_bindgen_test]
async fn a_conflict_between_a_correction_and_the_robot_is_shown() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    fakes.events.send(StreamSignal::Open);
    let world = commands::world_of(&kitchen_report("local", true));
    fakes.server.report.borrow_mut().model_version = 2;
    let event = serde_json::json!({
        "type": "change",
        "model_version": 2,
        "change": {
            "id": 2, "kind": "robot", "who": "robot", "at": "2026-01-01T00:00:00Z",
            "state_changes": [
                {"op": "del", "literal": "(open microwave$5)", "reason": "observed"},
                {"op": "add", "literal": "(closed microwave$5)", "reason": "observed"}
            ],
            "added_instances": [], "state_before": [], "state_after": [],
            "conflicts": [{
                "subject": "(open microwave$5)", "kind": "literal", "correction": 1,
                "corrected": true, "observed": false, "evidence": "changed"
            }]
        },
        "world": world,
    });
    fakes.events.send(StreamSignal::Event { name: "change".into(), data: event.to_string() });
    settle().await;
    let notes = texts(&root, ".history .conflict").join(" ");
    assert!(notes.contains("overrides the correction of change 1"), "{notes}");
    assert!(notes.contains("the microwave is open"), "what the correction held: {notes}");
}

#[wasm_bindgen_test]
async fn the_language_models_later_answer_is_shown_under_the_quick_one() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    fakes.events.send(StreamSignal::Open);
    // The built-in matcher answered because the model missed its deadline.
    let query = "Why can't you pour into the green mug?";
    let mut quick = explained("Why can't you pour into the cup?");
    quick.degraded = true;
    quick.degraded_reason = Some("the language model could not be reached: the answer's deadline of 5 s passed".into());
    ctx.store.conversation().write().push(answered(1, query, quick));
    settle().await;
    assert!(all(&root, ".robot.later").is_empty());
    let model = explained(query);
    let later = |query: &str, follows: Option<i64>| ConversationTurn {
        id: 8,
        kind: TurnKind::Explain,
        who: "local".into(),
        at: "2026-01-01T00:00:09Z".into(),
        query: query.into(),
        answers: Vec::new(),
        rebuttal: None,
        explanation: model.clone(),
        recovery: None,
        change_id: None,
        follows,
    };
    // A turn of someone else's question, or one that follows nothing, is not this turn's.
    for turn in [later("Why can't you grasp the apple?", Some(7)), later(query, None)] {
        let data = serde_json::json!({"type": "turn", "turn": turn}).to_string();
        fakes.events.send(StreamSignal::Event { name: "turn".into(), data });
        settle().await;
        assert!(all(&root, ".robot.later").is_empty(), "{turn:?}");
    }
    let data = serde_json::json!({"type": "turn", "turn": later(query, Some(7))}).to_string();
    fakes.events.send(StreamSignal::Event { name: "turn".into(), data });
    settle().await;
    let shown = texts(&root, ".robot.later").join(" ");
    assert!(shown.contains(LATER_WORDS), "{shown}");
    assert!(shown.contains(&model.explanation), "{shown}");
}

#[wasm_bindgen_test]
async fn a_token_is_asked_for_when_the_server_answers_401() {
    let fakes = Fakes::new(kitchen_report("operator", true));
    *fakes.server.required_token.borrow_mut() = Some("op-token".into());
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    let field = labelled_field(&root, "Access token").expect("the login field");
    assert_eq!(fakes.events.count(), 0, "no event stream without a token");
    type_into(&field, "op-token");
    settle().await;
    button(&root, "Sign in").unwrap().click();
    settle().await;
    assert!(labelled_field(&root, "Access token").is_none());
    assert_eq!(fakes.session.get(commands::TOKEN_KEY).as_deref(), Some("op-token"));
    assert_eq!(fakes.server.token().as_deref(), Some("op-token"));
    assert_eq!(fakes.events.count(), 1);
    assert_eq!(all(&root, ".app[data-ready=true]").len(), 1);
}

#[wasm_bindgen_test]
async fn the_panels_name_objects_and_mark_the_one_asked_about() {
    let fakes = Fakes::new(kitchen_report("local", true));
    let (root, ctx) = mount_with(fakes.services(), || view! { <Shell /> });
    commands::start(ctx);
    settle().await;
    let scene = texts(&root, "[data-view=scene] li");
    assert!(scene.contains(&"The green mug on the table".to_owned()), "{scene:?}");
    assert_eq!(texts(&root, "[data-view=camera] li"), ["The red apple", "The green mug on the table"]);
    ask(&root, "Why can't you pour into the green mug?").await;
    let marked = texts(&root, "[data-view=scene] li[aria-current=true]");
    assert_eq!(marked, ["The green mug on the table asked about"]);
    let blocked = texts(&root, ".blocked li").join(" ");
    assert!(blocked.contains("Pour from the thermos into the green mug: because the thermos is not grasped yet"));
    assert!(!blocked.contains('$'));
}
