//! `reconcile serve` (docs/CONTRACT.md section 5): the robot's live model over HTTP, persisted in
//! SQLite, with roles, an event stream for browsers and the link to the robot.
//!
//! - [`live`]: the single owner of the live world model (snapshots for readers, one writer at
//!   a time, commit before publish);
//! - [`store`]: the SQLite change log and conversation log;
//! - [`workers`]: the threads that run the core pipeline, one long-lived oracle each;
//! - [`robot`]: the robot link (the twin, or rosbridge);
//! - [`routes`], [`auth`], [`error`]: the HTTP surface;
//! - [`history`]: `reconcile history` and `reconcile replay`, which read a database afterwards.

pub mod auth;
pub mod cli;
pub mod error;
pub mod history;
pub mod listen;
pub mod live;
pub mod robot;
pub mod routes;
pub mod store;
pub mod workers;

#[cfg(test)]
mod tests;

use crate::files::{read_scene, read_text};
use anyhow::{Context, Result, bail};
use auth::Tokens;
use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{HeaderValue, StatusCode, Uri, header};
use axum::middleware;
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use live::LiveModel;
use reconcile_backend::oracles::{OracleFor, OracleKind, StrategyKind, choose_oracle};
use reconcile_core::scene::Scene;
use reconcile_core::wire::ServerEvent;
use robot::rosbridge::{RosbridgeConfig, RosbridgeLink};
use robot::twin::TwinLink;
use robot::{LinkUpdate, RobotLink};
use std::net::{SocketAddr, ToSocketAddrs};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use tokio::sync::mpsc;
use tower_http::CompressionLevel;
use tower_http::compression::CompressionLayer;
use tower_http::services::{ServeDir, ServeFile};
use workers::Workers;

/// The largest request body accepted.
pub const MAX_BODY_BYTES: usize = 64 * 1024;

/// Which robot link to use.
#[derive(Debug, Clone)]
pub enum RobotChoice {
    /// The scene's digital twin.
    Twin,
    Rosbridge(RosbridgeConfig),
}

/// Everything `reconcile serve` is told.
#[derive(Debug, Clone)]
pub struct ServeOptions {
    pub scene: PathBuf,
    pub addr: String,
    pub db: PathBuf,
    /// Begin a new history in an existing but empty `db` file (refused otherwise).
    pub start_over: bool,
    pub tokens: Tokens,
    /// The built web app; `None`: look for it (see [`find_web_dir`]).
    pub web_dir: Option<PathBuf>,
    /// Whether viewers see the twin's ground truth (operators always do).
    pub viewer_sees_truth: bool,
    pub robot: RobotChoice,
    pub oracle: Option<OracleKind>,
    pub strategy: StrategyKind,
    /// Pipeline threads (each with its own oracle).
    pub workers: usize,
    /// How many connections at a time, and how long a new one may stay silent.
    pub limits: listen::Limits,
}

/// The server's fixed settings.
#[derive(Debug)]
pub struct ServerConfig {
    pub tokens: Tokens,
    /// The built web app, if there is one (its `index.html` exists).
    pub web_dir: Option<PathBuf>,
    /// Whether viewers see the twin's ground truth in `GET /api/scene`.
    pub viewer_sees_truth: bool,
    /// The longest a request's body may take to arrive.
    pub body_timeout: std::time::Duration,
}

/// What every handler shares.
#[derive(Debug, Clone)]
pub struct AppState {
    pub config: Arc<ServerConfig>,
    pub live: Arc<LiveModel>,
    pub workers: Workers,
    pub robot: Arc<dyn RobotLink>,
}

