//! What every component and command shares: the store, the browser services, the browser's
//! long-lived oracle and the event-stream link, handed down with `provide_context`.

use crate::live::Link;
use crate::services::Services;
use crate::speech;
use crate::store::{Page, PageStoreFields};
use leptos::prelude::*;
use reactive_stores::Store;
use reconcile_core::lexical::LexicalOracle;

/// The page's shared handles; `Copy`, so closures and tasks take it freely.
#[derive(Debug, Clone, Copy)]
pub struct Ctx {
    pub store: Store<Page>,
    services: StoredValue<Services, LocalStorage>,
    oracle: StoredValue<LexicalOracle>,
    pub(crate) link: StoredValue<Link, LocalStorage>,
    next_id: StoredValue<u64>,
}

impl Ctx {
    /// A fresh page on these services (the speech preference read from their storage).
    pub fn new(services: Services) -> Self {
        let speech_on = speech::load(services.local.as_ref(), services.touch_layout);
        Ctx {
            store: Store::new(Page::new(speech_on)),
            services: StoredValue::new_local(services),
            oracle: StoredValue::new(LexicalOracle::new()),
            link: StoredValue::new_local(Link::default()),
            next_id: StoredValue::new(1),
        }
    }

    /// Creates the context and provides it to the components below the current owner.
    pub fn provide(services: Services) -> Self {
        let ctx = Ctx::new(services);
        provide_context(ctx);
        ctx
    }

    /// The context provided above.
    pub fn used() -> Self {
        expect_context::<Ctx>()
    }

    pub fn services(&self) -> Services {
        self.services.get_value()
    }

    /// Runs `f` with the browser's oracle (the cache of the words it has matched lives on).
    pub fn with_oracle<R>(&self, f: impl FnOnce(&mut LexicalOracle) -> R) -> Option<R> {
        self.oracle.try_update_value(f)
    }

    /// Whether this caller may change the robot's model (tracked: reads only the scene report).
    pub fn may_change_model(&self) -> bool {
        self.store.report().with(|r| r.as_ref().is_some_and(|r| r.may_change_model))
    }

    /// The instance the current explanation is about (tracked: reads only the conversation).
    pub fn focus(&self) -> Option<String> {
        self.store.conversation().with(|turns| {
            turns.iter().rev().find_map(|t| t.reply.explanation()).and_then(|e| e.object_instance.clone())
        })
    }

    /// A new id for a turn or a rebuttal of this page.
    pub fn next_id(&self) -> u64 {
        self.next_id.try_update_value(|n| std::mem::replace(n, *n + 1)).unwrap_or(0)
    }
}
