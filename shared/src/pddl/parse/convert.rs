//! Conditions, effects and typed lists: the connectives (`and`, `or`, `not`, `imply`, `exists`,
//! `forall`, `when`) are walked here over the s-expression tree, and each leaf (an atomic
//! formula, a primitive or numeric effect, a typed variable list) is parsed by the `pddl` crate
//! and converted into the core's types.
//!
//! The crate could parse whole formulas, but its combinators recurse with very large stack
//! frames when they backtrack (in a debug build a failing `(or (or ...))` eight deep needs more
//! than the 2 MiB of a test thread), so only flat leaves are handed to it.

use super::sexpr::{Pos, Rendered, Sexpr};
use super::{PddlError, run, run_rendered};
use crate::pddl::{AtomTemplate, Condition, EffectItem, OBJECT_TYPE, Term, TypedName};
use nom::Parser as _;
use pddl::{AtomicFormula, PrimitiveEffect, Type, Typed, TypedList};

/// Numeric expressions (only ever dropped) may nest this deep.
const MAX_NUMERIC_DEPTH: usize = 4;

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

/// A parenthesised typed variable list such as `(?x ?y - block ?z - (either a b))`.
pub(crate) fn variables(list: &Sexpr, what: &str) -> Result<Vec<TypedName>, PddlError> {
    let Some(items) = list.items() else {
        return Err(list.pos().error(format!("expected a parenthesised variable list like `(?x - block)` in {what}")));
    };
    for item in items {
        if item.items().is_some() && item.head() != Some("either") {
            return Err(item.pos().error(format!(
                "unexpected `(` in the variable list of {what}; only `(either TYPE ...)` may be \
                 parenthesised there"
            )));
        }
    }
    if items.is_empty() {
        return Ok(Vec::new());
    }
    let mut rendered = Rendered::new();
    rendered.push_items(items);
    let parsed = run_rendered(
        |s| pddl::parsers::typed_list(pddl::parsers::parse_variable).parse(s),
        &rendered,
        list,
        &format!("the variable list of {what}"),
    )?;
    Ok(typed_names(&parsed))
}

fn term(t: &pddl::Term, pos: Pos) -> Result<Term, PddlError> {
    match t {
        pddl::Term::Name(n) => Ok(Term::Const(lower(n))),
        pddl::Term::Variable(v) => Ok(Term::Var(lower(v.as_ref()))),
        pddl::Term::Function(_) => Err(pos.error("function terms are not supported as arguments")),
    }
}

/// Arguments of a leaf must be atoms: names, `?variables` or numbers.
fn flat(node: &Sexpr, what: &str) -> Result<(), PddlError> {
    let items = node.items().unwrap_or_default();
    if let Some(inner) = items.iter().skip(1).find(|i| i.items().is_some()) {
        let head = node.head().unwrap_or_default();
        return Err(inner.pos().error(format!(
            "an argument of `({head} ...)` in {what} is in parentheses; arguments must be \
             variables (`?x`) or constants (function terms are not supported)"
        )));
    }
    Ok(())
}

/// `(p t1 t2)` or `(= t1 t2)`, parsed by the crate.
fn atomic_formula(node: &Sexpr, what: &str) -> Result<AtomicFormula<pddl::Term>, PddlError> {
    flat(node, what)?;
    run(|s| pddl::parsers::atomic_formula(pddl::parsers::parse_term).parse(s), node, &format!("an atom in {what}"))
}

fn numeric_error(node: &Sexpr, what: &str) -> PddlError {
    node.pos().error(format!(
        "numeric comparisons are not supported in conditions (in {what}); only symbolic \
         preconditions are"
    ))
}

fn args<'a>(node: &'a Sexpr, n: usize, shape: &str, what: &str) -> Result<&'a [Sexpr], PddlError> {
    let items = node.items().unwrap_or_default();
    match items.get(1..) {
        Some(rest) if rest.len() == n => Ok(rest),
        _ => Err(node.pos().error(format!("expected `{shape}` in {what}"))),
    }
}

/// A precondition or goal formula (`()` is `True`).
pub(crate) fn condition(node: &Sexpr, what: &str) -> Result<Condition, PddlError> {
    let Some(items) = node.items() else {
        return Err(node.pos().error(format!(
            "expected a condition in parentheses in {what}, found `{}`",
            node.atom().unwrap_or_default()
        )));
    };
    if items.is_empty() {
        return Ok(Condition::True);
    }
    let Some(head) = node.head() else {
        return Err(node.pos().error(format!("a condition in {what} must start with a name, not `(`")));
    };
    let children = |rest: &[Sexpr]| rest.iter().map(|c| condition(c, what)).collect::<Result<Vec<_>, _>>();
    let rest = items.get(1..).unwrap_or_default();
    Ok(match head {
        "and" => and(children(rest)?),
        "or" => Condition::Or(children(rest)?),
        "not" => {
            let [x] = args(node, 1, "(not CONDITION)", what)? else {
                return unreachable_shape(node);
            };
            Condition::Not(Box::new(condition(x, what)?))
        }
        "imply" => {
            let [a, b] = args(node, 2, "(imply CONDITION CONDITION)", what)? else {
                return unreachable_shape(node);
            };
            Condition::Imply(Box::new(condition(a, what)?), Box::new(condition(b, what)?))
        }
        "exists" | "forall" => {
            let shape = format!("({head} (?x - TYPE ...) CONDITION)");
            let [vars, body] = args(node, 2, &shape, what)? else {
                return unreachable_shape(node);
            };
            let variables = self::variables(vars, what)?;
            let body = Box::new(condition(body, what)?);
            if head == "exists" { Condition::Exists { variables, body } } else { Condition::Forall { variables, body } }
        }
        "<" | "<=" | ">" | ">=" => return Err(numeric_error(node, what)),
        "=" if rest.iter().any(|i| i.items().is_some()) => return Err(numeric_error(node, what)),
        "preference" => {
            return Err(node.pos().error(format!("preferences are not supported (in {what})")));
        }
        "when" | "increase" | "decrease" | "assign" | "scale-up" | "scale-down" => {
            return Err(node.pos().error(format!("`{head}` belongs in an effect, not in a condition (in {what})")));
        }
        _ => match atomic_formula(node, what)? {
            AtomicFormula::Equality(eq) => {
                Condition::Equal(term(eq.first(), node.pos())?, term(eq.second(), node.pos())?)
            }
            AtomicFormula::Predicate(p) => Condition::Atom {
                predicate: lower(p.predicate().as_ref()),
                args: p.values().iter().map(|t| term(t, node.pos())).collect::<Result<_, _>>()?,
            },
        },
    })
}

