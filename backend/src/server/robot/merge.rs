//! Corrections stay: how a world model the robot reports is merged with the person's corrections
//! (docs/CONTRACT.md section 5.7). Pure functions of values; the live model calls them while it
//! holds the writers' lock.
//!
//! **The rule.** A correction (a literal or an instance a recovery changed, or one an operator's
//! undo of a robot change put back) stands until the robot reports *fresh evidence* about the
//! same fact. The robot's report of a fact is fresh when its own value of that fact changed since
//! its previous report (it saw something happen), or when the report acknowledges the change that
//! made the correction (`acknowledged_change` at or after it: the robot applied the correction and
//! still sees otherwise). A report that repeats the value the robot held before is stale and leaves
//! the correction in place; so is the first report after the server starts, which has no earlier
//! report to compare with. A fresh report that contradicts the correction is adopted and
//! recorded as a conflict, and the correction is settled. A report that agrees changes nothing;
//! the correction stays on record (so that the robot seeing otherwise later is a conflict, not a
//! silent change) until the robot acknowledges the change that made it. An undo withdraws it.

use reconcile_core::recover::WorldDelta;
use reconcile_core::scene::WorldModelFile;
use reconcile_core::sexpr::parse_atom;
use reconcile_core::wire::{ChangeKind, ChangeOp, CorrectionConflict};
use std::collections::{BTreeMap, HashSet};

/// The form facts are compared in: `(Closed  Microwave$5)` is `(closed microwave$5)`.
pub fn canonical(literal: &str) -> String {
    parse_atom(literal).map(|atom| atom.to_string()).unwrap_or_else(|_| literal.trim().to_lowercase())
}

fn canonical_id(id: &str) -> String {
    id.trim().to_lowercase()
}

/// One fact the person corrected, as it stands.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Correction {
    /// The literal holds (the instance is there).
    holds: bool,
    /// The change that made it.
    change: i64,
    /// The correction of the same fact it replaced, if any (so undoing this one brings that one
    /// back; one level is kept).
    replaced: Option<(bool, i64)>,
}

/// The corrections in force, by fact.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Corrections {
    literals: BTreeMap<String, Correction>,
    instances: BTreeMap<String, Correction>,
}

/// Which facts a robot report speaks of: its literals and instance ids, canonical.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Observed {
    state: HashSet<String>,
    instances: HashSet<String>,
}

impl Observed {
    pub fn of(model: &WorldModelFile) -> Observed {
        Observed {
            state: model.state.iter().map(|l| canonical(l)).collect(),
            instances: model.instances.iter().map(|i| canonical_id(&i.id)).collect(),
        }
    }
}

/// A robot report merged with the corrections.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// The world model to adopt: the robot's, with the corrections that stand.
    pub model: WorldModelFile,
    /// Corrections the robot's fresh observations overrode.
    pub conflicts: Vec<CorrectionConflict>,
    /// Corrections kept against a stale report: (fact, the change that made the correction).
    pub kept: Vec<(String, i64)>,
    /// Facts whose corrections are settled by this report (acknowledged, or overridden).
    settled_literals: Vec<String>,
    settled_instances: Vec<String>,
}

fn flip(op: ChangeOp) -> bool {
    op == ChangeOp::Add
}

impl Corrections {
    #[cfg(test)]
    pub fn is_empty(&self) -> bool {
        self.literals.is_empty() && self.instances.is_empty()
    }

    /// How many facts stand corrected.
    #[cfg(test)]
    pub fn len(&self) -> usize {
        self.literals.len() + self.instances.len()
    }

