//! The conversation: the transcript (a live `role="log"`), each answer with its badge in words,
//! the clarifying question's choices, what would make it possible, the rebuttal box with its
//! preview, and the box to ask in (typed or spoken).

use crate::commands;
use crate::ctx::Ctx;
use crate::local::{explain_here, preview_rebuttal};
use crate::services::Heard;
use crate::store::{Asked, PageStoreFields, Rebuttal, RebuttalOutcome, Reply, Turn, TurnStoreFields};
use crate::words::{
    ObjectNames, Typed, about_words, action_words, badge_kind, badge_words, candidate_labels, changes_words,
    movement_steps, typed_problem,
};
use leptos::html;
use leptos::prelude::*;
use reactive_stores::Field;
use reconcile_core::naming::{capitalise, join_and};
use reconcile_core::scene::Scene;
use reconcile_core::wire::{Explanation, RecoverReport};
use std::rc::Rc;
use std::sync::Arc;
use wasm_bindgen::JsCast;

/// How long typing must pause before the browser's core reads the words.
pub const DEBOUNCE_MS: u32 = 200;

/// The words that say an answer came from the browser's core.
pub const ON_TABLET_WORDS: &str = "Answered on this tablet; the robot's server is offline.";

/// The words over the language model's answer when it came after the built-in matcher's.
pub const LATER_WORDS: &str = "The language model has answered after all, and it reads your question differently:";

/// Example questions offered on an empty conversation.
const EXAMPLES: [&str; 3] = [
    "Why can't you pour into the green mug?",
    "Why won't you put the green mug in the microwave?",
    "Why can you not grasp the apple?",
];

fn scene_now(ctx: Ctx) -> Option<Arc<Scene>> {
    ctx.store.scene().get()
}

/// The conversation column: the transcript and the box to ask in.
#[component]
pub fn Conversation() -> impl IntoView {
    view! {
        <section class="conversation" aria-labelledby="conversation-title">
            <h2 id="conversation-title" class="visually-hidden">"Conversation"</h2>
            <Transcript />
            <AskBox />
        </section>
    }
}

/// Every turn of this session, as a live log.
#[component]
pub fn Transcript() -> impl IntoView {
    let ctx = Ctx::used();
    let log = NodeRef::<html::Ol>::new();
    // Keep the newest answer in view.
    Effect::new(move |_| {
        ctx.store.conversation().track();
        if let Some(log) = log.get() {
            request_animation_frame(move || log.set_scroll_top(log.scroll_height()));
        }
    });
    let empty = move || ctx.store.conversation().with(Vec::is_empty);
    view! {
        <ol class="transcript" role="log" aria-live="polite" aria-label="Conversation with the robot" node_ref=log>
            <For each=move || ctx.store.conversation() key=|turn| turn.id().get() let:turn>
                <TurnView turn />
            </For>
        </ol>
        <Show when=empty>
            <div class="examples">
                <p>"Ask why the robot won't do something, for example:"</p>
                <ul class="example-list">
                    {EXAMPLES
                        .iter()
                        .map(|example| {
                            view! {
                                <li>
                                    <button
                                        type="button"
                                        class="choice"
                                        on:click=move |_| {
                                            commands::ask(ctx, example);
                                        }
                                    >
                                        {*example}
                                    </button>
                                </li>
                            }
                        })
                        .collect_view()}
                </ul>
            </div>
        </Show>
    }
}

