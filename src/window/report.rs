//! What a window session did, for the run's summary JSON (`window` beside the run's own fields): frames
//! and frame rate, resets, each drag (what was grabbed, where, where the proxy ended), the coupling
//! force's history (the physics pacing is the run's own `pacing`).

use glam::DVec3;
use serde::Serialize;

use super::drag::{Constraint, CouplingStats, DRAG_DAMPING_NS_PER_M, DRAG_STIFFNESS_N_PER_M};
use super::pick::Pick;
use crate::model::Model;

/// One drag, press to release.
#[derive(Clone, Debug, Serialize)]
pub struct DragRecord {
    /// The body grabbed (`Model::bodies` name) and its index.
    pub body: String,
    pub body_index: usize,
    /// The grabbed point in the body's frame, m.
    pub offset_m: [f64; 3],
    /// The grabbed point when grabbed, m, world.
    pub grab_point_m: [f64; 3],
    /// The proxy at release (or at the end of the run), m, world.
    pub proxy_end_m: [f64; 3],
    /// Ticks at press and at release.
    pub from_tick: u64,
    pub to_tick: u64,
    pub constraint: Constraint,
    /// Coupling stiffness, N/m, and damping, N·s/m.
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: f64,
}

impl DragRecord {
    pub fn new(model: &Model, pick: &Pick, tick: u64, constraint: Constraint) -> Self {
        Self {
            body: model.bodies[pick.body].name.clone(),
            body_index: pick.body,
            offset_m: pick.offset.to_array(),
            grab_point_m: pick.point.to_array(),
            proxy_end_m: pick.point.to_array(),
            from_tick: tick,
            to_tick: tick,
            constraint,
            stiffness_n_per_m: DRAG_STIFFNESS_N_PER_M,
            damping_ns_per_m: DRAG_DAMPING_NS_PER_M,
        }
    }

    /// The drag ended with the proxy at `proxy` (m, world) at `tick`.
    pub fn end(&mut self, proxy: DVec3, tick: u64) {
        self.proxy_end_m = proxy.to_array();
        self.to_tick = tick;
    }
}

/// The `window` section of a window run's summary.
#[derive(Clone, Debug, Serialize)]
pub struct WindowReport {
    /// Frames drawn, the wall time from the first to the last, s, and the frame rate, 1/s.
    pub frames: u64,
    pub wall_s: f64,
    pub frames_per_s: f64,
    /// Image size, px.
    pub size: (u32, u32),
    /// The smallest the window was resized to, px (`None`: never resized).
    pub smallest_window: Option<(u32, u32)>,
    /// Scripted in lockstep, and its ticks per frame.
    pub lockstep: bool,
    pub ticks_per_frame: Option<u64>,
    /// Resets to the start state.
    pub resets: u64,
    /// The coupling force on the rover over all drags.
    pub coupling: CouplingStats,
    pub drags: Vec<DragRecord>,
    /// The last frame, saved here.
    pub screenshot: Option<String>,
}
