//! Experiments built from many runs: sweeps whose answer is a curve, not a time history. Each run goes
//! the one road: the experiment edits the scenario (friction, mass) and `runtime::prepare`s it.

pub mod injection;
pub mod min_mass;
mod outcome;
pub mod slip_boundary;
pub mod study;

pub use outcome::{ExperimentError, Outcome, run_for};
