//! The digital twin (docs/CONTRACT.md section 1, `twin`): simulated perception from any base pose, and the
//! search for a wheelchair movement after which the camera sees an object it missed.
//!
//! Frames and units are the contract's: metres, x forward, y left, z up, yaw in degrees
//! counter-clockwise from the x axis. Everything is pure and deterministic, so a suggestion can be
//! checked again (and tested) by calling [`Twin::visibility`] on the pose it names.
//!
//! The contract's perception rule, with the choices it leaves open made explicit:
//! - the camera sits at `(x, y, camera.height)` of the base pose and looks along its heading;
//! - a box is in view when the horizontal angle from the heading to its *centre* is at most
//!   `hfov_deg / 2` (inclusive, to within 1e-9°); a box whose centre is outside that angle is not
//!   seen even when part of it is inside. A centre straight above or below the camera has no
//!   horizontal angle and counts as straight ahead;
//! - it is in range when the straight 3D distance from the camera to the centre is at most
//!   `range` (a camera's depth limit is along its line of sight, not along the floor);
//! - it is occluded when the segment from the camera to its centre crosses the interior of any
//!   other truth box or obstacle. Touching a face, an edge or a corner does not occlude (the line
//!   of sight passes); a centre inside another box (a mug in a closed cabinet) always is.
//!
//! Checks run cheapest first (range, then field of view, then occlusion), and the first that fails
//! is the reason given.

mod describe;
pub mod geometry;
mod pick;
mod viewpoint;

pub use describe::describe_movement;
pub use pick::{RayHit, TwinHit, first_crossing};
pub use viewpoint::{Movement, NoViewpoint, NoViewpointReason, ViewpointOptions, ViewpointSearch};

use crate::scene::TwinFile;
use geometry::{Aabb, wrap_degrees};
use nalgebra::{Point2, Point3, Vector2, Vector3};

/// A pose of the wheelchair's base: position on the floor and heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub x: f64,
    pub y: f64,
    /// Degrees, counter-clockwise from the x axis.
    pub yaw_deg: f64,
}

impl Pose {
    pub const fn new(x: f64, y: f64, yaw_deg: f64) -> Self {
        Pose { x, y, yaw_deg }
    }

    /// From the scene file's `[x, y, yaw_degrees]`.
    pub const fn from_array([x, y, yaw_deg]: [f64; 3]) -> Self {
        Pose { x, y, yaw_deg }
    }

    /// As the scene file writes it: `[x, y, yaw_degrees]`.
    pub const fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.yaw_deg]
    }

    pub fn position(&self) -> Point2<f64> {
        Point2::new(self.x, self.y)
    }

    /// The pose after a movement given in this pose's own frame: `[dx, dy, dyaw_deg]` with dx
    /// forward, dy to the left and dyaw counter-clockwise (to the left) positive. The heading of
    /// the result is in (-180, 180].
    pub fn moved(&self, [dx, dy, dyaw]: [f64; 3]) -> Pose {
        let (sin, cos) = self.yaw_deg.to_radians().sin_cos();
        Pose {
            x: self.x + cos * dx - sin * dy,
            y: self.y + sin * dx + cos * dy,
            yaw_deg: wrap_degrees(self.yaw_deg + dyaw),
        }
    }

    /// The movement, in this pose's own frame, that leads to `other` (the inverse of
    /// [`Pose::moved`]).
    pub fn delta_to(&self, other: &Pose) -> [f64; 3] {
        let (sin, cos) = self.yaw_deg.to_radians().sin_cos();
        let (wx, wy) = (other.x - self.x, other.y - self.y);
        [cos * wx + sin * wy, -sin * wx + cos * wy, wrap_degrees(other.yaw_deg - self.yaw_deg)]
    }
}

/// The simulated camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Metres above the floor.
    pub height: f64,
    /// Horizontal field of view, degrees.
    pub hfov_deg: f64,
    /// Metres, 3D distance to a box centre.
    pub range: f64,
}

/// An object of the twin's ground truth.
#[derive(Debug, Clone, PartialEq)]
pub struct TwinObject {
    /// Trimmed and lower-cased, as scene loading compares ids (and as world-model ids are kept).
    pub id: String,
    pub class: String,
    pub centre: Point3<f64>,
    pub size: Vector3<f64>,
}

/// A fixed box that blocks the view and the wheelchair (a fridge, a wall).
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    pub name: String,
    pub centre: Point3<f64>,
    pub size: Vector3<f64>,
}

