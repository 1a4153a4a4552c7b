//! The two views' cameras and the pure geometry between the world and the canvas: projecting a
//! point to a pixel (for HTML labels) and a pixel back to a ray (for picking).
//!
//! Frames are the scene's: metres, x forward, y left, z up. Clip space is wgpu's (depth 0 at the
//! near plane, 1 at the far plane). Pixels are counted from the canvas's top-left corner, in
//! whatever unit the [`Viewport`] is given in (CSS pixels for taps and labels).

use super::data::SceneData;
use nalgebra::{Matrix4, Point3, Vector3, Vector4};
use reconcile_core::twin::{Camera, Pose};

/// The canvas's size, in the unit pixels are given in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Viewport {
    pub width: f64,
    pub height: f64,
}

impl Viewport {
    pub const fn new(width: f64, height: f64) -> Self {
        Viewport { width, height }
    }

    /// Width over height; 1 for an empty canvas.
    pub fn aspect(&self) -> f64 {
        if self.width > 0.0 && self.height > 0.0 { self.width / self.height } else { 1.0 }
    }
}

/// A perspective camera: where it is and how it maps the world to clip space.
pub trait ViewCamera: std::fmt::Debug {
    /// The centre of projection, in the world.
    fn eye(&self) -> Point3<f64>;

    /// World to clip space for a canvas of that aspect ratio (width / height).
    fn clip_from_world(&self, aspect: f64) -> Matrix4<f64>;
}

/// A right-handed perspective projection to wgpu's clip space, from the focal lengths along x
/// and y (`1 / tan(half angle)`).
fn perspective(focal_x: f64, focal_y: f64, near: f64, far: f64) -> Matrix4<f64> {
    let depth = far / (near - far);
    #[rustfmt::skip]
    let m = Matrix4::new(
        focal_x, 0.0, 0.0, 0.0,
        0.0, focal_y, 0.0, 0.0,
        0.0, 0.0, depth, near * depth,
        0.0, 0.0, -1.0, 0.0,
    );
    m
}

/// What the robot's camera sees: at `(x, y, camera.height)` of the base pose, looking level along
/// the heading, with the camera model's horizontal field of view (the vertical one follows from
/// the canvas's aspect) and its range as the far plane.
///
/// Because the camera looks level, the left and right edges of the image are exactly the vertical
/// planes at `±hfov/2` from the heading that perception's field-of-view rule uses: a box centre is
/// inside the image's width exactly when perception has it in view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotCamera {
    pub pose: Pose,
    pub camera: Camera,
}

impl RobotCamera {
    /// Nothing nearer than this (metres) is drawn.
    pub const NEAR: f64 = 0.05;

    pub const fn new(pose: Pose, camera: Camera) -> Self {
        RobotCamera { pose, camera }
    }

    /// The camera of the scene's robot, if it has one.
    pub fn of(scene: &SceneData) -> Option<Self> {
        scene.robot.map(|robot| RobotCamera::new(robot.pose, robot.camera))
    }

    /// The camera at the suggested pose, if there is a suggestion and a robot.
    pub fn at_suggestion(scene: &SceneData) -> Option<Self> {
        Some(RobotCamera::new(scene.suggestion?.target, scene.robot?.camera))
    }

    /// The direction it looks along (horizontal, unit length).
    pub fn heading(&self) -> Vector3<f64> {
        let (sin, cos) = self.pose.yaw_deg.to_radians().sin_cos();
        Vector3::new(cos, sin, 0.0)
    }

    /// The vertical field of view (degrees) on a canvas of that aspect ratio.
    pub fn vfov_deg(&self, aspect: f64) -> f64 {
        2.0 * ((self.camera.hfov_deg.to_radians() / 2.0).tan() / aspect).atan().to_degrees()
    }
}

impl ViewCamera for RobotCamera {
    fn eye(&self) -> Point3<f64> {
        Point3::new(self.pose.x, self.pose.y, self.camera.height)
    }

    fn clip_from_world(&self, aspect: f64) -> Matrix4<f64> {
        let eye = self.eye();
        let view = Matrix4::look_at_rh(&eye, &(eye + self.heading()), &Vector3::z());
        let focal_x = 1.0 / (self.camera.hfov_deg.to_radians() / 2.0).tan();
        let far = self.camera.range.max(Self::NEAR * 2.0);
        perspective(focal_x, focal_x * aspect, Self::NEAR, far) * view
    }
}

