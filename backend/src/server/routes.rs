//! The HTTP handlers of docs/CONTRACT.md section 5 and the server's own routes (undo, history, events,
//! the robot).

use super::AppState;
use super::auth::{Caller, Role};
use super::error::{AppError, AppResult};
use super::live::Announcement;
use super::robot::LinkError;
use axum::Json;
use axum::extract::rejection::JsonRejection;
use axum::extract::{FromRequest, FromRequestParts, Request, State};
use axum::http::request::Parts;
use axum::http::{StatusCode, header};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use futures_util::Stream;
use reconcile_core::explain::{check_answers, check_query};
use reconcile_core::graph::GraphPage;
use reconcile_core::scene::{TwinFile, WorldModelFile};
use reconcile_core::wire::{
    ActionsPage, ActionsReport, ExplainRequest, Explanation, HealthReport, HistoryPage, MoveRequest, RecoverReport,
    RecoverRequest, RobotReport, SceneReport, ServerEvent, UndoReport, WorldReport,
};
use serde::de::DeserializeOwned;
use std::collections::HashSet;
use std::convert::Infallible;
use std::sync::Arc;
use tokio::sync::broadcast::error::RecvError;

/// How many conversation turns `GET /api/history` lists (the latest).
const HISTORY_TURNS: usize = 200;

/// A JSON body whose rejections (bad JSON 400, wrong shape 422, wrong content type 415, too
/// large 413, not all sent within the body timeout 408) answer `{"error": ...}` like every other
/// refusal.
#[derive(Debug)]
pub struct ApiJson<T>(pub T);

impl<T: DeserializeOwned> FromRequest<AppState> for ApiJson<T> {
    type Rejection = AppError;

    async fn from_request(request: Request, state: &AppState) -> Result<Self, Self::Rejection> {
        let limit = state.config.body_timeout;
        match tokio::time::timeout(limit, Json::<T>::from_request(request, state)).await {
            Ok(Ok(Json(value))) => Ok(ApiJson(value)),
            Ok(Err(rejection)) => Err(json_rejection(rejection)),
            Err(_) => Err(AppError::client(
                StatusCode::REQUEST_TIMEOUT,
                format!("the request body did not arrive within {} s", limit.as_secs_f64()),
            )),
        }
    }
}

fn json_rejection(rejection: JsonRejection) -> AppError {
    let message = match &rejection {
        JsonRejection::MissingJsonContentType(_) => {
            "send the body as JSON with `Content-Type: application/json`".into()
        }
        JsonRejection::BytesRejection(_) if rejection.status() == StatusCode::PAYLOAD_TOO_LARGE => {
            format!("the request body is too large; at most {} bytes are accepted", super::MAX_BODY_BYTES)
        }
        _ => rejection.body_text(),
    };
    AppError::client(rejection.status(), message)
}

/// A caller who may change the model: anyone else is refused (401 or 403) before the body is
/// read.
#[derive(Debug)]
pub struct Operator(pub Caller);

impl FromRequestParts<AppState> for Operator {
    type Rejection = AppError;

    async fn from_request_parts(parts: &mut Parts, state: &AppState) -> Result<Self, Self::Rejection> {
        let caller = Caller::from_request_parts(parts, state).await?;
        caller.require_operator()?;
        debug_assert_eq!(caller.role, Role::Operator);
        Ok(Operator(caller))
    }
}

fn check_text(what: &str, text: &str) -> AppResult<()> {
    check_query(text).map_err(|e| AppError::bad_request(format!("{what}: {e}")))
}

pub async fn healthz(State(state): State<AppState>) -> Json<HealthReport> {
    Json(HealthReport {
        status: "ok".into(),
        robot_link: Some(state.robot.status()),
        model_version: state.live.snapshot().version,
    })
}

pub async fn explain(
    State(state): State<AppState>,
    caller: Caller,
    ApiJson(request): ApiJson<ExplainRequest>,
) -> AppResult<Json<Explanation>> {
    check_text("query", &request.query)?;
    check_answers(&request.answers).map_err(|e| AppError::bad_request(format!("answers: {e}")))?;
    Ok(Json(state.live.explain(&state.workers, caller.name, request.query, request.answers).await?))
}

pub async fn recover(
    State(state): State<AppState>,
    Operator(caller): Operator,
    ApiJson(request): ApiJson<RecoverRequest>,
) -> AppResult<Json<RecoverReport>> {
    check_text("query", &request.query)?;
    check_text("rebuttal", &request.rebuttal)?;
    check_answers(&request.answers).map_err(|e| AppError::bad_request(format!("answers: {e}")))?;
    let outcome =
        state.live.recover(&state.workers, caller.name, request.query, request.answers, request.rebuttal).await?;
    if let Some(change) = &outcome.change {
        tracing::info!(id = change.id, who = %change.who, "a rebuttal changed the model");
    }
    Ok(Json(outcome.report))
}

