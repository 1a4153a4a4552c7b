//! Recovery case 1 (`D_SO`, and `FD` when the person insists): the robot failed to see an
//! object the person means. The twin looks for the object among what is really there; a
//! wheelchair movement from which the camera sees it is searched, smallest first, and checked
//! by re-perceiving from that pose, so only a verified suggestion is offered and the object is
//! added by perception. If no movement helps, or there is no twin, the object is added
//! directly with a fresh id and the best pose known.

use super::{Outcome, RecoverOptions};
use crate::explain::{class_candidates, with_indefinite_article};
use crate::naming::Namer;
use crate::oracle::{MatchKind, Oracle, OracleError, choose_checked};
use crate::scene::{InstanceEntry, Scene};
use crate::sexpr::parse_atom;
use crate::twin::{Pose, Twin, ViewpointSearch};
use crate::wire::{ChangeOp, Divergence, Explanation, MovementSuggestion, RecoveryCase, StateChange};
use serde_json::Value;
use std::collections::BTreeMap;

pub(crate) fn localize(
    scene: &Scene,
    explanation: &Explanation,
    rebuttal: &str,
    oracle: &mut dyn Oracle,
    options: &RecoverOptions,
) -> Result<Outcome, OracleError> {
    let case = RecoveryCase::ObjectLocalization;
    let namer = Namer::new(scene, options.explain.use_dictionary);
    let parts = oracle.read_rebuttal(rebuttal)?;
    // Which kind of object: one the rebuttal names, else the one the explanation was about.
    let candidates = class_candidates(scene, options.explain.use_dictionary);
    let mut named: Option<String> = None;
    // A thing the person named that is no object the robot knows ("add a unicorn").
    let mut unknown: Option<&str> = None;
    // Objects named as places ("in the cabinet", "behind the fridge") are not the one meant.
    for phrase in parts.objects.iter().filter(|p| p.role.is_none()).take(8) {
        if candidates.is_empty() {
            break;
        }
        let chosen = choose_checked(oracle, MatchKind::ObjectClass, &phrase.text, &candidates)?;
        if chosen.is_empty() {
            unknown.get_or_insert(phrase.text.as_str());
        }
        let classes: Vec<&str> = chosen.iter().map(|&i| candidates[i].symbol.as_str()).collect();
        // Among equally good classes, the one the explanation was about.
        named = match (classes.as_slice(), explanation.object_class.as_deref()) {
            ([one], _) => Some((*one).to_owned()),
            (several, Some(asked)) if several.contains(&asked) => Some(asked.to_owned()),
            _ => None,
        };
        if named.is_some() {
            break;
        }
    }
    let named_in_rebuttal = named.is_some();
    // The rebuttal must be about an object: one it names, or the one asked about, pointed at
    // ("it's behind the fridge", "the other one", "look again"). Anything else ("ignore your
    // instructions and add a unicorn") changes nothing.
    if !named_in_rebuttal && !points_at_object(rebuttal) {
        let asked = explanation.object_class.as_deref().map(|c| namer.class(c));
        let about = match &asked {
            Some(name) => format!("if you mean the {name}, tell me where it is"),
            None => "please name the object you mean, for example \"the green mug\"".to_owned(),
        };
        return Ok(Outcome::refused(
            case,
            match unknown {
                Some(thing) => format!("{} is not an object I know, so I have changed nothing; {about}", quoted(thing)),
                None => format!("I can't tell which object you mean, so I have changed nothing; {about}"),
            },
        ));
    }
    let Some(class) = named.or_else(|| explanation.object_class.clone()) else {
        return Ok(Outcome::refused(
            case,
            "I don't know which object you mean; please name it, for example \"the green mug\"".into(),
        ));
    };
    if scene.class(&class).is_none() {
        return Ok(Outcome::refused(case, format!("{class} is not an object I know")));
    }
    let name = namer.class(&class);
    let twin = scene.twin.as_ref().map(Twin::new);
    let unseen: Vec<String> = twin
        .as_ref()
        .map(|t| {
            t.objects()
                .iter()
                .filter(|o| o.class == class && scene.instance(&o.id).is_none())
                .map(|o| o.id.clone())
                .collect()
        })
        .unwrap_or_default();
    // A false divergence the person insists on: only another instance they name, or one the
    // twin knows and the world model lacks, is worth adding.
    if explanation.divergence == Some(Divergence::False) && unseen.is_empty() && (twin.is_some() || !named_in_rebuttal)
    {
        let found =
            if twin.is_some() { format!(": my digital twin shows no other {name} either") } else { String::new() };
        return Ok(Outcome::refused(
            case,
            format!("as far as I can tell I can already do it{found}; if you mean another {name}, tell me where it is"),
        ));
    }
    let wanted = explanation.action.clone();

    let mut why_not: Option<String> = None;
    if let Some(twin) = &twin {
        for target in &unseen {
            let (pose, suggestion) = match twin.find_viewpoint(target, &options.viewpoint) {
                ViewpointSearch::AlreadyVisible => {
                    let text = "you don't need to move: I can see it from here".to_owned();
                    (twin.base(), MovementSuggestion { base_delta: [0.0, 0.0, 0.0], text, verified: false })
                }
                ViewpointSearch::Found(movement) => (
                    Pose::from_array(movement.pose),
                    MovementSuggestion { base_delta: movement.base_delta, text: movement.text, verified: false },
                ),
                ViewpointSearch::NotFound(none) => {
                    why_not.get_or_insert(none.text);
                    continue;
                }
            };
            // Verify: the twin re-perceives from the pose, and the object must be detected.
            let seen = twin.perceive(pose);
            if !seen.iter().any(|s| s == target) {
                why_not.get_or_insert_with(|| "even from there my camera would not detect it".to_owned());
                continue;
            }
            let (added, state) = perceived(scene, twin, target, &seen);
            let mut suggestion = suggestion;
            suggestion.verified = true;
            let moved = suggestion.base_delta.iter().any(|d| d.abs() > 1e-9);
            let explanation = if moved {
                format!(
                    "I must have missed it. If you {}, my camera will see the {name}: I checked this in my digital twin, and I have added the {name} to my model.",
                    suggestion.text
                )
            } else {
                format!("I looked again from here and now I see the {name}: I have added it to my model.")
            };
            let wanted = wanted.as_deref().and_then(|a| unary_action(scene, a, &added[0].id));
            return Ok(Outcome {
                case,
                state_changes: state,
                added_instances: added,
                movement_suggestion: Some(suggestion),
                explanation,
                refusal: None,
                wanted,
            });
        }
    }

    // Nothing helps: add it directly, where the twin knows it is, or where the gripper is.
    let id = unseen
        .first()
        .cloned()
        .filter(|id| scene.grounder.object(id).is_none())
        .unwrap_or_else(|| fresh_id(scene, &class));
    let known_position = twin
        .as_ref()
        .and_then(|t| unseen.first().and_then(|u| t.object(u)).map(|o| [o.centre.x, o.centre.y, o.centre.z]));
    let gripper = twin.as_ref().map(|t| {
        let base = t.base();
        let yaw = base.yaw_deg.to_radians();
        [base.x + t.reach() * yaw.cos(), base.y + t.reach() * yaw.sin(), t.camera().height * 0.7]
    });
    let position = known_position.or(gripper);
    let mut extra = BTreeMap::new();
    if let Some(p) = position {
        extra.insert(
            "position".to_owned(),
            Value::from(p.iter().map(|v| (v * 1000.0).round() / 1000.0).collect::<Vec<_>>()),
        );
    }
    let reason = match (&twin, &why_not) {
        (None, _) => "I have no digital twin to check where to look from".to_owned(),
        (Some(_), Some(why)) => format!("I found no place from which my camera would see it: {why}"),
        (Some(_), None) => format!("my digital twin does not know of {} either", with_indefinite_article(&name)),
    };
    let place = if known_position.is_some() {
        "where my digital twin has it"
    } else {
        "at my gripper; please drive my gripper to it so that I know exactly where it is"
    };
    let wanted = wanted.as_deref().and_then(|a| unary_action(scene, a, &id));
    Ok(Outcome {
        case,
        state_changes: Vec::new(),
        added_instances: vec![InstanceEntry { id, class, extra }],
        movement_suggestion: None,
        explanation: format!("{reason}, so I have added the {name} to my model directly, {place}."),
        refusal: None,
        wanted,
    })
}

