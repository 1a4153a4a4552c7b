//! sexpr (in progress).
