//! The run's events, in one vocabulary for the console, the summary JSON and the README:
//!
//! - **first break-away**: the first tick at which any wheel contact leaves stick (partial slip: a lightly
//!   loaded wheel may break away well below the rover's slip limit and stick again);
//! - **slip**: the first tick at which a wheel's accumulated sliding exceeds the model's slip threshold
//!   (`slip_threshold_m`, default 5 mm): the rover has moved;
//! - **tip**: the first tick at which a wheel leaves the ground (the rover starting to tip over).
//!
//! Each records the wheel and the sum of the external forces applied at that tick.

use crate::math::DVec3;

/// When an event happened, at which wheel, and under what applied force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    /// Tick at which it happened; time is `tick / rate`.
    pub tick: u64,
    /// Wheel index (`layout::WHEEL_NAMES` order).
    pub wheel: usize,
    /// Sum of the external forces applied at that tick, N, world.
    pub applied_force_n: DVec3,
}

/// Which limit a joint met.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    /// Its stop (`sim::stage::limits`).
    Stop,
    /// Its rate limit.
    Rate,
    /// Its actuator's torque limit (the controller's command was clamped).
    Torque,
}

impl LimitKind {
    /// For messages: "stop", "rate limit", "torque limit".
    pub fn name(self) -> &'static str {
        match self {
            LimitKind::Stop => "stop",
            LimitKind::Rate => "rate limit",
            LimitKind::Torque => "torque limit",
        }
    }
}

/// A joint reaching a stop, its rate limit or its torque limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitEvent {
    pub tick: u64,
    /// Joint coordinate index (`layout::JOINT_NAMES` order).
    pub joint: usize,
    pub kind: LimitKind,
}

/// The first occurrence of each event kind, if any.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Events {
    pub breakaway: Option<Event>,
    pub slip: Option<Event>,
    pub tip: Option<Event>,
    /// First tick a joint met a stop, a rate limit or an actuator torque limit (`sim::stage::limits`).
    pub limit: Option<LimitEvent>,
    /// First tick a point of the arm touched the ground (`sim::stage::arm_ground`).
    pub arm_ground: Option<u64>,
}

impl Events {
    /// Whether the rover failed to hold: it slipped or tipped.
    pub fn failed(&self) -> bool {
        self.slip.is_some() || self.tip.is_some()
    }
}