/// `args` checked the length already; this keeps the destructuring total without a panic.
fn unreachable_shape<T>(node: &Sexpr) -> Result<T, PddlError> {
    Err(node.pos().error("malformed expression"))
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
    if flat.len() > 1 { Condition::And(flat) } else { flat.pop().unwrap_or(Condition::True) }
}

/// An action's effect (`()` is no effect). Numeric effects (`increase`, ...) are dropped.
pub(crate) fn effect(node: &Sexpr, what: &str) -> Result<Vec<EffectItem>, PddlError> {
    let Some(items) = node.items() else {
        return Err(node.pos().error(format!(
            "expected an effect in parentheses in {what}, found `{}`",
            node.atom().unwrap_or_default()
        )));
    };
    if items.is_empty() {
        return Ok(Vec::new());
    }
    let Some(head) = node.head() else {
        return Err(node.pos().error(format!("an effect in {what} must start with a name, not `(`")));
    };
    Ok(match head {
        "and" => {
            let mut out = Vec::new();
            for child in items.iter().skip(1) {
                out.extend(effect(child, what)?);
            }
            out
        }
        "forall" => {
            let [vars, body] = args(node, 2, "(forall (?x - TYPE ...) EFFECT)", what)? else {
                return unreachable_shape(node);
            };
            vec![EffectItem::Forall { variables: variables(vars, what)?, effects: effect(body, what)? }]
        }
        "when" => {
            let [c, e] = args(node, 2, "(when CONDITION EFFECT)", what)? else {
                return unreachable_shape(node);
            };
            vec![EffectItem::When { condition: condition(c, what)?, effects: effect(e, what)? }]
        }
        "not" => {
            let [inner] = args(node, 1, "(not (PREDICATE ...))", what)? else {
                return unreachable_shape(node);
            };
            if inner.items().is_none() {
                return Err(inner.pos().error(format!("expected `(not (PREDICATE ...))` in {what}")));
            }
            flat(inner, what)?;
            primitive(node, what)?.into_iter().collect()
        }
        "increase" | "decrease" | "assign" | "scale-up" | "scale-down" => {
            if node.depth() > MAX_NUMERIC_DEPTH {
                return Err(node
                    .pos()
                    .error(format!("numeric expression nested more than {MAX_NUMERIC_DEPTH} deep in {what}")));
            }
            primitive(node, what)?.into_iter().collect()
        }
        "exists" | "or" | "imply" | "<" | "<=" | ">" | ">=" => {
            return Err(node.pos().error(format!("`{head}` cannot be used in an effect (in {what})")));
        }
        _ => {
            flat(node, what)?;
            primitive(node, what)?.into_iter().collect()
        }
    })
}

/// A primitive effect parsed by the crate: an atom, a negated atom or a numeric update.
fn primitive(node: &Sexpr, what: &str) -> Result<Option<EffectItem>, PddlError> {
    let parsed = run(|s| pddl::parsers::parse_p_effect(s), node, &format!("an effect in {what}"))?;
    let template = |af: &AtomicFormula<pddl::Term>| -> Result<AtomTemplate, PddlError> {
        match af {
            AtomicFormula::Predicate(p) => Ok(AtomTemplate {
                predicate: lower(p.predicate().as_ref()),
                args: p.values().iter().map(|t| term(t, node.pos())).collect::<Result<_, _>>()?,
            }),
            AtomicFormula::Equality(_) => Err(node.pos().error(format!(
                "an equality `(= ...)` cannot be an effect (in {what}); only predicates can be made \
                 true or false"
            ))),
        }
    };
    Ok(match parsed {
        PrimitiveEffect::AtomicFormula(af) => Some(EffectItem::Add(template(&af)?)),
        PrimitiveEffect::NotAtomicFormula(af) => Some(EffectItem::Del(template(&af)?)),
        PrimitiveEffect::AssignNumericFluent(..) => None,
        PrimitiveEffect::AssignObjectFluent(..) => {
            return Err(node.pos().error(format!("object fluents are not supported (in {what})")));
        }
    })
}
