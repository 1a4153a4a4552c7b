//! A generated household problem at the scale of the ALFRED benchmark's PDDL (about 250 objects,
//! 20 action schemas of up to 5 typed parameters, `:adl` with a constant, equality, disjunction,
//! quantifiers and conditional effects), for the grounder's tests and benchmarks.
//!
//! The domain is fixed; the problem is generated from a size and a seed, deterministically, so a
//! benchmark or a failing test can be reproduced from its two numbers. [`scene`] wraps the same
//! world as a scene, so the explanation pipeline can be measured on it.

use crate::scene::{ClassEntry, InstanceEntry, SCENE_FORMAT, SceneFile, WorldModelFile};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// The household domain: an agent (the constant `robot`) walks between locations, opens
/// receptacles, carries one item at a time, stacks, slices, heats, cools, cleans, fills and pours.
/// `near` and `receptacle-at` are static: no action changes them.
pub const DOMAIN: &str = r#"(define (domain household)
  (:requirements :adl :typing :equality :negative-preconditions :disjunctive-preconditions
                 :quantified-preconditions :conditional-effects)
  (:types
    agent location receptacle item - object
    openable surface - receptacle
    fridge microwave cabinet drawer - openable
    countertop shelf sinkbasin garbagecan - surface
    food tool vessel lamp - item
    apple bread potato - food
    knife sponge - tool
    mug bowl pot - vessel)
  (:constants robot - agent)
  (:predicates
    (at ?a - agent ?l - location)
    (near ?l1 - location ?l2 - location)
    (receptacle-at ?r - receptacle ?l - location)
    (in ?i - item ?r - receptacle)
    (on-item ?i - item ?j - item)
    (holding ?a - agent ?i - item)
    (hand-empty ?a - agent)
    (opened ?r - openable)
    (clean ?i - item)
    (hot ?i - item)
    (cold ?i - item)
    (sliced ?f - food)
    (filled ?v - vessel)
    (toggled ?m - lamp)
    (examined ?i - item)
    (handed ?i - item))

  (:action goto
    :parameters (?a - agent ?from - location ?to - location)
    :precondition (and (at ?a ?from) (near ?from ?to) (not (= ?from ?to)))
    :effect (and (at ?a ?to) (not (at ?a ?from))))

  (:action pickup-from-surface
    :parameters (?a - agent ?i - item ?r - surface ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (in ?i ?r) (hand-empty ?a)
                       (forall (?x - item) (not (on-item ?x ?i))))
    :effect (and (holding ?a ?i) (not (hand-empty ?a)) (not (in ?i ?r))
                 (forall (?j - item) (when (on-item ?i ?j) (not (on-item ?i ?j))))))

  (:action pickup-from-openable
    :parameters (?a - agent ?i - item ?r - openable ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (in ?i ?r) (opened ?r) (hand-empty ?a)
                       (forall (?x - item) (not (on-item ?x ?i))))
    :effect (and (holding ?a ?i) (not (hand-empty ?a)) (not (in ?i ?r))
                 (forall (?j - item) (when (on-item ?i ?j) (not (on-item ?i ?j))))))

  (:action put-on-surface
    :parameters (?a - agent ?i - item ?r - surface ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?i))
    :effect (and (in ?i ?r) (hand-empty ?a) (not (holding ?a ?i))))

  (:action put-in-openable
    :parameters (?a - agent ?i - item ?r - openable ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?i) (opened ?r))
    :effect (and (in ?i ?r) (hand-empty ?a) (not (holding ?a ?i))))

  (:action stack
    :parameters (?a - agent ?i - item ?j - vessel ?r - receptacle ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?i) (in ?j ?r) (not (= ?i ?j))
                       (or (not (filled ?j)) (clean ?i)))
    :effect (and (on-item ?i ?j) (in ?i ?r) (hand-empty ?a) (not (holding ?a ?i))))

  (:action open
    :parameters (?a - agent ?r - openable ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (not (opened ?r)))
    :effect (opened ?r))

  (:action close
    :parameters (?a - agent ?r - openable ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (opened ?r))
    :effect (not (opened ?r)))

  (:action heat
    :parameters (?a - agent ?i - food ?r - microwave ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?i) (not (opened ?r)))
    :effect (and (hot ?i) (not (cold ?i))))

  (:action cool
    :parameters (?a - agent ?i - item ?r - fridge ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?i) (opened ?r))
    :effect (and (cold ?i) (not (hot ?i))))

  (:action rinse
    :parameters (?a - agent ?i - item ?r - sinkbasin ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?i) (not (clean ?i)))
    :effect (clean ?i))

  (:action slice
    :parameters (?a - agent ?f - food ?k - knife ?r - receptacle ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (in ?f ?r) (holding ?a ?k) (not (sliced ?f)))
    :effect (sliced ?f))

  (:action fill
    :parameters (?a - agent ?v - vessel ?r - sinkbasin ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?v) (not (filled ?v)))
    :effect (filled ?v))

  (:action pour
    :parameters (?a - agent ?v - vessel ?w - vessel ?r - receptacle ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (holding ?a ?v) (filled ?v) (in ?w ?r)
                       (not (= ?v ?w)) (not (filled ?w)))
    :effect (and (filled ?w) (not (filled ?v))))

  (:action empty
    :parameters (?a - agent ?v - vessel ?l - location)
    :precondition (and (at ?a ?l) (holding ?a ?v) (filled ?v)
                       (exists (?r - sinkbasin) (receptacle-at ?r ?l)))
    :effect (not (filled ?v)))

  (:action scrub
    :parameters (?a - agent ?i - item ?s - sponge ?r - receptacle ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (in ?i ?r) (holding ?a ?s)
                       (or (not (clean ?i)) (hot ?i)))
    :effect (clean ?i))

  (:action toggle-on
    :parameters (?a - agent ?m - lamp ?r - receptacle ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (in ?m ?r) (not (toggled ?m)))
    :effect (toggled ?m))

  (:action toggle-off
    :parameters (?a - agent ?m - lamp ?r - receptacle ?l - location)
    :precondition (and (at ?a ?l) (receptacle-at ?r ?l) (in ?m ?r) (toggled ?m))
    :effect (not (toggled ?m)))

  (:action examine
    :parameters (?a - agent ?i - item ?l - location)
    :precondition (and (at ?a ?l) (holding ?a ?i)
                       (exists (?m - lamp ?r - receptacle)
                         (and (toggled ?m) (in ?m ?r) (receptacle-at ?r ?l))))
    :effect (examined ?i))

  (:action hand-over
    :parameters (?a - agent ?i - item)
    :precondition (and (holding ?a ?i) (= ?a robot) (imply (hot ?i) (clean ?i)))
    :effect (and (handed ?i) (hand-empty ?a) (not (holding ?a ?i)))))
