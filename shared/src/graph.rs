//! The action graph (docs/CONTRACT.md section 2): every action schema grounded over the world's objects
//! by type, each ground action either available or blocked by its unmet preconditions.
//!
//! Worlds may hold thousands of instances and schemas five parameters, so nothing here tries
//! every tuple of objects. The available actions are found by joins over the state's atoms
//! (`join`, shared by [`Grounder::applicable`], [`Grounder::available_actions`],
//! [`Grounder::graph`] and [`Grounder::best`] with no budget). The graph lists them in full, and
//! of the blocked actions one page of those whose static preconditions hold (the others can never
//! become available), with a count of what it left out ([`ActionGraph::omitted`]). A query
//! grounds only the schema it is about, with the objects it names bound, and [`Grounder::best`]
//! with a budget searches the remaining parameters by branch and bound: values that the state
//! supports are tried first, all unsupported values are skipped at once when they cannot beat
//! the best grounding found so far, and so is a branch whose atoms already have no match.
//! [`Grounder::exhaustive_graph`] assesses every tuple: the reference the joins are tested
//! against, for small worlds.

mod join;
pub mod relaxed;

use crate::pddl::{Atom, Condition, Domain, EffectItem, OBJECT_TYPE, Term, TypedName};
use join::{Join, Order};
use std::borrow::Cow;
use std::collections::{HashMap, HashSet};
use std::sync::Arc;
use thiserror::Error;

/// An object of the world: an instance id or a domain constant, by index.
pub type ObjectId = u32;

/// A ground action: a schema (by index) and its arguments.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct GroundAction {
    pub schema: usize,
    pub args: Vec<ObjectId>,
}

/// A ground action with the indices of its unmet precondition conjuncts (empty: available).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Assessment {
    pub action: GroundAction,
    pub unmet: Vec<usize>,
}

impl Assessment {
    pub fn is_available(&self) -> bool {
        self.unmet.is_empty()
    }
}

/// An unmet precondition: its ground text and, for a plain literal, the atom and whether the
/// atom must be true (`true`) or false (`false`) for the action to be available.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnmetCondition {
    pub text: String,
    pub literal: Option<(Atom, bool)>,
    /// For a disjunction of literals, `(or A (not B))`: the literals, any one of which would do.
    pub alternatives: Vec<(Atom, bool)>,
}

/// The whole action graph, rendered: what `reconcile actions` and `GET /api/actions` answer.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ActionGraph {
    /// Available ground actions, sorted.
    pub available: Vec<String>,
    /// Blocked ground actions, sorted, each with its unmet preconditions: one page of those whose
    /// static preconditions hold (see [`GraphPage`]).
    pub blocked: Vec<(String, Vec<String>)>,
    /// The blocked ground actions left out: those that can never become available (an unmet
    /// precondition over a static predicate) and those outside the page.
    pub omitted: u64,
}

/// Which blocked actions a graph lists: after skipping `offset` of them, at most `limit`, in the
/// order of their rendered names, among those whose static preconditions hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GraphPage {
    pub offset: usize,
    pub limit: usize,
}

impl GraphPage {
    /// The page [`Grounder::full_graph`] lists: the first [`GraphPage::DEFAULT_LIMIT`].
    pub const DEFAULT_LIMIT: usize = 10_000;
}

impl Default for GraphPage {
    fn default() -> Self {
        GraphPage { offset: 0, limit: GraphPage::DEFAULT_LIMIT }
    }
}

/// Why a world could not be grounded.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum GroundError {
    #[error("object `{0}` is declared twice")]
    DuplicateObject(String),
    #[error("object `{object}` has type `{ty}`, which the domain does not declare")]
    UnknownType { object: String, ty: String },
    #[error("`{0}` is used in the domain but is neither a constant nor an object")]
    UnknownConstant(String),
    #[error("predicate `{0}` is not declared in the domain")]
    UnknownPredicate(String),
    #[error("`{0}` is not an object of the world")]
    UnknownObject(String),
    #[error("predicate `{predicate}` takes {expected} argument(s), {found} given")]
    Arity { predicate: String, expected: usize, found: usize },
    #[error("argument {position} of `{atom}` must be of type {expected}, but `{object}` is not")]
    ArgumentType { atom: String, position: usize, expected: String, object: String },
}

#[derive(Debug, Clone)]
enum T {
    Var(usize),
    Obj(ObjectId),
}

#[derive(Debug, Clone)]
enum Cond {
    True,
    Atom(u32, Vec<T>),
    Eq(T, T),
    Not(Box<Cond>),
    And(Vec<Cond>),
    Or(Vec<Cond>),
    Imply(Box<Cond>, Box<Cond>),
    Exists(Vec<(usize, Vec<u32>)>, Box<Cond>),
    Forall(Vec<(usize, Vec<u32>)>, Box<Cond>),
}

#[derive(Debug, Clone)]
enum Eff {
    Add(u32, Vec<T>),
    Del(u32, Vec<T>),
    When(Cond, Vec<Eff>),
    Forall(Vec<(usize, Vec<u32>)>, Vec<Eff>),
}

#[derive(Debug, Clone)]
struct Schema {
    name: String,
    /// The type alternatives of each parameter.
    params: Vec<Vec<u32>>,
    /// Names of all variables: parameters first, then quantified ones.
    var_names: Vec<String>,
    /// The precondition's top-level conjuncts; each is reported on its own when unmet.
    conjuncts: Vec<Cond>,
    /// For each conjunct, the parameters it mentions (quantified variables excluded).
    conjunct_params: Vec<Vec<usize>>,
    /// For each parameter, the conjuncts that mention it.
    param_conjuncts: Vec<Vec<usize>>,
    /// For each conjunct, whether it mentions static predicates (and equality) only: no action
    /// can change whether it holds.
    static_conjunct: Vec<bool>,
    effects: Vec<Eff>,
}

/// An atom's key: the predicate id, then the argument objects.
type AtomKey = Box<[u32]>;

/// True atoms indexed for lookups and for finding the objects that support a precondition.
#[derive(Debug, Clone, Default)]
struct Index {
    atoms: HashSet<AtomKey>,
    /// (predicate, argument position, object) -> atoms with that object there.
    by_argument: HashMap<(u32, u32, ObjectId), Vec<AtomKey>>,
    by_predicate: HashMap<u32, Vec<AtomKey>>,
}

impl Index {
    fn insert(&mut self, key: AtomKey) {
        if self.atoms.contains(&key) {
            return;
        }
        let predicate = key[0];
        for (position, &object) in key[1..].iter().enumerate() {
            self.by_argument.entry((predicate, position as u32, object)).or_default().push(key.clone());
        }
        self.by_predicate.entry(predicate).or_default().push(key.clone());
        self.atoms.insert(key);
    }

    fn remove(&mut self, key: &[u32]) {
        if !self.atoms.remove(key) {
            return;
        }
        let predicate = key[0];
        for (position, &object) in key[1..].iter().enumerate() {
            if let Some(list) = self.by_argument.get_mut(&(predicate, position as u32, object)) {
                list.retain(|k| &k[..] != key);
            }
        }
        if let Some(list) = self.by_predicate.get_mut(&predicate) {
            list.retain(|k| &k[..] != key);
        }
    }
}

/// The true atoms of a world. Build one with [`Grounder::state`]; [`Grounder::apply`] makes
/// successors cheaply: they share the original atoms and record only what changed, so planning
/// on a world of thousands of atoms does not copy them at every step.
#[derive(Debug, Clone, Default)]
pub struct State {
    base: Arc<Index>,
    /// Atoms true here but not in `base`.
    added: Index,
    /// Atoms of `base` that are false here.
    deleted: HashSet<AtomKey>,
}

impl State {
    fn from_index(index: Index) -> Self {
        State { base: Arc::new(index), added: Index::default(), deleted: HashSet::new() }
    }

    fn contains(&self, key: &[u32]) -> bool {
        !self.deleted.contains(key) && (self.added.atoms.contains(key) || self.base.atoms.contains(key))
    }

    fn make_true(&mut self, key: AtomKey) {
        if !self.deleted.remove(&key) && !self.base.atoms.contains(&key) {
            self.added.insert(key);
        }
    }

