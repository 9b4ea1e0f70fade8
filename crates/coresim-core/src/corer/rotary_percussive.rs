//! Rotary-percussive corer: the drill of [`super::rotary_friction`] with forced impacts (paper
//! eqs. 7–10).
//!
//! Readings of the paper taken here:
//! - **Pulse length 0.1 ms.** Eq. 7 switches Γ on for 0 < t < 0.0001 s and gives f = 5000 Hz, and a
//!   half-sine at 5 kHz lasts 0.1 ms; the text's "1000 micro-seconds" disagrees with both and is taken
//!   as a slip.
//! - **Pulses on a clock.** Eq. 7 fixes the pulse times (0, 0.025, 0.05, … s): every 60/(rpm·3) s from
//!   t = 0, from the nominal `rpm`. With a motor drive the real cam would follow the motor's speed, which
//!   sags a few per cent under load; that coupling is left out, as in eq. 7.
//! - **Γ acts twice**, as eq. 9–10 write it: on the striker/lever (−Γ in the m2 equation) and as extra
//!   normal force (the static limit and the kinetic friction scale with f_st + μ·Γ, eq. 10). Eq. 3's
//!   Φ = μ·Γ added directly to the bit equation is dropped, as the paper itself does.
//! - **Axial load**: the rock pushes the bit back with preload + Γ; a rigidly held tool passes that to
//!   the arm unchanged (a compliant mount, [`super::mount`], spreads it).
//! - **Speed.** The percussive tool runs at 800 RPM ("the rotation speed of the stem is about 800 RPM")
//!   with the rotary-friction tool's drill parameters. At that speed the bit slides steadily on the
//!   rising branch of eq. 2, and that, more than the impacts (their mean, a0·(2/π)·τ/period ≈ 0.5 N,
//!   adds 0.3 % to the 155 N normal force), is what makes its mean torque higher than the
//!   rotary-friction tool's at 200 RPM. See `tests/it/corer_claims.rs`.

use super::params::RotaryPercussiveParams;
use super::rotary_friction::{DrillConfig, DrillModel, ImpactModel};

pub(crate) fn model(p: &RotaryPercussiveParams) -> DrillModel {
    let impact = ImpactModel {
        amplitude: p.impact.amplitude_n,
        duration: 0.5 / p.impact.frequency_hz,
        period: p.impact_period_s(),
        substeps: p.impact.substeps_per_impact,
    };
    DrillModel::new(DrillConfig::from_params(
        &p.drill,
        p.preload_n,
        p.rpm,
        Some(impact),
    ))
}
