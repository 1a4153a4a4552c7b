//! From the core's scene to what the renderer draws: the objects the robot believes in as solid
//! boxes named as a person would, what is really there but not believed as ghosts, the obstacles,
//! the robot and a suggested movement. The UI calls [`scene_data`] and nothing else.

use super::data::{BoxItem, BoxStyle, Grid, Rgba, RobotMarker, SceneData, Suggestion};
use reconcile_core::naming::Namer;
use reconcile_core::scene::{InstanceEntry, Scene};
use reconcile_core::twin::{Pose, Twin};
use serde_json::Value;
use std::collections::HashSet;

/// What the page wants shown besides the scene itself.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SceneOptions {
    /// The robot's base now, `[x, y, yaw_degrees]` (the server's robot report); the twin's file
    /// pose when `None`.
    pub base: Option<[f64; 3]>,
    /// The instance id (or obstacle name) the conversation is about.
    pub highlighted: Option<String>,
    /// Whether to show the twin's truth: objects that are there but not in the robot's model.
    pub show_truth: bool,
    /// A suggested movement, `[dx, dy, dyaw_degrees]` in the robot's frame at its base (the
    /// `base_delta` of a movement suggestion).
    pub suggested_delta: Option<[f64; 3]>,
}

/// How a box without a size of its own is drawn (metres).
const DEFAULT_SIZE: [f64; 3] = [0.1, 0.1, 0.1];
/// How opaque ghosts are, and a highlighted ghost.
const GHOST_ALPHA: f32 = 0.3;
const HIGHLIGHTED_GHOST_ALPHA: f32 = 0.45;

/// The scene as the renderer draws it. Boxes come in the twin's order (truth objects, then
/// objects known only from the world model, then obstacles), so that picking breaks ties as
/// perception does.
pub fn scene_data(scene: &Scene, options: &SceneOptions) -> SceneData {
    let namer = Namer::new(scene, true);
    let twin = scene.twin.as_ref().map(Twin::new);
    let highlighted = options.highlighted.as_deref().map(|h| h.trim().to_lowercase());
    let is_highlighted = |id: &str| highlighted.as_deref() == Some(id);
    // Colour words may be in the class's symbol, its plain name, its description or its type.
    let colour_of = |class: &str| {
        let entry = scene.class(class);
        let description = entry.and_then(|c| c.description.as_deref()).unwrap_or("");
        let ty = entry.map_or("", |c| c.ty.as_str());
        class_colour(class, &[class, &namer.class(class), description, ty])
    };
    let mut boxes = Vec::new();
    let mut drawn: HashSet<&str> = HashSet::new();

    if let Some(twin) = &twin {
        for object in twin.objects() {
            let believed = scene.instance(&object.id).is_some();
            if !believed && !options.show_truth {
                continue;
            }
            let colour = colour_of(&object.class);
            let (style, colour) = match (believed, is_highlighted(&object.id)) {
                (true, false) => (BoxStyle::Solid, colour),
                (true, true) => (BoxStyle::Highlighted, colour),
                (false, false) => (BoxStyle::Ghost, colour.with_alpha(GHOST_ALPHA)),
                (false, true) => (BoxStyle::Highlighted, colour.with_alpha(HIGHLIGHTED_GHOST_ALPHA)),
            };
            drawn.insert(object.id.as_str());
            boxes.push(BoxItem {
                id: Some(object.id.clone()),
                centre: object.centre.into(),
                size: object.size.into(),
                colour,
                style,
                label: Some(namer.class(&object.class)),
            });
        }
    }
    // Objects the robot believes in that the twin does not have, where the world model says.
    for entry in &scene.file.world_model.instances {
        let id = entry.id.trim().to_lowercase();
        if drawn.contains(id.as_str()) {
            continue;
        }
        let Some(centre) = extra_triple(entry, "position") else { continue };
        let class = entry.class.trim().to_lowercase();
        let style = if is_highlighted(&id) { BoxStyle::Highlighted } else { BoxStyle::Solid };
        boxes.push(BoxItem {
            colour: colour_of(&class),
            label: Some(namer.class(&class)),
            id: Some(id),
            centre,
            size: extra_triple(entry, "size").filter(|s| s.iter().all(|v| *v > 0.0)).unwrap_or(DEFAULT_SIZE),
            style,
        });
    }
    if let Some(twin) = &twin {
        for obstacle in twin.obstacles() {
            let style = if is_highlighted(&obstacle.name.trim().to_lowercase()) {
                BoxStyle::Highlighted
            } else {
                BoxStyle::Obstacle
            };
            boxes.push(BoxItem {
                id: Some(obstacle.name.clone()),
                centre: obstacle.centre.into(),
                size: obstacle.size.into(),
                colour: OBSTACLE,
                style,
                label: Some(namer.symbol_words(&obstacle.name)),
            });
        }
    }

    let robot = twin.as_ref().map(|t| RobotMarker {
        pose: options.base.map(Pose::from_array).unwrap_or_else(|| t.base()),
        reach: t.reach(),
        camera: t.camera(),
    });
    let suggestion = robot.zip(options.suggested_delta).map(|(r, delta)| Suggestion { target: r.pose.moved(delta) });
    let footprints = boxes
        .iter()
        .flat_map(|b| {
            let [x, y, _] = b.centre;
            let [w, d, _] = b.size;
            [[x - w / 2.0, y - d / 2.0], [x + w / 2.0, y + d / 2.0]]
        })
        .chain(robot.iter().map(|r| [r.pose.x, r.pose.y]))
        .chain(suggestion.iter().map(|s| [s.target.x, s.target.y]));
    let grid = Grid::around(footprints, 1.0);
    SceneData { boxes, grid, robot, suggestion }
}

