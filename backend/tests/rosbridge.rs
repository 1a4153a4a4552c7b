//! The ROS bridge against a real WebSocket server on loopback that speaks rosbridge v2,
//! scripted here: the server subscribes and advertises, adopts the world model the robot
//! publishes, keeps its camera frame, publishes a movement, and when the connection drops it
//! reconnects while answering from the last model it received.
#![allow(clippy::unwrap_used, clippy::expect_used, reason = "tests fail loudly")]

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
    let movement = receive(&mut robot).await;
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
