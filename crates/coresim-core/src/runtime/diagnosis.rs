//! What went wrong in a run, in words: the likeliest cause of a divergence, named from the model and
//! the state it stopped in (the applied load against the rover's weight, else the stiffest spring
//! against the tick), and a paced run that fell behind the wall clock.

use super::pacing::REALTIME_LAG_LIMIT_S;
use super::summary::Summary;
use crate::model::Model;
use crate::number::shown;
use crate::sim::State;

/// A paced run whose pacer skipped more than [`REALTIME_LAG_LIMIT_S`] of deadlines (it re-anchors
/// rather than burst a backlog, so each skipped deadline is a tick of `dt_s` the simulation fell
/// behind the wall clock): the message saying so. `None` for a free run or one that kept up.
pub fn fell_behind(summary: &Summary, dt_s: f64) -> Option<String> {
    let p = summary.pacing.as_ref()?;
    let behind_s = p.skipped_deadlines as f64 * dt_s;
    (behind_s > REALTIME_LAG_LIMIT_S).then(|| {
        format!(
            "--realtime: the physics fell behind the wall clock by {behind_s:.3} s ({} deadlines \
             skipped, more than {REALTIME_LAG_LIMIT_S} s): {:.3} s of wall time for {:.3} s simulated; \
             the run was not real time",
            p.skipped_deadlines, summary.wall_s, summary.sim_time_s
        )
    })
}

/// An applied force above this many times the rover's weight is named as the cause: a braked rover
/// whose wheels hold at most μ·m·g cannot resist it, and the step is flung.
const FORCE_TO_WEIGHT: f64 = 1.0;

/// One sentence naming the likeliest cause and the quantity that points to it.
pub fn likely_cause(model: &Model, state: &State) -> String {
    let s = &state.snapshot;
    let applied: f64 = s.applied[..s.applied_count]
        .iter()
        .map(|a| magnitude(a.wrench.force))
        .sum();
    let weight = model.weight_n();
    let coupled: f64 = s.spring_forces.iter().map(|f| magnitude(*f)).sum();
    if applied > FORCE_TO_WEIGHT * weight && coupled >= 0.5 * applied {
        return format!(
            "the device coupling's force on the rover, {} N, is {}× the rover's weight m·g = {weight:.2} \
             N: lower the coupling's `stiffness_n_per_m` or `workspace_scale` (--coupling)",
            shown(coupled),
            shown((coupled / weight * 10.0).round() / 10.0)
        );
    }
    if applied > FORCE_TO_WEIGHT * weight {
        return format!(
            "the applied force, {} N, is {}× the rover's weight m·g = {weight:.2} N: lower `push.force_n` \
             (--push) or the tool's `preload_n`",
            shown(applied),
            shown((applied / weight * 10.0).round() / 10.0)
        );
    }
    let share_kg = model.mass_kg() / model.wheels.len() as f64;
    let (name, k) = if model.friction.grip_n_per_m > model.contact.stiffness_n_per_m {
        ("friction.grip_n_per_m", model.friction.grip_n_per_m)
    } else {
        ("contact.stiffness_n_per_m", model.contact.stiffness_n_per_m)
    };
    let period_s = std::f64::consts::TAU * (share_kg / k).sqrt();
    format!(
        "the applied force ({} N) is within the rover's weight ({weight:.2} N); the stiffest wheel \
         spring, {name} = {} N/m, has a {period_s:.4} s period ({:.0} ticks); the tool's springs (`tool`, if any) and the arm gains \
         (arm.kp_nm_per_rad, arm.kd_nms_per_rad) act on light links: check those",
        shown(applied),
        shown(k),
        (period_s / model.dt_s).floor()
    )
}

/// |v| without overflow for components near f64::MAX (a 1e300 N push is 1e300 N, not ∞).
fn magnitude(v: crate::math::DVec3) -> f64 {
    let m = v.abs().max_element();
    if m > 0.0 && m.is_finite() {
        m * (v / m).length()
    } else {
        m
    }
}