/// A field of an instance's entry holding three numbers (`position`, `size`).
fn extra_triple(entry: &InstanceEntry, field: &str) -> Option<[f64; 3]> {
    let Value::Array(values) = entry.extra.get(field)? else { return None };
    let numbers: Vec<f64> = values.iter().filter_map(Value::as_f64).collect();
    <[f64; 3]>::try_from(numbers).ok().filter(|n| n.iter().all(|v| v.is_finite()))
}

const OBSTACLE: Rgba = Rgba::rgb8(0x8d, 0x93, 0x9b);

/// Colour words a class or its description may hold.
const COLOUR_WORDS: &[(&str, Rgba)] = &[
    ("red", Rgba::rgb8(0xd6, 0x45, 0x41)),
    ("green", Rgba::rgb8(0x3a, 0xa3, 0x5b)),
    ("blue", Rgba::rgb8(0x3b, 0x73, 0xc4)),
    ("lilac", Rgba::rgb8(0xb4, 0x9a, 0xd8)),
    ("purple", Rgba::rgb8(0x8e, 0x5c, 0xc2)),
    ("yellow", Rgba::rgb8(0xe8, 0xc5, 0x47)),
    ("orange", Rgba::rgb8(0xf0, 0x8a, 0x24)),
    ("pink", Rgba::rgb8(0xe8, 0x8a, 0xb4)),
    ("white", Rgba::rgb8(0xf0, 0xf0, 0xee)),
    ("black", Rgba::rgb8(0x3a, 0x3a, 0x3a)),
    ("grey", Rgba::rgb8(0x9a, 0x9c, 0xa0)),
    ("gray", Rgba::rgb8(0x9a, 0x9c, 0xa0)),
    ("steel", Rgba::rgb8(0xa7, 0xad, 0xb4)),
    ("brown", Rgba::rgb8(0x8b, 0x5a, 0x2b)),
    ("wood", Rgba::rgb8(0xc8, 0xa2, 0x6b)),
];

