//! A scheduled target for the operational-space controller: the sampling operation's arm motion as
//! segments, each moving the tool tip and axis from one pose to another on a minimum-jerk profile
//! (Flash & Hogan 1985: `s = 10τ³ − 15τ⁴ + 6τ⁵`, zero velocity and acceleration at both ends), then
//! holding the end until the next segment starts. A segment is held either in the world (the rock's
//! frame: slip accommodation while in the hole) or in the chassis frame (the deck: the container), and
//! says whether the tool axis is force-controlled (pressing the rock) or position-controlled.
//! Looking a segment up reads a short list; nothing allocates.

use super::osc::ForceTask;
use crate::math::{DVec3, Pose};

/// Where a segment's poses are held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// Fixed in the world, m.
    World,
    /// Fixed in the chassis (the tree's root) frame, m.
    Chassis,
}

/// One move of the tool: from `from` to `to` over `[start_s, end_s]`, then held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// When the move starts, s.
    pub start_s: f64,
    /// When it ends, s (≥ `start_s`; equal: a step to `to`).
    pub end_s: f64,
    /// Tip at the start, m, and axis (unit), in `frame`.
    pub from: (DVec3, DVec3),
    /// Tip at the end, m, and axis (unit), in `frame`.
    pub to: (DVec3, DVec3),
    pub frame: Frame,
    /// Force control along the axis while this segment is current; `None`: position control.
    pub force: Option<ForceTask>,
}

/// The tool's goal at an instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Goal {
    /// Tip target, m, world.
    pub tip: DVec3,
    /// Axis target, unit, world.
    pub axis: DVec3,
    /// Tip target velocity relative to the segment's frame, m/s, world axes.
    pub velocity: DVec3,
    /// Whether the target is held in the world (the chassis-carried motion is then an error).
    pub world: bool,
    pub force: Option<ForceTask>,
}

/// A named span of the schedule (an operation's phase), for records and frames.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Label {
    pub name: &'static str,
    /// s.
    pub start_s: f64,
    /// s.
    pub end_s: f64,
}

/// The schedule: segments in time order (the first holds its `from` before it starts).
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    pub segments: Vec<Segment>,
    pub labels: Vec<Label>,
}

/// Minimum-jerk position and rate of progress at `tau` ∈ [0, 1] (clamped): (s, ds/dτ).
pub fn min_jerk(tau: f64) -> (f64, f64) {
    let t = tau.clamp(0.0, 1.0);
    let (t2, t3) = (t * t, t * t * t);
    (
        t3 * (10.0 - 15.0 * t + 6.0 * t2),
        30.0 * t2 * (1.0 - 2.0 * t + t2),
    )
}

impl Path {
    /// The label going on at `t_s` (s), if any.
    pub fn label_at(&self, t_s: f64) -> Option<&'static str> {
        self.labels
            .iter()
            .find(|l| l.start_s <= t_s && t_s < l.end_s)
            .map(|l| l.name)
    }

    /// The goal at `t_s` with the chassis at `base`.
    pub fn goal(&self, base: &Pose, t_s: f64) -> Goal {
        let seg = self
            .segments
            .iter()
            .rev()
            .find(|s| s.start_s <= t_s)
            .or(self.segments.first())
            .expect("a path has a segment");
        let span = seg.end_s - seg.start_s;
        let (s, rate) = if span > 0.0 {
            let (s, ds) = min_jerk((t_s - seg.start_s) / span);
            (s, ds / span)
        } else {
            (if t_s >= seg.start_s { 1.0 } else { 0.0 }, 0.0)
        };
        let (p0, a0) = seg.from;
        let (p1, a1) = seg.to;
        let tip = p0 + (p1 - p0) * s;
        let axis = (a0 + (a1 - a0) * s).try_normalize().unwrap_or(a1);
        let velocity = (p1 - p0) * rate;
        match seg.frame {
            Frame::World => Goal {
                tip,
                axis,
                velocity,
                world: true,
                force: seg.force,
            },
            Frame::Chassis => Goal {
                tip: base.transform_point(tip),
                axis: base.rotation * axis,
                velocity: base.rotation * velocity,
                world: false,
                force: seg.force,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_jerk_starts_and_ends_at_rest() {
        assert_eq!(min_jerk(0.0), (0.0, 0.0));
        assert_eq!(min_jerk(1.0), (1.0, 0.0));
        assert!((min_jerk(0.5).0 - 0.5).abs() < 1e-12);
        // Its rate integrates to its position.
        let n = 10_000;
        let area: f64 = (0..n)
            .map(|i| min_jerk((i as f64 + 0.5) / n as f64).1)
            .sum::<f64>()
            / n as f64;
        assert!((area - 1.0).abs() < 1e-6);
    }
}
