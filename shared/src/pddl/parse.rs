//! Parsing PDDL domain and problem text into [`super::Domain`] and [`super::Problem`].

use super::{Domain, Problem};
use thiserror::Error;

/// A PDDL text that could not be read, with the place (1-based line and column) and the reason.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("line {line}, column {column}: {message}")]
pub struct PddlError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

/// Parses a `(define (domain ...) ...)` text.
pub fn parse_domain(_text: &str) -> Result<Domain, PddlError> {
    Err(PddlError { line: 1, column: 1, message: "not implemented yet".into() })
}

/// Parses a `(define (problem ...) ...)` text.
pub fn parse_problem(_text: &str) -> Result<Problem, PddlError> {
    Err(PddlError { line: 1, column: 1, message: "not implemented yet".into() })
}
