//! Conversion of the `pddl` crate's syntax tree into the core's model types
//! ([`Condition`], [`EffectItem`], [`TypedName`], ...), dropping what the core does not model
//! (numeric effects) and refusing, with a position, what it cannot represent.

use super::PddlError;
use super::sexpr::Sexpr;
use crate::pddl::{AtomTemplate, Condition, EffectItem, OBJECT_TYPE, Term, TypedName};
use pddl::{
    AtomicFormula, ConditionalEffect, EffectCondition, Effects, GoalDefinition, Literal, PreconditionGoalDefinition,
    PreconditionGoalDefinitions, PreferenceGoalDefinition, PrimitiveEffect, Type, Typed, TypedList,
};

/// Where conversion errors point: the expression being converted (a section or an action).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Ctx<'a> {
    pub node: &'a Sexpr,
    /// What the node is, for messages: "action `pick-up`", "the goal".
    pub what: &'a str,
}

impl Ctx<'_> {
    /// An error at the first list headed `head` inside the node (or at the node itself).
    fn unsupported(&self, head: &str, message: &str) -> PddlError {
        let pos = self.node.find_list(head, &|_| true).map_or(self.node.pos(), Sexpr::pos);
        pos.error(format!("{message} (in {})", self.what))
    }
}

fn lower(s: &str) -> String {
    s.to_lowercase()
}

/// The types of a typed item: `["object"]` when untyped, several for `(either ...)`.
pub(crate) fn types_of(ty: &Type) -> Vec<String> {
    let types: Vec<String> = match ty {
        Type::Exactly(t) => vec![lower(t)],
        Type::EitherOf(ts) => ts.iter().map(|t| lower(t)).collect(),
    };
    if types.is_empty() { vec![OBJECT_TYPE.to_owned()] } else { types }
}

/// A typed list of names or variables (`?x ?y - block`), as [`TypedName`]s.
pub(crate) fn typed_names<T: AsRef<str>>(list: &TypedList<T>) -> Vec<TypedName> {
    list.iter().map(typed_name).collect()
}

fn typed_name<T: AsRef<str>>(item: &Typed<T>) -> TypedName {
    TypedName { name: lower(item.value().as_ref()), types: types_of(item.type_()) }
}

fn term(t: &pddl::Term, ctx: Ctx<'_>) -> Result<Term, PddlError> {
    match t {
        pddl::Term::Name(n) => Ok(Term::Const(lower(n))),
        pddl::Term::Variable(v) => Ok(Term::Var(lower(v.as_ref()))),
        pddl::Term::Function(f) => {
            let symbol: &str = f.symbol().as_ref();
            Err(ctx.unsupported(symbol, &format!("function term `({symbol} ...)` is not supported as an argument")))
        }
    }
}

fn terms(ts: &[pddl::Term], ctx: Ctx<'_>) -> Result<Vec<Term>, PddlError> {
    ts.iter().map(|t| term(t, ctx)).collect()
}

fn atomic(af: &AtomicFormula<pddl::Term>, ctx: Ctx<'_>) -> Result<Condition, PddlError> {
    Ok(match af {
        AtomicFormula::Equality(eq) => Condition::Equal(term(eq.first(), ctx)?, term(eq.second(), ctx)?),
        AtomicFormula::Predicate(p) => {
            Condition::Atom { predicate: lower(p.predicate().as_ref()), args: terms(p.values(), ctx)? }
        }
    })
}

/// `And` of `items`, with nested `And`s spliced in and `True`s dropped; a single item stands
/// alone and no item at all is `True`.
fn and(items: Vec<Condition>) -> Condition {
    let mut flat = Vec::with_capacity(items.len());
    for item in items {
        match item {
            Condition::True => {}
            Condition::And(inner) => flat.extend(inner),
            other => flat.push(other),
        }
    }
    match flat.len() {
        0 => Condition::True,
        1 => flat.pop().unwrap_or(Condition::True),
        _ => Condition::And(flat),
    }
}

/// A goal description (`<GD>`).
pub(crate) fn goal(gd: &GoalDefinition, ctx: Ctx<'_>) -> Result<Condition, PddlError> {
    Ok(match gd {
        GoalDefinition::AtomicFormula(af) => atomic(af, ctx)?,
        GoalDefinition::Literal(Literal::AtomicFormula(af)) => atomic(af, ctx)?,
        GoalDefinition::Literal(Literal::NotAtomicFormula(af)) => Condition::Not(Box::new(atomic(af, ctx)?)),
        GoalDefinition::And(items) => and(items.iter().map(|g| goal(g, ctx)).collect::<Result<_, _>>()?),
        GoalDefinition::Or(items) => Condition::Or(items.iter().map(|g| goal(g, ctx)).collect::<Result<_, _>>()?),
        GoalDefinition::Not(inner) => Condition::Not(Box::new(goal(inner, ctx)?)),
        GoalDefinition::Imply(a, b) => Condition::Imply(Box::new(goal(a, ctx)?), Box::new(goal(b, ctx)?)),
        GoalDefinition::Exists(vars, body) => {
            Condition::Exists { variables: typed_names(vars), body: Box::new(goal(body, ctx)?) }
        }
        GoalDefinition::ForAll(vars, body) => {
            Condition::Forall { variables: typed_names(vars), body: Box::new(goal(body, ctx)?) }
        }
        GoalDefinition::FluentComparison(_) => {
            return Err(comparison_error(ctx));
        }
    })
}

