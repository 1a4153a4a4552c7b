//! A change of the world model as it is applied, stored and replayed: the literals that really
//! change and the instances added or removed. Applying a delta checks that it fits the model it
//! is applied to, so a change recorded against another scene is refused, never half-applied.

use crate::scene::{InstanceEntry, SceneFile, WorldModelFile};
use crate::sexpr::parse_atom;
use crate::wire::{ChangeOp, StateChange};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use thiserror::Error;

/// The difference between two world models (stored as JSON in the database).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WorldDelta {
    /// Deletions first, then additions; each literal really changes.
    pub state_changes: Vec<StateChange>,
    pub added_instances: Vec<InstanceEntry>,
    pub removed_instances: Vec<InstanceEntry>,
}

/// The form literals are compared in: `(Closed  Microwave$5)` and `(closed microwave$5)` are
/// the same literal.
fn canonical(literal: &str) -> String {
    parse_atom(literal).map(|atom| atom.to_string()).unwrap_or_else(|_| literal.trim().to_lowercase())
}

fn canonical_id(id: &str) -> String {
    id.trim().to_lowercase()
}

impl WorldDelta {
    /// What changed from `before` to `after`. `reasons` gives the reason of a literal's change
    /// (from the recovery's report) where one is known; otherwise `asserted`.
    pub fn between(before: &WorldModelFile, after: &WorldModelFile, reasons: &[StateChange]) -> WorldDelta {
        let reason = |op: ChangeOp, literal: &str| {
            let literal = canonical(literal);
            reasons
                .iter()
                .find(|c| c.op == op && canonical(&c.literal) == literal)
                .map_or_else(|| "asserted".to_owned(), |c| c.reason.clone())
        };
        let old: HashSet<String> = before.state.iter().map(|l| canonical(l)).collect();
        let new: HashSet<String> = after.state.iter().map(|l| canonical(l)).collect();
        let mut state_changes = Vec::new();
        let mut seen = HashSet::new();
        for literal in &before.state {
            let key = canonical(literal);
            if !new.contains(&key) && seen.insert(key) {
                state_changes.push(StateChange {
                    op: ChangeOp::Del,
                    literal: literal.clone(),
                    reason: reason(ChangeOp::Del, literal),
                });
            }
        }
        for literal in &after.state {
            let key = canonical(literal);
            if !old.contains(&key) && seen.insert(key) {
                state_changes.push(StateChange {
                    op: ChangeOp::Add,
                    literal: literal.clone(),
                    reason: reason(ChangeOp::Add, literal),
                });
            }
        }
        let ids = |model: &WorldModelFile| -> HashSet<String> {
            model.instances.iter().map(|i| canonical_id(&i.id)).collect()
        };
        let (old_ids, new_ids) = (ids(before), ids(after));
        let added_instances =
            after.instances.iter().filter(|i| !old_ids.contains(&canonical_id(&i.id))).cloned().collect();
        let removed_instances =
            before.instances.iter().filter(|i| !new_ids.contains(&canonical_id(&i.id))).cloned().collect();
        WorldDelta { state_changes, added_instances, removed_instances }
    }

    pub fn is_empty(&self) -> bool {
        self.state_changes.is_empty() && self.added_instances.is_empty() && self.removed_instances.is_empty()
    }

    /// The delta that undoes this one.
    pub fn inverse(&self) -> WorldDelta {
        let flip = |op| match op {
            ChangeOp::Add => ChangeOp::Del,
            ChangeOp::Del => ChangeOp::Add,
        };
        let mut state_changes: Vec<StateChange> = self
            .state_changes
            .iter()
            .map(|c| StateChange { op: flip(c.op), literal: c.literal.clone(), reason: "undone".into() })
            .collect();
        // Deletions first, as in every stored delta.
        state_changes.sort_by_key(|c| c.op == ChangeOp::Add);
        WorldDelta {
            state_changes,
            added_instances: self.removed_instances.clone(),
            removed_instances: self.added_instances.clone(),
        }
    }

