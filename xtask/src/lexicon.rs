//! Generating the embedded lexicon from WordNet (in progress on its own branch).

/// Regenerates `assets/lexicon/`.
pub fn run(_args: &[String]) -> anyhow::Result<()> {
    anyhow::bail!("not yet available")
}
