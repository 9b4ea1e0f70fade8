//! coresim: core-sample acquisition from a low-mass planetary rover that may slip while it drills.
//!
//! Layout follows the data flow: `scenario` (what a file says) → `model` (compiled, validated, SI) →
//! `dynamics` + `contact` + the pure force models `soil` and `corer` → `sim` (one `step`) → `runtime`
//! (physics thread, recorder) → `render` (offscreen wgpu) and `cli`.

// Numeric kernels index several fixed-size arrays in lockstep; index loops read better there.
#![allow(clippy::needless_range_loop)]

pub mod bounded;
pub mod cli;
pub mod contact;
pub mod control;
pub mod corer;
pub mod dynamics;
pub mod experiments;
pub mod export;
pub mod font;
pub mod image_io;
pub mod input;
pub mod math;
pub mod model;
pub mod number;
pub mod output;
pub mod plot;
pub mod render;
pub mod runtime;
pub mod scenario;
pub mod sim;
pub mod soil;
pub mod statics;
pub mod window;
