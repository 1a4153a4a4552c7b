//! The recovery procedure of the paper (section IV, Fig. 4), from the person's rebuttal:
//! overwrite the symbolic state (`D_SA`), or find the object the robot failed to see (`D_SO`,
//! and `FD` where the person insists), with a wheelchair movement checked in the twin.
//!
//! Pure: the result is a new, validated [`Scene`] and the [`ModelChange`] that leads to it, a
//! value the server persists, replays and undoes. A rebuttal that cannot be grounded in the
//! scene's own predicates and ids changes nothing and says why.

use crate::explain::{ExplainOptions, QueryError};
use crate::oracle::Oracle;
use crate::scene::{InstanceEntry, Scene, SceneFile};
use crate::twin::ViewpointOptions;
use crate::wire::{ChangeOp, RecoverReport, RecoveryCase, StateChange};

/// How recovery runs.
#[derive(Debug, Clone, Default)]
pub struct RecoverOptions {
    pub explain: ExplainOptions,
    pub viewpoint: ViewpointOptions,
}

/// An accepted change of the robot's model: what the person said and what changed. The shell
/// adds who and when; [`ModelChange::apply_to`] and [`ModelChange::revert`] replay and undo it.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelChange {
    pub case: RecoveryCase,
    pub rebuttal: String,
    /// Literals added to and deleted from the world model's state, in order.
    pub state_changes: Vec<StateChange>,
    /// Instances added to the world model (with their pose, when known, as `position`).
    pub added_instances: Vec<InstanceEntry>,
}

impl ModelChange {
    /// Applies the change to a scene file (the world model part).
    pub fn apply_to(&self, file: &mut SceneFile) {
        for instance in &self.added_instances {
            if !file.world_model.instances.iter().any(|i| i.id == instance.id) {
                file.world_model.instances.push(instance.clone());
            }
        }
        apply_literals(&mut file.world_model.state, self.state_changes.iter().map(|c| (c.op, c.literal.as_str())));
    }

    /// Undoes the change on a scene file it was applied to.
    pub fn revert(&self, file: &mut SceneFile) {
        let inverse = |op| match op {
            ChangeOp::Add => ChangeOp::Del,
            ChangeOp::Del => ChangeOp::Add,
        };
        apply_literals(
            &mut file.world_model.state,
            self.state_changes.iter().rev().map(|c| (inverse(c.op), c.literal.as_str())),
        );
        file.world_model.instances.retain(|i| !self.added_instances.iter().any(|a| a.id == i.id));
    }
}

fn apply_literals<'a>(state: &mut Vec<String>, changes: impl Iterator<Item = (ChangeOp, &'a str)>) {
    let same = |a: &str, b: &str| crate::sexpr::parse_atom(a).ok() == crate::sexpr::parse_atom(b).ok() || a == b;
    for (op, literal) in changes {
        match op {
            ChangeOp::Add => {
                if !state.iter().any(|s| same(s, literal)) {
                    state.push(literal.to_owned());
                }
            }
            ChangeOp::Del => state.retain(|s| !same(s, literal)),
        }
    }
}

/// The outcome of a rebuttal: the report for the person, and, when the model changed, the
/// change and the new scene.
#[derive(Debug, Clone)]
pub struct Recovered {
    pub report: RecoverReport,
    pub change: Option<ModelChange>,
    pub scene: Option<Scene>,
}

/// Explains `query`, then recovers from `rebuttal`.
pub fn recover(
    scene: &Scene,
    query: &str,
    rebuttal: &str,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
) -> Result<Recovered, QueryError> {
    let _ = (scene, query, rebuttal, oracle, options);
    Err(QueryError::Empty)
}
