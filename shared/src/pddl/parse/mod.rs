//! Parsing PDDL domain and problem text into [`super::Domain`] and [`super::Problem`].
//!
//! The text is first read by a small s-expression reader (`sexpr`) that keeps positions,
//! checks the parentheses and bounds the nesting. Flat sections (`(:requirements ...)`,
//! `(:types ...)`, `(:constants ...)`, `(:predicates ...)`, `(:functions ...)`, `(:objects ...)`,
//! `(:init ...)`) and the leaves of formulas (atoms, primitive and numeric effects, typed
//! variable lists) are rendered as normalised text (lower case, one space between expressions,
//! so `(a)(b)` becomes `(a) (b)`) and parsed by the `pddl` crate; the connectives of conditions
//! and effects are walked in `convert`, because the crate's deep backtracking would need
//! megabytes of stack. Sections and action keys may come in any order. The domain is then
//! checked (`validate`) for the mistakes people make when writing one.

mod convert;
mod sexpr;
mod validate;

use super::{ActionSchema, Atom, Condition, Domain, OBJECT_TYPE, PredicateSig, Problem};
use pddl::parsers::{ParseResult, Span};
use sexpr::{Pos, Rendered, Sexpr};
use thiserror::Error;

/// A PDDL text that could not be read, with the place (1-based line and column) and the reason.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("line {line}, column {column}: {message}")]
pub struct PddlError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

/// Texts larger than this are refused outright (a domain is a few kilobytes).
const MAX_TEXT_BYTES: usize = 8 * 1024 * 1024;

/// Parses a `(define (domain ...) ...)` text.
pub fn parse_domain(text: &str) -> Result<Domain, PddlError> {
    let forms = read(text)?;
    let (name, sections) = definition(&forms, "domain")?;
    let mut domain = Domain { name, ..Domain::default() };
    let mut seen: Vec<(&str, Pos)> = Vec::new();
    let mut actions: Vec<(ActionSchema, &Sexpr)> = Vec::new();
    let mut nodes = validate::Nodes::default();
    for section in sections {
        let head = section_head(section, "domain")?;
        if head != ":action" {
            once(&mut seen, head, section.pos())?;
        }
        match head {
            ":requirements" => domain.requirements = requirements(section)?,
            ":types" => {
                nodes.types = Some(section);
                if has_body(section) {
                    let types = run(|s| pddl::parsers::parse_types_def(s), section, "the (:types ...) section")?;
                    for item in convert::typed_names(types.values()) {
                        if item.name == OBJECT_TYPE {
                            continue;
                        }
                        let parents = domain.types.entry(item.name).or_default();
                        for t in item.types {
                            if !parents.contains(&t) {
                                parents.push(t);
                            }
                        }
                    }
                }
            }
            ":constants" => {
                nodes.constants = Some(section);
                if has_body(section) {
                    let constants =
                        run(|s| pddl::parsers::parse_constants_def(s), section, "the (:constants ...) section")?;
                    domain.constants = convert::typed_names(&constants);
                }
            }
            ":predicates" => {
                nodes.predicates = Some(section);
                if has_body(section) {
                    let predicates =
                        run(|s| pddl::parsers::parse_predicates_def(s), section, "the (:predicates ...) section")?;
                    domain.predicates = predicates
                        .values()
                        .iter()
                        .map(|p| PredicateSig {
                            name: p.name().to_lowercase(),
                            parameters: convert::typed_names(p.variables()),
                        })
                        .collect();
                }
            }
            // Numeric fluents such as `(total-cost)`: read to check the syntax, then dropped.
            ":functions" => {
                if has_body(section) {
                    run(|s| pddl::parsers::parse_functions_def(s), section, "the (:functions ...) section")?;
                }
            }
            ":action" => actions.push((action(section)?, section)),
            ":constraints" | ":derived" | ":durative-action" | ":timeless" | ":extends" => {
                return Err(section
                    .pos()
                    .error(format!("`({head} ...)` is not supported: only STRIPS/ADL-style actions (:action) are")));
            }
            other => {
                return Err(section.pos().error(format!(
                    "unknown domain section `({other} ...)`; expected :requirements, :types, :constants, \
                     :predicates, :functions or :action"
                )));
            }
        }
    }
    // A parent type used in (:types ...) without being declared itself is a subtype of object.
    let parents: Vec<String> = domain.types.values().flatten().cloned().collect();
    for parent in parents {
        if parent != OBJECT_TYPE {
            domain.types.entry(parent).or_insert_with(|| vec![OBJECT_TYPE.to_owned()]);
        }
    }
    nodes.actions = actions.iter().map(|(_, node)| *node).collect();
    domain.actions = actions.into_iter().map(|(a, _)| a).collect();
    validate::domain(&domain, &nodes)?;
    Ok(domain)
}

