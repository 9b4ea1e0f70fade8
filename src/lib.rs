//! coresim: core-sample acquisition from a low-mass planetary rover that may slip while it drills.
//!
//! The physics is the crate `coresim-core` (re-exported here, so `coresim::sim` is
//! `coresim_core::sim`): `scenario` → `model` → `dynamics` + `contact` + `soil` + `corer` →
//! `control` → `sim` → `runtime` and `experiments`. This crate adds what sits above it: `render`
//! (offscreen wgpu), `plot` (plotters), `window` (winit, feature `window`) and `cli`.

// Numeric kernels index several fixed-size arrays in lockstep; index loops read better there.
#![allow(clippy::needless_range_loop)]

pub use coresim_core::{
    bounded, check, contact, control, corer, dynamics, experiments, export, input, math, model,
    number, output, runtime, scenario, sim, soil, statics,
};

pub mod cli;
pub mod font;
pub mod image_io;
pub mod plot;
pub mod render;
pub mod window;
