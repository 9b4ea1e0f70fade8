//! The arm against the ground: each of the arm's ground-check points (`model::arm_ground`) in the
//! terrain or a rock meets a frictionless spring–damper along the local outward normal with the wheels'
//! contact stiffness and damping, implicit as theirs are (`h·(c + h·k)` on the left).

use crate::dynamics::BodyJacobian;
use crate::model::Model;
use crate::model::arm_ground::touch;
use crate::sim::State;

/// Adds each arm point in the ground to the system; records the deepest and the first tick.
pub fn arm_ground(model: &Model, state: &mut State) {
    let (k, c, h) = (
        model.contact.stiffness_n_per_m,
        model.contact.damping_ns_per_m,
        model.dt_s,
    );
    let cored = model.rock.as_ref().and_then(|r| r.terrain_index());
    let sc = &mut state.scratch;
    let mut deepest = 0.0_f64;
    for p in &model.arm_points {
        let x = sc.kin.pose[p.dyn_body].transform_point(p.local);
        let Some((d, n)) = touch(&model.terrain, p, x, cored) else {
            continue;
        };
        deepest = deepest.max(d);
        let jac = BodyJacobian::at(&model.tree, &sc.kin, p.dyn_body, x);
        jac.add_wrench(n * (k * d), crate::math::DVec3::ZERO, &mut sc.force);
        jac.add_directional(n, h * (c + h * k), &mut sc.system);
    }
    state.snapshot.arm_in_ground_m = deepest;
    if deepest > 0.0 {
        state.events.arm_ground = state.events.arm_ground.or(Some(state.tick));
    }
}
