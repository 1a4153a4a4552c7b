//! Semantic checks of a parsed domain (declared predicates, types, constants and variables,
//! arities, unique names), each failure placed at the offending spot of the original text.

use super::PddlError;
use super::sexpr::{Pos, Sexpr};
use crate::pddl::{ActionSchema, Condition, Domain, EffectItem, Term, TypedName};

/// The expressions of the original text that the checks point into.
#[derive(Debug, Default)]
pub(crate) struct Nodes<'a> {
    pub types: Option<&'a Sexpr>,
    pub constants: Option<&'a Sexpr>,
    pub predicates: Option<&'a Sexpr>,
    /// One per action, in the order of [`Domain::actions`].
    pub actions: Vec<&'a Sexpr>,
}

/// A cycle of the type hierarchy, if it has one: the types from one back to itself, each a
/// direct subtype of the next (`a`, `b`, `a` for `a - b b - a`). The first found in name order.
fn type_cycle(domain: &Domain) -> Option<Vec<String>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        Open,
        Done,
    }
    fn visit(
        domain: &Domain,
        ty: &str,
        marks: &mut std::collections::BTreeMap<String, Mark>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match marks.get(ty) {
            Some(Mark::Done) => return None,
            Some(Mark::Open) => {
                let from = path.iter().position(|t| t == ty).unwrap_or(0);
                let mut cycle = path[from..].to_vec();
                cycle.push(ty.to_owned());
                return Some(cycle);
            }
            None => {}
        }
        marks.insert(ty.to_owned(), Mark::Open);
        path.push(ty.to_owned());
        for parent in domain.types.get(ty).into_iter().flatten() {
            if let Some(cycle) = visit(domain, parent, marks, path) {
                return Some(cycle);
            }
        }
        path.pop();
        marks.insert(ty.to_owned(), Mark::Done);
        None
    }
    let mut marks = std::collections::BTreeMap::new();
    domain.types.keys().find_map(|ty| visit(domain, ty, &mut marks, &mut Vec::new()))
}

/// Where `atom` (not as a list head) first occurs in `node`, or the node itself.
fn at(node: &Sexpr, atom: &str) -> Pos {
    node.find_arg(atom).unwrap_or(node.pos())
}

pub(crate) fn domain(domain: &Domain, nodes: &Nodes<'_>) -> Result<(), PddlError> {
    if let Some(node) = nodes.types {
        for (ty, parents) in &domain.types {
            for parent in parents {
                if !domain.has_type(parent) {
                    return Err(at(node, parent).error(format!("type `{parent}` (parent of `{ty}`) is not declared")));
                }
            }
        }
        if let Some(cycle) = type_cycle(domain) {
            return Err(at(node, &cycle[0]).error(format!(
                "the type hierarchy has a cycle: {} (a type cannot be its own supertype)",
                cycle.iter().map(|t| format!("`{t}`")).collect::<Vec<_>>().join(" is a subtype of ")
            )));
        }
    }
    if let Some(node) = nodes.constants {
        unique(&domain.constants, node, "constant")?;
        declared_types(domain, &domain.constants, node, "the (:constants ...) section")?;
    }
    if let Some(node) = nodes.predicates {
        for (i, p) in domain.predicates.iter().enumerate() {
            if domain.predicates.iter().take(i).any(|q| q.name == p.name) {
                let pos = node
                    .items()
                    .unwrap_or_default()
                    .iter()
                    .filter(|item| item.head() == Some(p.name.as_str()))
                    .nth(1)
                    .map_or(node.pos(), Sexpr::pos);
                return Err(pos.error(format!("predicate `{}` is declared twice in (:predicates ...)", p.name)));
            }
            let what = format!("the declaration of predicate `{}`", p.name);
            let decl = node.find_list(&p.name, &|_| true).unwrap_or(node);
            declared_types(domain, &p.parameters, decl, &what)?;
        }
    }
    for (i, (action, node)) in domain.actions.iter().zip(&nodes.actions).enumerate() {
        if let Some(first) = domain.actions.iter().take(i).position(|a| a.name == action.name) {
            let first = nodes.actions.get(first).map_or(node.pos(), |n| n.pos());
            return Err(node.pos().error(format!(
                "action `{}` is defined twice; the first definition is at line {}, column {}",
                action.name, first.line, first.column
            )));
        }
        check_action(domain, action, node)?;
    }
    Ok(())
}

/// Names in `items` must differ.
pub(crate) fn unique(items: &[TypedName], node: &Sexpr, kind: &str) -> Result<(), PddlError> {
    for (i, item) in items.iter().enumerate() {
        if items.iter().take(i).any(|other| other.name == item.name) {
            let pos = nth_arg(node, &item.name, 1).unwrap_or(node.pos());
            return Err(pos.error(format!("{kind} `{}` is declared twice", item.name)));
        }
    }
    Ok(())
}

