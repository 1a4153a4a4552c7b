//! What the page does: load the robot's model, ask, continue a turn with a choice, rebut,
//! undo, sign in. Commands call the server through the client and write what comes back into
//! the store; when the server is out of reach, questions are answered by the core in the
//! browser and marked so. No recovery is ever applied here: the server is the only writer.

use crate::client::ClientError;
use crate::ctx::Ctx;
use crate::live;
use crate::local::{explain_here, scene_of};
use crate::speech;
use crate::store::{
    Asked, Auth, Backend, ConnectionStoreFields, Page, PageStoreFields, Rebuttal, RebuttalOutcome, Reply,
    SuggestedMove, Turn,
};
use crate::words::now_rfc3339;
use futures::future::join;
use leptos::prelude::*;
use leptos::task::spawn_local;
use reconcile_core::explain::{MAX_ANSWERS, check_query};
use reconcile_core::wire::{ExplainRequest, MoveRequest, RecoverRequest, SceneReport, WorldInstance, WorldReport};

/// The session-storage key of the access token.
pub const TOKEN_KEY: &str = "reconcile.token";
/// The session-storage key of the last scene report, for answering while the server is down.
pub const SCENE_CACHE_KEY: &str = "reconcile.scene";

/// Starts the page: the stored token, the first load, then the event stream.
pub fn start(ctx: Ctx) {
    let services = ctx.services();
    services.api.set_token(services.session.get(TOKEN_KEY));
    spawn_local(async move {
        load_all(ctx).await;
        let needs_token = ctx.store.connection().auth().with_untracked(|a| matches!(a, Auth::Needed { .. }));
        if !needs_token {
            live::connect(ctx);
        }
    });
    // Queued after the load, so it runs while the scene is being fetched.
    spawn_local(async { prepare_lexicon() });
}

/// Parses the embedded lexicon (once per page; the matcher and the names of things need it)
/// and marks the milliseconds it took on `body[data-lexicon-ms]`, which `cargo xtask
/// measure-web` reports.
fn prepare_lexicon() {
    let now = || web_sys::window().and_then(|w| w.performance()).map(|p| p.now());
    let start = now();
    let _ = reconcile_core::lexical::Lexicon::embedded();
    if let (Some(start), Some(end), Some(body)) = (start, now(), document().body()) {
        let _ = body.set_attribute("data-lexicon-ms", &format!("{:.0}", end - start));
    }
}

/// Loads everything again (after a reconnection, a missed event, "Try again").
pub fn reload(ctx: Ctx) {
    spawn_local(load_all(ctx));
}

/// The world model as the scene report has it.
pub fn world_of(report: &SceneReport) -> WorldReport {
    let model = &report.scene.world_model;
    WorldReport {
        instances: model.instances.iter().map(|i| WorldInstance { id: i.id.clone(), class: i.class.clone() }).collect(),
        state: model.state.clone(),
    }
}

/// Puts a scene report into the store, with the browser's copy of the scene built from it. A
/// report older than a change the page has already heard of is left out (it arrived late).
pub fn adopt_scene(ctx: Ctx, report: SceneReport) -> Result<(), String> {
    let store = ctx.store;
    if report.model_version < store.model_version().get_untracked() {
        return Ok(());
    }
    let scene = scene_of(&report)?;
    store.model_version().set(report.model_version);
    store.world().set(Some(world_of(&report)));
    store.robot().set(Some(report.robot.clone()));
    store.connection().robot_link().set(Some(report.robot.link.clone()));
    store.scene().set(Some(scene));
    store.report().set(Some(report));
    store.ready().set(true);
    Ok(())
}

fn set_offline(ctx: Ctx, error: &ClientError) {
    ctx.store.connection().backend().set(Backend::Offline { reason: error.to_string() });
}

fn set_online(ctx: Ctx) {
    let connection = ctx.store.connection();
    if connection.backend().with_untracked(|b| *b != Backend::Online) {
        connection.backend().set(Backend::Online);
    }
}

/// Notes what a failed request says about the connection.
fn note_failure(ctx: Ctx, error: &ClientError) {
    match error {
        e if e.is_offline() => set_offline(ctx, e),
        ClientError::Unauthorized => {
            let refused = ctx.services().api.token().is_some();
            ctx.store.connection().auth().set(Auth::Needed { refused });
        }
        _ => set_online(ctx),
    }
}

