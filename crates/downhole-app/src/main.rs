//! Downhole app (placeholder; the eframe app lands with the browser-app issue).
fn main() {}
