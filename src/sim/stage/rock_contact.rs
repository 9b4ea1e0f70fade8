//! The tool–rock contact: the tool tip inside the rock face (parry3d point query, `model::Rock`) meets a
//! stiff, damped normal spring and, across the contact normal (across the tool axis when the tool is
//! in its hole), the same elasto-plastic Coulomb law the wheels use, with limit `μ·N`. Stiff parts go
//! on the left of the solve, as for the wheels: `h·(c + h·k)` along the normal and the tangents.

use crate::contact::{FrictionLimits, TangentialLaw};
use crate::dynamics::BodyJacobian;
use crate::math::DVec3;
use crate::model::{Model, Rock};
use crate::sim::State;
use crate::sim::snapshot::RockContact;
use crate::sim::state::RockWork;

/// The rock's tangential law.
fn law(rock: &Rock) -> TangentialLaw {
    TangentialLaw {
        grip_n_per_m: rock.grip_n_per_m,
        grip_damping_ns_per_m: rock.grip_damping_ns_per_m,
        viscous_ns_per_m: 0.0,
    }
}

/// Adds the tool tip's contact with the rock to the system, if the tip is in the rock.
pub fn rock_contact(model: &Model, state: &mut State) {
    let sc = &mut state.scratch;
    sc.rock = None;
    let Some(rock) = &model.rock else { return };
    let body = model.tool_dyn_body;
    let tip = sc.kin.pose[body].transform_point(model.tool.tip);
    let Some(touch) = rock.touch(&model.terrain, tip) else {
        state.rock_friction = Default::default();
        return;
    };
    let dt = model.dt_s;
    let (kn, cn) = (rock.stiffness_n_per_m, rock.damping_ns_per_m);
    let n = touch.normal;
    let jac = BodyJacobian::at(&model.tree, &sc.kin, body, tip);
    let normal_now = (kn * touch.depth_m - cn * n.dot(jac.velocity(&state.v))).max(0.0);
    let mu_n = rock.friction_mu * normal_now;
    let limits = FrictionLimits {
        static_n: mu_n,
        sliding_n: mu_n,
    };
    let fr = &mut state.rock_friction;
    fr.deflection -= n * n.dot(fr.deflection);
    let law = law(rock);
    jac.add_wrench(
        n * (kn * touch.depth_m) + fr.explicit_force(&law, &limits),
        DVec3::ZERO,
        &mut sc.force,
    );
    jac.add_directional(n, dt * (cn + dt * kn), &mut sc.system);
    let (ct, kt) = if fr.sliding {
        (0.0, 0.0)
    } else {
        (law.grip_damping_ns_per_m, law.grip_n_per_m)
    };
    let (t1, t2) = n.any_orthonormal_pair();
    for d in [t1, t2] {
        jac.add_directional(d, dt * (ct + dt * kt), &mut sc.system);
    }
    sc.rock = Some(RockWork {
        jac,
        point: tip,
        depth_m: touch.depth_m,
        normal: n,
        limits,
    });
}

/// The rock's force on the tool at `v⁺`, its friction state, and its share of the tool's
/// force–torque sensor.
pub fn rock_update(model: &Model, state: &mut State) {
    let (Some(rock), Some(work)) = (&model.rock, state.scratch.rock) else {
        state.snapshot.rock = RockContact::default();
        return;
    };
    let dt = model.dt_s;
    let (kn, cn) = (rock.stiffness_n_per_m, rock.damping_ns_per_m);
    let n = work.normal;
    let vp = work.jac.velocity(&state.scratch.rhs);
    let normal_n = (kn * work.depth_m - (cn + dt * kn) * n.dot(vp)).max(0.0);
    let v_t = vp - n * n.dot(vp);
    let fr = &mut state.rock_friction;
    let f_t = fr.advance(&law(rock), &work.limits, v_t, dt);
    let force = n * normal_n + f_t;
    let sc = &mut state.scratch;
    sc.tool_external.force += force;
    sc.tool_external.torque += (work.point - sc.mount).cross(force);
    state.snapshot.rock = RockContact {
        in_contact: true,
        point: work.point,
        normal: n,
        force,
        normal_n,
        slipping: fr.sliding,
    };
}
