//! Contacts: each wheel's terrain query, its normal spring–damper and its friction, the stiff parts
//! implicit.

use super::compliant::{Compliant, ContactWork};
use super::wheel_drive::{self, DrivenContact};
use crate::contact::{FrictionLimits, wheel_touch};
use crate::dynamics::BodyJacobian;
use crate::math::DVec3;
use crate::model::Model;
use crate::sim::{Divergence, State};

/// The wheels' contact law from the model.
pub(super) fn wheel_law(model: &Model) -> Compliant {
    Compliant {
        stiffness_n_per_m: model.contact.stiffness_n_per_m,
        damping_ns_per_m: model.contact.damping_ns_per_m,
        law: crate::contact::TangentialLaw {
            grip_n_per_m: model.friction.grip_n_per_m,
            grip_damping_ns_per_m: model.friction.grip_damping_ns_per_m,
            viscous_ns_per_m: model.friction.viscous_ns_per_m,
        },
    }
}

/// Queries the terrain under every wheel and adds each touching wheel's contact to the system
/// (`Compliant::assemble`), its traction limits from the soil or friction at its contact point. A
/// wheel off the ground loses its stick state. A wheel whose footprint
/// leaves a heightfield stops the run (rather than let the rover fall off the world).
pub fn contacts(model: &Model, state: &mut State) -> Result<(), Divergence> {
    let law = wheel_law(model);
    let dt = model.dt_s;
    let sc = &mut state.scratch;
    for (w, wheel) in model.wheels.iter().enumerate() {
        let pose = sc.kin.pose[wheel.dyn_body];
        let center = pose.transform_point(wheel.center);
        if !model.terrain.holds(center.truncate(), wheel.radius_m) {
            return Err(Divergence {
                tick: state.tick,
                time_s: state.tick as f64 * dt,
                what: format!(
                    "wheel {} reached the terrain's edge; its distance from the world origin (m)",
                    model.layout.wheel_names[w]
                )
                .into(),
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
        // Refilled in its slot, not copied there; a new slot (≈ 1 kB) is built only when the wheel
        // first touches, not offered every tick.
        #[allow(clippy::unnecessary_lazy_evaluations)]
        let work = sc.wheels[w].get_or_insert_with(|| ContactWork {
            jac: BodyJacobian::EMPTY,
            touch,
            limits: FrictionLimits {
                static_n: 0.0,
                sliding_n: 0.0,
            },
        });
        work.touch = touch;
        work.jac
            .set(&model.tree, &sc.kin, wheel.dyn_body, touch.point);
        let (static_n, sliding_n) = model
            .traction_at(touch.point)
            .limits(&model.friction, law.normal_now(&work.jac, &touch, &state.v));
        work.limits = FrictionLimits {
            static_n,
            sliding_n,
        };
        law.assemble(
            work,
            &mut state.friction[w],
            dt,
            &mut sc.force,
            &mut sc.system,
        );
        if let Some(drive) = &model.drive
            && drive.driven[w]
        {
            let at = DrivenContact::new(work, pose.rotation * wheel.axle, wheel.radius_m);
            wheel_drive::command(
                drive,
                &mut state.spin[w],
                &at,
                (&state.start_base, &state.base),
                &law,
                work,
                &state.friction[w],
                dt,
                &mut sc.force,
            );
        }
    }
    Ok(())
}
