//! Errors of the diagnosis library.

use std::path::PathBuf;

/// An error of the diagnosis library. Bad input names the field, the value and what was
/// expected.
#[derive(Debug, thiserror::Error)]
pub enum DiagnoseError {
    /// An input value (case field, bearing name, speed …) is missing or invalid.
    #[error("{field}: {message}")]
    Invalid {
        /// which input, e.g. `points[2].records[0].speed`
        field: String,
        /// what is wrong and what was expected
        message: String,
    },
    /// A channel carries no vibration (all zero, constant, or scaled to nothing): a failed
    /// transducer, cable or channel scaling. A multi-point case leaves that point (or record)
    /// out with the warning `point_not_assessed` / `record_not_assessed`.
    #[error("{label}: dead_channel: {message}")]
    DeadChannel {
        /// the point and record
        label: String,
        /// what was measured and what to check
        message: String,
    },
    /// A file could not be read.
    #[error("{}: {source}", path.display())]
    Io {
        /// the file
        path: PathBuf,
        /// the operating-system error
        source: std::io::Error,
    },
    /// A case or catalogue file is not valid TOML or does not follow the schema.
    #[error("{}: {message}", path.display())]
    Parse {
        /// the file
        path: PathBuf,
        /// what is wrong
        message: String,
    },
    /// Reading or processing a signal failed.
    #[error(transparent)]
    Signal(#[from] rotorlab_signal::SignalError),
    /// A standard's formula was called outside its domain.
    #[error(transparent)]
    Standards(#[from] rotorlab_standards::StandardsError),
}

impl DiagnoseError {
    /// Shorthand for [`DiagnoseError::Invalid`].
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        DiagnoseError::Invalid {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// Result with [`DiagnoseError`].
pub type Result<T, E = DiagnoseError> = std::result::Result<T, E>;
