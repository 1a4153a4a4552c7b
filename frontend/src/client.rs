//! The one client of the server's HTTP API (docs/CONTRACT.md section 5 and the server's own routes),
//! with the core's wire types: the page has no JSON shapes of its own. [`Api`] is what the rest
//! of the page calls, so tests answer with a fake; [`HttpClient`] is the real one (gloo-net).

use futures::FutureExt;
use futures::future::{Either, LocalBoxFuture, select};
use gloo_net::http::{Request, RequestBuilder};
use reconcile_core::wire::{
    ActionsReport, ErrorBody, ExplainRequest, Explanation, HealthReport, HistoryReport, MoveRequest, RecoverReport,
    RecoverRequest, RobotReport, SceneReport, UndoReport,
};
use serde::de::DeserializeOwned;
use std::cell::RefCell;
use std::fmt;
use std::rc::Rc;

/// How long a request may take before the server counts as unreachable.
pub const REQUEST_TIMEOUT_MS: u32 = 15_000;

/// Why a request got no answer, in words a person can act on.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ClientError {
    /// No answer at all: the server (or the network) is down.
    Unreachable(String),
    /// 401: an access token is needed, or the one given is not valid.
    Unauthorized,
    /// 403: this role may not do that.
    Forbidden(String),
    /// Another 4xx: the server refused the request and said why.
    Refused { status: u16, message: String },
    /// 5xx: the server failed.
    Server { status: u16, message: String },
    /// An answer that is not the JSON expected.
    Unreadable(String),
}

impl ClientError {
    /// Whether the server is out of reach, so that answers should come from the browser.
    pub fn is_offline(&self) -> bool {
        match self {
            ClientError::Unreachable(_) => true,
            // A proxy in front of a stopped server.
            ClientError::Server { status, .. } => matches!(status, 502 | 504),
            _ => false,
        }
    }
}

impl fmt::Display for ClientError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ClientError::Unreachable(why) => write!(f, "The robot's server can't be reached ({why})."),
            ClientError::Unauthorized => f.write_str("The server needs a valid access token."),
            ClientError::Forbidden(message) => write!(f, "The server does not allow this: {message}."),
            ClientError::Refused { message, .. } => write!(f, "The server refused this: {message}."),
            ClientError::Server { status, message } => {
                write!(f, "The robot's server could not answer (error {status}): {message}.")
            }
            ClientError::Unreadable(why) => write!(f, "The server's answer could not be read ({why})."),
        }
    }
}

/// An answer of the API, later.
pub type ApiFuture<T> = LocalBoxFuture<'static, Result<T, ClientError>>;

/// The server's HTTP API.
pub trait Api {
    /// The bearer token sent with every request, if any.
    fn set_token(&self, token: Option<String>);
    fn token(&self) -> Option<String>;
    fn health(&self) -> ApiFuture<HealthReport>;
    fn scene(&self) -> ApiFuture<SceneReport>;
    fn actions(&self) -> ApiFuture<ActionsReport>;
    fn history(&self) -> ApiFuture<HistoryReport>;
    fn explain(&self, request: ExplainRequest) -> ApiFuture<Explanation>;
    fn recover(&self, request: RecoverRequest) -> ApiFuture<RecoverReport>;
    fn undo(&self) -> ApiFuture<UndoReport>;
    /// Drives the wheelchair's base by `base_delta` in its own frame (`POST /api/robot/move`,
    /// operators only): the robot as it is afterwards. Fakes without a robot answer that it
    /// cannot move.
    fn move_robot(&self, request: MoveRequest) -> ApiFuture<RobotReport> {
        let _ = request;
        async { Err(ClientError::Refused { status: 409, message: "this scene has no digital twin to move".into() }) }
            .boxed_local()
    }
    /// The latest camera frame (`GET /api/robot/camera`), as its bytes and content type. Servers
    /// and fakes without a camera answer that there is none.
    fn camera_image(&self) -> ApiFuture<CameraImage> {
        async { Err(ClientError::Refused { status: 404, message: "no camera frame".into() }) }.boxed_local()
    }
    /// The URL of the event stream, with the token as the `access_token` query parameter
    /// (EventSource cannot set headers).
    fn events_url(&self) -> String;
}

/// A picture from the robot's camera.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CameraImage {
    pub bytes: Vec<u8>,
    /// `image/jpeg`, `image/png`.
    pub content_type: String,
}

/// The real client: HTTP to the server at `base` ("" for the page's own origin).
#[derive(Debug, Clone, Default)]
pub struct HttpClient {
    base: String,
    token: Rc<RefCell<Option<String>>>,
}

impl HttpClient {
    pub fn new(base: &str) -> Self {
        HttpClient { base: base.trim_end_matches('/').to_owned(), token: Rc::default() }
    }

    fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    fn authorised(&self, builder: RequestBuilder) -> RequestBuilder {
        match self.token.borrow().as_deref() {
            Some(token) => builder.header("Authorization", &format!("Bearer {token}")),
            None => builder,
        }
    }

