//! Contacts: each wheel's terrain query, its normal spring–damper and its friction, the stiff parts
//! implicit.

use crate::contact::{FrictionLimits, TangentialLaw, wheel_touch};
use crate::dynamics::BodyJacobian;
use crate::math::DVec3;
use crate::model::Model;
use crate::model::layout::WHEEL_COUNT;
use crate::sim::state::WheelWork;
use crate::sim::{Divergence, State};

/// What stops a run whose wheel reaches the terrain's edge, per wheel.
const OFF_EDGE: [&str; WHEEL_COUNT] = [
    "wheel lf reached the terrain's edge; its distance from the world origin (m)",
    "wheel lm reached the terrain's edge; its distance from the world origin (m)",
    "wheel lr reached the terrain's edge; its distance from the world origin (m)",
    "wheel rf reached the terrain's edge; its distance from the world origin (m)",
    "wheel rm reached the terrain's edge; its distance from the world origin (m)",
    "wheel rr reached the terrain's edge; its distance from the world origin (m)",
];

/// The friction law's parameters from the model.
pub fn tangential_law(model: &Model) -> TangentialLaw {
    TangentialLaw {
        grip_n_per_m: model.friction.grip_n_per_m,
        grip_damping_ns_per_m: model.friction.grip_damping_ns_per_m,
        viscous_ns_per_m: model.friction.viscous_ns_per_m,
    }
}

/// Queries the terrain under every wheel and adds each touching wheel's contact to the system: the
/// normal spring `k·depth` and the friction's explicit force on the right, `h·(c + h·k)` along the normal
/// and the tangents on the left. A wheel off the ground loses its stick state. A wheel whose footprint
/// leaves a heightfield stops the run (rather than let the rover fall off the world).
pub fn contacts(model: &Model, state: &mut State) -> Result<(), Divergence> {
    let law = tangential_law(model);
    let (kn, cn) = (
        model.contact.stiffness_n_per_m,
        model.contact.damping_ns_per_m,
    );
    let dt = model.dt_s;
    let sc = &mut state.scratch;
    for (w, wheel) in model.wheels.iter().enumerate() {
        let pose = sc.kin.pose[wheel.dyn_body];
        let center = pose.transform_point(wheel.center);
        if !model.terrain.holds(center.truncate(), wheel.radius_m) {
            return Err(Divergence {
                tick: state.tick,
                time_s: state.tick as f64 * dt,
                what: OFF_EDGE[w],
                value: center.truncate().length(),
                hint: "the rover was driven or pushed to the edge of the heightfield; the run stops \
                       here rather than let it fall off: enlarge the grid or start further inside",
            });
        }
        let touch = wheel_touch(
            &model.terrain,
            center,
            pose.rotation * wheel.axle,
            wheel.radius_m,
        );
        let Some(touch) = touch else {
            sc.wheels[w] = None;
            let fr = &mut state.friction[w];
            (fr.deflection, fr.sliding) = (DVec3::ZERO, false);
            continue;
        };
        let n = touch.normal;
        let jac = BodyJacobian::at(&model.tree, &sc.kin, wheel.dyn_body, touch.point);
        let normal_now = (kn * touch.depth_m - cn * n.dot(jac.velocity(&state.v))).max(0.0);
        let (static_n, sliding_n) = model
            .traction_at(touch.point)
            .limits(&model.friction, normal_now);
        let limits = FrictionLimits {
            static_n,
            sliding_n,
        };
        // The stick spring lives in the tangent plane: where the normal turned (a heightfield's next
        // triangle, a rock), carry its deflection into the new plane.
        let fr = &mut state.friction[w];
        let off_plane = n.dot(fr.deflection);
        if off_plane != 0.0 {
            fr.deflection -= n * off_plane;
        }
        jac.add_wrench(
            n * (kn * touch.depth_m) + fr.explicit_force(&law, &limits),
            DVec3::ZERO,
            &mut sc.force,
        );
        jac.add_directional(n, dt * (cn + dt * kn), &mut sc.system);
        let (ct, kt) = if fr.sliding {
            (law.viscous_ns_per_m, 0.0)
        } else {
            (law.grip_damping_ns_per_m, law.grip_n_per_m)
        };
        let (t1, t2) = n.any_orthonormal_pair();
        for d in [t1, t2] {
            jac.add_directional(d, dt * (ct + dt * kt), &mut sc.system);
        }
        sc.wheels[w] = Some(WheelWork { jac, touch, limits });
    }
    Ok(())
}
