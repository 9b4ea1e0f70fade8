//! A haptic device on the rover: each tick the device's handle drives the virtual coupling's proxy, the
//! coupling's spring acts on the rover (implicitly, `sim::Spring`), and the force the step applied comes
//! back, scaled and limited, as the force the device renders. The device is a scripted trajectory or
//! the UDP link (wire format v1: the reply datagram carries the force, the coupled point and the ground
//! reaction).

use std::sync::{Arc, Mutex};
use std::time::Instant;

use serde::Serialize;

use super::force_source::ForceSource;
use super::program_source::{point_at, resolve};
use crate::input::coupling::{CouplingTerms, DeviceFeedback, VirtualCoupling};
use crate::input::device::{DeviceState, HapticDevice, ScriptedDevice};
use crate::input::program::LoadPoint;
use crate::input::udp::{LinkCounters, UdpLink};
use crate::input::wire::{
    FEEDBACK_ACTIVE, FEEDBACK_SATURATED, FEEDBACK_SLIPPING, FeedbackDatagram,
};
use crate::math::DVec3;
use crate::model::Model;
use crate::sim::snapshot::Snapshot;
use crate::sim::{Inputs, LoadError};

/// Where the device's motion comes from.
pub enum Device {
    /// A recorded or designed hand motion (RON trajectory).
    Scripted(ScriptedDevice),
    /// A device driver on the other end of a UDP socket.
    Udp(Box<UdpLink>),
}

/// What the device did in a run: the summary's `device` object.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct DeviceReport {
    /// Ticks the coupling rendered force (engaged, homed, link alive).
    pub coupled_ticks: u64,
    /// Largest force the coupling applied to the rover, N.
    pub peak_rover_force_n: f64,
    /// Largest force sent to the device, N (within its limit).
    pub peak_device_force_n: f64,
    /// The force sent to the device at its peak rover force, N, device frame.
    pub device_force_at_peak_n: [f64; 3],
    /// The rover force at that moment, N, world.
    pub rover_force_at_peak_n: [f64; 3],
    /// Ticks whose device force was clipped to the device's limit.
    pub saturated_ticks: u64,
    /// Ticks whose coupling push on the rover was clipped to [`MAX_COUPLING_N_PER_KG`] times the
    /// rover's mass (a device reporting a far-off handle cannot fling the rover). The clip holds at the
    /// tick's start; the implicit step adds what the point moves within the tick (≈ 10 % in a 5 m
    /// stretch of Rocky 8's tool tip).
    pub rover_clipped_ticks: u64,
    /// The UDP link's datagram counts (null for a scripted device).
    pub link: Option<LinkCounters>,
}

/// Largest force the coupling pushes the rover with, per kg of rover, N/kg: 10 N/kg is about the
/// rover's Earth weight (Rocky 8: 620 N, 2.7× its Mars weight), far past what wheels hold, short of
/// what flings it.
pub const MAX_COUPLING_N_PER_KG: f64 = 10.0;

/// The device, its coupling and the rover point it pulls, as a force source.
pub struct DeviceSource {
    device: Device,
    coupling: VirtualCoupling,
    point: LoadPoint,
    /// The UDP link's clock.
    clock: Instant,
    /// Sequence of the device datagram the coupling last applied.
    sequence: Option<u64>,
    /// Whether last tick's spring was on (its force is `spring_forces[0]` of the last snapshot).
    coupled: bool,
    local: DeviceReport,
    /// Where the report is read after the run (written without blocking: skipped if busy).
    shared: Arc<Mutex<DeviceReport>>,
}

impl DeviceSource {
    /// The source and the handle its report is read from after the run.
    pub fn new(
        device: Device,
        coupling: VirtualCoupling,
        point: LoadPoint,
    ) -> (Self, Arc<Mutex<DeviceReport>>) {
        let shared = Arc::new(Mutex::new(DeviceReport::default()));
        let source = Self {
            device,
            coupling,
            point,
            clock: Instant::now(),
            sequence: None,
            coupled: false,
            local: DeviceReport::default(),
            shared: shared.clone(),
        };
        (source, shared)
    }

    /// Renders last tick's reaction on the device (and answers a UDP device).
    fn feed_back(&mut self, last: &Snapshot, point_m: DVec3) {
        let rover = if self.coupled {
            last.spring_forces[0]
        } else {
            DVec3::ZERO
        };
        let feedback: DeviceFeedback = self.coupling.feedback(rover);
        let r = &mut self.local;
        r.saturated_ticks += u64::from(feedback.saturated);
        r.peak_device_force_n = r.peak_device_force_n.max(feedback.force_n.length());
        if rover.length() > r.peak_rover_force_n {
            r.peak_rover_force_n = rover.length();
            r.device_force_at_peak_n = feedback.force_n.to_array();
            r.rover_force_at_peak_n = rover.to_array();
        }
        match &mut self.device {
            Device::Scripted(d) => d.render(feedback.force_n),
            Device::Udp(link) => {
                let mut flags = 0;
                flags |= if self.coupled { FEEDBACK_ACTIVE } else { 0 };
                flags |= if feedback.saturated {
                    FEEDBACK_SATURATED
                } else {
                    0
                };
                flags |= if last.wheels.iter().any(|w| w.slipping) {
                    FEEDBACK_SLIPPING
                } else {
                    0
                };
                link.reply(&FeedbackDatagram {
                    flags,
                    sequence: self.sequence.unwrap_or(0),
                    tick: last.tick,
                    force_n: feedback.force_n,
                    point_m,
                    ground_reaction_n: last.grf_sum(),
                });
                r.link = Some(link.counters());
            }
        }
        if let Ok(mut shared) = self.shared.try_lock() {
            *shared = self.local;
        }
    }

    /// The device's state now; `None` while a UDP device has not spoken yet.
    fn read(&mut self, time_s: f64) -> Option<DeviceState> {
        match &mut self.device {
            Device::Scripted(d) => Some(d.state(time_s)),
            Device::Udp(link) => {
                let status = link.poll(self.clock.elapsed().as_secs_f64());
                self.coupling.set_gain(status.gain);
                self.sequence = status.sequence;
                status.device
            }
        }
    }
}

impl ForceSource for DeviceSource {
    fn apply(
        &mut self,
        model: &Model,
        time_s: f64,
        last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        let (point, _) = resolve(model, last, self.point);
        let point_m = point_at(model, last, point);
        self.feed_back(last, point_m);
        let terms = match self.read(time_s) {
            Some(state) => self.coupling.update(time_s, &state, point_m),
            None => CouplingTerms::INACTIVE,
        };
        let (terms, clipped) = terms.clipped_to(MAX_COUPLING_N_PER_KG * model.mass_kg(), point_m);
        self.local.rover_clipped_ticks += u64::from(clipped);
        self.coupled = terms.stiffness_n_per_m > 0.0 || terms.damping_ns_per_m > 0.0;
        if !self.coupled {
            return Ok(());
        }
        self.local.coupled_ticks += 1;
        inputs.add_spring(terms.spring(point))
    }
}
