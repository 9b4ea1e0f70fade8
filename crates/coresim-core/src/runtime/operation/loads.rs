//! The operation's loads in the loop, per phase, in the tool's current frame (x the tool axis toward
//! the rock or into the container, y and z across it):
//!
//! - percussion-only start: the rotary-percussive tool's blows without its drive — eq. 7's half-sine
//!   pulses Γ (amplitude `impact.amplitude_n`, length 1/(2f)) at its rated blow rate (`rpm` ×
//!   `per_revolution`; a hammer keeps its rate without rotation, an assumption), pushing the arm back
//!   along −x, their tick means exact; no torque;
//! - coring: the rotary-percussive model itself, as [`super::super::ToolSource`] applies it on a rock
//!   (on top of the preload the arm presses through the contact, in proportion to how far it is
//!   pressed on);
//! - break-off: the core's resistance to the tubes' off-axis rotation, −x·torque, and its bending
//!   reaction, −y·bending, ramped in;
//! - retract: the pull-out friction, +x (toward the hole), while the tip is within the hole's depth of
//!   where the retract began;
//! - cap removal: the cap resisting the twist (−x·torque) and the pull (+x·pull) on the tool, their
//!   opposites on the container;
//! - insertion: the shield groove's seating reaction on the sleeve, −x·seating, its opposite on the
//!   container.
//!
//! The container is on the deck, so its loads and the tool's are internal to the rover: the ground
//! sees only their moment's small residue (the tip a few millimetres off the mouth).

use std::f64::consts::PI;

use super::load_ramp;
use super::plan::{Kind, Phase, Plan};
use crate::check::FieldError;
use crate::corer::{Corer, ToolSpec};
use crate::math::DVec3;
use crate::model::{LoadPoint, Model};
use crate::runtime::force_source::ForceSource;
use crate::sim::snapshot::Snapshot;
use crate::sim::{ExternalLoad, Inputs, LoadError};

/// Most blows summed one by one in a tick.
const MAX_BLOWS_PER_TICK: u64 = 1000;

/// Half-sine blows: amplitude N, pulse length s, period s.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Blows {
    amplitude_n: f64,
    pulse_s: f64,
    period_s: f64,
}

impl Blows {
    /// Mean force of the blows over `[t, t + h]` (s, from the first blow at 0), N.
    fn mean(&self, t: f64, h: f64) -> f64 {
        if t + h <= 0.0 {
            return 0.0;
        }
        let d = self.pulse_s;
        let first = ((t - d) / self.period_s).floor().max(0.0) as u64;
        let last = ((t + h) / self.period_s).floor().max(0.0) as u64;
        if last - first > MAX_BLOWS_PER_TICK {
            // Blows far denser than ticks: their mean rate (the half-sine model has lost its meaning).
            return self.amplitude_n * self.pulse_s * 2.0 / PI / self.period_s;
        }
        let mut sum = 0.0;
        for k in first..=last {
            let tk = k as f64 * self.period_s;
            let (u1, u2) = ((t - tk).max(0.0), (t + h - tk).min(d));
            if u2 > u1 {
                sum += self.amplitude_n * d / PI * ((PI * u1 / d).cos() - (PI * u2 / d).cos());
            }
        }
        sum / h
    }
}

/// The operation's force source. Its state (the tool model's, where the retract began) is part of the
/// run's: cloning saves it.
#[derive(Clone, Debug)]
pub struct OperationSource {
    phases: Vec<Phase>,
    corer: Option<Corer>,
    fresh: Option<Corer>,
    blows: Option<Blows>,
    preload_n: f64,
    hole_depth_m: f64,
    /// The container's mouth in the chassis body's frame, m.
    container: DVec3,
    /// The tip where the retract began, m, world.
    retract_from: Option<DVec3>,
}

impl OperationSource {
    pub fn new(plan: &Plan) -> Result<Self, FieldError> {
        let corer = match &plan.tool {
            Some(p) => Some(Corer::new(&ToolSpec::RotaryPercussive(p.clone()))?),
            None => None,
        };
        Ok(Self {
            phases: plan.phases.clone(),
            fresh: corer.clone(),
            corer,
            blows: plan.tool.as_ref().map(|p| Blows {
                amplitude_n: p.impact.amplitude_n,
                pulse_s: 0.5 / p.impact.frequency_hz,
                period_s: p.impact_period_s(),
            }),
            preload_n: plan.preload_n,
            hole_depth_m: plan.hole_depth_m,
            container: plan.container_offset,
            retract_from: None,
        })
    }
}

