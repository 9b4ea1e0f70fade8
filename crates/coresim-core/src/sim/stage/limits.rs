//! Mechanism limits: each joint past its stop meets a unilateral spring–damper, `k·(stop − q) − c·q̇`,
//! and each arm joint past its rate limit a viscous brake, `−c·(q̇ − limit)`; both implicit (on the
//! left of the solve, the spring linearised as `q⁺ = q + h·q̇⁺`), so a stop does not chatter at 1 kHz.

use crate::model::Model;
use crate::sim::State;
use crate::sim::events::{LimitEvent, LimitKind};

/// Adds every engaged stop and rate brake to the system and records the first engagement, or the
/// first actuator torque saturation the controller reported this tick.
pub fn limits(model: &Model, state: &mut State) {
    let lim = &model.limits;
    let (k, c, h) = (
        lim.stiffness_nm_per_rad,
        lim.damping_nms_per_rad,
        model.dt_s,
    );
    let sc = &mut state.scratch;
    for j in 0..model.tree.dofs {
        let col = 6 + j;
        let (lo, hi) = lim.range_rad[j];
        let q = state.q[j];
        let past = if q < lo {
            lo - q
        } else if q > hi {
            hi - q
        } else {
            0.0
        };
        let stop = past != 0.0;
        if stop {
            sc.force[col] += k * past;
            sc.system[col][col] += h * (c + h * k);
        }
        let rate = state.v[col];
        let rate_limited = rate.abs() > lim.rate_radps[j];
        if rate_limited {
            sc.force[col] += c * lim.rate_radps[j] * rate.signum();
            sc.system[col][col] += h * c;
        }
        state.snapshot.at_stop[j] = stop;
        state.snapshot.rate_limited[j] = rate_limited;
        if stop || rate_limited {
            let kind = if stop {
                LimitKind::Stop
            } else {
                LimitKind::Rate
            };
            state.events.limit = state.events.limit.or(Some(LimitEvent {
                tick: state.tick,
                joint: j,
                kind,
            }));
        }
    }
    let arm = model.layout.arm;
    if let Some(j) = arm.joints().find(|&j| sc.actuation.saturated[j]) {
        state.events.limit = state.events.limit.or(Some(LimitEvent {
            tick: state.tick,
            joint: arm.dof(j),
            kind: LimitKind::Torque,
        }));
    }
}
