//! Drag to push: the pointer drives the proxy of a virtual coupling (`sim::Spring`) attached at the
//! grabbed point of a rover body. The window side moves the proxy ([`proxy_point`], [`DragHandle`]); the
//! physics side is a [`ForceSource`] ([`DragSource`]) that adds the spring each tick and keeps the
//! coupling's force history ([`CouplingStats`]).

use std::sync::{Arc, Mutex};

use crate::math::DVec3;
use crate::model::{LoadPoint, Model};
use crate::runtime::ForceSource;
use crate::sim::snapshot::Snapshot;
use crate::sim::{Inputs, LoadError, Spring};

use super::pick::Ray;

/// Coupling stiffness, N/m: 10 cm of stretch pulls 200 N, about twice what the braked rover holds on
/// μ = 0.5 (105.6 N), so a drag of a few centimetres pushes it to the slip limit.
pub const DRAG_STIFFNESS_N_PER_M: f64 = 2000.0;
/// Coupling damping, N·s/m: near critical for the ≈ 1 kg an arm link presents (2·√(k·m) ≈ 90 N·s/m);
/// treated implicitly, so also stable on the lightest point.
pub const DRAG_DAMPING_NS_PER_M: f64 = 80.0;

/// How the proxy follows the pointer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Constraint {
    /// In the plane through the grabbed point facing the camera.
    ViewPlane,
    /// In the ground plane through the grabbed point (Shift).
    Ground,
    /// Along the ground normal through the grabbed point (Ctrl).
    Vertical,
}

/// Where the proxy goes for the pointer ray `ray`, for a drag that grabbed `grab` (m, world) while the
/// camera looked along `view_dir`; `up` is the ground normal. `None` when the ray does not meet the
/// constraint (parallel to the plane, or pointing away).
pub fn proxy_point(
    ray: &Ray,
    grab: DVec3,
    view_dir: DVec3,
    up: DVec3,
    constraint: Constraint,
) -> Option<DVec3> {
    let on_plane = |normal: DVec3| {
        let denom = ray.dir.dot(normal);
        if denom.abs() < 1e-6 {
            return None;
        }
        let t = (grab - ray.origin).dot(normal) / denom;
        (t > 0.0).then(|| ray.at(t))
    };
    match constraint {
        Constraint::ViewPlane => on_plane(view_dir),
        Constraint::Ground => on_plane(up),
        Constraint::Vertical => {
            // The point of the vertical line nearest to the ray.
            let w = grab - ray.origin;
            let (b, d, e) = (up.dot(ray.dir), up.dot(w), ray.dir.dot(w));
            let denom = 1.0 - b * b;
            if denom < 1e-6 {
                return None;
            }
            let s = (b * e - d) / denom;
            Some(grab + up * s)
        }
    }
}

/// The coupling the window asks for: the grabbed point and where its proxy is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragCommand {
    /// The grabbed point (a body and the offset in its frame).
    pub point: LoadPoint,
    /// The proxy, m, world.
    pub proxy_m: DVec3,
}

/// The coupling force's history over the ticks a drag was active (every such tick but a run's last,
/// whose force is published after the source last samples).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct CouplingStats {
    /// Ticks with the coupling on.
    pub active_ticks: u64,
    /// Force of the largest magnitude on the rover, N, world.
    pub peak_force_n: [f64; 3],
    /// Its magnitude, N.
    pub peak_magnitude_n: f64,
    /// Mean force over the active ticks, N, world.
    pub mean_force_n: [f64; 3],
    /// Mean of the magnitude over the active ticks, N.
    pub mean_magnitude_n: f64,
    /// Sums behind the means, N·tick.
    #[serde(skip)]
    sum: DVec3,
    #[serde(skip)]
    sum_magnitude: f64,
}

impl CouplingStats {
    /// Adds one tick's coupling force, N, world.
    pub fn add(&mut self, force: DVec3) {
        self.active_ticks += 1;
        self.sum += force;
        self.sum_magnitude += force.length();
        if force.length() > self.peak_magnitude_n {
            self.peak_magnitude_n = force.length();
            self.peak_force_n = force.to_array();
        }
        let n = self.active_ticks as f64;
        self.mean_force_n = (self.sum / n).to_array();
        self.mean_magnitude_n = self.sum_magnitude / n;
    }
}

struct Shared {
    command: Mutex<Option<DragCommand>>,
    stats: Mutex<CouplingStats>,
}

/// The window's side of the drag: sets the coupling, reads its history.
#[derive(Clone)]
pub struct DragHandle {
    shared: Arc<Shared>,
}