/// The digital twin seen from around: a camera on a sphere around a target point, moved by
/// orbiting, panning and zooming, and reset to where it started.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at.
    pub target: Point3<f64>,
    /// Metres from the target.
    pub distance: f64,
    /// The direction of the eye from the target on the floor, degrees counter-clockwise from x.
    pub azimuth_deg: f64,
    /// The eye's angle above the floor, degrees; 90 is straight down.
    pub elevation_deg: f64,
    /// The vertical field of view, degrees.
    pub fovy_deg: f64,
    home: OrbitHome,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct OrbitHome {
    target: Point3<f64>,
    distance: f64,
    azimuth_deg: f64,
    elevation_deg: f64,
}

impl OrbitCamera {
    pub const MIN_DISTANCE: f64 = 0.3;
    pub const MAX_DISTANCE: f64 = 80.0;
    /// Never quite level with the floor, never past straight down.
    pub const MIN_ELEVATION_DEG: f64 = 5.0;
    pub const MAX_ELEVATION_DEG: f64 = 90.0;
    const NEAR: f64 = 0.05;

    /// Looking at `target` from `distance` metres; this is also where [`OrbitCamera::reset`]
    /// returns.
    pub fn new(target: [f64; 3], distance: f64, azimuth_deg: f64, elevation_deg: f64) -> Self {
        let home = OrbitHome {
            target: Point3::from(target),
            distance: distance.clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE),
            azimuth_deg,
            elevation_deg: elevation_deg.clamp(Self::MIN_ELEVATION_DEG, Self::MAX_ELEVATION_DEG),
        };
        OrbitCamera {
            target: home.target,
            distance: home.distance,
            azimuth_deg: home.azimuth_deg,
            elevation_deg: home.elevation_deg,
            fovy_deg: 45.0,
            home,
        }
    }

    /// The whole scene from behind the robot's right shoulder and above, the robot's heading
    /// pointing into the picture.
    pub fn framing(scene: &SceneData) -> Self {
        let (centre, radius) = scene.bounds();
        let heading = scene.robot.map_or(0.0, |r| r.pose.yaw_deg);
        let fovy = 45.0_f64.to_radians();
        // Far enough that the bounding sphere fits the height of the view, with a little room.
        let distance = 1.15 * radius / (fovy / 2.0).sin();
        OrbitCamera::new([centre[0], centre[1], centre[2] * 0.5], distance, heading + 180.0 + 25.0, 40.0)
    }

    /// Turns around the target: `d_azimuth_deg` counter-clockwise seen from above,
    /// `d_elevation_deg` up.
    pub fn orbit(&mut self, d_azimuth_deg: f64, d_elevation_deg: f64) {
        self.azimuth_deg = (self.azimuth_deg + d_azimuth_deg).rem_euclid(360.0);
        self.elevation_deg =
            (self.elevation_deg + d_elevation_deg).clamp(Self::MIN_ELEVATION_DEG, Self::MAX_ELEVATION_DEG);
    }

    /// Orbits by a pointer drag of `(dx, dy)` pixels: a drag across the whole height turns 180°.
    pub fn orbit_by_drag(&mut self, dx: f64, dy: f64, viewport: Viewport) {
        let degrees_per_pixel = 180.0 / viewport.height.max(1.0);
        self.orbit(-dx * degrees_per_pixel, dy * degrees_per_pixel);
    }

    /// Moves the target with a pointer drag of `(dx, dy)` pixels, so the point under the pointer
    /// at the target's depth follows it.
    pub fn pan(&mut self, dx: f64, dy: f64, viewport: Viewport) {
        let (right, up) = self.right_up();
        let metres_per_pixel =
            2.0 * self.distance * (self.fovy_deg.to_radians() / 2.0).tan() / viewport.height.max(1.0);
        self.target += (-right * dx + up * dy) * metres_per_pixel;
    }

    /// Moves closer (`factor` > 1) or further away (`factor` < 1).
    pub fn zoom(&mut self, factor: f64) {
        if factor > 0.0 && factor.is_finite() {
            self.distance = (self.distance / factor).clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE);
        }
    }

    /// Back to where the camera started.
    pub fn reset(&mut self) {
        let home = self.home;
        self.target = home.target;
        self.distance = home.distance;
        self.azimuth_deg = home.azimuth_deg;
        self.elevation_deg = home.elevation_deg;
    }

    /// Straight down on the starting target, keeping the azimuth (so the picture does not spin).
    pub fn top_down(&mut self) {
        self.target = self.home.target;
        self.distance = self.home.distance;
        self.elevation_deg = Self::MAX_ELEVATION_DEG;
    }

    /// The unit vector from the target to the eye.
    fn backward(&self) -> Vector3<f64> {
        let (sin_a, cos_a) = self.azimuth_deg.to_radians().sin_cos();
        let (sin_e, cos_e) = self.elevation_deg.to_radians().sin_cos();
        Vector3::new(cos_e * cos_a, cos_e * sin_a, sin_e)
    }

    /// The picture's right and up directions in the world. Up is the derivative of the eye's
    /// direction by elevation, so it stays defined straight above the target.
    fn right_up(&self) -> (Vector3<f64>, Vector3<f64>) {
        let (sin_a, cos_a) = self.azimuth_deg.to_radians().sin_cos();
        let (sin_e, cos_e) = self.elevation_deg.to_radians().sin_cos();
        let up = Vector3::new(-sin_e * cos_a, -sin_e * sin_a, cos_e);
        let right = up.cross(&self.backward());
        (right, up)
    }
}

