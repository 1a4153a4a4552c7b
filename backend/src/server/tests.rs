//! Router tests of the server: every route through `oneshot`, roles, malformed and oversize
//! bodies, persistence across a restart, undo, and readers during writes.
//!
//! The recovery tests use the contract's kitchen example and pass once the core's recovery
//! (issue 3) lands; until then `recover` answers an error.

use super::auth::Tokens;
use super::live::Announcement;
use super::{AppState, RobotChoice, ServeOptions, app, prepare};
use axum::Router;
use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use http_body_util::BodyExt;
use reconcile_core::wire::{ROBOT_WORLD_FORMAT, RobotWorldMessage};
use serde_json::{Value, json};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use tower::ServiceExt;

const MICROWAVE_QUERY: &str = "Why won't you put the green mug in the microwave?";
const MICROWAVE_REBUTTAL: &str = "But the microwave is open!";
const OPERATOR: &str = "operator-secret";
const VIEWER: &str = "viewer-secret";

fn scene_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenes").join(name)
}

fn options(db: &Path, scene: &str, tokens: Tokens) -> ServeOptions {
    ServeOptions {
        scene: scene_path(scene),
        addr: "127.0.0.1:0".into(),
        db: db.to_path_buf(),
        start_over: false,
        tokens,
        web_dir: Some(db.with_file_name("no-web-app")),
        viewer_sees_truth: false,
        robot: RobotChoice::Twin,
        oracle: Some(reconcile_backend::oracles::OracleKind::Lexical),
        strategy: reconcile_backend::oracles::StrategyKind::Fused,
        workers: 2,
        limits: crate::server::listen::Limits::default(),
    }
}

fn both_tokens() -> Tokens {
    Tokens { operator: Some(OPERATOR.into()), viewer: Some(VIEWER.into()) }
}

/// A server on the kitchen scene with a fresh database (kept alive by the returned folder).
fn kitchen(tokens: Tokens) -> (AppState, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let state = prepare(&options(&dir.path().join("reconcile.db"), "kitchen.json", tokens)).unwrap();
    (state, dir)
}

async fn call(
    router: &Router,
    method: &str,
    uri: &str,
    token: Option<&str>,
    body: Option<Value>,
) -> (StatusCode, Value) {
    let body = body.map(|b| b.to_string());
    call_raw(router, method, uri, token, body.as_deref(), Some("application/json")).await
}

async fn call_raw(
    router: &Router,
    method: &str,
    uri: &str,
    token: Option<&str>,
    body: Option<&str>,
    content_type: Option<&str>,
) -> (StatusCode, Value) {
    let mut request = Request::builder().method(method).uri(uri);
    if let Some(token) = token {
        request = request.header(header::AUTHORIZATION, format!("Bearer {token}"));
    }
    if let (Some(_), Some(content_type)) = (body, content_type) {
        request = request.header(header::CONTENT_TYPE, content_type);
    }
    let request = request.body(body.map_or_else(Body::empty, |b| Body::from(b.to_owned()))).unwrap();
    let response = router.clone().oneshot(request).await.unwrap();
    let status = response.status();
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    let value =
        serde_json::from_slice(&bytes).unwrap_or_else(|_| Value::String(String::from_utf8_lossy(&bytes).into()));
    (status, value)
}

/// A refusal: the status, and an `{"error"}` body containing `reason`.
fn refused((status, body): (StatusCode, Value), expected: StatusCode, reason: &str) {
    assert_eq!(status, expected, "body: {body}");
    let error = body["error"].as_str().unwrap_or_else(|| panic!("no error field in {body}"));
    assert!(error.contains(reason), "error {error:?} should contain {reason:?}");
}

fn state_set(world: &Value) -> BTreeSet<String> {
    world["state"].as_array().unwrap().iter().map(|l| l.as_str().unwrap().to_owned()).collect()
}

/// The kitchen world as the robot would send it, with some literals deleted and added.
fn robot_world(state: &AppState, delete: &[&str], add: &[&str]) -> RobotWorldMessage {
    let world = state.live.snapshot().world.clone();
    let mut literals: Vec<String> = world.state.into_iter().filter(|l| !delete.contains(&l.as_str())).collect();
    literals.extend(add.iter().map(|l| (*l).to_owned()));
    RobotWorldMessage {
        format: ROBOT_WORLD_FORMAT.into(),
        instances: world.instances,
        state: literals,
        base: None,
        acknowledged_change: None,
    }
}

#[tokio::test]
async fn healthz_answers_ok_without_a_token() {
    let (state, _dir) = kitchen(both_tokens());
    let (status, body) = call(&app(state), "GET", "/healthz", None, None).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(body["status"], "ok");
    assert_eq!(body["robot_link"]["kind"], "twin");
    assert_eq!(body["model_version"], 0);
}

#[tokio::test]
async fn explain_answers_the_contract_object_and_logs_the_turn() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let (status, body) = call(&router, "POST", "/api/explain", None, Some(json!({"query": MICROWAVE_QUERY}))).await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert_eq!(body["divergence"], "D_SA");
    assert_eq!(body["blocked_action"], "(place_in mug_green$2 microwave$5)");
    assert_eq!(body["unmet_preconditions"], json!(["(open microwave$5)"]));
    assert_eq!(body["oracle"], "lexical");
    for field in
        ["query_action", "query_object", "action", "object_class", "object_instance", "explanation", "degraded"]
    {
        assert!(body.get(field).is_some(), "missing {field}");
    }
    let (status, history) = call(&router, "GET", "/api/history", None, None).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(history["changes"], json!([]));
    let turns = history["turns"].as_array().unwrap();
    assert_eq!(turns.len(), 1);
    assert_eq!(turns[0]["kind"], "explain");
    assert_eq!(turns[0]["who"], "local");
    assert_eq!(turns[0]["query"], MICROWAVE_QUERY);
    assert_eq!(turns[0]["explanation"]["divergence"], "D_SA");
}

#[tokio::test]
async fn world_and_actions_show_the_live_model() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let (status, world) = call(&router, "GET", "/api/world", None, None).await;
    assert_eq!(status, StatusCode::OK);
    assert!(state_set(&world).contains("(closed microwave$5)"));
    assert!(world["instances"].as_array().unwrap().contains(&json!({"id": "mug_green$2", "class": "mug_green"})));
    let (status, actions) = call(&router, "GET", "/api/actions", None, None).await;
    assert_eq!(status, StatusCode::OK);
    assert!(actions["available"].as_array().unwrap().contains(&json!("(open microwave$5)")));
    assert_eq!(actions["blocked"]["(place_in mug_green$2 microwave$5)"], json!(["(open microwave$5)"]));
}

