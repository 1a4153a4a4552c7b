//! The panels beside the conversation, updated live from the store: the scene and the camera
//! (3D views with their objects as buttons), the world model, the action graph and the
//! change history with Undo for operators.

use crate::commands;
use crate::ctx::Ctx;
use crate::store::{PageStoreFields, undo_target};
use crate::ui::views::{SceneCanvas, TapBox, TapSlot, ViewKind};
use crate::words::{
    ObjectNames, action_words, atom_of, changes_words, class_words, literal_words, object_words, time_words,
    unmet_words, who_words, why_words,
};
use leptos::prelude::*;
use leptos::task::spawn_local;
use reconcile_core::naming::{Namer, capitalise, join_and};
use reconcile_core::scene::Scene;
use reconcile_core::wire::{ChangeKind, CorrectionConflict, HistoryEntry, WorldReport};

/// The instance the current explanation is about, if any.
fn focus(ctx: Ctx) -> Option<String> {
    ctx.focus()
}

/// The objects' names, told apart from where the robot is now (tracked: the robot's base).
fn names(ctx: Ctx, scene: &Scene) -> ObjectNames {
    let base = ctx.store.robot().with(|r| r.as_ref().and_then(|r| r.base));
    ObjectNames::new(scene, base)
}

/// An object of a panel's list: its id, its name, and whether the robot's model lacks it.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Listed {
    id: String,
    name: String,
    missed: bool,
}

/// The objects as buttons by name (a tap on one is a tap on the object in the view), the one
/// asked about marked in words, those the model lacks said so.
fn object_list(ctx: Ctx, objects: Vec<Listed>, focus: Option<String>, slot: TapSlot, empty: &'static str) -> AnyView {
    if objects.is_empty() {
        return view! { <p class="muted">{empty}</p> }.into_any();
    }
    view! {
        <ul class="objects">
            {objects
                .into_iter()
                .map(|Listed { id, name, missed }| {
                    let current = focus.as_deref() == Some(id.as_str());
                    let name = if missed { format!("{} (not in my model)", capitalise(&name)) } else { capitalise(&name) };
                    view! {
                        <li class:focus=current class:missed=missed aria-current=current.then_some("true")>
                            <button type="button" class="object" on:click=move |_| slot.tapped(ctx, &id)>
                                {name}
                            </button>
                            {current.then(|| view! { " " <span class="focus-mark">"asked about"</span> })}
                        </li>
                    }
                })
                .collect_view()}
        </ul>
    }
    .into_any()
}

/// The scene as the robot believes it, in 3D (with what it missed as ghosts for those who may see
/// the twin's truth), and its objects as buttons.
#[component]
pub fn ScenePanel() -> impl IntoView {
    let ctx = Ctx::used();
    let slot = TapSlot::new();
    let list = move || {
        let scene = ctx.store.scene().get();
        let truth_visible = ctx.store.report().with(|r| r.as_ref().is_some_and(|r| r.truth_visible));
        let named = scene.as_deref().map(|scene| names(ctx, scene)).unwrap_or_default();
        let objects: Vec<Listed> = ctx.store.world().with(|world| match (world, scene.as_deref()) {
            (Some(world), Some(scene)) => {
                let believed = world.instances.iter().map(|i| Listed {
                    id: i.id.clone(),
                    name: instance_name(scene, &named, &i.id, &i.class),
                    missed: false,
                });
                let missed = scene
                    .twin
                    .as_ref()
                    .filter(|_| truth_visible)
                    .map(|twin| {
                        twin.truth
                            .instances
                            .iter()
                            .filter(|t| !world.instances.iter().any(|i| i.id == t.id))
                            .map(|t| Listed { id: t.id.clone(), name: named.name(scene, &t.id), missed: true })
                            .collect::<Vec<_>>()
                    })
                    .unwrap_or_default();
                believed.chain(missed).collect()
            }
            _ => Vec::new(),
        });
        object_list(ctx, objects, focus(ctx), slot, "The robot's model has not loaded yet.")
    };
    // The suggested movement in words, next to the dashed path the view draws from the same store.
    let suggestion = move || {
        let base = ctx.store.robot().with(|r| r.as_ref().and_then(|r| r.base));
        let movement = ctx.store.suggestion().get().filter(|m| m.delta_at(base).is_some())?;
        Some(view! {
            <p class="view-note">
                {format!(
                    "Dashed in the scene: the suggested movement ({}), with what the camera would see from there.",
                    movement.text.trim_end_matches('.'),
                )}
            </p>
        })
    };
    view! {
        <section class="panel view-panel" aria-labelledby="scene-title" data-view="scene">
            <h2 id="scene-title">"Scene"</h2>
            <SceneCanvas kind=ViewKind::Twin taps=slot />
            {suggestion}
            <TapBox taps=slot />
            <div class="viewport">
                <p class="muted">"What the robot believes is here (tap one to ask about it):"</p>
                {list}
            </div>
        </section>
    }
}