    fn make_false(&mut self, key: &[u32]) {
        if self.added.atoms.contains(key) {
            self.added.remove(key);
        } else if self.base.atoms.contains(key) {
            self.deleted.insert(key.into());
        }
    }

    fn keys(&self) -> impl Iterator<Item = &AtomKey> {
        self.base.atoms.iter().filter(|k| !self.deleted.contains(*k)).chain(self.added.atoms.iter())
    }

    fn visible<'a>(&'a self, list: Option<&'a Vec<AtomKey>>) -> impl Iterator<Item = &'a AtomKey> + 'a {
        list.into_iter().flatten().filter(|k| !self.deleted.contains(*k))
    }

    /// The true atoms with `object` at argument `position` of `predicate`.
    fn with_argument(&self, predicate: u32, position: u32, object: ObjectId) -> impl Iterator<Item = &AtomKey> {
        let key = (predicate, position, object);
        self.visible(self.base.by_argument.get(&key)).chain(self.added.by_argument.get(&key).into_iter().flatten())
    }

    /// The true atoms of `predicate`.
    fn with_predicate(&self, predicate: u32) -> impl Iterator<Item = &AtomKey> {
        self.visible(self.base.by_predicate.get(&predicate))
            .chain(self.added.by_predicate.get(&predicate).into_iter().flatten())
    }

    /// At most how many true atoms have `object` at argument `position` of `predicate`.
    fn count_argument(&self, predicate: u32, position: u32, object: ObjectId) -> usize {
        let key = (predicate, position, object);
        self.base.by_argument.get(&key).map_or(0, Vec::len) + self.added.by_argument.get(&key).map_or(0, Vec::len)
    }

    /// At most how many atoms of `predicate` are true.
    fn count_predicate(&self, predicate: u32) -> usize {
        self.base.by_predicate.get(&predicate).map_or(0, Vec::len)
            + self.added.by_predicate.get(&predicate).map_or(0, Vec::len)
    }

    /// What distinguishes this state from the one it was made from by [`Grounder::apply`]: two
    /// states that share their origin are equal exactly when their differences are.
    pub fn difference(&self) -> StateDifference {
        let mut added: Vec<AtomKey> = self.added.atoms.iter().cloned().collect();
        let mut deleted: Vec<AtomKey> = self.deleted.iter().cloned().collect();
        added.sort_unstable();
        deleted.sort_unstable();
        StateDifference { added, deleted }
    }

    /// How many atoms are true.
    pub fn len(&self) -> usize {
        self.base.atoms.len() - self.deleted.len() + self.added.atoms.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The atoms a state adds to and deletes from its origin, comparable and hashable: a key for
/// the states a search has seen.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct StateDifference {
    added: Vec<AtomKey>,
    deleted: Vec<AtomKey>,
}

/// A domain compiled against a set of objects: everything needed to ground actions quickly.
#[derive(Debug, Clone)]
pub struct Grounder {
    object_names: Vec<String>,
    object_ids: HashMap<String, ObjectId>,
    /// Each object's type and all its supertypes, sorted.
    object_types: Vec<Vec<u32>>,
    type_ids: HashMap<String, u32>,
    type_names: Vec<String>,
    /// For each type id, the objects of that type or a subtype, in declaration order.
    objects_of_type: Vec<Vec<ObjectId>>,
    predicate_ids: HashMap<String, u32>,
    predicate_names: Vec<String>,
    predicate_params: Vec<Vec<Vec<u32>>>,
    /// For each predicate, whether no action's effect mentions it.
    static_predicates: Vec<bool>,
    schemas: Vec<Schema>,
}