    /// Takes note of a committed change: `kind` and `id` are the change's, `delta` what it did;
    /// for an undo, `undone` is the kind and id of the change it reverted.
    pub fn record(&mut self, kind: ChangeKind, id: i64, delta: &WorldDelta, undone: Option<(ChangeKind, i64)>) {
        let literals = delta.state_changes.iter().map(|c| (canonical(&c.literal), flip(c.op)));
        let instances = delta
            .added_instances
            .iter()
            .map(|i| (canonical_id(&i.id), true))
            .chain(delta.removed_instances.iter().map(|i| (canonical_id(&i.id), false)));
        let facts: Vec<(bool, String, bool)> =
            literals.map(|(k, v)| (true, k, v)).chain(instances.map(|(k, v)| (false, k, v))).collect();
        for (is_literal, key, holds) in facts {
            let map = if is_literal { &mut self.literals } else { &mut self.instances };
            match (kind, undone) {
                // The person's word, or an operator putting back what the robot changed.
                (ChangeKind::Recovery, _) | (ChangeKind::Undo, Some((ChangeKind::Robot, _))) => {
                    let replaced = map.get(&key).map(|c| (c.holds, c.change));
                    map.insert(key, Correction { holds, change: id, replaced });
                }
                // A correction withdrawn: the one it replaced stands again, if any.
                (ChangeKind::Undo, Some((_, target))) => {
                    if map.get(&key).is_some_and(|c| c.change == target)
                        && let Some((holds, change)) = map.remove(&key).and_then(|c| c.replaced)
                    {
                        map.insert(key, Correction { holds, change, replaced: None });
                    }
                }
                (ChangeKind::Undo, None) => {}
                // The robot's report now holds the fact.
                (ChangeKind::Robot, _) => {
                    map.remove(&key);
                }
            }
        }
    }

    /// Merges the robot's `report` with the corrections. `live` is the live world model (where
    /// the entries of corrected instances come from), `previous` the robot's previous report, if
    /// any, and `acknowledged` the report's `acknowledged_change`.
    pub fn merge(
        &self,
        live: &WorldModelFile,
        report: &WorldModelFile,
        previous: Option<&Observed>,
        acknowledged: Option<u64>,
    ) -> Merged {
        let observed = Observed::of(report);
        let mut model = report.clone();
        let mut merged = Merged {
            model: report.clone(),
            conflicts: Vec::new(),
            kept: Vec::new(),
            settled_literals: Vec::new(),
            settled_instances: Vec::new(),
        };
        let acknowledges =
            |c: &Correction| acknowledged.is_some_and(|a| i64::try_from(a).unwrap_or(i64::MAX) >= c.change);
        for (key, correction) in &self.literals {
            let seen = observed.state.contains(key);
            let was = previous.map(|p| p.state.contains(key));
            match judge(correction, seen, was, acknowledges(correction)) {
                Verdict::Agrees => {
                    if acknowledges(correction) {
                        merged.settled_literals.push(key.clone());
                    }
                }
                Verdict::Fresh(evidence) => {
                    merged.settled_literals.push(key.clone());
                    merged.conflicts.push(conflict(key, "literal", correction, seen, evidence));
                }
                Verdict::Stale => {
                    merged.kept.push((key.clone(), correction.change));
                    if correction.holds {
                        model.state.push(key.clone());
                    } else {
                        model.state.retain(|l| canonical(l) != *key);
                    }
                }
            }
        }
        for (key, correction) in &self.instances {
            let seen = observed.instances.contains(key);
            let was = previous.map(|p| p.instances.contains(key));
            match judge(correction, seen, was, acknowledges(correction)) {
                Verdict::Agrees => {
                    if acknowledges(correction) {
                        merged.settled_instances.push(key.clone());
                    }
                }
                Verdict::Fresh(evidence) => {
                    merged.settled_instances.push(key.clone());
                    merged.conflicts.push(conflict(key, "instance", correction, seen, evidence));
                }
                Verdict::Stale => {
                    merged.kept.push((key.clone(), correction.change));
                    if correction.holds {
                        if let Some(entry) = live.instances.iter().find(|i| canonical_id(&i.id) == *key) {
                            model.instances.push(entry.clone());
                        }
                    } else {
                        model.instances.retain(|i| canonical_id(&i.id) != *key);
                    }
                }
            }
        }
        merged.model = model;
        merged
    }

    /// Forgets the corrections `merged` settled (once its model is adopted).
    pub fn settle(&mut self, merged: &Merged) {
        for key in &merged.settled_literals {
            self.literals.remove(key);
        }
        for key in &merged.settled_instances {
            self.instances.remove(key);
        }
    }
}

