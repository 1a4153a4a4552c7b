//! The scene data turned into what the GPU draws: one instance per box (faces and outline), and
//! screen-space line segments for the floor grid, the reach circle, the field-of-view wedges and
//! the suggested path. Pure, so the renderer's input can be checked without a GPU.

use super::data::{BoxItem, BoxStyle, Grid, Rgba, RobotMarker, SceneData};
use bytemuck::{Pod, Zeroable};
use reconcile_core::twin::Pose;

/// A box: a unit cube scaled to `size` and moved to `centre`, its faces filled and its edges
/// outlined by the box shader (the outline is drawn on the faces, so boxes need no line segments).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct BoxInstance {
    pub centre: [f32; 3],
    pub size: [f32; 3],
    /// sRGB with opacity; the shader works in linear light.
    pub colour: [f32; 4],
    /// [`Shading`] as a number the shader compares.
    pub shading: f32,
    /// The outline's width in pixels (0: none), and its dashes and gaps in pixels (0: solid).
    pub outline_width: f32,
    pub outline_dash: f32,
    pub _pad: f32,
    pub outline: [f32; 4],
}

/// How the box shader fills faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Shading {
    Plain = 0,
    Hatched = 1,
    Floor = 2,
}

/// A line segment drawn `width` pixels wide, dashed with `dash`-pixel dashes and gaps (0: solid).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct Segment {
    pub a: [f32; 3],
    pub width: f32,
    pub b: [f32; 3],
    pub dash: f32,
    pub colour: [f32; 4],
}

/// The boxes to draw: the opaque ones, then the floor, then the translucent ones (drawn without
/// writing depth).
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Geometry {
    pub boxes: Vec<BoxInstance>,
    /// `boxes[..opaque]` are opaque (the floor among them).
    pub opaque: usize,
    pub segments: Vec<Segment>,
}

const FLOOR: Rgba = Rgba::rgb8(0xf6, 0xf4, 0xef);
const GRID: Rgba = Rgba::rgb8(0xd2, 0xd4, 0xd8);
const GRID_METRE: Rgba = Rgba::rgb8(0xb4, 0xb8, 0xbe);
const REACH: Rgba = Rgba::rgb8(0x2f, 0x6f, 0xb5);
const FIELD_OF_VIEW: Rgba = Rgba::rgb8(0x1f, 0x9e, 0x89);
const ROBOT: Rgba = Rgba::rgb8(0x26, 0x2b, 0x33);
const SUGGESTION: Rgba = Rgba::rgb8(0xc0, 0x4b, 0x00);
const HIGHLIGHT: Rgba = Rgba::rgb8(0xff, 0x7a, 0x00);
const OBSTACLE_EDGE: Rgba = Rgba::rgb8(0x4a, 0x4f, 0x57);

/// Floor lines are lifted this far (metres) off the floor.
const LIFT: f32 = 0.002;
/// The wheelchair's footprint on the floor, metres.
const FOOTPRINT_RADIUS: f64 = 0.35;

/// What one `update` uploads.
pub(crate) fn geometry(scene: &SceneData) -> Geometry {
    let mut boxes = Vec::with_capacity(scene.boxes.len() + 1);
    let translucent = |b: &BoxItem| b.style == BoxStyle::Ghost || b.colour.0[3] < 1.0;
    boxes.extend(scene.boxes.iter().filter(|b| !translucent(b)).map(box_instance));
    // The floor after the opaque boxes: where a box already stands, the depth test rejects the
    // floor's fragments before they are shaded (a software rasteriser shades each one it keeps).
    boxes.push(floor_instance(&scene.grid));
    let opaque = boxes.len();
    boxes.extend(scene.boxes.iter().filter(|b| translucent(b)).map(box_instance));

    let mut segments = Vec::with_capacity(512);
    grid_lines(&scene.grid, &mut segments);
    if let Some(robot) = &scene.robot {
        robot_lines(robot, &robot.pose, 0.0, &mut segments);
        if let Some(suggestion) = &scene.suggestion {
            let (from, to) = (&robot.pose, &suggestion.target);
            segments.push(segment(floor(from.x, from.y), floor(to.x, to.y), 3.0, 10.0, SUGGESTION));
            robot_lines(robot, to, 8.0, &mut segments);
        }
    }
    Geometry { boxes, opaque, segments }
}