impl Grounder {
    /// Compiles `domain` over its constants and `objects` (name, type). A type the domain does
    /// not declare is accepted as a direct subtype of `object`: such objects only fill
    /// parameters of type `object`.
    pub fn new<'a>(
        domain: &Domain,
        objects: impl IntoIterator<Item = (&'a str, &'a str)>,
    ) -> Result<Grounder, GroundError> {
        let typed: Vec<(String, Vec<String>)> =
            objects.into_iter().map(|(n, t)| (n.to_lowercase(), vec![t.to_lowercase()])).collect();
        Self::compile(domain, typed)
    }

    /// Like [`Grounder::new`] for objects that may have several types, as a problem file's
    /// `(either a b)` declares.
    pub fn with_typed_objects(domain: &Domain, objects: &[TypedName]) -> Result<Grounder, GroundError> {
        Self::compile(domain, objects.iter().map(|o| (o.name.to_lowercase(), o.types.clone())).collect())
    }

    fn compile(domain: &Domain, objects: Vec<(String, Vec<String>)>) -> Result<Grounder, GroundError> {
        let mut type_ids: HashMap<String, u32> = HashMap::new();
        let mut type_names = Vec::new();
        let mut intern_type = |name: &str, type_ids: &mut HashMap<String, u32>| -> u32 {
            if let Some(&id) = type_ids.get(name) {
                return id;
            }
            let id = type_names.len() as u32;
            type_names.push(name.to_owned());
            type_ids.insert(name.to_owned(), id);
            id
        };
        intern_type(OBJECT_TYPE, &mut type_ids);
        for (ty, parents) in &domain.types {
            intern_type(ty, &mut type_ids);
            for parent in parents {
                intern_type(parent, &mut type_ids);
            }
        }

        let mut grounder = Grounder {
            object_names: Vec::new(),
            object_ids: HashMap::new(),
            object_types: Vec::new(),
            type_ids: HashMap::new(),
            type_names: Vec::new(),
            objects_of_type: Vec::new(),
            predicate_ids: HashMap::new(),
            predicate_names: Vec::new(),
            predicate_params: Vec::new(),
            static_predicates: Vec::new(),
            schemas: Vec::new(),
        };

        let mut declared: Vec<(String, Vec<String>)> =
            domain.constants.iter().map(|c| (c.name.clone(), c.types.clone())).collect();
        declared.extend(objects);
        for (name, types) in declared {
            if grounder.object_ids.contains_key(&name) {
                return Err(GroundError::DuplicateObject(name));
            }
            let mut closure = Vec::new();
            for ty in &types {
                let ancestors = if domain.has_type(ty) {
                    domain.type_ancestors(ty)
                } else {
                    // Undeclared: a leaf under `object`.
                    [ty.clone(), OBJECT_TYPE.to_owned()].into_iter().collect()
                };
                for a in ancestors {
                    closure.push(intern_type(&a, &mut type_ids));
                }
            }
            closure.sort_unstable();
            closure.dedup();
            let id = grounder.object_names.len() as ObjectId;
            grounder.object_ids.insert(name.clone(), id);
            grounder.object_names.push(name);
            grounder.object_types.push(closure);
        }
        grounder.objects_of_type = vec![Vec::new(); type_names.len()];
        for (object, types) in grounder.object_types.iter().enumerate() {
            for &t in types {
                grounder.objects_of_type[t as usize].push(object as ObjectId);
            }
        }
        grounder.type_ids = type_ids;
        grounder.type_names = type_names;

        for p in &domain.predicates {
            let id = grounder.predicate_names.len() as u32;
            grounder.predicate_ids.insert(p.name.clone(), id);
            grounder.predicate_names.push(p.name.clone());
            let params = p.parameters.iter().map(|tn| grounder.type_list(tn)).collect();
            grounder.predicate_params.push(params);
        }
        for action in &domain.actions {
            let schema = grounder.compile_schema(action)?;
            grounder.schemas.push(schema);
        }
        let mut changed = vec![false; grounder.predicate_names.len()];
        for schema in &grounder.schemas {
            for effect in &schema.effects {
                mark_changed(effect, &mut changed);
            }
        }
        grounder.static_predicates = changed.iter().map(|c| !c).collect();
        for schema in &mut grounder.schemas {
            schema.static_conjunct =
                schema.conjuncts.iter().map(|c| only_static(c, &grounder.static_predicates)).collect();
        }
        Ok(grounder)
    }

    fn type_list(&self, typed: &TypedName) -> Vec<u32> {
        // A type no object has may be missing from the table; it then matches no object.
        typed.types.iter().map(|t| self.type_ids.get(t).copied().unwrap_or(u32::MAX)).collect()
    }

    fn compile_schema(&self, action: &crate::pddl::ActionSchema) -> Result<Schema, GroundError> {
        let mut vars: Vec<String> = action.parameters.iter().map(|p| p.name.clone()).collect();
        let params: Vec<Vec<u32>> = action.parameters.iter().map(|p| self.type_list(p)).collect();
        let mut conjuncts = Vec::new();
        flatten_and(&action.precondition, &mut |c| conjuncts.push(c.clone()));
        let conjuncts = conjuncts.iter().map(|c| self.compile_cond(c, &mut vars)).collect::<Result<Vec<_>, _>>()?;
        let conjunct_params: Vec<Vec<usize>> = conjuncts
            .iter()
            .map(|c| {
                let mut mentioned = Vec::new();
                cond_vars(c, &mut mentioned);
                mentioned.retain(|&v| v < params.len());
                mentioned.sort_unstable();
                mentioned.dedup();
                mentioned
            })
            .collect();
        let effects =
            action.effects.iter().map(|e| self.compile_effect(e, &mut vars)).collect::<Result<Vec<_>, _>>()?;
        let mut param_conjuncts = vec![Vec::new(); params.len()];
        for (c, mentioned) in conjunct_params.iter().enumerate() {
            for &p in mentioned {
                param_conjuncts[p].push(c);
            }
        }
        Ok(Schema {
            name: action.name.clone(),
            params,
            var_names: vars,
            static_conjunct: vec![false; conjuncts.len()],
            conjuncts,
            conjunct_params,
            param_conjuncts,
            effects,
        })
    }

    fn compile_term(&self, term: &Term, vars: &[String]) -> Result<T, GroundError> {
        match term {
            Term::Var(v) => vars
                .iter()
                .rposition(|n| n == v)
                .map(T::Var)
                .ok_or_else(|| GroundError::UnknownConstant(format!("?{v}"))),
            Term::Const(c) => {
                self.object_ids.get(c).map(|&id| T::Obj(id)).ok_or_else(|| GroundError::UnknownConstant(c.clone()))
            }
        }
    }

    fn predicate_id(&self, name: &str) -> Result<u32, GroundError> {
        self.predicate_ids.get(name).copied().ok_or_else(|| GroundError::UnknownPredicate(name.to_owned()))
    }

    fn bind_quantified(&self, variables: &[TypedName], vars: &mut Vec<String>) -> Vec<(usize, Vec<u32>)> {
        variables
            .iter()
            .map(|v| {
                vars.push(v.name.clone());
                (vars.len() - 1, self.type_list(v))
            })
            .collect()
    }

    fn compile_cond(&self, cond: &Condition, vars: &mut Vec<String>) -> Result<Cond, GroundError> {
        Ok(match cond {
            Condition::True => Cond::True,
            Condition::Atom { predicate, args } => Cond::Atom(
                self.predicate_id(predicate)?,
                args.iter().map(|a| self.compile_term(a, vars)).collect::<Result<_, _>>()?,
            ),
            Condition::Equal(a, b) => Cond::Eq(self.compile_term(a, vars)?, self.compile_term(b, vars)?),
            Condition::Not(inner) => Cond::Not(Box::new(self.compile_cond(inner, vars)?)),
            Condition::And(parts) => {
                Cond::And(parts.iter().map(|p| self.compile_cond(p, vars)).collect::<Result<_, _>>()?)
            }
            Condition::Or(parts) => {
                Cond::Or(parts.iter().map(|p| self.compile_cond(p, vars)).collect::<Result<_, _>>()?)
            }
            Condition::Imply(a, b) => {
                Cond::Imply(Box::new(self.compile_cond(a, vars)?), Box::new(self.compile_cond(b, vars)?))
            }
            Condition::Exists { variables, body } | Condition::Forall { variables, body } => {
                let depth = vars.len();
                let bound = self.bind_quantified(variables, vars);
                let body = Box::new(self.compile_cond(body, vars)?);
                // Keep the slots allocated (bindings index them), but hide the names from
                // later scopes by renaming.
                for name in &mut vars[depth..] {
                    name.insert(0, '\u{0}');
                }
                if matches!(cond, Condition::Exists { .. }) {
                    Cond::Exists(bound, body)
                } else {
                    Cond::Forall(bound, body)
                }
            }
        })
    }

    fn compile_effect(&self, effect: &EffectItem, vars: &mut Vec<String>) -> Result<Eff, GroundError> {
        Ok(match effect {
            EffectItem::Add(a) => Eff::Add(
                self.predicate_id(&a.predicate)?,
                a.args.iter().map(|t| self.compile_term(t, vars)).collect::<Result<_, _>>()?,
            ),
            EffectItem::Del(a) => Eff::Del(
                self.predicate_id(&a.predicate)?,
                a.args.iter().map(|t| self.compile_term(t, vars)).collect::<Result<_, _>>()?,
            ),
            EffectItem::When { condition, effects } => Eff::When(
                self.compile_cond(condition, vars)?,
                effects.iter().map(|e| self.compile_effect(e, vars)).collect::<Result<_, _>>()?,
            ),
            EffectItem::Forall { variables, effects } => {
                let depth = vars.len();
                let bound = self.bind_quantified(variables, vars);
                let effects = effects.iter().map(|e| self.compile_effect(e, vars)).collect::<Result<_, _>>()?;
                for name in &mut vars[depth..] {
                    name.insert(0, '\u{0}');
                }
                Eff::Forall(bound, effects)
            }
        })
    }

    // ----- objects and schemas -------------------------------------------------------------

    /// The object of that name (case-insensitive).
    pub fn object(&self, name: &str) -> Option<ObjectId> {
        self.object_ids.get(name).or_else(|| self.object_ids.get(&name.to_lowercase())).copied()
    }

    pub fn object_name(&self, object: ObjectId) -> &str {
        &self.object_names[object as usize]
    }

    /// How many objects (instances and constants) the world has.
    pub fn object_count(&self) -> usize {
        self.object_names.len()
    }

    /// Whether `object` is of type `ty` (or a subtype).
    pub fn object_has_type(&self, object: ObjectId, ty: &str) -> bool {
        self.type_ids.get(ty).is_some_and(|t| self.object_types[object as usize].binary_search(t).is_ok())
    }

    pub fn schema_count(&self) -> usize {
        self.schemas.len()
    }

    /// How many parameters `schema` takes.
    pub fn schema_arity(&self, schema: usize) -> usize {
        self.schemas[schema].params.len()
    }

    /// Whether no action changes `predicate` (false for a predicate the domain does not declare).
    pub fn is_static(&self, predicate: &str) -> bool {
        self.predicate_ids.get(predicate).is_some_and(|&p| self.static_predicates[p as usize])
    }

    /// How many groundings all schemas have together, by type (at most `u64::MAX`).
    pub fn grounding_count(&self) -> u64 {
        self.schemas
            .iter()
            .map(|s| s.params.iter().map(|p| self.candidate_count(p) as u64).fold(1u64, u64::saturating_mul))
            .fold(0u64, u64::saturating_add)
    }

    pub fn schema_name(&self, schema: usize) -> &str {
        &self.schemas[schema].name
    }

    /// The schema of that name.
    pub fn schema(&self, name: &str) -> Option<usize> {
        self.schemas.iter().position(|s| s.name == name)
    }

    /// The parameter positions of `schema` that `object` may fill, by type.
    pub fn parameters_accepting(&self, schema: usize, object: ObjectId) -> Vec<usize> {
        let types = &self.object_types[object as usize];
        self.schemas[schema]
            .params
            .iter()
            .enumerate()
            .filter(|(_, alternatives)| alternatives.iter().any(|t| types.binary_search(t).is_ok()))
            .map(|(i, _)| i)
            .collect()
    }

    /// The objects that may fill a parameter of these types, in declaration order, borrowed
    /// when there is a single type.
    fn candidates_of(&self, alternatives: &[u32]) -> Cow<'_, [ObjectId]> {
        match alternatives {
            [single] => self.objects_of_type.get(*single as usize).map_or(Cow::Borrowed(&[][..]), |o| Cow::Borrowed(o)),
            _ => Cow::Owned(self.candidates(alternatives)),
        }
    }

    fn candidate_count(&self, alternatives: &[u32]) -> usize {
        match alternatives {
            [single] => self.objects_of_type.get(*single as usize).map_or(0, Vec::len),
            _ => self.candidates(alternatives).len(),
        }
    }

    fn candidates(&self, alternatives: &[u32]) -> Vec<ObjectId> {
        match alternatives {
            [single] => self.objects_of_type.get(*single as usize).cloned().unwrap_or_default(),
            _ => {
                let mut all: Vec<ObjectId> = alternatives
                    .iter()
                    .filter_map(|t| self.objects_of_type.get(*t as usize))
                    .flatten()
                    .copied()
                    .collect();
                all.sort_unstable();
                all.dedup();
                all
            }
        }
    }

    fn fits(&self, object: ObjectId, alternatives: &[u32]) -> bool {
        let types = &self.object_types[object as usize];
        alternatives.iter().any(|t| types.binary_search(t).is_ok())
    }

    // ----- states ----------------------------------------------------------------------------

    /// Builds a state from true ground atoms, checking predicates, arity, objects and types.
    pub fn state<'a>(&self, atoms: impl IntoIterator<Item = &'a Atom>) -> Result<State, GroundError> {
        let mut index = Index::default();
        for atom in atoms {
            index.insert(self.atom_key(atom)?);
        }
        Ok(State::from_index(index))
    }

    /// Checks one ground atom against the domain and the world, and returns its key.
    fn atom_key(&self, atom: &Atom) -> Result<Box<[u32]>, GroundError> {
        let predicate = self.predicate_id(&atom.predicate)?;
        let params = &self.predicate_params[predicate as usize];
        if params.len() != atom.args.len() {
            return Err(GroundError::Arity {
                predicate: atom.predicate.clone(),
                expected: params.len(),
                found: atom.args.len(),
            });
        }
        let mut key = Vec::with_capacity(atom.args.len() + 1);
        key.push(predicate);
        for (position, (arg, alternatives)) in atom.args.iter().zip(params).enumerate() {
            let object = self.object(arg).ok_or_else(|| GroundError::UnknownObject(arg.clone()))?;
            if !self.fits(object, alternatives) {
                return Err(GroundError::ArgumentType {
                    atom: atom.to_string(),
                    position: position + 1,
                    expected: self.describe_types(alternatives),
                    object: arg.clone(),
                });
            }
            key.push(object);
        }
        Ok(key.into_boxed_slice())
    }

    /// Checks one ground atom against the domain and the world.
    pub fn check_atom(&self, atom: &Atom) -> Result<(), GroundError> {
        self.atom_key(atom).map(|_| ())
    }

    /// Whether a ground atom is true (false for atoms over unknown names).
    pub fn holds_atom(&self, state: &State, atom: &Atom) -> bool {
        self.atom_key(atom).is_ok_and(|k| state.contains(&k))
    }

    fn describe_types(&self, alternatives: &[u32]) -> String {
        let names: Vec<&str> =
            alternatives.iter().map(|t| self.type_names.get(*t as usize).map(String::as_str).unwrap_or("?")).collect();
        if names.len() == 1 { format!("`{}`", names[0]) } else { format!("(either {})", names.join(" ")) }
    }

    /// The true atoms of a state, rendered and sorted.
    pub fn atoms(&self, state: &State) -> Vec<Atom> {
        let mut atoms: Vec<Atom> = state.keys().map(|k| self.key_atom(k)).collect();
        atoms.sort();
        atoms
    }

    fn key_atom(&self, key: &[u32]) -> Atom {
        Atom {
            predicate: self.predicate_names[key[0] as usize].clone(),
            args: key[1..].iter().map(|&o| self.object_names[o as usize].clone()).collect(),
        }
    }

    // ----- evaluation -------------------------------------------------------------------------

    fn resolve(term: &T, binding: &[ObjectId]) -> ObjectId {
        match term {
            T::Var(v) => binding[*v],
            T::Obj(o) => *o,
        }
    }

    fn holds(&self, cond: &Cond, state: &State, binding: &mut Vec<ObjectId>, key: &mut Vec<u32>) -> bool {
        match cond {
            Cond::True => true,
            Cond::Atom(predicate, args) => {
                key.clear();
                key.push(*predicate);
                key.extend(args.iter().map(|a| Self::resolve(a, binding)));
                state.contains(key)
            }
            Cond::Eq(a, b) => Self::resolve(a, binding) == Self::resolve(b, binding),
            Cond::Not(inner) => !self.holds(inner, state, binding, key),
            Cond::And(parts) => parts.iter().all(|p| self.holds(p, state, binding, key)),
            Cond::Or(parts) => parts.iter().any(|p| self.holds(p, state, binding, key)),
            Cond::Imply(a, b) => !self.holds(a, state, binding, key) || self.holds(b, state, binding, key),
            Cond::Exists(vars, body) => self.quantify(vars, 0, binding, &mut |g, bnd| g.holds(body, state, bnd, key)),
            Cond::Forall(vars, body) => !self.quantify(vars, 0, binding, &mut |g, bnd| !g.holds(body, state, bnd, key)),
        }
    }

    /// Whether `test` is true for some assignment of the quantified variables (`any`).
    fn quantify(
        &self,
        vars: &[(usize, Vec<u32>)],
        depth: usize,
        binding: &mut Vec<ObjectId>,
        test: &mut dyn FnMut(&Grounder, &mut Vec<ObjectId>) -> bool,
    ) -> bool {
        let Some((slot, alternatives)) = vars.get(depth) else {
            return test(self, binding);
        };
        if binding.len() <= *slot {
            binding.resize(*slot + 1, 0);
        }
        for object in self.candidates(alternatives) {
            binding[*slot] = object;
            if self.quantify(vars, depth + 1, binding, test) {
                return true;
            }
        }
        false
    }

    fn new_binding(&self, schema: usize, args: &[ObjectId]) -> Vec<ObjectId> {
        let mut binding = args.to_vec();
        binding.resize(self.schemas[schema].var_names.len().max(args.len()), 0);
        binding
    }

    /// Assesses one ground action.
    pub fn assess(&self, state: &State, action: &GroundAction) -> Assessment {
        let schema = &self.schemas[action.schema];
        let mut binding = self.new_binding(action.schema, &action.args);
        let mut key = Vec::new();
        let unmet = (0..schema.conjuncts.len())
            .filter(|&i| !self.holds(&schema.conjuncts[i], state, &mut binding, &mut key))
            .collect();
        Assessment { action: action.clone(), unmet }
    }

    /// The ground action `(name arg ...)` for the given names, if it exists and fits the types.
    pub fn ground(&self, schema: usize, args: &[&str]) -> Option<GroundAction> {
        let params = &self.schemas[schema].params;
        if params.len() != args.len() {
            return None;
        }
        let ids = args
            .iter()
            .zip(params)
            .map(|(a, alternatives)| self.object(a).filter(|&o| self.fits(o, alternatives)))
            .collect::<Option<Vec<_>>>()?;
        Some(GroundAction { schema, args: ids })
    }

    /// The grounding of `schema` with the fewest unmet preconditions among those with
    /// `fixed[i]` in parameter `i` where given, and at most `budget` unmet; `None` if there is
    /// none (no objects of a parameter's type, or every grounding needs more).
    /// Among equally good groundings, the first found wins: values the state supports most
    /// first, then object order.
    pub fn best(&self, state: &State, schema: usize, fixed: &[Option<ObjectId>], budget: usize) -> Option<Assessment> {
        let s = &self.schemas[schema];
        let arity = s.params.len();
        for (i, f) in fixed.iter().enumerate() {
            if let Some(o) = f
                && (i >= arity || !self.fits(*o, &s.params[i]))
            {
                return None;
            }
        }
        // Fixed parameters first, then the free ones in order.
        let mut order: Vec<usize> = (0..arity).filter(|&i| fixed.get(i).copied().flatten().is_some()).collect();
        order.extend((0..arity).filter(|&i| fixed.get(i).copied().flatten().is_none()));
        if budget == 0 {
            // Only an available grounding will do: the join finds the first one in this order.
            let required = vec![true; s.conjuncts.len()];
            let mut found = None;
            Join::new(self, state, schema, &required, Order::Given(&order)).run(fixed, &mut |args| {
                found = Some(args.to_vec());
                false
            });
            return found.map(|args| Assessment { action: GroundAction { schema, args }, unmet: Vec::new() });
        }
        // The conjuncts that become fully bound at each depth of the search.
        let mut due: Vec<Vec<usize>> = vec![Vec::new(); arity + 1];
        for (c, mentioned) in s.conjunct_params.iter().enumerate() {
            let depth =
                mentioned.iter().map(|p| order.iter().position(|o| o == p).map_or(0, |d| d + 1)).max().unwrap_or(0);
            due[depth].push(c);
        }
        let mut search = Search {
            grounder: self,
            state,
            schema: s,
            order: &order,
            due: &due,
            fixed,
            binding: self.new_binding(schema, &vec![0; arity]),
            key: Vec::new(),
            unmet: Vec::new(),
            best: None,
            bound: budget.saturating_add(1),
            atoms_due: (0..s.conjuncts.len())
                .filter(|&c| matches!(s.conjuncts[c], Cond::Atom(..)))
                .filter_map(|c| due.iter().position(|d| d.contains(&c)).map(|d| (c, d)))
                .collect(),
            bound_params: vec![false; arity],
        };
        // Conjuncts over no parameter at all (zero-arity predicates, constants).
        let mut count = 0;
        for &c in &due[0] {
            if !self.holds(&s.conjuncts[c], state, &mut search.binding, &mut search.key) {
                search.unmet.push(c);
                count += 1;
            }
        }
        if count < search.bound {
            search.descend(0, count);
        }
        search.best.map(|(args, mut unmet)| {
            unmet.sort_unstable();
            Assessment { action: GroundAction { schema, args }, unmet }
        })
    }

    /// The applicable groundings of `schema` with `fixed[i]` in parameter `i` where given, by
    /// joins over the state (in no particular order).
    pub fn applicable(&self, state: &State, schema: usize, fixed: &[Option<ObjectId>]) -> Vec<GroundAction> {
        let s = &self.schemas[schema];
        if fixed.iter().enumerate().any(|(i, f)| f.is_some_and(|o| i >= s.params.len() || !self.fits(o, &s.params[i])))
        {
            return Vec::new();
        }
        let required = vec![true; s.conjuncts.len()];
        let mut found = Vec::new();
        Join::new(self, state, schema, &required, Order::Selective).run(fixed, &mut |args| {
            found.push(GroundAction { schema, args: args.to_vec() });
            true
        });
        found
    }

    /// The whole graph with the default page of blocked actions ([`GraphPage::default`]): for
    /// worlds of the size of a kitchen, every grounding, sorted.
    pub fn full_graph(&self, state: &State) -> ActionGraph {
        self.graph(state, GraphPage::default())
    }

    /// The available ground actions in full and one page of the blocked ones whose static
    /// preconditions hold, both sorted, with how many blocked ones were left out.
    pub fn graph(&self, state: &State, page: GraphPage) -> ActionGraph {
        let mut graph = ActionGraph { available: self.available_actions(state), ..ActionGraph::default() };
        // Rendered names sort by schema name, then argument names, each followed by its
        // separator: a space, or the closing parenthesis after the last one.
        let rank = |separator: &str| -> Vec<u32> {
            let mut objects: Vec<u32> = (0..self.object_names.len() as u32).collect();
            objects.sort_by_cached_key(|&o| format!("{}{separator}", self.object_names[o as usize]));
            let mut rank = vec![0; objects.len()];
            for (r, &o) in objects.iter().enumerate() {
                rank[o as usize] = r as u32;
            }
            rank
        };
        let (inner, last) = (rank(" "), rank(")"));
        let mut schemas: Vec<usize> = (0..self.schemas.len()).collect();
        schemas.sort_by_cached_key(|&i| {
            let s = &self.schemas[i];
            format!("{}{}", s.name, if s.params.is_empty() { ")" } else { " " })
        });
        let mut skipped = 0;
        for schema in schemas {
            if graph.blocked.len() >= page.limit {
                break;
            }
            let s = &self.schemas[schema];
            let required = s.static_conjunct.clone();
            let mut join = Join::new(self, state, schema, &required, Order::Sorted { inner: &inner, last: &last });
            join.run(&[], &mut |args| {
                let action = GroundAction { schema, args: args.to_vec() };
                let assessment = self.assess(state, &action);
                if assessment.is_available() {
                    return true;
                }
                if skipped < page.offset {
                    skipped += 1;
                    return true;
                }
                graph.blocked.push((self.render_action(&action), self.render_unmet(&assessment)));
                graph.blocked.len() < page.limit
            });
        }
        let listed = (graph.available.len() + graph.blocked.len()) as u64;
        graph.omitted = self.grounding_count().saturating_sub(listed);
        graph
    }

    /// Every grounding of every schema, assessed one by one: the reference the joins are checked
    /// against. Its cost is the number of groundings, so it is for small worlds only.
    pub fn exhaustive_graph(&self, state: &State) -> ActionGraph {
        let mut graph = ActionGraph::default();
        for schema in 0..self.schemas.len() {
            let domains: Vec<Vec<ObjectId>> = self.schemas[schema].params.iter().map(|p| self.candidates(p)).collect();
            if domains.iter().any(Vec::is_empty) {
                continue;
            }
            let mut index = vec![0usize; domains.len()];
            loop {
                let action = GroundAction { schema, args: index.iter().zip(&domains).map(|(&i, d)| d[i]).collect() };
                let assessment = self.assess(state, &action);
                if assessment.is_available() {
                    graph.available.push(self.render_action(&action));
                } else {
                    graph.blocked.push((self.render_action(&action), self.render_unmet(&assessment)));
                }
                // Odometer increment, last parameter fastest.
                let Some(position) = (0..domains.len()).rev().find(|&p| index[p] + 1 < domains[p].len()) else {
                    break;
                };
                index[position] += 1;
                index[position + 1..].iter_mut().for_each(|i| *i = 0);
            }
        }
        graph.available.sort();
        graph.blocked.sort();
        graph
    }

    /// Only the available ground actions, sorted.
    pub fn available_actions(&self, state: &State) -> Vec<String> {
        let mut available: Vec<String> = (0..self.schemas.len())
            .flat_map(|s| self.applicable(state, s, &[]))
            .map(|a| self.render_action(&a))
            .collect();
        available.sort();
        available
    }

    /// The available ground actions that have one of `objects` as an argument, sorted. Cheaper
    /// than [`Grounder::available_actions`] when a change touched a few objects.
    pub fn available_involving(&self, state: &State, objects: &[ObjectId]) -> Vec<String> {
        let mut available = Vec::new();
        for schema in 0..self.schemas.len() {
            for &object in objects {
                for position in self.parameters_accepting(schema, object) {
                    let mut fixed = vec![None; position + 1];
                    fixed[position] = Some(object);
                    available.extend(self.applicable(state, schema, &fixed).iter().map(|a| self.render_action(a)));
                }
            }
        }
        available.sort();
        available.dedup();
        available
    }

    // ----- relevance ---------------------------------------------------------------------------

    /// The schemas that may take part in a shortest plan enabling `target`: those whose effects
    /// change a predicate that `target`'s precondition mentions, or that the precondition of a
    /// schema already found relevant mentions (or the condition of its conditional effects).
    /// An action of any other schema changes nothing that matters, so dropping it from a plan
    /// leaves a shorter plan that works.
    pub fn relevant_schemas(&self, target: usize) -> Vec<bool> {
        let mut predicates = vec![false; self.predicate_names.len()];
        for c in &self.schemas[target].conjuncts {
            cond_predicates(c, &mut predicates);
        }
        let mut relevant = vec![false; self.schemas.len()];
        loop {
            let mut grew = false;
            for (i, schema) in self.schemas.iter().enumerate() {
                let mut changed = vec![false; predicates.len()];
                schema.effects.iter().for_each(|e| mark_changed(e, &mut changed));
                if relevant[i] || !changed.iter().zip(&predicates).any(|(c, p)| *c && *p) {
                    continue;
                }
                relevant[i] = true;
                grew = true;
                schema.conjuncts.iter().for_each(|c| cond_predicates(c, &mut predicates));
                schema.effects.iter().for_each(|e| effect_condition_predicates(e, &mut predicates));
            }
            if !grew {
                return relevant;
            }
        }
    }

    /// Whether one of the assessment's unmet preconditions is static: then no sequence of actions
    /// can make the action available.
    pub fn blocked_for_ever(&self, assessment: &Assessment) -> bool {
        assessment.unmet.iter().any(|&c| self.schemas[assessment.action.schema].static_conjunct[c])
    }

    /// The schemas and partial bindings whose action may make the assessment's first unmet
    /// precondition true: the only candidates for the last step of an enabling plan, which must
    /// make every unmet precondition true. `None` when that precondition is not a literal or a
    /// disjunction of literals (any action of [`Grounder::schemas_changing_unmet`] may then do).
    pub fn last_step_candidates(&self, assessment: &Assessment) -> Option<Vec<(usize, Vec<Option<ObjectId>>)>> {
        let first = self.unmet_conditions(assessment).into_iter().next()?;
        let literals: Vec<(Atom, bool)> = first.literal.into_iter().chain(first.alternatives).collect();
        if literals.is_empty() {
            return None;
        }
        let mut candidates = Vec::new();
        for (atom, positive) in &literals {
            candidates.extend(self.achievers(atom, *positive));
            // Conditional and quantified effects are not unified: their schemas come unbound.
            let predicate = self.predicate_ids.get(&atom.predicate).copied();
            for (index, schema) in self.schemas.iter().enumerate() {
                let mut nested = vec![false; self.predicate_names.len()];
                schema
                    .effects
                    .iter()
                    .filter(|e| matches!(e, Eff::When(..) | Eff::Forall(..)))
                    .for_each(|e| mark_changed(e, &mut nested));
                if predicate.is_some_and(|p| nested[p as usize]) {
                    candidates.push((index, vec![None; schema.params.len()]));
                }
            }
        }
        candidates.sort();
        candidates.dedup();
        Some(candidates)
    }

    /// The schemas whose effects change a predicate of one of the assessment's unmet
    /// preconditions: the only ones whose action can be the last step of an enabling plan.
    pub fn schemas_changing_unmet(&self, assessment: &Assessment) -> Vec<bool> {
        let mut predicates = vec![false; self.predicate_names.len()];
        for &c in &assessment.unmet {
            cond_predicates(&self.schemas[assessment.action.schema].conjuncts[c], &mut predicates);
        }
        self.schemas
            .iter()
            .map(|schema| {
                let mut changed = vec![false; predicates.len()];
                schema.effects.iter().for_each(|e| mark_changed(e, &mut changed));
                changed.iter().zip(&predicates).any(|(c, p)| *c && *p)
            })
            .collect()
    }

    // ----- effects ---------------------------------------------------------------------------

    /// The state after `action` (preconditions are not checked): deletions, then additions,
    /// all computed in the state before the action, as PDDL prescribes.
    pub fn apply(&self, state: &State, action: &GroundAction) -> State {
        let schema = &self.schemas[action.schema];
        let mut binding = self.new_binding(action.schema, &action.args);
        let mut adds = Vec::new();
        let mut dels = Vec::new();
        for effect in &schema.effects {
            self.collect_effect(effect, state, &mut binding, &mut adds, &mut dels);
        }
        let mut next = state.clone();
        for key in &dels {
            if !adds.contains(key) {
                next.make_false(key);
            }
        }
        for key in adds {
            next.make_true(key);
        }
        next
    }

    fn collect_effect(
        &self,
        effect: &Eff,
        state: &State,
        binding: &mut Vec<ObjectId>,
        adds: &mut Vec<Box<[u32]>>,
        dels: &mut Vec<Box<[u32]>>,
    ) {
        let key_of = |p: &u32, args: &[T], binding: &[ObjectId]| -> Box<[u32]> {
            std::iter::once(*p).chain(args.iter().map(|a| Self::resolve(a, binding))).collect()
        };
        match effect {
            Eff::Add(p, args) => adds.push(key_of(p, args, binding)),
            Eff::Del(p, args) => dels.push(key_of(p, args, binding)),
            Eff::When(cond, effects) => {
                let mut key = Vec::new();
                if self.holds(cond, state, binding, &mut key) {
                    for e in effects {
                        self.collect_effect(e, state, binding, adds, dels);
                    }
                }
            }
            Eff::Forall(vars, effects) => {
                self.quantify(vars, 0, binding, &mut |g, bnd| {
                    for e in effects {
                        g.collect_effect(e, state, bnd, adds, dels);
                    }
                    false
                });
            }
        }
    }

    /// The ground atoms `action` adds and deletes in `state` (for explaining a plan or a change).
    pub fn effects(&self, state: &State, action: &GroundAction) -> (Vec<Atom>, Vec<Atom>) {
        let schema = &self.schemas[action.schema];
        let mut binding = self.new_binding(action.schema, &action.args);
        let (mut adds, mut dels) = (Vec::new(), Vec::new());
        for effect in &schema.effects {
            self.collect_effect(effect, state, &mut binding, &mut adds, &mut dels);
        }
        (adds.iter().map(|k| self.key_atom(k)).collect(), dels.iter().map(|k| self.key_atom(k)).collect())
    }

    /// For planning backwards: the schemas and partial bindings whose effects may make `atom`
    /// true (`add`) or false (`!add`). Only unconditional, top-level effects are considered.
    pub fn achievers(&self, atom: &Atom, add: bool) -> Vec<(usize, Vec<Option<ObjectId>>)> {
        let Ok(key) = self.atom_key(atom) else { return Vec::new() };
        let mut found = Vec::new();
        for (index, schema) in self.schemas.iter().enumerate() {
            for effect in &schema.effects {
                let (p, args) = match (effect, add) {
                    (Eff::Add(p, args), true) | (Eff::Del(p, args), false) => (p, args),
                    _ => continue,
                };
                if *p != key[0] {
                    continue;
                }
                let mut fixed = vec![None; schema.params.len()];
                let unifies = args.iter().zip(&key[1..]).all(|(t, &o)| match t {
                    T::Obj(c) => *c == o,
                    T::Var(v) if *v < fixed.len() => match fixed[*v] {
                        Some(existing) => existing == o,
                        None => {
                            fixed[*v] = Some(o);
                            true
                        }
                    },
                    T::Var(_) => false,
                });
                if unifies && !found.iter().any(|(i, f)| *i == index && *f == fixed) {
                    found.push((index, fixed));
                }
            }
        }
        found
    }

    /// The unmet conjuncts of an assessment that are plain literals, as (atom, positive).
    /// Disjunctions and quantified conditions are left out: they have no single achiever.
    pub fn unmet_literals(&self, assessment: &Assessment) -> Vec<(Atom, bool)> {
        let schema = &self.schemas[assessment.action.schema];
        let binding = self.new_binding(assessment.action.schema, &assessment.action.args);
        assessment
            .unmet
            .iter()
            .filter_map(|&c| match &schema.conjuncts[c] {
                Cond::Atom(p, args) => Some((self.ground_atom(*p, args, &binding), true)),
                Cond::Not(inner) => match inner.as_ref() {
                    Cond::Atom(p, args) => Some((self.ground_atom(*p, args, &binding), false)),
                    _ => None,
                },
                _ => None,
            })
            .collect()
    }

    /// Each unmet conjunct of an assessment, rendered, with its literal when it is one.
    pub fn unmet_conditions(&self, assessment: &Assessment) -> Vec<UnmetCondition> {
        let rendered = self.render_unmet(assessment);
        let schema = &self.schemas[assessment.action.schema];
        let binding = self.new_binding(assessment.action.schema, &assessment.action.args);
        assessment
            .unmet
            .iter()
            .zip(rendered)
            .map(|(&c, text)| {
                let literal = self.literal_of(&schema.conjuncts[c], &binding);
                let alternatives = match &schema.conjuncts[c] {
                    Cond::Or(parts) => parts
                        .iter()
                        .map(|p| self.literal_of(p, &binding))
                        .collect::<Option<Vec<_>>>()
                        .unwrap_or_default(),
                    _ => Vec::new(),
                };
                UnmetCondition { text, literal, alternatives }
            })
            .collect()
    }

    fn literal_of(&self, cond: &Cond, binding: &[ObjectId]) -> Option<(Atom, bool)> {
        match cond {
            Cond::Atom(p, args) => Some((self.ground_atom(*p, args, binding), true)),
            Cond::Not(inner) => match inner.as_ref() {
                Cond::Atom(p, args) => Some((self.ground_atom(*p, args, binding), false)),
                _ => None,
            },
            _ => None,
        }
    }

    fn ground_atom(&self, predicate: u32, args: &[T], binding: &[ObjectId]) -> Atom {
        Atom {
            predicate: self.predicate_names[predicate as usize].clone(),
            args: args.iter().map(|a| self.object_names[Self::resolve(a, binding) as usize].clone()).collect(),
        }
    }

    // ----- rendering ---------------------------------------------------------------------------

    /// `(pour_from thermos$3 mug_green$2)`.
    pub fn render_action(&self, action: &GroundAction) -> String {
        let mut s = format!("({}", self.schemas[action.schema].name);
        for &a in &action.args {
            s.push(' ');
            s.push_str(&self.object_names[a as usize]);
        }
        s.push(')');
        s
    }

    /// The unmet preconditions of an assessment as ground literals: `(grasped thermos$3)`,
    /// `(not (closed microwave$5))`.
    pub fn render_unmet(&self, assessment: &Assessment) -> Vec<String> {
        let schema = &self.schemas[assessment.action.schema];
        let binding = self.new_binding(assessment.action.schema, &assessment.action.args);
        assessment.unmet.iter().map(|&c| self.render_cond(&schema.conjuncts[c], schema, &binding)).collect()
    }

    fn render_term(&self, term: &T, schema: &Schema, binding: &[ObjectId], quantified: &[usize]) -> String {
        match term {
            T::Var(v) if quantified.contains(v) => format!("?{}", schema.var_names[*v].trim_start_matches('\u{0}')),
            T::Var(v) => self.object_names[binding[*v] as usize].clone(),
            T::Obj(o) => self.object_names[*o as usize].clone(),
        }
    }

    fn render_cond(&self, cond: &Cond, schema: &Schema, binding: &[ObjectId]) -> String {
        self.render_cond_in(cond, schema, binding, &mut Vec::new())
    }

    fn render_cond_in(
        &self,
        cond: &Cond,
        schema: &Schema,
        binding: &[ObjectId],
        quantified: &mut Vec<usize>,
    ) -> String {
        let list = |head: &str, parts: Vec<String>| {
            if parts.is_empty() { format!("({head})") } else { format!("({head} {})", parts.join(" ")) }
        };
        match cond {
            Cond::True => "(and)".to_owned(),
            Cond::Atom(p, args) => list(
                &self.predicate_names[*p as usize],
                args.iter().map(|a| self.render_term(a, schema, binding, quantified)).collect(),
            ),
            Cond::Eq(a, b) => format!(
                "(= {} {})",
                self.render_term(a, schema, binding, quantified),
                self.render_term(b, schema, binding, quantified)
            ),
            Cond::Not(inner) => format!("(not {})", self.render_cond_in(inner, schema, binding, quantified)),
            Cond::And(parts) => {
                list("and", parts.iter().map(|p| self.render_cond_in(p, schema, binding, quantified)).collect())
            }
            Cond::Or(parts) => {
                list("or", parts.iter().map(|p| self.render_cond_in(p, schema, binding, quantified)).collect())
            }
            Cond::Imply(a, b) => format!(
                "(imply {} {})",
                self.render_cond_in(a, schema, binding, quantified),
                self.render_cond_in(b, schema, binding, quantified)
            ),
            Cond::Exists(vars, body) | Cond::Forall(vars, body) => {
                let head = if matches!(cond, Cond::Exists(..)) { "exists" } else { "forall" };
                let declared: Vec<String> = vars
                    .iter()
                    .map(|(v, types)| {
                        format!(
                            "?{} - {}",
                            schema.var_names[*v].trim_start_matches('\u{0}'),
                            self.describe_types(types).trim_matches('`')
                        )
                    })
                    .collect();
                let depth = quantified.len();
                quantified.extend(vars.iter().map(|(v, _)| *v));
                let inner = self.render_cond_in(body, schema, binding, quantified);
                quantified.truncate(depth);
                format!("({head} ({}) {inner})", declared.join(" "))
            }
        }
    }
}