#[tokio::test]
async fn actions_pages_the_blocked_actions_and_counts_what_it_leaves_out() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let blocked = |page: &Value| -> Vec<String> { page["blocked"].as_object().unwrap().keys().cloned().collect() };
    let omitted = |page: &Value| page["omitted"].as_u64().unwrap_or(0);
    let get = |uri: String| {
        let router = router.clone();
        async move {
            let (status, page) = call(&router, "GET", &uri, None, None).await;
            assert_eq!(status, StatusCode::OK, "{uri}: {page}");
            page
        }
    };
    // The default page lists every blocked action that can become available; the omitted count
    // is then those that never can.
    let full = get("/api/actions".into()).await;
    let all = blocked(&full);
    assert!(all.len() > 5, "{full}");
    let never = omitted(&full);

    // `limit` and `offset` cut a window out of the same sorted list; what lies outside it is
    // counted as omitted, and the available actions are always listed in full.
    for (query, window) in [
        ("limit=3&offset=2", 2..5),
        ("offset=2&limit=3", 2..5),
        ("limit=2", 0..2),
        ("offset=4", 4..all.len()),
        ("limit=0", 0..0),
        ("offset=0&limit=10000", 0..all.len()),
    ] {
        let page = get(format!("/api/actions?{query}")).await;
        assert_eq!(blocked(&page), all[window.clone()], "{query}");
        assert_eq!(omitted(&page), never + (all.len() - window.len()) as u64, "{query}");
        assert_eq!(page["available"], full["available"], "{query}");
    }
    // Past the end: no blocked action, all of them counted.
    let page = get(format!("/api/actions?offset={}", all.len() + 10)).await;
    assert_eq!(blocked(&page), Vec::<String>::new());
    assert_eq!(omitted(&page), never + all.len() as u64);

    // A value that is not a whole number, or a limit above the largest page, is refused with a
    // 400 that says what to give; it is not clamped.
    for uri in ["/api/actions?limit=abc", "/api/actions?offset=-1", "/api/actions?limit=99999999999999999999999"] {
        refused(call(&router, "GET", uri, None, None).await, StatusCode::BAD_REQUEST, "whole numbers");
    }
    refused(
        call(&router, "GET", "/api/actions?limit=10001", None, None).await,
        StatusCode::BAD_REQUEST,
        "limit must be at most 10000",
    );
}

#[tokio::test]
async fn roles_decide_who_may_read_explain_and_change() {
    let (state, _dir) = kitchen(both_tokens());
    let router = app(state);
    let explain = || Some(json!({"query": MICROWAVE_QUERY}));
    let recover = || Some(json!({"query": MICROWAVE_QUERY, "rebuttal": MICROWAVE_REBUTTAL}));

    // Without a valid token: 401 everywhere but the health check.
    for (method, uri) in [
        ("GET", "/api/world"),
        ("GET", "/api/actions"),
        ("GET", "/api/history"),
        ("GET", "/api/events"),
        ("GET", "/api/robot"),
        ("POST", "/api/undo"),
    ] {
        refused(call(&router, method, uri, None, None).await, StatusCode::UNAUTHORIZED, "Bearer");
        refused(call(&router, method, uri, Some("wrong"), None).await, StatusCode::UNAUTHORIZED, "Bearer");
    }
    refused(call(&router, "POST", "/api/explain", None, explain()).await, StatusCode::UNAUTHORIZED, "token");
    refused(call(&router, "POST", "/api/recover", None, recover()).await, StatusCode::UNAUTHORIZED, "token");
    refused(
        call(&router, "POST", "/api/recover", Some(&format!("{OPERATOR}x")), recover()).await,
        StatusCode::UNAUTHORIZED,
        "token",
    );

    // A viewer reads and explains, and may not change the model.
    assert_eq!(call(&router, "GET", "/api/world", Some(VIEWER), None).await.0, StatusCode::OK);
    assert_eq!(call(&router, "GET", "/api/actions", Some(VIEWER), None).await.0, StatusCode::OK);
    assert_eq!(call(&router, "GET", "/api/history", Some(VIEWER), None).await.0, StatusCode::OK);
    assert_eq!(call(&router, "POST", "/api/explain", Some(VIEWER), explain()).await.0, StatusCode::OK);
    refused(call(&router, "POST", "/api/recover", Some(VIEWER), recover()).await, StatusCode::FORBIDDEN, "operator");
    refused(call(&router, "POST", "/api/undo", Some(VIEWER), None).await, StatusCode::FORBIDDEN, "operator");
    refused(
        call(&router, "POST", "/api/robot/move", Some(VIEWER), Some(json!({"base_delta": [0.0, 0.0, 90.0]}))).await,
        StatusCode::FORBIDDEN,
        "operator",
    );
    // A viewer is refused before its body is read: a malformed body still gets 403.
    refused(
        call_raw(&router, "POST", "/api/recover", Some(VIEWER), Some("{"), Some("application/json")).await,
        StatusCode::FORBIDDEN,
        "operator",
    );

    // The operator may: undo passes the role check (and finds nothing to undo).
    refused(call(&router, "POST", "/api/undo", Some(OPERATOR), None).await, StatusCode::CONFLICT, "no change to undo");
    assert_eq!(call(&router, "POST", "/api/explain", Some(OPERATOR), explain()).await.0, StatusCode::OK);
}

#[tokio::test]
async fn an_operators_recovery_is_recorded_as_the_operators() {
    let (state, _dir) = kitchen(both_tokens());
    let router = app(state);
    let recover = Some(json!({"query": MICROWAVE_QUERY, "rebuttal": MICROWAVE_REBUTTAL}));
    let (status, body) = call(&router, "POST", "/api/recover", Some(OPERATOR), recover).await;
    assert_eq!(status, StatusCode::OK, "{body}");
    let (_, history) = call(&router, "GET", "/api/history", Some(VIEWER), None).await;
    assert_eq!(history["changes"][0]["who"], "operator");
}

#[tokio::test]
async fn malformed_bodies_get_clear_errors() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let json_body =
        |body: &'static str| call_raw(&router, "POST", "/api/explain", None, Some(body), Some("application/json"));
    refused(json_body("{\"query\": ").await, StatusCode::BAD_REQUEST, "");
    refused(json_body("not json").await, StatusCode::BAD_REQUEST, "");
    refused(json_body("{\"query\": 42}").await, StatusCode::UNPROCESSABLE_ENTITY, "invalid type");
    refused(json_body("{}").await, StatusCode::UNPROCESSABLE_ENTITY, "missing field `query`");
    refused(json_body("[]").await, StatusCode::UNPROCESSABLE_ENTITY, "");
    refused(
        call_raw(&router, "POST", "/api/explain", None, Some("{\"query\": \"x\"}"), Some("text/plain")).await,
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
        "application/json",
    );
    refused(
        call_raw(&router, "POST", "/api/recover", None, Some("{\"query\": \"why?\"}"), Some("application/json")).await,
        StatusCode::UNPROCESSABLE_ENTITY,
        "missing field `rebuttal`",
    );
    refused(
        call(&router, "POST", "/api/explain", None, Some(json!({"query": "   "}))).await,
        StatusCode::BAD_REQUEST,
        "empty",
    );
    refused(
        call(&router, "POST", "/api/robot/move", None, Some(json!({"base_delta": [1.0, 2.0]}))).await,
        StatusCode::UNPROCESSABLE_ENTITY,
        "",
    );
    // The server keeps serving.
    assert_eq!(
        call(&router, "POST", "/api/explain", None, Some(json!({"query": MICROWAVE_QUERY}))).await.0,
        StatusCode::OK
    );
}