/// What the web app needs to draw and name things: the live scene (domain inline), the caller's
/// role, and the robot. The twin's truth is cut down to what the robot believes unless the caller
/// may see it (operators; viewers with `--viewer-sees-truth`).
pub async fn scene(State(state): State<AppState>, caller: Caller) -> Json<SceneReport> {
    let snapshot = state.live.snapshot();
    let truth_visible = sees_truth(&state, &caller);
    let mut file = snapshot.scene.file.clone();
    if !truth_visible && let Some(twin) = file.twin.as_mut() {
        believed_truth(twin, &file.world_model);
    }
    Json(SceneReport {
        model_version: snapshot.version,
        role: caller.name.to_owned(),
        may_change_model: caller.role == Role::Operator,
        truth_visible,
        scene: file,
        robot: robot_as_seen_by(&state, &caller, state.robot.report()),
    })
}

/// Whether the caller may see the twin's ground truth: operators, and viewers when the server
/// shares it.
fn sees_truth(state: &AppState, caller: &Caller) -> bool {
    caller.role == Role::Operator || state.config.viewer_sees_truth
}

/// The robot report as the caller may know it: without the truth, the camera's view lists only
/// what the robot's world model holds (the twin's perception would name what it missed).
fn robot_as_seen_by(state: &AppState, caller: &Caller, mut report: RobotReport) -> RobotReport {
    if !sees_truth(state, caller) {
        let snapshot = state.live.snapshot();
        report.visible.retain(|id| snapshot.scene.instance(id).is_some());
    }
    report
}

/// The twin's truth as the robot believes it: the boxes of the world model's instances only (what
/// the robot has seen is drawn where it is), and the world model's own state.
fn believed_truth(twin: &mut TwinFile, world: &WorldModelFile) {
    let believed: HashSet<&str> = world.instances.iter().map(|i| i.id.as_str()).collect();
    twin.truth.instances.retain(|i| believed.contains(i.id.as_str()));
    twin.truth.state = world.state.clone();
}

pub async fn world(State(state): State<AppState>, _caller: Caller) -> Json<WorldReport> {
    Json(state.live.snapshot().world.clone())
}

/// The query of `GET /api/actions`: the page of blocked actions, `?offset=K` (default 0) and
/// `?limit=N` (default and at most [`GraphPage::DEFAULT_LIMIT`]).
#[derive(Debug, Default, serde::Deserialize)]
pub struct ActionsQuery {
    #[serde(default)]
    offset: Option<usize>,
    #[serde(default)]
    limit: Option<usize>,
}

pub async fn actions(
    State(state): State<AppState>,
    _caller: Caller,
    query: Result<axum::extract::Query<ActionsQuery>, axum::extract::rejection::QueryRejection>,
) -> AppResult<Json<ActionsPage>> {
    let axum::extract::Query(query) = query.map_err(|rejection| {
        AppError::bad_request(format!(
            "actions: {} (give ?limit=N and ?offset=K as whole numbers)",
            rejection.body_text()
        ))
    })?;
    let limit = query.limit.unwrap_or(GraphPage::DEFAULT_LIMIT);
    if limit > GraphPage::DEFAULT_LIMIT {
        return Err(AppError::bad_request(format!("actions: limit must be at most {}", GraphPage::DEFAULT_LIMIT)));
    }
    let page = GraphPage { offset: query.offset.unwrap_or(0), limit };
    let snapshot = state.live.snapshot();
    // The graph of a large world takes milliseconds: off the async threads. The default page is
    // computed once per version of the model; other pages on demand.
    let report = tokio::task::spawn_blocking(move || {
        let (grounder, scene_state) = (&snapshot.scene.grounder, &snapshot.scene.state);
        if page == GraphPage::default() {
            let report = snapshot.actions().clone();
            let listed = report.available.len() + report.blocked.as_ref().map_or(0, |b| b.len());
            let omitted = grounder.grounding_count().saturating_sub(listed as u64);
            ActionsPage { report, omitted: (omitted > 0).then_some(omitted) }
        } else {
            let graph = grounder.graph(scene_state, page);
            let omitted = (graph.omitted > 0).then_some(graph.omitted);
            ActionsPage {
                report: ActionsReport {
                    available: graph.available,
                    blocked: Some(graph.blocked.into_iter().collect()),
                },
                omitted,
            }
        }
    })
    .await
    .map_err(AppError::internal)?;
    Ok(Json(report))
}

