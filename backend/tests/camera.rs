//! Recovery asks the camera: with a recorded JPEG, a scripted vision model (a chat-completions
//! server on loopback) and a scripted rosbridge robot that sends the frame, the server's recovery
//! of a missed object (`D_SO`) asks the model where the object is in the picture, and, without a
//! twin, adds it where the answer puts it, marked as seen by the camera. Every bad answer
//! (nonsense, a box outside the picture, an id it was not asked for) leaves today's direct add,
//! answered by the embedded matcher with the reason. `recover --camera-frame` does the same.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

#[path = "llm/scripted.rs"]
mod scripted;
#[path = "server_support/mod.rs"]
mod server_support;

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use base64::Engine;
use futures_util::{SinkExt, StreamExt};
use scripted::{Reply, ScriptedServer, person_text, question};
use serde_json::{Value, json};
use server_support::{Events, PATIENCE, Server, get, post};
use tokio::net::TcpListener;
use tokio_tungstenite::tungstenite::Message;

const QUERY: &str = "Why can you not grasp the purple mug?";
const REBUTTAL: &str = "but it is right there, look at the picture";

fn assets() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets")
}

/// The recorded camera frame.
fn jpeg() -> Vec<u8> {
    std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/camera-frame.jpg")).unwrap()
}

/// The kitchen without its digital twin, as a robot without twin truth has it, in `dir`.
fn kitchen_without_twin(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(assets().join("scenes/kitchen.json")).unwrap();
    let mut scene: Value = serde_json::from_str(&text).unwrap();
    scene.as_object_mut().unwrap().remove("twin");
    std::fs::copy(assets().join("scenes/kitchen.pddl"), dir.join("kitchen.pddl")).unwrap();
    let path = dir.join("kitchen.json");
    std::fs::write(&path, scene.to_string()).unwrap();
    path
}

/// What the scripted vision model answers to the camera question.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Vision {
    /// The lilac mug on the right, a little way off.
    Found,
    /// Text that is no JSON.
    Nonsense,
    /// A bounding box beyond the picture's right edge.
    OutsideThePicture,
    /// A well-formed answer with an instance id the question did not ask for.
    UnaskedId,
}

/// A model that reads the purple-mug turn correctly and answers the camera question as `vision`.
fn vision_model(body: &Value, vision: Vision) -> Reply {
    let found = json!({"reasoning": "A lilac mug stands on the right, on the table.", "visible": true,
                       "horizontal": "right", "distance": "middle", "bbox": [0.7, 0.3, 0.9, 0.6]});
    match question(body) {
        "explanation_reading" if person_text(body) == QUERY => Reply::json(json!({
            "reasoning": "grasp is grasp; purple is closest to lilac, so the lilac mug.",
            "action": "grasp", "skills": ["grasp"],
            "objects": [{"text": "purple mug", "role": null, "classes": ["mug_lilac"]}]
        })),
        "rebuttal_reading" => {
            Reply::json(json!({"reasoning": "The person says it is there.", "claims": [], "objects": []}))
        }
        "image_location" => match vision {
            Vision::Found => Reply::json(found),
            Vision::Nonsense => Reply::Content("It is probably somewhere on the table.".into()),
            Vision::OutsideThePicture => {
                let mut answer = found;
                answer["bbox"] = json!([1.2, 0.3, 1.6, 0.6]);
                Reply::json(answer)
            }
            Vision::UnaskedId => {
                let mut answer = found;
                answer["instance"] = json!("mug_lilac$99");
                Reply::json(answer)
            }
        },
        _ => Reply::Status(400, "unknown question".into()),
    }
}

/// The camera question's image, as the request sent it.
fn sent_image(server: &ScriptedServer) -> Option<String> {
    let requests = server.requests();
    let asked = requests.iter().rev().find(|r| question(&r.body) == "image_location")?;
    let parts = asked.body["messages"][1]["content"].as_array()?;
    parts.iter().find_map(|p| p["image_url"]["url"].as_str().map(str::to_owned))
}

