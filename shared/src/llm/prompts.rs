//! The prompt templates of `assets/prompts/` (chain of thought and few-shot examples, as in the
//! paper), embedded at build time, and their rendering.
//!
//! A template has `{{name}}` slots. What the person wrote goes only into slots that sit between
//! `<<<` and `>>>`, and loses any `<<<` or `>>>` of its own first, so it cannot close the block
//! and pose as instructions.

use crate::oracle::Candidate;

/// The system prompt of every question.
pub const SYSTEM: &str = include_str!("../../../assets/prompts/system.md");

/// One template per question the oracle asks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Template {
    /// Reading a query into action and object phrases.
    Query,
    /// Step 1: an object phrase against the object database.
    ObjectClass,
    /// Steps 2 and 4: an action phrase against the skills.
    Action,
    /// Step 3: an object phrase against the world model's instances.
    Instance,
    /// Recovery: reading a rebuttal into claims.
    Rebuttal,
    /// Recovery: a claimed state against the model's predicates.
    State,
    /// The `fused` strategy's one question: the query reading and both matches together.
    Fused,
    /// Recovery case 1: is the object in the camera image, and where?
    Locate,
}

impl Template {
    pub const ALL: [Template; 8] = [
        Template::Query,
        Template::ObjectClass,
        Template::Action,
        Template::Instance,
        Template::Rebuttal,
        Template::State,
        Template::Fused,
        Template::Locate,
    ];

    /// The template's text, slots unfilled.
    pub fn text(self) -> &'static str {
        match self {
            Template::Query => include_str!("../../../assets/prompts/query.md"),
            Template::ObjectClass => include_str!("../../../assets/prompts/object_class.md"),
            Template::Action => include_str!("../../../assets/prompts/action.md"),
            Template::Instance => include_str!("../../../assets/prompts/instance.md"),
            Template::Rebuttal => include_str!("../../../assets/prompts/rebuttal.md"),
            Template::State => include_str!("../../../assets/prompts/state.md"),
            Template::Fused => include_str!("../../../assets/prompts/fused.md"),
            Template::Locate => include_str!("../../../assets/prompts/locate.md"),
        }
    }

    /// The slots the template has, each to be filled exactly once by [`Template::render`].
    pub fn slots(self) -> &'static [&'static str] {
        match self {
            Template::Query => &["query"],
            Template::Fused => &["classes", "actions", "query"],
            Template::ObjectClass | Template::Action | Template::Instance | Template::State => {
                &["phrase", "candidates"]
            }
            Template::Rebuttal => &["rebuttal"],
            Template::Locate => &["phrase"],
        }
    }

    /// Fills the slots. `values` pairs slot names with text; person's text must already have
    /// passed through [`quote`]. A slot without a value stays visible as `{{name}}`, which the
    /// tests catch.
    pub fn render(self, values: &[(&str, &str)]) -> String {
        let mut out = self.text().to_owned();
        for (name, value) in values {
            out = out.replace(&format!("{{{{{name}}}}}"), value);
        }
        out.trim_end().to_owned()
    }
}

/// The person's text made safe for a `<<< >>>` block: the delimiters removed, trimmed.
pub fn quote(text: &str) -> String {
    let mut out = text.to_owned();
    // Removing one delimiter can form another ("<<<<<<" less "<<<" is "<<<"), so repeat.
    while out.contains("<<<") || out.contains(">>>") {
        out = out.replace("<<<", "").replace(">>>", "");
    }
    out.trim().to_owned()
}

/// Candidates as the templates list them: one `- symbol: description; description` a line.
pub fn candidate_list(candidates: &[Candidate]) -> String {
    candidates
        .iter()
        .map(|c| {
            if c.descriptions.is_empty() {
                format!("- {}", c.symbol)
            } else {
                format!("- {}: {}", c.symbol, c.descriptions.join("; "))
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}