    /// Applies the delta to a scene file's world model, checking that it fits: every deleted
    /// literal and removed instance is there, every added one is not. On a misfit the file is
    /// left unchanged and the misfit is returned.
    pub fn apply(&self, file: &mut SceneFile) -> Result<(), Misfit> {
        let model = &file.world_model;
        let state: HashSet<String> = model.state.iter().map(|l| canonical(l)).collect();
        let ids: HashSet<String> = model.instances.iter().map(|i| canonical_id(&i.id)).collect();
        for change in &self.state_changes {
            let present = state.contains(&canonical(&change.literal));
            match change.op {
                ChangeOp::Del if !present => return Err(Misfit::DeletesAbsent(change.literal.clone())),
                ChangeOp::Add if present => return Err(Misfit::AddsPresent(change.literal.clone())),
                _ => {}
            }
        }
        if let Some(instance) = self.added_instances.iter().find(|i| ids.contains(&canonical_id(&i.id))) {
            return Err(Misfit::AddsExistingInstance(instance.id.clone()));
        }
        if let Some(instance) = self.removed_instances.iter().find(|i| !ids.contains(&canonical_id(&i.id))) {
            return Err(Misfit::RemovesAbsentInstance(instance.id.clone()));
        }
        let model = &mut file.world_model;
        let removed: HashSet<String> = self.removed_instances.iter().map(|i| canonical_id(&i.id)).collect();
        model.instances.retain(|i| !removed.contains(&canonical_id(&i.id)));
        model.instances.extend(self.added_instances.iter().cloned());
        let deleted: HashSet<String> =
            self.state_changes.iter().filter(|c| c.op == ChangeOp::Del).map(|c| canonical(&c.literal)).collect();
        model.state.retain(|l| !deleted.contains(&canonical(l)));
        model.state.extend(self.state_changes.iter().filter(|c| c.op == ChangeOp::Add).map(|c| c.literal.clone()));
        Ok(())
    }
}

/// Why a delta does not fit the world model it is applied to. The model is left as it was.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum Misfit {
    #[error("it deletes {0}, which the world model does not hold")]
    DeletesAbsent(String),
    #[error("it adds {0}, which the world model already holds")]
    AddsPresent(String),
    #[error("it adds the instance {0}, which the world model already has")]
    AddsExistingInstance(String),
    #[error("it removes the instance {0}, which the world model does not have")]
    RemovesAbsentInstance(String),
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(instances: &[(&str, &str)], state: &[&str]) -> WorldModelFile {
        serde_json::from_value(serde_json::json!({
            "instances": instances.iter().map(|(id, class)| serde_json::json!({"id": id, "class": class})).collect::<Vec<_>>(),
            "state": state,
        }))
        .unwrap()
    }

    fn file(world: WorldModelFile) -> SceneFile {
        let mut file: SceneFile = serde_json::from_value(serde_json::json!({
            "format": "reconcile-scene/1", "name": "t", "domain": "(define (domain t))", "object_database": [],
            "world_model": {"instances": [], "state": []}
        }))
        .unwrap();
        file.world_model = world;
        file
    }

    #[test]
    fn a_delta_and_its_inverse_round_trip() {
        let before = model(&[("mug$1", "mug")], &["(closed microwave$5)", "(hand_empty)"]);
        let after = model(&[("mug$1", "mug"), ("apple$2", "apple")], &["(hand_empty)", "(open microwave$5)"]);
        let delta = WorldDelta::between(&before, &after, &[]);
        let ops: Vec<_> = delta.state_changes.iter().map(|c| (c.op, c.literal.as_str())).collect();
        assert_eq!(ops, [(ChangeOp::Del, "(closed microwave$5)"), (ChangeOp::Add, "(open microwave$5)")]);
        assert_eq!(delta.added_instances.len(), 1);

        let mut scene = file(before.clone());
        delta.apply(&mut scene).unwrap();
        assert!(WorldDelta::between(&scene.world_model, &after, &[]).is_empty());
        delta.inverse().apply(&mut scene).unwrap();
        assert!(WorldDelta::between(&scene.world_model, &before, &[]).is_empty());
    }

    #[test]
    fn a_delta_that_does_not_fit_changes_nothing() {
        let before = model(&[], &["(closed microwave$5)"]);
        let after = model(&[], &["(open microwave$5)"]);
        let delta = WorldDelta::between(&before, &after, &[]);
        let mut other = file(model(&[], &["(open microwave$5)"]));
        let misfit = delta.apply(&mut other).unwrap_err();
        assert_eq!(misfit, Misfit::DeletesAbsent("(closed microwave$5)".into()));
        assert!(misfit.to_string().contains("deletes (closed microwave$5)"), "{misfit}");
        assert_eq!(other.world_model.state, ["(open microwave$5)"]);
    }

    #[test]
    fn literals_compare_in_canonical_form() {
        let before = model(&[], &["(Closed  Microwave$5)"]);
        let after = model(&[], &["(closed microwave$5)"]);
        assert!(WorldDelta::between(&before, &after, &[]).is_empty());
    }
}