#[tokio::test]
async fn oversize_bodies_and_over_long_queries_are_refused() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let huge = json!({"query": "why ".repeat(20_000)});
    refused(
        call(&router, "POST", "/api/explain", None, Some(huge)).await,
        StatusCode::PAYLOAD_TOO_LARGE,
        "at most 65536 bytes",
    );
    let long = reconcile_core::explain::MAX_QUERY_CHARS + 1;
    refused(
        call(&router, "POST", "/api/explain", None, Some(json!({"query": "a".repeat(long)}))).await,
        StatusCode::BAD_REQUEST,
        &format!("query: the query is {long} characters long; at most 2000"),
    );
    refused(
        call(
            &router,
            "POST",
            "/api/recover",
            None,
            Some(json!({"query": MICROWAVE_QUERY, "rebuttal": "b".repeat(long)})),
        )
        .await,
        StatusCode::BAD_REQUEST,
        "rebuttal: ",
    );
}

#[tokio::test]
async fn unknown_routes_and_methods_answer_json() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    refused(call(&router, "GET", "/api/nothing", None, None).await, StatusCode::NOT_FOUND, "no such API route");
    refused(call(&router, "POST", "/api/nothing/deeper", None, Some(json!({}))).await, StatusCode::NOT_FOUND, "");
    refused(call(&router, "GET", "/api/explain", None, None).await, StatusCode::METHOD_NOT_ALLOWED, "method");
}

#[tokio::test]
async fn the_web_app_is_served_when_built_and_explained_when_not() {
    let (state, dir) = kitchen(Tokens::default());
    let (status, page) = call(&app(state), "GET", "/", None, None).await;
    assert_eq!(status, StatusCode::OK);
    assert!(page.as_str().unwrap().contains("has not been built"), "{page}");

    let web = dir.path().join("dist");
    std::fs::create_dir_all(web.join("assets")).unwrap();
    std::fs::write(web.join("index.html"), "<html>the app</html>").unwrap();
    std::fs::write(web.join("assets/app.js"), "console.log(1)").unwrap();
    let mut options = options(&dir.path().join("other.db"), "kitchen.json", Tokens::default());
    options.web_dir = Some(web);
    let router = app(prepare(&options).unwrap());
    assert_eq!(call(&router, "GET", "/", None, None).await.1, "<html>the app</html>");
    assert_eq!(call(&router, "GET", "/assets/app.js", None, None).await.1, "console.log(1)");
    // A client-side route falls back to the app; the API does not.
    assert_eq!(call(&router, "GET", "/history/3", None, None).await.1, "<html>the app</html>");
    refused(call(&router, "GET", "/api/nothing", None, None).await, StatusCode::NOT_FOUND, "no such API route");
    // Confined to its folder: a symbolic link in it is not followed (here to the scene file
    // beside it), a name no file system takes is a plain 404 (it was a 500), and so is `..`.
    std::fs::write(dir.path().join("secret.json"), "object_database of another robot").unwrap();
    std::os::unix::fs::symlink(dir.path().join("secret.json"), dir.path().join("dist/assets/scene.json")).unwrap();
    let (status, body) = call(&router, "GET", "/assets/scene.json", None, None).await;
    assert_eq!(status, StatusCode::NOT_FOUND, "{body}");
    assert!(!body.to_string().contains("object_database"), "{body}");
    let long = format!("/{}", "a".repeat(300));
    assert_eq!(call(&router, "GET", &long, None, None).await.0, StatusCode::NOT_FOUND);
    assert_eq!(call(&router, "GET", &format!("/{}", "b/".repeat(600)), None, None).await.0, StatusCode::URI_TOO_LONG);
    assert_eq!(call(&router, "GET", "/assets/%2e%2e/%2e%2e/kitchen.json", None, None).await.0, StatusCode::NOT_FOUND);
    assert_eq!(call(&router, "GET", "/assets/%ff", None, None).await.0, StatusCode::BAD_REQUEST);
    assert_eq!(call(&router, "GET", "/assets/app.js", None, None).await.1, "console.log(1)");
}

#[tokio::test]
async fn the_twin_moves_and_perceives() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let (status, robot) = call(&router, "GET", "/api/robot", None, None).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(robot["base"], json!([0.0, 0.0, 0.0]));
    assert!(robot["visible"].as_array().unwrap().contains(&json!("mug_green$2")));
    let (status, moved) =
        call(&router, "POST", "/api/robot/move", None, Some(json!({"base_delta": [0.0, 0.0, 180.0]}))).await;
    assert_eq!(status, StatusCode::OK, "{moved}");
    assert_eq!(moved["base"], json!([0.0, 0.0, 180.0]));
    assert!(!moved["visible"].as_array().unwrap().contains(&json!("mug_green$2")), "facing away: {moved}");
    refused(call(&router, "GET", "/api/robot/camera", None, None).await, StatusCode::NOT_FOUND, "no camera frame");
    // Movements that would overflow the pose, or that no wheelchair makes, are refused and
    // leave the base where it was.
    for delta in [json!([1e308, 1e308, 0.0]), json!([51.0, 0.0, 0.0]), json!([0.0, -60.0, 0.0]), json!([0.0, 0.0, 1e9])]
    {
        refused(
            call(&router, "POST", "/api/robot/move", None, Some(json!({ "base_delta": delta }))).await,
            StatusCode::UNPROCESSABLE_ENTITY,
            "within 50 m",
        );
    }
    let (_, robot) = call(&router, "GET", "/api/robot", None, None).await;
    assert_eq!(robot["base"], json!([0.0, 0.0, 180.0]));
    let (status, moved) =
        call(&router, "POST", "/api/robot/move", None, Some(json!({"base_delta": [50.0, -50.0, -360.0]}))).await;
    assert_eq!(status, StatusCode::OK, "the bounds themselves are allowed: {moved}");
}

