//! The HTTP side of the language-model oracle: a blocking `reqwest` client that posts a
//! [`ChatRequest`] to `{RECONCILE_LLM_URL}/chat/completions` and hands back the reply's body.
//!
//! Everything else (prompts, schemas, validation, retries) is the core's `reconcile_core::llm`.
//! The client blocks: the CLI calls it directly and the server from `spawn_blocking`.

use std::io::Read;
use std::time::Duration;

use reconcile_core::llm::{ChatRequest, ChatTransport, DEFAULT_MODEL, TransportError};
use thiserror::Error;

/// The default of `RECONCILE_LLM_TIMEOUT_S`.
pub const DEFAULT_TIMEOUT_S: f64 = 30.0;
/// A reply longer than this is not an answer to any question reconcile asks.
const MAX_REPLY_BYTES: u64 = 1 << 20;

/// The language-model configuration of docs/CONTRACT.md section 4.
#[derive(Clone, PartialEq)]
pub struct LlmSettings {
    /// `RECONCILE_LLM_URL`, e.g. `http://127.0.0.1:8000/v1`.
    pub base_url: String,
    /// `RECONCILE_LLM_MODEL`.
    pub model: String,
    /// `RECONCILE_LLM_API_KEY`, sent as a bearer token when set.
    pub api_key: Option<String>,
    /// `RECONCILE_LLM_TIMEOUT_S`: one call is abandoned after this long.
    pub timeout: Duration,
}

impl std::fmt::Debug for LlmSettings {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LlmSettings")
            .field("base_url", &self.base_url)
            .field("model", &self.model)
            .field("api_key", &self.api_key.as_ref().map(|_| "(set)"))
            .field("timeout", &self.timeout)
            .finish()
    }
}

/// A configuration that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SettingsError {
    #[error("RECONCILE_LLM_TIMEOUT_S must be a number of seconds above 0 and at most 3600, not `{0}`")]
    Timeout(String),
    #[error("RECONCILE_LLM_URL must start with http:// or https://, not `{0}`")]
    Url(String),
    #[error("the HTTP client could not be built: {0}")]
    Client(String),
}

impl LlmSettings {
    /// Reads the configuration from the environment; `None` when `RECONCILE_LLM_URL` is unset.
    pub fn from_env() -> Result<Option<LlmSettings>, SettingsError> {
        LlmSettings::from_lookup(|name| std::env::var(name).ok())
    }

    /// Reads the configuration through `get` (the environment, or a table in tests).
    pub fn from_lookup(get: impl Fn(&str) -> Option<String>) -> Result<Option<LlmSettings>, SettingsError> {
        let set = |name: &str| get(name).map(|v| v.trim().to_owned()).filter(|v| !v.is_empty());
        let Some(base_url) = set("RECONCILE_LLM_URL") else {
            return Ok(None);
        };
        if !(base_url.starts_with("http://") || base_url.starts_with("https://")) {
            return Err(SettingsError::Url(base_url));
        }
        let timeout = match set("RECONCILE_LLM_TIMEOUT_S") {
            None => Duration::from_secs_f64(DEFAULT_TIMEOUT_S),
            Some(text) => match text.parse::<f64>() {
                Ok(s) if s.is_finite() && s > 0.0 && s <= 3600.0 => Duration::from_secs_f64(s),
                _ => return Err(SettingsError::Timeout(text)),
            },
        };
        Ok(Some(LlmSettings {
            base_url: base_url.trim_end_matches('/').to_owned(),
            model: set("RECONCILE_LLM_MODEL").unwrap_or_else(|| DEFAULT_MODEL.to_owned()),
            api_key: set("RECONCILE_LLM_API_KEY"),
            timeout,
        }))
    }
}

/// The chat-completions client.
pub struct HttpTransport {
    client: reqwest::blocking::Client,
    endpoint: String,
    api_key: Option<String>,
    timeout: Duration,
}

impl std::fmt::Debug for HttpTransport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HttpTransport").field("endpoint", &self.endpoint).finish_non_exhaustive()
    }
}

impl HttpTransport {
    pub fn new(settings: &LlmSettings) -> Result<HttpTransport, SettingsError> {
        let client = reqwest::blocking::Client::builder()
            .timeout(settings.timeout)
            .connect_timeout(settings.timeout)
            .build()
            .map_err(|e| SettingsError::Client(e.to_string()))?;
        Ok(HttpTransport {
            client,
            endpoint: format!("{}/chat/completions", settings.base_url),
            api_key: settings.api_key.clone(),
            timeout: settings.timeout,
        })
    }

    fn failure(&self, error: &reqwest::Error, during: &str) -> TransportError {
        if error.is_timeout() {
            TransportError::Timeout { seconds: self.timeout.as_secs_f64() }
        } else if error.is_connect() {
            TransportError::Connection("could not connect to the language-model server".into())
        } else if error.is_builder() {
            TransportError::Config("the request to the language-model server could not be built".into())
        } else {
            TransportError::Connection(format!("the connection to the language-model server failed {during}"))
        }
    }
}

