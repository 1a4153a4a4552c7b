//! The ROS bridge against a real WebSocket server on loopback that speaks rosbridge v2,
//! scripted here: the server subscribes and advertises, adopts the world model the robot
//! publishes, keeps its camera frame, publishes a movement, and when the connection drops it
//! reconnects while answering from the last model it received. The person's corrections reach
//! the robot (`reconcile-change/1`) and stand against its stale reports.
#![expect(clippy::unwrap_used, clippy::expect_used, reason = "tests fail loudly")]

mod server_support;

use base64::Engine;
use futures_util::{SinkExt, StreamExt};
use serde_json::{Value, json};
use server_support::{Events, PATIENCE, Server, get, post, scene};
use tokio::net::TcpListener;
use tokio_tungstenite::WebSocketStream;
use tokio_tungstenite::tungstenite::Message;

const QUERY: &str = "Why won't you put the green mug in the microwave?";

type Robot = WebSocketStream<tokio::net::TcpStream>;

async fn accept(listener: &TcpListener) -> Robot {
    let (stream, _) = tokio::time::timeout(PATIENCE, listener.accept()).await.expect("no connection in time").unwrap();
    tokio_tungstenite::accept_async(stream).await.unwrap()
}

async fn receive(robot: &mut Robot) -> Value {
    loop {
        let message = tokio::time::timeout(PATIENCE, robot.next()).await.expect("no message in time").unwrap().unwrap();
        if let Message::Text(text) = message {
            return serde_json::from_str(text.as_str()).unwrap();
        }
    }
}

/// The three operations the server opens a connection with, in any order.
async fn expect_hello(robot: &mut Robot) {
    let mut hello = Vec::new();
    for _ in 0..3 {
        let message = receive(robot).await;
        hello.push((
            message["op"].as_str().unwrap().to_owned(),
            message["topic"].as_str().unwrap().to_owned(),
            message["type"].as_str().unwrap().to_owned(),
        ));
    }
    hello.sort();
    assert_eq!(
        hello,
        [
            ("advertise".into(), "/reconcile/base_move".into(), "geometry_msgs/Pose2D".into()),
            ("subscribe".into(), "/camera/image/compressed".into(), "sensor_msgs/CompressedImage".into()),
            ("subscribe".into(), "/reconcile/world_model".into(), "std_msgs/String".into()),
        ]
    );
}

/// The next message the server publishes on `topic` (other messages are skipped).
async fn receive_on(robot: &mut Robot, topic: &str) -> Value {
    receive_advertised(robot, topic, false).await
}

/// As [`receive_on`]; with `first`, the publish must follow the topic's advertisement.
async fn receive_advertised(robot: &mut Robot, topic: &str, first: bool) -> Value {
    let mut advertised = false;
    loop {
        let message = receive(robot).await;
        if message["topic"] != topic {
            continue;
        }
        match message["op"].as_str().unwrap() {
            "advertise" => {
                assert_eq!(message["type"], "std_msgs/String");
                advertised = true;
            }
            "publish" => {
                assert!(advertised || !first, "published on {topic} before advertising it");
                return message;
            }
            _ => {}
        }
    }
}

const CHANGE_TOPIC: &str = "/reconcile/change";
const WORLD_TOPIC: &str = "/reconcile/world_model";

/// The `reconcile-change/1` document of the server's next change message.
async fn next_change(robot: &mut Robot) -> Value {
    change_message(robot, false).await
}

/// The first change message of a connection, after the change topic's advertisement.
async fn first_change(robot: &mut Robot) -> Value {
    change_message(robot, true).await
}

async fn change_message(robot: &mut Robot, first: bool) -> Value {
    let message = receive_advertised(robot, CHANGE_TOPIC, first).await;
    let change: Value = serde_json::from_str(message["msg"]["data"].as_str().unwrap()).unwrap();
    assert_eq!(change["format"], "reconcile-change/1", "{change}");
    assert_eq!(change["world"]["format"], "reconcile-world/1", "{change}");
    change
}

async fn publish(robot: &mut Robot, topic: &str, msg: Value) {
    robot.send(Message::text(json!({"op": "publish", "topic": topic, "msg": msg}).to_string())).await.unwrap();
}