#[tokio::test]
async fn recover_updates_the_live_model_and_undo_reverts_it() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state.clone());
    let mut events = state.live.subscribe();
    let (status, body) = call(
        &router,
        "POST",
        "/api/recover",
        None,
        Some(json!({"query": MICROWAVE_QUERY, "rebuttal": MICROWAVE_REBUTTAL})),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{body}");
    assert_eq!(body["explanation"]["divergence"], "D_SA");
    let recovery = &body["recovery"];
    assert_eq!(recovery["case"], "state_overwrite");
    let changes: Vec<(&str, &str)> = recovery["state_changes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c["op"].as_str().unwrap(), c["literal"].as_str().unwrap()))
        .collect();
    assert!(changes.contains(&("del", "(closed microwave$5)")), "{changes:?}");
    assert!(changes.contains(&("add", "(open microwave$5)")), "{changes:?}");
    assert!(recovery["now_available"].as_array().unwrap().contains(&json!("(place_in mug_green$2 microwave$5)")));

    let (_, world) = call(&router, "GET", "/api/world", None, None).await;
    assert!(state_set(&world).contains("(open microwave$5)"));
    assert!(!state_set(&world).contains("(closed microwave$5)"));
    let (_, explained) = call(&router, "POST", "/api/explain", None, Some(json!({"query": MICROWAVE_QUERY}))).await;
    assert_eq!(explained["divergence"], "FD");
    let (_, health) = call(&router, "GET", "/healthz", None, None).await;
    assert_eq!(health["model_version"], 1);

    // Every browser hears of the change.
    let event = loop {
        match events.recv().await.unwrap() {
            Announcement::Event(reconcile_core::wire::ServerEvent::Change { change, .. }) => break change,
            _ => continue,
        }
    };
    assert_eq!(event.id, 1);
    assert_eq!(event.rebuttal.as_deref(), Some(MICROWAVE_REBUTTAL));

    let (status, undone) = call(&router, "POST", "/api/undo", None, None).await;
    assert_eq!(status, StatusCode::OK, "{undone}");
    assert_eq!(undone["undo"]["undoes"], 1);
    assert!(state_set(&undone["world"]).contains("(closed microwave$5)"));
    let (_, history) = call(&router, "GET", "/api/history", None, None).await;
    let changes = history["changes"].as_array().unwrap();
    assert_eq!(changes.len(), 2);
    assert_eq!(changes[0]["kind"], "recovery");
    assert_eq!(changes[0]["who"], "local");
    assert_eq!(changes[0]["rebuttal"], MICROWAVE_REBUTTAL);
    assert_eq!(changes[0]["undone_by"], 2);
    assert_eq!(changes[1]["kind"], "undo");
    assert!(changes[0]["at"].as_str().unwrap().ends_with('Z'));
    let turns = history["turns"].as_array().unwrap();
    assert_eq!(turns[0]["kind"], "recover");
    assert_eq!(turns[0]["change_id"], 1);
    refused(call(&router, "POST", "/api/undo", None, None).await, StatusCode::CONFLICT, "no change to undo");
}

#[tokio::test]
async fn a_restart_keeps_every_accepted_change_and_undo() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("reconcile.db");
    let first = prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap();
    // Two robot changes, the second undone.
    let open = robot_world(&first, &["(closed microwave$5)"], &["(open microwave$5)"]);
    first.live.adopt_robot_world(open).await.unwrap().unwrap();
    let closed_drawer = robot_world(&first, &["(open drawer$4)"], &["(closed drawer$4)"]);
    first.live.adopt_robot_world(closed_drawer).await.unwrap().unwrap();
    let undo = first.live.undo("operator").await.unwrap();
    assert_eq!(undo.undoes, Some(2));
    let before = first.live.snapshot().world.clone();
    drop(first);

    let second = prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap();
    let after = second.live.snapshot();
    assert_eq!(after.world, before);
    assert_eq!(after.version, 3);
    let world_state: BTreeSet<&str> = after.world.state.iter().map(String::as_str).collect();
    assert!(world_state.contains("(open microwave$5)") && world_state.contains("(open drawer$4)"));
    let history = second.live.history().await.unwrap();
    assert_eq!(history.iter().map(|c| c.undone_by).collect::<Vec<_>>(), [None, Some(3), None]);
    // The next undo after the restart reverts the first change, the last one not undone.
    assert_eq!(second.live.undo("operator").await.unwrap().undoes, Some(1));
    assert!(second.live.snapshot().world.state.contains(&"(closed microwave$5)".to_owned()));
}

#[tokio::test]
async fn a_restart_keeps_a_recovery() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("reconcile.db");
    let router = app(prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap());
    let (status, body) = call(
        &router,
        "POST",
        "/api/recover",
        None,
        Some(json!({"query": MICROWAVE_QUERY, "rebuttal": MICROWAVE_REBUTTAL})),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{body}");
    drop(router);
    let router = app(prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap());
    let (_, world) = call(&router, "GET", "/api/world", None, None).await;
    assert!(state_set(&world).contains("(open microwave$5)"), "{world}");
    let (_, history) = call(&router, "GET", "/api/history", None, None).await;
    assert_eq!(history["changes"][0]["rebuttal"], MICROWAVE_REBUTTAL);
    assert_eq!(history["turns"][0]["recovery"]["case"], "state_overwrite");
}

#[tokio::test]
async fn a_database_of_another_scene_is_refused_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("reconcile.db");
    let kitchen = prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap();
    let open = robot_world(&kitchen, &["(closed microwave$5)"], &["(open microwave$5)"]);
    kitchen.live.adopt_robot_world(open).await.unwrap().unwrap();
    drop(kitchen);
    let error = prepare(&options(&db, "living_room.json", Tokens::default())).unwrap_err();
    let message = format!("{error:#}");
    assert!(message.contains("stored change #1 (robot, by robot at"), "{message}");
    assert!(message.contains("no longer applies to this scene"), "{message}");
}

#[tokio::test]
async fn the_robot_cannot_make_the_model_invalid() {
    let (state, _dir) = kitchen(Tokens::default());
    let invalid = robot_world(&state, &[], &["(levitating mug_green$2)"]);
    let reason = state.live.adopt_robot_world(invalid).await.unwrap_err();
    assert!(reason.contains("levitating"), "{reason}");
    assert_eq!(state.live.snapshot().version, 0);
    // The same model again is no change.
    let same = robot_world(&state, &[], &[]);
    assert_eq!(state.live.adopt_robot_world(same).await.unwrap(), None);
}