/// The state of one branch-and-bound search of [`Grounder::best`].
struct Search<'a> {
    grounder: &'a Grounder,
    state: &'a State,
    schema: &'a Schema,
    order: &'a [usize],
    due: &'a [Vec<usize>],
    fixed: &'a [Option<ObjectId>],
    binding: Vec<ObjectId>,
    key: Vec<u32>,
    unmet: Vec<usize>,
    best: Option<(Vec<ObjectId>, Vec<usize>)>,
    /// A grounding is only worth keeping with fewer unmet conjuncts than this.
    bound: usize,
    /// For each positive atom of the precondition, the depth at which it becomes due.
    atoms_due: Vec<(usize, usize)>,
    /// Which parameters are bound at the current depth.
    bound_params: Vec<bool>,
}

impl Search<'_> {
    /// How many positive atoms not yet due are unmet whatever the parameters still free: no
    /// true atom matches the objects already bound in them. A lower bound on what is to come,
    /// so a branch that cannot beat the best grounding is cut before it is searched.
    fn certainly_unmet(&self, depth: usize) -> usize {
        let schema = self.schema;
        self.atoms_due
            .iter()
            .filter(|&&(_, due)| due > depth)
            .filter(|&&(c, _)| {
                let Cond::Atom(predicate, args) = &schema.conjuncts[c] else { return false };
                let bound_value = |a: &T| match a {
                    T::Obj(o) => Some(*o),
                    T::Var(v) if *v < self.bound_params.len() && self.bound_params[*v] => Some(self.binding[*v]),
                    T::Var(_) => None,
                };
                let Some((position, object)) = args
                    .iter()
                    .enumerate()
                    .filter_map(|(i, a)| bound_value(a).map(|o| (i, o)))
                    .min_by_key(|&(i, o)| self.state.count_argument(*predicate, i as u32, o))
                else {
                    return false;
                };
                !self
                    .state
                    .with_argument(*predicate, position as u32, object)
                    .any(|key| args.iter().enumerate().all(|(i, a)| bound_value(a).is_none_or(|o| o == key[i + 1])))
            })
            .count()
    }

    fn descend(&mut self, depth: usize, count: usize) {
        if depth == self.order.len() {
            let arity = self.order.len();
            self.best = Some((self.binding[..arity].to_vec(), self.unmet.clone()));
            self.bound = count;
            return;
        }
        let param = self.order[depth];
        let due = &self.due[depth + 1];
        if let Some(object) = self.fixed.get(param).copied().flatten() {
            self.try_value(depth, param, object, count, due);
            return;
        }
        // Positive atoms due now that mention this parameter: the state says which values make
        // them true. Every other value leaves all of them unmet.
        let support: Vec<usize> = due
            .iter()
            .copied()
            .filter(|&c| matches!(&self.schema.conjuncts[c], Cond::Atom(_, args) if args.iter().any(|a| matches!(a, T::Var(v) if *v == param))))
            .collect();
        let alternatives = &self.schema.params[param];
        let sets: Vec<Vec<ObjectId>> = support
            .iter()
            .map(|&c| match &self.schema.conjuncts[c] {
                Cond::Atom(p, args) => self.supporting_values(*p, args, param),
                _ => Vec::new(),
            })
            .collect();
        let mut tried: HashSet<ObjectId> = HashSet::new();
        if let Some(smallest) = (0..sets.len()).min_by_key(|&i| sets[i].len()) {
            // Values that make every support conjunct true: they leave none of them unmet.
            let mut partial: Vec<ObjectId> = Vec::new();
            for &value in &sets[smallest] {
                if count >= self.bound {
                    return;
                }
                if !self.grounder.fits(value, alternatives) || tried.contains(&value) {
                    continue;
                }
                if self.supported_by(param, value, &support) == support.len() {
                    tried.insert(value);
                    self.try_value(depth, param, value, count, due);
                } else {
                    partial.push(value);
                }
            }
            // Values that make only some true leave at least one unmet. With two support
            // conjuncts each of them leaves exactly one, so they are tried as they come, and
            // the first one that completes ends the tier; with more, they are ranked first.
            if support.len() > 1 && count + 1 < self.bound {
                let mut ranked: Vec<(ObjectId, usize)> = Vec::new();
                let others = sets.iter().enumerate().filter(|(i, _)| *i != smallest).flat_map(|(_, set)| set.iter());
                for &value in partial.iter().chain(others) {
                    if count + 1 >= self.bound {
                        break;
                    }
                    if !self.grounder.fits(value, alternatives) || !tried.insert(value) {
                        continue;
                    }
                    if support.len() == 2 {
                        self.try_value(depth, param, value, count, due);
                    } else {
                        ranked.push((value, self.supported_by(param, value, &support)));
                    }
                }
                ranked.sort_by_key(|r| std::cmp::Reverse(r.1));
                for (value, supported_by) in ranked {
                    if count + (support.len() - supported_by) >= self.bound {
                        break;
                    }
                    self.try_value(depth, param, value, count, due);
                }
            }
        }
        // Unsupported values: each leaves every support conjunct unmet.
        let floor = count + support.len();
        if floor >= self.bound {
            return;
        }
        for value in self.grounder.candidates(alternatives) {
            if floor >= self.bound {
                return;
            }
            if tried.contains(&value) || (!support.is_empty() && self.supported_by(param, value, &support) > 0) {
                continue;
            }
            self.try_value(depth, param, value, count, due);
        }
    }

    /// How many of the `support` conjuncts hold with `value` in `param`.
    fn supported_by(&mut self, param: usize, value: ObjectId, support: &[usize]) -> usize {
        self.binding[param] = value;
        support
            .iter()
            .filter(|&&c| self.grounder.holds(&self.schema.conjuncts[c], self.state, &mut self.binding, &mut self.key))
            .count()
    }

    fn try_value(&mut self, depth: usize, param: usize, value: ObjectId, count: usize, due: &[usize]) {
        self.binding[param] = value;
        let mark = self.unmet.len();
        let mut count = count;
        for &c in due {
            if count >= self.bound {
                break;
            }
            if !self.grounder.holds(&self.schema.conjuncts[c], self.state, &mut self.binding, &mut self.key) {
                self.unmet.push(c);
                count += 1;
            }
        }
        self.bound_params[param] = true;
        if count < self.bound && (depth + 1 == self.order.len() || count + self.certainly_unmet(depth + 1) < self.bound)
        {
            self.descend(depth + 1, count);
        }
        self.bound_params[param] = false;
        self.unmet.truncate(mark);
    }

    /// Objects that make `(p args)` true in the state at the position(s) of `param`, given the
    /// parameters bound so far.
    fn supporting_values(&self, predicate: u32, args: &[T], param: usize) -> Vec<ObjectId> {
        let bound_position = args.iter().enumerate().find_map(|(i, a)| match a {
            T::Obj(o) => Some((i, *o)),
            T::Var(v) if *v != param && self.is_bound(*v) => Some((i, self.binding[*v])),
            _ => None,
        });
        let atoms: Box<dyn Iterator<Item = &AtomKey>> = match bound_position {
            Some((i, o)) => Box::new(self.state.with_argument(predicate, i as u32, o)),
            None => Box::new(self.state.with_predicate(predicate)),
        };
        let mut values = Vec::new();
        for key in atoms {
            let mut value = None;
            let matches = args.iter().enumerate().all(|(i, a)| {
                let actual = key[i + 1];
                match a {
                    T::Obj(o) => *o == actual,
                    T::Var(v) if *v == param => match value {
                        None => {
                            value = Some(actual);
                            true
                        }
                        Some(x) => x == actual,
                    },
                    T::Var(v) if self.is_bound(*v) => self.binding[*v] == actual,
                    T::Var(_) => true,
                }
            });
            if let (true, Some(v)) = (matches, value) {
                values.push(v);
            }
        }
        values
    }

    fn is_bound(&self, var: usize) -> bool {
        // Parameters bound so far are those before the current depth in the search order; the
        // caller only asks about atoms that are due, so every other parameter in them is bound.
        var < self.order.len()
    }
}

