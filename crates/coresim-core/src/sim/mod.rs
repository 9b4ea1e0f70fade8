//! The simulation: a `State` for a `Model`, then `step(&model, &mut state)` once per tick. Inputs
//! (external loads) are written into `state.inputs` before the step; the step's result is
//! `state.snapshot`; first break-away, slip and tip are in `state.events`.

mod divergence;
mod events;
mod input;
pub mod probe;
mod settle;
pub mod snapshot;
mod stage;
mod state;
mod step;

pub use crate::dynamics::Configuration;
pub use divergence::Divergence;
pub use events::{Event, Events, LimitEvent, LimitKind};
pub use input::{ExternalLoad, Inputs, LoadError, MAX_APPLIED, MAX_SPRINGS, Spring};
pub use settle::{SETTLE_DAMPING_NS_PER_M, SETTLE_S, settle};
pub use stage::WheelSpin;
pub use state::{PerWheel, State};
pub use step::step;