/// Readers during writes: every answer sees the model before or after a change, never a mix.
/// The change toggles two literals at once; a half-applied model would show one without the
/// other.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn concurrent_readers_never_see_a_half_applied_robot_change() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state.clone());
    let closed: BTreeSet<String> = state.live.snapshot().world.state.iter().cloned().collect();
    let to_open =
        robot_world(&state, &["(closed microwave$5)", "(open drawer$4)"], &["(open microwave$5)", "(closed drawer$4)"]);
    let opened: BTreeSet<String> = to_open.state.iter().cloned().collect();
    let to_closed = robot_world(&state, &[], &[]);

    let mut readers = Vec::new();
    for i in 0..64 {
        let router = router.clone();
        readers.push(tokio::spawn(async move {
            if i % 2 == 0 {
                let (status, body) =
                    call(&router, "POST", "/api/explain", None, Some(json!({"query": MICROWAVE_QUERY}))).await;
                assert_eq!(status, StatusCode::OK);
                body["divergence"].as_str().unwrap().to_owned()
            } else {
                let (_, world) = call(&router, "GET", "/api/world", None, None).await;
                let (_, actions) = call(&router, "GET", "/api/actions", None, None).await;
                assert!(actions["available"].is_array());
                serde_json::to_string(&state_set(&world)).unwrap()
            }
        }));
    }
    for round in 0..10 {
        let next = if round % 2 == 0 { to_open.clone() } else { to_closed.clone() };
        state.live.adopt_robot_world(next).await.unwrap().unwrap();
    }
    for reader in readers {
        let answer = reader.await.unwrap();
        match answer.as_str() {
            "D_SA" | "FD" => {}
            world => {
                let world: BTreeSet<String> = serde_json::from_str(world).unwrap();
                assert!(world == closed || world == opened, "a mixed model: {world:?}");
            }
        }
    }
    assert_eq!(state.live.snapshot().version, 10);
}

/// Many explains while a recovery runs: each sees the old model (`D_SA`, the microwave is
/// closed) or the new one (`FD`), and those after the recovery's answer see the new one.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn concurrent_explains_during_a_recovery_see_the_old_or_the_new_model() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let explain = |router: Router| async move {
        let (status, body) = call(&router, "POST", "/api/explain", None, Some(json!({"query": MICROWAVE_QUERY}))).await;
        assert_eq!(status, StatusCode::OK);
        (body["divergence"].as_str().unwrap().to_owned(), body["unmet_preconditions"].clone())
    };
    let during: Vec<_> = (0..48).map(|_| tokio::spawn(explain(router.clone()))).collect();
    let (status, body) = call(
        &router,
        "POST",
        "/api/recover",
        None,
        Some(json!({"query": MICROWAVE_QUERY, "rebuttal": MICROWAVE_REBUTTAL})),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{body}");
    for answer in during {
        let (divergence, unmet) = answer.await.unwrap();
        match divergence.as_str() {
            "D_SA" => assert_eq!(unmet, json!(["(open microwave$5)"])),
            "FD" => assert_eq!(unmet, json!([])),
            other => panic!("neither the old nor the new model: {other}"),
        }
    }
    let after: Vec<_> = (0..8).map(|_| tokio::spawn(explain(router.clone()))).collect();
    for answer in after {
        assert_eq!(answer.await.unwrap().0, "FD");
    }
}

#[tokio::test]
async fn a_clarifying_question_is_answered_in_the_same_turn() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state);
    let query = "What about the apple?";
    let (status, asked) = call(&router, "POST", "/api/explain", None, Some(json!({"query": query}))).await;
    assert_eq!(status, StatusCode::OK, "{asked}");
    assert_eq!(asked["divergence"], Value::Null, "{asked}");
    let offered: Vec<String> =
        asked["candidates"].as_array().unwrap().iter().map(|c| c.as_str().unwrap().to_owned()).collect();
    assert!(offered.contains(&"(place_in red_apple$1 drawer$4)".to_owned()), "{offered:?}");

    let body = json!({"query": query, "answers": ["(place_in red_apple$1 drawer$4)"]});
    let (status, answered) = call(&router, "POST", "/api/explain", None, Some(body)).await;
    assert_eq!(status, StatusCode::OK, "{answered}");
    assert_eq!(answered["divergence"], "FD", "{answered}");
    assert_eq!(answered["available_action"], "(place_in red_apple$1 drawer$4)");
    // A forged answer picks nothing: the question comes back.
    let body = json!({"query": query, "answers": ["(open microwave$5)"]});
    let (_, forged) = call(&router, "POST", "/api/explain", None, Some(body)).await;
    assert_eq!(forged["divergence"], Value::Null, "{forged}");
    assert_eq!(forged["candidates"], asked["candidates"]);

    // The conversation log keeps the answers with the turn.
    let (_, history) = call(&router, "GET", "/api/history", None, None).await;
    let turns = history["turns"].as_array().unwrap();
    assert_eq!(turns.len(), 3);
    assert!(turns[0].get("answers").is_none(), "{}", turns[0]);
    assert_eq!(turns[1]["answers"], json!(["(place_in red_apple$1 drawer$4)"]));

    let many: Vec<String> = (0..9).map(|i| format!("a{i}")).collect();
    let body = json!({"query": query, "answers": many});
    refused(call(&router, "POST", "/api/explain", None, Some(body)).await, StatusCode::BAD_REQUEST, "answers");
    let body = json!({"query": query, "answers": "mug_green"});
    refused(call(&router, "POST", "/api/explain", None, Some(body)).await, StatusCode::UNPROCESSABLE_ENTITY, "");
}

#[tokio::test]
async fn the_scene_for_the_web_app_shows_the_truth_to_those_who_may_see_it() {
    let (state, dir) = kitchen(both_tokens());
    let router = app(state);
    refused(call(&router, "GET", "/api/scene", None, None).await, StatusCode::UNAUTHORIZED, "");
    let truth_ids = |report: &Value| -> Vec<String> {
        report["scene"]["twin"]["truth"]["instances"]
            .as_array()
            .unwrap()
            .iter()
            .map(|i| i["id"].as_str().unwrap().to_owned())
            .collect()
    };

    let (status, operator) = call(&router, "GET", "/api/scene", Some(OPERATOR), None).await;
    assert_eq!(status, StatusCode::OK, "{operator}");
    assert_eq!((operator["role"].as_str(), operator["may_change_model"].as_bool()), (Some("operator"), Some(true)));
    assert_eq!(operator["truth_visible"], true);
    assert!(truth_ids(&operator).contains(&"mug_green$8".to_owned()), "the missed mug: {operator}");
    assert_eq!(operator["robot"]["base"], json!([0.0, 0.0, 0.0]));
    // The scene loads in the core as it is (the domain inline), as the browser loads it.
    let file: reconcile_core::scene::SceneFile = serde_json::from_value(operator["scene"].clone()).unwrap();
    let scene = reconcile_core::scene::build_scene("live", file, &mut |f: &str| Err(format!("no file {f}"))).unwrap();
    assert_eq!(scene.instances.len(), 7);

    let (_, viewer) = call(&router, "GET", "/api/scene", Some(VIEWER), None).await;
    assert_eq!((viewer["role"].as_str(), viewer["may_change_model"].as_bool()), (Some("viewer"), Some(false)));
    assert_eq!(viewer["truth_visible"], false);
    let believed = truth_ids(&viewer);
    assert!(!believed.contains(&"mug_green$8".to_owned()) && !believed.contains(&"toy_pineapple$9".to_owned()));
    assert!(believed.contains(&"mug_green$2".to_owned()), "what the robot believes is drawn: {believed:?}");
    assert_eq!(viewer["scene"]["twin"]["truth"]["state"], viewer["scene"]["world_model"]["state"]);
    // What the camera sees would name what perception missed: a viewer hears only of believed things.
    let pineapple = json!("toy_pineapple$9");
    assert!(operator["robot"]["visible"].as_array().unwrap().contains(&pineapple), "{operator}");
    assert!(!viewer["robot"]["visible"].as_array().unwrap().contains(&pineapple), "{viewer}");
    assert!(viewer["robot"]["visible"].as_array().unwrap().contains(&json!("mug_green$2")), "{viewer}");
    let (_, robot) = call(&router, "GET", "/api/robot", Some(VIEWER), None).await;
    assert_eq!(robot["visible"], viewer["robot"]["visible"]);
    let (_, robot) = call(&router, "GET", "/api/robot", Some(OPERATOR), None).await;
    assert!(robot["visible"].as_array().unwrap().contains(&pineapple));

    let mut shared = options(&dir.path().join("shared.db"), "kitchen.json", both_tokens());
    shared.viewer_sees_truth = true;
    let router = app(prepare(&shared).unwrap());
    let (_, viewer) = call(&router, "GET", "/api/scene", Some(VIEWER), None).await;
    assert_eq!(viewer["truth_visible"], true);
    assert!(truth_ids(&viewer).contains(&"mug_green$8".to_owned()));
}