/// What the robot's camera sees, drawn from its pose (and its latest picture when it sends
/// them), and those objects as buttons.
#[component]
pub fn CameraPanel() -> impl IntoView {
    let ctx = Ctx::used();
    let slot = TapSlot::new();
    let list = move || {
        let scene = ctx.store.scene().get();
        let named = scene.as_deref().map(|scene| names(ctx, scene)).unwrap_or_default();
        let objects: Option<Vec<Listed>> = ctx.store.robot().with(|robot| {
            let robot = robot.as_ref()?;
            let scene = scene.as_deref()?;
            if robot.visible.is_empty() && !robot.link.connected {
                return None;
            }
            Some(
                robot
                    .visible
                    .iter()
                    .map(|id| Listed {
                        id: id.clone(),
                        name: named.name(scene, id),
                        missed: scene.instance(id).is_none(),
                    })
                    .collect(),
            )
        });
        // A robot behind rosbridge sends pictures, not which objects are in them.
        let reports_visibility = ctx.store.robot().with(|r| r.as_ref().is_none_or(|r| r.link.kind != "rosbridge"));
        match objects {
            None => view! { <p class="muted">"No word from the camera: the robot is not connected."</p> }.into_any(),
            Some(objects) if objects.is_empty() && !reports_visibility => view! {
                <p class="muted">"The robot does not say which objects its camera sees; its latest picture is above."</p>
            }
            .into_any(),
            Some(objects) => {
                object_list(ctx, objects, focus(ctx), slot, "The camera sees none of the objects it knows.")
            }
        }
    };
    view! {
        <section class="panel view-panel" aria-labelledby="camera-title" data-view="camera">
            <h2 id="camera-title">"Camera"</h2>
            <SceneCanvas kind=ViewKind::Robot taps=slot />
            <TapBox taps=slot />
            <div class="viewport">
                <p class="muted">"What the camera sees from where the robot is:"</p>
                {list}
            </div>
        </section>
    }
}

/// An instance by name: through the scene when it has it (told apart from others of its class),
/// else by its class.
fn instance_name(scene: &Scene, names: &ObjectNames, id: &str, class: &str) -> String {
    if scene.instance(id).is_some() { names.name(scene, id) } else { class_words(scene, class) }
}

/// The world model: each object and what the robot believes of it.
#[component]
pub fn WorldPanel() -> impl IntoView {
    let ctx = Ctx::used();
    let body = move || {
        let scene = ctx.store.scene().get();
        ctx.store.world().with(|world| match (world, scene.as_deref()) {
            (Some(world), Some(scene)) => world_view(scene, &names(ctx, scene), world, focus(ctx)),
            _ => view! { <p class="muted">"Not loaded yet."</p> }.into_any(),
        })
    };
    view! {
        <section class="panel" aria-labelledby="world-title">
            <h2 id="world-title">"World model"</h2>
            {body}
        </section>
    }
}

