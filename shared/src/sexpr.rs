//! A small reader for the ground literals written in scene files and rebuttals:
//! `(closed microwave$5)`, `(hand_empty)`, `(not (open drawer$1))`.
//!
//! Robot instance ids contain `$`, which PDDL names do not, so scene literals are read here and
//! not by the PDDL parser. Names are lower-cased, as everywhere in the core.

use crate::pddl::Atom;
use std::fmt;

/// A ground literal: an atom or its negation.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Literal {
    pub positive: bool,
    pub atom: Atom,
}

impl fmt::Display for Literal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.positive { write!(f, "{}", self.atom) } else { write!(f, "(not {})", self.atom) }
    }
}

/// Reads one literal. The error says what is wrong, for a message that also names the place.
pub fn parse_literal(text: &str) -> Result<Literal, String> {
    let tokens = tokenize(text)?;
    let mut pos = 0;
    let literal = literal(&tokens, &mut pos)?;
    if pos != tokens.len() {
        return Err(format!("unexpected `{}` after the literal", tokens[pos]));
    }
    Ok(literal)
}

/// Reads one positive ground atom, refusing `(not ...)`.
pub fn parse_atom(text: &str) -> Result<Atom, String> {
    let literal = parse_literal(text)?;
    if !literal.positive {
        return Err("a state lists only true atoms; a negated literal is not allowed here".into());
    }
    Ok(literal.atom)
}

fn tokenize(text: &str) -> Result<Vec<String>, String> {
    let mut tokens = Vec::new();
    let mut current = String::new();
    for c in text.chars() {
        match c {
            '(' | ')' => {
                if !current.is_empty() {
                    tokens.push(std::mem::take(&mut current));
                }
                tokens.push(c.to_string());
            }
            c if c.is_whitespace() => {
                if !current.is_empty() {
                    tokens.push(std::mem::take(&mut current));
                }
            }
            c if c.is_alphanumeric() || "_-$.#@:/?".contains(c) => {
                current.extend(c.to_lowercase());
            }
            other => return Err(format!("unexpected character `{other}`")),
        }
    }
    if !current.is_empty() {
        tokens.push(current);
    }
    if tokens.is_empty() {
        return Err("the literal is empty".into());
    }
    Ok(tokens)
}

fn expect(tokens: &[String], pos: &mut usize, want: &str) -> Result<(), String> {
    match tokens.get(*pos) {
        Some(t) if t == want => {
            *pos += 1;
            Ok(())
        }
        Some(t) => Err(format!("expected `{want}`, found `{t}`")),
        None => Err(format!("expected `{want}`, found the end of the literal")),
    }
}

fn literal(tokens: &[String], pos: &mut usize) -> Result<Literal, String> {
    expect(tokens, pos, "(")?;
    match tokens.get(*pos).map(String::as_str) {
        Some("not") => {
            *pos += 1;
            let inner = atom_body(tokens, pos)?;
            expect(tokens, pos, ")")?;
            Ok(Literal { positive: false, atom: inner })
        }
        _ => {
            *pos -= 1;
            Ok(Literal { positive: true, atom: atom_body(tokens, pos)? })
        }
    }
}

fn atom_body(tokens: &[String], pos: &mut usize) -> Result<Atom, String> {
    expect(tokens, pos, "(")?;
    let predicate = match tokens.get(*pos) {
        Some(t) if t != "(" && t != ")" => t.clone(),
        Some(t) => return Err(format!("expected a predicate name, found `{t}`")),
        None => return Err("expected a predicate name, found the end of the literal".into()),
    };
    *pos += 1;
    let mut args = Vec::new();
    loop {
        match tokens.get(*pos).map(String::as_str) {
            Some(")") => {
                *pos += 1;
                return Ok(Atom { predicate, args });
            }
            Some("(") => return Err("a ground literal's arguments are names, not lists".into()),
            Some(t) if t.starts_with('?') => {
                return Err(format!("`{t}` is a variable; a ground literal names objects"));
            }
            Some(t) => {
                args.push(t.to_owned());
                *pos += 1;
            }
            None => return Err("missing `)` at the end of the literal".into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(input: &str, expected: Result<&str, &str>) {
        let got = parse_literal(input).map(|l| l.to_string());
        assert_eq!(got.as_deref().map_err(String::as_str), expected, "input {input:?}");
    }

    #[test]
    fn literals() {
        check("(closed microwave$5)", Ok("(closed microwave$5)"));
        check("  ( Hand_Empty )", Ok("(hand_empty)"));
        check("(not (open Drawer$1))", Ok("(not (open drawer$1))"));
        check("(in mug_green$2 microwave$5)", Ok("(in mug_green$2 microwave$5)"));
        check("", Err("the literal is empty"));
        check("closed microwave$5", Err("expected `(`, found `closed`"));
        check("(closed microwave$5", Err("missing `)` at the end of the literal"));
        check("(closed ?x)", Err("`?x` is a variable; a ground literal names objects"));
        check("(closed (a))", Err("a ground literal's arguments are names, not lists"));
        check("(a) (b)", Err("unexpected `(` after the literal"));
        check("(a \"b\")", Err("unexpected character `\"`"));
        check("(not (a) (b))", Err("expected `)`, found `(`"));
    }

    #[test]
    fn atoms_refuse_negation() {
        assert!(parse_atom("(not (open d))").is_err());
        assert_eq!(parse_atom("(open d)").map(|a| a.to_string()), Ok("(open d)".to_owned()));
    }
}
