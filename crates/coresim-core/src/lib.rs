//! coresim-core: the physics of core-sample acquisition from a low-mass planetary rover that may slip
//! while it drills, without rendering, a window, plots or a command line.
//!
//! Layout follows the data flow: `scenario` (what a file says) → `model` (compiled, validated, SI) →
//! `dynamics` + `contact` + the pure force models `soil` and `corer` → `control` → `sim` (one `step`)
//! → `runtime` (physics thread, recorders) and `experiments` (sweeps, min-mass, studies). The crate
//! `coresim` adds the renderer, plots, the window and the command line on top.

// Numeric kernels index several fixed-size arrays in lockstep; index loops read better there.
#![allow(clippy::needless_range_loop)]

pub mod bounded;
pub mod check;
pub mod contact;
pub mod control;
pub mod corer;
pub mod dynamics;
pub mod experiments;
pub mod export;
pub mod input;
pub mod math;
pub mod model;
pub mod number;
pub mod output;
pub mod runtime;
pub mod scenario;
pub mod sim;
pub mod soil;
pub mod statics;
