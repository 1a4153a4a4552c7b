//! Generating the embedded lexicon from WordNet (in progress).
