//! Bounds and physical plausibility of a scenario, checked at compile after each field has passed its own
//! check (finite, positive, ...). A value that would hang a run, exhaust memory, or give numbers that
//! mean nothing (wheels buried metres deep reported as "no slip") is refused with the field, its value
//! and the computed quantity that rules it out.
//!
//! | field | bound | why |
//! |---|---|---|
//! | `tick_rate_hz` | ≤ [`MAX_TICK_RATE_HZ`] | each tick costs ≈ 5 µs; settling and runs grow with the rate |
//! | `tick_rate_hz` | ≥ [`MIN_TICKS_PER_PERIOD`] ticks per period of the stiffest spring | resolve the contact modes |
//! | `duration_s`, `--duration` (checked by `runtime::RunScript::compile` with [`run_ticks`]) | ≤ [`MAX_DURATION_S`], ≥ one tick | run time and record size; a 0-tick run reports nothing |
//! | `gravity_mps2` | ≤ [`MAX_GRAVITY_MPS2`] | the strongest planetary gravity, with margin |
//! | `rover.total_mass_kg` | ≤ [`MAX_TOTAL_MASS_KG`] | ten Curiosity rovers |
//! | `rover.wheel_radius_m` | in [[`MIN_WHEEL_RADIUS_M`], [`MAX_WHEEL_RADIUS_M`]] | planetary rover wheels |
//! | `contact.stiffness_n_per_m` | static sinkage ≤ [`MAX_SINKAGE_FRACTION`] · wheel radius | a point spring, not a buried wheel |
//! | `arm.joint_targets_deg[i]` | in [−[`MAX_JOINT_TARGET_DEG`], [`MAX_JOINT_TARGET_DEG`]] | one turn covers every pose |
//! | `friction.static_mu`, `sweep --mu` | ≤ [`MAX_MU`] | no ground grips ten times its load |
//! | `arm.kp_nm_per_rad[i]`, `arm.kd_nms_per_rad[i]` | ≤ [`MAX_KP_NM_PER_RAD`], [`MAX_KD_NMS_PER_RAD`] | far above any servo the tick integrates on the arm's light links |
//! | the family's lengths (`rover.wheel_spacing_m`, `track_half_m`, pivot and chassis heights, `chassis_size_m`, `arm.links[i]` and `arm.tool` lengths and radii) | ≤ [`MAX_ROVER_LENGTH_M`] | a rover, not a building |
//!
//! The coring tool's own bounds (rpm, sub-steps, mount stability) are in `corer::validate`.

use super::family::RoverLayout;
use crate::check::Checker;
use crate::number::shown;
use crate::scenario::{Scenario, ScenarioError};

/// Highest physics rate, Hz: 20× the default 1 kHz. A 1 h run at this rate is 72 M ticks.
pub const MAX_TICK_RATE_HZ: u32 = 20_000;

/// Longest run, s (simulated): an hour. Coring takes minutes; a 1 kHz record of an hour is ≈ 5 GB.
pub const MAX_DURATION_S: f64 = 3600.0;

/// Fewest ticks per period of the stiffest spring–mass mode (a wheel's share of the rover on its
/// contact or grip spring). Linearly-implicit Euler stays stable beyond it but damps the mode away, so
/// loads and slip would be wrong.
pub const MIN_TICKS_PER_PERIOD: f64 = 10.0;

/// Strongest gravity, m/s² (Mars 3.69, Earth 9.81, Jupiter 24.8).
pub const MAX_GRAVITY_MPS2: f64 = 30.0;

/// Heaviest rover, kg (Rocky 8: 62 kg; Curiosity 899 kg); `coresim min-mass --max` stays below it.
pub const MAX_TOTAL_MASS_KG: f64 = 10_000.0;

/// Smallest and largest wheel radius, m (Rocky 8: 0.1 m; the largest planetary rover wheels ≈ 0.5 m).
pub const MIN_WHEEL_RADIUS_M: f64 = 0.01;
pub const MAX_WHEEL_RADIUS_M: f64 = 1.0;

/// Deepest static sinkage of the contact spring under the rover's weight, as a fraction of the wheel
/// radius: the contact is a point spring at the bottom of the wheel, which means nothing once the
/// wheel is buried to its axle (Rocky 8's default sinks 0.76 mm, 0.8 % of its radius).
pub const MAX_SINKAGE_FRACTION: f64 = 0.25;

/// Largest joint set-point magnitude, degrees: one turn either way reaches every pose.
pub const MAX_JOINT_TARGET_DEG: f64 = 180.0;

/// Largest friction coefficient μ, static or dynamic, dimensionless (Mars soils ≈ 0.4–0.8; rubber on
/// dry rock ≈ 1).
pub const MAX_MU: f64 = 10.0;

/// Largest proportional gain of an arm joint, N·m/rad: 125× Rocky 8's stiffest (8000). Above it a
/// 1 ms tick cannot integrate the servo on any of the arm's links.
pub const MAX_KP_NM_PER_RAD: f64 = 1.0e6;

/// Largest derivative gain of an arm joint, N·m·s/rad: 625× Rocky 8's largest (160).
pub const MAX_KD_NMS_PER_RAD: f64 = 1.0e5;