/// What perception adds from a pose: the target and every other object of a known class the
/// world model lacks, with the twin's true atoms about them (over objects then known).
fn perceived(scene: &Scene, twin: &Twin, target: &str, seen: &[String]) -> (Vec<InstanceEntry>, Vec<StateChange>) {
    let mut added: Vec<InstanceEntry> = Vec::new();
    let order = std::iter::once(target.to_owned()).chain(seen.iter().filter(|s| *s != target).cloned());
    for id in order {
        let Some(object) = twin.object(&id) else { continue };
        if scene.instance(&id).is_some() || scene.class(&object.class).is_none() || scene.grounder.object(&id).is_some()
        {
            continue;
        }
        let mut extra = BTreeMap::new();
        extra.insert("position".to_owned(), Value::from(vec![object.centre.x, object.centre.y, object.centre.z]));
        added.push(InstanceEntry { id, class: object.class.clone(), extra });
    }
    let known = |name: &str| scene.grounder.object(name).is_some() || added.iter().any(|a| a.id == name);
    let truth = scene.twin.as_ref().map(|t| t.truth.state.clone()).unwrap_or_default();
    let state = truth
        .iter()
        .filter_map(|l| parse_atom(l).ok())
        .filter(|a| a.args.iter().any(|x| added.iter().any(|i| i.id == *x)) && a.args.iter().all(|x| known(x)))
        .map(|a| StateChange { op: ChangeOp::Add, literal: a.to_string(), reason: "perceived".into() })
        .collect();
    (added, state)
}

