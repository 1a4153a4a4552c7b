//! Whether answers are read aloud: on by default on the tablet layout, off on a desktop, and
//! whatever the person chose last time, remembered in the browser's storage.

use crate::services::KeyValueStore;

/// The storage key of the speech switch.
pub const SPEECH_KEY: &str = "reconcile.speech";

/// The speech switch from what was stored (`on`/`off`) and the layout.
pub fn speech_default(stored: Option<&str>, touch_layout: bool) -> bool {
    match stored {
        Some("on") => true,
        Some("off") => false,
        _ => touch_layout,
    }
}

/// Reads the switch.
pub fn load(storage: &dyn KeyValueStore, touch_layout: bool) -> bool {
    speech_default(storage.get(SPEECH_KEY).as_deref(), touch_layout)
}

/// Remembers the switch.
pub fn save(storage: &dyn KeyValueStore, on: bool) {
    storage.set(SPEECH_KEY, if on { "on" } else { "off" });
}
