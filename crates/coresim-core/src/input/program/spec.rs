//! What a force-program file says (RON, every struct `deny_unknown_fields`). Forces in N, torques
//! in N·m, times in s, frequencies in Hz, phases in degrees (angles in files are degrees, as in
//! scenarios).

use serde::Deserialize;

/// A force program: any number of loads acting at once. File form:
/// `Program(loads: [Load(point: ToolTip, force: [Ramp(start_s: 0.5, end_s: 5.5, to: (-130, 0, 0))])])`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(rename = "Program", deny_unknown_fields)]
pub struct ProgramSpec {
    /// The loads, each with its own point, frame and timelines.
    pub loads: Vec<LoadSpec>,
}

/// One load: a force and a torque at one point, each a timeline of segments.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(rename = "Load", deny_unknown_fields)]
pub struct LoadSpec {
    /// A name for reports (the `inject` timeline); empty: `load N`.
    #[serde(default)]
    pub name: String,
    /// Where the load acts.
    pub point: LoadPointSpec,
    /// The frame its force and torque vectors are written in. Default: world.
    #[serde(default)]
    pub frame: Frame,
    /// Force timeline, N; segments in time order, none overlapping. Empty: no force.
    #[serde(default)]
    pub force: Vec<SegmentSpec>,
    /// Torque timeline, N·m; same rules. Empty: no torque.
    #[serde(default)]
    pub torque: Vec<SegmentSpec>,
}

impl LoadSpec {
    /// The load `name` of one [`SegmentSpec::RampHold`] force at `point`: zero before `start_s` (s), a
    /// ramp from zero to `force_n` (N, world) over `ramp_s` (s; 0: a step), then held. The scenario's
    /// `push` and each `--push` are this.
    pub fn ramp_hold(
        name: String,
        point: LoadPointSpec,
        force_n: [f64; 3],
        start_s: f64,
        ramp_s: f64,
    ) -> Self {
        Self {
            name,
            point,
            frame: Frame::World,
            force: vec![SegmentSpec::RampHold {
                start_s,
                ramp_s,
                to: force_n,
            }],
            torque: Vec::new(),
        }
    }
}

/// Where a load acts: a named site (tool tip, chassis, a wheel's centre, a point of a body) or a
/// wheel's contact patch, which moves over the wheel as it rolls.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub enum LoadPointSpec {
    /// The tip of the coring tool.
    ToolTip,
    /// The chassis centre of mass.
    Chassis,
    /// A wheel's contact patch, by wheel name (`lf`, `lm`, `lr`, `rf`, `rm`, `rr`): where it
    /// touches the ground at the start of each tick (in the air, the point straight below its
    /// centre).
    ContactPatch(String),
    /// A wheel's centre (the origin of its body), by wheel name.
    WheelCentre(String),
    /// A point fixed to a named body, at `offset_m` (m) in that body's frame from its origin.
    Body { name: String, offset_m: [f64; 3] },
    /// Refused with what to write instead: it meant the contact patch in programs and couplings
    /// and the wheel's centre in the scenario's `push`; write `ContactPatch` or `WheelCentre`.
    Wheel(String),
}

/// The frame a load's vectors are written in.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
pub enum Frame {
    /// World axes (fixed while the rover moves).
    #[default]
    World,
    /// The axes of the body the point is fixed to (tool for `ToolTip`, chassis, the wheel for
    /// `ContactPatch` and `WheelCentre`, the named body for `Body`): the load turns with it.
    Body,
}

fn open_end() -> f64 {
    f64::INFINITY
}

/// One piece of a timeline, active on `[start_s, end_s)` (closed at the start, open at the end). An
/// omitted `end_s` means "until the run ends" (only the last segment may be open). Outside every
/// segment the channel is zero. `τ = t − start_s` below.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub enum SegmentSpec {
    /// Holds the value the previous segment of this timeline ended on (its limit at its end), e.g.
    /// the top of a ramp. Needs a previous segment.
    Hold {
        start_s: f64,
        #[serde(default = "open_end")]
        end_s: f64,
    },
    /// Jumps to `value` (N or N·m) and stays there.
    Step {
        start_s: f64,
        #[serde(default = "open_end")]
        end_s: f64,
        value: [f64; 3],
    },
    /// Linear from `from` (default zero) at `start_s` to `to` at `end_s` (N or N·m). Needs an end.
    Ramp {
        start_s: f64,
        end_s: f64,
        #[serde(default)]
        from: [f64; 3],
        to: [f64; 3],
    },
    /// Zero before `start_s`, then linear from zero to `to` (N or N·m) over `ramp_s` (s; 0, the
    /// default: a step), then `to` held until the run ends (so it is a timeline's last segment).
    /// The scenario's `push` and the command line's `--push` are one load of it.
    RampHold {
        start_s: f64,
        #[serde(default)]
        ramp_s: f64,
        to: [f64; 3],
    },
    /// `offset + amplitude·sin(2π·frequency_hz·τ + phase)`; `amplitude` is a vector (direction and
    /// size).
    Sine {
        start_s: f64,
        #[serde(default = "open_end")]
        end_s: f64,
        amplitude: [f64; 3],
        frequency_hz: f64,
        #[serde(default)]
        phase_deg: f64,
        #[serde(default)]
        offset: [f64; 3],
    },
    /// A rectangular pulse of `area` (N·s or N·m·s) lasting `width_s`, on the tick grid: it
    /// occupies the first tick at or after `start_s` and `round(width_s / tick)` ticks in all (at
    /// least one), at height `area / (ticks · tick)`, so the ticks sampled deliver exactly `area`.
    /// It ends after them.
    Impulse {
        start_s: f64,
        width_s: f64,
        area: [f64; 3],
    },
    /// Linear chirp from `f0_hz` at `start_s` to `f1_hz` at `end_s`, T = end − start:
    /// `offset + amplitude·sin(2π(f0·τ + (f1 − f0)·τ²/(2T)) + phase)`. Needs an end.
    Chirp {
        start_s: f64,
        end_s: f64,
        amplitude: [f64; 3],
        f0_hz: f64,
        f1_hz: f64,
        #[serde(default)]
        phase_deg: f64,
        #[serde(default)]
        offset: [f64; 3],
    },
}
