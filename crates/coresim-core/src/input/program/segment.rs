//! Compiled timelines: validated segments in time order, evaluated without allocating.

use crate::math::DVec3;
use std::f64::consts::TAU;

/// What a segment does over its span, in compiled form (SI, radians, precomputed constants).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Shape {
    /// A constant (N or N·m): `Step`, and `Hold` with the previous segment's end value.
    Constant(DVec3),
    /// `from + delta·(τ/duration)`.
    Ramp { from: DVec3, delta: DVec3 },
    /// `offset + amplitude·sin(ω·τ + phase)`, ω rad/s, phase rad.
    Sine {
        offset: DVec3,
        amplitude: DVec3,
        omega: f64,
        phase: f64,
    },
    /// `offset + amplitude·sin(2π(f0·τ + rate·τ²/2) + phase)`; f0 Hz, rate Hz/s, phase rad.
    Chirp {
        offset: DVec3,
        amplitude: DVec3,
        f0_hz: f64,
        rate_hz_per_s: f64,
        phase: f64,
    },
    /// `value` on ticks `first_tick .. first_tick + ticks` of length `tick_s` (s); a tick is the
    /// one whose start is nearest the time asked for.
    Impulse {
        value: DVec3,
        first_tick: i64,
        ticks: i64,
        tick_s: f64,
    },
}

/// One segment: active while `0 ≤ t − start_s < duration_s` (a `joined` segment, whose start is the
/// previous segment's end, skips the lower test so no rounding gap can open at the seam).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Segment {
    /// s.
    pub start_s: f64,
    /// s; infinite for an open end.
    pub duration_s: f64,
    pub joined: bool,
    pub shape: Shape,
}

impl Segment {
    /// Value `tau_s` (s) after the segment's start (inside the segment).
    fn value(&self, tau_s: f64) -> DVec3 {
        match self.shape {
            Shape::Constant(v) => v,
            Shape::Ramp { from, delta } => {
                from + delta * crate::math::ramp(tau_s, 0.0, self.duration_s)
            }
            Shape::Sine {
                offset,
                amplitude,
                omega,
                phase,
            } => offset + amplitude * (omega * tau_s + phase).sin(),
            Shape::Chirp {
                offset,
                amplitude,
                f0_hz,
                rate_hz_per_s,
                phase,
            } => {
                let cycles = f0_hz * tau_s + 0.5 * rate_hz_per_s * tau_s * tau_s;
                offset + amplitude * (TAU * cycles + phase).sin()
            }
            Shape::Impulse { value, .. } => value,
        }
    }

    /// The value just before the segment's end (what a following `Hold` holds): an impulse ends at
    /// zero.
    pub fn end_value(&self) -> DVec3 {
        match self.shape {
            Shape::Impulse { .. } => DVec3::ZERO,
            _ => self.value(self.duration_s),
        }
    }

    /// Where `t_s` falls against this segment.
    fn locate(&self, t_s: f64) -> Place {
        if let Shape::Impulse {
            value,
            first_tick,
            ticks,
            tick_s,
        } = self.shape
        {
            let k = (t_s / tick_s).round() as i64;
            return if k < first_tick {
                Place::Before
            } else if k < first_tick + ticks {
                Place::In(value)
            } else {
                Place::After
            };
        }
        let tau = t_s - self.start_s;
        if !self.joined && tau < 0.0 {
            Place::Before
        } else if tau >= self.duration_s {
            Place::After
        } else {
            Place::In(self.value(tau.max(0.0)))
        }
    }
}

/// The segments of a `RampHold` (the scenario's `push`, `--push`): from `start_s` (s) a ramp from
/// zero to `to` over `ramp_s` (s), then `to` held to the end of the run, joined at the seam so no
/// rounding gap opens there; `ramp_s ≤ 0` is a step to `to`.
pub fn ramp_hold(start_s: f64, ramp_s: f64, to: DVec3) -> Vec<Segment> {
    let held = Shape::Constant(to);
    if ramp_s <= 0.0 {
        return vec![Segment {
            start_s,
            duration_s: f64::INFINITY,
            joined: false,
            shape: held,
        }];
    }
    vec![
        Segment {
            start_s,
            duration_s: ramp_s,
            joined: false,
            shape: Shape::Ramp {
                from: DVec3::ZERO,
                delta: to,
            },
        },
        Segment {
            start_s: start_s + ramp_s,
            duration_s: f64::INFINITY,
            joined: true,
            shape: held,
        },
    ]
}

enum Place {
    Before,
    In(DVec3),
    After,
}

/// A channel (force or torque) as segments in time order; zero outside them.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Timeline {
    pub segments: Vec<Segment>,
}

impl Timeline {
    /// The value at `t_s` (s). Allocation-free; a linear scan (timelines are short).
    pub fn value_at(&self, t_s: f64) -> DVec3 {
        for segment in &self.segments {
            match segment.locate(t_s) {
                Place::Before => return DVec3::ZERO,
                Place::In(v) => return v,
                Place::After => {}
            }
        }
        DVec3::ZERO
    }

    /// First start and last end, s (end infinite when open); `None` when empty.
    pub fn span_s(&self) -> Option<(f64, f64)> {
        let first = self.segments.first()?;
        let last = self.segments.last()?;
        Some((first.start_s, last.start_s + last.duration_s))
    }
}