/// The scene, then the actions and the history; on failure the store says why.
pub async fn load_all(ctx: Ctx) {
    let services = ctx.services();
    match services.api.scene().await {
        Ok(report) => {
            if let Ok(text) = serde_json::to_string(&report) {
                services.session.set(SCENE_CACHE_KEY, &text);
            }
            set_online(ctx);
            ctx.store.connection().auth().set(Auth::Fine);
            if let Err(why) = adopt_scene(ctx, report) {
                ctx.store.connection().load_error().set(Some(format!("The robot's model could not be read: {why}")));
                return;
            }
            ctx.store.connection().load_error().set(None);
        }
        Err(error) => {
            note_failure(ctx, &error);
            if error.is_offline() && ctx.store.scene().with_untracked(Option::is_none) {
                // The last model this tab saw still answers questions.
                let cached = services.session.get(SCENE_CACHE_KEY).and_then(|t| serde_json::from_str(&t).ok());
                if let Some(report) = cached {
                    let _ = adopt_scene(ctx, report);
                }
            }
            if !matches!(error, ClientError::Unauthorized) {
                ctx.store
                    .connection()
                    .load_error()
                    .set(Some(format!("The robot's model could not be loaded. {error}")));
            }
            return;
        }
    }
    let (actions, history) = join(services.api.actions(), services.api.history()).await;
    match actions {
        Ok(actions) => ctx.store.actions().set(Some(actions)),
        Err(error) => note_failure(ctx, &error),
    }
    match history {
        Ok(history) => ctx.store.history().set(Some(history)),
        Err(error) => note_failure(ctx, &error),
    }
}

/// After a change of the model: the scene (rebuilt in the browser) and the action graph.
pub fn refresh_model(ctx: Ctx) {
    let services = ctx.services();
    spawn_local(async move {
        let (scene, actions) = join(services.api.scene(), services.api.actions()).await;
        match scene {
            Ok(report) => {
                if let Ok(text) = serde_json::to_string(&report) {
                    services.session.set(SCENE_CACHE_KEY, &text);
                }
                let _ = adopt_scene(ctx, report);
            }
            Err(error) => note_failure(ctx, &error),
        }
        match actions {
            Ok(actions) => ctx.store.actions().set(Some(actions)),
            Err(error) => note_failure(ctx, &error),
        }
    });
}

/// Asks `/healthz` whether the server is there (after the event stream dropped).
pub fn check_health(ctx: Ctx) {
    let services = ctx.services();
    spawn_local(async move {
        match services.api.health().await {
            Ok(health) => {
                set_online(ctx);
                if let Some(link) = health.robot_link {
                    ctx.store.connection().robot_link().set(Some(link));
                }
            }
            Err(error) => note_failure(ctx, &error),
        }
    });
}

fn update_turn(ctx: Ctx, id: u64, change: impl FnOnce(&mut Turn)) {
    ctx.store.conversation().update(|turns| {
        if let Some(turn) = turns.iter_mut().find(|t| t.id == id) {
            change(turn);
        }
    });
}

fn speak(ctx: Ctx, text: &str) {
    if ctx.store.speech_on().get_untracked() {
        ctx.services().speaker.speak(text);
    }
}

/// Asks a new question; answers `false` when there is nothing to send.
pub fn ask(ctx: Ctx, query: &str) -> bool {
    let query = query.trim();
    if check_query(query).is_err() {
        return false;
    }
    let id = ctx.next_id();
    ctx.store.conversation().write().push(Turn {
        id,
        query: query.to_owned(),
        at: now_rfc3339(),
        answers: Vec::new(),
        asked: Vec::new(),
        reply: Reply::Pending,
        rebuttals: Vec::new(),
        later: None,
    });
    send(ctx, id);
    true
}

/// Continues a turn in which the robot asked back: the same query with one more answer.
pub fn choose(ctx: Ctx, id: u64, symbol: &str) {
    let mut chosen = false;
    update_turn(ctx, id, |turn| {
        let Reply::Answered { explanation, on_tablet } = &turn.reply else { return };
        if !explanation.candidates.iter().any(|c| c == symbol) || turn.answers.len() >= MAX_ANSWERS {
            return;
        }
        turn.asked.push(Asked {
            explanation: (**explanation).clone(),
            on_tablet: *on_tablet,
            choice: symbol.to_owned(),
        });
        turn.answers.push(symbol.to_owned());
        turn.reply = Reply::Pending;
        chosen = true;
    });
    if chosen {
        send(ctx, id);
    }
}

/// Sends a turn that failed again.
pub fn retry(ctx: Ctx, id: u64) {
    update_turn(ctx, id, |turn| turn.reply = Reply::Pending);
    send(ctx, id);
}

/// Sends a turn's query (with its answers) and records the reply. When the server is out of
/// reach, the core in the browser answers and the reply says so.
fn send(ctx: Ctx, id: u64) {
    spawn_local(answer_turn(ctx, id));
}

