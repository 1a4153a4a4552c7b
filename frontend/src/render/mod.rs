//! One wgpu renderer for the page's two 3D views, the digital twin seen from around
//! ([`OrbitCamera`]) and what the robot's camera sees ([`RobotCamera`]), and picking.
//!
//! The renderer knows nothing of the UI: it draws plain [`SceneData`] (boxes with a style and a
//! colour, the floor grid, the robot's reach and field of view, a suggested movement) from a
//! camera, only when asked. The UI builds the data with [`scene_data`] from the core's scene.
//! Labels are HTML over the canvas, placed with [`project`] or [`label_positions`]; a tap is
//! answered by [`pick`], a pure function of the same data, a camera and a pixel, which uses the
//! core's own slab test, so through the robot's camera only what the robot could see is tapped.
//!
//! ```ignore
//! let scene = render::scene_data(&core_scene, &SceneOptions { show_truth: true, ..Default::default() });
//! let mut renderer = Renderer::new(canvas).await?;    // WebGPU, or WebGL2
//! renderer.resize(width_px, height_px);
//! renderer.update(&scene);
//! let mut around = OrbitCamera::framing(&scene);
//! renderer.render(&around)?;
//! around.orbit_by_drag(dx, dy, viewport);              // on pointer moves, then render again
//! let eye = RobotCamera::of(&scene).ok_or("no twin")?; // the robot's camera view
//! let tapped: Option<String> = pick(&eye, viewport, [x, y], &scene);
//! let labels = label_positions(&around, viewport, &scene);
//! ```

mod camera;
mod data;
mod gpu;
mod mesh;
mod pick;
mod scene;

pub use camera::{OrbitCamera, RobotCamera, ViewCamera, Viewport, project, project_unclipped, ray};
pub use data::{BoxItem, BoxStyle, Grid, Rgba, RobotMarker, SceneData, Suggestion};
pub use gpu::{Backend, BackendChoice, CLEAR_RGB8, RenderError, Renderer, SOFTWARE_SCALE};
pub use pick::pick;
pub use scene::{SceneOptions, scene_data};

/// Where a box's label goes on the canvas.
#[derive(Debug, Clone, PartialEq)]
pub struct LabelPosition {
    /// The box's id, if it has one.
    pub id: Option<String>,
    pub text: String,
    pub style: BoxStyle,
    /// Pixels from the canvas's top-left corner: the middle of the box's top face.
    pub at: [f32; 2],
}

/// The labels of the boxes the camera shows (their top's middle is on the canvas), in the order
/// of the boxes.
pub fn label_positions(camera: &dyn ViewCamera, viewport: Viewport, scene: &SceneData) -> Vec<LabelPosition> {
    scene
        .boxes
        .iter()
        .filter_map(|b| {
            let text = b.label.clone()?;
            let top = [b.centre[0], b.centre[1], b.centre[2] + b.size[2].abs() / 2.0];
            let at = project(camera, viewport, top)?;
            Some(LabelPosition { id: b.id.clone(), text, style: b.style, at })
        })
        .collect()
}
