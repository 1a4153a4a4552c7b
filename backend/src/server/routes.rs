//! The HTTP handlers of docs/CONTRACT.md section 5 and the server's own routes (undo, history, events,
//! the robot).

use super::AppState;
use super::auth::{Caller, Role};
use super::error::{AppError, AppResult};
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
use reconcile_core::scene::{TwinFile, WorldModelFile};
use reconcile_core::wire::{
    ActionsReport, ExplainRequest, Explanation, HealthReport, HistoryReport, MoveRequest, RecoverReport,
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
/// large 413) answer `{"error": ...}` like every other refusal.
#[derive(Debug)]
pub struct ApiJson<T>(pub T);

impl<T: DeserializeOwned, S: Send + Sync> FromRequest<S> for ApiJson<T> {
    type Rejection = AppError;

    async fn from_request(request: Request, state: &S) -> Result<Self, Self::Rejection> {
        match Json::<T>::from_request(request, state).await {
            Ok(Json(value)) => Ok(ApiJson(value)),
            Err(rejection) => Err(json_rejection(rejection)),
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

pub async fn actions(State(state): State<AppState>, _caller: Caller) -> AppResult<Json<ActionsReport>> {
    let snapshot = state.live.snapshot();
    // The whole graph of a large world takes milliseconds: off the async threads.
    let report = tokio::task::spawn_blocking(move || snapshot.actions().clone()).await.map_err(AppError::internal)?;
    Ok(Json(report))
}

pub async fn undo(State(state): State<AppState>, Operator(caller): Operator) -> AppResult<Json<UndoReport>> {
    let undo = state.live.undo(caller.name).await?;
    Ok(Json(UndoReport { undo, world: state.live.snapshot().world.clone() }))
}

pub async fn history(State(state): State<AppState>, _caller: Caller) -> AppResult<Json<HistoryReport>> {
    let changes = state.live.history();
    let (_, turns) = state.live.store().history(HISTORY_TURNS).await.map_err(AppError::internal)?;
    Ok(Json(HistoryReport { changes, turns }))
}

fn event_name(event: &ServerEvent) -> &'static str {
    match event {
        ServerEvent::Change { .. } => "change",
        ServerEvent::Turn { .. } => "turn",
        ServerEvent::RobotLink { .. } => "robot_link",
        ServerEvent::Robot { .. } => "robot",
    }
}

fn sse_event(event: &ServerEvent) -> Event {
    let data = serde_json::to_string(event).unwrap_or_else(|_| "{}".into());
    Event::default().event(event_name(event)).data(data)
}

/// Server-sent events: first the robot link's status, then every change, turn and robot event
/// as it happens. A browser that falls behind is told how many events it missed (`lagged`) and
/// should fetch `/api/world` again.
pub async fn events(
    State(state): State<AppState>,
    caller: Caller,
) -> Sse<impl Stream<Item = Result<Event, Infallible>>> {
    let receiver = state.live.subscribe();
    let first = sse_event(&ServerEvent::RobotLink { status: state.robot.status() });
    let context = (state, caller);
    let stream =
        futures_util::stream::unfold((Some(first), receiver, context), |(first, mut receiver, context)| async move {
            if let Some(first) = first {
                return Some((Ok(first), (None, receiver, context)));
            }
            match receiver.recv().await {
                Ok(ServerEvent::Robot { robot }) => {
                    let robot = robot_as_seen_by(&context.0, &context.1, robot);
                    Some((Ok(sse_event(&ServerEvent::Robot { robot })), (None, receiver, context)))
                }
                Ok(event) => Some((Ok(sse_event(&event)), (None, receiver, context))),
                Err(RecvError::Lagged(missed)) => {
                    Some((Ok(Event::default().event("lagged").data(missed.to_string())), (None, receiver, context)))
                }
                Err(RecvError::Closed) => None,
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
