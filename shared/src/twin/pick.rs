//! Picking: the first box a ray enters, by the same slab test and the same tie rule as perception,
//! so that what a tap on the camera's image can select is exactly what the camera could see.
//!
//! Perception asks whether the segment from the camera to a box's centre crosses any other box;
//! picking asks which box a ray from the camera enters first. Cast through a box's centre, the
//! two agree: the pick is that box exactly when nothing else is entered on the way in (only
//! boxes that overlap it in front of its centre could make them differ).

use super::Twin;
use super::geometry::Aabb;
use nalgebra::Point3;

/// Where a segment first enters one of a list of boxes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayHit {
    /// The box's index in the list searched.
    pub index: usize,
    /// Where the segment enters it, as the fraction of the way from its start (0 when the start is
    /// inside the box).
    pub fraction: f64,
}

/// The box of `boxes` that the segment from `from` to `to` enters first ([`Aabb::crossing`]:
/// touching a face, an edge or a corner does not count). Of boxes entered at the same point, the
/// first in the list wins, as for perception's blocker (the twin lists objects, then obstacles).
pub fn first_crossing(boxes: &[Aabb], from: &Point3<f64>, to: &Point3<f64>) -> Option<RayHit> {
    let (lo, hi) = (from.inf(to), from.sup(to));
    let mut first: Option<RayHit> = None;
    for (index, b) in boxes.iter().enumerate() {
        if !b.may_cross(&lo, &hi) {
            continue;
        }
        if let Some(fraction) = b.crossing(from, to)
            && first.is_none_or(|best| fraction < best.fraction)
        {
            first = Some(RayHit { index, fraction });
        }
    }
    first
}

/// What a ray through the twin enters first.
#[derive(Debug, Clone, PartialEq)]
pub struct TwinHit {
    /// A truth object's id or an obstacle's name.
    pub name: String,
    /// Whether it is a truth object (otherwise an obstacle).
    pub is_object: bool,
    /// As [`RayHit::fraction`].
    pub fraction: f64,
}

impl Twin {
    /// The truth object or obstacle that the segment from `from` to `to` enters first (see
    /// [`first_crossing`]). From the camera through a box's centre, the answer is that box exactly
    /// when perception's line of sight to it is clear, up to boxes that overlap it.
    pub fn first_hit(&self, from: &Point3<f64>, to: &Point3<f64>) -> Option<TwinHit> {
        first_crossing(self.boxes(), from, to).map(|hit| TwinHit {
            name: self.box_name(hit.index).to_owned(),
            is_object: hit.index < self.objects().len(),
            fraction: hit.fraction,
        })
    }

    /// The camera's position (metres) when the base stands at `base`.
    pub fn camera_position(&self, base: super::Pose) -> Point3<f64> {
        self.camera_at(base.position())
    }
}
