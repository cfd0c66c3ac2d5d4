//! Exports in the desktop app: written as files into a folder.

/// Save `bytes` as the file `name` in `dir` (the type `_mime` matters only on the web).
/// Returns a note for the user.
pub fn save_file(dir: &std::path::Path, name: &str, _mime: &str, bytes: &[u8]) -> String {
    let name = dir.join(name);
    let name = name.display();
    match std::fs::write(name.to_string(), bytes) {
        Ok(()) => format!("saved {name} ({} bytes)", bytes.len()),
        Err(e) => format!("could not save {name}: {e}"),
    }
}
