//! The server's one error type: a status and a message for the client, the detail logged once.

use axum::Json;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use reconcile_core::wire::ErrorBody;

/// An answer other than 2xx. `message` is what the client reads; `detail`, when present, is
/// logged (once, here) and never sent: it may hold file paths, SQL errors or upstream text.
#[derive(Debug)]
pub struct AppError {
    pub status: StatusCode,
    pub message: String,
    pub detail: Option<String>,
}

impl AppError {
    /// A 4xx answer whose message is safe and useful to show.
    pub fn client(status: StatusCode, message: impl Into<String>) -> Self {
        AppError { status, message: message.into(), detail: None }
    }

    pub fn bad_request(message: impl Into<String>) -> Self {
        Self::client(StatusCode::BAD_REQUEST, message)
    }

    pub fn unauthorized() -> Self {
        Self::client(StatusCode::UNAUTHORIZED, "a valid token is needed: send `Authorization: Bearer <token>`")
    }

    pub fn forbidden(message: impl Into<String>) -> Self {
        Self::client(StatusCode::FORBIDDEN, message)
    }

    pub fn busy() -> Self {
        Self::client(StatusCode::SERVICE_UNAVAILABLE, "the server is busy; try again in a moment")
    }

    /// A 5xx answer: the client learns that something failed on our side, the log learns what.
    pub fn internal(detail: impl std::fmt::Display) -> Self {
        AppError {
            status: StatusCode::INTERNAL_SERVER_ERROR,
            message: "the server could not answer this request; the operator can find the reason in its log".into(),
            detail: Some(detail.to_string()),
        }
    }
}

impl IntoResponse for AppError {
    fn into_response(self) -> Response {
        match &self.detail {
            Some(detail) => tracing::error!(status = %self.status, %detail, "request failed"),
            None if self.status.is_server_error() => tracing::error!(status = %self.status, message = %self.message),
            None => tracing::debug!(status = %self.status, message = %self.message, "request refused"),
        }
        (self.status, Json(ErrorBody { error: self.message })).into_response()
    }
}

/// `Result` of a handler.
pub type AppResult<T> = Result<T, AppError>;
