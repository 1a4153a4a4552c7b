//! naming (in progress).