#[tokio::test]
async fn the_web_app_is_cached_by_hash_and_compressed() {
    let dir = tempfile::tempdir().unwrap();
    let web = dir.path().join("dist");
    std::fs::create_dir_all(&web).unwrap();
    std::fs::write(web.join("index.html"), "<html>the app</html>").unwrap();
    let wasm = "reconcile-frontend-3f2a9c0d1e4b5a67_bg.wasm";
    std::fs::write(web.join(wasm), "0123456789".repeat(1000)).unwrap();
    std::fs::write(web.join("favicon.txt"), "plain").unwrap();
    let mut options = options(&dir.path().join("reconcile.db"), "kitchen.json", Tokens::default());
    options.web_dir = Some(web);
    let router = app(prepare(&options).unwrap());
    let get = |uri: &str, gzip: bool| {
        let mut request = Request::builder().uri(uri);
        if gzip {
            request = request.header(header::ACCEPT_ENCODING, "gzip");
        }
        router.clone().oneshot(request.body(Body::empty()).unwrap())
    };
    let response = get(&format!("/{wasm}"), true).await.unwrap();
    assert_eq!(response.status(), StatusCode::OK);
    assert_eq!(response.headers()[header::CACHE_CONTROL], "public, max-age=31536000, immutable");
    assert_eq!(response.headers()[header::CONTENT_TYPE], "application/wasm");
    assert_eq!(response.headers()[header::CONTENT_ENCODING], "gzip");
    let compressed = response.into_body().collect().await.unwrap().to_bytes();
    assert!(compressed.len() < 1000, "10 kB of repetition gzipped to {} bytes", compressed.len());
    for (uri, content_type) in [("/", "text/html"), ("/favicon.txt", "text/plain"), ("/some/route", "text/html")] {
        let response = get(uri, false).await.unwrap();
        assert_eq!(response.headers()[header::CACHE_CONTROL], "no-cache", "{uri}");
        assert!(response.headers()[header::CONTENT_TYPE].to_str().unwrap().starts_with(content_type), "{uri}");
    }
    // The API is compressed too; the event stream never is (it would hold events back).
    let response = get("/api/scene", true).await.unwrap();
    assert_eq!(response.headers()[header::CONTENT_ENCODING], "gzip");
    let response = get("/api/events", true).await.unwrap();
    assert_eq!(response.headers()[header::CONTENT_TYPE], "text/event-stream");
    assert!(response.headers().get(header::CONTENT_ENCODING).is_none());
}

#[test]
fn hashed_asset_names_are_recognised() {
    for (name, hashed) in [
        ("reconcile-frontend-3f2a9c0d1e4b5a67_bg.wasm", true),
        ("reconcile-frontend-3f2a9c0d1e4b5a67.js", true),
        ("style-9a8b7c6d5e4f3a21.css", true),
        ("index.html", false),
        ("reconcile-frontend_bg.wasm", false),
        ("my-picture.png", false),
        ("a-deadbeef.js", false),
    ] {
        assert_eq!(super::is_hashed_asset(name), hashed, "{name}");
    }
}

#[tokio::test]
async fn a_database_of_schema_version_1_is_migrated() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("old.db");
    {
        let connection = rusqlite::Connection::open(&db).unwrap();
        connection
            .execute_batch(
                "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
                 INSERT INTO meta VALUES ('schema_version', '1');
                 CREATE TABLE turns (id INTEGER PRIMARY KEY, kind TEXT NOT NULL, who TEXT NOT NULL, at TEXT NOT NULL,
                     query TEXT NOT NULL, rebuttal TEXT, explanation TEXT NOT NULL, recovery TEXT, change_id INTEGER);",
            )
            .unwrap();
    }
    let (state, _keep) = (prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap(), dir);
    let router = app(state);
    let body = json!({"query": "What about the apple?", "answers": ["(grasp red_apple$1)"]});
    assert_eq!(call(&router, "POST", "/api/explain", None, Some(body)).await.0, StatusCode::OK);
    let (_, history) = call(&router, "GET", "/api/history", None, None).await;
    assert_eq!(history["turns"][0]["answers"], json!(["(grasp red_apple$1)"]));
    let connection = rusqlite::Connection::open(&db).unwrap();
    let version: String =
        connection.query_row("SELECT value FROM meta WHERE key = 'schema_version'", [], |r| r.get(0)).unwrap();
    assert_eq!(version, "4");
    // The late answers' column is there: a turn reads back without `follows`.
    assert!(history["turns"][0].get("follows").is_none(), "{history}");
}

