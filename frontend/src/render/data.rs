//! What the renderer draws, as plain data: boxes with a style and a colour, the floor grid, the
//! robot with its reach and its camera's field of view, and a suggested movement. Nothing here
//! knows the store or the page; [`super::scene_data`] builds it from a scene.

use reconcile_core::twin::{Camera, Pose};

/// A colour in sRGB, each channel 0 to 1, with opacity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rgba(pub [f32; 4]);

impl Rgba {
    /// From 8-bit sRGB channels, opaque.
    pub const fn rgb8(r: u8, g: u8, b: u8) -> Self {
        Rgba([r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0])
    }

    pub const fn with_alpha(self, alpha: f32) -> Self {
        let [r, g, b, _] = self.0;
        Rgba([r, g, b, alpha])
    }
}

/// How a box is drawn. Each style differs in shape as well as colour, so that no meaning is in
/// colour alone: solid boxes are opaque with a thin solid outline; ghosts are translucent with a
/// dashed outline that shows their hidden edges too; the highlighted box is opaque with a thick
/// outline; obstacles are hatched with diagonal stripes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BoxStyle {
    /// An object the robot believes in.
    Solid,
    /// What is really there but not in the robot's model (the twin's truth).
    Ghost,
    /// The object the conversation is about.
    Highlighted,
    /// A fixed box that blocks the view and the wheelchair (a fridge, a wall).
    Obstacle,
}

/// One box of the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct BoxItem {
    /// What a tap on it answers: an instance id or an obstacle's name. A box without one still
    /// hides what is behind it.
    pub id: Option<String>,
    /// Metres, x forward, y left, z up.
    pub centre: [f64; 3],
    /// The extent along each axis, metres.
    pub size: [f64; 3],
    pub colour: Rgba,
    pub style: BoxStyle,
    /// What the page shows next to it ([`super::label_positions`] says where).
    pub label: Option<String>,
}

/// The floor grid's extent (metres) and spacing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub min: [f64; 2],
    pub max: [f64; 2],
    pub step: f64,
}

impl Grid {
    /// The grid every view draws: lines every 0.5 m.
    pub const STEP: f64 = 0.5;

    /// A grid covering the points with at least `margin` metres around them, its lines on
    /// multiples of [`Grid::STEP`].
    pub fn around(points: impl IntoIterator<Item = [f64; 2]>, margin: f64) -> Grid {
        let (mut min, mut max) = ([0.0_f64; 2], [0.0_f64; 2]);
        for [x, y] in points {
            min = [min[0].min(x), min[1].min(y)];
            max = [max[0].max(x), max[1].max(y)];
        }
        let down = |v: f64| ((v - margin) / Self::STEP).floor() * Self::STEP;
        let up = |v: f64| ((v + margin) / Self::STEP).ceil() * Self::STEP;
        Grid { min: [down(min[0]), down(min[1])], max: [up(max[0]), up(max[1])], step: Self::STEP }
    }
}

/// The robot on the floor: where it stands, how far its arm reaches and what its camera covers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotMarker {
    pub pose: Pose,
    /// The arm's radius, metres (drawn as a circle on the floor).
    pub reach: f64,
    /// The camera model: height, horizontal field of view and range (drawn as a wedge).
    pub camera: Camera,
}

/// A suggested movement: the pose to drive to, drawn as a dashed path from the robot with the
/// camera's field of view from there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Suggestion {
    pub target: Pose,
}

/// Everything one frame shows, for every view.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneData {
    /// Drawn and picked in this order; on a tie the first wins.
    pub boxes: Vec<BoxItem>,
    pub grid: Grid,
    pub robot: Option<RobotMarker>,
    pub suggestion: Option<Suggestion>,
}

impl SceneData {
    /// The centre of the scene's floor and the radius (metres) of a sphere holding every box and
    /// the robot: what a camera frames.
    pub fn bounds(&self) -> ([f64; 3], f64) {
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        let mut add = |p: [f64; 3]| {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        };
        for b in &self.boxes {
            add(std::array::from_fn(|i| b.centre[i] - b.size[i] / 2.0));
            add(std::array::from_fn(|i| b.centre[i] + b.size[i] / 2.0));
        }
        if let Some(robot) = &self.robot {
            add([robot.pose.x, robot.pose.y, 0.0]);
            add([robot.pose.x, robot.pose.y, robot.camera.height]);
        }
        if lo[0] > hi[0] {
            return ([0.0; 3], 1.0);
        }
        let centre = std::array::from_fn(|i| (lo[i] + hi[i]) / 2.0);
        let radius = (0..3).map(|i| (hi[i] - lo[i]) / 2.0).map(|h| h * h).sum::<f64>().sqrt();
        (centre, radius.max(0.5))
    }
}