/// One turn: the question, any clarifying exchange, the answer and the rebuttals.
#[component]
pub fn TurnView(#[prop(into)] turn: Field<Turn>) -> impl IntoView {
    let ctx = Ctx::used();
    let id = turn.id().get_untracked();
    // Memos: a write to the conversation notifies every turn, but only a turn whose reply really
    // changed is drawn again (a half-typed rebuttal elsewhere keeps its words).
    let query = Memo::new(move |_| turn.query().get());
    let asked = Memo::new(move |_| turn.asked().get());
    let reply = Memo::new(move |_| turn.reply().get());
    let asked = move || {
        asked
            .get()
            .into_iter()
            .map(|Asked { explanation, on_tablet, choice }| {
                let chosen = move || label_of(scene_now(ctx).as_deref(), &choice);
                view! {
                    <div class="robot">
                        <RobotHead divergence=explanation.divergence on_tablet />
                        <p class="explanation">{explanation.explanation.clone()}</p>
                    </div>
                    <div class="person">
                        <span class="who">"You chose"</span>
                        <p>{chosen}</p>
                    </div>
                }
            })
            .collect_view()
    };
    // Operators may say what is wrong with an explanation (not with a question back).
    let rebuttable =
        move || reply.with(|r| r.explanation().is_some_and(|e| e.divergence.is_some())) && ctx.may_change_model();
    // Only the newest answer holds its box open, so the transcript never shows two and no one
    // wonders which answer a box corrects; an earlier one opens it on request. A box the person
    // has typed in stays open whatever comes after, so a new turn never takes their words.
    let newest = Memo::new(move |_| ctx.store.conversation().with(|turns| turns.last().map(|t| t.id) == Some(id)));
    let opened = RwSignal::new(false);
    let box_open = move || rebuttable() && (newest.get() || opened.get());
    let offer_box = move || rebuttable() && !box_open();
    let reply = move || match reply.get() {
        Reply::Pending => view! {
            <p class="robot pending" aria-busy="true">
                <span class="who">"Robot"</span>
                " is thinking\u{2026}"
            </p>
        }
        .into_any(),
        Reply::Failed { message } => view! {
            <div class="robot failed">
                <span class="who">"Robot"</span>
                <p>{message}</p>
                <button type="button" class="secondary" on:click=move |_| commands::retry(ctx, id)>
                    "Try again"
                </button>
            </div>
        }
        .into_any(),
        Reply::Answered { explanation, on_tablet } => {
            view! { <Answer turn_id=id explanation=*explanation on_tablet /> }.into_any()
        }
    };
    let later = Memo::new(move |_| turn.later().get());
    let later = move || {
        later.get().map(|explanation| {
            view! {
                <div class="robot later">
                    <RobotHead divergence=explanation.divergence on_tablet=false />
                    <p class="note">{LATER_WORDS}</p>
                    <p class="explanation">{explanation.explanation.clone()}</p>
                </div>
            }
        })
    };
    view! {
        <li class="turn">
            <div class="person">
                <span class="who">"You"</span>
                <p>{query}</p>
            </div>
            {asked}
            {reply}
            {later}
            <Rebuttals turn />
            <Show when=box_open>
                <RebuttalBox turn_id=id touched=opened />
            </Show>
            <Show when=offer_box>
                <button type="button" class="secondary correct-earlier" on:click=move |_| opened.set(true)>
                    "Correct this answer"
                </button>
            </Show>
        </li>
    }
}

fn label_of(scene: Option<&Scene>, symbol: &str) -> String {
    match scene {
        Some(scene) => candidate_labels(scene, &[symbol.to_owned()]).pop().unwrap_or_default(),
        None => capitalise(&reconcile_core::lexical::tokens(symbol).join(" ")),
    }
}

/// "Robot", the badge of the divergence in words, and whether the tablet answered.
#[component]
fn RobotHead(divergence: Option<reconcile_core::wire::Divergence>, on_tablet: bool) -> impl IntoView {
    view! {
        <div class="robot-head">
            <span class="who">"Robot"</span>
            {divergence
                .map(|d| {
                    view! {
                        <span class="badge" data-kind=badge_kind(d)>
                            {badge_words(d)}
                        </span>
                    }
                })}
            {on_tablet.then(|| view! { <p class="on-tablet">{ON_TABLET_WORDS}</p> })}
        </div>
    }
}

/// The robot's answer to a turn.
#[component]
pub fn Answer(turn_id: u64, explanation: Explanation, on_tablet: bool) -> impl IntoView {
    let ctx = Ctx::used();
    let asks_back = explanation.divergence.is_none() && !explanation.candidates.is_empty();
    let candidates = explanation.candidates.clone();
    let enabling = explanation.enabling_actions.clone();
    let degraded = explanation.degraded;
    view! {
        <div class="robot">
            <RobotHead divergence=explanation.divergence on_tablet />
            <p class="explanation">{explanation.explanation.clone()}</p>
            {degraded
                .then(|| {
                    view! {
                        <p class="note">"(Answered by my built-in word matcher: the language model did not answer.)"</p>
                    }
                })}
            {asks_back.then(|| view! { <Choices turn_id candidates=candidates.clone() /> })}
            {(!enabling.is_empty())
                .then(|| {
                    view! {
                        <h3 class="steps-title">"What would make it possible"</h3>
                        <ol class="steps">
                            {move || {
                                let scene = scene_now(ctx);
                                enabling
                                    .iter()
                                    .map(|a| {
                                        let words = scene
                                            .as_deref()
                                            .map(|s| capitalise(&action_words(s, a)))
                                            .unwrap_or_else(|| label_of(None, a));
                                        view! { <li>{words}</li> }
                                    })
                                    .collect_view()
                            }}
                        </ol>
                    }
                })}
        </div>
    }
}

