//! Everything the page says about the robot's symbols, in words: the divergence badges, the
//! choices of a clarifying question, literals, actions, unmet preconditions, changes and
//! movements. Pure functions of the core's `Scene` and `Namer`, so the conversation never shows
//! a raw id.

use reconcile_core::naming::{Namer, capitalise, join_and};
use reconcile_core::pddl::Atom;
use reconcile_core::scene::Scene;
use reconcile_core::sexpr::parse_literal;
use reconcile_core::twin::{Pose, Twin};
use reconcile_core::wire::{ChangeKind, ChangeOp, Divergence, Explanation, HistoryEntry, StateChange};

/// The badge of a divergence, in the robot's words.
pub fn badge_words(divergence: Divergence) -> &'static str {
    match divergence {
        Divergence::GeneralObject => "I don't know this object",
        Divergence::False => "I can, after all",
        Divergence::SpecificObject => "I haven't seen it",
        Divergence::SpecificAction => "something is in the way",
        Divergence::GeneralAction => "I wasn't trained for this",
    }
}

/// A short name for the kind of badge, for styling (`data-kind`); never shown.
pub fn badge_kind(divergence: Divergence) -> &'static str {
    match divergence {
        Divergence::GeneralObject => "unknown-object",
        Divergence::False => "possible",
        Divergence::SpecificObject => "unseen",
        Divergence::SpecificAction => "blocked",
        Divergence::GeneralAction => "untrained",
    }
}

fn namer(scene: &Scene) -> Namer<'_> {
    Namer::new(scene, true)
}

/// Splits a rendered ground action `(grasp red_apple$1)` into its schema and arguments.
pub fn split_action(rendered: &str) -> Option<(&str, Vec<&str>)> {
    let inner = rendered.trim().strip_prefix('(')?.strip_suffix(')')?;
    let mut words = inner.split_whitespace();
    let schema = words.next()?;
    Some((schema, words.collect()))
}

/// Any object by its id: an instance of the world model, an object of the twin (which the
/// camera may see before the robot believes it), or a constant of the domain.
pub fn object_words(scene: &Scene, id: &str) -> String {
    let namer = namer(scene);
    if scene.instance(id).is_some() {
        return namer.object(id);
    }
    if let Some(truth) = scene.twin.as_ref().and_then(|t| t.truth.instances.iter().find(|i| i.id == id)) {
        return format!("the {}", namer.class(&truth.class));
    }
    namer.object(id)
}

/// The names of the objects the page lists and labels, each different from the others where a
/// class repeats: two green mugs become "the green mug on the table" and "the green mug by the
/// fridge" (the nearest furniture or obstacle of the twin), else "the green mug on the left" and
/// "on the right" seen from the robot, else "the first green mug" and "the second green mug".
/// Objects whose name is their own keep [`object_words`]. Never an id.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ObjectNames {
    /// The objects whose plain name is shared, with the name that tells them apart.
    told_apart: Vec<(String, String)>,
}

/// Furniture and obstacles are boxes at least this wide (metres); smaller things are not places.
const LANDMARK_WIDTH: f64 = 0.3;
/// Two bearings closer than this (degrees) do not tell left from right.
const SIDE_DEGREES: f64 = 3.0;

impl ObjectNames {
    /// The names of every object the scene knows (the world model's, then the twin's), told apart
    /// from `base` (`[x, y, yaw_degrees]`; the twin's own base when `None`).
    pub fn new(scene: &Scene, base: Option<[f64; 3]>) -> Self {
        let mut ids: Vec<String> =
            scene.file.world_model.instances.iter().map(|i| i.id.trim().to_lowercase()).collect();
        if let Some(twin) = &scene.twin {
            for instance in &twin.truth.instances {
                let id = instance.id.trim().to_lowercase();
                if !ids.contains(&id) {
                    ids.push(id);
                }
            }
        }
        let plain: Vec<String> = ids.iter().map(|id| object_words(scene, id)).collect();
        let twin = scene.twin.as_ref().map(Twin::new);
        let mut told_apart = Vec::new();
        let mut done: Vec<&str> = Vec::new();
        for name in &plain {
            if done.contains(&name.as_str()) {
                continue;
            }
            done.push(name);
            let group: Vec<&str> =
                ids.iter().zip(&plain).filter(|(_, p)| *p == name).map(|(id, _)| id.as_str()).collect();
            if group.len() < 2 {
                continue;
            }
            let names = twin
                .as_ref()
                .and_then(|twin| by_place(scene, twin, &group, name).or_else(|| by_side(twin, base, &group, name)))
                .unwrap_or_else(|| by_order(&group, name));
            told_apart.extend(group.iter().map(|id| (*id).to_owned()).zip(names));
        }
        ObjectNames { told_apart }
    }