fn flatten_and<'c>(cond: &'c Condition, push: &mut dyn FnMut(&'c Condition)) {
    match cond {
        Condition::And(parts) => {
            for p in parts {
                flatten_and(p, push);
            }
        }
        Condition::True => {}
        other => push(other),
    }
}

fn cond_vars(cond: &Cond, out: &mut Vec<usize>) {
    let term = |t: &T, out: &mut Vec<usize>| {
        if let T::Var(v) = t {
            out.push(*v);
        }
    };
    match cond {
        Cond::True => {}
        Cond::Atom(_, args) => args.iter().for_each(|a| term(a, out)),
        Cond::Eq(a, b) => {
            term(a, out);
            term(b, out);
        }
        Cond::Not(inner) => cond_vars(inner, out),
        Cond::And(parts) | Cond::Or(parts) => parts.iter().for_each(|p| cond_vars(p, out)),
        Cond::Imply(a, b) => {
            cond_vars(a, out);
            cond_vars(b, out);
        }
        Cond::Exists(_, body) | Cond::Forall(_, body) => cond_vars(body, out),
    }
}

/// Marks the predicates that an effect adds or deletes.
fn mark_changed(effect: &Eff, changed: &mut [bool]) {
    match effect {
        Eff::Add(p, _) | Eff::Del(p, _) => changed[*p as usize] = true,
        Eff::When(_, effects) | Eff::Forall(_, effects) => effects.iter().for_each(|e| mark_changed(e, changed)),
    }
}