/// The router: the API, the event stream and the web app.
pub fn app(state: AppState) -> Router {
    let api = Router::new()
        .route("/healthz", get(routes::healthz))
        .route("/api/explain", post(routes::explain))
        .route("/api/recover", post(routes::recover))
        .route("/api/scene", get(routes::scene))
        .route("/api/world", get(routes::world))
        .route("/api/actions", get(routes::actions))
        .route("/api/undo", post(routes::undo))
        .route("/api/history", get(routes::history))
        .route("/api/events", get(routes::events))
        .route("/api/robot", get(routes::robot))
        .route("/api/robot/move", post(routes::robot_move))
        .route("/api/robot/camera", get(routes::robot_camera))
        .route("/api", get(routes::api_not_found))
        .route("/api/{*rest}", get(routes::api_not_found).post(routes::api_not_found))
        .method_not_allowed_fallback(routes::method_not_allowed);
    let web = match &state.config.web_dir {
        Some(dir) => {
            let root = Arc::new(dir.canonicalize().unwrap_or_else(|_| dir.clone()));
            Router::new()
                .fallback_service(ServeDir::new(dir).fallback(ServeFile::new(dir.join("index.html"))))
                .layer(middleware::map_response(web_cache))
                .layer(middleware::from_fn(move |request: axum::extract::Request, next: middleware::Next| {
                    let root = Arc::clone(&root);
                    async move {
                        match confined(&root, request.uri().path()).await {
                            Ok(()) => next.run(request).await,
                            Err(status) => (status, "no such file in the web app").into_response(),
                        }
                    }
                }))
        }
        None => Router::new().fallback(routes::web_not_built),
    };
    let local_only = !state.config.tokens.any();
    // Server-sent events are never compressed (the default predicate), so events are not held back.
    api.merge(web)
        .layer(middleware::from_fn(move |request: axum::extract::Request, next: middleware::Next| async move {
            match auth::foreign_request(request.headers()).filter(|_| local_only) {
                None => next.run(request).await,
                Some(why) => error::AppError::forbidden(why).into_response(),
            }
        }))
        .layer(DefaultBodyLimit::max(MAX_BODY_BYTES))
        .layer(CompressionLayer::new().gzip(true).quality(CompressionLevel::Fastest))
        .with_state(state)
}

/// Whether a request's path may be served from the web app's folder `root`: a path that is too
/// long, a name no file system takes, a `..`, or any part of it that is a symbolic link (which
/// could lead out of the folder) is refused; a path that does not exist passes (the app's own
/// routes fall back to `index.html`).
async fn confined(root: &Path, path: &str) -> Result<(), StatusCode> {
    /// The longest path and the longest name in it that are looked up.
    const MAX_PATH_BYTES: usize = 1024;
    const MAX_NAME_BYTES: usize = 255;
    let decoded = percent_decoded(path).ok_or(StatusCode::BAD_REQUEST)?;
    if decoded.len() > MAX_PATH_BYTES {
        return Err(StatusCode::URI_TOO_LONG);
    }
    let mut at = root.to_path_buf();
    for name in decoded.split('/').filter(|n| !n.is_empty() && *n != ".") {
        if name.len() > MAX_NAME_BYTES || name == ".." || name.contains('\\') || name.contains('\0') {
            return Err(StatusCode::NOT_FOUND);
        }
        at.push(name);
        match tokio::fs::symlink_metadata(&at).await {
            Ok(metadata) if metadata.file_type().is_symlink() => return Err(StatusCode::NOT_FOUND),
            Ok(_) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
            Err(_) => return Err(StatusCode::NOT_FOUND),
        }
    }
    Ok(())
}

