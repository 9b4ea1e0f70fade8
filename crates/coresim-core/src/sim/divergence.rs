//! A step that cannot continue: what went wrong, when, and what to try.

use std::borrow::Cow;

/// Raised by `step` when the state stops being physical.
#[derive(Debug, Clone, thiserror::Error, PartialEq)]
#[error("simulation diverged at tick {tick} (t = {time_s:.4} s): {what} = {value:.6e}; {hint}")]
pub struct Divergence {
    pub tick: u64,
    /// s.
    pub time_s: f64,
    /// The quantity that failed.
    pub what: Cow<'static, str>,
    pub value: f64,
    /// A likely cause.
    pub hint: &'static str,
}