    /// The name of an object (an instance id of the world model or of the twin).
    pub fn name(&self, scene: &Scene, id: &str) -> String {
        let key = id.trim().to_lowercase();
        match self.told_apart.iter().find(|(known, _)| *known == key) {
            Some((_, name)) => name.clone(),
            None => object_words(scene, id),
        }
    }

    /// The telling name of an object whose class repeats, if it is one.
    pub fn told_apart(&self, id: &str) -> Option<&str> {
        let key = id.trim().to_lowercase();
        self.told_apart.iter().find(|(known, _)| *known == key).map(|(_, name)| name.as_str())
    }
}

/// "the green mug on the table", "the green mug by the fridge": each by the nearest piece of
/// furniture or obstacle, when that tells every one of them apart.
fn by_place(scene: &Scene, twin: &Twin, group: &[&str], name: &str) -> Option<Vec<String>> {
    let namer = namer(scene);
    let classes: Vec<&str> = group.iter().filter_map(|id| twin.object(id)).map(|o| o.class.as_str()).collect();
    // Places: obstacles, and the twin's wide objects of another class.
    let mut places: Vec<(String, [f64; 3], [f64; 3])> = twin
        .obstacles()
        .iter()
        .map(|o| (format!("the {}", namer.symbol_words(&o.name)), o.centre.into(), o.size.into()))
        .collect();
    places.extend(
        twin.objects()
            .iter()
            .filter(|o| !classes.contains(&o.class.as_str()) && o.size.x.max(o.size.y) >= LANDMARK_WIDTH)
            .map(|o| (object_words(scene, &o.id), o.centre.into(), o.size.into())),
    );
    let phrases: Vec<String> = group
        .iter()
        .map(|id| {
            let object = twin.object(id)?;
            let at: [f64; 3] = object.centre.into();
            let (place, centre, size) = places
                .iter()
                .min_by(|a, b| footprint_distance(at, a.1, a.2).total_cmp(&footprint_distance(at, b.1, b.2)))?;
            let above = footprint_distance(at, *centre, *size) == 0.0 && at[2] >= centre[2] + size[2] / 2.0;
            Some(if above { format!("{name} on {place}") } else { format!("{name} by {place}") })
        })
        .collect::<Option<_>>()?;
    let distinct = phrases.iter().enumerate().all(|(i, p)| !phrases[..i].contains(p));
    distinct.then_some(phrases)
}

/// How far a point is from a box's footprint on the floor (0 above or inside it), metres.
fn footprint_distance(at: [f64; 3], centre: [f64; 3], size: [f64; 3]) -> f64 {
    let outside = |axis: usize| ((at[axis] - centre[axis]).abs() - size[axis] / 2.0).max(0.0);
    outside(0).hypot(outside(1))
}

/// "the green mug on the left" and "on the right", seen from the robot: for two objects whose
/// bearings differ.
fn by_side(twin: &Twin, base: Option<[f64; 3]>, group: &[&str], name: &str) -> Option<Vec<String>> {
    let [first, second] = group else { return None };
    let base = base.map(Pose::from_array).unwrap_or_else(|| twin.base());
    let bearing = |id: &str| {
        let object = twin.object(id)?;
        let [dx, dy, _] = base.delta_to(&Pose::new(object.centre.x, object.centre.y, base.yaw_deg));
        Some(dy.atan2(dx).to_degrees())
    };
    let (a, b) = (bearing(first)?, bearing(second)?);
    if (a - b).abs() < SIDE_DEGREES {
        return None;
    }
    let side = |left: bool| format!("{name} on the {}", if left { "left" } else { "right" });
    Some(vec![side(a > b), side(b > a)])
}

/// "the first green mug", "the second green mug", in the order the page knows them.
fn by_order(group: &[&str], name: &str) -> Vec<String> {
    const ORDINALS: [&str; 10] =
        ["first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"];
    let bare = name.strip_prefix("the ").unwrap_or(name);
    (0..group.len())
        .map(|i| match ORDINALS.get(i) {
            Some(ordinal) => format!("the {ordinal} {bare}"),
            None => format!("{name} number {}", i + 1),
        })
        .collect()
}

/// A class as the person would say it, with the article: "the green mug".
pub fn class_words(scene: &Scene, class: &str) -> String {
    format!("the {}", namer(scene).class(class))
}

/// A rendered ground action in words: `(grasp red_apple$1)` -> "grasp the red apple".
pub fn action_words(scene: &Scene, rendered: &str) -> String {
    match split_action(rendered) {
        Some((schema, args)) => namer(scene).action(schema, &args),
        None => namer(scene).symbol_words(rendered),
    }
}