fn world_view(scene: &Scene, names: &ObjectNames, world: &WorldReport, focus: Option<String>) -> AnyView {
    let namer = Namer::new(scene, true);
    let atoms: Vec<_> = world.state.iter().filter_map(|s| atom_of(s)).collect();
    let ids: Vec<&str> = world.instances.iter().map(|i| i.id.as_str()).collect();
    let about = |id: &str| -> Vec<String> {
        atoms
            .iter()
            .filter(|a| a.args.first().map(String::as_str) == Some(id))
            .map(|a| namer.literal(a, true))
            .collect()
    };
    let general: Vec<String> = atoms
        .iter()
        .filter(|a| a.args.first().is_none_or(|first| !ids.contains(&first.as_str())))
        .map(|a| namer.literal(a, true))
        .collect();
    let rows = world
        .instances
        .iter()
        .map(|instance| {
            let name = capitalise(&instance_name(scene, names, &instance.id, &instance.class));
            // "the green mug is on the table" is said as "is on the table" after the name.
            let plain = if scene.instance(&instance.id).is_some() {
                object_words(scene, &instance.id)
            } else {
                class_words(scene, &instance.class)
            };
            let subject = format!("{plain} ");
            let facts: Vec<String> = about(&instance.id)
                .into_iter()
                .map(|f| f.strip_prefix(&subject).map(str::to_owned).unwrap_or(f))
                .collect();
            let current = focus.as_deref() == Some(instance.id.as_str());
            view! {
                <li class:focus=current>
                    <strong>{name}</strong>
                    {current.then(|| view! { " " <span class="focus-mark">"asked about"</span> })}
                    {(!facts.is_empty()).then(|| view! { <span class="facts-inline">{": "}{facts.join("; ")}</span> })}
                </li>
            }
        })
        .collect_view();
    view! {
        <ul class="world">
            {rows}
            {(!general.is_empty())
                .then(|| {
                    view! {
                        <li>
                            <strong>"Myself"</strong>
                            {": "}
                            {join_and(&general)}
                        </li>
                    }
                })}
        </ul>
    }
    .into_any()
}

/// The action graph: what the robot can do now, and what is blocked and why.
#[component]
pub fn ActionsPanel() -> impl IntoView {
    let ctx = Ctx::used();
    let body = move || {
        let scene = ctx.store.scene().get();
        ctx.store.actions().with(|actions| {
            let (Some(actions), Some(scene)) = (actions, scene.as_deref()) else {
                return view! { <p class="muted">"Not loaded yet."</p> }.into_any();
            };
            let available: Vec<String> =
                actions.available.iter().map(|a| capitalise(&action_words(scene, a))).collect();
            let blocked: Vec<(String, String)> = actions
                .blocked
                .iter()
                .flatten()
                .map(|(action, unmet)| {
                    let reasons: Vec<String> = unmet.iter().map(|u| unmet_words(scene, u)).collect();
                    (capitalise(&action_words(scene, action)), join_and(&reasons))
                })
                .collect();
            let blocked_count = blocked.len();
            view! {
                <h3 id="can-do-title">{format!("I can do now ({})", available.len())}</h3>
                {if available.is_empty() {
                    view! { <p class="muted">"Nothing right now."</p> }.into_any()
                } else {
                    view! {
                        <ul class="actions" aria-labelledby="can-do-title">
                            {available.into_iter().map(|a| view! { <li>{a}</li> }).collect_view()}
                        </ul>
                    }
                        .into_any()
                }}
                <details class="blocked">
                    <summary>{format!("Blocked ({blocked_count}), and why")}</summary>
                    <ul class="actions" aria-label="Blocked, and why">
                        {blocked
                            .into_iter()
                            .map(|(action, reasons)| {
                                view! {
                                    <li>
                                        {action}
                                        <span class="because">{format!(": because {reasons}")}</span>
                                    </li>
                                }
                            })
                            .collect_view()}
                    </ul>
                </details>
            }
            .into_any()
        })
    };
    view! {
        <section class="panel" aria-labelledby="actions-title">
            <h2 id="actions-title">"Action graph"</h2>
            {body}
        </section>
    }
}