fn floor_instance(grid: &Grid) -> BoxInstance {
    let thickness = 0.02;
    let centre = [(grid.min[0] + grid.max[0]) / 2.0, (grid.min[1] + grid.max[1]) / 2.0, -thickness / 2.0];
    let size = [grid.max[0] - grid.min[0], grid.max[1] - grid.min[1], thickness];
    BoxInstance {
        centre: centre.map(|v| v as f32),
        size: size.map(|v| v as f32),
        colour: FLOOR.0,
        shading: Shading::Floor as u8 as f32,
        outline_width: 0.0,
        outline_dash: 0.0,
        _pad: 0.0,
        outline: FLOOR.0,
    }
}

/// A box's faces and outline, by style: a thin solid outline in a darker shade (solid), a thin
/// dashed one (ghost, whose back edges show through), a thick one in the highlight colour (dashed
/// when the box is translucent), hatched faces with a dark grey outline (obstacle).
fn box_instance(b: &BoxItem) -> BoxInstance {
    let [r, g, bl, alpha] = b.colour.0;
    let darker = Rgba([r * 0.45, g * 0.45, bl * 0.45, 1.0]);
    let (outline_width, outline_dash, outline) = match b.style {
        BoxStyle::Solid => (1.5, 0.0, darker),
        BoxStyle::Ghost => (1.5, 5.0, darker),
        BoxStyle::Highlighted => (4.0, if alpha < 1.0 { 8.0 } else { 0.0 }, HIGHLIGHT),
        BoxStyle::Obstacle => (1.5, 0.0, OBSTACLE_EDGE),
    };
    let shading = if b.style == BoxStyle::Obstacle { Shading::Hatched } else { Shading::Plain };
    BoxInstance {
        centre: b.centre.map(|v| v as f32),
        size: b.size.map(|v| v.abs() as f32),
        colour: b.colour.0,
        shading: shading as u8 as f32,
        outline_width,
        outline_dash,
        _pad: 0.0,
        outline: outline.0,
    }
}

fn segment(a: [f32; 3], b: [f32; 3], width: f32, dash: f32, colour: Rgba) -> Segment {
    Segment { a, width, b, dash, colour: colour.0 }
}

fn floor(x: f64, y: f64) -> [f32; 3] {
    [x as f32, y as f32, LIFT]
}

/// The grid's lines every step, a little darker on whole metres.
fn grid_lines(grid: &Grid, out: &mut Vec<Segment>) {
    if grid.step <= 0.0 {
        return;
    }
    let colour = |v: f64| if (v.round() - v).abs() < 1e-6 { GRID_METRE } else { GRID };
    let lines = |lo: f64, hi: f64| {
        let count = ((hi - lo) / grid.step).round().max(0.0) as usize;
        (0..=count.min(2000)).map(move |i| lo + i as f64 * grid.step)
    };
    for x in lines(grid.min[0], grid.max[0]) {
        out.push(segment(floor(x, grid.min[1]), floor(x, grid.max[1]), 1.0, 0.0, colour(x)));
    }
    for y in lines(grid.min[1], grid.max[1]) {
        out.push(segment(floor(grid.min[0], y), floor(grid.max[0], y), 1.0, 0.0, colour(y)));
    }
}