/// Whether a condition mentions static predicates and equality only.
fn only_static(cond: &Cond, static_predicates: &[bool]) -> bool {
    match cond {
        Cond::True | Cond::Eq(..) => true,
        Cond::Atom(p, _) => static_predicates[*p as usize],
        Cond::Not(inner) | Cond::Exists(_, inner) | Cond::Forall(_, inner) => only_static(inner, static_predicates),
        Cond::And(parts) | Cond::Or(parts) => parts.iter().all(|p| only_static(p, static_predicates)),
        Cond::Imply(a, b) => only_static(a, static_predicates) && only_static(b, static_predicates),
    }
}

/// Marks the predicates a condition mentions.
fn cond_predicates(cond: &Cond, out: &mut [bool]) {
    match cond {
        Cond::True | Cond::Eq(..) => {}
        Cond::Atom(p, _) => out[*p as usize] = true,
        Cond::Not(inner) | Cond::Exists(_, inner) | Cond::Forall(_, inner) => cond_predicates(inner, out),
        Cond::And(parts) | Cond::Or(parts) => parts.iter().for_each(|p| cond_predicates(p, out)),
        Cond::Imply(a, b) => {
            cond_predicates(a, out);
            cond_predicates(b, out);
        }
    }
}

/// Marks the predicates the conditions of conditional effects mention.
fn effect_condition_predicates(effect: &Eff, out: &mut [bool]) {
    match effect {
        Eff::Add(..) | Eff::Del(..) => {}
        Eff::When(cond, effects) => {
            cond_predicates(cond, out);
            effects.iter().for_each(|e| effect_condition_predicates(e, out));
        }
        Eff::Forall(_, effects) => effects.iter().for_each(|e| effect_condition_predicates(e, out)),
    }
}