/// The change history: who changed the model, when, what and why; Undo for operators.
#[component]
pub fn HistoryPanel() -> impl IntoView {
    let ctx = Ctx::used();
    let undoing = RwSignal::new(false);
    let undo_error = RwSignal::new(None::<String>);
    let undo = move || {
        undoing.set(true);
        undo_error.set(None);
        spawn_local(async move {
            let result = commands::undo(ctx).await;
            undoing.set(false);
            undo_error.set(result.err());
        });
    };
    let undo_bar = move || {
        if !ctx.may_change_model() {
            return None;
        }
        let scene = ctx.store.scene().get();
        let target = ctx.store.history().with(|h| h.as_ref().and_then(undo_target).cloned());
        let label = match (&target, scene.as_deref()) {
            (Some(entry), Some(scene)) => format!("Undo: {}", summary(scene, entry)),
            (Some(entry), None) => format!("Undo change {}", entry.id),
            (None, _) => "Undo".to_owned(),
        };
        Some(view! {
            <div class="undo-bar">
                <button
                    type="button"
                    class="secondary"
                    disabled=move || undoing.get() || target.is_none()
                    on:click=move |_| undo()
                >
                    {label}
                </button>
                {move || {
                    undo_error
                        .get()
                        .map(|message| {
                            view! {
                                <p class="error">
                                    {message} " "
                                    <button type="button" class="secondary" on:click=move |_| undo()>
                                        "Try again"
                                    </button>
                                </p>
                            }
                        })
                }}
            </div>
        })
    };
    let entries = move || {
        let scene = ctx.store.scene().get();
        ctx.store.history().with(|history| {
            let (Some(history), Some(scene)) = (history, scene.as_deref()) else {
                return view! { <p class="muted">"Not loaded yet."</p> }.into_any();
            };
            if history.changes.is_empty() {
                return view! { <p class="muted">"Nobody has changed the robot's model yet."</p> }.into_any();
            }
            view! {
                <ol class="history" reversed>
                    {history.changes.iter().rev().map(|entry| entry_view(scene, entry)).collect_view()}
                </ol>
            }
            .into_any()
        })
    };
    view! {
        <section class="panel" aria-labelledby="history-title">
            <h2 id="history-title">"Changes"</h2>
            {undo_bar}
            {entries}
        </section>
    }
}

/// What a change did, in a short phrase.
fn summary(scene: &Scene, entry: &HistoryEntry) -> String {
    let mut parts = changes_words(scene, &entry.state_changes);
    parts.extend(entry.added_instances.iter().map(|i| format!("{} was added", class_words(scene, &i.class))));
    parts.extend(entry.removed_instances.iter().map(|i| format!("{} was removed", class_words(scene, &i.class))));
    if parts.is_empty() { "nothing changed".to_owned() } else { join_and(&parts) }
}

/// A correction the robot's fresh observation overrode, said so that nobody's word is dropped
/// silently: "The robot now sees that the microwave is closed, against the correction of change
/// 3 (the microwave is open)."
fn conflict_words(scene: &Scene, conflict: &CorrectionConflict) -> String {
    let state = |holds: bool| match conflict.kind.as_str() {
        "instance" => format!("{} is {}there", object_words(scene, &conflict.subject), if holds { "" } else { "not " }),
        _ => literal_words(scene, &conflict.subject, holds),
    };
    let how = if conflict.evidence == "acknowledged" { "after it had acknowledged" } else { "and so overrides" };
    format!(
        "The robot now sees that {}, {how} the correction of change {} ({}).",
        state(conflict.observed),
        conflict.correction,
        state(conflict.corrected)
    )
}

fn entry_view(scene: &Scene, entry: &HistoryEntry) -> AnyView {
    let kind = match entry.kind {
        ChangeKind::Recovery => "Corrected",
        ChangeKind::Undo => "Undone",
        ChangeKind::Robot => "Seen by the robot",
    };
    let undone = entry.undone_by.map(|by| format!(" (undone by change {by})"));
    view! {
        <li class:undone=entry.undone_by.is_some()>
            <p class="entry-head">
                <strong>{format!("{kind}, change {}", entry.id)}</strong>
                {undone}
            </p>
            <p class="summary">{capitalise(&summary(scene, entry))}"."</p>
            {entry.conflicts.iter().map(|c| view! { <p class="conflict" role="note">{conflict_words(scene, c)}</p> }).collect_view()}
            <p class="muted">
                {format!("By {}, {}. Why: {}.", who_words(&entry.who), time_words(&entry.at), why_words(entry))}
            </p>
        </li>
    }
    .into_any()
}