/// A literal of the state in words: `(closed microwave$5)` -> "the microwave is closed"; with
/// `truth: false` the opposite ("the microwave is open").
pub fn literal_words(scene: &Scene, literal: &str, truth: bool) -> String {
    match parse_literal(literal) {
        Ok(parsed) => namer(scene).literal(&parsed.atom, parsed.positive == truth),
        Err(_) => "a condition I cannot put into words".to_owned(),
    }
}

/// An unmet precondition as `GET /api/actions` and explanations list it (`(grasped thermos$3)`,
/// `(not (closed microwave$5))`, or a disjunction), as what the robot believes instead: "the
/// thermos is not grasped yet".
pub fn unmet_words(scene: &Scene, unmet: &str) -> String {
    if let Ok(parsed) = parse_literal(unmet) {
        return namer(scene).literal(&parsed.atom, !parsed.positive);
    }
    let inner = unmet.trim();
    if let Some(rest) = inner.strip_prefix("(or").and_then(|r| r.strip_suffix(')')) {
        let parts: Vec<String> = top_level_parts(rest).iter().map(|p| unmet_words(scene, p)).collect();
        if !parts.is_empty() {
            return join_and(&parts);
        }
    }
    "a condition of it does not hold".to_owned()
}

/// The parenthesised expressions of a list: `(a x) (not (b y))` -> `["(a x)", "(not (b y))"]`.
fn top_level_parts(text: &str) -> Vec<String> {
    let mut parts = Vec::new();
    let mut depth = 0usize;
    let mut current = String::new();
    for c in text.chars() {
        match c {
            '(' => {
                depth += 1;
                current.push(c);
            }
            ')' => {
                current.push(c);
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    parts.push(std::mem::take(&mut current).trim().to_owned());
                }
            }
            _ if depth > 0 => current.push(c),
            _ => {}
        }
    }
    parts
}

/// A change of the state in words: an added literal as it now holds, a deleted one as it no
/// longer does.
pub fn change_words(scene: &Scene, change: &StateChange) -> String {
    let words = literal_words(scene, &change.literal, change.op == ChangeOp::Add);
    if change.reason == "implied" { format!("{words} (which follows)") } else { words }
}

/// The changes of a recovery or a history entry in words, each said once: deleting `(closed x)`
/// and adding `(open x)` both read "x is open", which is said once, as asserted if either was.
pub fn changes_words(scene: &Scene, changes: &[StateChange]) -> Vec<String> {
    let mut said: Vec<(String, bool)> = Vec::new();
    for change in changes {
        let words = literal_words(scene, &change.literal, change.op == ChangeOp::Add);
        let implied = change.reason == "implied";
        match said.iter_mut().find(|(w, _)| *w == words) {
            Some(existing) => existing.1 &= implied,
            None => said.push((words, implied)),
        }
    }
    // What the person said first, then what follows from it.
    said.sort_by_key(|(_, implied)| *implied);
    said.into_iter().map(|(w, implied)| if implied { format!("{w} (which follows)") } else { w }).collect()
}

/// A literal of a state, as the atom it is, for grouping by subject.
pub fn atom_of(literal: &str) -> Option<Atom> {
    parse_literal(literal).ok().filter(|l| l.positive).map(|l| l.atom)
}

/// The choices of a clarifying question, in words, one per candidate, each different from the
/// others: candidates are classes (`mug_green`), instance ids (`mug_green$2`) or ground actions
/// (`(grasp red_apple$1)`). Two instances that would be named alike are told apart by what the
/// robot believes of each ("the green mug, which is on the table"), or by their order.
pub fn candidate_labels(scene: &Scene, candidates: &[String]) -> Vec<String> {
    let plain: Vec<String> = candidates.iter().map(|c| candidate_words(scene, c)).collect();
    let mut labels = plain.clone();
    for (i, label) in plain.iter().enumerate() {
        let twins: Vec<usize> = (0..plain.len()).filter(|&j| plain[j] == *label).collect();
        if twins.len() < 2 {
            continue;
        }
        let facts = |j: usize| -> Vec<String> {
            scene
                .atoms
                .iter()
                .filter(|a| a.args.first() == Some(&candidates[j]))
                .map(|a| namer(scene).literal(a, true))
                .collect()
        };
        let mine = facts(i);
        let others: Vec<Vec<String>> = twins.iter().filter(|&&j| j != i).map(|&j| facts(j)).collect();
        let telling = mine.iter().find(|f| others.iter().all(|o| !o.contains(f)));
        let position = twins.iter().position(|&j| j == i).unwrap_or(0);
        labels[i] = match telling {
            // "the green mug is on the table" -> "the green mug, which is on the table".
            Some(fact) => match fact.strip_prefix(label.as_str()) {
                Some(rest) => format!("{label}, which{rest}"),
                None => format!("{label} ({fact})"),
            },
            None => format!("{label} (number {})", position + 1),
        };
    }
    labels.into_iter().map(|l| capitalise(&l)).collect()
}

