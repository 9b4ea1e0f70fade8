//! Experiments built from many runs: sweeps whose answer is a curve, not a time history. Each run goes
//! the one road: the experiment edits the scenario (friction, mass) and `runtime::prepare`s it.

mod coring_run;
pub mod injection;
pub mod min_mass;
mod outcome;
mod pool;
pub mod slip_boundary;
pub mod slip_limit;
pub mod stabilize;
pub mod study;

pub use coring_run::{CoringRun, run_coring};
pub use outcome::{
    ExperimentError, MIN_PRELOAD_SHARE, Outcome, REST_DRIFT_MPS, REST_MAX_EXTENSION_S,
    REST_WINDOW_S, run_for, run_to_rest,
};
