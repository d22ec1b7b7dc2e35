//! Error and warning types shared by the rotorlab libraries.

use crate::units::UnitError;

/// Errors of the core numerics and linear-model layer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CoreError {
    /// A value could not be read as a quantity.
    #[error(transparent)]
    Unit(#[from] UnitError),
    /// An input is outside its valid range; the message names the field, value and expectation.
    #[error("{field}: {message}")]
    Invalid {
        /// which input
        field: String,
        /// what is wrong and what was expected
        message: String,
    },
    /// Matrices of inconsistent size.
    #[error("{what}: expected {expected}, got {got}")]
    Shape {
        /// which matrix
        what: String,
        /// expected shape
        expected: String,
        /// actual shape
        got: String,
    },
    /// A matrix that must be invertible (or definite) is not.
    #[error("{what} is singular or not positive definite: {hint}")]
    Singular {
        /// which matrix
        what: String,
        /// likely cause
        hint: String,
    },
    /// An iterative method did not converge.
    #[error("{what} did not converge: {detail}")]
    NotConverged {
        /// which method
        what: String,
        /// iterations, residual, ...
        detail: String,
    },
    /// A dense eigen decomposition failed.
    #[error("eigenvalue solver failed: {0}")]
    Eigen(String),
}

impl CoreError {
    /// Shorthand for [`CoreError::Invalid`].
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        CoreError::Invalid {
            field: field.into(),
            message: message.into(),
        }
    }

    /// What is wrong, without the field of an [`CoreError::Invalid`] (for a caller that names
    /// the field itself; "temperature: temperature: …" otherwise); other errors as displayed.
    pub fn message(&self) -> String {
        match self {
            CoreError::Invalid { message, .. } => message.clone(),
            e => e.to_string(),
        }
    }
}

/// Result type of the core crate.
pub type Result<T, E = CoreError> = std::result::Result<T, E>;

/// A warning: the result was computed, but part of it is numerically doubtful or was obtained by
/// extrapolation. Results carry their warnings; the CLI prints them on stderr.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Warning {
    /// Stable machine-readable code, e.g. `"extrapolation"`, `"tracking_ambiguous"`.
    pub code: String,
    /// Human-readable explanation.
    pub message: String,
    /// What the warning is about (e.g. a bearing's name) when warnings of one code about
    /// different things stand side by side; sweeps keep one warning per code and subject.
    /// Absent from JSON when not set.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub subject: Option<String>,
}

impl Warning {
    /// Create a warning.
    pub fn new(code: impl Into<String>, message: impl Into<String>) -> Self {
        Warning {
            code: code.into(),
            message: message.into(),
            subject: None,
        }
    }

    /// Create a warning about `subject` (see [`Warning::subject`]).
    pub fn about(
        code: impl Into<String>,
        subject: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Warning {
            subject: Some(subject.into()),
            ..Warning::new(code, message)
        }
    }

    /// Whether `list` holds a warning of the same code and subject (a sweep reports the
    /// first of each: one per bearing for `extrapolation`, not one per speed).
    pub fn is_repeated_in(&self, list: &[Warning]) -> bool {
        list.iter()
            .any(|x| x.code == self.code && x.subject == self.subject)
    }
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ({})", self.message, self.code)
    }
}