/// Sends a turn's query and waits for the reply (see [`send`]).
async fn answer_turn(ctx: Ctx, id: u64) {
    let Some((query, answers)) = ctx
        .store
        .conversation()
        .with_untracked(|turns| turns.iter().find(|t| t.id == id).map(|t| (t.query.clone(), t.answers.clone())))
    else {
        return;
    };
    let services = ctx.services();
    let request = ExplainRequest { query: query.clone(), answers: answers.clone() };
    let reply = match services.api.explain(request).await {
        Ok(explanation) => {
            set_online(ctx);
            Reply::Answered { explanation: Box::new(explanation), on_tablet: false }
        }
        Err(error) if error.is_offline() => {
            set_offline(ctx, &error);
            answer_here(ctx, &query, &answers)
        }
        Err(error) => {
            note_failure(ctx, &error);
            Reply::Failed { message: error.to_string() }
        }
    };
    if let Reply::Answered { explanation, .. } = &reply {
        speak(ctx, &explanation.explanation);
    }
    update_turn(ctx, id, |turn| turn.reply = reply);
}

/// The reply of the core in the browser.
pub fn answer_here(ctx: Ctx, query: &str, answers: &[String]) -> Reply {
    let Some(scene) = ctx.store.scene().get_untracked() else {
        return Reply::Failed {
            message: "The robot's server can't be reached, and this tablet has not loaded the robot's model yet."
                .into(),
        };
    };
    match ctx.with_oracle(|oracle| explain_here(&scene, query, answers, oracle)) {
        Some(Ok(explanation)) => Reply::Answered { explanation: Box::new(explanation), on_tablet: true },
        Some(Err(message)) => Reply::Failed { message },
        None => Reply::Failed { message: "The page is closing.".into() },
    }
}

/// Sends a rebuttal of a turn's explanation (operators only; the server checks it too).
pub fn rebut(ctx: Ctx, turn_id: u64, text: &str) -> bool {
    let text = text.trim();
    if check_query(text).is_err() || !ctx.store.with_untracked(Page::may_change_model) {
        return false;
    }
    let id = ctx.next_id();
    update_turn(ctx, turn_id, |turn| {
        turn.rebuttals.push(Rebuttal {
            id,
            text: text.to_owned(),
            at: now_rfc3339(),
            outcome: RebuttalOutcome::Pending,
        })
    });
    send_rebuttal(ctx, turn_id, id);
    true
}

/// Offers a question for the box to ask in (the box takes it and clears the offer).
pub fn fill_question(ctx: Ctx, text: &str) {
    ctx.store.draft().set(Some(text.to_owned()));
}

/// The question asked about an object the robot missed when no turn is under way.
pub fn missed_query(object: &str) -> String {
    format!("Why can't you grasp {object}?")
}

/// The rebuttal that points the robot to an object it missed ("this is the toy pineapple"),
/// which the core's recovery grounds as a missed object (`D_SO`, or `FD` when it knows another).
pub fn missed_rebuttal(object: &str) -> String {
    format!("this is {object}")
}

/// Tells the robot it missed an object (operators only): a rebuttal of the current turn, or, when
/// there is none, of a new question about the object. Answers `false` when nothing was sent.
pub fn point_out_missed(ctx: Ctx, object: &str) -> bool {
    if !ctx.store.with_untracked(Page::may_change_model) {
        return false;
    }
    let rebuttal = missed_rebuttal(object);
    let current = ctx
        .store
        .conversation()
        .with_untracked(|turns| turns.iter().rev().find(|t| t.reply.explanation().is_some()).map(|t| t.id));
    if let Some(turn_id) = current {
        return rebut(ctx, turn_id, &rebuttal);
    }
    let query = missed_query(object);
    if check_query(&query).is_err() || check_query(&rebuttal).is_err() {
        return false;
    }
    let id = ctx.next_id();
    ctx.store.conversation().write().push(Turn {
        id,
        query,
        at: now_rfc3339(),
        answers: Vec::new(),
        asked: Vec::new(),
        reply: Reply::Pending,
        rebuttals: Vec::new(),
        later: None,
    });
    spawn_local(async move {
        answer_turn(ctx, id).await;
        rebut(ctx, id, &rebuttal);
    });
    true
}

/// Sends a rebuttal that failed again.
pub fn retry_rebuttal(ctx: Ctx, turn_id: u64, id: u64) {
    update_turn(ctx, turn_id, |turn| {
        if let Some(r) = turn.rebuttals.iter_mut().find(|r| r.id == id) {
            r.outcome = RebuttalOutcome::Pending;
        }
    });
    send_rebuttal(ctx, turn_id, id);
}

