//! The scene file of docs/CONTRACT.md section 1 (`reconcile-scene/1`): reading, validating, and the
//! loaded [`Scene`] with its action-graph grounder and state.
//!
//! Loading is all or nothing: a scene either validates completely or is refused with a
//! [`SceneError`] that names the file, the place in it and the reason. The core does no I/O,
//! so the caller passes the file's text and a way to read the PDDL file it names.

use crate::graph::{GroundError, Grounder, State};
use crate::pddl::{self, Atom, Domain};
use crate::sexpr::parse_atom;
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::fmt;

/// The only format this version reads and writes.
pub const SCENE_FORMAT: &str = "reconcile-scene/1";

/// A scene that could not be loaded: which file, where in it, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SceneError {
    pub file: String,
    pub place: String,
    pub reason: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}: {}", self.file, self.place, self.reason)
    }
}

impl std::error::Error for SceneError {}

/// The scene file as written. Unknown fields are kept (`extra`) so a scene written back out
/// loses nothing an integrator added.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SceneFile {
    pub format: String,
    #[serde(default)]
    pub name: String,
    /// A path to a PDDL domain file, relative to the scene file, or the domain text inline.
    pub domain: String,
    #[serde(default)]
    pub object_database: Vec<ClassEntry>,
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub dictionary: BTreeMap<String, String>,
    pub world_model: WorldModelFile,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twin: Option<TwinFile>,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// A class of the object database.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ClassEntry {
    pub class: String,
    /// The PDDL type of the class's instances; the class name when absent.
    #[serde(default, rename = "type", skip_serializing_if = "Option::is_none")]
    pub ty: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// The robot's beliefs: instances and true ground atoms.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WorldModelFile {
    #[serde(default)]
    pub instances: Vec<InstanceEntry>,
    #[serde(default)]
    pub state: Vec<String>,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// An instance of the world model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InstanceEntry {
    pub id: String,
    pub class: String,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// The digital twin's ground truth (optional).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TwinFile {
    pub robot: RobotFile,
    pub truth: TruthFile,
    #[serde(default)]
    pub obstacles: Vec<ObstacleFile>,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// The robot in the twin.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotFile {
    /// `[x, y, yaw_degrees]`.
    pub base: [f64; 3],
    pub camera: CameraFile,
    pub reach: f64,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// The robot's simulated camera.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CameraFile {
    pub height: f64,
    pub hfov_deg: f64,
    pub range: f64,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// What is really there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthFile {
    #[serde(default)]
    pub instances: Vec<TruthInstance>,
    #[serde(default)]
    pub state: Vec<String>,
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// An object of the twin: a box with a centre and an extent, in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruthInstance {
    pub id: String,
    pub class: String,
    pub position: [f64; 3],
    pub size: [f64; 3],
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// A fixed box of the twin that blocks the camera's view (a fridge, a wall).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObstacleFile {
    pub name: String,
    pub position: [f64; 3],
    pub size: [f64; 3],
    #[serde(flatten)]
    pub extra: BTreeMap<String, Value>,
}

/// A class of the object database, validated.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObjectClass {
    pub class: String,
    /// The PDDL type of its instances.
    pub ty: String,
    pub description: Option<String>,
}

/// An instance of the world model, validated.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Instance {
    pub id: String,
    pub class: String,
}

/// A loaded, valid scene: the robot's three models (object database, world model, action model)
/// and, if given, the twin's ground truth.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The file's name as the caller gave it, for messages.
    pub file_name: String,
    /// The file as read, kept for writing the scene back out.
    pub file: SceneFile,
    pub name: String,
    pub domain: Domain,
    pub classes: Vec<ObjectClass>,
    pub dictionary: BTreeMap<String, String>,
    pub instances: Vec<Instance>,
    /// The world model's true atoms, lower case, in file order.
    pub atoms: Vec<Atom>,
    pub grounder: Grounder,
    pub state: State,
    /// The twin's ground truth; its atoms were checked against the domain and the truth's ids.
    pub twin: Option<TwinFile>,
    /// For each class, the indices of its instances in `instances`.
    by_class: HashMap<String, Vec<usize>>,
}

