//! The page's components: the shell and banners (`app`), the conversation, the panels and the
//! researcher's extras. They read the store and send commands; none keeps model state.

pub mod app;
pub mod conversation;
pub mod panels;
pub mod researcher;
pub mod views;

pub use app::App;