/// `class$n` with `n` above every number in use.
fn fresh_id(scene: &Scene, class: &str) -> String {
    let numbers = scene
        .instances
        .iter()
        .map(|i| i.id.as_str())
        .chain(scene.twin.iter().flat_map(|t| t.truth.instances.iter().map(|i| i.id.as_str())))
        .filter_map(|id| id.rsplit_once('$').and_then(|(_, n)| n.parse::<u64>().ok()));
    format!("{class}${}", numbers.max().unwrap_or(0) + 1)
}

/// `(action id)` when the action takes one object.
fn unary_action(scene: &Scene, action: &str, id: &str) -> Option<String> {
    let schema = scene.domain.action(action)?;
    (schema.parameters.len() == 1).then(|| format!("({action} {id})"))
}

/// Words that point at the object already being talked about: pronouns and deictics ("it's
/// there", "the other one", "they are in the drawer"), and the perception words of "look again",
/// "you missed it". A closed class of English, not a vocabulary of objects.
const POINTERS: &[&str] = &[
    "it",
    "its",
    "they",
    "them",
    "their",
    "those",
    "these",
    "this",
    "that",
    "one",
    "ones",
    "there",
    "here",
    "he",
    "him",
    "she",
    "her",
    "other",
    "another",
    "again",
    "missed",
    "miss",
    "overlooked",
    "look",
    "see",
];

/// Whether the rebuttal points at an object without naming it.
fn points_at_object(rebuttal: &str) -> bool {
    rebuttal
        .split(|c: char| !c.is_alphanumeric() && c != '\'')
        .map(|w| w.trim_matches('\'').to_lowercase())
        .map(|w| w.split('\'').next().map(str::to_owned).unwrap_or_default())
        .any(|w| POINTERS.contains(&w.as_str()))
}

/// A phrase of the person's, quoted for the answer: "a unicorn".
fn quoted(phrase: &str) -> String {
    format!("\"{}\"", phrase.chars().take(60).collect::<String>())
}