/// Without tokens only this machine's pages may talk to the server: a foreign `Host` (DNS
/// rebinding) or `Origin` changes nothing and reads nothing; with tokens the token decides.
#[tokio::test]
async fn without_tokens_a_foreign_host_or_origin_is_refused() {
    let request = |host: Option<&str>, origin: Option<&str>| {
        let mut request =
            Request::builder().method("POST").uri("/api/recover").header(header::CONTENT_TYPE, "application/json");
        if let Some(host) = host {
            request = request.header(header::HOST, host);
        }
        if let Some(origin) = origin {
            request = request.header(header::ORIGIN, origin);
        }
        request.body(Body::from(json!({"query": MICROWAVE_QUERY, "rebuttal": MICROWAVE_REBUTTAL}).to_string())).unwrap()
    };
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state.clone());
    for (host, origin) in [
        (Some("rebind.example:8080"), None),
        (Some("127.0.0.1.rebind.example"), None),
        (Some("127.0.0.1:8080"), Some("http://evil.example")),
        (Some("localhost:8080"), Some("null")),
    ] {
        let response = router.clone().oneshot(request(host, origin)).await.unwrap();
        assert_eq!(response.status(), StatusCode::FORBIDDEN, "{host:?} {origin:?}");
        let body = response.into_body().collect().await.unwrap().to_bytes();
        assert!(String::from_utf8_lossy(&body).contains("without tokens"), "{body:?}");
    }
    assert_eq!(state.live.snapshot().version, 0, "nothing was changed");
    let reads =
        Request::builder().uri("/api/world").header(header::HOST, "rebind.example").body(Body::empty()).unwrap();
    assert_eq!(router.clone().oneshot(reads).await.unwrap().status(), StatusCode::FORBIDDEN);
    for (host, origin) in [
        (Some("127.0.0.1:8080"), Some("http://127.0.0.1:8080")),
        (Some("localhost"), Some("http://localhost:8080")),
        (Some("[::1]:8080"), Some("http://[::1]:8080")),
        (None, None),
    ] {
        let response = router.clone().oneshot(request(host, origin)).await.unwrap();
        assert_eq!(response.status(), StatusCode::OK, "{host:?} {origin:?}");
    }
    // With tokens, a page elsewhere holding the operator's token is the operator's business.
    let (state, _dir) = kitchen(Tokens { operator: Some(OPERATOR.into()), viewer: Some(VIEWER.into()) });
    let mut remote = request(Some("robot.lab.example:8080"), Some("https://dashboard.lab.example"));
    remote.headers_mut().insert(header::AUTHORIZATION, format!("Bearer {OPERATOR}").parse().unwrap());
    assert_eq!(app(state).oneshot(remote).await.unwrap().status(), StatusCode::OK);
}

/// A conversation row that no longer reads back (a disk fault, a hand edit) is left out of the
/// history instead of making every `/api/history` answer 500; the model is untouched.
#[tokio::test]
async fn a_corrupted_conversation_row_is_left_out_of_the_history() {
    let (state, dir) = kitchen(Tokens::default());
    let router = app(state);
    for query in [MICROWAVE_QUERY, "Why can't you grasp the pineapple?"] {
        assert_eq!(
            call(&router, "POST", "/api/explain", None, Some(json!({ "query": query }))).await.0,
            StatusCode::OK
        );
    }
    let (_, history) = call(&router, "GET", "/api/history", None, None).await;
    assert_eq!(history["turns"].as_array().unwrap().len(), 2, "{history}");
    let connection = rusqlite::Connection::open(dir.path().join("reconcile.db")).unwrap();
    connection.busy_timeout(std::time::Duration::from_secs(5)).unwrap();
    let corrupted = connection.execute("UPDATE turns SET explanation = '{not json' WHERE id = 1", []).unwrap();
    assert_eq!(corrupted, 1);
    let (status, history) = call(&router, "GET", "/api/history", None, None).await;
    assert_eq!(status, StatusCode::OK, "{history}");
    let turns = history["turns"].as_array().unwrap();
    assert_eq!(turns.len(), 1, "{history}");
    assert_eq!(turns[0]["query"], "Why can't you grasp the pineapple?");
}

/// The kitchen as the robot sees it: `state` is the whole of its literals.
fn robot_sees(state: &AppState, open: bool, acknowledged: Option<u64>) -> RobotWorldMessage {
    let (from, to) = if open {
        ("(closed microwave$5)", "(open microwave$5)")
    } else {
        ("(open microwave$5)", "(closed microwave$5)")
    };
    let mut message = robot_world(state, &[from, to], &[to]);
    message.acknowledged_change = acknowledged;
    message
}

async fn rebut_microwave(router: &Router) -> i64 {
    let body = json!({"query": MICROWAVE_QUERY, "rebuttal": MICROWAVE_REBUTTAL});
    let (status, answer) = call(router, "POST", "/api/recover", None, Some(body)).await;
    assert_eq!(status, StatusCode::OK, "{answer}");
    assert_eq!(answer["recovery"]["accepted"], true, "{answer}");
    let (_, history) = call(router, "GET", "/api/history?limit=1", None, None).await;
    history["changes"][0]["id"].as_i64().unwrap()
}

fn microwave_open(state: &AppState) -> bool {
    let world = state.live.snapshot().world.clone();
    let open = world.state.contains(&"(open microwave$5)".to_owned());
    assert_ne!(open, world.state.contains(&"(closed microwave$5)".to_owned()), "{world:?}");
    open
}

