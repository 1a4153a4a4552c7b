//! The researcher's extras, collapsed by default: each explanation's search trace, the raw JSON
//! of every turn, and the session's conversation log as a JSON Lines download.

use crate::ctx::Ctx;
use crate::export::{conversation_jsonl, download};
use crate::store::{PageStoreFields, RebuttalOutcome, Reply, Turn};
use leptos::prelude::*;
use reconcile_core::wire::Explanation;

/// The file name of the download.
pub const LOG_FILE_NAME: &str = "reconcile-conversation.jsonl";

#[component]
pub fn Researcher() -> impl IntoView {
    let ctx = Ctx::used();
    let failure = RwSignal::new(None::<String>);
    let save = move |_| {
        let who = ctx.store.report().with_untracked(|r| r.as_ref().map(|r| r.role.clone()));
        let text = ctx
            .store
            .conversation()
            .with_untracked(|turns| conversation_jsonl(turns, who.as_deref().unwrap_or("local")));
        failure.set(download(LOG_FILE_NAME, "application/jsonl", &text).err());
    };
    let turns = move || ctx.store.conversation().get().into_iter().map(turn_details).collect_view();
    view! {
        <details class="panel researcher">
            <summary>"Researcher"</summary>
            <button type="button" class="secondary" on:click=save>
                "Download the conversation (JSON Lines)"
            </button>
            {move || failure.get().map(|f| view! { <p class="error">{format!("The download failed: {f}")}</p> })}
            <div class="turn-details">{turns}</div>
        </details>
    }
}

fn trace_view(explanation: &Explanation) -> impl IntoView + use<> {
    let steps = explanation
        .trace
        .iter()
        .map(|step| {
            view! {
                <li>
                    <code>{format!("step {} \u{b7} {}", step.step, step.model)}</code>
                    {format!(": {}", step.finding)}
                </li>
            }
        })
        .collect_view();
    view! { <ol class="trace">{steps}</ol> }
}

fn json(value: &impl serde::Serialize) -> String {
    serde_json::to_string_pretty(value).unwrap_or_else(|e| format!("(could not write JSON: {e})"))
}

fn turn_details(turn: Turn) -> impl IntoView {
    let explanations: Vec<Explanation> =
        turn.asked.iter().map(|a| a.explanation.clone()).chain(turn.reply.explanation().cloned()).collect();
    let reports: Vec<String> = turn
        .rebuttals
        .iter()
        .filter_map(|r| match &r.outcome {
            RebuttalOutcome::Done(report) => Some(json(report)),
            _ => None,
        })
        .collect();
    let status = match &turn.reply {
        Reply::Pending => " (waiting)",
        Reply::Failed { .. } => " (failed)",
        Reply::Answered { on_tablet: true, .. } => " (answered on this tablet)",
        Reply::Answered { .. } => "",
    };
    view! {
        <details class="turn-detail">
            <summary>{format!("\u{201c}{}\u{201d}{status}", turn.query)}</summary>
            {explanations
                .into_iter()
                .enumerate()
                .map(|(i, e)| {
                    let title = if e.divergence.is_none() && !e.candidates.is_empty() {
                        format!("Answer {}, a question back: how it was found", i + 1)
                    } else {
                        format!("Answer {}: how it was found", i + 1)
                    };
                    view! {
                        <h4>{title}</h4>
                        {trace_view(&e)}
                        <h4>"JSON"</h4>
                        <pre class="raw">{json(&e)}</pre>
                    }
                })
                .collect_view()}
            {reports
                .into_iter()
                .map(|r| {
                    view! {
                        <h4>"Rebuttal JSON"</h4>
                        <pre class="raw">{r}</pre>
                    }
                })
                .collect_view()}
        </details>
    }
}
