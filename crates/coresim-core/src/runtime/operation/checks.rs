//! The phases' parameters checked, field by field, in the scenario's error style (file, field path,
//! value).

use super::plan::{Kind, Phase};
use crate::check::Checker;
use crate::math::DVec3;
use crate::model::PRESS_ON_S;
use crate::scenario::{PhaseSpec, ScenarioError};

pub(super) fn vec3(c: &Checker, field: &str, v: [f64; 3]) -> Result<DVec3, ScenarioError> {
    for (i, x) in v.iter().enumerate() {
        c.finite(&format!("{field}[{i}]"), *x)?;
    }
    Ok(DVec3::from_array(v))
}

pub(super) fn direction(c: &Checker, field: &str, v: [f64; 3]) -> Result<DVec3, ScenarioError> {
    vec3(c, field, v)?
        .try_normalize()
        .ok_or_else(|| c.custom(field, format!("{v:?}"), "must not be zero"))
}

/// A phase's parameters, checked.
pub(super) fn kind(c: &Checker, at: &str, spec: &PhaseSpec) -> Result<Kind, ScenarioError> {
    let f = |name: &str| format!("{at}.{name}");
    Ok(match spec {
        PhaseSpec::Approach(p) => Kind::Approach {
            site_m: vec3(c, &f("site_m"), p.site_m)?,
            axis: direction(c, &f("direction"), p.direction)?,
            standoff_m: c.non_negative(&f("standoff_m"), p.standoff_m)?,
        },
        PhaseSpec::PercussionStart(p) => Kind::PercussionStart {
            depth_m: c.positive(&f("depth_m"), p.depth_m)?,
            rate_mps: c.positive(&f("rate_mps"), p.rate_mps)?,
        },
        PhaseSpec::Core(p) => {
            c.positive(&f("bit_length_m"), p.bit_length_m)?;
            if p.depth_m > p.bit_length_m {
                return Err(c.custom(
                    &f("depth_m"),
                    crate::number::shown(p.depth_m),
                    &format!(
                        "is beyond the bit's length ({at}.bit_length_m = {} m): the bit cannot cut \
                         a hole deeper than itself",
                        p.bit_length_m
                    ),
                ));
            }
            Kind::Core {
                depth_m: c.positive(&f("depth_m"), p.depth_m)?,
                rate_mps: c.positive(&f("rate_mps"), p.rate_mps)?,
            }
        }
        PhaseSpec::BreakOff(p) => Kind::BreakOff {
            torque_nm: c.non_negative(&f("torque_nm"), p.torque_nm)?,
            bending_n: c.non_negative(&f("bending_n"), p.bending_n)?,
        },
        PhaseSpec::Retract(p) => Kind::Retract {
            friction_n: c.non_negative(&f("friction_n"), p.friction_n)?,
            clearance_m: c.non_negative(&f("clearance_m"), p.clearance_m)?,
        },
        PhaseSpec::Transfer(p) => Kind::Transfer {
            standoff_m: c.non_negative(&f("standoff_m"), p.standoff_m)?,
            lift_m: c.non_negative(&f("lift_m"), p.lift_m)?,
        },
        PhaseSpec::CapRemoval(p) => Kind::CapRemoval {
            torque_nm: c.non_negative(&f("torque_nm"), p.torque_nm)?,
            pull_n: c.non_negative(&f("pull_n"), p.pull_n)?,
        },
        PhaseSpec::Insert(p) => Kind::Insert {
            seating_n: c.non_negative(&f("seating_n"), p.seating_n)?,
        },
        PhaseSpec::Stow(_) => Kind::Stow,
    })
}

/// The drilling phases' depths increase and fit their windows at their rates; returns the final depth.
pub(super) fn check_depths(c: &Checker, phases: &[Phase]) -> Result<f64, ScenarioError> {
    let mut depth = 0.0;
    for (i, p) in phases.iter().enumerate() {
        let Some((to, rate)) = p.drills() else {
            continue;
        };
        let at = format!("operation[{i}]");
        if to <= depth {
            return Err(c.custom(
                &format!("{at}.depth_m"),
                crate::number::shown(to),
                &format!("must be deeper than the hole before it ({depth} m)"),
            ));
        }
        // The first drilling phase presses on before it cuts.
        let press = if depth == 0.0 { PRESS_ON_S } else { 0.0 };
        let (needs, has) = ((to - depth) / rate, p.end_s - p.start_s - press);
        if needs > has {
            return Err(c.custom(
                &format!("{at}.rate_mps"),
                crate::number::shown(rate),
                &format!(
                    "drills {:.1} mm in {needs:.2} s, longer than the {has:.2} s the phase leaves \
                     (end_s − start_s{}); raise it or lengthen the phase",
                    1e3 * (to - depth),
                    if press > 0.0 { " − the press-on" } else { "" }
                ),
            ));
        }
        depth = to;
    }
    Ok(depth)
}