/// The sequences of "corrections stay": a stale report leaves the person's correction standing,
/// a fresh contrary observation (the robot's value changed, or it acknowledged the change) is
/// adopted with the conflict recorded and announced, and an undo withdraws the correction.
#[tokio::test]
async fn corrections_stand_against_stale_reports_and_yield_to_fresh_ones_with_a_conflict() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state.clone());
    let mut events = state.live.subscribe();
    // The robot sees the microwave closed, as the scene has it: nothing changes.
    assert_eq!(state.live.adopt_robot_world(robot_sees(&state, false, None)).await.unwrap(), None);

    // The person corrects it; the robot's next report repeats what it saw before: stale.
    let correction = rebut_microwave(&router).await;
    assert!(microwave_open(&state));
    assert_eq!(state.live.corrections_in_force().await, 2);
    assert_eq!(state.live.adopt_robot_world(robot_sees(&state, false, None)).await.unwrap(), None);
    assert!(microwave_open(&state), "a stale report undid the correction");
    assert_eq!(state.live.snapshot().version, correction as u64);

    // The robot comes to see it open (it agrees), then sees it closed: a fresh observation.
    assert_eq!(state.live.adopt_robot_world(robot_sees(&state, true, None)).await.unwrap(), None);
    assert_eq!(state.live.corrections_in_force().await, 2, "agreeing is not acknowledging");
    let change = state.live.adopt_robot_world(robot_sees(&state, false, None)).await.unwrap().unwrap();
    assert!(!microwave_open(&state));
    assert_eq!(change.kind, reconcile_core::wire::ChangeKind::Robot);
    let conflicts: Vec<(&str, i64, bool, bool, &str)> = change
        .conflicts
        .iter()
        .map(|c| (c.subject.as_str(), c.correction, c.corrected, c.observed, c.evidence.as_str()))
        .collect();
    assert_eq!(
        conflicts,
        [
            ("(closed microwave$5)", correction, false, true, "changed"),
            ("(open microwave$5)", correction, true, false, "changed")
        ]
    );
    assert_eq!(state.live.corrections_in_force().await, 0);
    let announced = loop {
        if let Announcement::Conflict(conflict) = events.recv().await.unwrap() {
            break conflict;
        }
    };
    assert_eq!((announced.change, announced.conflicts.len()), (change.id, 2));
    // The history keeps it, and says so after a restart too (below, through the page).
    let (_, history) = call(&router, "GET", "/api/history", None, None).await;
    let last = history["changes"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(last["kind"], "robot");
    assert_eq!(last["conflicts"][0]["evidence"], "changed", "{last}");

    // Corrected again; the robot acknowledges that change and still sees it closed: fresh.
    let again = rebut_microwave(&router).await;
    assert!(microwave_open(&state));
    let change = state.live.adopt_robot_world(robot_sees(&state, false, Some(again as u64))).await.unwrap().unwrap();
    assert!(!microwave_open(&state));
    assert!(change.conflicts.iter().all(|c| c.evidence == "acknowledged" && c.correction == again), "{change:?}");

    // Corrected once more, then undone: the correction is withdrawn, and the robot's view, the
    // same stale report as before, is the model's again.
    rebut_microwave(&router).await;
    let (status, _) = call(&router, "POST", "/api/undo", None, None).await;
    assert_eq!(status, StatusCode::OK);
    assert!(!microwave_open(&state));
    assert_eq!(state.live.corrections_in_force().await, 0);
    let third = rebut_microwave(&router).await;
    assert_eq!(state.live.corrections_in_force().await, 2);
    let (status, undone) = call(&router, "POST", "/api/undo", None, None).await;
    assert_eq!((status, undone["undo"]["undoes"].as_i64()), (StatusCode::OK, Some(third)));
    assert_eq!(state.live.adopt_robot_world(robot_sees(&state, false, None)).await.unwrap(), None);
    let change = state.live.adopt_robot_world(robot_sees(&state, true, None)).await.unwrap().unwrap();
    assert!(change.conflicts.is_empty(), "{change:?}");
    assert!(microwave_open(&state));
}

/// The corrections in force are worked out again from the database after a restart: a stale
/// report after the restart leaves them standing.
#[tokio::test]
async fn corrections_stand_across_a_restart() {
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("reconcile.db");
    let first = prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap();
    rebut_microwave(&app(first.clone())).await;
    drop(first);
    let second = prepare(&options(&db, "kitchen.json", Tokens::default())).unwrap();
    assert_eq!(second.live.corrections_in_force().await, 2);
    assert_eq!(second.live.adopt_robot_world(robot_sees(&second, false, None)).await.unwrap(), None);
    assert!(microwave_open(&second));
}

/// `GET /api/history` in pages: the newest first, `next_cursor` to the older ones, each page
/// oldest first within; the whole states worked out from the deltas.
#[tokio::test]
async fn the_history_is_paged_from_the_newest_back() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state.clone());
    let initial = state.live.snapshot().world.state.clone();
    for round in 0..5 {
        state.live.adopt_robot_world(robot_sees(&state, round % 2 == 0, None)).await.unwrap().unwrap();
    }
    let (status, page) = call(&router, "GET", "/api/history?limit=2", None, None).await;
    assert_eq!(status, StatusCode::OK, "{page}");
    let ids = |page: &Value| {
        page["changes"].as_array().unwrap().iter().map(|c| c["id"].as_i64().unwrap()).collect::<Vec<_>>()
    };
    assert_eq!(ids(&page), [4, 5]);
    assert_eq!(page["model_version"], 5);
    assert_eq!(page["next_cursor"], 4);
    let (_, older) = call(&router, "GET", "/api/history?limit=2&before=4", None, None).await;
    assert_eq!(ids(&older), [2, 3]);
    let (_, oldest) = call(&router, "GET", "/api/history?limit=2&before=2", None, None).await;
    assert_eq!(ids(&oldest), [1]);
    assert_eq!(oldest["next_cursor"], Value::Null);
    // The first change began from the scene's state, and each ends where the next begins.
    let (_, all) = call(&router, "GET", "/api/history", None, None).await;
    let changes = all["changes"].as_array().unwrap();
    assert_eq!(changes.len(), 5);
    let set = |v: &Value| v.as_array().unwrap().iter().map(|l| l.as_str().unwrap().to_owned()).collect::<BTreeSet<_>>();
    assert_eq!(set(&changes[0]["state_before"]), initial.iter().cloned().collect());
    for pair in changes.windows(2) {
        assert_eq!(set(&pair[0]["state_after"]), set(&pair[1]["state_before"]));
    }
    assert_eq!(set(&changes[4]["state_after"]), state.live.snapshot().world.state.iter().cloned().collect());
    refused(call(&router, "GET", "/api/history?limit=0", None, None).await, StatusCode::BAD_REQUEST, "limit");
    refused(call(&router, "GET", "/api/history?before=soon", None, None).await, StatusCode::BAD_REQUEST, "history");
}

/// A browser that reconnects with `Last-Event-ID` (or `?after=N`) gets the changes it missed,
/// each with its model version as the event's id, before the live ones.
#[tokio::test]
async fn the_event_stream_resumes_where_the_browser_left_off() {
    let (state, _dir) = kitchen(Tokens::default());
    let router = app(state.clone());
    for round in 0..3 {
        state.live.adopt_robot_world(robot_sees(&state, round % 2 == 0, None)).await.unwrap().unwrap();
    }
    let request = Request::builder().uri("/api/events").header("last-event-id", "1").body(Body::empty()).unwrap();
    let response = router.clone().oneshot(request).await.unwrap();
    assert_eq!(response.status(), StatusCode::OK);
    let mut body = response.into_body();
    let mut text = String::new();
    while text.matches("event: change").count() < 2 {
        let frame = body.frame().await.unwrap().unwrap();
        if let Ok(data) = frame.into_data() {
            text.push_str(&String::from_utf8_lossy(&data));
        }
    }
    let ids: Vec<&str> = text.lines().filter_map(|l| l.strip_prefix("id: ")).collect();
    assert_eq!(ids, ["3", "2", "3"], "{text}");
    assert!(text.starts_with("event: robot_link"), "{text}");
    let worlds: Vec<Value> = text
        .lines()
        .filter_map(|l| l.strip_prefix("data: "))
        .map(|d| serde_json::from_str::<Value>(d).unwrap())
        .filter(|v| v["type"] == "change")
        .collect();
    assert_eq!(worlds[0]["change"]["id"], 2);
    assert!(state_set(&worlds[0]["world"]).contains("(closed microwave$5)"), "{}", worlds[0]);
    assert!(state_set(&worlds[1]["world"]).contains("(open microwave$5)"));
}
