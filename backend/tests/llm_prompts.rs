//! The prompts' few-shot examples use words that no query or rebuttal of an episode or a test
//! uses, so a model that copies an example ("greenish cup" for "the green mug") is caught by
//! the grounding check instead of passing for a good reading.
#![expect(clippy::unwrap_used, reason = "tests fail loudly")]

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use reconcile_core::llm::grounding::words;
use reconcile_core::llm::prompts::Template;
use serde_json::Value;

/// Words that carry no content: the frame of a question, prepositions, particles.
const FRAME: &[&str] = &[
    "a", "about", "after", "already", "an", "and", "answer", "are", "be", "but", "by", "can", "can't", "cannot", "do",
    "does", "don't", "down", "for", "from", "hey", "i", "in", "into", "is", "isn't", "issue", "it", "me", "my", "no",
    "not", "of", "off", "on", "only", "or", "out", "please", "question", "right", "robot", "so", "the", "there", "to",
    "up", "what", "why", "will", "with", "won't", "you", "your",
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Every file under `dir` (recursively) whose name ends with one of `endings`.
fn files(dir: &Path, endings: &[&str], out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        if path.is_dir() {
            // Installed packages (e2e's node_modules) and hidden folders are no one's queries.
            if name != "node_modules" && !name.starts_with('.') {
                files(&path, endings, out);
            }
        } else if endings.iter().any(|e| path.to_string_lossy().ends_with(e)) {
            out.push(path);
        }
    }
}

/// The phrases the templates show the model: the example inputs, the phrases of the example
/// answers, and every quoted phrase of the instructions.
fn example_phrases() -> Vec<(Template, String)> {
    let mut out = Vec::new();
    for template in Template::ALL {
        for line in template.text().lines() {
            let line = line.trim();
            for prefix in ["Question: ", "Answer: "] {
                if let Some(rest) = line.strip_prefix(prefix)
                    && !rest.starts_with('{')
                {
                    out.push((template, rest.to_owned()));
                }
            }
            let json_start = line.find("{\"");
            let instructions = &line[..json_start.unwrap_or(line.len())];
            out.extend(quoted(instructions).into_iter().map(|q| (template, q)));
            if let Some(start) = json_start
                && let Ok(value) = serde_json::from_str::<Value>(line[start..].trim_end_matches(['.', ' ']))
            {
                collect_phrases(&value, &mut |p| out.push((template, p.to_owned())));
            }
        }
    }
    out
}

/// The `"..."` parts of a text.
fn quoted(text: &str) -> Vec<String> {
    text.split('"').skip(1).step_by(2).map(str::to_owned).collect()
}

/// The phrase fields of an example answer (`text`, `action`, `subject`, `state`).
fn collect_phrases(value: &Value, found: &mut dyn FnMut(&str)) {
    match value {
        Value::Object(map) => {
            for (key, v) in map {
                match (key.as_str(), v) {
                    ("text" | "action" | "subject" | "state", Value::String(s)) => found(s),
                    _ => collect_phrases(v, found),
                }
            }
        }
        Value::Array(items) => items.iter().for_each(|v| collect_phrases(v, found)),
        _ => {}
    }
}

/// The words of what people say in the episodes and the tests: every episode's query and
/// rebuttal, and every string literal of a test source that reads like a person's sentence.
fn query_words() -> BTreeSet<String> {
    let mut texts = Vec::new();
    let mut episodes = Vec::new();
    files(&root().join("assets/episodes"), &[".json"], &mut episodes);
    assert!(episodes.len() >= 5, "the episodes are found: {episodes:?}");
    for path in episodes {
        let Ok(file) = serde_json::from_str::<Value>(&std::fs::read_to_string(&path).unwrap()) else {
            continue;
        };
        for episode in file["episodes"].as_array().into_iter().flatten() {
            for key in ["query", "rebuttal"] {
                if let Some(text) = episode[key].as_str() {
                    texts.push(text.to_owned());
                }
            }
        }
    }
    let mut sources = Vec::new();
    for dir in ["backend/tests", "backend/src", "shared/src", "shared/tests", "frontend/tests", "e2e"] {
        files(&root().join(dir), &[".rs", ".js", ".mjs", ".ts", ".py"], &mut sources);
    }
    let this_file = Path::new(file!()).file_name().unwrap().to_owned();
    for path in sources
        .iter()
        .filter(|p| p.file_name() != Some(&this_file) && !p.starts_with(root().join("shared/src/llm/grounding.rs")))
    {
        let text = std::fs::read_to_string(path).unwrap_or_default();
        for literal in quoted(&text) {
            let lower = literal.to_lowercase();
            let sentence = literal.contains(' ')
                && (literal.contains('?')
                    || literal.contains('!')
                    || ["why ", "but ", "no, ", "hey ", "and the "].iter().any(|s| lower.starts_with(s)));
            if sentence {
                texts.push(literal);
            }
        }
    }
    texts.iter().flat_map(|t| words(t)).collect()
}

#[test]
fn the_examples_use_words_no_query_uses() {
    let used = query_words();
    assert!(used.contains("mug") && used.contains("microwave"), "the kitchen's queries are read");
    let mut clashes = Vec::new();
    let phrases = example_phrases();
    assert!(phrases.len() > 40, "the examples are read: {phrases:?}");
    for (template, phrase) in &phrases {
        for word in words(phrase) {
            if !FRAME.contains(&word.as_str()) && used.contains(&word) {
                clashes.push(format!("{template:?}: {word:?} of {phrase:?}"));
            }
        }
    }
    clashes.sort();
    clashes.dedup();
    assert!(clashes.is_empty(), "the examples share words with the queries:\n{}", clashes.join("\n"));
}
