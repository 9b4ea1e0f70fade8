//! Errors in scenario files: always the file, and the line or the field path with its value.

/// A scenario that could not be read, parsed or compiled.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("{file}: cannot read: {source}")]
    Io {
        file: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{file}: a folder, FIFO or socket, not a file; give a RON text file")]
    NotAFile { file: String },
    #[error("{file}: larger than {limit} bytes; a scenario is a short RON text file")]
    TooLarge { file: String, limit: u64 },
    #[error("{file}:{line}:{column}: {message}")]
    Syntax {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// A bad value: the file, the field's full path, the value and what it must be.
    #[error(transparent)]
    Invalid(#[from] crate::check::FieldError),
}