impl ViewCamera for OrbitCamera {
    fn eye(&self) -> Point3<f64> {
        self.target + self.backward() * self.distance
    }

    fn clip_from_world(&self, aspect: f64) -> Matrix4<f64> {
        let (_, up) = self.right_up();
        let view = Matrix4::look_at_rh(&self.eye(), &self.target, &up);
        let focal_y = 1.0 / (self.fovy_deg.to_radians() / 2.0).tan();
        // The far plane is beyond anything a room holds, seen from as far as the camera goes.
        let far = self.distance + 200.0;
        perspective(focal_y / aspect, focal_y, Self::NEAR, far) * view
    }
}

/// A point in clip space, or `None` behind the camera.
fn to_clip(camera: &dyn ViewCamera, viewport: Viewport, point: [f64; 3]) -> Vector4<f64> {
    camera.clip_from_world(viewport.aspect()) * Vector4::new(point[0], point[1], point[2], 1.0)
}

/// Where a point of the world appears on the canvas (pixels from the top-left corner), or `None`
/// when the camera does not show it: behind it, nearer than its near plane, beyond its far plane
/// or outside the canvas.
pub fn project(camera: &dyn ViewCamera, viewport: Viewport, point: [f64; 3]) -> Option<[f32; 2]> {
    let clip = to_clip(camera, viewport, point);
    let inside = clip.w > 0.0 && (0.0..=clip.w).contains(&clip.z) && clip.x.abs() <= clip.w && clip.y.abs() <= clip.w;
    inside.then(|| pixel_of(clip, viewport))
}

/// Where a point falls in the canvas's plane even when it is outside the canvas (pixels from the
/// top-left corner; `None` only behind the camera): for tests and for pointing at something off
/// screen.
pub fn project_unclipped(camera: &dyn ViewCamera, viewport: Viewport, point: [f64; 3]) -> Option<[f64; 2]> {
    let clip = to_clip(camera, viewport, point);
    (clip.w > 0.0).then(|| {
        let [x, y] = pixel_of(clip, viewport);
        [f64::from(x), f64::from(y)]
    })
}

fn pixel_of(clip: Vector4<f64>, viewport: Viewport) -> [f32; 2] {
    let (x, y) = (clip.x / clip.w, clip.y / clip.w);
    [((x + 1.0) / 2.0 * viewport.width) as f32, ((1.0 - y) / 2.0 * viewport.height) as f32]
}

/// The segment under a pixel: from the camera's eye, through the pixel, to the far plane. `None`
/// for an empty canvas.
pub fn ray(camera: &dyn ViewCamera, viewport: Viewport, pixel: [f64; 2]) -> Option<(Point3<f64>, Point3<f64>)> {
    if !(viewport.width > 0.0 && viewport.height > 0.0) {
        return None;
    }
    let ndc_x = 2.0 * pixel[0] / viewport.width - 1.0;
    let ndc_y = 1.0 - 2.0 * pixel[1] / viewport.height;
    let world_from_clip = camera.clip_from_world(viewport.aspect()).try_inverse()?;
    let far = world_from_clip * Vector4::new(ndc_x, ndc_y, 1.0, 1.0);
    (far.w.abs() > f64::EPSILON).then(|| (camera.eye(), Point3::from(far.xyz() / far.w)))
}
