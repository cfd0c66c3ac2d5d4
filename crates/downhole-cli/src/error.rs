//! The CLI's error type and its exit statuses.

use std::fmt;

/// A failure of a command, with the exit status it maps to.
#[derive(Debug, Clone, PartialEq)]
pub enum CliError {
    /// Bad input (parameter, value, grid, scenario file, option): exit status 2. Nothing is
    /// written.
    Input(String),
    /// The integration diverged: exit status 3. Rows computed before the failure are kept.
    Diverged(String),
    /// Reading or writing failed after the input was accepted: exit status 1.
    Io(String),
}

impl CliError {
    /// Exit status of this error.
    pub fn exit_code(&self) -> i32 {
        match self {
            Self::Input(_) => 2,
            Self::Diverged(_) => 3,
            Self::Io(_) => 1,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Input(m) | Self::Diverged(m) | Self::Io(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for CliError {}

/// Shorthand for results of the CLI.
pub type CliResult<T> = Result<T, CliError>;
