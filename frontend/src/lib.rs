//! The reconcile web app (Leptos, client-side rendering): the conversation with the robot, its
//! models updating live from the server's event stream, and the core running in the browser for
//! naming, previews and answers while the server is offline.
//!
//! - [`store`]: the one store of what the page knows; [`ctx`]: the handles every component shares;
//! - [`client`]: the HTTP API with the core's wire types; [`services`]: the browser services
//!   behind small interfaces (storage, speech, the event stream, timers);
//! - [`commands`]: what the page does; [`live`]: the event stream and its reconnection;
//! - [`local`]: the core in the browser; [`words`]: every symbol in words; [`export`]: the
//!   conversation log; [`speech`]: the reading-aloud preference;
//! - [`ui`]: the components.

pub mod client;
pub mod commands;
pub mod ctx;
pub mod export;
pub mod live;
pub mod local;
pub mod render;
pub mod services;
pub mod speech;
pub mod store;
pub mod ui;
pub mod words;

use leptos::prelude::*;

/// Mounts the app on the page's body with the real browser services.
pub fn start() {
    console_error_panic_hook::set_once();
    let services = services::Services::browser();
    leptos::mount::mount_to_body(move || view! { <ui::App services /> });
}