/// The `n`th (0-based) direct item of `node` equal to `atom`, in `node` or its first list.
fn nth_arg(node: &Sexpr, atom: &str, n: usize) -> Option<Pos> {
    let items = node.items()?;
    items.iter().filter(|i| i.atom() == Some(atom)).nth(n).map(Sexpr::pos)
}

fn declared_types(domain: &Domain, items: &[TypedName], node: &Sexpr, what: &str) -> Result<(), PddlError> {
    for item in items {
        for ty in &item.types {
            if !domain.has_type(ty) {
                return Err(
                    at(node, ty).error(format!("type `{ty}` is used in {what} but not declared in (:types ...)"))
                );
            }
        }
    }
    Ok(())
}

struct ActionCheck<'a> {
    domain: &'a Domain,
    node: &'a Sexpr,
    what: String,
    scope: Vec<String>,
}

fn check_action(domain: &Domain, action: &ActionSchema, node: &Sexpr) -> Result<(), PddlError> {
    let what = format!("action `{}`", action.name);
    let params = node
        .items()
        .and_then(|items| items.iter().position(|i| i.atom() == Some(":parameters")).and_then(|p| items.get(p + 1)));
    for (i, p) in action.parameters.iter().enumerate() {
        if action.parameters.iter().take(i).any(|q| q.name == p.name) {
            let var = format!("?{}", p.name);
            let pos = params.and_then(|list| nth_arg(list, &var, 1)).unwrap_or(node.pos());
            return Err(pos.error(format!("parameter `{var}` of {what} is declared twice")));
        }
    }
    declared_types(domain, &action.parameters, params.unwrap_or(node), &what)?;
    let mut check =
        ActionCheck { domain, node, what, scope: action.parameters.iter().map(|p| p.name.clone()).collect() };
    check.condition(&action.precondition)?;
    check.effects(&action.effects)
}

impl ActionCheck<'_> {
    fn terms(&self, args: &[Term]) -> Result<(), PddlError> {
        for arg in args {
            match arg {
                Term::Var(v) if !self.scope.contains(v) => {
                    let var = format!("?{v}");
                    return Err(at(self.node, &var).error(format!(
                        "variable `{var}` is used in {} but is not one of its parameters \
                         (nor bound by an enclosing forall/exists)",
                        self.what
                    )));
                }
                Term::Const(c) if !self.domain.constants.iter().any(|k| &k.name == c) => {
                    return Err(at(self.node, c).error(format!(
                        "constant `{c}` is used in {} but not declared in (:constants ...); \
                         a parameter needs a `?`",
                        self.what
                    )));
                }
                _ => {}
            }
        }
        Ok(())
    }

    fn atom(&self, predicate: &str, args: &[Term]) -> Result<(), PddlError> {
        let Some(sig) = self.domain.predicate(predicate) else {
            let pos = self.node.find_list(predicate, &|_| true).map_or(self.node.pos(), Sexpr::pos);
            return Err(pos.error(format!(
                "predicate `{predicate}` is used in {} but not declared in (:predicates ...)",
                self.what
            )));
        };
        if sig.parameters.len() != args.len() {
            let n = args.len();
            let pos = self.node.find_list(predicate, &|items| items.len() == n + 1).map_or(self.node.pos(), Sexpr::pos);
            return Err(pos.error(format!(
                "predicate `{predicate}` takes {} argument{} but is given {n} in {}",
                sig.parameters.len(),
                if sig.parameters.len() == 1 { "" } else { "s" },
                self.what
            )));
        }
        self.terms(args)
    }

    fn bind<T>(
        &mut self,
        variables: &[TypedName],
        body: impl FnOnce(&mut Self) -> Result<T, PddlError>,
    ) -> Result<T, PddlError> {
        declared_types(self.domain, variables, self.node, &self.what)?;
        let depth = self.scope.len();
        self.scope.extend(variables.iter().map(|v| v.name.clone()));
        let result = body(self);
        self.scope.truncate(depth);
        result
    }

    fn condition(&mut self, condition: &Condition) -> Result<(), PddlError> {
        match condition {
            Condition::True => Ok(()),
            Condition::Atom { predicate, args } => self.atom(predicate, args),
            Condition::Equal(a, b) => self.terms(&[a.clone(), b.clone()]),
            Condition::Not(inner) => self.condition(inner),
            Condition::And(items) | Condition::Or(items) => items.iter().try_for_each(|c| self.condition(c)),
            Condition::Imply(a, b) => {
                self.condition(a)?;
                self.condition(b)
            }
            Condition::Exists { variables, body } | Condition::Forall { variables, body } => {
                self.bind(variables, |me| me.condition(body))
            }
        }
    }

    fn effects(&mut self, effects: &[EffectItem]) -> Result<(), PddlError> {
        for effect in effects {
            match effect {
                EffectItem::Add(a) | EffectItem::Del(a) => self.atom(&a.predicate, &a.args)?,
                EffectItem::When { condition, effects } => {
                    self.condition(condition)?;
                    self.effects(effects)?;
                }
                EffectItem::Forall { variables, effects } => self.bind(variables, |me| me.effects(effects))?,
            }
        }
        Ok(())
    }
}