/// Whether the camera sees one object from one pose, and if not the first reason why.
#[derive(Debug, Clone, PartialEq)]
pub enum Visibility {
    Visible,
    /// The centre is outside the field of view: its bearing from the heading, degrees,
    /// counter-clockwise positive, in (-180, 180].
    OutOfView {
        bearing_deg: f64,
    },
    /// The centre is beyond the camera's range: its 3D distance from the camera, metres.
    OutOfRange {
        distance: f64,
    },
    /// The line of sight crosses that box first (nearest the camera): a truth object's id or an
    /// obstacle's name.
    Occluded {
        by: String,
    },
    /// The twin has no object of that id.
    Unknown,
}

/// A box that can block the line of sight or the wheelchair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum BoxRef {
    Object(usize),
    Obstacle(usize),
}

/// The twin, ready for perception and search.
#[derive(Debug, Clone, PartialEq)]
pub struct Twin {
    base: Pose,
    camera: Camera,
    reach: f64,
    objects: Vec<TwinObject>,
    obstacles: Vec<Obstacle>,
    /// Every box, objects first then obstacles, in file order; `boxes[i]` is `owners[i]`'s.
    boxes: Vec<Aabb>,
    owners: Vec<BoxRef>,
}

impl Twin {
    /// The twin of a scene file's `twin` section, which scene loading has validated (finite
    /// numbers, positive extents, distinct ids).
    pub fn new(file: &TwinFile) -> Self {
        let robot = &file.robot;
        let point = |[x, y, z]: [f64; 3]| Point3::new(x, y, z);
        let vector = |[x, y, z]: [f64; 3]| Vector3::new(x, y, z);
        let objects: Vec<TwinObject> = file
            .truth
            .instances
            .iter()
            .map(|t| TwinObject {
                id: t.id.trim().to_lowercase(),
                class: t.class.trim().to_lowercase(),
                centre: point(t.position),
                size: vector(t.size),
            })
            .collect();
        let obstacles: Vec<Obstacle> = file
            .obstacles
            .iter()
            .map(|o| Obstacle { name: o.name.clone(), centre: point(o.position), size: vector(o.size) })
            .collect();
        let mut boxes = Vec::with_capacity(objects.len() + obstacles.len());
        let mut owners = Vec::with_capacity(boxes.capacity());
        for (i, o) in objects.iter().enumerate() {
            boxes.push(Aabb::from_centre_size(o.centre, o.size));
            owners.push(BoxRef::Object(i));
        }
        for (i, o) in obstacles.iter().enumerate() {
            boxes.push(Aabb::from_centre_size(o.centre, o.size));
            owners.push(BoxRef::Obstacle(i));
        }
        Twin {
            base: Pose::from_array(robot.base),
            camera: Camera { height: robot.camera.height, hfov_deg: robot.camera.hfov_deg, range: robot.camera.range },
            reach: robot.reach,
            objects,
            obstacles,
            boxes,
            owners,
        }
    }

    /// The robot's pose in the file: where the wheelchair is now.
    pub fn base(&self) -> Pose {
        self.base
    }

    pub fn camera(&self) -> Camera {
        self.camera
    }

    /// The arm's radius (metres), measured here horizontally from the base's position to a box
    /// centre: the arm is mounted on the wheelchair and the file gives no mounting height.
    pub fn reach(&self) -> f64 {
        self.reach
    }

    /// The truth objects, in file order.
    pub fn objects(&self) -> &[TwinObject] {
        &self.objects
    }

    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The index of the object of that id (compared trimmed and case-insensitively).
    pub fn object_index(&self, id: &str) -> Option<usize> {
        let id = id.trim().to_lowercase();
        self.objects.iter().position(|o| o.id == id)
    }

    pub fn object(&self, id: &str) -> Option<&TwinObject> {
        self.object_index(id).map(|i| &self.objects[i])
    }

    /// Whether the arm reaches the object's centre from that pose (horizontal distance, see
    /// [`Twin::reach`]).
    pub fn within_reach(&self, base: Pose, id: &str) -> bool {
        self.object(id).is_some_and(|o| (Point2::new(o.centre.x, o.centre.y) - base.position()).norm() <= self.reach)
    }

    /// Whether the camera sees the object `id` from the base pose `base`, or the first reason why
    /// not, checked in the order range, field of view, occlusion (see the module's rule).
    pub fn visibility(&self, base: Pose, id: &str) -> Visibility {
        match self.object_index(id) {
            Some(target) => self.visibility_of(base, target),
            None => Visibility::Unknown,
        }
    }

