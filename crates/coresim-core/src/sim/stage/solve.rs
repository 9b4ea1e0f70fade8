//! The solve: `(M + h·D + h²·K)·v⁺ = M·v + h·f₀` by Cholesky, and the check that `v⁺` is physical.

use crate::dynamics::{Mat, cholesky_solve};
use crate::math::DVec3;
use crate::model::Model;
use crate::sim::{Divergence, State};

/// Chassis speed beyond which the run is declared diverged, m/s.
const MAX_SPEED_MPS: f64 = 50.0;
/// Joint or body rate beyond which the run is declared diverged, rad/s.
const MAX_RATE_RADPS: f64 = 500.0;
/// Kinetic energy beyond which the run is declared diverged, J.
const MAX_KINETIC_J: f64 = 1.0e4;

/// Solves for `v⁺` into `scratch.rhs`; a singular system or an unphysical `v⁺` is a divergence.
pub fn solve(model: &Model, state: &mut State) -> Result<(), Divergence> {
    let dt = model.dt_s;
    let sc = &mut state.scratch;
    let nv = model.tree.nv();
    for r in 0..nv {
        let mv = sc.mass[r][..nv].iter().zip(&state.v[..nv]);
        sc.rhs[r] = dt * sc.force[r] + mv.map(|(m, v)| m * v).sum::<f64>();
    }
    let diverged = |what: &'static str, value, hint| Divergence {
        tick: state.tick,
        time_s: state.tick as f64 * dt,
        what: what.into(),
        value,
        hint,
    };
    if !cholesky_solve(&mut sc.system, &mut sc.rhs, nv) {
        return Err(diverged(
            "system matrix pivot",
            f64::NAN,
            "the mass matrix lost positive definiteness (check masses and inertias)",
        ));
    }
    check(&sc.rhs[..nv], &sc.mass).map_err(|(what, value, hint)| diverged(what, value, hint))
}

/// Rejects a velocity that is not finite or not physical.
fn check(v: &[f64], mass: &Mat) -> Result<(), (&'static str, f64, &'static str)> {
    let nv = v.len();
    if let Some(x) = v.iter().find(|x| !x.is_finite()) {
        return Err((
            "generalised velocity",
            *x,
            "a force or parameter is NaN or infinite",
        ));
    }
    let speed = DVec3::new(v[0], v[1], v[2]).length();
    if speed > MAX_SPEED_MPS {
        return Err((
            "chassis speed (m/s)",
            speed,
            "the rover is being flung: check applied forces and contact stiffness",
        ));
    }
    if let Some(x) = v[3..].iter().find(|x| x.abs() > MAX_RATE_RADPS) {
        return Err((
            "angular rate (rad/s)",
            *x,
            "a joint or the chassis spins without bound: check gains and masses",
        ));
    }
    // vᵀ·M·v ≤ λmax(M)·|v|² ≤ trace(M)·|v|² for positive-definite M: with the bound at half the limit
    // (far beyond any rounding) the product itself cannot pass it, and a rover at rest skips it.
    let trace: f64 = (0..nv).map(|r| mass[r][r]).sum();
    let speed2: f64 = v.iter().map(|x| x * x).sum();
    if 0.5 * trace * speed2 <= 0.5 * MAX_KINETIC_J {
        return Ok(());
    }
    let kinetic = 0.5
        * (0..nv)
            .map(|r| v[r] * mass[r][..nv].iter().zip(v).map(|(m, x)| m * x).sum::<f64>())
            .sum::<f64>();
    if kinetic > MAX_KINETIC_J {
        return Err((
            "kinetic energy (J)",
            kinetic,
            "energy is running away: reduce the tick length or stiffness",
        ));
    }
    Ok(())
}
