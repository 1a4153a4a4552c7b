//! The HTTP side of the language-model oracle: a blocking `reqwest` client that posts a
//! [`ChatRequest`] to `{RECONCILE_LLM_URL}/chat/completions` and hands back the reply's body.
//!
//! Everything else (prompts, schemas, validation, retries) is the core's `reconcile_core::llm`.
//! The client blocks: the CLI calls it directly and the server from its worker threads.
//!
//! The transport keeps the answer's deadline (`RECONCILE_LLM_DEADLINE_S`): the core tells it when
//! an answer begins, and every call of that answer is given only the time that is left. When the
//! deadline passes during a call, the call is cut off there (its connection is closed, which a
//! server such as llama-server takes as a cancellation) and the embedded oracle answers.

use std::io::Read;
use std::time::{Duration, Instant};

use reconcile_core::llm::{ChatRequest, ChatTransport, DEFAULT_MODEL, DEFAULT_SEED, TransportError};
use thiserror::Error;

/// The default of `RECONCILE_LLM_TIMEOUT_S`.
pub const DEFAULT_TIMEOUT_S: f64 = 30.0;
/// The default of `RECONCILE_LLM_DEADLINE_S`: a person waiting at a wheelchair wants an answer
/// within seconds.
pub const DEFAULT_DEADLINE_S: f64 = 5.0;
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
    /// `RECONCILE_LLM_DEADLINE_S`: a whole answer (all of its calls and retries) within this.
    pub deadline: Duration,
    /// `RECONCILE_LLM_SEED`: the `seed` of every request; `None` (`none`) sends none.
    pub seed: Option<u64>,
}

impl LlmSettings {
    /// The settings for a server at `base_url` with every other setting at its default.
    pub fn new(base_url: impl Into<String>) -> LlmSettings {
        LlmSettings {
            base_url: base_url.into(),
            model: DEFAULT_MODEL.to_owned(),
            api_key: None,
            timeout: Duration::from_secs_f64(DEFAULT_TIMEOUT_S),
            deadline: Duration::from_secs_f64(DEFAULT_DEADLINE_S),
            seed: Some(DEFAULT_SEED),
        }
    }
}

impl std::fmt::Debug for LlmSettings {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LlmSettings")
            .field("base_url", &self.base_url)
            .field("model", &self.model)
            .field("api_key", &self.api_key.as_ref().map(|_| "(set)"))
            .field("timeout", &self.timeout)
            .field("deadline", &self.deadline)
            .field("seed", &self.seed)
            .finish()
    }
}

/// A configuration that cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SettingsError {
    #[error("RECONCILE_LLM_TIMEOUT_S must be a number of seconds above 0 and at most 3600, not `{0}`")]
    Timeout(String),
    #[error("RECONCILE_LLM_DEADLINE_S must be a number of seconds above 0 and at most 3600, not `{0}`")]
    Deadline(String),
    #[error("RECONCILE_LLM_SEED must be a whole number from 0 to 4294967295, or `none`, not `{0}`")]
    Seed(String),
    #[error("RECONCILE_LLM_URL must start with http:// or https://, not `{0}`")]
    Url(String),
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
        let seconds = |name: &str, default: f64| match set(name) {
            None => Ok(Duration::from_secs_f64(default)),
            Some(text) => match text.parse::<f64>() {
                Ok(s) if s.is_finite() && s > 0.0 && s <= 3600.0 => Ok(Duration::from_secs_f64(s)),
                _ => Err(text),
            },
        };
        let timeout = seconds("RECONCILE_LLM_TIMEOUT_S", DEFAULT_TIMEOUT_S).map_err(SettingsError::Timeout)?;
        let deadline = seconds("RECONCILE_LLM_DEADLINE_S", DEFAULT_DEADLINE_S).map_err(SettingsError::Deadline)?;
        let seed = match set("RECONCILE_LLM_SEED") {
            None => Some(DEFAULT_SEED),
            Some(text) if text.eq_ignore_ascii_case("none") => None,
            Some(text) => match text.parse::<u32>() {
                Ok(seed) => Some(u64::from(seed)),
                Err(_) => return Err(SettingsError::Seed(text)),
            },
        };
        Ok(Some(LlmSettings {
            base_url: base_url.trim_end_matches('/').to_owned(),
            model: set("RECONCILE_LLM_MODEL").unwrap_or_else(|| DEFAULT_MODEL.to_owned()),
            api_key: set("RECONCILE_LLM_API_KEY"),
            timeout,
            deadline,
            seed,
        }))
    }
}

/// The chat-completions client.
pub struct HttpTransport {
    /// Built at the first call, on the thread that makes it: a blocking client may be neither
    /// built nor dropped inside an async runtime, where `reconcile serve` checks its settings.
    client: Option<reqwest::blocking::Client>,
    endpoint: String,
    api_key: Option<String>,
    timeout: Duration,
    deadline: Duration,
    /// When the answer in progress must be given; `None` before the first answer begins (a call
    /// outside an answer, such as the recovery's camera question alone, has only its timeout).
    answer_due: Option<Instant>,
}

