//! The listening socket: at most `max_connections` connections are served at a time (more wait in
//! the system's queue until one ends), and a connection is closed when it
//! - has sent nothing within `first_request` (sockets opened and left idle: 20,000 of them once
//!   stopped `/healthz` from answering for 18 s),
//! - takes longer than `header` to send a request's head once it has begun it (a slow client
//!   sending a byte every few seconds, "slowloris"),
//! - or has neither sent nor been sent a byte for `idle` (a kept-alive connection left open; an
//!   event stream is sent a comment every 15 s, so it stays).
//!
//! A request's body is bounded by `body` where it is read (`routes::ApiJson`): bytes trickled
//! after the head keep the connection from being idle, so the idle limit alone would not end it.

use axum::serve::Listener;
use std::future::Future;
use std::io;
use std::net::SocketAddr;
use std::pin::Pin;
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;
use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{OwnedSemaphorePermit, Semaphore};
use tokio::time::Sleep;

/// How many connections, and how long one may stay silent or slow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    pub max_connections: usize,
    pub first_request: Duration,
    pub header: Duration,
    pub idle: Duration,
    /// The longest a request's body may take to arrive, once its head has ended.
    pub body: Duration,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_connections: 512,
            first_request: Duration::from_secs(10),
            header: Duration::from_secs(10),
            idle: Duration::from_secs(120),
            body: Duration::from_secs(30),
        }
    }
}

/// A TCP listener that keeps to [`Limits`].
#[derive(Debug)]
pub struct GuardedListener {
    listener: TcpListener,
    permits: Arc<Semaphore>,
    limits: Limits,
}

impl GuardedListener {
    pub fn new(listener: TcpListener, limits: Limits) -> Self {
        GuardedListener { listener, permits: Arc::new(Semaphore::new(limits.max_connections.max(1))), limits }
    }
}

impl Listener for GuardedListener {
    type Io = GuardedStream;
    type Addr = SocketAddr;

    async fn accept(&mut self) -> (GuardedStream, SocketAddr) {
        // A connection is taken from the queue only when it may be served.
        let Ok(permit) = Arc::clone(&self.permits).acquire_owned().await else {
            // The semaphore is never closed; should it be, stop taking connections.
            return std::future::pending().await;
        };
        loop {
            match self.listener.accept().await {
                Ok((stream, address)) => {
                    let _ = stream.set_nodelay(true);
                    return (GuardedStream::new(stream, permit, self.limits), address);
                }
                // Out of file descriptors or a connection reset before it was taken: wait a
                // little rather than spin.
                Err(error) => {
                    tracing::warn!(%error, "a connection could not be accepted");
                    tokio::time::sleep(Duration::from_millis(50)).await;
                }
            }
        }
    }

    fn local_addr(&self) -> io::Result<SocketAddr> {
        self.listener.local_addr()
    }
}

/// Where a connection is in its requests, for its deadline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    /// Nothing read yet: it must begin a request within `first_request`.
    New,
    /// Reading a request's head: it must end it (a blank line) within `header` of its first byte.
    Head,
    /// Between heads (a body, a response, an event stream, keep-alive): closed after `idle` with
    /// no byte either way.
    Open,
}

/// A connection holding its place among the `max_connections`, closed when it misses the
/// deadline of its [`Phase`].
#[derive(Debug)]
pub struct GuardedStream {
    stream: TcpStream,
    _place: OwnedSemaphorePermit,
    limits: Limits,
    phase: Phase,
    /// A response was written since the last head ended: the next byte read begins a head.
    answered: bool,
    /// The last bytes of the head read so far, to find its end across reads.
    tail: [u8; 3],
    deadline: Pin<Box<Sleep>>,
}

impl GuardedStream {
    fn new(stream: TcpStream, place: OwnedSemaphorePermit, limits: Limits) -> Self {
        GuardedStream {
            stream,
            _place: place,
            limits,
            phase: Phase::New,
            answered: false,
            tail: [0; 3],
            deadline: Box::pin(tokio::time::sleep(limits.first_request)),
        }
    }

    /// A response (or part of one) went out: the connection is alive, and the next byte read
    /// begins a new request.
    fn wrote(&mut self, n: usize) {
        if n > 0 && self.phase == Phase::Open {
            self.answered = true;
            self.arm(self.limits.idle);
        }
    }

    fn arm(&mut self, after: Duration) {
        self.deadline.as_mut().reset(tokio::time::Instant::now() + after);
    }

    /// Follows the bytes just read: a head begins with the first byte after a response (or on a
    /// new connection) and ends at its blank line.
    fn read_bytes(&mut self, bytes: &[u8]) {
        if bytes.is_empty() {
            return;
        }
        if self.phase == Phase::New || (self.phase == Phase::Open && self.answered) {
            self.phase = Phase::Head;
            self.answered = false;
            self.tail = [0; 3];
            self.arm(self.limits.header);
        }
        if self.phase == Phase::Head && ends_head(&mut self.tail, bytes) {
            self.phase = Phase::Open;
        }
        if self.phase == Phase::Open {
            self.arm(self.limits.idle);
        }
    }
}

/// Whether `bytes`, after the `tail` of what was read before, hold the blank line that ends a
/// request's head; `tail` keeps the last three bytes for the next read.
fn ends_head(tail: &mut [u8; 3], bytes: &[u8]) -> bool {
    for &byte in bytes {
        if *tail == *b"\r\n\r" && byte == b'\n' {
            return true;
        }
        *tail = [tail[1], tail[2], byte];
    }
    false
}

impl AsyncRead for GuardedStream {
    fn poll_read(mut self: Pin<&mut Self>, cx: &mut Context<'_>, buf: &mut ReadBuf<'_>) -> Poll<io::Result<()>> {
        let before = buf.filled().len();
        let polled = Pin::new(&mut self.stream).poll_read(cx, buf);
        match &polled {
            Poll::Ready(Ok(())) => {
                let read = buf.filled()[before..].to_vec();
                self.read_bytes(&read);
            }
            Poll::Pending => {
                if self.deadline.as_mut().poll(cx).is_ready() {
                    let why = match self.phase {
                        Phase::New => "the connection sent no request in time",
                        Phase::Head => "the connection sent its request's head too slowly",
                        Phase::Open => "the connection was idle too long",
                    };
                    return Poll::Ready(Err(io::Error::new(io::ErrorKind::TimedOut, why)));
                }
            }
            Poll::Ready(Err(_)) => {}
        }
        polled
    }
}

impl AsyncWrite for GuardedStream {
    fn poll_write(mut self: Pin<&mut Self>, cx: &mut Context<'_>, buf: &[u8]) -> Poll<io::Result<usize>> {
        let polled = Pin::new(&mut self.stream).poll_write(cx, buf);
        if let Poll::Ready(Ok(n)) = &polled {
            self.wrote(*n);
        }
        polled
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let polled = Pin::new(&mut self.stream).poll_write_vectored(cx, bufs);
        if let Poll::Ready(Ok(n)) = &polled {
            self.wrote(*n);
        }
        polled
    }

    fn is_write_vectored(&self) -> bool {
        self.stream.is_write_vectored()
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.stream).poll_flush(cx)
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.stream).poll_shutdown(cx)
    }
}