/// Longest length of the rocker-bogie family (wheel spacing, half-track, pivot and chassis heights,
/// chassis sides, arm link and tool lengths and radii), m: Rocky 8's are under 0.6 m, Curiosity's
/// under 3 m.
pub const MAX_ROVER_LENGTH_M: f64 = 5.0;

/// Ticks in `duration_s` at `tick_rate_hz`, refusing a run longer than [`MAX_DURATION_S`] or shorter
/// than one tick. `Err` holds the reason, for the caller to attach to its field or argument.
pub fn run_ticks(duration_s: f64, tick_rate_hz: u32) -> Result<u64, String> {
    if !(duration_s.is_finite() && duration_s > 0.0) {
        return Err("must be a finite number > 0 (s)".into());
    }
    if duration_s > MAX_DURATION_S {
        return Err(format!(
            "must be at most {MAX_DURATION_S} s (an hour of simulated time; split longer studies)"
        ));
    }
    let ticks = (duration_s * f64::from(tick_rate_hz)).round();
    if ticks < 1.0 {
        return Err(format!(
            "is {ticks} ticks at {tick_rate_hz} Hz: a run needs at least one tick ({} s)",
            1.0 / f64::from(tick_rate_hz)
        ));
    }
    Ok(ticks as u64)
}

/// Checks the plant's bounds in the table above (the duration belongs to the run script) for the
/// scenario `s` and its laid-out rover. `c` names the file.
pub fn check(s: &Scenario, c: &Checker, rover: &RoverLayout) -> Result<(), ScenarioError> {
    if s.tick_rate_hz > MAX_TICK_RATE_HZ {
        return Err(c.custom(
            "tick_rate_hz",
            s.tick_rate_hz,
            &format!("must be at most {MAX_TICK_RATE_HZ} Hz (each tick costs ≈ 5 µs of computing)"),
        ));
    }
    if s.gravity_mps2 > MAX_GRAVITY_MPS2 {
        return Err(c.custom(
            "gravity_mps2",
            shown(s.gravity_mps2),
            &format!("must be at most {MAX_GRAVITY_MPS2} m/s² (Jupiter's is 24.8)"),
        ));
    }
    if rover.total_mass_kg > MAX_TOTAL_MASS_KG {
        return Err(c.custom(
            "rover.total_mass_kg",
            shown(rover.total_mass_kg),
            &format!("must be at most {MAX_TOTAL_MASS_KG} kg (Curiosity is 899 kg)"),
        ));
    }
    if !(MIN_WHEEL_RADIUS_M..=MAX_WHEEL_RADIUS_M).contains(&rover.wheel_radius_m) {
        return Err(c.custom(
            rover.wheel_radius_field,
            shown(rover.wheel_radius_m),
            &format!(
                "must be in [{MIN_WHEEL_RADIUS_M}, {MAX_WHEEL_RADIUS_M}] m (planetary rover wheels)"
            ),
        ));
    }
    // Each wheel carries its share of the weight normal to the ground at rest.
    let wheels = rover.wheels.len() as f64;
    let wheel_load_n =
        rover.total_mass_kg * s.gravity_mps2 * s.terrain.slope_deg.to_radians().cos() / wheels;
    let sinkage_m = wheel_load_n / s.contact.stiffness_n_per_m;
    if sinkage_m > MAX_SINKAGE_FRACTION * rover.wheel_radius_m {
        return Err(c.custom(
            "contact.stiffness_n_per_m",
            shown(s.contact.stiffness_n_per_m),
            &format!(
                "sinks each wheel {sinkage_m:.3e} m under its {} N share of the weight, more than \
                 {MAX_SINKAGE_FRACTION} of the {} m wheel radius; stiffen the contact",
                shown(wheel_load_n),
                shown(rover.wheel_radius_m)
            ),
        ));
    }
    let share_kg = rover.total_mass_kg / wheels;
    let (spring, k) = if s.friction.grip_n_per_m > s.contact.stiffness_n_per_m {
        ("friction.grip_n_per_m", s.friction.grip_n_per_m)
    } else {
        ("contact.stiffness_n_per_m", s.contact.stiffness_n_per_m)
    };
    let period_s = std::f64::consts::TAU * (share_kg / k).sqrt();
    let tick_s = 1.0 / f64::from(s.tick_rate_hz);
    if period_s < MIN_TICKS_PER_PERIOD * tick_s {
        return Err(c.custom(
            "tick_rate_hz",
            s.tick_rate_hz,
            &format!(
                "gives a {tick_s:.3e} s tick, too long for the stiffest spring ({spring} = {k} N/m on a \
                 wheel's {share_kg:.2} kg share: period {period_s:.3e} s); at least \
                 {MIN_TICKS_PER_PERIOD} ticks per period need a rate of {:.0} Hz",
                (MIN_TICKS_PER_PERIOD / period_s).ceil()
            ),
        ));
    }
    for (i, t) in s.arm.joint_targets_deg.iter().enumerate() {
        if t.abs() > MAX_JOINT_TARGET_DEG {
            return Err(c.custom(
                &format!("arm.joint_targets_deg[{i}]"),
                shown(*t),
                &format!(
                    "must be in [-{MAX_JOINT_TARGET_DEG}, {MAX_JOINT_TARGET_DEG}] degrees (one turn \
                     either way reaches every pose)"
                ),
            ));
        }
    }
    Ok(())
}
