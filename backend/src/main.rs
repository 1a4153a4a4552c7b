//! The `reconcile` command-line tool: `explain` and `actions` (docs/CONTRACT.md section 3), and `serve`,
//! the server of section 5.
//!
//! This is an imperative shell: it reads files and the environment, calls the pure core, and
//! prints. Exit code 0 on an answer, 2 on bad input with the reason on stderr.

mod cli;
mod eval;
mod files;
mod server;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::main()
}
