//! The OpenAI chat-completions protocol as the servers speak it (vLLM, llama.cpp's llama-server,
//! Ollama): the request body reconcile sends and the parts of the reply it reads.
//!
//! These are the language-model server's wire types, not the outside contract's (those are in
//! [`crate::wire`]); they derive `Serialize` only to become the body of `POST /chat/completions`.

use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The body of `POST {base}/chat/completions`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChatRequest {
    pub model: String,
    pub messages: Vec<Message>,
    pub temperature: f64,
    /// A bound on the answer's length, so a model that rambles is cut off rather than waited for.
    pub max_tokens: u32,
    /// The sampling seed, so that a run can be repeated.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    pub response_format: ResponseFormat,
}

impl ChatRequest {
    /// The schema's name (`query_reading`, `object_class_match`, ...): which question this is.
    pub fn question(&self) -> &str {
        &self.response_format.json_schema.name
    }
}

/// One message of the conversation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Message {
    /// `system` or `user`.
    pub role: String,
    pub content: Content,
}

impl Message {
    pub fn system(text: impl Into<String>) -> Self {
        Message { role: "system".into(), content: Content::Text(text.into()) }
    }

    pub fn user(text: impl Into<String>) -> Self {
        Message { role: "user".into(), content: Content::Text(text.into()) }
    }
}

/// A message's content: plain text, or parts (text and images) for a vision model.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Content {
    Text(String),
    Parts(Vec<ContentPart>),
}

impl Content {
    /// The text of the content, images left out.
    pub fn text(&self) -> String {
        match self {
            Content::Text(t) => t.clone(),
            Content::Parts(parts) => parts
                .iter()
                .filter_map(|p| match p {
                    ContentPart::Text { text } => Some(text.as_str()),
                    ContentPart::ImageUrl { .. } => None,
                })
                .collect::<Vec<_>>()
                .join("\n"),
        }
    }
}

/// One part of a multimodal message.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ContentPart {
    Text {
        text: String,
    },
    /// An image, here always inline as `data:image/jpeg;base64,...`.
    ImageUrl {
        image_url: ImageUrl,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImageUrl {
    pub url: String,
}

/// `{"type": "json_schema", "json_schema": {...}}`: the answer must fit the schema. The schema is
/// nested under `json_schema`, as llama-server requires and vLLM and Ollama accept.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponseFormat {
    #[serde(rename = "type")]
    pub kind: String,
    pub json_schema: JsonSchemaFormat,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JsonSchemaFormat {
    pub name: String,
    pub schema: Value,
    pub strict: bool,
}

impl ResponseFormat {
    pub fn json_schema(name: &str, schema: Value) -> Self {
        ResponseFormat {
            kind: "json_schema".into(),
            json_schema: JsonSchemaFormat { name: name.into(), schema, strict: true },
        }
    }
}

/// The parts of a chat-completions reply that reconcile reads; everything else is ignored.
#[derive(Debug, Clone, Deserialize)]
pub struct ChatResponse {
    #[serde(default)]
    pub choices: Vec<ChatChoice>,
    #[serde(default)]
    pub usage: Option<Usage>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ChatChoice {
    pub message: ResponseMessage,
    #[serde(default)]
    pub finish_reason: Option<String>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct ResponseMessage {
    #[serde(default)]
    pub content: Option<String>,
    /// Set by servers that report a refusal apart from the content.
    #[serde(default)]
    pub refusal: Option<String>,
}

/// Token counts as the server reports them.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub struct Usage {
    #[serde(default)]
    pub prompt_tokens: u64,
    #[serde(default)]
    pub completion_tokens: u64,
}
