//! Downhole app entry points: a native window, or the web page's canvas (wasm32).

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    env_logger::init();
    // A query string may be given as the first argument, e.g. `alpha_deg=60&rpm=80`.
    let query = std::env::args().nth(1).unwrap_or_default();
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 720.0])
            .with_min_inner_size([360.0, 480.0])
            .with_title("Downhole"),
        ..Default::default()
    };
    eframe::run_native(
        "Downhole",
        options,
        Box::new(move |cc| {
            let map_workers = std::thread::available_parallelism().map_or(1, |n| n.get());
            let opts = downhole_app::AppOptions { query, map_workers, ..Default::default() };
            Ok(Box::new(downhole_app::DownholeApp::new(&cc.egui_ctx, opts)))
        }),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    downhole_app::platform::web::start(Box::new(|cc, start| {
        let opts = downhole_app::AppOptions {
            query: start.query,
            shared: Some(start.shared),
            map_workers: start.map_workers,
            ..Default::default()
        };
        Box::new(downhole_app::DownholeApp::new(&cc.egui_ctx, opts))
    }));
}
