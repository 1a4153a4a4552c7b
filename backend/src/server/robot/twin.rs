//! The built-in robot: the scene's digital twin. It is always connected; a movement moves the
//! simulated base and the camera perceives again from there.

use super::{CameraFrame, LinkError, LinkUpdate, RobotLink};
use reconcile_core::scene::TwinFile;
use reconcile_core::twin::{Pose, Twin};
use reconcile_core::wire::{RobotLinkStatus, RobotReport};
use std::sync::Mutex;
use tokio::sync::mpsc::UnboundedSender;

/// The twin and where its base is now.
#[derive(Debug)]
pub struct TwinLink {
    twin: Option<Twin>,
    base: Mutex<Option<Pose>>,
    updates: UnboundedSender<LinkUpdate>,
}

impl TwinLink {
    pub fn new(file: Option<&TwinFile>, updates: UnboundedSender<LinkUpdate>) -> TwinLink {
        let twin = file.map(Twin::new);
        let base = twin.as_ref().map(Twin::base);
        TwinLink { twin, base: Mutex::new(base), updates }
    }

    fn base(&self) -> Option<Pose> {
        match self.base.lock() {
            Ok(base) => *base,
            Err(poisoned) => *poisoned.into_inner(),
        }
    }
}

impl RobotLink for TwinLink {
    fn status(&self) -> RobotLinkStatus {
        RobotLinkStatus {
            kind: "twin".into(),
            connected: true,
            detail: if self.twin.is_some() {
                "the scene's digital twin".into()
            } else {
                "this scene has no digital twin: no robot pose or perception".into()
            },
            last_model_at: None,
        }
    }

    fn report(&self) -> RobotReport {
        let base = self.base();
        let visible = match (&self.twin, base) {
            (Some(twin), Some(pose)) => twin.perceive(pose),
            _ => Vec::new(),
        };
        RobotReport { link: self.status(), base: base.map(Pose::to_array), visible, camera_frames: 0 }
    }

    fn move_base(&self, base_delta: [f64; 3]) -> Result<RobotReport, LinkError> {
        super::check_movement(base_delta)?;
        if self.twin.is_none() {
            return Err(LinkError::NoTwin);
        }
        {
            let mut base = match self.base.lock() {
                Ok(base) => base,
                Err(poisoned) => poisoned.into_inner(),
            };
            *base = base.map(|pose| pose.moved(base_delta));
        }
        let report = self.report();
        let _ = self.updates.send(LinkUpdate::Robot(report.clone()));
        Ok(report)
    }

    fn camera_frame(&self) -> Option<CameraFrame> {
        None
    }
}
