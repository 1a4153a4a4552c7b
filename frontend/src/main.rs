//! The reconcile web app's entry point: mounts the app (see the library) on the page.

fn main() {
    reconcile_frontend::start();
}
