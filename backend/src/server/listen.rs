//! The listening socket: at most `max_connections` connections are served at a time (more wait in
//! the system's queue until one ends), and a connection that has sent nothing within
//! `first_request` is closed, so sockets opened and left idle cannot use up the server's file
//! descriptors (20,000 of them once stopped `/healthz` from answering for 18 s).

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

/// How many connections, and how long a new one may stay silent.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    pub max_connections: usize,
    pub first_request: Duration,
}

impl Default for Limits {
    fn default() -> Self {
        Limits { max_connections: 512, first_request: Duration::from_secs(10) }
    }
}

/// A TCP listener that keeps to [`Limits`].
#[derive(Debug)]
pub struct GuardedListener {
    listener: TcpListener,
    permits: Arc<Semaphore>,
    first_request: Duration,
}

impl GuardedListener {
    pub fn new(listener: TcpListener, limits: Limits) -> Self {
        GuardedListener {
            listener,
            permits: Arc::new(Semaphore::new(limits.max_connections.max(1))),
            first_request: limits.first_request,
        }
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
                    return (GuardedStream::new(stream, permit, self.first_request), address);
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

/// A connection holding its place among the `max_connections`, closed when it sends nothing
/// before its deadline. Once it has sent a byte it is never timed out here (an event stream
/// sends nothing for as long as it is open).
#[derive(Debug)]
pub struct GuardedStream {
    stream: TcpStream,
    _place: OwnedSemaphorePermit,
    silent_until: Option<Pin<Box<Sleep>>>,
}

impl GuardedStream {
    fn new(stream: TcpStream, place: OwnedSemaphorePermit, first_request: Duration) -> Self {
        GuardedStream { stream, _place: place, silent_until: Some(Box::pin(tokio::time::sleep(first_request))) }
    }
}

impl AsyncRead for GuardedStream {
    fn poll_read(mut self: Pin<&mut Self>, cx: &mut Context<'_>, buf: &mut ReadBuf<'_>) -> Poll<io::Result<()>> {
        let before = buf.filled().len();
        let polled = Pin::new(&mut self.stream).poll_read(cx, buf);
        match &polled {
            Poll::Ready(Ok(())) if buf.filled().len() > before => self.silent_until = None,
            Poll::Pending => {
                if let Some(deadline) = self.silent_until.as_mut()
                    && deadline.as_mut().poll(cx).is_ready()
                {
                    return Poll::Ready(Err(io::Error::new(
                        io::ErrorKind::TimedOut,
                        "the connection sent no request in time",
                    )));
                }
            }
            _ => {}
        }
        polled
    }
}

impl AsyncWrite for GuardedStream {
    fn poll_write(mut self: Pin<&mut Self>, cx: &mut Context<'_>, buf: &[u8]) -> Poll<io::Result<usize>> {
        Pin::new(&mut self.stream).poll_write(cx, buf)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        Pin::new(&mut self.stream).poll_write_vectored(cx, bufs)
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
