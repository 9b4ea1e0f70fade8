//! A whole sampling operation as phases (`operation: [..]` in a scenario; see
//! [`crate::scenario::operation`] for the fields and their sources): approach, percussion-only start,
//! rotary-percussive coring, core break-off, retract, transfer to the sample container on the deck,
//! cap removal, sleeve insertion, stow.
//!
//! - [`plan`] compiles the phases, [`checks`] checks their fields; [`schedule`] turns the arm's motion
//!   into a scheduled target of the operational-space controller ([`crate::control::path`]), held in
//!   the world while the bit is in the hole and in the chassis frame over the deck, at the settled
//!   start.
//! - [`loads`] is the force source: per phase, the tool's loads on the arm (the percussive model's
//!   blows without rotation, the rotary-percussive model, the break-off torque and bending load, the
//!   pull-out friction) and, at the container, the cap's and the groove's reactions on the tool with
//!   their opposites on the container (internal to the rover).
//! - [`monitor`] watches each phase: loads, least wheel load, peak traction use, events, the balance
//!   of the external forces in its quasi-static part, the hole and the depth, its verdict. A phase that
//!   fails stops the operation (and the run) with its reason.
//! - [`report`] is the summary JSON's `operation` and the timeline `coresim run` prints.
//!
//! Within a phase of length `L` the arm moves over its first [`MOVE_END`]·L, the phase's loads ramp in
//! over [`MOVE_END`]..[`LOAD_END`] of it and are held to its end; its quasi-static part, where the
//! balance is measured, is the last `1 − QUASI_STATIC_FROM` of it.
//!
//! Depth is bookkept: it advances at the phase's rate of penetration while the bit is pressed on, and the
//! rock contact stays at the face (the rock body has no hole geometry); the retract withdraws the tip by
//! the hole's depth against the pull-out friction.

mod checks;
mod loads;
mod monitor;
mod plan;
mod report;
mod schedule;

pub use loads::OperationSource;
pub use monitor::OperationMonitor;
pub use plan::{Kind, Phase, Plan};
pub use report::{OperationSummary, PhaseLoads, PhaseSummary, PhaseVerdict, Reason};

/// Fraction of a phase over which the arm moves.
pub const MOVE_END: f64 = 0.5;
/// Fraction of a phase by which its loads have ramped in.
pub const LOAD_END: f64 = 0.7;
/// Fraction of a phase from which it is quasi-static (moves and ramps done, settled).
pub const QUASI_STATIC_FROM: f64 = 0.75;
/// The tip's largest distance from its target at the end of a moving phase before the phase has
/// missed it, m (an assumption: a sleeve of a few millimetres' clearance in its tube).
pub const TARGET_TOLERANCE_M: f64 = 5.0e-3;

/// How far a phase's loads have ramped in at `t_s` (0 to 1).
pub fn load_ramp(phase: &Phase, t_s: f64) -> f64 {
    let len = phase.end_s - phase.start_s;
    let x = ((t_s - phase.start_s) / len - MOVE_END) / (LOAD_END - MOVE_END);
    x.clamp(0.0, 1.0)
}