/// Parses a `(define (problem ...) ...)` text.
pub fn parse_problem(text: &str) -> Result<Problem, PddlError> {
    let forms = read(text)?;
    let (name, sections) = definition(&forms, "problem")?;
    let mut problem = Problem { name, domain_name: String::new(), objects: Vec::new(), init: Vec::new(), goal: None };
    let mut seen: Vec<(&str, Pos)> = Vec::new();
    let mut objects_node = None;
    for section in sections {
        let head = section_head(section, "problem")?;
        once(&mut seen, head, section.pos())?;
        match head {
            ":domain" => match section.items() {
                Some([_, Sexpr::Atom(name, _)]) => problem.domain_name = name.clone(),
                _ => {
                    return Err(section.pos().error("expected `(:domain NAME)` with exactly one name"));
                }
            },
            ":requirements" => {
                requirements(section)?;
            }
            ":objects" => {
                objects_node = Some(section);
                if has_body(section) {
                    let objects = run(
                        |s| pddl::parsers::parse_problem_objects_declaration(s),
                        section,
                        "the (:objects ...) section",
                    )?;
                    problem.objects = convert::typed_names(objects.values());
                }
            }
            ":init" => problem.init = init(section)?,
            ":goal" => match section.items() {
                Some([_, goal]) => problem.goal = Some(convert::condition(goal, "the goal")?),
                _ => {
                    return Err(section.pos().error("expected `(:goal CONDITION)` with exactly one condition"));
                }
            },
            // Plan metrics and the deprecated length spec have no bearing on applicability.
            ":metric" | ":length" => {}
            ":constraints" => {
                return Err(section.pos().error("`(:constraints ...)` is not supported in problems"));
            }
            other => {
                return Err(section.pos().error(format!(
                    "unknown problem section `({other} ...)`; expected :domain, :requirements, :objects, \
                     :init, :goal or :metric"
                )));
            }
        }
    }
    if problem.domain_name.is_empty() {
        return Err(forms
            .first()
            .map_or(Pos { line: 1, column: 1 }, Sexpr::pos)
            .error("the problem has no `(:domain NAME)` section"));
    }
    if let Some(node) = objects_node {
        validate::unique(&problem.objects, node, "object")?;
    }
    Ok(problem)
}

fn read(text: &str) -> Result<Vec<Sexpr>, PddlError> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(Pos { line: 1, column: 1 }.error(format!(
            "the text is {} bytes long; PDDL texts over {MAX_TEXT_BYTES} bytes are refused",
            text.len()
        )));
    }
    sexpr::read(text)
}

/// Checks that the text is exactly one `(define (KIND NAME) ...)` and returns the name and the
/// sections after it.
fn definition<'a>(forms: &'a [Sexpr], kind: &str) -> Result<(String, &'a [Sexpr]), PddlError> {
    let expected = format!("expected `(define ({kind} NAME) ...)`");
    let Some(first) = forms.first() else {
        return Err(Pos { line: 1, column: 1 }.error(format!("the text holds no PDDL: {expected}")));
    };
    if let Some(extra) = forms.get(1) {
        return Err(extra
            .pos()
            .error(format!("unexpected text after the end of the {kind} definition (one definition per text)")));
    }
    let items = match first {
        Sexpr::List(items, _, _) if first.head() == Some("define") => items,
        _ => return Err(first.pos().error(expected)),
    };
    let Some(header) = items.get(1) else {
        return Err(first.pos().error(format!("`(define` is empty: {expected}")));
    };
    let name = match header.items() {
        Some([Sexpr::Atom(k, _), Sexpr::Atom(name, _)]) if k == kind => name.clone(),
        Some([Sexpr::Atom(k, pos), ..]) if k != kind => {
            return Err(pos.error(format!("this is a `{k}` definition, but a {kind} was expected")));
        }
        _ => {
            return Err(header.pos().error(format!("{expected}: the first part must be `({kind} NAME)`")));
        }
    };
    Ok((name, items.get(2..).unwrap_or_default()))
}

fn section_head<'a>(section: &'a Sexpr, kind: &str) -> Result<&'a str, PddlError> {
    match section.head() {
        Some(head) if head.starts_with(':') => Ok(head),
        _ => Err(section.pos().error(format!(
            "expected a {kind} section such as `(:{} ...)` here",
            if kind == "domain" { "action" } else { "init" }
        ))),
    }
}

fn once<'a>(seen: &mut Vec<(&'a str, Pos)>, head: &'a str, pos: Pos) -> Result<(), PddlError> {
    if let Some((_, first)) = seen.iter().find(|(h, _)| *h == head) {
        return Err(pos.error(format!(
            "a second `({head} ...)` section; the first is at line {}, column {}",
            first.line, first.column
        )));
    }
    seen.push((head, pos));
    Ok(())
}

fn has_body(section: &Sexpr) -> bool {
    section.items().is_some_and(|items| items.len() > 1)
}

/// Runs a `pddl` crate parser on the normalised text of `node`; it must read all of it.
fn run<T, F>(parser: F, node: &Sexpr, what: &str) -> Result<T, PddlError>
where
    F: for<'a> FnOnce(Span<'a>) -> ParseResult<'a, T>,
{
    let mut rendered = Rendered::new();
    rendered.push(node);
    run_rendered(parser, &rendered, node, what)
}

