//! The exports: the recorded trace as CSV, the case as a TOML case file, and a picture of the whole screen as PNG (a
//! screenshot asked of eframe, saved on the next frame), written into a folder natively and
//! downloaded on the web ([`crate::platform::save_file`]).

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use crate::lab::Lab;
use crate::platform::save_file;

/// A screenshot eframe hands back, kept until the next frame saves it.
type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// Where exports go, and the screenshot on its way.
#[derive(Debug, Default)]
pub struct Exports {
    /// The folder exports are written to natively (the web version downloads them).
    dir: PathBuf,
    screenshot: ScreenshotSlot,
}

impl Exports {
    /// Exports into `dir` (natively).
    pub fn new(dir: PathBuf) -> Self {
        Self { dir, screenshot: Default::default() }
    }

    /// Save the recorded trace as CSV; returns a note for the user.
    pub fn trace_csv(&self, lab: &Lab) -> String {
        save_file(&self.dir, "downhole-trace.csv", "text/csv", lab.trace_csv().as_bytes())
    }

    /// Save a case file (TOML); returns a note for the user.
    pub fn case_file(&self, toml: &str) -> String {
        save_file(&self.dir, "downhole-case.toml", "application/toml", toml.as_bytes())
    }

    /// Ask eframe for a screenshot; [`Exports::save_screenshot`] saves it once it is there.
    pub fn request_screenshot(&self, ctx: &egui::Context) {
        let slot = self.screenshot.clone();
        let repaint = ctx.clone();
        let cb = egui::ScreenshotCallback::new(move |img| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(img);
            }
            repaint.request_repaint();
        });
        ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(cb));
    }

    /// Save the screenshot as PNG if one has arrived; returns a note for the user then.
    pub fn save_screenshot(&self) -> Option<String> {
        let img = self.screenshot.lock().ok().and_then(|mut s| s.take())?;
        Some(match encode_png(&img) {
            Ok(bytes) => save_file(&self.dir, "downhole-view.png", "image/png", &bytes),
            Err(e) => format!("could not encode the PNG: {e}"),
        })
    }
}

/// Encode an RGBA screenshot as PNG.
pub fn encode_png(img: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = img.size;
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(img.as_raw()).map_err(|e| e.to_string())?;
    }
    Ok(out)
}
