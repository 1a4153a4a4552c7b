//! PDDL domains and problems as the planning community writes them, in the form the rest of the
//! core uses: lower-cased names, typed parameters, conditions and effects as trees.
//!
//! Parsing lives in [`parse`]; this module only holds the model types and their small helpers.

pub mod parse;

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

pub use parse::{PddlError, parse_domain, parse_problem};

/// The root of every PDDL type hierarchy.
pub const OBJECT_TYPE: &str = "object";

/// A name with the types it may take: one type normally, several for `(either a b)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TypedName {
    pub name: String,
    /// Never empty; `["object"]` when the source gave no type.
    pub types: Vec<String>,
}

/// A declared predicate with its typed parameters.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PredicateSig {
    pub name: String,
    pub parameters: Vec<TypedName>,
}

/// A term inside an action schema: a parameter (`?x`, stored without the `?`) or a constant.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Term {
    Var(String),
    Const(String),
}

/// A precondition or goal formula.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Condition {
    /// The empty precondition `()` or `(and)`.
    True,
    Atom { predicate: String, args: Vec<Term> },
    Equal(Term, Term),
    Not(Box<Condition>),
    And(Vec<Condition>),
    Or(Vec<Condition>),
    Imply(Box<Condition>, Box<Condition>),
    Exists { variables: Vec<TypedName>, body: Box<Condition> },
    Forall { variables: Vec<TypedName>, body: Box<Condition> },
}

/// An atom in an effect, with terms still to be bound.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AtomTemplate {
    pub predicate: String,
    pub args: Vec<Term>,
}

/// One part of an action's effect. Numeric effects (`increase`, `decrease`, `assign` on
/// fluents such as `total-cost`) are dropped at parse time: the action graph is symbolic.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EffectItem {
    Add(AtomTemplate),
    Del(AtomTemplate),
    When { condition: Condition, effects: Vec<EffectItem> },
    Forall { variables: Vec<TypedName>, effects: Vec<EffectItem> },
}

/// An action schema: one of the robot's trained skills.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ActionSchema {
    pub name: String,
    pub parameters: Vec<TypedName>,
    pub precondition: Condition,
    pub effects: Vec<EffectItem>,
}

/// A parsed domain. All names are lower case.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Domain {
    pub name: String,
    pub requirements: Vec<String>,
    /// Each declared type with its direct supertypes (`object` for a type declared without one).
    /// `object` itself is not a key.
    pub types: BTreeMap<String, Vec<String>>,
    pub constants: Vec<TypedName>,
    pub predicates: Vec<PredicateSig>,
    pub actions: Vec<ActionSchema>,
}

/// A parsed problem. All names are lower case.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    pub name: String,
    pub domain_name: String,
    pub objects: Vec<TypedName>,
    /// The true ground atoms of the initial state (numeric fluents dropped).
    pub init: Vec<Atom>,
    pub goal: Option<Condition>,
}

/// A ground atom such as `(grasped thermos$3)`. Names are lower case.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Atom {
    pub predicate: String,
    pub args: Vec<String>,
}

impl Atom {
    pub fn new(predicate: impl Into<String>, args: impl IntoIterator<Item = impl Into<String>>) -> Self {
        Atom { predicate: predicate.into(), args: args.into_iter().map(Into::into).collect() }
    }
}

impl fmt::Display for Atom {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "({}", self.predicate)?;
        for arg in &self.args {
            write!(f, " {arg}")?;
        }
        write!(f, ")")
    }
}

impl Domain {
    /// The declared predicate of that name, if any.
    pub fn predicate(&self, name: &str) -> Option<&PredicateSig> {
        self.predicates.iter().find(|p| p.name == name)
    }

    /// The action schema of that name, if any.
    pub fn action(&self, name: &str) -> Option<&ActionSchema> {
        self.actions.iter().find(|a| a.name == name)
    }

    /// `ty` and all its supertypes up to and including `object`.
    pub fn type_ancestors(&self, ty: &str) -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![ty.to_owned()];
        while let Some(t) = stack.pop() {
            if seen.insert(t.clone())
                && let Some(parents) = self.types.get(&t)
            {
                stack.extend(parents.iter().cloned());
            }
        }
        seen.insert(OBJECT_TYPE.to_owned());
        seen
    }

    /// Whether `ty` is `object` or declared in `(:types ...)`.
    pub fn has_type(&self, ty: &str) -> bool {
        ty == OBJECT_TYPE || self.types.contains_key(ty)
    }
}
