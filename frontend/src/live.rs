//! The event stream (`GET /api/events`): the page follows the server's changes, turns and robot
//! link as they happen, and when the stream drops it reconnects with exponential backoff (1 s
//! doubling to 30 s) and then reloads the scene, actions and history, so nothing shown is stale.

use crate::commands;
use crate::ctx::Ctx;
use crate::services::{StreamConnection, StreamSignal};
use crate::store::{
    Backend, ConnectionStoreFields, PageStoreFields, StreamState, attach_later, record_change, record_turn,
};
use leptos::prelude::*;
use reconcile_core::wire::ServerEvent;
use std::rc::Rc;

/// The first delay before reconnecting, in milliseconds.
pub const FIRST_DELAY_MS: u32 = 1_000;
/// The longest delay between attempts.
pub const MAX_DELAY_MS: u32 = 30_000;
/// How many conversation turns of everyone the page keeps (as `GET /api/history` lists).
pub const KEPT_TURNS: usize = 200;

/// Exponential backoff: 1 s, 2 s, 4 s, ... up to 30 s, until `reset`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Backoff {
    attempts: u32,
}

impl Backoff {
    /// The delay before the next attempt; counts the attempt.
    pub fn next_delay(&mut self) -> u32 {
        let delay = FIRST_DELAY_MS.saturating_mul(1u32 << self.attempts.min(15)).min(MAX_DELAY_MS);
        self.attempts = self.attempts.saturating_add(1);
        delay
    }

    /// How many attempts were made since the last success.
    pub fn attempts(&self) -> u32 {
        self.attempts
    }

    pub fn reset(&mut self) {
        self.attempts = 0;
    }
}

/// The delays of the first `n` reconnection attempts.
pub fn backoff_sequence(n: usize) -> Vec<u32> {
    let mut backoff = Backoff::default();
    (0..n).map(|_| backoff.next_delay()).collect()
}

/// The page's link to the event stream.
#[derive(Default)]
pub struct Link {
    connection: Option<Box<dyn StreamConnection>>,
    backoff: Backoff,
    /// Counts connections; a signal from an older one is ignored.
    generation: u64,
}

impl std::fmt::Debug for Link {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Link")
            .field("connected", &self.connection.is_some())
            .field("backoff", &self.backoff)
            .field("generation", &self.generation)
            .finish()
    }
}

/// Opens the event stream (closing any earlier one).
pub fn connect(ctx: Ctx) {
    let services = ctx.services();
    let generation = ctx
        .link
        .try_update_value(|link| {
            if let Some(old) = link.connection.take() {
                old.close();
            }
            link.generation += 1;
            link.generation
        })
        .unwrap_or(0);
    ctx.store.connection().stream().set(StreamState::Connecting);
    let report: Rc<dyn Fn(StreamSignal)> = Rc::new(move |signal| on_signal(ctx, generation, signal));
    match services.events.connect(&services.api.events_url(), report) {
        Ok(connection) => {
            ctx.link.update_value(|link| {
                if link.generation == generation {
                    link.connection = Some(connection);
                } else {
                    connection.close();
                }
            });
        }
        Err(_) => on_signal(ctx, generation, StreamSignal::Error),
    }
}

/// Closes the event stream and stops reconnecting.
pub fn disconnect(ctx: Ctx) {
    ctx.link.update_value(|link| {
        link.generation += 1;
        if let Some(old) = link.connection.take() {
            old.close();
        }
        link.backoff.reset();
    });
    ctx.store.connection().stream().set(StreamState::Idle);
}

fn current(ctx: Ctx, generation: u64) -> bool {
    ctx.link.try_with_value(|link| link.generation == generation).unwrap_or(false)
}

fn on_signal(ctx: Ctx, generation: u64, signal: StreamSignal) {
    if !current(ctx, generation) {
        return;
    }
    match signal {
        StreamSignal::Open => {
            let attempts = ctx.link.try_update_value(|link| std::mem::take(&mut link.backoff).attempts()).unwrap_or(0);
            ctx.store.connection().stream().set(StreamState::Open);
            let stale = attempts > 0
                || ctx.store.report().with_untracked(Option::is_none)
                || ctx.store.connection().backend().with_untracked(|b| *b != Backend::Online);
            if stale {
                commands::reload(ctx);
            }
        }
        StreamSignal::Event { name, data } => on_event(ctx, &name, &data),
        StreamSignal::Error => {
            let (attempt, delay) = ctx
                .link
                .try_update_value(|link| {
                    if let Some(old) = link.connection.take() {
                        old.close();
                    }
                    let delay = link.backoff.next_delay();
                    (link.backoff.attempts(), delay)
                })
                .unwrap_or((1, FIRST_DELAY_MS));
            ctx.store.connection().stream().set(StreamState::Reconnecting { attempt, delay_ms: delay });
            commands::check_health(ctx);
            ctx.services().timer.after(
                delay,
                Box::new(move || {
                    if current(ctx, generation) {
                        connect(ctx);
                    }
                }),
            );
        }
    }
}

/// Applies one server-sent event to the store.
fn on_event(ctx: Ctx, name: &str, data: &str) {
    let store = ctx.store;
    if name == "lagged" {
        // Events were missed: everything is fetched again.
        commands::reload(ctx);
        return;
    }
    let Ok(event) = serde_json::from_str::<ServerEvent>(data) else {
        leptos::logging::warn!("reconcile: an event `{name}` that does not parse was ignored");
        return;
    };
    match event {
        ServerEvent::Change { change, world, model_version } => {
            if model_version >= store.model_version().get_untracked() {
                store.model_version().set(model_version);
                store.world().set(Some(world));
            }
            store.history().update(|history| {
                if let Some(history) = history {
                    record_change(history, &change);
                }
            });
            commands::refresh_model(ctx);
        }
        ServerEvent::Turn { turn } => {
            if turn.follows.is_some() {
                store.conversation().update(|conversation| {
                    attach_later(conversation, &turn);
                });
            }
            store.history().update(|history| {
                if let Some(history) = history {
                    record_turn(history, *turn, KEPT_TURNS);
                }
            });
        }
        ServerEvent::RobotLink { status } => {
            store.connection().robot_link().set(Some(status.clone()));
            store.robot().update(|robot| {
                if let Some(robot) = robot {
                    robot.link = status;
                }
            });
        }
        ServerEvent::Robot { robot } => {
            store.connection().robot_link().set(Some(robot.link.clone()));
            store.robot().set(Some(robot));
        }
    }
}
