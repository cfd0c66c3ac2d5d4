//! Atomic CSV output: rows go to a temporary file in the destination's directory, which is
//! renamed onto the destination only by [`AtomicCsv::persist`]. Dropping an [`AtomicCsv`]
//! without persisting it deletes the temporary file, so a failed command leaves nothing behind.

use crate::error::{CliError, CliResult};
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// Write buffer of a CSV output: a 30 s run's 9 MB go out in 9 writes, not 1 100.
const OUTPUT_BUFFER_BYTES: usize = 1 << 20;

/// A CSV file being written atomically.
pub struct AtomicCsv {
    writer: csv::Writer<BufWriter<NamedTempFile>>,
    dest: PathBuf,
    rows: u64,
}

/// Check that `dest` can be an output file: not a directory, in a directory that exists.
/// Done before any work so a bad `--out` is reported as bad input.
pub fn check_dest(dest: &Path) -> CliResult<()> {
    check_dest_of("--out", dest)
}

/// [`check_dest`] for the output file given to option `flag`.
pub fn check_dest_of(flag: &str, dest: &Path) -> CliResult<()> {
    if dest.is_dir() {
        return Err(CliError::Input(format!("{flag} '{}' is a directory", dest.display())));
    }
    let dir = parent_dir(dest);
    if !dir.is_dir() {
        return Err(CliError::Input(format!(
            "{flag} '{}': directory '{}' does not exist",
            dest.display(),
            dir.display()
        )));
    }
    Ok(())
}

/// A binary output file being written atomically: a temporary file next to the destination,
/// renamed onto it by [`AtomicFile::persist`] and deleted if dropped before.
pub struct AtomicFile {
    tmp: NamedTempFile,
    dest: PathBuf,
}

impl AtomicFile {
    /// Create the temporary file next to `dest` (the output of option `flag`) and write
    /// `bytes` to it.
    pub fn create(flag: &str, dest: &Path, bytes: &[u8]) -> CliResult<Self> {
        use std::io::Write;
        check_dest_of(flag, dest)?;
        let mut tmp = output_temp_file(parent_dir(dest)).map_err(|e| {
            CliError::Input(format!(
                "{flag} '{}': cannot create a file in '{}': {e}",
                dest.display(),
                parent_dir(dest).display()
            ))
        })?;
        tmp.write_all(bytes).map_err(|e| io_err(dest, e))?;
        tmp.as_file().sync_all().map_err(|e| io_err(dest, e))?;
        Ok(Self { tmp, dest: dest.to_path_buf() })
    }

    /// Rename the temporary file onto the destination.
    pub fn persist(self) -> CliResult<PathBuf> {
        let dest = self.dest;
        self.tmp.persist(&dest).map_err(|e| io_err(&dest, e.error))?;
        Ok(dest)
    }
}

/// The directory a path lives in (`.` for a bare file name).
fn parent_dir(dest: &Path) -> &Path {
    match dest.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// A temporary file in `dir` that, once renamed, has the permissions of an ordinary new
/// file (0o666 less the umask on unix) rather than the temporary file's private 0o600.
fn output_temp_file(dir: &Path) -> std::io::Result<NamedTempFile> {
    let mut builder = tempfile::Builder::new();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    builder.prefix(".downhole-").tempfile_in(dir)
}

fn io_err(dest: &Path, e: impl std::fmt::Display) -> CliError {
    CliError::Io(format!("cannot write '{}': {e}", dest.display()))
}

impl AtomicCsv {
    /// Create the temporary file next to `dest` and write the header.
    pub fn create(dest: &Path, header: &[&str]) -> CliResult<Self> {
        check_dest(dest)?;
        let tmp = output_temp_file(parent_dir(dest)).map_err(|e| {
            CliError::Input(format!(
                "--out '{}': cannot create a file in '{}': {e}",
                dest.display(),
                parent_dir(dest).display()
            ))
        })?;
        let mut writer =
            csv::Writer::from_writer(BufWriter::with_capacity(OUTPUT_BUFFER_BYTES, tmp));
        writer.write_record(header).map_err(|e| io_err(dest, e))?;
        Ok(Self { writer, dest: dest.to_path_buf(), rows: 0 })
    }

    /// Append one row.
    pub fn write_row<I, T>(&mut self, fields: I) -> CliResult<()>
    where
        I: IntoIterator<Item = T>,
        T: AsRef<[u8]>,
    {
        self.writer.write_record(fields).map_err(|e| io_err(&self.dest, e))?;
        self.rows += 1;
        Ok(())
    }

    /// Append one row of numbers, written in shortest round-trip form (the text of csv's
    /// own `serialize`, formatted by `zmij` instead of `ryu`: same digits, faster; exponents
    /// of 16 and more are written with a `+`, `1e+16`).
    pub fn write_numbers(&mut self, fields: &[f64]) -> CliResult<()> {
        let mut text = zmij::Buffer::new();
        for &v in fields {
            self.writer.write_field(text.format(v)).map_err(|e| io_err(&self.dest, e))?;
        }
        self.writer.write_record(None::<&[u8]>).map_err(|e| io_err(&self.dest, e))?;
        self.rows += 1;
        Ok(())
    }

    /// Data rows written so far (the header not counted).
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// Flush and rename the temporary file onto the destination.
    pub fn persist(self) -> CliResult<PathBuf> {
        let dest = self.dest;
        let buf = self.writer.into_inner().map_err(|e| io_err(&dest, e.error()))?;
        let tmp = buf.into_inner().map_err(|e| io_err(&dest, e.error()))?;
        tmp.as_file().sync_all().map_err(|e| io_err(&dest, e))?;
        tmp.persist(&dest).map_err(|e| io_err(&dest, e.error))?;
        Ok(dest)
    }
}
