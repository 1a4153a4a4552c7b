//! Developer and CI entry point (in progress).
mod lexicon;

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("lexicon") => lexicon::run(&args[1..]),
        _ => Ok(()),
    }
}