impl Scene {
    /// The class of that symbol.
    pub fn class(&self, class: &str) -> Option<&ObjectClass> {
        self.classes.iter().find(|c| c.class == class)
    }

    /// The instance of that id.
    pub fn instance(&self, id: &str) -> Option<&Instance> {
        let object = self.grounder.object(id)? as usize;
        // Constants come first among the grounder's objects, then the instances in order.
        let index = object.checked_sub(self.domain.constants.len())?;
        self.instances.get(index).filter(|i| i.id == id)
    }

    /// The instances of a class, in world-model order.
    pub fn instances_of<'a>(&'a self, class: &str) -> impl Iterator<Item = &'a Instance> + 'a {
        self.by_class.get(class).into_iter().flatten().map(|&i| &self.instances[i])
    }
}

/// Loads a scene. `file_name` is used in messages; `read_file` reads a file named in the scene
/// (the PDDL domain), relative to the scene file, and answers its text or why it cannot.
pub fn load_scene(
    file_name: &str,
    text: &str,
    read_file: &mut dyn FnMut(&str) -> Result<String, String>,
) -> Result<Scene, SceneError> {
    let error =
        |place: &str, reason: String| SceneError { file: file_name.to_owned(), place: place.to_owned(), reason };

    // The format is checked first so a file of another kind gets a message about that.
    let value: Value = serde_json::from_str(text).map_err(|e| {
        error(&format!("line {}, column {}", e.line(), e.column()), format!("not valid JSON: {}", strip_position(&e)))
    })?;
    match value.get("format") {
        Some(Value::String(f)) if f == SCENE_FORMAT => {}
        Some(Value::String(f)) => {
            return Err(error("format", format!("unknown format `{f}`; this version reads `{SCENE_FORMAT}`")));
        }
        Some(_) => return Err(error("format", format!("must be the string `{SCENE_FORMAT}`"))),
        None if value.is_object() => {
            return Err(error("format", format!("missing; a scene file starts with \"format\": \"{SCENE_FORMAT}\"")));
        }
        None => return Err(error("top level", "a scene file is a JSON object".into())),
    }
    let file: SceneFile = serde_json::from_value(value)
        .map_err(|e| error("top level", format!("does not have the shape of a scene: {e}")))?;
    build_scene(file_name, file, read_file)
}

/// Validates a parsed scene file (for example one edited in memory) into a [`Scene`].
pub fn build_scene(
    file_name: &str,
    file: SceneFile,
    read_file: &mut dyn FnMut(&str) -> Result<String, String>,
) -> Result<Scene, SceneError> {
    let error =
        |place: &str, reason: String| SceneError { file: file_name.to_owned(), place: place.to_owned(), reason };

    // The action model.
    // A path never holds `(define`; the domain text always does (comments may come first).
    let inline = file.domain.to_lowercase().contains("(define");
    let (domain_text, domain_place) = if inline {
        (file.domain.clone(), "domain (inline)".to_owned())
    } else if file.domain.trim().is_empty() {
        return Err(error("domain", "empty; give a PDDL file's path or the domain text".into()));
    } else {
        let text = read_file(&file.domain)
            .map_err(|e| error("domain", format!("cannot read the domain file `{}`: {e}", file.domain)))?;
        (text, format!("domain file `{}`", file.domain))
    };
    let domain = pddl::parse_domain(&domain_text)
        .map_err(|e| error(&format!("{domain_place}, {}", place_of(&e)), e.message.clone()))?;
    build_with_domain(file_name, file, domain)
}

impl Scene {
    /// The scene with its world model (or any other part of the file) replaced by `file`'s,
    /// validated again from scratch; the parsed domain is reused, so nothing is read.
    pub fn rebuilt(&self, file: SceneFile) -> Result<Scene, SceneError> {
        build_with_domain(&self.file_name, file, self.domain.clone())
    }
}