impl DragHandle {
    /// A handle and the force source the physics thread runs with it.
    pub fn new() -> (Self, DragSource) {
        let shared = Arc::new(Shared {
            command: Mutex::new(None),
            stats: Mutex::new(CouplingStats::default()),
        });
        let source = DragSource {
            shared: shared.clone(),
            command: None,
            slot: None,
            stats: CouplingStats::default(),
        };
        (Self { shared }, source)
    }

    /// Couples from the next tick on (`None`: released).
    pub fn set(&self, command: Option<DragCommand>) {
        *self
            .shared
            .command
            .lock()
            .unwrap_or_else(|p| p.into_inner()) = command;
    }

    /// The coupling's force history so far (complete once the run has been joined).
    pub fn stats(&self) -> CouplingStats {
        *self.shared.stats.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// The physics side: each tick, the latest [`DragCommand`] as a `sim::Spring` of
/// [`DRAG_STIFFNESS_N_PER_M`] and [`DRAG_DAMPING_NS_PER_M`]. Never blocks: if the window holds the command
/// the previous one is kept for this tick.
pub struct DragSource {
    shared: Arc<Shared>,
    command: Option<DragCommand>,
    /// Index of our spring among last tick's springs.
    slot: Option<usize>,
    stats: CouplingStats,
}

impl ForceSource for DragSource {
    fn apply(
        &mut self,
        _model: &Model,
        _time_s: f64,
        last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        if let Some(i) = self.slot.take()
            && last.inputs.springs().count() > i
        {
            self.stats.add(last.spring_forces[i]);
        }
        if let Ok(command) = self.shared.command.try_lock() {
            self.command = *command;
        }
        if let Ok(mut stats) = self.shared.stats.try_lock() {
            *stats = self.stats;
        }
        let Some(c) = self.command else {
            return Ok(());
        };
        self.slot = Some(inputs.springs().count());
        inputs.add_spring(Spring {
            point: c.point,
            anchor_m: c.proxy_m,
            anchor_velocity_mps: DVec3::ZERO,
            stiffness_n_per_m: DRAG_STIFFNESS_N_PER_M,
            damping_ns_per_m: DRAG_DAMPING_NS_PER_M,
        })
    }

    fn reset(&mut self) {
        self.slot = None;
    }
}

impl Drop for DragSource {
    fn drop(&mut self) {
        *self.shared.stats.lock().unwrap_or_else(|p| p.into_inner()) = self.stats;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_proxy_stays_on_its_constraint() {
        let grab = DVec3::new(0.0, 0.0, 0.3);
        let ray = Ray {
            origin: DVec3::new(0.5, 3.0, 1.0),
            dir: (DVec3::new(0.2, 0.0, 0.2) - DVec3::new(0.5, 3.0, 1.0)).normalize(),
        };
        let view = DVec3::new(0.0, -1.0, 0.0);
        let p = proxy_point(&ray, grab, view, DVec3::Z, Constraint::ViewPlane).unwrap();
        assert!((p.y - grab.y).abs() < 1e-12 && (p - DVec3::new(0.2, 0.0, 0.2)).length() < 1e-9);
        let g = proxy_point(&ray, grab, view, DVec3::Z, Constraint::Ground).unwrap();
        assert!((g.z - grab.z).abs() < 1e-12, "{g}");
        let v = proxy_point(&ray, grab, view, DVec3::Z, Constraint::Vertical).unwrap();
        assert!(v.truncate() == grab.truncate(), "{v}");
        // The nearest point of the vertical line: moving along it either way gets farther from the ray.
        let dist = |q: DVec3| {
            let w = q - ray.origin;
            (w - ray.dir * w.dot(ray.dir)).length()
        };
        assert!(dist(v) <= dist(v + DVec3::Z * 1e-4) && dist(v) <= dist(v - DVec3::Z * 1e-4));
    }

    #[test]
    fn stats_keep_the_largest_force_and_the_means() {
        let mut s = CouplingStats::default();
        s.add(DVec3::new(-10.0, 0.0, 0.0));
        s.add(DVec3::new(-30.0, 0.0, 0.0));
        s.add(DVec3::new(0.0, 20.0, 0.0));
        assert_eq!(s.active_ticks, 3);
        assert_eq!(s.peak_force_n, [-30.0, 0.0, 0.0]);
        assert!((s.mean_force_n[0] + 40.0 / 3.0).abs() < 1e-12);
        assert!((s.mean_magnitude_n - 20.0).abs() < 1e-12);
    }
}