/// The choices of a clarifying question, as large buttons named in words; a tap continues the
/// same turn with the choice as one more answer.
#[component]
pub fn Choices(turn_id: u64, candidates: Vec<String>) -> impl IntoView {
    let ctx = Ctx::used();
    let buttons = move || {
        let labels = match scene_now(ctx) {
            Some(scene) => candidate_labels(&scene, &candidates),
            None => candidates.iter().map(|c| label_of(None, c)).collect(),
        };
        candidates
            .iter()
            .cloned()
            .zip(labels)
            .map(|(symbol, label)| {
                view! {
                    <li>
                        <button type="button" class="choice" on:click=move |_| commands::choose(ctx, turn_id, &symbol)>
                            {label}
                        </button>
                    </li>
                }
            })
            .collect_view()
    };
    view! {
        <ul class="choices" aria-label="Choose one">
            {buttons}
        </ul>
    }
}

/// What the person said against a turn's explanation, and what came of it.
#[component]
fn Rebuttals(turn: Field<Turn>) -> impl IntoView {
    let ctx = Ctx::used();
    let turn_id = turn.id().get_untracked();
    let rebuttals = Memo::new(move |_| turn.rebuttals().get());
    move || {
        rebuttals
            .get()
            .into_iter()
            .map(|Rebuttal { id, text, outcome, .. }| {
                let outcome = match outcome {
                    RebuttalOutcome::Pending => view! {
                        <p class="robot pending" aria-busy="true">
                            <span class="who">"Robot"</span>
                            " is checking\u{2026}"
                        </p>
                    }
                    .into_any(),
                    RebuttalOutcome::Failed { message } => view! {
                        <div class="robot failed">
                            <span class="who">"Robot"</span>
                            <p>{message}</p>
                            <button
                                type="button"
                                class="secondary"
                                on:click=move |_| commands::retry_rebuttal(ctx, turn_id, id)
                            >
                                "Try again"
                            </button>
                        </div>
                    }
                    .into_any(),
                    RebuttalOutcome::Done(report) => view! { <RecoveryView report=*report /> }.into_any(),
                };
                view! {
                    <div class="person">
                        <span class="who">"You said"</span>
                        <p>{text}</p>
                    </div>
                    {outcome}
                }
            })
            .collect_view()
    }
}

