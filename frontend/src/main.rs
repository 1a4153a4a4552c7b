//! The reconcile web app's entry point: mounts the Leptos app on the page.
use leptos::prelude::*;

fn main() {
    console_error_panic_hook::set_once();
    leptos::mount::mount_to_body(|| view! { <p>"reconcile"</p> });
}