fn build_with_domain(file_name: &str, file: SceneFile, domain: Domain) -> Result<Scene, SceneError> {
    let error =
        |place: &str, reason: String| SceneError { file: file_name.to_owned(), place: place.to_owned(), reason };

    // The object database.
    let mut classes: Vec<ObjectClass> = Vec::new();
    for (i, entry) in file.object_database.iter().enumerate() {
        let place = format!("object_database[{i}]");
        let class = entry.class.trim().to_lowercase();
        check_symbol(&class).map_err(|r| error(&format!("{place}.class"), r))?;
        if classes.iter().any(|c| c.class == class) {
            return Err(error(&format!("{place}.class"), format!("class `{class}` is listed twice")));
        }
        let ty = entry.ty.as_deref().map(|t| t.trim().to_lowercase()).unwrap_or_else(|| class.clone());
        check_symbol(&ty).map_err(|r| error(&format!("{place}.type"), r))?;
        classes.push(ObjectClass { class, ty, description: entry.description.clone() });
    }
    let class_type = |class: &str| classes.iter().find(|c| c.class == class).map(|c| c.ty.clone());

    // The world model.
    let mut instances: Vec<Instance> = Vec::new();
    let mut ids = HashSet::new();
    for (i, entry) in file.world_model.instances.iter().enumerate() {
        let place = format!("world_model.instances[{i}]");
        let id = entry.id.trim().to_lowercase();
        check_symbol(&id).map_err(|r| error(&format!("{place}.id"), r))?;
        let class = entry.class.trim().to_lowercase();
        if class_type(&class).is_none() {
            return Err(error(&format!("{place}.class"), format!("`{class}` is not a class of the object database")));
        }
        if domain.constants.iter().any(|c| c.name == id) {
            return Err(error(&format!("{place}.id"), format!("`{id}` is already a constant of the domain")));
        }
        if !ids.insert(id.clone()) {
            return Err(error(&format!("{place}.id"), format!("instance `{id}` is listed twice")));
        }
        instances.push(Instance { id, class });
    }
    let typed: Vec<(String, String)> =
        instances.iter().map(|i| (i.id.clone(), class_type(&i.class).unwrap_or_default())).collect();
    let grounder = Grounder::new(&domain, typed.iter().map(|(a, b)| (a.as_str(), b.as_str())))
        .map_err(|e| error("domain", e.to_string()))?;
    let atoms = parse_state(&file.world_model.state, "world_model.state", &grounder).map_err(|(p, r)| error(&p, r))?;
    let state = grounder.state(&atoms).map_err(|e| error("world_model.state", e.to_string()))?;

    // The twin.
    if let Some(twin) = &file.twin {
        validate_twin(twin, &domain, &classes, &instances).map_err(|(p, r)| error(&p, r))?;
    }

    let mut by_class: HashMap<String, Vec<usize>> = HashMap::new();
    for (i, instance) in instances.iter().enumerate() {
        by_class.entry(instance.class.clone()).or_default().push(i);
    }
    let dictionary = file.dictionary.iter().map(|(k, v)| (k.trim().to_lowercase(), v.trim().to_owned())).collect();
    Ok(Scene {
        file_name: file_name.to_owned(),
        name: if file.name.trim().is_empty() { "scene".to_owned() } else { file.name.clone() },
        twin: file.twin.clone(),
        file,
        domain,
        classes,
        dictionary,
        instances,
        atoms,
        grounder,
        state,
        by_class,
    })
}

fn strip_position(e: &serde_json::Error) -> String {
    let message = e.to_string();
    match message.rfind(" at line ") {
        Some(cut) => message[..cut].to_owned(),
        None => message,
    }
}

fn place_of(e: &pddl::PddlError) -> String {
    format!("line {}, column {}", e.line, e.column)
}

/// A symbol must be one name: no white space or parentheses.
fn check_symbol(symbol: &str) -> Result<(), String> {
    if symbol.is_empty() {
        return Err("is empty".into());
    }
    if let Some(c) = symbol.chars().find(|c| c.is_whitespace() || matches!(c, '(' | ')' | ';' | '"' | '?')) {
        return Err(format!("`{symbol}` contains `{c}`; a symbol is one name"));
    }
    Ok(())
}

