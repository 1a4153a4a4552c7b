//! Roles (docs/CONTRACT.md section 5): a viewer may read and explain, an operator may also change the
//! model. Requests carry `Authorization: Bearer <token>`; tokens are compared in constant time.
//! Without configured tokens every caller is the local operator, and the server listens only on
//! loopback (checked at start).

use super::AppState;
use super::error::AppError;
use axum::extract::FromRequestParts;
use axum::http::header::AUTHORIZATION;
use axum::http::request::Parts;
use subtle::ConstantTimeEq;

/// The configured tokens.
#[derive(Clone, Default)]
pub struct Tokens {
    pub operator: Option<String>,
    pub viewer: Option<String>,
}

impl std::fmt::Debug for Tokens {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Never print a token.
        f.debug_struct("Tokens")
            .field("operator", &self.operator.as_ref().map(|_| "<set>"))
            .field("viewer", &self.viewer.as_ref().map(|_| "<set>"))
            .finish()
    }
}

impl Tokens {
    /// Whether any token is configured (and so whether requests must carry one).
    pub fn any(&self) -> bool {
        self.operator.is_some() || self.viewer.is_some()
    }

    /// The role a presented token grants.
    fn role_of(&self, presented: &str) -> Option<Role> {
        let matches = |expected: &Option<String>| {
            expected.as_ref().is_some_and(|t| bool::from(t.as_bytes().ct_eq(presented.as_bytes())))
        };
        // Both comparisons always run, so the time taken does not tell which token matched.
        let (operator, viewer) = (matches(&self.operator), matches(&self.viewer));
        if operator {
            Some(Role::Operator)
        } else if viewer {
            Some(Role::Viewer)
        } else {
            None
        }
    }
}

/// What a caller may do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Viewer,
    Operator,
}

/// The authenticated caller of a request.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Caller {
    pub role: Role,
    /// How the change log names the caller: `operator`, `viewer`, or `local` without tokens.
    pub name: &'static str,
}

impl Caller {
    /// Refuses a caller that may not change the robot's model.
    pub fn require_operator(&self) -> Result<(), AppError> {
        match self.role {
            Role::Operator => Ok(()),
            Role::Viewer => {
                Err(AppError::forbidden("a viewer may read and explain; changing the model needs the operator token"))
            }
        }
    }
}

/// The token of a request: the bearer header, or for the event stream (browsers' EventSource
/// cannot set headers) the `access_token` query parameter.
fn presented_token(parts: &Parts) -> Option<String> {
    if let Some(value) = parts.headers.get(AUTHORIZATION) {
        let value = value.to_str().ok()?;
        let (scheme, token) = value.split_once(' ')?;
        return scheme.eq_ignore_ascii_case("bearer").then(|| token.trim().to_owned());
    }
    if parts.uri.path() == "/api/events" {
        let query = parts.uri.query()?;
        return query.split('&').find_map(|pair| pair.strip_prefix("access_token=")).map(percent_decode);
    }
    None
}

/// Decodes `%XX` escapes (tokens are usually plain, but a browser may escape some characters).
fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        match bytes[i] {
            b'%' if i + 2 < bytes.len() => match (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                (Some(high), Some(low)) => {
                    out.push((high * 16 + low) as u8);
                    i += 3;
                    continue;
                }
                _ => out.push(b'%'),
            },
            b'+' => out.push(b' '),
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

impl FromRequestParts<AppState> for Caller {
    type Rejection = AppError;

    async fn from_request_parts(parts: &mut Parts, state: &AppState) -> Result<Self, Self::Rejection> {
        let tokens = &state.config.tokens;
        if !tokens.any() {
            return Ok(Caller { role: Role::Operator, name: "local" });
        }
        match presented_token(parts).and_then(|t| tokens.role_of(&t)) {
            Some(Role::Operator) => Ok(Caller { role: Role::Operator, name: "operator" }),
            Some(Role::Viewer) => Ok(Caller { role: Role::Viewer, name: "viewer" }),
            None => Err(AppError::unauthorized()),
        }
    }
}

/// Without tokens the server is for the machine it runs on only: a request whose `Host` or
/// `Origin` names another host is refused, so a web page elsewhere cannot reach it by DNS
/// rebinding (its name made to point at 127.0.0.1) or send it requests from the browser of the
/// person at that machine. Answers why a request is refused, if it is.
pub fn foreign_request(headers: &axum::http::HeaderMap) -> Option<&'static str> {
    let value = |name| headers.get(name).map(|v| v.to_str().unwrap_or("\u{fffd}"));
    if let Some(host) = value(axum::http::header::HOST)
        && !is_loopback_authority(host)
    {
        return Some(
            "without tokens this server answers only requests to localhost; its Host header names another host",
        );
    }
    if let Some(origin) = value(axum::http::header::ORIGIN) {
        let authority = origin.split_once("://").map(|(_, rest)| rest.split('/').next().unwrap_or_default());
        if !authority.is_some_and(is_loopback_authority) {
            return Some(
                "without tokens this server answers only pages served from localhost; this request comes from another origin",
            );
        }
    }
    None
}

/// Whether `host[:port]` names this machine: `localhost`, an address of 127.0.0.0/8, or `[::1]`.
fn is_loopback_authority(authority: &str) -> bool {
    let host = if let Some(rest) = authority.strip_prefix('[') {
        rest.split_once(']').map_or("", |(host, _)| host)
    } else {
        authority
            .rsplit_once(':')
            .map_or(authority, |(host, port)| if port.chars().all(|c| c.is_ascii_digit()) { host } else { authority })
    };
    let host = host.trim_end_matches('.').to_ascii_lowercase();
    host == "localhost" || host.parse::<std::net::IpAddr>().is_ok_and(|ip| ip.is_loopback())
}