pub async fn undo(State(state): State<AppState>, Operator(caller): Operator) -> AppResult<Json<UndoReport>> {
    let undo = state.live.undo(caller.name).await?;
    Ok(Json(UndoReport { undo, world: state.live.snapshot().world.clone() }))
}

/// The query of `GET /api/history`: `?limit=N` changes (default [`HISTORY_CHANGES`], at most
/// [`MAX_HISTORY_CHANGES`]) older than `?before=ID` (the newest when absent).
#[derive(Debug, Default, serde::Deserialize)]
pub struct HistoryQuery {
    #[serde(default)]
    before: Option<i64>,
    #[serde(default)]
    limit: Option<usize>,
}

/// How many changes a history page holds unless `limit` says otherwise, and at most.
const HISTORY_CHANGES: usize = 200;
const MAX_HISTORY_CHANGES: usize = 1000;

/// A page of the history: the newest changes (older ones with `before`), oldest first within
/// the page, `next_cursor` (the `before` of the next older page), and the latest conversation turns.
pub async fn history(
    State(state): State<AppState>,
    _caller: Caller,
    query: Result<axum::extract::Query<HistoryQuery>, axum::extract::rejection::QueryRejection>,
) -> AppResult<Json<HistoryPage>> {
    let axum::extract::Query(query) = query.map_err(|rejection| {
        AppError::bad_request(format!(
            "history: {} (give ?limit=N and ?before=ID as whole numbers)",
            rejection.body_text()
        ))
    })?;
    let limit = query.limit.unwrap_or(HISTORY_CHANGES);
    if !(1..=MAX_HISTORY_CHANGES).contains(&limit) {
        return Err(AppError::bad_request(format!("history: limit must be from 1 to {MAX_HISTORY_CHANGES}")));
    }
    let (page, _) =
        state.live.history_page(query.before, None, limit, HISTORY_TURNS).await.map_err(AppError::internal)?;
    Ok(Json(page))
}

fn event_name(event: &ServerEvent) -> &'static str {
    match event {
        ServerEvent::Change { .. } => "change",
        ServerEvent::Turn { .. } => "turn",
        ServerEvent::RobotLink { .. } => "robot_link",
        ServerEvent::Robot { .. } => "robot",
    }
}

/// An event; a `change` carries the model version as its SSE `id`, so a browser's
/// `EventSource` sends it back as `Last-Event-ID` when it reconnects.
fn sse_event(event: &ServerEvent) -> Event {
    let data = serde_json::to_string(event).unwrap_or_else(|_| "{}".into());
    let sse = Event::default().event(event_name(event)).data(data);
    match event {
        ServerEvent::Change { model_version, .. } => sse.id(model_version.to_string()),
        _ => sse,
    }
}

/// The query of `GET /api/events`: `?after=N` resumes after model version N (as the
/// `Last-Event-ID` header does).
#[derive(Debug, Default, serde::Deserialize)]
pub struct EventsQuery {
    #[serde(default)]
    after: Option<u64>,
}

/// The most missed changes a resumed stream sends; beyond that it sends `lagged` (reload).
const RESUME_CHANGES: usize = 256;

/// Where a browser resumes: `?after=N`, else the `Last-Event-ID` header.
fn resume_after(headers: &axum::http::HeaderMap, query: &EventsQuery) -> Option<u64> {
    query.after.or_else(|| headers.get("last-event-id")?.to_str().ok()?.trim().parse().ok())
}