enum Verdict {
    Agrees,
    Fresh(&'static str),
    Stale,
}

/// What a report of one corrected fact means: `seen` is the report's value, `was` the previous
/// report's (`None`: no previous report).
fn judge(correction: &Correction, seen: bool, was: Option<bool>, acknowledges: bool) -> Verdict {
    if seen == correction.holds {
        Verdict::Agrees
    } else if acknowledges {
        Verdict::Fresh("acknowledged")
    } else if was.is_some_and(|was| was != seen) {
        Verdict::Fresh("changed")
    } else {
        Verdict::Stale
    }
}

fn conflict(key: &str, kind: &str, correction: &Correction, seen: bool, evidence: &str) -> CorrectionConflict {
    CorrectionConflict {
        subject: key.to_owned(),
        kind: kind.to_owned(),
        correction: correction.change,
        corrected: correction.holds,
        observed: seen,
        evidence: evidence.to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use reconcile_core::wire::StateChange;

    fn model(state: &[&str]) -> WorldModelFile {
        serde_json::from_value(serde_json::json!({
            "instances": [{"id": "microwave$5", "class": "microwave"}, {"id": "mug$2", "class": "mug"}],
            "state": state,
        }))
        .unwrap()
    }

    fn delta(changes: &[(ChangeOp, &str)]) -> WorldDelta {
        WorldDelta {
            state_changes: changes
                .iter()
                .map(|(op, literal)| StateChange { op: *op, literal: (*literal).into(), reason: "asserted".into() })
                .collect(),
            ..WorldDelta::default()
        }
    }

    const OPEN: &str = "(open microwave$5)";
    const CLOSED: &str = "(closed microwave$5)";

    /// The person said the microwave is open (change 1), against a robot that saw it closed.
    fn corrected() -> Corrections {
        let mut corrections = Corrections::default();
        corrections.record(ChangeKind::Recovery, 1, &delta(&[(ChangeOp::Del, CLOSED), (ChangeOp::Add, OPEN)]), None);
        corrections
    }

    /// The merged state, its conflicts as (fact, evidence), and how many corrections stay.
    fn check(
        corrections: &Corrections,
        report: &[&str],
        previous: Option<&[&str]>,
        acknowledged: Option<u64>,
    ) -> (Vec<String>, Vec<(String, String)>, usize) {
        let live = model(&[OPEN, "(hand_empty)"]);
        let previous = previous.map(|p| Observed::of(&model(p)));
        let merged = corrections.merge(&live, &model(report), previous.as_ref(), acknowledged);
        let mut state = merged.model.state.clone();
        state.sort();
        let conflicts = merged.conflicts.iter().map(|c| (c.subject.clone(), c.evidence.clone())).collect();
        let mut after = corrections.clone();
        after.settle(&merged);
        (state, conflicts, after.len())
    }

    fn strings(list: &[&str]) -> Vec<String> {
        let mut list: Vec<String> = list.iter().map(|s| (*s).to_owned()).collect();
        list.sort();
        list
    }

    #[test]
    fn a_stale_report_leaves_the_correction_standing() {
        // The robot repeats what it saw before the correction, or has no earlier report.
        for previous in [Some(&[CLOSED, "(hand_empty)"][..]), None] {
            let (state, conflicts, left) = check(&corrected(), &[CLOSED, "(hand_empty)"], previous, None);
            assert_eq!(state, strings(&[OPEN, "(hand_empty)"]), "{previous:?}");
            assert!(conflicts.is_empty());
            assert_eq!(left, 2);
        }
    }

    #[test]
    fn a_report_that_agrees_keeps_the_correction_on_record_until_acknowledged() {
        let (state, conflicts, left) = check(&corrected(), &[OPEN], Some(&[CLOSED]), None);
        assert_eq!(state, strings(&[OPEN]));
        assert!(conflicts.is_empty());
        assert_eq!(left, 2);
        let (_, conflicts, left) = check(&corrected(), &[OPEN], Some(&[CLOSED]), Some(1));
        assert!(conflicts.is_empty());
        assert_eq!(left, 0);
    }

    #[test]
    fn a_fresh_contrary_observation_is_adopted_and_is_a_conflict() {
        // The robot had seen it open, now sees it closed: its own value changed.
        let (state, conflicts, left) = check(&corrected(), &[CLOSED], Some(&[OPEN]), None);
        assert_eq!(state, strings(&[CLOSED]));
        assert_eq!(conflicts, [(CLOSED.to_owned(), "changed".to_owned()), (OPEN.to_owned(), "changed".to_owned())]);
        assert_eq!(left, 0);
    }

    #[test]
    fn an_acknowledged_correction_is_fresh_evidence() {
        let (state, conflicts, left) = check(&corrected(), &[CLOSED], Some(&[CLOSED]), Some(1));
        assert_eq!(state, strings(&[CLOSED]));
        assert_eq!(conflicts.len(), 2);
        assert!(conflicts.iter().all(|(_, evidence)| evidence == "acknowledged"));
        assert_eq!(left, 0);
        // An acknowledgement of an earlier change says nothing of this correction.
        let (state, conflicts, _) = check(&corrected(), &[CLOSED], Some(&[CLOSED]), Some(0));
        assert_eq!(state, strings(&[OPEN]));
        assert!(conflicts.is_empty());
    }

    #[test]
    fn an_undo_withdraws_the_correction_and_an_undo_of_the_robot_makes_one() {
        let mut corrections = corrected();
        let undo = delta(&[(ChangeOp::Del, OPEN), (ChangeOp::Add, CLOSED)]);
        corrections.record(ChangeKind::Undo, 2, &undo, Some((ChangeKind::Recovery, 1)));
        assert!(corrections.is_empty());
        corrections.record(ChangeKind::Robot, 3, &delta(&[(ChangeOp::Del, CLOSED), (ChangeOp::Add, OPEN)]), None);
        assert!(corrections.is_empty());
        corrections.record(ChangeKind::Undo, 4, &undo, Some((ChangeKind::Robot, 3)));
        assert_eq!(corrections.len(), 2);
        let (state, _, _) = check(&corrections, &[OPEN], Some(&[OPEN]), None);
        assert_eq!(state, strings(&[CLOSED]));
    }

    #[test]
    fn undoing_a_second_correction_brings_back_the_first() {
        let mut corrections = corrected();
        let back = delta(&[(ChangeOp::Del, OPEN), (ChangeOp::Add, CLOSED)]);
        corrections.record(ChangeKind::Recovery, 2, &back, None);
        corrections.record(
            ChangeKind::Undo,
            3,
            &delta(&[(ChangeOp::Del, CLOSED), (ChangeOp::Add, OPEN)]),
            Some((ChangeKind::Recovery, 2)),
        );
        assert_eq!(corrections, corrected());
    }

    #[test]
    fn a_corrected_instance_stays_until_the_robot_has_seen_it_go() {
        let mut corrections = Corrections::default();
        let added = WorldDelta {
            added_instances: vec![
                serde_json::from_value(serde_json::json!({"id": "bottle$9", "class": "bottle"})).unwrap(),
            ],
            ..WorldDelta::default()
        };
        corrections.record(ChangeKind::Recovery, 1, &added, None);
        let mut live = model(&[]);
        live.instances.extend(added.added_instances.clone());
        let report = model(&[]);
        let merged = corrections.merge(&live, &report, Some(&Observed::of(&report)), None);
        assert!(merged.model.instances.iter().any(|i| i.id == "bottle$9"));
        assert_eq!(merged.kept, [("bottle$9".to_owned(), 1)]);
        // It saw the bottle, then no longer does.
        let merged = corrections.merge(&live, &report, Some(&Observed::of(&live)), None);
        assert!(!merged.model.instances.iter().any(|i| i.id == "bottle$9"));
        assert_eq!(merged.conflicts[0].kind, "instance");
    }
}
