//! A ROS robot over the rosbridge v2 protocol (JSON over WebSocket), with the three operations
//! the server needs: `subscribe`, `advertise` and `publish`.
//!
//! Topics (names configurable):
//! - world model, subscribed: `std_msgs/String` whose `data` is the JSON of
//!   [`RobotWorldMessage`] (`{"format": "reconcile-world/1", "instances": [{"id", "class"}],
//!   "state": ["(literal)", ...], "base": [x, y, yaw_degrees]}`, `base` optional);
//! - camera, subscribed: `sensor_msgs/CompressedImage` (`format`, `data` base64 as rosbridge
//!   sends `uint8[]`); the latest frame is kept;
//! - movement, advertised and published: `geometry_msgs/Pose2D` holding the suggested base
//!   movement in the robot's frame, `x` forward and `y` left in metres, `theta` counter-clockwise
//!   in radians;
//! - changes, advertised and published: `std_msgs/String` whose `data` is the JSON of
//!   [`RobotChangeMessage`] (`reconcile-change/1`: the change and the whole world model after
//!   it), after every accepted change and undo. The topic is advertised on a connection just
//!   before its first change message; on every (re)connection the latest message is sent again
//!   (at start, the model as the database left it, when it holds changes), so a robot that was
//!   offline catches up with the model.
//!
//! A dropped link is retried with exponential backoff (doubling, capped); meanwhile the server
//! answers from the last model it received and says so in the link's status.

use super::{CameraFrame, LinkError, LinkUpdate, RobotLink};
use base64::Engine;
use futures_util::{SinkExt, StreamExt};
use reconcile_core::wire::{ROBOT_WORLD_FORMAT, RobotChangeMessage, RobotLinkStatus, RobotReport, RobotWorldMessage};
use serde_json::{Value, json};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use tokio::sync::mpsc::{self, UnboundedReceiver, UnboundedSender};
use tokio_tungstenite::tungstenite::Message;

/// Where the robot is and what to exchange with it.
#[derive(Debug, Clone)]
pub struct RosbridgeConfig {
    /// `ws://host:9090`
    pub url: String,
    pub world_topic: String,
    pub camera_topic: String,
    pub move_topic: String,
    pub change_topic: String,
    /// The first wait before reconnecting; it doubles after each failed try.
    pub initial_backoff: Duration,
    pub max_backoff: Duration,
}

impl RosbridgeConfig {
    pub fn new(url: impl Into<String>) -> RosbridgeConfig {
        RosbridgeConfig {
            url: url.into(),
            world_topic: "/reconcile/world_model".into(),
            camera_topic: "/camera/image/compressed".into(),
            move_topic: "/reconcile/base_move".into(),
            change_topic: "/reconcile/change".into(),
            initial_backoff: Duration::from_millis(250),
            max_backoff: Duration::from_secs(10),
        }
    }
}

/// The state shared between the link's task and the server.
#[derive(Debug)]
struct Shared {
    connected: AtomicBool,
    status: Mutex<RobotLinkStatus>,
    base: Mutex<Option<[f64; 3]>>,
    camera: Mutex<Option<CameraFrame>>,
    frames: AtomicU64,
    /// When a camera frame was last announced to the pages (a `robot` event).
    frame_announced: Mutex<Option<Instant>>,
    /// An announcement of the newest frame is scheduled.
    frame_pending: AtomicBool,
    /// The latest change message (rosbridge `publish` JSON), sent again on every connection.
    latest_change: Mutex<Option<String>>,
}

/// A camera frame is announced (a `robot` event, on which pages fetch the picture) at most this
/// often: a frame sooner than that after the last announcement is announced when the interval
/// ends, with whatever frame is newest then.
const FRAME_EVENT_INTERVAL: Duration = Duration::from_millis(500);

impl Shared {
    fn report(&self) -> RobotReport {
        RobotReport {
            link: lock(&self.status).clone(),
            base: *lock(&self.base),
            visible: Vec::new(),
            camera_frames: self.frames.load(Ordering::Relaxed),
        }
    }

    /// A frame arrived: announce it now, or when the interval since the last announcement ends.
    fn frame_arrived(self: &Arc<Self>, updates: &UnboundedSender<LinkUpdate>) {
        let now = Instant::now();
        let mut last = lock(&self.frame_announced);
        match *last {
            Some(at) if now.duration_since(at) < FRAME_EVENT_INTERVAL => {
                if !self.frame_pending.swap(true, Ordering::AcqRel) {
                    let wait = FRAME_EVENT_INTERVAL - now.duration_since(at);
                    let (shared, updates) = (Arc::clone(self), updates.clone());
                    tokio::spawn(async move {
                        tokio::time::sleep(wait).await;
                        *lock(&shared.frame_announced) = Some(Instant::now());
                        shared.frame_pending.store(false, Ordering::Release);
                        let _ = updates.send(LinkUpdate::Robot(shared.report()));
                    });
                }
            }
            _ => {
                *last = Some(now);
                drop(last);
                let _ = updates.send(LinkUpdate::Robot(self.report()));
            }
        }
    }
}