"#;

/// The kinds of receptacle and of item, each with the class the scene gives it and a
/// description for the object database.
const RECEPTACLES: &[(&str, &str)] = &[
    ("countertop", "kitchen countertop"),
    ("cabinet", "kitchen cabinet"),
    ("drawer", "drawer"),
    ("shelf", "shelf"),
    ("fridge", "fridge"),
    ("sinkbasin", "sink"),
    ("microwave", "microwave oven"),
    ("garbagecan", "bin"),
];
const ITEMS: &[(&str, &str)] = &[
    ("apple", "apple"),
    ("mug", "mug"),
    ("knife", "knife"),
    ("bread", "loaf of bread"),
    ("bowl", "bowl"),
    ("sponge", "sponge"),
    ("potato", "potato"),
    ("pot", "pot"),
    ("lamp", "desk lamp"),
];

/// A small deterministic generator (SplitMix64): the same seed gives the same world everywhere.
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in `0..n` (`n > 0`).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }

    /// True with probability `percent` in 100.
    pub fn chance(&mut self, percent: u64) -> bool {
        self.next_u64() % 100 < percent
    }
}

/// A generated world: typed objects (the constant `robot` excluded) and the true atoms.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct World {
    /// (name, type) in declaration order.
    pub objects: Vec<(String, String)>,
    /// Ground atoms as PDDL text, `(in apple$12 fridge$3)`.
    pub init: Vec<String>,
}