/// Where the answer `Found` puts the mug, seen from `base` with the default camera (69 degrees
/// across, 1.2 m high): 1.8 m away, 0.3 of the picture right of its middle, at table height.
fn found_at(base: [f64; 3]) -> [f64; 3] {
    let yaw = (base[2] - 0.3 * 69.0).to_radians();
    [base[0] + 1.8 * yaw.cos(), base[1] + 1.8 * yaw.sin(), 0.84]
}

fn close(got: &Value, want: [f64; 3]) -> bool {
    let got: [f64; 3] = serde_json::from_value(got.clone()).unwrap();
    got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-3)
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_server_asks_the_camera_frame_the_robot_sent() {
    let vision = Arc::new(Mutex::new(Vision::Found));
    let model = {
        let vision = Arc::clone(&vision);
        ScriptedServer::start(move |body, _| vision_model(body, *vision.lock().unwrap()))
    };
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let url = format!("ws://{}", listener.local_addr().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let scene = kitchen_without_twin(dir.path());
    let db = dir.path().join("r.db");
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
    let llm_url = model.base_url();
    let env = [
        ("RECONCILE_LLM_URL", llm_url.as_str()),
        ("RECONCILE_LLM_DEADLINE_S", "60"),
        ("RECONCILE_LLM_TIMEOUT_S", "30"),
    ];
    let server = Server::start(&args, &env);
    let mut events = Events::open(&server.url("/api/events"), None).await;

    // The scripted robot: it says where it stands, then sends its camera frame.
    let (stream, _) = tokio::time::timeout(PATIENCE, listener.accept()).await.expect("no connection").unwrap();
    let mut robot = tokio_tungstenite::accept_async(stream).await.unwrap();
    let (_, world) = get(&server.url("/api/world"), None).await;
    let base = [1.0, 2.0, 90.0];
    let report =
        json!({"format": "reconcile-world/1", "instances": world["instances"], "state": world["state"], "base": base});
    let publish =
        |topic: &str, msg: Value| Message::text(json!({"op": "publish", "topic": topic, "msg": msg}).to_string());
    robot.send(publish("/reconcile/world_model", json!({"data": report.to_string()}))).await.unwrap();
    loop {
        let event = events.until("robot").await;
        if event["robot"]["base"] == json!(base) {
            break;
        }
    }
    let encoded = base64::engine::general_purpose::STANDARD.encode(jpeg());
    robot
        .send(publish("/camera/image/compressed", json!({"header": {}, "format": "jpeg", "data": encoded})))
        .await
        .unwrap();
    loop {
        let event = events.until("robot").await;
        if event["robot"]["camera_frames"] == 1 {
            break;
        }
    }
    // The server's messages to the robot are read (and dropped) meanwhile.
    tokio::spawn(async move { while let Some(Ok(_)) = robot.next().await {} });

    let recover_url = server.url("/api/recover");
    let recover = || post(&recover_url, None, json!({"query": QUERY, "rebuttal": REBUTTAL}));
    // Bad answers: the embedded matcher's direct add, with the reason; then undone.
    for (bad, reason) in [
        (Vision::Nonsense, "not JSON"),
        (Vision::OutsideThePicture, "the answer's bounding box is not a box inside the image"),
        (Vision::UnaskedId, "the answer's JSON did not fit the schema"),
    ] {
        *vision.lock().unwrap() = bad;
        let (status, answer) = recover().await;
        assert_eq!(status, 200, "{answer}");
        let explanation = &answer["explanation"];
        assert_eq!(explanation["degraded"], true, "{bad:?}: {answer}");
        assert_eq!(explanation["oracle"], "lexical", "{bad:?}: {answer}");
        let why = explanation["degraded_reason"].as_str().unwrap();
        assert!(why.contains(reason), "{bad:?}: {why}");
        let recovery = &answer["recovery"];
        assert_eq!(recovery["accepted"], true, "{answer}");
        assert_eq!(recovery["added_instances"], json!(["mug_lilac$8"]));
        let said = recovery["explanation"].as_str().unwrap();
        assert!(said.starts_with("I have no digital twin to check where to look from"), "{bad:?}: {said}");
        let (_, scene) = get(&server.url("/api/scene"), None).await;
        let added = scene["scene"]["world_model"]["instances"].as_array().unwrap().last().unwrap().clone();
        assert_eq!(added["id"], "mug_lilac$8");
        assert!(added.get("source").is_none(), "{added}");
        let (status, _) = post(&server.url("/api/undo"), None, json!({})).await;
        assert_eq!(status, 200);
    }
    assert_eq!(sent_image(&model).unwrap(), format!("data:image/jpeg;base64,{encoded}"));

    // A good answer: the mug is added where the picture shows it, seen by the camera.
    *vision.lock().unwrap() = Vision::Found;
    let (status, answer) = recover().await;
    assert_eq!(status, 200, "{answer}");
    assert_eq!(answer["explanation"]["degraded"], false, "{answer}");
    assert_eq!(answer["explanation"]["oracle"], "llm");
    let recovery = &answer["recovery"];
    assert_eq!(recovery["accepted"], true, "{answer}");
    assert_eq!(recovery["added_instances"], json!(["mug_lilac$8"]));
    let said = recovery["explanation"].as_str().unwrap();
    assert!(
        said.starts_with(
            "I looked at my camera picture and found the lilac mug on the right of the picture, a little way off"
        ),
        "{said}"
    );
    assert!(said.ends_with("Now I can grasp the lilac mug."), "{said}");
    let (_, scene) = get(&server.url("/api/scene"), None).await;
    let added = scene["scene"]["world_model"]["instances"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(added["id"], "mug_lilac$8");
    assert_eq!(added["source"], "camera", "{added}");
    assert!(close(&added["position"], found_at(base)), "{added}");
    let (_, history) = get(&server.url("/api/history"), None).await;
    let last = &history["changes"][0];
    assert_eq!(last["kind"], "recovery", "{history}");
}

/// `reconcile` on the command line, from the assets folder, with the model at `server`.
fn reconcile(server: &ScriptedServer, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_reconcile"))
        .args(args)
        .current_dir(assets())
        .env("RECONCILE_LLM_URL", server.base_url())
        .env_remove("RECONCILE_LLM_API_KEY")
        .env_remove("RECONCILE_LLM_TIMEOUT_S")
        .env_remove("RECONCILE_LLM_DEADLINE_S")
        .env_remove("RECONCILE_LLM_SEED")
        .output()
        .unwrap()
}

#[test]
fn recover_takes_a_camera_frame_file() {
    let model = ScriptedServer::start(|body, _| vision_model(body, Vision::Found));
    let dir = tempfile::tempdir().unwrap();
    let scene = kitchen_without_twin(dir.path());
    let after = dir.path().join("after.json");
    let frame = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/camera-frame.jpg");
    let args = [
        "recover",
        "--scene",
        scene.to_str().unwrap(),
        "--query",
        QUERY,
        "--rebuttal",
        REBUTTAL,
        "--camera-frame",
        frame.to_str().unwrap(),
        "--scene-out",
        after.to_str().unwrap(),
        "--format",
        "json",
    ];
    let out = reconcile(&model, &args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["explanation"]["degraded"], false, "{report}");
    let said = report["recovery"]["explanation"].as_str().unwrap();
    assert!(said.starts_with("I looked at my camera picture and found the lilac mug"), "{said}");
    let written: Value = serde_json::from_str(&std::fs::read_to_string(&after).unwrap()).unwrap();
    let added = written["world_model"]["instances"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(added["source"], "camera", "{added}");
    // The CLI knows no base pose: the position is in the robot's own frame.
    assert!(close(&added["position"], found_at([0.0, 0.0, 0.0])), "{added}");
    assert_eq!(
        sent_image(&model).unwrap(),
        format!("data:image/jpeg;base64,{}", base64::engine::general_purpose::STANDARD.encode(jpeg()))
    );

    // A file that is no JPEG is bad input.
    let png = dir.path().join("frame.png");
    std::fs::write(&png, b"\x89PNG\r\n\x1a\n").unwrap();
    let mut bad = args;
    bad[8] = png.to_str().unwrap();
    let out = reconcile(&model, &bad);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("the camera frame is not a JPEG image"), "{stderr}");
}
