//! Rust errors as Python exceptions, with the message the command line prints after `error: `.

use pyo3::PyErr;
use pyo3::exceptions::{PyRuntimeError, PyValueError};

/// The error and its causes on one line, each cause once (as `coresim::cli::error_chain` prints them).
pub fn chain(err: &(dyn std::error::Error + 'static)) -> String {
    let mut line = String::new();
    let mut cause = Some(err);
    while let Some(e) = cause {
        let text = e.to_string();
        if !line.contains(&text) {
            if !line.is_empty() {
                line.push_str(": ");
            }
            line.push_str(&text);
        }
        cause = e.source();
    }
    line
}

/// Bad input (a scenario, a plan, an argument): `ValueError`.
pub fn value(err: impl std::error::Error + 'static) -> PyErr {
    PyValueError::new_err(chain(&err))
}

/// A run that could not go on (a refused load, a divergence, a file that could not be written):
/// `RuntimeError`.
pub fn runtime(err: impl std::error::Error + 'static) -> PyErr {
    PyRuntimeError::new_err(chain(&err))
}