/// A URL path with its `%XX` escapes decoded, if it is UTF-8 afterwards.
fn percent_decoded(path: &str) -> Option<String> {
    let bytes = path.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Caching of the web app: Trunk names its scripts, wasm and styles with a content hash, so a
/// browser may keep them for good; everything else (`index.html` above all, which names the
/// current hashes) is checked again on every load.
async fn web_cache(uri: Uri, mut response: Response) -> Response {
    let name = uri.path().rsplit('/').next().unwrap_or_default();
    let value = if response.status().is_success() && is_hashed_asset(name) {
        "public, max-age=31536000, immutable"
    } else {
        "no-cache"
    };
    response.headers_mut().insert(header::CACHE_CONTROL, HeaderValue::from_static(value));
    response
}

/// Whether a file name carries a content hash as Trunk writes it:
/// `reconcile-frontend-3f2a9c0d1e4b5a67_bg.wasm`, `style-9a8b7c6d5e4f3a21.css`.
fn is_hashed_asset(name: &str) -> bool {
    let stem = name.split('.').next().unwrap_or_default();
    let stem = stem.strip_suffix("_bg").unwrap_or(stem);
    stem.rsplit_once('-').is_some_and(|(_, hash)| hash.len() >= 16 && hash.chars().all(|c| c.is_ascii_hexdigit()))
}

/// Where the built web app is when `--web-dir` is not given: `dist/` in the working directory,
/// else `dist/` of the workspace this binary was built in (so `target/release/reconcile serve`
/// finds what `cargo xtask run` built from anywhere).
pub fn find_web_dir() -> Option<PathBuf> {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(|root| root.join("dist"));
    [Some(PathBuf::from("dist")), workspace].into_iter().flatten().find(|dir| dir.join("index.html").is_file())
}

/// Whether every address `addr` names is a loopback address.
fn loopback_only(addrs: &[SocketAddr]) -> bool {
    !addrs.is_empty() && addrs.iter().all(|a| a.ip().is_loopback())
}

/// Reads the scene with its domain made inline, so that the live model can be rebuilt after
/// each change without reading files.
pub fn load_live_scene(path: &Path) -> Result<Scene> {
    let scene = read_scene(path)?;
    let mut file = scene.file.clone();
    if !file.domain.to_lowercase().contains("(define") {
        let folder = path.parent().map(Path::to_path_buf).unwrap_or_default();
        file.domain = read_text(&folder.join(&file.domain))?;
    }
    Ok(live::rebuild(&scene.file_name, file)?)
}

/// Loads the scene, opens and replays the database, starts the workers and the robot link.
/// Needs a tokio runtime (the robot link runs on it).
pub fn prepare(options: &ServeOptions) -> Result<AppState> {
    let scene = load_live_scene(&options.scene)?;
    let (live, replayed) = match LiveModel::open(scene, &options.db, options.start_over) {
        Ok(opened) => opened,
        Err(live::ReplayError::Store(e)) => {
            return Err(e).with_context(|| format!("cannot open the database `{}`", options.db.display()));
        }
        Err(e) => bail!("`{}`: {e}", options.db.display()),
    };
    let live = Arc::new(live);
    if replayed > 0 {
        tracing::info!(replayed, version = live.snapshot().version, "changes replayed from the database");
    }
    // A language-model configuration that cannot work is refused now, not at the first query.
    choose_oracle(
        options.oracle,
        OracleFor { scene: &live.snapshot().scene, strategy: options.strategy, use_dictionary: true, memo: None },
    )
    .context("the oracle's configuration")?;
    let workers = Workers::start(options.workers, 1024, options.oracle, options.strategy)
        .context("cannot start the pipeline threads")?;
    let (updates, queue) = mpsc::unbounded_channel();
    let robot: Arc<dyn RobotLink> = match &options.robot {
        RobotChoice::Twin => Arc::new(TwinLink::new(live.snapshot().scene.twin.as_ref(), updates)),
        RobotChoice::Rosbridge(config) => Arc::new(RosbridgeLink::start(config.clone(), updates)),
    };
    live.attach_robot(Arc::clone(&robot));
    tracing::info!(version = live.snapshot().version, robot = %robot.status().kind, "the live model is ready");
    tokio::spawn(follow_robot(Arc::clone(&live), queue));
    let web_dir = match &options.web_dir {
        Some(dir) => Some(dir.clone()).filter(|dir| dir.join("index.html").is_file()),
        None => find_web_dir(),
    };
    match (&web_dir, &options.web_dir) {
        (Some(dir), _) => tracing::info!(dir = %dir.display(), "serving the web app"),
        (None, Some(dir)) => {
            tracing::warn!(dir = %dir.display(), "no web app there (no index.html): `/` says how to build it")
        }
        (None, None) => tracing::warn!("no built web app found (run `cargo xtask run`): `/` says how to build it"),
    }
    let config = ServerConfig {
        tokens: options.tokens.clone(),
        web_dir,
        viewer_sees_truth: options.viewer_sees_truth,
        body_timeout: options.limits.body,
    };
    Ok(AppState { config: Arc::new(config), live, workers, robot })
}

/// Turns what the robot link learns into changes of the live model and events.
async fn follow_robot(live: Arc<LiveModel>, mut queue: mpsc::UnboundedReceiver<LinkUpdate>) {
    while let Some(update) = queue.recv().await {
        match update {
            LinkUpdate::World(world) => match live.adopt_robot_world(world).await {
                Ok(Some(change)) => tracing::info!(id = change.id, "the robot's world model was adopted"),
                Ok(None) => {}
                Err(reason) => tracing::warn!(%reason, "the robot's world model was refused"),
            },
            LinkUpdate::Status(status) => live.announce(ServerEvent::RobotLink { status }),
            LinkUpdate::Robot(robot) => live.announce(ServerEvent::Robot { robot }),
        }
    }
}

/// Runs the server until Ctrl-C.
pub fn serve(options: ServeOptions) -> Result<()> {
    let addrs: Vec<SocketAddr> = options
        .addr
        .to_socket_addrs()
        .with_context(|| format!("--addr `{}` is not an address to listen on (e.g. 127.0.0.1:8080)", options.addr))?
        .collect();
    if !options.tokens.any() && !loopback_only(&addrs) {
        bail!(
            "refusing to listen on `{}` without tokens: anyone on the network could change the robot's model. \
             Give --operator-token (and --viewer-token), or RECONCILE_OPERATOR_TOKEN, or listen on 127.0.0.1",
            options.addr
        );
    }
    // Colours only for a person at a terminal: a log file or a service manager's journal gets
    // plain text (NO_COLOR is honoured too).
    let colour = std::io::IsTerminal::is_terminal(&std::io::stderr()) && std::env::var_os("NO_COLOR").is_none();
    let _ = tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_ansi(colour)
        .with_env_filter(
            tracing_subscriber::EnvFilter::try_from_env("RECONCILE_LOG")
                .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,tower_http=warn")),
        )
        .try_init();
    let runtime =
        tokio::runtime::Builder::new_multi_thread().enable_all().build().context("cannot start the runtime")?;
    runtime.block_on(async {
        // One server per database: held until the process ends (the system lets go of it even
        // when the process is killed).
        let mut lock = lock_database(&options.db)?;
        let state = prepare(&options)?;
        let version = state.live.snapshot().version;
        let listener = tokio::net::TcpListener::bind(addrs.as_slice())
            .await
            .with_context(|| format!("cannot listen on `{}`", options.addr))?;
        let listener = listen::GuardedListener::new(listener, options.limits);
        let local = axum::serve::Listener::local_addr(&listener)?;
        {
            use std::io::Write;
            let _ = lock.set_len(0).and_then(|()| write!(lock, "http://{local}"));
        }
        eprintln!(
            "reconcile: serving `{}` on http://{local} (model version {version}, database `{}`, robot link: {})",
            options.scene.display(),
            options.db.display(),
            state.robot.status().kind,
        );
        let live = Arc::clone(&state.live);
        let (stopping, mut stopped) = tokio::sync::watch::channel(false);
        let serving = axum::serve(listener, app(state)).with_graceful_shutdown(async move {
            let signal = stop_signal().await;
            tracing::info!(signal, "stopping: finishing the requests under way");
            let _ = stopping.send(true);
        });
        // Requests under way get a few seconds; event streams never end by themselves.
        let patience = async {
            let _ = stopped.wait_for(|stop| *stop).await;
            tokio::time::sleep(SHUTDOWN_PATIENCE).await;
        };
        let served = tokio::select! {
            served = std::future::IntoFuture::into_future(serving) => served.context("the server stopped"),
            () = patience => {
                tracing::info!("connections still open (event streams) are closed");
                Ok(())
            }
        };
        // Every acknowledged change is in the database file when the process ends.
        match live.store().close().await {
            Ok(()) => tracing::info!("the database is closed, its write-ahead log checkpointed"),
            Err(e) => tracing::warn!(error = %e, "the database could not be checkpointed; its log keeps the changes"),
        }
        served
    })
}

/// Takes the database's lock file (`<db>.lock`, beside it) for this process, or says which
/// server holds it: two servers on one database would both accept changes and leave a history
/// that can never be loaded again.
fn lock_database(db: &Path) -> Result<std::fs::File> {
    use std::io::Read;
    let mut name = db.as_os_str().to_owned();
    name.push(".lock");
    let path = PathBuf::from(name);
    let mut file = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(&path)
        .with_context(|| format!("cannot open the database's lock file `{}`", path.display()))?;
    match file.try_lock() {
        Ok(()) => Ok(file),
        Err(std::fs::TryLockError::WouldBlock) => {
            let mut holder = String::new();
            let _ = file.read_to_string(&mut holder);
            let at = if holder.trim().is_empty() { String::new() } else { format!(" on {}", holder.trim()) };
            bail!(
                "the database `{}` is in use by another `reconcile serve`{at}; stop that one first, or give another --db",
                db.display()
            )
        }
        Err(std::fs::TryLockError::Error(e)) => {
            Err(e).with_context(|| format!("cannot lock the database's lock file `{}`", path.display()))
        }
    }
}

/// How long a stopping server waits for requests under way before it closes what is still open.
const SHUTDOWN_PATIENCE: std::time::Duration = std::time::Duration::from_secs(3);

/// Waits for the signal to stop: Ctrl-C (SIGINT), or SIGTERM, which a service manager sends;
/// answers its name.
async fn stop_signal() -> &'static str {
    #[cfg(unix)]
    {
        use tokio::signal::unix::{SignalKind, signal};
        match signal(SignalKind::terminate()) {
            Ok(mut terminate) => tokio::select! {
                _ = tokio::signal::ctrl_c() => "SIGINT",
                _ = terminate.recv() => "SIGTERM",
            },
            Err(_) => {
                let _ = tokio::signal::ctrl_c().await;
                "SIGINT"
            }
        }
    }
    #[cfg(not(unix))]
    {
        let _ = tokio::signal::ctrl_c().await;
        "Ctrl-C"
    }
}
