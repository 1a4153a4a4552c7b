//! The page: the top bar (status, the speech switch), the banners that say what is down and
//! what still works, the login field, and the layout of the conversation and the panels.

use crate::commands;
use crate::ctx::Ctx;
use crate::live;
use crate::services::Services;
use crate::store::{Auth, Backend, ConnectionStoreFields, PageStoreFields, StreamState};
use crate::ui::conversation::Conversation;
use crate::ui::panels::{ActionsPanel, CameraPanel, HistoryPanel, ScenePanel, WorldPanel};
use crate::ui::researcher::Researcher;
use leptos::prelude::*;

/// The whole app on these services: provides the context, starts loading, draws the page.
#[component]
pub fn App(services: Services) -> impl IntoView {
    let ctx = Ctx::provide(services);
    commands::start(ctx);
    view! { <Shell /> }
}

/// The page's layout, for a context already provided.
#[component]
pub fn Shell() -> impl IntoView {
    let ctx = Ctx::used();
    let ready = move || ctx.store.ready().get().then_some("true");
    // Scripts measure the time to the first answerable page with this mark.
    Effect::new(move |_| {
        if ctx.store.ready().get()
            && let Some(body) = document().body()
        {
            let _ = body.set_attribute("data-ready", "true");
        }
    });
    view! {
        <div class="app" data-ready=ready>
            <a class="skip" href="#ask-input">
                "Skip to the question box"
            </a>
            <TopBar />
            <Banners />
            <main class="layout">
                <Conversation />
                <aside class="panels" aria-label="The robot's models">
                    // The twin across the column, the camera beside the world model under it.
                    <div class="views">
                        <ScenePanel />
                        <CameraPanel />
                        <WorldPanel />
                    </div>
                    <ActionsPanel />
                    <HistoryPanel />
                    <Researcher />
                </aside>
            </main>
        </div>
    }
}

/// The name, the connection in a few words, the role, the speech switch.
#[component]
pub fn TopBar() -> impl IntoView {
    let ctx = Ctx::used();
    let status = move || {
        let connection = ctx.store.connection();
        match connection.backend().get() {
            Backend::Unknown => "Connecting\u{2026}",
            Backend::Offline { .. } => "Server offline",
            Backend::Online => match connection.robot_link().get() {
                Some(link) if !link.connected => "Robot not connected",
                _ => "Connected",
            },
        }
    };
    let role = move || {
        ctx.store.report().with(|r| {
            r.as_ref().map(|r| match r.role.as_str() {
                "viewer" => "Viewer: you can ask, not change",
                "operator" => "Operator",
                _ => "Operator (this computer)",
            })
        })
    };
    // The report is read first so that the closure always tracks it (the token is not reactive).
    let signed_in = move || ctx.store.report().with(Option::is_some) && ctx.services().api.token().is_some();
    view! {
        <header class="topbar">
            <h1>"reconcile"</h1>
            <p class="status" role="status">
                {status}
                {move || role().map(|r| view! { <span class="role">{r}</span> })}
            </p>
            <div class="topbar-controls">
                <SpeechSwitch />
                <Show when=signed_in>
                    <button type="button" class="secondary" on:click=move |_| commands::sign_out(ctx)>
                        "Sign out"
                    </button>
                </Show>
            </div>
        </header>
    }
}

/// Reading answers aloud, on or off (remembered).
#[component]
pub fn SpeechSwitch() -> impl IntoView {
    let ctx = Ctx::used();
    let available = ctx.services().speaker.available();
    let on = move || ctx.store.speech_on().get();
    available.then(|| {
        view! {
            <button
                type="button"
                role="switch"
                class="switch"
                aria-checked=move || if on() { "true" } else { "false" }
                on:click=move |_| commands::set_speech(ctx, !ctx.store.speech_on().get_untracked())
            >
                <span class="switch-label">"Read answers aloud"</span>
                <span class="switch-short" aria-hidden="true">
                    "Read aloud"
                </span>
                <span class="switch-state">{move || if on() { "On" } else { "Off" }}</span>
            </button>
        }
    })
}

/// Banners: the server down, the robot link down, a failed load, the login field.
#[component]
pub fn Banners() -> impl IntoView {
    let ctx = Ctx::used();
    let connection = ctx.store.connection();
    let try_again = move |_| {
        commands::reload(ctx);
        live::connect(ctx);
    };
    let offline = move || match connection.backend().get() {
        Backend::Offline { .. } => {
            let retry = match connection.stream().get() {
                StreamState::Reconnecting { delay_ms, .. } => {
                    format!(" I try to reconnect by myself (next in {} s).", delay_ms.div_ceil(1000))
                }
                _ => String::new(),
            };
            let can_answer = ctx.store.scene().with(Option::is_some);
            let still = if can_answer {
                "You can still ask: this tablet answers from the last model it loaded. Fixing the model and undoing need the server."
            } else {
                "This tablet has no copy of the robot's model yet, so questions cannot be answered until the server is back."
            };
            Some(view! {
                <div class="banner warning">
                    <p>
                        <strong>"The robot's server can't be reached. "</strong>
                        {still}
                        {retry}
                    </p>
                    <button type="button" class="secondary" on:click=try_again>
                        "Try again"
                    </button>
                </div>
            })
        }
        _ => None,
    };
    let robot_down = move || {
        let online = connection.backend().with(|b| *b == Backend::Online);
        let link = connection.robot_link().get()?;
        (online && !link.connected).then(|| {
            view! {
                <div class="banner warning">
                    <p>
                        <strong>"The robot is not connected. "</strong>
                        {format!(
                            "{} You can still ask and correct the model: the server answers from the last model the robot sent.",
                            reconcile_core::naming::capitalise(link.detail.trim_end_matches('.')) + ".",
                        )}
                    </p>
                </div>
            }
        })
    };
    let load_error = move || {
        let online_or_unknown = connection.backend().with(|b| !matches!(b, Backend::Offline { .. }));
        let message = connection.load_error().get()?;
        online_or_unknown.then(|| {
            view! {
                <div class="banner error">
                    <p>{message}</p>
                    <button type="button" class="secondary" on:click=try_again>
                        "Try again"
                    </button>
                </div>
            }
        })
    };
    let login = move || match connection.auth().get() {
        Auth::Needed { refused } => Some(view! { <Login refused /> }),
        Auth::Fine => None,
    };
    view! {
        <div class="banners" role="status" aria-live="polite">
            {login}
            {offline}
            {robot_down}
            {load_error}
        </div>
    }
}

/// The access-token field, shown when the server answers 401.
#[component]
pub fn Login(refused: bool) -> impl IntoView {
    let ctx = Ctx::used();
    let token = RwSignal::new(String::new());
    view! {
        <form
            class="banner login"
            on:submit=move |ev| {
                ev.prevent_default();
                commands::sign_in(ctx, &token.get_untracked());
            }
        >
            <p>
                {if refused {
                    "That token was not accepted. Please check it and try again."
                } else {
                    "The robot's server needs an access token. Ask the operator for one."
                }}
            </p>
            <div class="login-row">
                <label for="access-token">"Access token"</label>
                <input
                    id="access-token"
                    type="password"
                    autocomplete="current-password"
                    prop:value=move || token.get()
                    on:input=move |ev| token.set(event_target_value(&ev))
                />
                <button type="submit" class="primary">
                    "Sign in"
                </button>
            </div>
        </form>
    }
}