fn parse_state(literals: &[String], place: &str, grounder: &Grounder) -> Result<Vec<Atom>, (String, String)> {
    let mut atoms = Vec::with_capacity(literals.len());
    for (i, text) in literals.iter().enumerate() {
        let here = format!("{place}[{i}]");
        let atom = parse_atom(text).map_err(|r| (here.clone(), format!("`{text}`: {r}")))?;
        grounder.check_atom(&atom).map_err(|e| (here.clone(), format!("`{text}`: {}", describe_ground_error(&e))))?;
        atoms.push(atom);
    }
    Ok(atoms)
}

fn describe_ground_error(e: &GroundError) -> String {
    match e {
        GroundError::UnknownObject(o) => {
            format!("`{o}` is neither an instance of the world model nor a constant of the domain")
        }
        other => other.to_string(),
    }
}

fn validate_twin(
    twin: &TwinFile,
    domain: &Domain,
    classes: &[ObjectClass],
    instances: &[Instance],
) -> Result<(), (String, String)> {
    let finite = |place: &str, values: &[f64]| -> Result<(), (String, String)> {
        if values.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err((place.to_owned(), "numbers must be finite".into()))
        }
    };
    let robot = &twin.robot;
    finite("twin.robot.base", &robot.base)?;
    finite("twin.robot.camera", &[robot.camera.height, robot.camera.hfov_deg, robot.camera.range])?;
    if !(robot.camera.hfov_deg > 0.0 && robot.camera.hfov_deg <= 360.0) {
        return Err(("twin.robot.camera.hfov_deg".into(), "must be in (0, 360]".into()));
    }
    if robot.camera.range <= 0.0 || !robot.camera.range.is_finite() {
        return Err(("twin.robot.camera.range".into(), "must be positive".into()));
    }
    if robot.reach <= 0.0 || !robot.reach.is_finite() {
        return Err(("twin.robot.reach".into(), "must be positive".into()));
    }
    let mut objects: Vec<(String, String)> = Vec::new();
    for (i, t) in twin.truth.instances.iter().enumerate() {
        let place = format!("twin.truth.instances[{i}]");
        let id = t.id.trim().to_lowercase();
        check_symbol(&id).map_err(|r| (format!("{place}.id"), r))?;
        check_symbol(&t.class).map_err(|r| (format!("{place}.class"), r))?;
        finite(&format!("{place}.position"), &t.position)?;
        finite(&format!("{place}.size"), &t.size)?;
        if t.size.iter().any(|s| *s <= 0.0) {
            return Err((format!("{place}.size"), "every extent must be positive".into()));
        }
        if objects.iter().any(|(o, _)| *o == id) {
            return Err((format!("{place}.id"), format!("`{id}` is listed twice")));
        }
        // The truth may hold classes the robot does not know (a toy pineapple).
        let class = t.class.trim().to_lowercase();
        let ty = classes.iter().find(|c| c.class == class).map_or(class.clone(), |c| c.ty.clone());
        objects.push((id, ty));
    }
    for (i, o) in twin.obstacles.iter().enumerate() {
        let place = format!("twin.obstacles[{i}]");
        finite(&format!("{place}.position"), &o.position)?;
        finite(&format!("{place}.size"), &o.size)?;
        if o.size.iter().any(|s| *s <= 0.0) {
            return Err((format!("{place}.size"), "every extent must be positive".into()));
        }
    }
    // Truth literals may name the world model's instances too (appliances seen by both).
    for instance in instances {
        if !objects.iter().any(|(o, _)| *o == instance.id) {
            let ty = classes.iter().find(|c| c.class == instance.class).map_or(String::new(), |c| c.ty.clone());
            objects.push((instance.id.clone(), ty));
        }
    }
    let grounder = Grounder::new(domain, objects.iter().map(|(a, b)| (a.as_str(), b.as_str())))
        .map_err(|e| ("twin.truth.instances".to_owned(), e.to_string()))?;
    parse_state(&twin.truth.state, "twin.truth.state", &grounder)?;
    Ok(())
}