/// What a rebuttal did to the robot's model, in words.
#[component]
pub fn RecoveryView(report: RecoverReport) -> impl IntoView {
    let ctx = Ctx::used();
    let recovery = report.recovery;
    let accepted = recovery.accepted;
    let refusal = recovery.refusal.clone();
    let explanation = recovery.explanation.clone();
    let show_explanation = refusal.as_deref().is_none_or(|r| !explanation.starts_with(&capitalise(r)));
    let changes = recovery.state_changes.clone();
    let added = recovery.added_instances.clone();
    let now_available = recovery.now_available.clone();
    let movement = recovery.movement_suggestion.clone();
    let named = move |f: &dyn Fn(&Scene) -> Vec<String>| scene_now(ctx).map(|s| f(&s)).unwrap_or_default();
    view! {
        <div class="robot recovery">
            <div class="robot-head">
                <span class="who">"Robot"</span>
                <span class="badge" data-kind=if accepted { "changed" } else { "unchanged" }>
                    {if accepted { "I've updated my model" } else { "I didn't change my model" }}
                </span>
            </div>
            {show_explanation.then(|| view! { <p class="explanation">{explanation.clone()}</p> })}
            {refusal
                .map(|r| {
                    view! {
                        <p class="refusal">
                            <strong>"Why not: "</strong>
                            {capitalise(&r)}
                        </p>
                    }
                })}
            {(!changes.is_empty())
                .then(|| {
                    let changes = changes.clone();
                    view! {
                        <h3 class="steps-title">"What changed in my model"</h3>
                        <ul class="facts">
                            {move || {
                                named(&|s| changes_words(s, &changes).iter().map(|c| capitalise(c)).collect())
                                    .into_iter()
                                    .map(|w| view! { <li>{w}</li> })
                                    .collect_view()
                            }}
                        </ul>
                    }
                })}
            {(!added.is_empty())
                .then(|| {
                    let added = added.clone();
                    view! {
                        <h3 class="steps-title">"Now in my model"</h3>
                        <ul class="facts">
                            {move || {
                                named(&|s| {
                                    let base = ctx.store.robot().with(|r| r.as_ref().and_then(|r| r.base));
                                    let names = ObjectNames::new(s, base);
                                    added.iter().map(|id| capitalise(&names.name(s, id))).collect()
                                })
                                    .into_iter()
                                    .map(|w| view! { <li>{w}</li> })
                                    .collect_view()
                            }}
                        </ul>
                    }
                })}
            {movement
                .map(|m| {
                    view! {
                        <h3 class="steps-title">"How to move so that I can see it"</h3>
                        <ol class="steps">
                            {movement_steps(&m.text).into_iter().map(|s| view! { <li>{s}</li> }).collect_view()}
                        </ol>
                        {(!m.verified)
                            .then(|| view! { <p class="note">"I could not check this view in my digital twin."</p> })}
                        <Show when=move || ctx.may_change_model()>
                            <DriveThere base_delta=m.base_delta />
                        </Show>
                    }
                })}
            {(!now_available.is_empty())
                .then(|| {
                    let now_available = now_available.clone();
                    view! {
                        <h3 class="steps-title">"What I can do now"</h3>
                        <ul class="facts">
                            {move || {
                                named(&|s| now_available.iter().map(|a| capitalise(&action_words(s, a))).collect())
                                    .into_iter()
                                    .map(|w| view! { <li>{w}</li> })
                                    .collect_view()
                            }}
                        </ul>
                    }
                })}
        </div>
    }
}

/// Where a "Drive there" stands.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Drive {
    Ready,
    Moving,
    Moved,
    Failed(String),
}

/// "Drive there" under a suggested movement (operators only): sends the movement to the robot
/// and says what came of it, with "Try again" when it did not move.
#[component]
pub fn DriveThere(base_delta: [f64; 3]) -> impl IntoView {
    let ctx = Ctx::used();
    let state = RwSignal::new(Drive::Ready);
    let go = move || {
        state.set(Drive::Moving);
        leptos::task::spawn_local(async move {
            let outcome = match commands::drive(ctx, base_delta).await {
                Ok(()) => Drive::Moved,
                Err(message) => Drive::Failed(message),
            };
            let _ = state.try_set(outcome);
        });
    };
    move || match state.get() {
        Drive::Ready => view! {
            <div class="drive">
                <button type="button" class="primary" on:click=move |_| go()>
                    "Drive there"
                </button>
            </div>
        }
        .into_any(),
        Drive::Moving => view! {
            <p class="drive pending" role="status" aria-busy="true">
                "Driving there\u{2026}"
            </p>
        }
        .into_any(),
        Drive::Moved => view! {
            <p class="drive done" role="status">
                "I drove there; the camera view shows what I see from here."
            </p>
        }
        .into_any(),
        Drive::Failed(message) => view! {
            <div class="drive failed" role="alert">
                <p>{message}</p>
                <button type="button" class="secondary" on:click=move |_| go()>
                    "Try again"
                </button>
            </div>
        }
        .into_any(),
    }
}

/// A debounced task: each call cancels the one before it.
#[derive(Clone)]
struct Debounce {
    generation: StoredValue<u64>,
}

impl Debounce {
    fn new() -> Self {
        Debounce { generation: StoredValue::new(0) }
    }

    fn run(&self, ctx: Ctx, millis: u32, task: impl FnOnce() + 'static) {
        let generation = self.generation;
        let mine = generation.try_update_value(|g| {
            *g += 1;
            *g
        });
        ctx.services().timer.after(
            millis,
            Box::new(move || {
                if generation.try_get_value() == mine {
                    task();
                }
            }),
        );
    }
}