    fn get<T: DeserializeOwned + 'static>(&self, path: &str) -> ApiFuture<T> {
        let request = self.authorised(Request::get(&self.url(path))).build();
        send(request).boxed_local()
    }

    fn post<B: serde::Serialize, T: DeserializeOwned + 'static>(&self, path: &str, body: &B) -> ApiFuture<T> {
        let request = self.authorised(Request::post(&self.url(path))).json(body);
        send(request).boxed_local()
    }
}

async fn send<T: DeserializeOwned>(request: Result<Request, gloo_net::Error>) -> Result<T, ClientError> {
    let request = request.map_err(|e| ClientError::Unreadable(e.to_string()))?;
    let answer = select(Box::pin(request.send()), gloo_timers::future::TimeoutFuture::new(REQUEST_TIMEOUT_MS)).await;
    let response = match answer {
        Either::Left((Ok(response), _)) => response,
        Either::Left((Err(e), _)) => return Err(ClientError::Unreachable(network_words(&e))),
        Either::Right(_) => {
            return Err(ClientError::Unreachable(format!("no answer within {} s", REQUEST_TIMEOUT_MS / 1000)));
        }
    };
    let status = response.status();
    if response.ok() {
        return response.json::<T>().await.map_err(|e| ClientError::Unreadable(e.to_string()));
    }
    let message = match response.json::<ErrorBody>().await {
        Ok(body) => body.error.trim_end_matches('.').to_owned(),
        Err(_) => response.status_text(),
    };
    Err(match status {
        401 => ClientError::Unauthorized,
        403 => ClientError::Forbidden(message),
        400..=499 => ClientError::Refused { status, message },
        _ => ClientError::Server { status, message },
    })
}

/// Like [`send`], for an answer that is a picture.
async fn send_for_image(request: Result<Request, gloo_net::Error>) -> Result<CameraImage, ClientError> {
    let request = request.map_err(|e| ClientError::Unreadable(e.to_string()))?;
    let answer = select(Box::pin(request.send()), gloo_timers::future::TimeoutFuture::new(REQUEST_TIMEOUT_MS)).await;
    let response = match answer {
        Either::Left((Ok(response), _)) => response,
        Either::Left((Err(e), _)) => return Err(ClientError::Unreachable(network_words(&e))),
        Either::Right(_) => {
            return Err(ClientError::Unreachable(format!("no answer within {} s", REQUEST_TIMEOUT_MS / 1000)));
        }
    };
    let status = response.status();
    if !response.ok() {
        return Err(match status {
            401 => ClientError::Unauthorized,
            _ => ClientError::Refused { status, message: response.status_text() },
        });
    }
    let content_type = response.headers().get("content-type").unwrap_or_else(|| "image/jpeg".to_owned());
    let bytes = response.binary().await.map_err(|e| ClientError::Unreadable(e.to_string()))?;
    Ok(CameraImage { bytes, content_type })
}

fn network_words(error: &gloo_net::Error) -> String {
    match error {
        gloo_net::Error::JsError(_) => "the network request failed".into(),
        other => other.to_string(),
    }
}

/// `access_token=` with the characters a query needs escaped.
pub fn token_query(token: &str) -> String {
    let encoded: String = js_sys::encode_uri_component(token).into();
    format!("access_token={encoded}")
}

impl Api for HttpClient {
    fn set_token(&self, token: Option<String>) {
        *self.token.borrow_mut() = token.filter(|t| !t.trim().is_empty()).map(|t| t.trim().to_owned());
    }

    fn token(&self) -> Option<String> {
        self.token.borrow().clone()
    }

    fn health(&self) -> ApiFuture<HealthReport> {
        self.get("/healthz")
    }

    fn scene(&self) -> ApiFuture<SceneReport> {
        self.get("/api/scene")
    }

    fn actions(&self) -> ApiFuture<ActionsReport> {
        self.get("/api/actions")
    }

    fn history(&self) -> ApiFuture<HistoryReport> {
        self.get("/api/history")
    }

    fn explain(&self, request: ExplainRequest) -> ApiFuture<Explanation> {
        self.post("/api/explain", &request)
    }

    fn recover(&self, request: RecoverRequest) -> ApiFuture<RecoverReport> {
        self.post("/api/recover", &request)
    }

    fn undo(&self) -> ApiFuture<UndoReport> {
        // The undo takes no body; an empty JSON object keeps the content type the server expects.
        self.post("/api/undo", &serde_json::Map::new())
    }

    fn move_robot(&self, request: MoveRequest) -> ApiFuture<RobotReport> {
        self.post("/api/robot/move", &request)
    }

    fn camera_image(&self) -> ApiFuture<CameraImage> {
        let request = self.authorised(Request::get(&self.url("/api/robot/camera"))).build();
        send_for_image(request).boxed_local()
    }

    fn events_url(&self) -> String {
        let url = self.url("/api/events");
        match self.token.borrow().as_deref() {
            Some(token) => format!("{url}?{}", token_query(token)),
            None => url,
        }
    }
}