impl ForceSource for OperationSource {
    fn apply(
        &mut self,
        model: &Model,
        time_s: f64,
        last: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        let Some(phase) = self
            .phases
            .iter()
            .find(|p| p.start_s <= time_s && time_s < p.end_s)
        else {
            return Ok(());
        };
        let r = last.body_poses[model.layout.tool_body].rotation;
        let (x, y) = (r * DVec3::X, r * DVec3::Y);
        let z = r * DVec3::Z;
        let at_tip = |force, torque| ExternalLoad {
            point: LoadPoint::ToolTip,
            force,
            torque,
        };
        let pressed = (last.rock.normal_n / self.preload_n.max(f64::MIN_POSITIVE)).min(1.0);
        let ramp = load_ramp(phase, time_s);
        match phase.kind {
            Kind::PercussionStart { .. } if last.rock.in_contact => {
                if let Some(b) = &self.blows {
                    let g = b.mean(time_s - phase.start_s, model.dt_s);
                    inputs.push(at_tip(-x * (g * pressed), DVec3::ZERO))?;
                }
            }
            Kind::Core { .. } if last.rock.in_contact => {
                if let Some(corer) = &mut self.corer {
                    let load = corer.advance(model.dt_s);
                    if !load.is_finite() {
                        return Err(LoadError::Tool {
                            tool: corer.kind().scenario_name(),
                            time_s,
                            axial_n: load.axial_force_n,
                            torque_nm: load.torque_nm,
                        });
                    }
                    let axial = load.axial_force_n - self.preload_n;
                    let lateral = y * load.lateral_force_n[0] + z * load.lateral_force_n[1];
                    inputs.push(at_tip(
                        (-x * axial + lateral) * pressed,
                        -x * (load.torque_nm * pressed),
                    ))?;
                }
            }
            Kind::BreakOff {
                torque_nm,
                bending_n,
            } => inputs.push(at_tip(-y * (bending_n * ramp), -x * (torque_nm * ramp)))?,
            Kind::Retract { friction_n, .. } => {
                let from = *self.retract_from.get_or_insert(last.tool_tip);
                if (from - last.tool_tip).dot(x) < self.hole_depth_m {
                    inputs.push(at_tip(x * friction_n, DVec3::ZERO))?;
                }
            }
            Kind::CapRemoval { torque_nm, pull_n } => {
                self.internal(inputs, x * (pull_n * ramp), -x * (torque_nm * ramp))?
            }
            Kind::Insert { seating_n } => {
                self.internal(inputs, -x * (seating_n * ramp), DVec3::ZERO)?
            }
            _ => {}
        }
        Ok(())
    }

    fn reset(&mut self) {
        self.corer.clone_from(&self.fresh);
        self.retract_from = None;
    }
}

impl OperationSource {
    /// `force` and `torque` (N, N·m, world) on the tool at its tip, their opposites on the container.
    fn internal(&self, inputs: &mut Inputs, force: DVec3, torque: DVec3) -> Result<(), LoadError> {
        inputs.push(ExternalLoad {
            point: LoadPoint::ToolTip,
            force,
            torque,
        })?;
        inputs.push(ExternalLoad {
            point: LoadPoint::Body {
                body: crate::model::layout::CHASSIS,
                offset_m: self.container,
            },
            force: -force,
            torque: -torque,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blows_mean_to_their_impulse() {
        let b = Blows {
            amplitude_n: 200.0,
            pulse_s: 1e-4,
            period_s: 0.025,
        };
        // One blow's impulse, a0·d·2/π, spread over its period, whatever the tick.
        let impulse = 200.0 * 1e-4 * 2.0 / PI;
        for h in [1e-3_f64, 5e-5] {
            let n = (0.25 / h).round() as usize;
            let total: f64 = (0..n).map(|i| b.mean(i as f64 * h, h) * h).sum();
            assert!((total - 10.0 * impulse).abs() < 1e-9 * impulse, "{total}");
        }
    }
}