#[tokio::test]
async fn the_ros_bridge_adopts_the_robots_model_moves_it_and_survives_a_dropped_link() {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("ws://{}", listener.local_addr().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let server = Server::start(
        &[
            "--scene",
            scene.to_str().unwrap(),
            "--db",
            db.to_str().unwrap(),
            "--robot",
            "rosbridge",
            "--rosbridge-url",
            &url,
            "--rosbridge-max-backoff-ms",
            "100",
        ],
        &[],
    );
    let mut events = Events::open(&server.url("/api/events"), None).await;
    let mut robot = accept(&listener).await;
    expect_hello(&mut robot).await;
    loop {
        let status = events.until("robot_link").await;
        if status["status"]["connected"] == true {
            break;
        }
    }

    // The robot's world: the microwave is open, and it stands elsewhere.
    let (_, world) = get(&server.url("/api/world"), None).await;
    let state: Vec<Value> = world["state"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| if l == "(closed microwave$5)" { json!("(open microwave$5)") } else { l.clone() })
        .collect();
    let message = json!({"format": "reconcile-world/1", "instances": world["instances"], "state": state, "base": [0.5, 0.0, 10.0]});
    // The camera frame first: it is kept as it arrives, before the world model is adopted.
    let frame = b"\xff\xd8\xff\xe0 a tiny jpeg";
    let encoded = base64::engine::general_purpose::STANDARD.encode(frame);
    publish(&mut robot, "/camera/image/compressed", json!({"header": {}, "format": "jpeg", "data": encoded})).await;
    // The pages hear of the frame (and fetch it): a `robot` event with the frame counted.
    let announced = events.until("robot").await;
    assert_eq!(announced["robot"]["camera_frames"], 1, "{announced}");
    publish(&mut robot, "/reconcile/world_model", json!({"data": message.to_string()})).await;
    let change = events.until("change").await;
    assert_eq!(change["change"]["kind"], "robot");
    assert_eq!(change["change"]["who"], "robot");
    let ops: Vec<(String, String)> = change["change"]["state_changes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c["op"].as_str().unwrap().into(), c["literal"].as_str().unwrap().into()))
        .collect();
    assert_eq!(
        ops,
        [("del".to_owned(), "(closed microwave$5)".to_owned()), ("add".into(), "(open microwave$5)".into())]
    );
    // It said it stands elsewhere: the pages hear of the new base.
    let moved = events.until("robot").await;
    assert_eq!(moved["robot"]["base"], json!([0.5, 0.0, 10.0]), "{moved}");
    let (_, answer) = post(&server.url("/api/explain"), None, json!({"query": QUERY})).await;
    assert_eq!(answer["divergence"], "FD", "{answer}");

    let (_, report) = get(&server.url("/api/robot"), None).await;
    assert_eq!(report["camera_frames"], 1);
    assert_eq!(report["base"], json!([0.5, 0.0, 10.0]));
    let image = reqwest::get(server.url("/api/robot/camera")).await.unwrap();
    assert_eq!(image.headers()["content-type"], "image/jpeg");
    assert_eq!(image.bytes().await.unwrap().as_ref(), frame);

    // A suggested movement is published to the robot.
    let (status, _) = post(&server.url("/api/robot/move"), None, json!({"base_delta": [0.25, -0.1, 90.0]})).await;
    assert_eq!(status, 200);
    let movement = receive_on(&mut robot, "/reconcile/base_move").await;
    assert_eq!(movement["op"], "publish");
    assert_eq!(movement["topic"], "/reconcile/base_move");
    assert_eq!(movement["msg"]["x"], 0.25);
    assert_eq!(movement["msg"]["y"], -0.1);
    assert!((movement["msg"]["theta"].as_f64().unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-9);

    // The robot drops the link.
    drop(robot);
    let status = events.until("robot_link").await;
    assert_eq!(status["status"]["connected"], false);
    let (_, health) = get(&server.url("/healthz"), None).await;
    assert_eq!(health["status"], "ok");
    assert_eq!(health["robot_link"]["connected"], false);
    let detail = health["robot_link"]["detail"].as_str().unwrap();
    assert!(detail.contains("answering from the last model the robot sent"), "{detail}");
    assert!(health["robot_link"]["last_model_at"].is_string());
    // Meanwhile the server answers from the last model, and refuses to send movements.
    let (_, during) = get(&server.url("/api/world"), None).await;
    assert!(during["state"].as_array().unwrap().contains(&json!("(open microwave$5)")));
    let (_, answer) = post(&server.url("/api/explain"), None, json!({"query": QUERY})).await;
    assert_eq!(answer["divergence"], "FD");
    let (status, refusal) = post(&server.url("/api/robot/move"), None, json!({"base_delta": [0.1, 0.0, 0.0]})).await;
    assert_eq!(status, 503);
    assert!(refusal["error"].as_str().unwrap().contains("link is down"));

    // It reconnects and subscribes again.
    let mut robot = accept(&listener).await;
    expect_hello(&mut robot).await;
    loop {
        let status = events.until("robot_link").await;
        if status["status"]["connected"] == true {
            break;
        }
    }
    let (_, health) = get(&server.url("/healthz"), None).await;
    assert_eq!(health["robot_link"]["connected"], true);
    // The same model again is no new change; a different one is.
    publish(&mut robot, "/reconcile/world_model", json!({"data": message.to_string()})).await;
    let closed_drawer: Vec<Value> =
        state.iter().map(|l| if l == "(open drawer$4)" { json!("(closed drawer$4)") } else { l.clone() }).collect();
    let second = json!({"format": "reconcile-world/1", "instances": world["instances"], "state": closed_drawer});
    publish(&mut robot, "/reconcile/world_model", json!({"data": second.to_string()})).await;
    let change = events.until("change").await;
    assert_eq!(change["change"]["id"], 2);
    let (_, history) = get(&server.url("/api/history"), None).await;
    assert_eq!(history["changes"].as_array().unwrap().len(), 2);
}

fn has(world: &Value, literal: &str) -> bool {
    world["state"].as_array().unwrap().iter().any(|l| l == literal)
}

/// The robot's model with the microwave open or closed, standing at `x` (a new `base` each time,
/// so the `robot` event that follows says the server has taken the message in).
fn microwave_report(world: &Value, open: bool, x: f64, acknowledged: Option<u64>) -> Value {
    let state: Vec<Value> = world["state"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|l| *l != "(open microwave$5)" && *l != "(closed microwave$5)")
        .cloned()
        .chain([json!(if open { "(open microwave$5)" } else { "(closed microwave$5)" })])
        .collect();
    let mut report =
        json!({"format": "reconcile-world/1", "instances": world["instances"], "state": state, "base": [x, 0.0, 0.0]});
    if let Some(acknowledged) = acknowledged {
        report["acknowledged_change"] = json!(acknowledged);
    }
    json!({"data": report.to_string()})
}

/// Publishes a report and waits until the server has taken it in.
async fn report(robot: &mut Robot, events: &mut Events, message: Value) {
    publish(robot, WORLD_TOPIC, message).await;
    events.until("robot").await;
}

#[tokio::test]
async fn corrections_reach_the_robot_and_stand_until_it_reports_fresh_evidence() {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("ws://{}", listener.local_addr().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let args = [
        "--scene",
        scene.to_str().unwrap(),
        "--db",
        db.to_str().unwrap(),
        "--robot",
        "rosbridge",
        "--rosbridge-url",
        &url,
        "--rosbridge-max-backoff-ms",
        "100",
    ];
    let server = Server::start(&args, &[]);
    let mut events = Events::open(&server.url("/api/events"), None).await;
    let mut robot = accept(&listener).await;
    expect_hello(&mut robot).await;
    let (_, world) = get(&server.url("/api/world"), None).await;
    let rebut = json!({"query": QUERY, "rebuttal": "But the microwave is open!"});

    // The robot sees the microwave closed, as the scene has it: no change.
    report(&mut robot, &mut events, microwave_report(&world, false, 0.1, None)).await;
    // Corrected: the change and the model after it are published to the robot.
    let (status, _) = post(&server.url("/api/recover"), None, rebut.clone()).await;
    assert_eq!(status, 200);
    let change = first_change(&mut robot).await;
    assert_eq!(change["model_version"], 1);
    assert_eq!(change["change"]["kind"], "recovery");
    assert_eq!(change["change"]["rebuttal"], "But the microwave is open!");
    assert!(has(&change["world"], "(open microwave$5)"), "{change}");

    // A stale report (what it saw before) leaves the correction standing.
    report(&mut robot, &mut events, microwave_report(&world, false, 0.2, None)).await;
    let (_, now) = get(&server.url("/api/world"), None).await;
    assert!(has(&now, "(open microwave$5)"), "a stale report undid the correction: {now}");
    let (_, health) = get(&server.url("/healthz"), None).await;
    assert_eq!(health["model_version"], 1);

    // It comes to see it open, then closed: a fresh contrary observation, adopted as a conflict.
    report(&mut robot, &mut events, microwave_report(&world, true, 0.3, None)).await;
    publish(&mut robot, WORLD_TOPIC, microwave_report(&world, false, 0.4, None)).await;
    let change = events.until("change").await;
    assert_eq!(change["change"]["kind"], "robot");
    assert_eq!(change["change"]["conflicts"].as_array().unwrap().len(), 2, "{change}");
    let conflict = events.until("conflict").await;
    assert_eq!(conflict["type"], "conflict");
    assert_eq!(conflict["change"], 2);
    assert_eq!(conflict["conflicts"][0]["correction"], 1);
    assert_eq!(conflict["conflicts"][0]["evidence"], "changed");
    let published = next_change(&mut robot).await;
    assert_eq!((published["model_version"].as_u64(), &published["change"]["kind"]), (Some(2), &json!("robot")));
    assert!(has(&published["world"], "(closed microwave$5)"));

    // Corrected again; the robot applies the change, acknowledges it and still sees it closed.
    post(&server.url("/api/recover"), None, rebut.clone()).await;
    assert_eq!(next_change(&mut robot).await["model_version"], 3);
    assert_eq!(events.until("change").await["model_version"], 3);
    publish(&mut robot, WORLD_TOPIC, microwave_report(&world, false, 0.5, Some(3))).await;
    let change = events.until("change").await;
    assert_eq!(change["change"]["conflicts"][0]["evidence"], "acknowledged", "{change}");
    assert_eq!(next_change(&mut robot).await["model_version"], 4);

    // Corrected and undone: both reach the robot, and the undo withdraws the correction.
    post(&server.url("/api/recover"), None, rebut).await;
    assert_eq!(next_change(&mut robot).await["model_version"], 5);
    let (status, _) = post(&server.url("/api/undo"), None, json!({})).await;
    assert_eq!(status, 200);
    let undo = next_change(&mut robot).await;
    assert_eq!((undo["change"]["kind"].as_str(), undo["change"]["undoes"].as_i64()), (Some("undo"), Some(5)));
    assert!(has(&undo["world"], "(closed microwave$5)"));
    assert_eq!(events.until("change").await["model_version"], 5);
    assert_eq!(events.until("change").await["model_version"], 6);
    report(&mut robot, &mut events, microwave_report(&world, false, 0.6, None)).await;
    publish(&mut robot, WORLD_TOPIC, microwave_report(&world, true, 0.7, None)).await;
    let change = events.until("change").await;
    assert_eq!(change["change"]["id"], 7);
    assert!(change["change"].get("conflicts").is_none(), "{change}");

    // The history holds the conflicts; the robot, reconnecting, is told the model first.
    let (_, history) = get(&server.url("/api/history"), None).await;
    let kinds: Vec<&str> = history["changes"].as_array().unwrap().iter().map(|c| c["kind"].as_str().unwrap()).collect();
    assert_eq!(kinds, ["recovery", "robot", "recovery", "robot", "recovery", "undo", "robot"]);
    assert_eq!(history["changes"][1]["conflicts"][1]["subject"], "(open microwave$5)");
    drop(robot);
    let mut robot = accept(&listener).await;
    expect_hello(&mut robot).await;
    let latest = first_change(&mut robot).await;
    assert_eq!(latest["model_version"], 7);
}

/// A language-model server on loopback that holds its first request until the test lets it go,
/// then answers 500 to it and to every later one (so the embedded matcher answers: the point is
/// the timing, not the answer). It says on `asked` when the first request arrives.
async fn held_model_server() -> (String, tokio::sync::mpsc::UnboundedReceiver<()>, tokio::sync::oneshot::Sender<()>) {
    use std::sync::{Arc, Mutex};
    let (asked_tx, asked) = tokio::sync::mpsc::unbounded_channel();
    let (release, released) = tokio::sync::oneshot::channel::<()>();
    let held = Arc::new(Mutex::new(Some(released)));
    let app = axum::Router::new().route(
        "/v1/chat/completions",
        axum::routing::post(move || {
            let (held, asked) = (Arc::clone(&held), asked_tx.clone());
            async move {
                let first = held.lock().unwrap().take();
                if let Some(released) = first {
                    let _ = asked.send(());
                    let _ = released.await;
                }
                (axum::http::StatusCode::INTERNAL_SERVER_ERROR, "scripted failure")
            }
        }),
    );
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("http://{}/v1", listener.local_addr().unwrap());
    tokio::spawn(async move { axum::serve(listener, app).await.unwrap() });
    (url, asked, release)
}

/// A recovery does not hold the writers' lock while the language model thinks: the robot's
/// change commits meanwhile, and the recovery, computed on a model that is gone, is computed
/// again on the new one before it commits.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_recovery_waits_for_the_model_without_holding_the_robot_back() {
    let (llm_url, mut asked, release) = held_model_server().await;
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("ws://{}", listener.local_addr().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let db = dir.path().join("r.db");
    let scene = scene("kitchen.json");
    let args = [
        "--scene",
        scene.to_str().unwrap(),
        "--db",
        db.to_str().unwrap(),
        "--robot",
        "rosbridge",
        "--rosbridge-url",
        &url,
        "--oracle",
        "llm",
    ];
    let env = [
        ("RECONCILE_LLM_URL", llm_url.as_str()),
        ("RECONCILE_LLM_DEADLINE_S", "120"),
        ("RECONCILE_LLM_TIMEOUT_S", "120"),
    ];
    let server = Server::start(&args, &env);
    let mut events = Events::open(&server.url("/api/events"), None).await;
    let mut robot = accept(&listener).await;
    expect_hello(&mut robot).await;
    let (_, world) = get(&server.url("/api/world"), None).await;

    let recover_url = server.url("/api/recover");
    let recovery = tokio::spawn(async move {
        post(&recover_url, None, json!({"query": QUERY, "rebuttal": "But the microwave is open!"})).await
    });
    asked.recv().await.expect("the model was not asked");
    // While the model thinks, the robot's report (the drawer closed) is adopted.
    let drawer_closed: Vec<Value> = world["state"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| if l == "(open drawer$4)" { json!("(closed drawer$4)") } else { l.clone() })
        .collect();
    let report = json!({"format": "reconcile-world/1", "instances": world["instances"], "state": drawer_closed});
    publish(&mut robot, WORLD_TOPIC, json!({"data": report.to_string()})).await;
    let change = events.until("change").await;
    assert_eq!((change["change"]["id"].as_i64(), change["change"]["kind"].as_str()), (Some(1), Some("robot")));
    release.send(()).unwrap();

    let (status, answer) = recovery.await.unwrap();
    assert_eq!(status, 200, "{answer}");
    assert_eq!(answer["recovery"]["accepted"], true, "{answer}");
    let change = events.until("change").await;
    assert_eq!(change["change"]["id"], 2);
    assert_eq!(change["change"]["kind"], "recovery");
    // Computed on the robot's model: the drawer it closed stays closed.
    assert!(has(&change["world"], "(closed drawer$4)") && has(&change["world"], "(open microwave$5)"), "{change}");
    let log = server.log.lock().unwrap().join("\n");
    assert!(log.contains("the model changed during a recovery; computing it again"), "{log}");
}
