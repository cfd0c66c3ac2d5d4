//! Opening a case file on the desktop: the system's file dialog (`rfd`, through the XDG
//! desktop portal on Linux), on a thread of its own so that the window keeps drawing; the
//! file it gives is read and queued for the app ([`take_opened`]), as are the files dropped
//! on the window ([`receive_dropped`]).

use std::sync::Mutex;

use crate::platform::OpenedFile;

/// Files read, and notes, waiting for the app.
static OPENED: Mutex<Vec<OpenedFile>> = Mutex::new(Vec::new());

/// Show the file dialog; what it gives arrives through [`take_opened`]. Returns a note when
/// the dialog cannot be shown.
pub fn open_case_file() -> Option<String> {
    let spawned = std::thread::Builder::new().name("case-dialog".into()).spawn(|| {
        let picked = rfd::FileDialog::new()
            .set_title("Open a Downhole case")
            .add_filter("Case file", &["toml", "json"])
            .pick_file();
        if let Some(path) = picked {
            let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
            let text = std::fs::read_to_string(&path).map_err(|e| e.to_string());
            if let Ok(mut o) = OPENED.lock() {
                o.push(OpenedFile { name: name.unwrap_or_default(), text });
            }
        }
    });
    spawned.err().map(|e| format!("cannot show the file dialog: {e} (drop the file on the window)"))
}

/// Read the files dropped on the window; they arrive through [`take_opened`].
pub fn receive_dropped(files: Vec<egui::DroppedFileHandle>) {
    let read: Vec<OpenedFile> = files
        .iter()
        .map(|f| OpenedFile {
            name: f
                .path()
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            text: f
                .bytes()
                .and_then(|b| String::from_utf8(b).map_err(|_| "it is not text".to_owned())),
        })
        .collect();
    if let Ok(mut o) = OPENED.lock() {
        o.extend(read);
    }
}

/// The files opened since the last call.
pub fn take_opened() -> Vec<OpenedFile> {
    OPENED.lock().map(|mut o| std::mem::take(&mut *o)).unwrap_or_default()
}
