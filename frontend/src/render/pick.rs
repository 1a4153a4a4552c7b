//! Picking, a pure function of the scene data, a camera and a pixel: the id of the first box the
//! ray under the pixel enters, by the core's own slab test and tie rule
//! ([`reconcile_core::twin::first_crossing`]), the code perception uses. Seen through the robot's
//! camera, a tap therefore selects what the robot could see there: a tap on a hidden object
//! selects what hides it.

use super::camera::{ViewCamera, Viewport, ray};
use super::data::SceneData;
use nalgebra::{Point3, Vector3};
use reconcile_core::twin::first_crossing;
use reconcile_core::twin::geometry::Aabb;

/// The id of the box the ray under `pixel` (pixels from the canvas's top-left corner) enters
/// first, from the camera's eye to its far plane. `None` when the ray meets nothing, or first meets
/// a box without an id (which hides what is behind it).
pub fn pick(camera: &dyn ViewCamera, viewport: Viewport, pixel: [f64; 2], scene: &SceneData) -> Option<String> {
    let (from, to) = ray(camera, viewport, pixel)?;
    let boxes: Vec<Aabb> =
        scene.boxes.iter().map(|b| Aabb::from_centre_size(Point3::from(b.centre), Vector3::from(b.size))).collect();
    let hit = first_crossing(&boxes, &from, &to)?;
    scene.boxes.get(hit.index)?.id.clone()
}