/// A world of about `objects` objects (at least 4): a tenth of them locations on a ring, each
/// near the next two either way, a fifth receptacles, the rest items, spread at random.
pub fn world(objects: usize, seed: u64) -> World {
    let mut rng = Rng::new(seed);
    let objects = objects.max(4);
    let locations = (objects / 10).max(2);
    let receptacles = (objects / 5).max(1);
    let items = objects.saturating_sub(locations + receptacles).max(1);
    let mut out = World { objects: Vec::new(), init: Vec::new() };
    let mut id = 0;
    let mut next_id = || {
        id += 1;
        id
    };
    let location_names: Vec<String> = (0..locations).map(|_| format!("location${}", next_id())).collect();
    for name in &location_names {
        out.objects.push((name.clone(), "location".to_owned()));
    }
    let mut receptacle_names = Vec::new();
    for n in 0..receptacles {
        let (kind, _) = RECEPTACLES[n % RECEPTACLES.len()];
        let name = format!("{kind}${}", next_id());
        out.objects.push((name.clone(), kind.to_owned()));
        receptacle_names.push((name, kind));
    }
    let item_names: Vec<(String, &str)> = (0..items)
        .map(|n| {
            let (kind, _) = ITEMS[n % ITEMS.len()];
            (format!("{kind}${}", next_id()), kind)
        })
        .collect();
    for (name, kind) in &item_names {
        out.objects.push((name.clone(), (*kind).to_owned()));
    }

    let init = &mut out.init;
    init.push(format!("(at robot {})", location_names[0]));
    init.push("(hand-empty robot)".to_owned());
    for (i, from) in location_names.iter().enumerate() {
        for step in [1, 2] {
            if step < locations {
                let to = &location_names[(i + step) % locations];
                if to != from {
                    init.push(format!("(near {from} {to})"));
                    init.push(format!("(near {to} {from})"));
                }
            }
        }
    }
    // The first receptacles are all at the robot's location, so there is something to do there.
    let mut receptacle_location = Vec::new();
    for (n, (name, kind)) in receptacle_names.iter().enumerate() {
        let at = if n < RECEPTACLES.len() { 0 } else { rng.below(locations) };
        init.push(format!("(receptacle-at {name} {})", location_names[at]));
        receptacle_location.push(at);
        if matches!(*kind, "fridge" | "microwave" | "cabinet" | "drawer") && rng.chance(40) {
            init.push(format!("(opened {name})"));
        }
    }
    let mut placed: Vec<(usize, usize)> = Vec::new();
    for (n, (name, kind)) in item_names.iter().enumerate() {
        let r = rng.below(receptacle_names.len());
        init.push(format!("(in {name} {})", receptacle_names[r].0));
        // Now and then on top of a vessel already in the same receptacle.
        if let Some(&(below, _)) =
            placed.iter().find(|(b, rr)| *rr == r && matches!(item_names[*b].1, "mug" | "bowl" | "pot"))
            && rng.chance(15)
        {
            init.push(format!("(on-item {name} {})", item_names[below].0));
        }
        placed.push((n, r));
        if rng.chance(50) {
            init.push(format!("(clean {name})"));
        }
        match *kind {
            "mug" | "bowl" | "pot" if rng.chance(30) => init.push(format!("(filled {name})")),
            "lamp" if rng.chance(50) => init.push(format!("(toggled {name})")),
            "apple" | "bread" | "potato" if rng.chance(20) => init.push(format!("(hot {name})")),
            _ => {}
        }
    }
    init.sort();
    init.dedup();
    out
}

/// The world as a PDDL problem (no goal: the action graph needs none). PDDL names cannot hold
/// the `$` of scene ids, so `apple$12` is written `apple-12`.
pub fn problem(objects: usize, seed: u64) -> String {
    let mut world = world(objects, seed);
    for (name, _) in &mut world.objects {
        *name = name.replace('$', "-");
    }
    for atom in &mut world.init {
        *atom = atom.replace('$', "-");
    }
    let mut text = format!("(define (problem household-{objects}-{seed})\n  (:domain household)\n  (:objects");
    for (name, ty) in &world.objects {
        let _ = write!(text, "\n    {name} - {ty}");
    }
    text.push_str(")\n  (:init");
    for atom in &world.init {
        let _ = write!(text, "\n    {atom}");
    }
    text.push_str(")\n  (:goal (and)))\n");
    text
}

/// The world as a scene: one class per kind of receptacle and item, plus `location`, and the
/// class `kettle` (a pot) for the first pot alone, so that a query can name one item.
pub fn scene(objects: usize, seed: u64) -> SceneFile {
    let world = world(objects, seed);
    let kettle = world.objects.iter().position(|(_, ty)| ty == "pot");
    let mut database: Vec<ClassEntry> = RECEPTACLES
        .iter()
        .chain(ITEMS)
        .chain(&[("location", "place in the house"), ("kettle", "kettle")])
        .map(|(class, description)| ClassEntry {
            class: (*class).to_owned(),
            ty: Some(if *class == "kettle" { "pot" } else { *class }.to_owned()),
            description: Some((*description).to_owned()),
            extra: BTreeMap::new(),
        })
        .collect();
    database.sort_by(|a, b| a.class.cmp(&b.class));
    let instances = world
        .objects
        .iter()
        .enumerate()
        .map(|(i, (name, ty))| InstanceEntry {
            id: name.clone(),
            class: if Some(i) == kettle { "kettle".to_owned() } else { ty.clone() },
            extra: BTreeMap::new(),
        })
        .collect();
    SceneFile {
        format: SCENE_FORMAT.to_owned(),
        name: format!("household-{objects}-{seed}"),
        domain: DOMAIN.to_owned(),
        object_database: database,
        dictionary: BTreeMap::new(),
        world_model: WorldModelFile { instances, state: world.init, extra: BTreeMap::new() },
        twin: None,
        extra: BTreeMap::new(),
    }
}
