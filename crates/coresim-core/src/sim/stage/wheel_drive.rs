//! Driven wheels (`Model::drive`): wheel push-back against slip. A driven wheel turns about its axle
//! on a position servo; its rim then moves at the contact, which the contact's stick/slip law sees as
//! part of the contact's velocity. The wheel is massless: the drive's torque is the ground's
//! tangential force along the rolling direction times the radius, and where that exceeds the drive's
//! limit (the contact sticking) the wheel is back-driven until it does not. A sliding contact carries
//! the ground's sliding force whatever the drive: a drive weaker than that force times the radius is
//! outside this model (the defaults hold 100 N at the rim, several times a wheel's traction).
//!
//! Push-back: the chassis's displacement from where the run started (its measured slip, a rigid
//! motion) moves each driven wheel's contact point by `Δp`; the wheel is commanded to roll by
//! `Δp·e/r` more (`e` its rolling direction in the ground plane, `r` its radius), to a whole number
//! of `WheelDrive::resolution_rad`, and its servo closes on that at `SERVO_RATE_PER_S`, its rim
//! speed and acceleration bounded (`MAX_RIM_SPEED_MPS`, `MAX_RIM_ACCEL_MPS2`). A wheel whose
//! contact slides is not turned (traction control: it would only spin). Nothing here runs for a
//! braked wheel.

use super::compliant::{Compliant, ContactWork};
use crate::contact::FrictionState;
use crate::dynamics::Vector;
use crate::math::{DVec3, Pose};
use crate::model::WheelDrive;
use crate::model::wheel_drive::{MAX_RIM_ACCEL_MPS2, MAX_RIM_SPEED_MPS, SERVO_RATE_PER_S};

/// A driven wheel's spin about its axle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelSpin {
    /// Angle turned since the run started, rad, about the axle (positive: the rim's lowest point
    /// moves along `normal × axle`).
    pub angle_rad: f64,
    /// The angle commanded this tick, rad (a whole multiple of the resolution).
    pub command_rad: f64,
    /// Speed of the rim along the rolling direction this tick, m/s.
    pub rim_speed_mps: f64,
    /// Velocity of the rim's contact point from the spin this tick, m/s, world.
    pub rim_velocity: DVec3,
    /// Torque the drive holds the wheel with about its axle, N·m (at most the drive's limit).
    pub torque_nm: f64,
}

/// Where a driven wheel meets the ground this tick.
pub(super) struct DrivenContact {
    /// Rolling direction: unit, in the tangent plane (`normal × axle`), world.
    pub roll: DVec3,
    /// Wheel radius, m.
    pub radius_m: f64,
}

impl DrivenContact {
    /// The contact of a wheel with world axle `axle` at `work`, radius `radius_m`.
    pub fn new(work: &ContactWork, axle: DVec3, radius_m: f64) -> Self {
        Self {
            roll: work.touch.normal.cross(axle).normalize_or_zero(),
            radius_m,
        }
    }
}

/// Commands a driven wheel against the chassis's slip (`now` against `start`, chassis poses) and adds
/// the rim's motion to the contact's explicit force: the stick spring and its damping feel the rim's
/// velocity over the tick (the viscous term only while sliding). `h_s`: the tick, s.
#[allow(clippy::too_many_arguments)]
pub(super) fn command(
    drive: &WheelDrive,
    spin: &mut WheelSpin,
    at: &DrivenContact,
    (start, now): (&Pose, &Pose),
    law: &Compliant,
    work: &ContactWork,
    fr: &FrictionState,
    h_s: f64,
    force: &mut Vector,
) {
    let p = work.touch.point;
    let p_start = start.transform_point(now.rotation.inverse() * (p - now.position));
    let to_go = (p - p_start).dot(at.roll) / at.radius_m;
    let res = drive.resolution_rad;
    // A wheel that slides holds its command (traction control): turning it would only spin it.
    if !fr.sliding {
        spin.command_rad = res * ((spin.angle_rad + to_go) / res).round();
    }
    let wanted_mps = if fr.sliding {
        0.0
    } else {
        (SERVO_RATE_PER_S * (spin.command_rad - spin.angle_rad) * at.radius_m)
            .clamp(-MAX_RIM_SPEED_MPS, MAX_RIM_SPEED_MPS)
    };
    let step = MAX_RIM_ACCEL_MPS2 * h_s;
    spin.rim_speed_mps += (wanted_mps - spin.rim_speed_mps).clamp(-step, step);
    spin.rim_velocity = at.roll * spin.rim_speed_mps;
    let gain = if fr.sliding {
        law.law.viscous_ns_per_m
    } else {
        law.law.grip_damping_ns_per_m + h_s * law.law.grip_n_per_m
    };
    work.jac
        .add_wrench(-spin.rim_velocity * gain, DVec3::ZERO, force);
}

/// After the contact's friction advanced (with the rim's velocity): the spin over the tick, and the
/// drive's torque limit. A sticking contact whose force along the rolling direction needs more than
/// the limit back-drives the wheel: the stick spring relaxes to the limit and the wheel turns by what
/// it gave. Returns the contact's tangential force, N, world.
pub(super) fn advance(
    drive: &WheelDrive,
    spin: &mut WheelSpin,
    at: &DrivenContact,
    law: &Compliant,
    fr: &mut FrictionState,
    f_t: DVec3,
    h_s: f64,
) -> DVec3 {
    spin.angle_rad += spin.rim_speed_mps / at.radius_m * h_s;
    let along = f_t.dot(at.roll);
    let limit_n = drive.torque_limit_nm / at.radius_m;
    let mut f_t = f_t;
    if !fr.sliding && along.abs() > limit_n {
        let excess = along - limit_n.copysign(along);
        let give_m = excess / law.law.grip_n_per_m;
        fr.deflection += at.roll * give_m;
        spin.angle_rad += give_m / at.radius_m;
        f_t -= at.roll * excess;
    }
    // The ground's torque about the axle is r·(F·e); the drive holds it.
    spin.torque_nm = -at.radius_m * f_t.dot(at.roll);
    f_t
}