    /// The ids of the objects the camera sees from `base`, in truth order.
    pub fn perceive(&self, base: Pose) -> Vec<String> {
        (0..self.objects.len())
            .filter(|&i| self.visibility_of(base, i) == Visibility::Visible)
            .map(|i| self.objects[i].id.clone())
            .collect()
    }

    pub(crate) fn visibility_of(&self, base: Pose, target: usize) -> Visibility {
        let centre = self.objects[target].centre;
        let camera = self.camera_at(base.position());
        let distance = (centre - camera).norm();
        if distance > self.camera.range + geometry::TOUCH {
            return Visibility::OutOfRange { distance };
        }
        let bearing_deg = self.bearing(&camera, &centre, base.yaw_deg);
        if !self.in_view(bearing_deg) {
            return Visibility::OutOfView { bearing_deg };
        }
        match self.nearest_blocker(&camera, target) {
            Some(by) => Visibility::Occluded { by: self.box_name(by).to_owned() },
            None => Visibility::Visible,
        }
    }

    /// The camera's position when the base stands at `floor`.
    pub(crate) fn camera_at(&self, floor: Point2<f64>) -> Point3<f64> {
        Point3::new(floor.x, floor.y, self.camera.height)
    }

    /// The horizontal bearing of `centre` from `camera` relative to the heading `yaw_deg`, degrees
    /// in (-180, 180]; 0 when the centre is straight above or below.
    pub(crate) fn bearing(&self, camera: &Point3<f64>, centre: &Point3<f64>, yaw_deg: f64) -> f64 {
        let horizontal = Vector2::new(centre.x - camera.x, centre.y - camera.y);
        if horizontal == Vector2::zeros() {
            return 0.0;
        }
        wrap_degrees(horizontal.y.atan2(horizontal.x).to_degrees() - yaw_deg)
    }

    /// Whether a bearing is within the field of view; the edge counts as in view, and a tolerance
    /// of 1e-9° keeps a bearing computed exactly on the edge there despite rounding.
    pub(crate) fn in_view(&self, bearing_deg: f64) -> bool {
        bearing_deg.abs() <= self.camera.hfov_deg / 2.0 + 1e-9
    }

    /// The box (other than the target's) that the line of sight from `camera` to the target's
    /// centre crosses nearest the camera, if any.
    pub(crate) fn nearest_blocker(&self, camera: &Point3<f64>, target: usize) -> Option<usize> {
        let centre = self.objects[target].centre;
        let (lo, hi) = (camera.inf(&centre), camera.sup(&centre));
        let mut nearest: Option<(f64, usize)> = None;
        for (i, b) in self.boxes.iter().enumerate() {
            if i == target || !b.may_cross(&lo, &hi) {
                continue;
            }
            if let Some(t) = b.crossing(camera, &centre)
                && nearest.is_none_or(|(best, _)| t < best)
            {
                nearest = Some((t, i));
            }
        }
        nearest.map(|(_, i)| i)
    }

    /// Whether the line of sight from `camera` to the target's centre is clear: like
    /// [`Twin::nearest_blocker`] but stops at the first crossing, for the search.
    pub(crate) fn line_clear(&self, camera: &Point3<f64>, target: usize) -> bool {
        let centre = self.objects[target].centre;
        let (lo, hi) = (camera.inf(&centre), camera.sup(&centre));
        self.boxes
            .iter()
            .enumerate()
            .all(|(i, b)| i == target || !b.may_cross(&lo, &hi) || b.crossing(camera, &centre).is_none())
    }

    /// The boxes (index into the box list), objects then obstacles.
    pub(crate) fn boxes(&self) -> &[Aabb] {
        &self.boxes
    }

    /// The id of a box's object or the name of its obstacle.
    pub(crate) fn box_name(&self, i: usize) -> &str {
        match self.owners[i] {
            BoxRef::Object(o) => &self.objects[o].id,
            BoxRef::Obstacle(o) => &self.obstacles[o].name,
        }
    }

    /// A box in plain words for a message: an obstacle's name, an object's class, with
    /// underscores as spaces ("the kitchen cabinet" needs the scene's dictionary, which the twin
    /// does not have; the caller can rename from the id or name the result also carries).
    pub(crate) fn box_words(&self, i: usize) -> String {
        let symbol = match self.owners[i] {
            BoxRef::Object(o) => &self.objects[o].class,
            BoxRef::Obstacle(o) => &self.obstacles[o].name,
        };
        symbol.replace('_', " ")
    }
}

impl From<&TwinFile> for Twin {
    fn from(file: &TwinFile) -> Self {
        Twin::new(file)
    }
}
