//! The link to the robot: the scene's digital twin (the default) or a ROS robot over rosbridge.
//!
//! A link answers what it knows now (its status, the base pose, the perception, the latest
//! camera frame) and forwards movements. What it learns on its own (a new world model, a
//! dropped connection) it sends as [`LinkUpdate`]s on a channel, which the server turns into
//! changes of the live model and events for the browsers.

pub mod merge;
pub mod rosbridge;
pub mod twin;

use reconcile_core::wire::{RobotChangeMessage, RobotLinkStatus, RobotReport, RobotWorldMessage};

/// Something the robot link learned.
#[derive(Debug, Clone)]
pub enum LinkUpdate {
    /// The robot's own world model.
    World(RobotWorldMessage),
    /// The link connected, dropped or is reconnecting.
    Status(RobotLinkStatus),
    /// The robot moved or perceived.
    Robot(RobotReport),
}

/// A camera image as the robot sent it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CameraFrame {
    /// `jpeg`, `png`, ... (`sensor_msgs/CompressedImage.format`).
    pub format: String,
    pub data: Vec<u8>,
}

impl CameraFrame {
    /// The HTTP content type of the image.
    pub fn content_type(&self) -> &'static str {
        let format = self.format.to_ascii_lowercase();
        if format.contains("png") {
            "image/png"
        } else if format.contains("jpeg") || format.contains("jpg") {
            "image/jpeg"
        } else {
            "application/octet-stream"
        }
    }
}

/// Why a movement was not carried out.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LinkError {
    #[error("the robot link is down; the movement was not sent (the server answers from the last known model)")]
    Disconnected,
    #[error("this scene has no digital twin to move")]
    NoTwin,
    #[error(
        "the movement must be three finite numbers [dx, dy, dyaw_degrees], with dx and dy within {MAX_MOVE_METRES} m \
         and the turn within {MAX_TURN_DEGREES} degrees"
    )]
    BadMovement,
}

/// The farthest one movement may drive (metres along each axis): a wheelchair crosses a room.
pub const MAX_MOVE_METRES: f64 = 50.0;
/// The largest turn one movement may make (degrees either way).
pub const MAX_TURN_DEGREES: f64 = 360.0;

/// Checks a movement `[dx, dy, dyaw_degrees]` before any robot is sent it: finite, and bounded
/// so that no pose it leads to overflows (`[1e308, 1e308, 0]` once made the base `[null, ...]`).
pub fn check_movement(delta: [f64; 3]) -> Result<(), LinkError> {
    let [dx, dy, dyaw] = delta;
    let bounded = [dx, dy].iter().all(|v| v.is_finite() && v.abs() <= MAX_MOVE_METRES)
        && dyaw.is_finite()
        && dyaw.abs() <= MAX_TURN_DEGREES;
    if bounded { Ok(()) } else { Err(LinkError::BadMovement) }
}

/// The robot, as the server sees it.
pub trait RobotLink: Send + Sync + std::fmt::Debug {
    fn status(&self) -> RobotLinkStatus;

    fn report(&self) -> RobotReport;

    /// Moves the base by `base_delta` (`[dx, dy, dyaw_degrees]` in the robot's frame), or, for
    /// a real robot, sends it the suggestion.
    fn move_base(&self, base_delta: [f64; 3]) -> Result<RobotReport, LinkError>;

    fn camera_frame(&self) -> Option<CameraFrame>;

    /// Tells the robot of a change of the live model (every accepted change and undo, and on
    /// attaching the model as it is). The twin is the model already and ignores it; a ROS robot
    /// is sent it now, or when the link is up again.
    fn publish_change(&self, message: &RobotChangeMessage) {
        let _ = message;
    }
}