fn send_rebuttal(ctx: Ctx, turn_id: u64, id: u64) {
    let Some(request) = ctx.store.conversation().with_untracked(|turns| {
        let turn = turns.iter().find(|t| t.id == turn_id)?;
        let rebuttal = turn.rebuttals.iter().find(|r| r.id == id)?;
        Some(RecoverRequest {
            query: turn.query.clone(),
            rebuttal: rebuttal.text.clone(),
            answers: turn.answers.clone(),
        })
    }) else {
        return;
    };
    let services = ctx.services();
    spawn_local(async move {
        let outcome = match services.api.recover(request).await {
            Ok(report) => {
                set_online(ctx);
                speak(ctx, &report.recovery.explanation);
                if let Some(movement) = &report.recovery.movement_suggestion {
                    let from_base = ctx.store.robot().with_untracked(|r| r.as_ref().and_then(|r| r.base));
                    ctx.store.suggestion().set(Some(SuggestedMove {
                        from_base,
                        base_delta: movement.base_delta,
                        text: movement.text.clone(),
                    }));
                }
                if report.recovery.accepted
                    && ctx.store.connection().stream().with_untracked(|s| *s != crate::store::StreamState::Open)
                {
                    // No event will tell the page about the change: fetch it.
                    reload(ctx);
                }
                RebuttalOutcome::Done(Box::new(report))
            }
            Err(error) => {
                note_failure(ctx, &error);
                let message = if error.is_offline() {
                    "Fixing the robot's model needs its server, which can't be reached now; nothing was changed."
                        .to_owned()
                } else {
                    error.to_string()
                };
                RebuttalOutcome::Failed { message }
            }
        };
        update_turn(ctx, turn_id, |turn| {
            if let Some(r) = turn.rebuttals.iter_mut().find(|r| r.id == id) {
                r.outcome = outcome;
            }
        });
    });
}

/// Undoes the latest change (operators only); the error in words when it fails.
pub async fn undo(ctx: Ctx) -> Result<(), String> {
    let services = ctx.services();
    match services.api.undo().await {
        Ok(report) => {
            set_online(ctx);
            ctx.store.world().set(Some(report.world));
            ctx.store.history().update(|history| {
                if let Some(history) = history {
                    crate::store::record_change(history, &report.undo);
                }
            });
            refresh_model(ctx);
            Ok(())
        }
        Err(error) => {
            note_failure(ctx, &error);
            Err(error.to_string())
        }
    }
}

/// Drives the wheelchair's base by a suggested movement (operators only; the server checks it
/// too). The robot's new pose goes into the store at once (the `robot` event brings it as well),
/// so the camera view follows and the suggestion, drawn only from the base it was made at, goes.
pub async fn drive(ctx: Ctx, base_delta: [f64; 3]) -> Result<(), String> {
    if !ctx.store.with_untracked(Page::may_change_model) {
        return Err(DRIVE_OPERATORS_ONLY.to_owned());
    }
    let services = ctx.services();
    match services.api.move_robot(MoveRequest { base_delta }).await {
        Ok(robot) => {
            set_online(ctx);
            ctx.store.connection().robot_link().set(Some(robot.link.clone()));
            ctx.store.robot().set(Some(robot));
            Ok(())
        }
        Err(error) => {
            note_failure(ctx, &error);
            Err(drive_error_words(&error))
        }
    }
}

/// What the page says when only an operator may drive the robot.
pub const DRIVE_OPERATORS_ONLY: &str = "Only an operator can drive the robot; it did not move.";

/// Why the robot did not move, in words a person can act on.
pub fn drive_error_words(error: &ClientError) -> String {
    match error {
        ClientError::Refused { status: 409, .. } => {
            "The robot did not move: this scene has no digital twin to drive in.".to_owned()
        }
        ClientError::Refused { status: 422, .. } => {
            "The robot did not move: the server could not read that movement.".to_owned()
        }
        ClientError::Server { status: 503, .. } => {
            "The robot did not move: its link is down, so the movement was not sent.".to_owned()
        }
        ClientError::Forbidden(_) => DRIVE_OPERATORS_ONLY.to_owned(),
        other => format!("The robot did not move. {other}"),
    }
}

/// Signs in with an access token: kept for this tab's session, then everything is loaded.
pub fn sign_in(ctx: Ctx, token: &str) {
    let services = ctx.services();
    let token = token.trim();
    if token.is_empty() {
        return;
    }
    services.session.set(TOKEN_KEY, token);
    services.api.set_token(Some(token.to_owned()));
    spawn_local(async move {
        load_all(ctx).await;
        if ctx.store.connection().auth().with_untracked(|a| *a == Auth::Fine) {
            live::connect(ctx);
        }
    });
}

/// Forgets the token.
pub fn sign_out(ctx: Ctx) {
    let services = ctx.services();
    services.session.remove(TOKEN_KEY);
    services.api.set_token(None);
    live::disconnect(ctx);
    ctx.store.report().set(None);
    ctx.store.connection().auth().set(Auth::Needed { refused: false });
}

/// Switches reading aloud on or off and remembers it.
pub fn set_speech(ctx: Ctx, on: bool) {
    let services = ctx.services();
    speech::save(services.local.as_ref(), on);
    if !on {
        services.speaker.cancel();
    }
    ctx.store.speech_on().set(on);
}
