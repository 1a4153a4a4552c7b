//! The questions the oracle asks, as request values: one [`ChatRequest`] per step, from the
//! templates, with the answer's schema and the live candidate symbols as its `enum`s.

use base64::Engine;
use serde_json::Value;

use super::answers::{
    FusedAnswer, LocateAnswer, MAX_TEXT_CHARS, MatchAnswer, QueryAnswer, RebuttalAnswer, max_tokens_for, offer_phrases,
    restrict, schema_for,
};
use super::grounding::phrase_spans;
use super::prompts::{SYSTEM, Template, candidate_list, quote};
use super::protocol::{ChatRequest, Content, ContentPart, ImageUrl, Message, ResponseFormat};
use crate::oracle::{Candidate, MatchKind};

/// The model the paper uses, as vLLM and the model card name it.
pub const DEFAULT_MODEL: &str = "mistralai/Mistral-Small-3.2-24B-Instruct-2506";
/// The sampling temperature of every question (the model card recommends a low one).
pub const TEMPERATURE: f64 = 0.15;
/// The sampling seed sent with every question unless configured otherwise, so that a run can be
/// repeated on a server that honours it (vLLM, llama-server).
pub const DEFAULT_SEED: u64 = 0;

/// Which model to ask, and how.
#[derive(Debug, Clone, PartialEq)]
pub struct LlmConfig {
    pub model: String,
    pub temperature: f64,
    /// The `seed` of every request; `None` sends none.
    pub seed: Option<u64>,
}

impl Default for LlmConfig {
    fn default() -> Self {
        LlmConfig { model: DEFAULT_MODEL.into(), temperature: TEMPERATURE, seed: Some(DEFAULT_SEED) }
    }
}

impl LlmConfig {
    pub fn with_model(model: impl Into<String>) -> Self {
        LlmConfig { model: model.into(), ..LlmConfig::default() }
    }
}

/// The schema name of each matching question.
pub fn match_question_name(kind: MatchKind) -> &'static str {
    match kind {
        MatchKind::ObjectClass => "object_class_match",
        MatchKind::Action => "action_match",
        MatchKind::Instance => "instance_match",
        MatchKind::State => "state_match",
    }
}

/// One question; its `max_tokens` is what the longest answer of `schema` needs.
fn request(config: &LlmConfig, name: &str, schema: Value, user: Content) -> ChatRequest {
    ChatRequest {
        model: config.model.clone(),
        messages: vec![Message::system(SYSTEM.trim_end()), Message { role: "user".into(), content: user }],
        temperature: config.temperature,
        max_tokens: max_tokens_for(&schema),
        seed: config.seed,
        response_format: ResponseFormat::json_schema(name, schema),
    }
}

/// The schema of an answer that reads phrases in `text`: the person's words are its phrases'
/// `enum` when the text is short enough ([`phrase_spans`]).
fn reading_schema(mut schema: Value, text: &str) -> Value {
    if let Some(spans) = phrase_spans(text, MAX_TEXT_CHARS) {
        offer_phrases(&mut schema, &spans);
    }
    schema
}

/// Reading a query (stepwise).
pub fn query_question(config: &LlmConfig, query: &str) -> ChatRequest {
    let prompt = Template::Query.render(&[("query", &quote(query))]);
    request(config, "query_reading", reading_schema(schema_for::<QueryAnswer>(), query), Content::Text(prompt))
}

/// Which of `candidates` `phrase` means (stepwise; every kind).
pub fn match_question(config: &LlmConfig, kind: MatchKind, phrase: &str, candidates: &[Candidate]) -> ChatRequest {
    let template = match kind {
        MatchKind::ObjectClass => Template::ObjectClass,
        MatchKind::Action => Template::Action,
        MatchKind::Instance => Template::Instance,
        MatchKind::State => Template::State,
    };
    let prompt = template.render(&[("phrase", &quote(phrase)), ("candidates", &candidate_list(candidates))]);
    let mut schema = schema_for::<MatchAnswer>();
    let symbols: Vec<&str> = candidates.iter().map(|c| c.symbol.as_str()).collect();
    restrict(&mut schema, "/properties/matches", &symbols);
    request(config, match_question_name(kind), schema, Content::Text(prompt))
}

/// Reading a rebuttal.
pub fn rebuttal_question(config: &LlmConfig, rebuttal: &str) -> ChatRequest {
    let prompt = Template::Rebuttal.render(&[("rebuttal", &quote(rebuttal))]);
    let schema = reading_schema(schema_for::<RebuttalAnswer>(), rebuttal);
    request(config, "rebuttal_reading", schema, Content::Text(prompt))
}

/// What the fused question offers: the candidates shown in the prompt, and the symbols the
/// schema accepts (the shown ones, or all when the full list is short).
#[derive(Debug, Clone, Copy)]
pub struct FusedOffer<'a> {
    pub shown_classes: &'a [Candidate],
    pub shown_actions: &'a [Candidate],
    pub class_symbols: &'a [&'a str],
    pub action_symbols: &'a [&'a str],
}

/// The fused question: the query reading and the class and skill choices in one answer.
pub fn fused_question(config: &LlmConfig, query: &str, offer: FusedOffer<'_>) -> ChatRequest {
    let prompt = Template::Fused.render(&[
        ("classes", &candidate_list(offer.shown_classes)),
        ("actions", &candidate_list(offer.shown_actions)),
        ("query", &quote(query)),
    ]);
    let mut schema = reading_schema(schema_for::<FusedAnswer>(), query);
    restrict(&mut schema, "/properties/skills", offer.action_symbols);
    restrict(&mut schema, "/properties/objects/items/properties/classes", offer.class_symbols);
    request(config, "explanation_reading", schema, Content::Text(prompt))
}

/// The VLM question: is the object `phrase` means in the JPEG image, and where?
pub fn locate_question(config: &LlmConfig, phrase: &str, jpeg: &[u8]) -> ChatRequest {
    let prompt = Template::Locate.render(&[("phrase", &quote(phrase))]);
    let url = format!("data:image/jpeg;base64,{}", base64::engine::general_purpose::STANDARD.encode(jpeg));
    let content =
        Content::Parts(vec![ContentPart::Text { text: prompt }, ContentPart::ImageUrl { image_url: ImageUrl { url } }]);
    request(config, "image_location", schema_for::<LocateAnswer>(), content)
}

/// Whether the bytes look like a JPEG file (its start-of-image marker).
pub fn is_jpeg(bytes: &[u8]) -> bool {
    bytes.starts_with(&[0xFF, 0xD8, 0xFF])
}