/// The box under an explanation for saying what the robot got wrong (operators only), with a
/// preview of what it would change, computed on this tablet and applied nowhere.
#[component]
pub fn RebuttalBox(
    turn_id: u64,
    /// Set once the person has typed here: the turn then keeps the box open.
    #[prop(optional)]
    touched: Option<RwSignal<bool>>,
) -> impl IntoView {
    let ctx = Ctx::used();
    let text = RwSignal::new(String::new());
    let preview = RwSignal::new(None::<Result<RecoverReport, String>>);
    let problem = RwSignal::new(None::<String>);
    let debounce = Debounce::new();
    let field_id = format!("rebut-{turn_id}");
    let problem_id = format!("rebut-{turn_id}-problem");
    let update_preview = move || {
        let rebuttal = text.get_untracked();
        let Some((query, answers)) = ctx.store.conversation().with_untracked(|turns| {
            turns.iter().find(|t| t.id == turn_id).map(|t| (t.query.clone(), t.answers.clone()))
        }) else {
            return;
        };
        let Some(scene) = ctx.store.scene().get_untracked() else { return };
        // Nothing to preview in what cannot be sent; Send says why in words.
        if typed_problem(&rebuttal, Typed::Rebuttal).is_some() {
            preview.set(None);
            return;
        }
        let result = ctx.with_oracle(|oracle| preview_rebuttal(&scene, &query, &answers, &rebuttal, oracle));
        preview.set(result);
    };
    let on_input = {
        let debounce = debounce.clone();
        move |ev: leptos::ev::Event| {
            let typed = event_target_value(&ev);
            if let Some(touched) = touched.filter(|_| !typed.trim().is_empty()) {
                touched.set(true);
            }
            text.set(typed);
            problem.set(None);
            debounce.run(ctx, DEBOUNCE_MS, update_preview);
        }
    };
    let submit = move |ev: leptos::ev::SubmitEvent| {
        ev.prevent_default();
        let typed = text.get_untracked();
        if let Some(why) = typed_problem(&typed, Typed::Rebuttal) {
            problem.set(Some(why));
        } else if commands::rebut(ctx, turn_id, &typed) {
            text.set(String::new());
            preview.set(None);
        }
    };
    let preview_view = move || {
        let scene = scene_now(ctx)?;
        let report = preview.get()?;
        Some(match report {
            Err(message) => view! { <p class="preview">{message}</p> }.into_any(),
            Ok(report) => {
                let lines = preview_lines(&scene, &report);
                view! {
                    <div class="preview">
                        <p class="preview-title">"If you send this (checked on this tablet, nothing is changed yet):"</p>
                        <ul>{lines.into_iter().map(|l| view! { <li>{l}</li> }).collect_view()}</ul>
                    </div>
                }
                .into_any()
            }
        })
    };
    view! {
        <form class="rebut" on:submit=submit>
            <label for=field_id.clone()>"That's not right because..."</label>
            <div class="rebut-row">
                <textarea
                    id=field_id
                    rows="2"
                    prop:value=move || text.get()
                    on:input=on_input
                    placeholder="the microwave is open"
                    aria-invalid=move || problem.with(Option::is_some).then_some("true")
                    aria-describedby=problem_id.clone()
                ></textarea>
                <button type="submit" class="primary">
                    "Tell the robot"
                </button>
            </div>
            <p id=problem_id class="error input-problem" role="alert">
                {move || problem.get()}
            </p>
            <div aria-live="polite">{preview_view}</div>
        </form>
    }
}

/// What a previewed recovery would do, line by line.
pub fn preview_lines(scene: &Scene, report: &RecoverReport) -> Vec<String> {
    let recovery = &report.recovery;
    if let Some(refusal) = &recovery.refusal {
        return vec![format!("I would not change anything: {}", refusal.trim_end_matches('.'))];
    }
    let mut lines = Vec::new();
    let asserted = changes_words(scene, &recovery.state_changes);
    if !asserted.is_empty() {
        lines.push(capitalise(&format!("I would believe that {}.", join_and(&asserted))));
    }
    if let Some(movement) = &recovery.movement_suggestion {
        lines.push(capitalise(&format!("I would suggest: {}.", movement.text)));
    }
    if !recovery.added_instances.is_empty() {
        lines.push(format!("I would add {} to my model.", recovery.added_instances.len()));
    }
    if !recovery.now_available.is_empty() {
        let actions: Vec<String> = recovery.now_available.iter().map(|a| action_words(scene, a)).collect();
        lines.push(capitalise(&format!("Then I could {}.", join_and(&actions))));
    }
    if lines.is_empty() {
        lines.push(capitalise(recovery.explanation.trim()));
    }
    lines
}