/// A polyline around a circle (or an arc from `from_deg` to `to_deg`) on the floor.
fn arc(centre: [f64; 2], radius: f64, from_deg: f64, to_deg: f64, width: f32, dash: f32, colour: Rgba) -> Vec<Segment> {
    let steps = (((to_deg - from_deg).abs() / 5.0).ceil() as usize).max(2);
    let point = |i: usize| {
        let angle = (from_deg + (to_deg - from_deg) * i as f64 / steps as f64).to_radians();
        floor(centre[0] + radius * angle.cos(), centre[1] + radius * angle.sin())
    };
    (0..steps).map(|i| segment(point(i), point(i + 1), width, dash, colour)).collect()
}

/// The robot at a pose: its footprint with an arrow along the heading, the arm's reach and the
/// camera's field of view, dashed when `dash` is not 0 (a suggested pose).
fn robot_lines(robot: &RobotMarker, pose: &Pose, dash: f32, out: &mut Vec<Segment>) {
    let at = [pose.x, pose.y];
    let yaw = pose.yaw_deg;
    out.extend(arc(at, FOOTPRINT_RADIUS, 0.0, 360.0, 2.0, dash, ROBOT));
    let towards = |angle_deg: f64, length: f64| {
        let (sin, cos) = angle_deg.to_radians().sin_cos();
        floor(pose.x + length * cos, pose.y + length * sin)
    };
    let tip = towards(yaw, FOOTPRINT_RADIUS);
    let centre = floor(pose.x, pose.y);
    out.push(segment(centre, tip, 2.0, 0.0, ROBOT));
    let back = |side: f64| {
        let (sin, cos) = (yaw + side).to_radians().sin_cos();
        let base = towards(yaw, FOOTPRINT_RADIUS - 0.12);
        [base[0] + (0.06 * cos) as f32, base[1] + (0.06 * sin) as f32, LIFT]
    };
    out.push(segment(back(90.0), tip, 2.0, 0.0, ROBOT));
    out.push(segment(back(-90.0), tip, 2.0, 0.0, ROBOT));
    if dash == 0.0 {
        out.extend(arc(at, robot.reach, 0.0, 360.0, 2.0, 0.0, REACH));
    }
    // The field of view as far as the camera's range reaches along the floor.
    let half = robot.camera.hfov_deg / 2.0;
    let range = robot.camera.range;
    out.push(segment(centre, towards(yaw - half, range), 2.0, dash, FIELD_OF_VIEW));
    out.push(segment(centre, towards(yaw + half, range), 2.0, dash, FIELD_OF_VIEW));
    out.extend(arc(at, range, yaw - half, yaw + half, 2.0, dash, FIELD_OF_VIEW));
}

/// The unit cube: 24 vertices (position with corners at ±0.5, then outward normal; four to a
/// face, so each face has its own normal) and 36 indices, counter-clockwise seen from outside.
pub(crate) fn cube() -> (Vec<[f32; 3]>, Vec<u16>) {
    // The eight corners, corner `i` at +0.5 along each axis whose bit is set in `i`: shared by the
    // faces that meet there, so a software rasteriser shades eight vertices a box, not 24 (the
    // box shader finds each fragment's face and normal from its position in the box).
    let vertices: Vec<[f32; 3]> =
        (0..8_u16).map(|i| [0, 1, 2].map(|axis| if i & (1 << axis) == 0 { -0.5 } else { 0.5 })).collect();
    let index = |p: [f32; 3]| (0..3).filter(|&axis| p[axis] > 0.0).map(|axis| 1_u16 << axis).sum::<u16>();
    let mut indices = Vec::with_capacity(36);
    for axis in 0..3 {
        for sign in [-1.0_f32, 1.0] {
            // Two axes spanning the face, ordered so that u × v points out of the box.
            let (u_axis, v_axis) = ((axis + 1) % 3, (axis + 2) % 3);
            let corner = |u: f32, v: f32| {
                let mut p = [0.0_f32; 3];
                p[axis] = 0.5 * sign;
                p[u_axis] = u * 0.5;
                p[v_axis] = v * 0.5 * sign;
                index(p)
            };
            let face = [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)];
            indices.extend([0, 1, 2, 0, 2, 3].map(|k| face[k]));
        }
    }
    (vertices, indices)
}