fn candidate_words(scene: &Scene, candidate: &str) -> String {
    if candidate.trim_start().starts_with('(') {
        return action_words(scene, candidate);
    }
    if scene.instance(candidate).is_some() {
        return namer(scene).object(candidate);
    }
    if scene.class(candidate).is_some() {
        return class_words(scene, candidate);
    }
    object_words(scene, candidate)
}

/// What the person's words were matched to, while they type: "about: the green mug · pour".
pub fn about_words(scene: &Scene, explanation: &Explanation) -> Option<String> {
    let namer = namer(scene);
    let object = match (&explanation.object_instance, &explanation.object_class, &explanation.query_object) {
        (Some(id), _, _) => Some(object_words(scene, id)),
        (None, Some(class), _) => Some(class_words(scene, class)),
        (None, None, Some(words)) => Some(format!("\u{201c}{words}\u{201d}")),
        _ => None,
    };
    let action = match (&explanation.action, &explanation.query_action) {
        (Some(schema), _) => Some(namer.verb(schema)),
        (None, Some(words)) => Some(words.clone()),
        _ => None,
    };
    match (object, action) {
        (Some(o), Some(a)) => Some(format!("about: {o} \u{b7} {a}")),
        (Some(o), None) => Some(format!("about: {o}")),
        (None, Some(a)) => Some(format!("about: {a}")),
        (None, None) => None,
    }
}

/// A movement suggestion as steps to take one after the other.
pub fn movement_steps(text: &str) -> Vec<String> {
    text.split(", then ").map(|s| capitalise(s.trim())).filter(|s| !s.is_empty()).collect()
}

/// Who made a change, for a person.
pub fn who_words(who: &str) -> String {
    match who {
        "local" => "the operator at this computer".to_owned(),
        "operator" => "an operator".to_owned(),
        "viewer" => "a viewer".to_owned(),
        "robot" => "the robot".to_owned(),
        other => other.replace(['_', '-'], " "),
    }
}

/// Why a change was made, for a person.
pub fn why_words(entry: &HistoryEntry) -> String {
    match entry.kind {
        ChangeKind::Recovery => match (&entry.rebuttal, &entry.query) {
            (Some(rebuttal), Some(query)) => format!("\u{201c}{rebuttal}\u{201d}, about \u{201c}{query}\u{201d}"),
            (Some(rebuttal), None) => format!("\u{201c}{rebuttal}\u{201d}"),
            _ => "a rebuttal".to_owned(),
        },
        ChangeKind::Undo => match entry.undoes {
            Some(id) => format!("undoing change {id}"),
            None => "an undo".to_owned(),
        },
        ChangeKind::Robot => "the robot saw it so".to_owned(),
    }
}

/// A time the server wrote (RFC 3339) in the browser's own words for dates and times.
pub fn time_words(at: &str) -> String {
    let date = js_sys::Date::new(&wasm_bindgen::JsValue::from_str(at));
    if date.get_time().is_nan() {
        return at.to_owned();
    }
    date.to_locale_string("default", &wasm_bindgen::JsValue::UNDEFINED).into()
}

/// Now, as RFC 3339 (for the conversation log).
pub fn now_rfc3339() -> String {
    js_sys::Date::new_0().to_iso_string().into()
}

/// What the person typed, as the box it was typed in calls it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Typed {
    Question,
    Rebuttal,
}

/// Why a question or a rebuttal cannot be sent as it is, in words (the core's own limits), or
/// `None` when it can. Nothing is sent and the words stay in the box to be fixed.
pub fn typed_problem(text: &str, what: Typed) -> Option<String> {
    use reconcile_core::explain::{MAX_QUERY_CHARS, QueryError, check_query};
    let (empty, thing) = match what {
        Typed::Question => ("Please type or say a question first.", "A question"),
        Typed::Rebuttal => ("Please say what is not right first.", "What you tell the robot"),
    };
    match check_query(text.trim()) {
        Ok(()) => None,
        Err(QueryError::Empty) => Some(empty.to_owned()),
        Err(QueryError::TooLong { length }) => Some(format!(
            "That is {} characters long. {thing} can be at most {} characters: please shorten it. Nothing was sent.",
            thousands(length),
            thousands(MAX_QUERY_CHARS)
        )),
        Err(other) => Some(capitalise(&format!("{other}."))),
    }
}

/// `200000` as "200,000".
pub fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, digit) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(digit);
    }
    out
}