/// Runs a `pddl` crate parser on already rendered text; it must read all of it.
fn run_rendered<T, F>(parser: F, rendered: &Rendered, node: &Sexpr, what: &str) -> Result<T, PddlError>
where
    F: for<'a> FnOnce(Span<'a>) -> ParseResult<'a, T>,
{
    let offset = match parser(Span::new(&rendered.text)) {
        Ok((rest, value)) if rest.fragment().trim().is_empty() => return Ok(value),
        Ok((rest, _)) => rest.location_offset(),
        Err(nom::Err::Error(e) | nom::Err::Failure(e)) => e.input.location_offset(),
        Err(nom::Err::Incomplete(_)) => rendered.text.len(),
    };
    let pos = rendered.origin(offset).unwrap_or(node.pos());
    let word = rendered.word_at(offset);
    let near = if word.is_empty() { String::new() } else { format!(" at `{word}`") };
    Err(pos.error(format!("cannot read {what}: the PDDL syntax does not allow what comes{near}")))
}

/// `(:requirements :strips ...)`: each key must be one PDDL 3.1 knows.
fn requirements(section: &Sexpr) -> Result<Vec<String>, PddlError> {
    let items = section.items().unwrap_or_default();
    let mut out = Vec::new();
    for item in items.iter().skip(1) {
        let known = item.atom().and_then(|key| {
            let mut rendered = Rendered::new();
            rendered.push(item);
            match pddl::parsers::parse_require_key(Span::new(&rendered.text)) {
                Ok((rest, req)) if rest.fragment().is_empty() => Some(req.as_str().to_owned()),
                _ => None,
            }
            .filter(|r| r == key)
        });
        match known {
            Some(req) => {
                if !out.contains(&req) {
                    out.push(req);
                }
            }
            None => {
                let shown = item.atom().unwrap_or("(...)");
                return Err(item.pos().error(format!(
                    "unknown requirement `{shown}`; PDDL requirements look like `:strips`, `:typing`, \
                     `:negative-preconditions`, `:adl`"
                )));
            }
        }
    }
    Ok(out)
}

/// `(:init ...)`: the true ground atoms; numeric values and negative literals (the initial state
/// is closed-world) are dropped.
fn init(section: &Sexpr) -> Result<Vec<Atom>, PddlError> {
    let elements = run(|s| pddl::parsers::parse_problem_init_def(s), section, "the (:init ...) section")?;
    let mut atoms: Vec<Atom> = Vec::new();
    for element in elements.iter() {
        match element {
            pddl::InitElement::Literal(pddl::Literal::AtomicFormula(pddl::AtomicFormula::Predicate(p))) => {
                let atom = Atom::new(p.predicate().to_lowercase(), p.values().iter().map(|n| n.to_lowercase()));
                if !atoms.contains(&atom) {
                    atoms.push(atom);
                }
            }
            pddl::InitElement::Literal(_) | pddl::InitElement::IsValue(..) | pddl::InitElement::IsObject(..) => {}
            pddl::InitElement::At(..) => {
                let pos = section.find_list("at", &|items| items.len() == 3).map_or(section.pos(), Sexpr::pos);
                return Err(pos.error("timed initial literals `(at TIME ...)` are not supported"));
            }
        }
    }
    Ok(atoms)
}

/// One `(:action NAME :parameters (...) :precondition ... :effect ...)`, its keys in any order.
fn action(section: &Sexpr) -> Result<ActionSchema, PddlError> {
    let items = section.items().unwrap_or_default();
    let name = match items.get(1) {
        Some(Sexpr::Atom(name, _)) if !name.starts_with(':') => name.clone(),
        Some(other) => {
            return Err(other.pos().error("expected the action's name after `(:action`"));
        }
        None => return Err(section.pos().error("`(:action` needs a name")),
    };
    let mut parts: [Option<&Sexpr>; 3] = [None, None, None];
    let keys = [":parameters", ":precondition", ":effect"];
    let mut rest = items.get(2..).unwrap_or_default().iter();
    while let Some(key) = rest.next() {
        let slot = key.atom().and_then(|k| keys.iter().position(|known| *known == k));
        let Some(slot) = slot else {
            return Err(key.pos().error(format!(
                "unexpected `{}` in action `{name}`; expected :parameters, :precondition or :effect",
                key.atom().unwrap_or("(...)")
            )));
        };
        let Some(value) = rest.next() else {
            return Err(key.pos().error(format!("`{}` in action `{name}` has no value", keys[slot])));
        };
        if let Some(slot_value) = parts.get_mut(slot) {
            if slot_value.is_some() {
                return Err(key.pos().error(format!("action `{name}` gives `{}` twice", keys[slot])));
            }
            *slot_value = Some(value);
        }
    }
    let [parameters, precondition, effect] = parts;
    let what = format!("action `{name}`");
    Ok(ActionSchema {
        parameters: match parameters {
            Some(p) => convert::variables(p, &format!("the parameters of {what}"))?,
            None => Vec::new(),
        },
        precondition: match precondition {
            Some(p) => convert::condition(p, &what)?,
            None => Condition::True,
        },
        effects: match effect {
            Some(e) => convert::effect(e, &what)?,
            None => Vec::new(),
        },
        name,
    })
}