fn lock<T>(mutex: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    match mutex.lock() {
        Ok(guard) => guard,
        Err(poisoned) => poisoned.into_inner(),
    }
}

/// A message for the robot, queued for the connection.
#[derive(Debug)]
enum Outgoing {
    /// A movement (`publish` on the movement topic).
    Move(String),
    /// A change message (`publish` on the change topic, advertised first on each connection).
    Change(String),
}

/// The link; its task runs until the server stops.
#[derive(Debug)]
pub struct RosbridgeLink {
    shared: Arc<Shared>,
    outgoing: UnboundedSender<Outgoing>,
    move_topic: String,
    change_topic: String,
}

impl RosbridgeLink {
    /// Starts connecting in the background (on the current tokio runtime).
    pub fn start(config: RosbridgeConfig, updates: UnboundedSender<LinkUpdate>) -> RosbridgeLink {
        let shared = Arc::new(Shared {
            connected: AtomicBool::new(false),
            status: Mutex::new(RobotLinkStatus {
                kind: "rosbridge".into(),
                connected: false,
                detail: format!("connecting to {}", config.url),
                last_model_at: None,
            }),
            base: Mutex::new(None),
            camera: Mutex::new(None),
            frames: AtomicU64::new(0),
            frame_announced: Mutex::new(None),
            frame_pending: AtomicBool::new(false),
            latest_change: Mutex::new(None),
        });
        let (outgoing, outgoing_queue) = mpsc::unbounded_channel();
        let (move_topic, change_topic) = (config.move_topic.clone(), config.change_topic.clone());
        tokio::spawn(run(config, Arc::clone(&shared), updates, outgoing_queue));
        RosbridgeLink { shared, outgoing, move_topic, change_topic }
    }
}

impl RobotLink for RosbridgeLink {
    fn status(&self) -> RobotLinkStatus {
        lock(&self.shared.status).clone()
    }

    fn report(&self) -> RobotReport {
        self.shared.report()
    }

    fn move_base(&self, [dx, dy, dyaw_deg]: [f64; 3]) -> Result<RobotReport, LinkError> {
        super::check_movement([dx, dy, dyaw_deg])?;
        if !self.shared.connected.load(Ordering::Acquire) {
            return Err(LinkError::Disconnected);
        }
        let message = json!({
            "op": "publish",
            "topic": self.move_topic,
            "msg": {"x": dx, "y": dy, "theta": dyaw_deg.to_radians()},
        });
        self.outgoing.send(Outgoing::Move(message.to_string())).map_err(|_| LinkError::Disconnected)?;
        Ok(self.report())
    }

    fn camera_frame(&self) -> Option<CameraFrame> {
        lock(&self.shared.camera).clone()
    }

    fn publish_change(&self, message: &RobotChangeMessage) {
        let data = serde_json::to_string(message).unwrap_or_default();
        let publish = json!({"op": "publish", "topic": self.change_topic, "msg": {"data": data}}).to_string();
        *lock(&self.shared.latest_change) = Some(publish.clone());
        // While the link is down the message waits in `latest_change` for the next connection.
        if self.shared.connected.load(Ordering::Acquire) {
            let _ = self.outgoing.send(Outgoing::Change(publish));
        }
    }
}

fn set_status(shared: &Shared, updates: &UnboundedSender<LinkUpdate>, connected: bool, detail: String) {
    shared.connected.store(connected, Ordering::Release);
    let status = {
        let mut status = lock(&shared.status);
        status.connected = connected;
        status.detail = detail;
        status.clone()
    };
    tracing::info!(connected, detail = %status.detail, "robot link");
    let _ = updates.send(LinkUpdate::Status(status));
}

/// Connects, exchanges messages until the connection drops, and tries again with backoff.
async fn run(
    config: RosbridgeConfig,
    shared: Arc<Shared>,
    updates: UnboundedSender<LinkUpdate>,
    mut outgoing: UnboundedReceiver<Outgoing>,
) {
    let mut backoff = config.initial_backoff;
    loop {
        let reason = match tokio_tungstenite::connect_async(config.url.as_str()).await {
            Ok((socket, _)) => {
                backoff = config.initial_backoff;
                // Movements asked for while the link was down were refused; nothing stale is sent.
                while outgoing.try_recv().is_ok() {}
                set_status(&shared, &updates, true, format!("connected to {}", config.url));
                session(&config, &shared, &updates, &mut outgoing, socket).await
            }
            Err(e) => format!("cannot connect to {}: {e}", config.url),
        };
        if updates.is_closed() {
            return;
        }
        let last = if lock(&shared.status).last_model_at.is_some() {
            "answering from the last model the robot sent"
        } else {
            "answering from the scene's model (the robot has sent none yet)"
        };
        set_status(&shared, &updates, false, format!("{reason}; reconnecting in {} ms; {last}", backoff.as_millis()));
        tokio::time::sleep(backoff).await;
        backoff = (backoff * 2).min(config.max_backoff);
    }
}

