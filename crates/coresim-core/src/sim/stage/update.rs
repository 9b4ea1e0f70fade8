//! Update: the contact forces at `v⁺`, each contact's friction state, the run's events; then the
//! positions advance with `v⁺` (semi-implicit Euler).

use super::contacts::wheel_law;
use super::wheel_drive::{self, DrivenContact, WheelSpin};
use crate::math::{DQuat, DVec3};
use crate::model::Model;
use crate::sim::State;
use crate::sim::events::Event;
use crate::sim::snapshot::WheelContact;

/// Resolves the coupling springs' and each wheel's contact force at `v⁺`, advances the friction states
/// and records the first break-away, slip and tip.
pub fn update(model: &Model, state: &mut State) {
    super::resolve_springs(state);
    let (law, dt) = (wheel_law(model), model.dt_s);
    let sc = &state.scratch;
    let v_new = &sc.rhs;
    let applied = state.snapshot.applied_force_sum();
    let event = |wheel| Event {
        tick: state.tick,
        wheel,
        applied_force_n: applied,
    };
    let events = &mut state.events;
    for w in 0..model.wheels.len() {
        let Some(work) = &sc.wheels[w] else {
            state.snapshot.wheels[w] = WheelContact::default();
            events.tip = events.tip.or(Some(event(w)));
            continue;
        };
        let fr = &mut state.friction[w];
        let (r, spin) = match &model.drive {
            Some(drive) if drive.driven[w] => {
                let wheel = &model.wheels[w];
                let axle = sc.kin.pose[wheel.dyn_body].rotation * wheel.axle;
                let at = DrivenContact::new(work, axle, wheel.radius_m);
                let spin = &mut state.spin[w];
                let (mut r, f_t) = law.resolve_driven(work, fr, v_new, dt, spin.rim_velocity);
                r.force += wheel_drive::advance(drive, spin, &at, &law, fr, f_t, dt);
                (r, *spin)
            }
            _ => (law.resolve(work, fr, v_new, dt), WheelSpin::default()),
        };
        state.snapshot.wheels[w] = WheelContact {
            in_contact: true,
            point: work.touch.point,
            normal: work.touch.normal,
            force: r.force,
            normal_n: r.normal_n,
            velocity: r.velocity,
            slip_velocity: r.slip_velocity,
            slipping: fr.sliding,
            traction_limit_n: work.limits.static_n,
            drive_angle_rad: spin.angle_rad,
            drive_torque_nm: spin.torque_nm,
        };
        if fr.sliding {
            events.breakaway = events.breakaway.or(Some(event(w)));
        }
        if fr.slid_m > model.slip_threshold_m {
            events.slip = events.slip.or(Some(event(w)));
        }
    }
}

/// Advances the chassis pose and the joint coordinates with `v⁺` over one tick, and takes `v⁺` as the
/// new velocity.
pub fn integrate(model: &Model, state: &mut State) {
    let dt = model.dt_s;
    let v = state.scratch.rhs;
    state.base.position += DVec3::new(v[0], v[1], v[2]) * dt;
    let w = DVec3::new(v[3], v[4], v[5]);
    state.base.rotation = (DQuat::from_scaled_axis(w * dt) * state.base.rotation).normalize();
    for (k, q) in state.q.iter_mut().enumerate().take(model.tree.dofs) {
        *q += dt * v[6 + k];
    }
    state.v = v;
    state.tick += 1;
}
