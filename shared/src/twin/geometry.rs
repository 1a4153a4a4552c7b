//! The twin's geometry: axis-aligned boxes, the slab test of a segment against a box, footprints
//! on the floor and angles.
//!
//! Every test here treats a box's boundary as not blocking: a line of sight that only touches a
//! face, an edge or a corner passes. The boxes are shrunk by [`TOUCH`] before testing so that
//! rounding in the slab arithmetic cannot turn a touch into a crossing (or the other way round).

use nalgebra::{Point2, Point3, Vector3};

/// How far (metres) a segment must reach into a box to cross it: a nanometre, far below any scene's
/// precision and far above the rounding error of coordinates of a few metres (about 1e-15 m).
pub const TOUCH: f64 = 1e-9;

/// An axis-aligned box, by its lowest and highest corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    pub min: Point3<f64>,
    pub max: Point3<f64>,
}

impl Aabb {
    /// The box of that centre and extent (the scene file's `position` and `size`).
    pub fn from_centre_size(centre: Point3<f64>, size: Vector3<f64>) -> Self {
        // Scene loading refuses non-positive extents; `abs` keeps a hand-built box well formed.
        let half = size.abs() / 2.0;
        Aabb { min: centre - half, max: centre + half }
    }

    pub fn centre(&self) -> Point3<f64> {
        nalgebra::center(&self.min, &self.max)
    }

    /// Whether the point is in the box's interior, deeper than [`TOUCH`] from every face.
    pub fn encloses(&self, point: &Point3<f64>) -> bool {
        (0..3).all(|i| self.min[i] + TOUCH < point[i] && point[i] < self.max[i] - TOUCH)
    }

    /// Where the segment from `a` to `b` enters the box's interior, as the fraction of the way
    /// from `a` (0 when `a` is inside), or `None` when it does not cross the box.
    ///
    /// The slab method: the segment's parameter range is clipped by each axis's pair of planes in
    /// turn; it crosses when something is left. The box is first shrunk by [`TOUCH`] and the
    /// clipped range compared inclusively, so touching the original boundary never counts while
    /// any real crossing does. A segment parallel to a slab is inside it or not by its start alone
    /// (dividing by a zero component would give `0 × ∞ = NaN` on a face).
    pub fn crossing(&self, a: &Point3<f64>, b: &Point3<f64>) -> Option<f64> {
        let d = b - a;
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for i in 0..3 {
            let (lo, hi) = (self.min[i] + TOUCH, self.max[i] - TOUCH);
            if d[i] == 0.0 {
                if a[i] < lo || a[i] > hi {
                    return None;
                }
                continue;
            }
            let inverse = 1.0 / d[i];
            let (mut near, mut far) = ((lo - a[i]) * inverse, (hi - a[i]) * inverse);
            if near > far {
                std::mem::swap(&mut near, &mut far);
            }
            t0 = t0.max(near);
            t1 = t1.min(far);
            if t0 > t1 {
                return None;
            }
        }
        Some(t0)
    }

    /// Whether the segment's own bounding box overlaps this box: the quick test before
    /// [`Aabb::crossing`], which most boxes of a room fail.
    pub fn may_cross(&self, lo: &Point3<f64>, hi: &Point3<f64>) -> bool {
        (0..3).all(|i| lo[i] < self.max[i] - TOUCH && hi[i] > self.min[i] + TOUCH)
    }

    /// The horizontal distance from a point on the floor to the box's footprint (0 inside it).
    pub fn footprint_distance(&self, p: &Point2<f64>) -> f64 {
        let dx = (self.min.x - p.x).max(p.x - self.max.x).max(0.0);
        let dy = (self.min.y - p.y).max(p.y - self.max.y).max(0.0);
        dx.hypot(dy)
    }
}

/// An angle in degrees brought into (-180, 180].
pub fn wrap_degrees(degrees: f64) -> f64 {
    let wrapped = degrees.rem_euclid(360.0);
    if wrapped > 180.0 { wrapped - 360.0 } else { wrapped }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit() -> Aabb {
        Aabb { min: Point3::new(0.0, 0.0, 0.0), max: Point3::new(1.0, 1.0, 1.0) }
    }

    #[test]
    fn crossing_through_touching_and_parallel() {
        let b = unit();
        let p = Point3::new;
        // Straight through the middle: enters at a quarter of the way.
        let t = b.crossing(&p(-1.0, 0.5, 0.5), &p(3.0, 0.5, 0.5));
        assert!(t.is_some_and(|t| (t - 0.25).abs() < 1e-6));
        // Along a face, through an edge, onto a corner: touches only.
        assert_eq!(b.crossing(&p(-1.0, 0.0, 0.5), &p(2.0, 0.0, 0.5)), None);
        assert!(b.crossing(&p(-1.0, -1.0, 0.5), &p(1.0, 1.0, 0.5)).is_some());
        assert_eq!(b.crossing(&p(-1.0, 1.0, 0.5), &p(1.0, -1.0, 0.5)), None);
        assert_eq!(b.crossing(&p(-1.0, -1.0, -1.0), &p(0.0, 0.0, 0.0)), None);
        // Ending on a face from outside, starting on a face going away.
        assert_eq!(b.crossing(&p(-1.0, 0.5, 0.5), &p(0.0, 0.5, 0.5)), None);
        assert_eq!(b.crossing(&p(1.0, 0.5, 0.5), &p(2.0, 0.5, 0.5)), None);
        // Starting on a face going in, and starting inside.
        assert!(b.crossing(&p(0.0, 0.5, 0.5), &p(0.5, 0.5, 0.5)).is_some());
        assert_eq!(b.crossing(&p(0.5, 0.5, 0.5), &p(0.6, 0.6, 0.6)), Some(0.0));
        // Stopping short.
        assert_eq!(b.crossing(&p(-2.0, 0.5, 0.5), &p(-1.0, 0.5, 0.5)), None);
    }

    #[test]
    fn wrapping() {
        assert_eq!(wrap_degrees(190.0), -170.0);
        assert_eq!(wrap_degrees(-180.0), 180.0);
        assert_eq!(wrap_degrees(540.0), 180.0);
        assert_eq!(wrap_degrees(-30.0), -30.0);
    }
}