type Socket = tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

/// One connection: subscribe and advertise, then forward both ways. Answers why it ended.
async fn session(
    config: &RosbridgeConfig,
    shared: &Arc<Shared>,
    updates: &UnboundedSender<LinkUpdate>,
    outgoing: &mut UnboundedReceiver<Outgoing>,
    socket: Socket,
) -> String {
    let (mut sink, mut stream) = socket.split();
    let hello = [
        json!({"op": "subscribe", "id": "reconcile-world", "topic": config.world_topic, "type": "std_msgs/String"}),
        json!({"op": "subscribe", "id": "reconcile-camera", "topic": config.camera_topic,
               "type": "sensor_msgs/CompressedImage", "throttle_rate": 200, "queue_length": 1}),
        json!({"op": "advertise", "id": "reconcile-move", "topic": config.move_topic, "type": "geometry_msgs/Pose2D"}),
    ];
    let mut opening: Vec<String> = hello.iter().map(Value::to_string).collect();
    let advertise_change =
        json!({"op": "advertise", "id": "reconcile-change", "topic": config.change_topic, "type": "std_msgs/String"})
            .to_string();
    let mut change_advertised = false;
    // The robot learns the model as it is now, whatever it missed while the link was down.
    if let Some(latest) = lock(&shared.latest_change).clone() {
        opening.extend([advertise_change.clone(), latest]);
        change_advertised = true;
    }
    for message in opening {
        if let Err(e) = sink.send(Message::text(message)).await {
            return format!("the connection failed: {e}");
        }
    }
    loop {
        tokio::select! {
            incoming = stream.next() => match incoming {
                Some(Ok(Message::Text(text))) => receive(config, shared, updates, text.as_str()),
                Some(Ok(Message::Close(_))) | None => return "the robot closed the connection".into(),
                Some(Ok(_)) => {}
                Some(Err(e)) => return format!("the connection failed: {e}"),
            },
            Some(message) = outgoing.recv() => {
                let mut messages = Vec::with_capacity(2);
                match message {
                    Outgoing::Move(text) => messages.push(text),
                    Outgoing::Change(text) => {
                        if !std::mem::replace(&mut change_advertised, true) {
                            messages.push(advertise_change.clone());
                        }
                        messages.push(text);
                    }
                }
                for text in messages {
                    if let Err(e) = sink.send(Message::text(text)).await {
                        return format!("the connection failed: {e}");
                    }
                }
            }
        }
    }
}

/// Handles one rosbridge message from the robot.
fn receive(config: &RosbridgeConfig, shared: &Arc<Shared>, updates: &UnboundedSender<LinkUpdate>, text: &str) {
    let Ok(message) = serde_json::from_str::<Value>(text) else {
        tracing::warn!("the robot sent something that is not JSON; ignored");
        return;
    };
    if message["op"] != "publish" {
        return;
    }
    let topic = message["topic"].as_str().unwrap_or_default();
    if topic == config.world_topic {
        let Some(data) = message["msg"]["data"].as_str() else {
            tracing::warn!(topic, "a world-model message without a string `data`; ignored");
            return;
        };
        match serde_json::from_str::<RobotWorldMessage>(data) {
            Ok(world) if world.format == ROBOT_WORLD_FORMAT => {
                lock(&shared.status).last_model_at = Some(super::super::store::now_rfc3339());
                let moved = world.base.is_some_and(|base| lock(&shared.base).replace(base) != Some(base));
                let _ = updates.send(LinkUpdate::World(world));
                if moved {
                    // The pages draw the robot where it now says it stands.
                    let _ = updates.send(LinkUpdate::Robot(shared.report()));
                }
            }
            Ok(world) => tracing::warn!(format = %world.format, "a world model of an unknown format; ignored"),
            Err(e) => tracing::warn!(error = %e, "a world-model message that does not read; ignored"),
        }
    } else if topic == config.camera_topic {
        let format = message["msg"]["format"].as_str().unwrap_or("jpeg").to_owned();
        let data = match &message["msg"]["data"] {
            Value::String(text) => base64::engine::general_purpose::STANDARD.decode(text).ok(),
            Value::Array(bytes) => bytes.iter().map(|b| b.as_u64().and_then(|b| u8::try_from(b).ok())).collect(),
            _ => None,
        };
        match data {
            Some(data) => {
                *lock(&shared.camera) = Some(CameraFrame { format, data });
                shared.frames.fetch_add(1, Ordering::Relaxed);
                shared.frame_arrived(updates);
            }
            None => tracing::warn!("a camera frame whose data does not decode; ignored"),
        }
    }
}
