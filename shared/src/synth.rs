//! Generated kitchen worlds of any size, for benchmarks and load tests: the paper's kitchen
//! (so the paper's queries mean the same thing) plus filler instances of everyday classes.
//!
//! The object database stays the size a real robot's has (a few dozen classes); what grows is
//! the number of instances, as in a large home: many plates, books and bottles, few of each
//! kind the person names.

use crate::scene::{ClassEntry, InstanceEntry, SCENE_FORMAT, SceneFile, WorldModelFile};
use std::collections::BTreeMap;

/// The kitchen domain, inline, so a generated scene needs no file.
pub const KITCHEN_DOMAIN: &str = include_str!("../../assets/scenes/kitchen.pddl");

/// Filler classes: (class, PDDL type, description).
const FILLERS: &[(&str, &str, &str)] = &[
    ("plate_white", "plate", "white plate"),
    ("plate_blue", "plate", "blue plate"),
    ("bowl_steel", "bowl", "steel bowl"),
    ("glass_bottle", "bottle", "glass bottle"),
    ("juice_bottle", "bottle", "bottle of juice"),
    ("cup_paper", "mug", "paper cup"),
    ("mug_yellow", "mug", "yellow mug"),
    ("orange", "fruit", "orange"),
    ("pear", "fruit", "pear"),
    ("lemon", "fruit", "lemon"),
    ("toast", "bread", "slice of toast"),
    ("dish_sponge", "sponge", "dish sponge"),
    ("paring_knife", "knife", "paring knife"),
    ("drawer_small", "drawer", "small drawer"),
    ("cupboard", "cabinet", "cupboard"),
    ("oven", "appliance", "oven"),
    ("counter", "counter", "kitchen counter"),
];

/// The paper's kitchen with `instances` instances in all (at least its own seven).
pub fn kitchen_world(instances: usize) -> SceneFile {
    let mut database: Vec<ClassEntry> = [
        ("red_apple", "fruit", "red apple"),
        ("apple_green", "fruit", "green apple"),
        ("mug_green", "mug", "green ceramic mug"),
        ("mug_red", "mug", "red ceramic mug"),
        ("mug_lilac", "mug", "lilac ceramic mug"),
        ("thermos", "bottle", "steel thermos bottle"),
        ("drawer", "drawer", "kitchen drawer"),
        ("microwave", "appliance", "microwave oven"),
        ("ikea_bagganas", "cabinet", "kitchen cabinet"),
        ("table", "table", "kitchen table"),
    ]
    .iter()
    .chain(FILLERS)
    .map(|(class, ty, description)| ClassEntry {
        class: (*class).to_owned(),
        ty: Some((*ty).to_owned()),
        description: Some((*description).to_owned()),
        extra: BTreeMap::new(),
    })
    .collect();
    database.sort_by(|a, b| a.class.cmp(&b.class));

    let mut world: Vec<InstanceEntry> = Vec::new();
    let mut state: Vec<String> = vec!["(hand_empty)".into()];
    let add = |id: String, class: &str, world: &mut Vec<InstanceEntry>| {
        world.push(InstanceEntry { id, class: class.to_owned(), extra: BTreeMap::new() });
    };
    for (id, class) in [
        ("red_apple$1", "red_apple"),
        ("mug_green$2", "mug_green"),
        ("thermos$3", "thermos"),
        ("drawer$4", "drawer"),
        ("microwave$5", "microwave"),
        ("ikea_bagganas$6", "ikea_bagganas"),
        ("table$7", "table"),
    ] {
        add(id.to_owned(), class, &mut world);
    }
    state.extend(
        [
            "(on red_apple$1 table$7)",
            "(on mug_green$2 table$7)",
            "(on thermos$3 table$7)",
            "(filled thermos$3)",
            "(open drawer$4)",
            "(closed microwave$5)",
            "(closed ikea_bagganas$6)",
        ]
        .map(String::from),
    );
    for n in world.len()..instances {
        let (class, ty, _) = FILLERS[n % FILLERS.len()];
        let id = format!("{class}${}", n + 1);
        match ty {
            "drawer" | "cabinet" | "appliance" => {
                state.push(format!("({} {id})", if n % 2 == 0 { "open" } else { "closed" }));
            }
            "counter" => {}
            _ => {
                state.push(format!("(on {id} table$7)"));
                if ty == "bottle" {
                    state.push(format!("(filled {id})"));
                }
            }
        }
        add(id, class, &mut world);
    }
    SceneFile {
        format: SCENE_FORMAT.to_owned(),
        name: format!("kitchen-{instances}"),
        domain: KITCHEN_DOMAIN.to_owned(),
        object_database: database,
        dictionary: [("ikea_bagganas".to_owned(), "kitchen cabinet".to_owned())].into_iter().collect(),
        world_model: WorldModelFile { instances: world, state, extra: BTreeMap::new() },
        twin: None,
        extra: BTreeMap::new(),
    }
}