/// Server-sent events: first the robot link's status (with the model version as its `id`), then,
/// when resuming (`Last-Event-ID` or `?after=N`), every change after N that the browser missed,
/// then every change, turn, robot and conflict event as it happens. A browser that falls behind,
/// or resumes from too far back, is told so (`lagged`) and should fetch `/api/world` again.
pub async fn events(
    State(state): State<AppState>,
    caller: Caller,
    headers: axum::http::HeaderMap,
    query: Result<axum::extract::Query<EventsQuery>, axum::extract::rejection::QueryRejection>,
) -> Sse<impl Stream<Item = Result<Event, Infallible>>> {
    // A query that does not read (`?after=soon`) resumes nothing: the stream starts afresh.
    let query = query.map(|q| q.0).unwrap_or_default();
    let receiver = state.live.subscribe();
    let version = state.live.snapshot().version;
    let mut first = std::collections::VecDeque::new();
    first.push_back(sse_event(&ServerEvent::RobotLink { status: state.robot.status() }).id(version.to_string()));
    // Changes up to `version` are sent from the database; the same ones arriving live are skipped.
    let mut sent_up_to = 0;
    if let Some(after) = resume_after(&headers, &query).filter(|after| *after < version) {
        let after = i64::try_from(after).unwrap_or(i64::MAX);
        match state.live.history_page(None, Some(after), RESUME_CHANGES, 0).await {
            Ok((page, worlds)) if page.next_cursor.is_none() => {
                for (change, world) in page.changes.into_iter().zip(worlds) {
                    let model_version = change.id as u64;
                    first.push_back(sse_event(&ServerEvent::Change { model_version, change: Box::new(change), world }));
                }
            }
            Ok(_) => first.push_back(Event::default().event("lagged").data((version - after as u64).to_string())),
            Err(e) => {
                tracing::warn!(error = %e, "the missed changes could not be read; the browser is told to reload");
                first.push_back(Event::default().event("lagged").data((version - after as u64).to_string()));
            }
        }
        sent_up_to = version;
    }
    let context = (state, caller, sent_up_to);
    let stream =
        futures_util::stream::unfold((first, receiver, context), |(mut first, mut receiver, context)| async move {
            if let Some(event) = first.pop_front() {
                return Some((Ok(event), (first, receiver, context)));
            }
            loop {
                let event = match receiver.recv().await {
                    Ok(Announcement::Event(ServerEvent::Change { model_version, .. }))
                        if model_version <= context.2 =>
                    {
                        continue;
                    }
                    Ok(Announcement::Event(ServerEvent::Robot { robot })) => {
                        let robot = robot_as_seen_by(&context.0, &context.1, robot);
                        sse_event(&ServerEvent::Robot { robot })
                    }
                    Ok(Announcement::Event(event)) => sse_event(&event),
                    Ok(Announcement::Conflict(conflict)) => Event::default()
                        .event("conflict")
                        .data(serde_json::to_string(&conflict).unwrap_or_else(|_| "{}".into())),
                    Err(RecvError::Lagged(missed)) => Event::default().event("lagged").data(missed.to_string()),
                    Err(RecvError::Closed) => return None,
                };
                return Some((Ok(event), (first, receiver, context)));
            }
        });
    Sse::new(stream).keep_alive(KeepAlive::default())
}

pub async fn robot(State(state): State<AppState>, caller: Caller) -> Json<RobotReport> {
    Json(robot_as_seen_by(&state, &caller, state.robot.report()))
}

pub async fn robot_move(
    State(state): State<AppState>,
    Operator(_caller): Operator,
    ApiJson(request): ApiJson<MoveRequest>,
) -> AppResult<Json<RobotReport>> {
    let robot = Arc::clone(&state.robot);
    match robot.move_base(request.base_delta) {
        Ok(report) => Ok(Json(report)),
        Err(e @ LinkError::Disconnected) => Err(AppError::client(StatusCode::SERVICE_UNAVAILABLE, e.to_string())),
        Err(e @ LinkError::NoTwin) => Err(AppError::client(StatusCode::CONFLICT, e.to_string())),
        Err(e @ LinkError::BadMovement) => Err(AppError::client(StatusCode::UNPROCESSABLE_ENTITY, e.to_string())),
    }
}

pub async fn robot_camera(State(state): State<AppState>, _caller: Caller) -> AppResult<Response> {
    let frame = state
        .robot
        .camera_frame()
        .ok_or_else(|| AppError::client(StatusCode::NOT_FOUND, "no camera frame has been received"))?;
    Ok(([(header::CONTENT_TYPE, frame.content_type()), (header::CACHE_CONTROL, "no-store")], frame.data)
        .into_response())
}

pub async fn api_not_found() -> AppError {
    AppError::client(StatusCode::NOT_FOUND, "no such API route; see docs/CONTRACT.md section 5")
}

pub async fn method_not_allowed() -> AppError {
    AppError::client(StatusCode::METHOD_NOT_ALLOWED, "this route does not take that method")
}

/// `/` when the web app has not been built.
pub async fn web_not_built() -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
        "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>reconcile</title></head>\
         <body><h1>reconcile</h1><p>The server is running, but the web app has not been built.</p>\
         <p>Build it with <code>cargo xtask run</code> (or <code>trunk build --release</code> at the \
         workspace root) into <code>dist/</code>, or point <code>--web-dir</code> at its build, and reload. \
         The JSON API is at <code>/api/</code>: \
         <code>POST /api/explain</code>, <code>GET /api/world</code>, <code>GET /api/actions</code>, \
         <code>GET /healthz</code>.</p></body></html>",
    )
}
