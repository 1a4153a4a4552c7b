//! The session's conversation log for researchers: JSON Lines, one wire `ConversationTurn` per
//! request the page made (every clarifying exchange, every answer, every rebuttal), and the
//! download of it.

use crate::store::{RebuttalOutcome, Reply, Turn};
use reconcile_core::wire::{ConversationTurn, TurnKind};
use wasm_bindgen::JsCast;

/// The conversation as JSON Lines. `who` is the caller's role as the server named it.
pub fn conversation_jsonl(turns: &[Turn], who: &str) -> String {
    let mut lines = Vec::new();
    let mut push = |turn: ConversationTurn| {
        if let Ok(line) = serde_json::to_string(&turn) {
            lines.push(line);
        }
    };
    let mut id = 0i64;
    let mut next = || {
        id += 1;
        id
    };
    for turn in turns {
        let explain = |id: i64, answers: &[String], explanation| ConversationTurn {
            id,
            kind: TurnKind::Explain,
            who: who.to_owned(),
            at: turn.at.clone(),
            query: turn.query.clone(),
            answers: answers.to_vec(),
            rebuttal: None,
            explanation,
            recovery: None,
            change_id: None,
            follows: None,
        };
        for (i, asked) in turn.asked.iter().enumerate() {
            push(explain(next(), &turn.answers[..i.min(turn.answers.len())], asked.explanation.clone()));
        }
        let Reply::Answered { explanation, .. } = &turn.reply else { continue };
        push(explain(next(), &turn.answers, (**explanation).clone()));
        for rebuttal in &turn.rebuttals {
            let RebuttalOutcome::Done(report) = &rebuttal.outcome else { continue };
            push(ConversationTurn {
                id: next(),
                kind: TurnKind::Recover,
                who: who.to_owned(),
                at: rebuttal.at.clone(),
                query: turn.query.clone(),
                answers: turn.answers.clone(),
                rebuttal: Some(rebuttal.text.clone()),
                explanation: report.explanation.clone(),
                recovery: Some(report.recovery.clone()),
                change_id: None,
                follows: None,
            });
        }
    }
    let mut text = lines.join("\n");
    if !text.is_empty() {
        text.push('\n');
    }
    text
}

/// Offers `text` as a file to download.
pub fn download(file_name: &str, mime: &str, text: &str) -> Result<(), String> {
    let describe = |e: wasm_bindgen::JsValue| format!("{e:?}");
    let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(text));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options).map_err(describe)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(describe)?;
    let document = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
    let anchor: web_sys::HtmlAnchorElement =
        document.create_element("a").map_err(describe)?.dyn_into().map_err(|_| "not an anchor")?;
    anchor.set_href(&url);
    anchor.set_download(file_name);
    anchor.click();
    web_sys::Url::revoke_object_url(&url).map_err(describe)?;
    Ok(())
}
