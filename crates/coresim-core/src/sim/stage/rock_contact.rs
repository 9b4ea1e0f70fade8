//! The tool–rock contact: the tool tip inside the rock (`model::Rock`: a face, a box or a terrain rock)
//! is a compliant contact (`Compliant`, as the wheels are) with the rock's stiffness and damping and,
//! across the contact normal (across the tool axis when the tool is in its hole), the elasto-plastic
//! Coulomb law with limit `μ·N` and no viscous term.

use super::compliant::{Compliant, ContactWork};
use crate::contact::{FrictionLimits, TangentialLaw, Touch};
use crate::dynamics::BodyJacobian;
use crate::model::{Model, Rock};
use crate::sim::State;
use crate::sim::snapshot::RockContact;

/// The rock's contact law.
fn rock_law(rock: &Rock) -> Compliant {
    Compliant {
        stiffness_n_per_m: rock.stiffness_n_per_m,
        damping_ns_per_m: rock.damping_ns_per_m,
        law: TangentialLaw {
            grip_n_per_m: rock.grip_n_per_m,
            grip_damping_ns_per_m: rock.grip_damping_ns_per_m,
            viscous_ns_per_m: 0.0,
        },
    }
}

/// Adds the tool tip's contact with the rock to the system, if the tip is in the rock.
pub fn rock_contact(model: &Model, state: &mut State) {
    let sc = &mut state.scratch;
    sc.rock = None;
    let Some(rock) = &model.rock else { return };
    let body = model.tool_dyn_body;
    let tip = sc.kin.pose[body].transform_point(model.tool.tip);
    let Some(inside) = rock.touch(&model.terrain, tip) else {
        state.rock_friction = Default::default();
        return;
    };
    let touch = Touch {
        point: tip,
        depth_m: inside.depth_m,
        normal: inside.normal,
    };
    let law = rock_law(rock);
    let jac = BodyJacobian::at(&model.tree, &sc.kin, body, tip);
    let mu_n = rock.friction_mu * law.normal_now(&jac, &touch, &state.v);
    let work = ContactWork {
        jac,
        touch,
        limits: FrictionLimits {
            static_n: mu_n,
            sliding_n: mu_n,
        },
    };
    let fr = &mut state.rock_friction;
    law.assemble(&work, fr, model.dt_s, &mut sc.force, &mut sc.system);
    sc.rock = Some(work);
}

/// The rock's force on the tool at `v⁺`, its friction state, and its share of the tool's
/// force–torque sensor.
pub fn rock_update(model: &Model, state: &mut State) {
    let (Some(rock), Some(work)) = (&model.rock, state.scratch.rock) else {
        state.snapshot.rock = RockContact::default();
        return;
    };
    let fr = &mut state.rock_friction;
    let r = rock_law(rock).resolve(&work, fr, &state.scratch.rhs, model.dt_s);
    let sc = &mut state.scratch;
    sc.tool_external.force += r.force;
    sc.tool_external.torque += (work.touch.point - sc.mount).cross(r.force);
    state.snapshot.rock = RockContact {
        in_contact: true,
        point: work.touch.point,
        normal: work.touch.normal,
        force: r.force,
        normal_n: r.normal_n,
        slipping: fr.sliding,
    };
}
