//! The backend's library: the parts of the shell that its binary, tests and benchmarks share
//! (the language-model client and the choice of oracle).

pub mod llm;
pub mod oracles;
