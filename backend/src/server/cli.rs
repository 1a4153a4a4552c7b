//! The arguments of `reconcile serve`.

use super::auth::Tokens;
use super::robot::rosbridge::RosbridgeConfig;
use super::{RobotChoice, ServeOptions, serve};
use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use reconcile_backend::oracles::{OracleKind, StrategyKind};
use std::path::PathBuf;
use std::time::Duration;

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RobotKind {
    /// The scene's digital twin.
    Twin,
    /// A ROS robot over rosbridge v2 (`--rosbridge-url`).
    Rosbridge,
}

#[derive(Debug, Args)]
pub struct ServeArgs {
    /// The scene file (`reconcile-scene/1`) of the robot being served.
    #[arg(long)]
    scene: PathBuf,
    /// The address to listen on. Without tokens, only a loopback address is accepted.
    #[arg(long, default_value = "127.0.0.1:8080")]
    addr: String,
    /// The SQLite file of the model's changes and the conversation log.
    #[arg(long, default_value = "reconcile.db")]
    db: PathBuf,
    /// Begin a new history in a --db file that exists but is empty (0 bytes), which is
    /// otherwise refused: an empty file where a database was expected is more often a mistake
    /// (a failed copy, a truncated disk) than a new start.
    #[arg(long)]
    start_over: bool,
    /// The token that may change the model (recover, undo, move).
    #[arg(long, env = "RECONCILE_OPERATOR_TOKEN", hide_env_values = true)]
    operator_token: Option<String>,
    /// The token that may read and explain.
    #[arg(long, env = "RECONCILE_VIEWER_TOKEN", hide_env_values = true)]
    viewer_token: Option<String>,
    /// The built web app served at `/` (default: `dist/` here, else the `dist/` that
    /// `cargo xtask run` built in this binary's workspace).
    #[arg(long)]
    web_dir: Option<PathBuf>,
    /// Let viewers see the twin's ground truth (what perception missed); operators always may.
    #[arg(long)]
    viewer_sees_truth: bool,
    /// The semantic matcher: `llm` when RECONCILE_LLM_URL is set, else `lexical`.
    #[arg(long, value_enum)]
    oracle: Option<OracleKind>,
    /// How the language model is asked: `fused` (one question per explanation) or `stepwise`.
    #[arg(long, value_enum, default_value_t = StrategyKind::Fused)]
    strategy: StrategyKind,
    /// The robot link.
    #[arg(long, value_enum, default_value_t = RobotKind::Twin)]
    robot: RobotKind,
    /// The rosbridge server (with `--robot rosbridge`), e.g. ws://robot.local:9090.
    #[arg(long)]
    rosbridge_url: Option<String>,
    /// The robot's world-model topic (std_msgs/String holding reconcile-world/1 JSON).
    #[arg(long, default_value = "/reconcile/world_model")]
    ros_world_topic: String,
    /// The robot's camera topic (sensor_msgs/CompressedImage).
    #[arg(long, default_value = "/camera/image/compressed")]
    ros_camera_topic: String,
    /// The topic the suggested base movements are published on (geometry_msgs/Pose2D).
    #[arg(long, default_value = "/reconcile/base_move")]
    ros_move_topic: String,
    /// The topic every change of the live model is published on (std_msgs/String holding
    /// reconcile-change/1 JSON).
    #[arg(long, default_value = "/reconcile/change")]
    ros_change_topic: String,
    /// The longest wait between reconnection attempts, in milliseconds.
    #[arg(long, default_value_t = 10_000)]
    rosbridge_max_backoff_ms: u64,
    /// Pipeline threads, each with its own long-lived oracle (default: 2 per core, at least 4).
    #[arg(long)]
    workers: Option<usize>,
    /// The most connections served at a time; more wait until one ends.
    #[arg(long, default_value_t = 512)]
    max_connections: usize,
    /// A connection that sends no request within this many seconds is closed.
    #[arg(long, default_value_t = 10.0)]
    first_request_timeout_s: f64,
    /// A connection that takes longer than this many seconds to send a request's head, once
    /// begun, is closed (a client trickling bytes to hold its place).
    #[arg(long, default_value_t = 10.0)]
    header_timeout_s: f64,
    /// A connection with no byte sent either way for this many seconds is closed. Event streams
    /// are sent a comment every 15 s, so keep it above that.
    #[arg(long, default_value_t = 120.0)]
    idle_timeout_s: f64,
    /// A request whose body has not fully arrived this many seconds after its head is answered
    /// 408 (a client trickling a body byte by byte).
    #[arg(long, default_value_t = 30.0)]
    body_timeout_s: f64,
}

/// A positive number of seconds from a flag.
fn seconds(value: f64, flag: &str) -> Result<Duration> {
    Duration::try_from_secs_f64(value)
        .ok()
        .filter(|d| !d.is_zero())
        .ok_or_else(|| anyhow::anyhow!("--{flag} must be a number of seconds above 0"))
}

/// Runs `reconcile serve`.
pub fn run(args: ServeArgs) -> Result<()> {
    let robot = match (args.robot, args.rosbridge_url) {
        (RobotKind::Twin, _) => RobotChoice::Twin,
        (RobotKind::Rosbridge, None) => bail!("--robot rosbridge needs --rosbridge-url ws://HOST:PORT"),
        (RobotKind::Rosbridge, Some(url)) => {
            let mut config = RosbridgeConfig::new(url);
            config.world_topic = args.ros_world_topic;
            config.camera_topic = args.ros_camera_topic;
            config.move_topic = args.ros_move_topic;
            config.change_topic = args.ros_change_topic;
            config.max_backoff = Duration::from_millis(args.rosbridge_max_backoff_ms.max(1));
            config.initial_backoff = config.initial_backoff.min(config.max_backoff);
            RobotChoice::Rosbridge(config)
        }
    };
    let non_empty = |token: Option<String>| token.filter(|t| !t.trim().is_empty());
    let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
    serve(ServeOptions {
        scene: args.scene,
        addr: args.addr,
        db: args.db,
        start_over: args.start_over,
        tokens: Tokens { operator: non_empty(args.operator_token), viewer: non_empty(args.viewer_token) },
        web_dir: args.web_dir,
        viewer_sees_truth: args.viewer_sees_truth,
        robot,
        oracle: args.oracle,
        strategy: args.strategy,
        workers: args.workers.unwrap_or((2 * cores).max(4)),
        limits: super::listen::Limits {
            max_connections: args.max_connections.max(1),
            first_request: seconds(args.first_request_timeout_s, "first-request-timeout-s")?,
            header: seconds(args.header_timeout_s, "header-timeout-s")?,
            idle: seconds(args.idle_timeout_s, "idle-timeout-s")?,
            body: seconds(args.body_timeout_s, "body-timeout-s")?,
        },
    })
}