/// Numeric comparisons have no place in the symbolic model; point at the first one.
fn comparison_error(ctx: Ctx<'_>) -> PddlError {
    let pos = ["<", "<=", ">", ">=", "="]
        .iter()
        .filter_map(|op| {
            ctx.node.find_list(op, &|items| items.iter().skip(1).any(|i| i.items().is_some() || is_number(i)))
        })
        .map(Sexpr::pos)
        .min_by_key(|p| (p.line, p.column))
        .unwrap_or(ctx.node.pos());
    pos.error(format!(
        "numeric comparisons are not supported in conditions (in {}); only symbolic preconditions are",
        ctx.what
    ))
}

fn is_number(node: &Sexpr) -> bool {
    node.atom().is_some_and(|a| a.parse::<f64>().is_ok())
}

/// A precondition or problem goal (`<pre-GD>`), whose top-level `and` the crate has already
/// split into a list.
pub(crate) fn precondition(pre: &PreconditionGoalDefinitions, ctx: Ctx<'_>) -> Result<Condition, PddlError> {
    let items = pre.iter().map(|p| pre_gd(p, ctx)).collect::<Result<Vec<_>, _>>()?;
    Ok(and(items))
}

fn pre_gd(pre: &PreconditionGoalDefinition, ctx: Ctx<'_>) -> Result<Condition, PddlError> {
    match pre {
        PreconditionGoalDefinition::Preference(PreferenceGoalDefinition::Goal(gd)) => goal(gd, ctx),
        PreconditionGoalDefinition::Preference(PreferenceGoalDefinition::Preference(_)) => {
            Err(ctx.unsupported("preference", "preferences are not supported"))
        }
        PreconditionGoalDefinition::Forall(vars, body) => {
            Ok(Condition::Forall { variables: typed_names(vars), body: Box::new(precondition(body, ctx)?) })
        }
    }
}

/// An action's effect; numeric effects (`increase`, `decrease`, ...) are dropped.
pub(crate) fn effects(effects: &Effects, ctx: Ctx<'_>) -> Result<Vec<EffectItem>, PddlError> {
    let mut out = Vec::new();
    for effect in effects.iter() {
        match effect {
            ConditionalEffect::Effect(p) => out.extend(primitive(p, ctx)?),
            ConditionalEffect::Forall(f) => out.push(EffectItem::Forall {
                variables: typed_names(&f.variables),
                effects: self::effects(&f.effects, ctx)?,
            }),
            ConditionalEffect::When(w) => {
                let inner = match &w.effect {
                    EffectCondition::Single(p) => primitive(p, ctx)?.into_iter().collect(),
                    EffectCondition::All(ps) => {
                        let mut v = Vec::new();
                        for p in ps {
                            v.extend(primitive(p, ctx)?);
                        }
                        v
                    }
                };
                out.push(EffectItem::When { condition: goal(&w.condition, ctx)?, effects: inner });
            }
        }
    }
    Ok(out)
}

fn primitive(p: &PrimitiveEffect, ctx: Ctx<'_>) -> Result<Option<EffectItem>, PddlError> {
    let template = |af: &AtomicFormula<pddl::Term>| -> Result<AtomTemplate, PddlError> {
        match af {
            AtomicFormula::Predicate(p) => {
                Ok(AtomTemplate { predicate: lower(p.predicate().as_ref()), args: terms(p.values(), ctx)? })
            }
            AtomicFormula::Equality(_) => Err(ctx.unsupported(
                "=",
                "an equality `(= ...)` cannot be an effect; only predicates can be made true or false",
            )),
        }
    };
    Ok(match p {
        PrimitiveEffect::AtomicFormula(af) => Some(EffectItem::Add(template(af)?)),
        PrimitiveEffect::NotAtomicFormula(af) => Some(EffectItem::Del(template(af)?)),
        PrimitiveEffect::AssignNumericFluent(..) => None,
        PrimitiveEffect::AssignObjectFluent(..) => {
            return Err(ctx.unsupported("assign", "object fluents (`assign` to an object) are not supported"));
        }
    })
}