/// The box to ask in: typed, or spoken where the browser recognises speech. While the person
/// types, the core in the browser shows what the words were matched to.
#[component]
pub fn AskBox() -> impl IntoView {
    let ctx = Ctx::used();
    let services = ctx.services();
    let text = RwSignal::new(String::new());
    let about = RwSignal::new(None::<String>);
    let listening = RwSignal::new(false);
    let problem = RwSignal::new(None::<String>);
    let debounce = Debounce::new();
    let can_listen = services.listener.available();
    let update_about = move || {
        let query = text.get_untracked();
        let scene = ctx.store.scene().get_untracked();
        let words = scene.and_then(|scene| {
            if query.trim().is_empty() {
                return None;
            }
            let explanation = ctx.with_oracle(|oracle| explain_here(&scene, &query, &[], oracle))?.ok()?;
            about_words(&scene, &explanation)
        });
        about.set(words);
    };
    let typed = {
        let debounce = debounce.clone();
        move |value: String| {
            text.set(value);
            problem.set(None);
            debounce.run(ctx, DEBOUNCE_MS, update_about);
        }
    };
    let send = move || {
        let typed = text.get_untracked();
        if let Some(why) = typed_problem(&typed, Typed::Question) {
            problem.set(Some(why));
        } else if commands::ask(ctx, &typed) {
            text.set(String::new());
            about.set(None);
        }
    };
    let on_input = {
        let typed = typed.clone();
        move |ev: leptos::ev::Event| typed(event_target_value(&ev))
    };
    // A question offered by a tap on an object: into the box, ready to send or change.
    {
        let typed = typed.clone();
        Effect::new(move |_| {
            if let Some(question) = ctx.store.draft().get() {
                ctx.store.draft().set(None);
                typed(question);
                if let Some(field) = document().get_element_by_id("ask-input")
                    && let Ok(field) = field.dyn_into::<web_sys::HtmlElement>()
                {
                    let _ = field.focus();
                }
            }
        });
    }
    let on_keydown = move |ev: leptos::ev::KeyboardEvent| {
        if ev.key() == "Enter" && !ev.shift_key() && !ev.is_composing() {
            ev.prevent_default();
            send();
        }
    };
    let listener = Rc::clone(&services.listener);
    let speak = move |_| {
        if listening.get_untracked() {
            listener.stop();
            return;
        }
        listening.set(true);
        let typed = typed.clone();
        let heard: Rc<dyn Fn(Heard)> = Rc::new(move |heard| match heard {
            Heard::Words { text: words, is_final } => {
                typed(words);
                if is_final {
                    send();
                }
            }
            Heard::Ended { .. } => listening.set(false),
        });
        listener.listen(heard);
    };
    view! {
        <form
            class="ask"
            on:submit=move |ev| {
                ev.prevent_default();
                send();
            }
        >
            <label for="ask-input" class="ask-label">
                "Ask the robot"
            </label>
            <div class="ask-row">
                <textarea
                    id="ask-input"
                    rows="2"
                    placeholder="Why can't you grasp the green mug?"
                    prop:value=move || text.get()
                    on:input=on_input
                    on:keydown=on_keydown
                    aria-invalid=move || problem.with(Option::is_some).then_some("true")
                    aria-describedby="ask-problem"
                ></textarea>
                {can_listen
                    .then(|| {
                        view! {
                            <button
                                type="button"
                                class="mic"
                                aria-pressed=move || if listening.get() { "true" } else { "false" }
                                on:click=speak.clone()
                            >
                                {move || if listening.get() { "Stop" } else { "Speak" }}
                            </button>
                        }
                    })}
                <button type="submit" class="primary">
                    "Send"
                </button>
            </div>
            <p id="ask-problem" class="error input-problem" role="alert">
                {move || problem.get()}
            </p>
            <p class="about" aria-live="polite">
                {move || about.get()}
            </p>
        </form>
    }
}
