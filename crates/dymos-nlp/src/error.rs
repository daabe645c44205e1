//! Errors of the nlp layer.

/// A function evaluation failed (the point is outside the domain, a NaN appeared, ...).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("evaluation failed: {message}")]
pub struct EvalError {
    /// What went wrong.
    pub message: String,
}

impl EvalError {
    /// A new evaluation error with a message.
    pub fn new(message: impl Into<String>) -> Self {
        EvalError {
            message: message.into(),
        }
    }
}

/// Misuse of the nlp layer: bad settings, an unknown backend.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum NlpError {
    /// No backend of that name is compiled in.
    #[error("unknown NLP solver '{name}'; available: {available}")]
    UnknownSolver {
        /// The name asked for.
        name: String,
        /// The compiled-in backends, comma separated.
        available: String,
    },
    /// A setting is out of range or not understood by the backend.
    #[error("invalid solver setting '{name}': {reason}")]
    InvalidSetting {
        /// The option name.
        name: String,
        /// Why it is rejected and what to use instead.
        reason: String,
    },
}