impl ChatTransport for HttpTransport {
    fn complete(&mut self, request: &ChatRequest) -> Result<String, TransportError> {
        let body = serde_json::to_vec(request)
            .map_err(|_| TransportError::Config("the request could not be written as JSON".into()))?;
        self.post(body)
    }
}

impl HttpTransport {
    /// Posts any chat-completions body (the evaluation's free-text prompts have no answer schema)
    /// and returns the reply's body, with the same limits and error reporting as
    /// [`ChatTransport::complete`].
    pub fn post_json(&mut self, body: &serde_json::Value) -> Result<String, TransportError> {
        let body = serde_json::to_vec(body)
            .map_err(|_| TransportError::Config("the request could not be written as JSON".into()))?;
        self.post(body)
    }

    fn post(&mut self, body: Vec<u8>) -> Result<String, TransportError> {
        let mut post =
            self.client.post(&self.endpoint).header(reqwest::header::CONTENT_TYPE, "application/json").body(body);
        if let Some(key) = &self.api_key {
            post = post.bearer_auth(key);
        }
        let response = post.send().map_err(|e| self.failure(&e, "before the answer"))?;
        let status = response.status();
        if !status.is_success() {
            // The body may hold the prompt or a stack trace; only the status is reported.
            return Err(TransportError::Status(status.as_u16()));
        }
        let mut body = Vec::new();
        response.take(MAX_REPLY_BYTES + 1).read_to_end(&mut body).map_err(|e| {
            let inner = e.get_ref().and_then(|i| i.downcast_ref::<reqwest::Error>());
            match inner {
                Some(inner) => self.failure(inner, "during the answer"),
                None if e.kind() == std::io::ErrorKind::TimedOut => {
                    TransportError::Timeout { seconds: self.timeout.as_secs_f64() }
                }
                None => TransportError::Connection(
                    "the connection to the language-model server failed during the answer".into(),
                ),
            }
        })?;
        if body.len() as u64 > MAX_REPLY_BYTES {
            return Err(TransportError::Connection("the language-model server's reply was too long".into()));
        }
        String::from_utf8(body)
            .map_err(|_| TransportError::Connection("the language-model server's reply was not UTF-8".into()))
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, reason = "tests fail loudly")]
    use super::*;

    /// URL, model, key and timeout in seconds.
    type Expected<'a> = Result<Option<(&'a str, &'a str, Option<&'a str>, f64)>, SettingsError>;

    fn check(vars: &[(&str, &str)], expected: Expected<'_>) {
        let got = LlmSettings::from_lookup(|name| vars.iter().find(|(n, _)| *n == name).map(|(_, v)| v.to_string()));
        let got = got.map(|s| s.map(|s| (s.base_url, s.model, s.api_key, s.timeout.as_secs_f64())));
        let expected = expected.map(|s| s.map(|(u, m, k, t)| (u.to_owned(), m.to_owned(), k.map(str::to_owned), t)));
        assert_eq!(got, expected, "{vars:?}");
    }

    #[test]
    fn settings_come_from_the_environment() {
        check(&[], Ok(None));
        check(&[("RECONCILE_LLM_URL", " ")], Ok(None));
        check(
            &[("RECONCILE_LLM_URL", "http://127.0.0.1:8000/v1/")],
            Ok(Some(("http://127.0.0.1:8000/v1", DEFAULT_MODEL, None, 30.0))),
        );
        check(
            &[
                ("RECONCILE_LLM_URL", "http://h:11434/v1"),
                ("RECONCILE_LLM_MODEL", "mistral-small3.2"),
                ("RECONCILE_LLM_API_KEY", "k"),
                ("RECONCILE_LLM_TIMEOUT_S", "2.5"),
            ],
            Ok(Some(("http://h:11434/v1", "mistral-small3.2", Some("k"), 2.5))),
        );
        check(
            &[("RECONCILE_LLM_URL", "http://h/v1"), ("RECONCILE_LLM_TIMEOUT_S", "0")],
            Err(SettingsError::Timeout("0".into())),
        );
        check(
            &[("RECONCILE_LLM_URL", "http://h/v1"), ("RECONCILE_LLM_TIMEOUT_S", "soon")],
            Err(SettingsError::Timeout("soon".into())),
        );
        check(&[("RECONCILE_LLM_URL", "127.0.0.1:8000")], Err(SettingsError::Url("127.0.0.1:8000".into())));
    }

    #[test]
    fn the_key_is_not_printed() {
        let settings = LlmSettings::from_lookup(|name| match name {
            "RECONCILE_LLM_URL" => Some("http://h/v1".into()),
            "RECONCILE_LLM_API_KEY" => Some("secret-key".into()),
            _ => None,
        })
        .unwrap()
        .unwrap();
        assert!(!format!("{settings:?}").contains("secret-key"));
    }
}