/// Colours of things whose name has no colour word, by a word of the name.
const THING_WORDS: &[(&str, Rgba)] = &[
    ("table", Rgba::rgb8(0xc8, 0xa2, 0x6b)),
    ("cabinet", Rgba::rgb8(0xb0, 0x8d, 0x62)),
    ("cupboard", Rgba::rgb8(0xb0, 0x8d, 0x62)),
    ("shelf", Rgba::rgb8(0xa0, 0x78, 0x4a)),
    ("bookshelf", Rgba::rgb8(0xa0, 0x78, 0x4a)),
    ("drawer", Rgba::rgb8(0xc7, 0xb2, 0x99)),
    ("counter", Rgba::rgb8(0xd9, 0xd4, 0xc7)),
    ("microwave", Rgba::rgb8(0x9a, 0xa3, 0xab)),
    ("oven", Rgba::rgb8(0x7d, 0x84, 0x8c)),
    ("television", Rgba::rgb8(0x44, 0x48, 0x50)),
    ("banana", Rgba::rgb8(0xe8, 0xc5, 0x47)),
    ("lemon", Rgba::rgb8(0xe8, 0xd8, 0x47)),
    ("bread", Rgba::rgb8(0xc9, 0x8e, 0x4f)),
    ("toast", Rgba::rgb8(0xc9, 0x8e, 0x4f)),
    ("pineapple", Rgba::rgb8(0xd9, 0xa4, 0x2e)),
    ("plant", Rgba::rgb8(0x4f, 0x8a, 0x3c)),
    ("monstera", Rgba::rgb8(0x4f, 0x8a, 0x3c)),
    ("ficus", Rgba::rgb8(0x4f, 0x8a, 0x3c)),
    ("curtain", Rgba::rgb8(0xc9, 0xb8, 0xe0)),
    ("book", Rgba::rgb8(0x9c, 0x4a, 0x3c)),
    ("lamp", Rgba::rgb8(0xe6, 0xd7, 0xa3)),
    ("sofa", Rgba::rgb8(0x8a, 0x8f, 0x99)),
    ("remote", Rgba::rgb8(0x3a, 0x3a, 0x3a)),
    ("glasses", Rgba::rgb8(0x5a, 0x5a, 0x6a)),
    ("bottle", Rgba::rgb8(0x7f, 0xa7, 0xc9)),
    ("mug", Rgba::rgb8(0xe0, 0xdc, 0xd0)),
    ("plate", Rgba::rgb8(0xf0, 0xf0, 0xee)),
    ("bowl", Rgba::rgb8(0xf0, 0xf0, 0xee)),
    ("fruit", Rgba::rgb8(0xe0, 0x9a, 0x3a)),
    ("sponge", Rgba::rgb8(0xe8, 0xd8, 0x47)),
    ("knife", Rgba::rgb8(0xa7, 0xad, 0xb4)),
];

/// A fallback palette, chosen by the class's name so a class keeps its colour.
const PALETTE: &[Rgba] = &[
    Rgba::rgb8(0x5b, 0x8d, 0xb8),
    Rgba::rgb8(0xd0, 0x8c, 0x5b),
    Rgba::rgb8(0x6f, 0xa8, 0x7a),
    Rgba::rgb8(0xb5, 0x6f, 0x9e),
    Rgba::rgb8(0xc2, 0xb2, 0x5a),
    Rgba::rgb8(0x7a, 0x7f, 0xc4),
];

/// A colour for a class: the first colour word of its names ("mug_green", "grey sofa"), else the
/// first word naming a kind of thing ("coffee table"), else one of a palette by the class's symbol.
fn class_colour(class: &str, names: &[&str]) -> Rgba {
    let words: Vec<String> =
        names.iter().flat_map(|n| n.split(|c: char| !c.is_alphanumeric())).map(str::to_lowercase).collect();
    let find = |table: &[(&str, Rgba)]| {
        words.iter().find_map(|w| table.iter().find(|(word, _)| word == w).map(|(_, colour)| *colour))
    };
    find(COLOUR_WORDS).or_else(|| find(THING_WORDS)).unwrap_or_else(|| {
        let hash = class.bytes().fold(0_usize, |h, b| h.wrapping_mul(31).wrapping_add(usize::from(b)));
        PALETTE[hash % PALETTE.len()]
    })
}
