//! What the targets share: the kitchen scene, loaded once.

use reconcile_core::scene::{Scene, load_scene};
use std::sync::OnceLock;

pub fn kitchen() -> &'static Scene {
    static KITCHEN: OnceLock<Scene> = OnceLock::new();
    KITCHEN.get_or_init(|| {
        let scene = include_str!("../../../assets/scenes/kitchen.json");
        let domain = include_str!("../../../assets/scenes/kitchen.pddl");
        load_scene("kitchen.json", scene, &mut |_| Ok(domain.to_owned())).expect("the kitchen loads")
    })
}