impl std::fmt::Debug for HttpTransport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HttpTransport").field("endpoint", &self.endpoint).finish_non_exhaustive()
    }
}

impl HttpTransport {
    pub fn new(settings: &LlmSettings) -> Result<HttpTransport, SettingsError> {
        Ok(HttpTransport {
            client: None,
            endpoint: format!("{}/chat/completions", settings.base_url),
            api_key: settings.api_key.clone(),
            timeout: settings.timeout,
            deadline: settings.deadline,
            answer_due: None,
        })
    }

    fn client(&mut self) -> Result<reqwest::blocking::Client, TransportError> {
        if let Some(client) = &self.client {
            return Ok(client.clone());
        }
        let client = reqwest::blocking::Client::builder()
            .timeout(self.timeout)
            .connect_timeout(self.timeout)
            .build()
            .map_err(|_| TransportError::Config("the HTTP client could not be built".into()))?;
        self.client = Some(client.clone());
        Ok(client)
    }

    /// The time one call may take now: its timeout, or what is left of the answer's deadline
    /// when that is shorter (`Err` when nothing is left).
    fn time_for_call(&self) -> Result<(Duration, bool), TransportError> {
        let Some(due) = self.answer_due else {
            return Ok((self.timeout, false));
        };
        let left = due.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return Err(self.deadline_passed());
        }
        Ok(if left < self.timeout { (left, true) } else { (self.timeout, false) })
    }

    fn deadline_passed(&self) -> TransportError {
        TransportError::Deadline { seconds: self.deadline.as_secs_f64() }
    }

    /// `by_deadline`: the call's time was what was left of the answer's deadline.
    fn failure(&self, error: &reqwest::Error, during: &str, by_deadline: bool) -> TransportError {
        if error.is_timeout() && by_deadline {
            self.deadline_passed()
        } else if error.is_timeout() {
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

    fn begin_answer(&mut self) {
        self.answer_due = Some(Instant::now() + self.deadline);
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
        let (time, by_deadline) = self.time_for_call()?;
        let mut post = self
            .client()?
            .post(&self.endpoint)
            .header(reqwest::header::CONTENT_TYPE, "application/json")
            .timeout(time)
            .body(body);
        if let Some(key) = &self.api_key {
            post = post.bearer_auth(key);
        }
        let response = post.send().map_err(|e| self.failure(&e, "before the answer", by_deadline))?;
        let status = response.status();
        if !status.is_success() {
            // The body may hold the prompt or a stack trace; only the status is reported.
            return Err(TransportError::Status(status.as_u16()));
        }
        let mut body = Vec::new();
        response.take(MAX_REPLY_BYTES + 1).read_to_end(&mut body).map_err(|e| {
            let inner = e.get_ref().and_then(|i| i.downcast_ref::<reqwest::Error>());
            match inner {
                Some(inner) => self.failure(inner, "during the answer", by_deadline),
                None if e.kind() == std::io::ErrorKind::TimedOut && by_deadline => self.deadline_passed(),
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
    use super::*;

    /// URL, model, key and timeout in seconds.
    type Expected<'a> = Result<Option<(&'a str, &'a str, Option<&'a str>, f64)>, SettingsError>;

    fn lookup(vars: &[(&str, &str)]) -> Result<Option<LlmSettings>, SettingsError> {
        LlmSettings::from_lookup(|name| vars.iter().find(|(n, _)| *n == name).map(|(_, v)| v.to_string()))
    }

    fn check(vars: &[(&str, &str)], expected: Expected<'_>) {
        let got = lookup(vars);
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

    /// Deadline in seconds and seed.
    fn check_answer_settings(vars: &[(&str, &str)], expected: Result<(f64, Option<u64>), SettingsError>) {
        let mut all = vec![("RECONCILE_LLM_URL", "http://h/v1")];
        all.extend_from_slice(vars);
        let got = lookup(&all).map(|s| s.map(|s| (s.deadline.as_secs_f64(), s.seed)));
        assert_eq!(got, expected.map(Some), "{vars:?}");
    }

    #[test]
    fn the_deadline_and_the_seed_come_from_the_environment() {
        check_answer_settings(&[], Ok((DEFAULT_DEADLINE_S, Some(DEFAULT_SEED))));
        check_answer_settings(
            &[("RECONCILE_LLM_DEADLINE_S", "2.5"), ("RECONCILE_LLM_SEED", "42")],
            Ok((2.5, Some(42))),
        );
        check_answer_settings(&[("RECONCILE_LLM_SEED", "None")], Ok((DEFAULT_DEADLINE_S, None)));
        check_answer_settings(&[("RECONCILE_LLM_DEADLINE_S", "-1")], Err(SettingsError::Deadline("-1".into())));
        check_answer_settings(&[("RECONCILE_LLM_DEADLINE_S", "later")], Err(SettingsError::Deadline("later".into())));
        check_answer_settings(&[("RECONCILE_LLM_SEED", "-3")], Err(SettingsError::Seed("-3".into())));
        check_answer_settings(&[("RECONCILE_LLM_SEED", "random")], Err(SettingsError::Seed("random".into())));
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
