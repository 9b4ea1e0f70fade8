//! Validation of tool parameters with the one [`Checker`]: every error names the file, the field's
//! full path (in a scenario `tool.RotaryFriction.drill.bit_mass_kg`, in a tool file
//! `RotaryFriction.drill.bit_mass_kg`) and the value, and says what it must be.

use super::params::{
    DrillParams, Drive, FrictionLawParams, MountParams, RotaryFrictionParams,
    RotaryPercussiveParams, UltrasonicParams,
};
use crate::check::{Checker, FieldError};
use crate::number::shown;

/// Fastest drive a tool may be given, rev/min: ten times the Honeybee's 200 and above the percussive
/// tool's 800; beyond it the drill's sliding speeds leave the friction law's range and the sub-stepping
/// cost grows without bound.
pub const MAX_RPM: f64 = 3000.0;

/// Largest preload a tool may be given, N: 10 kN, sixty times the Honeybee's 155 N and more than any
/// rover could react; beyond it the tool's forces overflow the traces (non-finite plots) rather than
/// say anything.
pub const MAX_PRELOAD_N: f64 = 1.0e4;

/// Shortest sub-step a tool may ask for, s. A tenth of the ultrasonic default (1 µs); at ≈ 10 ns per
/// sub-step this costs ≈ 0.1 s of computing per simulated second. Smaller values hang a run.
pub const MIN_SUBSTEP_S: f64 = 1.0e-7;

/// Most sub-steps one impact may be divided into (the default is 20).
pub const MAX_SUBSTEPS_PER_IMPACT: u32 = 1000;

/// Most impacts per revolution (the paper's tool has 3).
pub const MAX_IMPACTS_PER_REVOLUTION: u32 = 100;

/// Most impact sub-steps per second of tool time: `rpm/60 · per_revolution · substeps_per_impact`
/// (the default is 800 sub-steps/s); the same cost bound as [`MIN_SUBSTEP_S`].
pub const MAX_IMPACT_SUBSTEPS_PER_S: f64 = 1.0e7;

/// Highest horn frequency, Hz: ultrasonic drills run at 20–40 kHz (the USDC at 22.5 kHz).
pub const MAX_HORN_FREQUENCY_HZ: f64 = 1.0e5;

impl DrillParams {
    /// Checks the drill at `c` (the tool's checker; the fields are under `drill`).
    pub(crate) fn check(&self, c: &Checker) -> Result<(), FieldError> {
        let d = c.at("drill");
        d.positive("friction_coefficient", self.friction_coefficient)?;
        d.positive("bit_radius_m", self.bit_radius_m)?;
        d.positive("critical_speed_m_per_s", self.critical_speed_m_per_s)?;
        if let FrictionLawParams::Coulomb { kinetic_ratio } = self.friction_law {
            d.positive_at_most("friction_law.kinetic_ratio", kinetic_ratio, 1.0)?;
        }
        d.positive("bit_mass_kg", self.bit_mass_kg)?;
        d.positive("lever_mass_kg", self.lever_mass_kg)?;
        d.positive("main_stiffness_n_per_m", self.main_stiffness_n_per_m)?;
        d.non_negative(
            "secondary_stiffness_n_per_m",
            self.secondary_stiffness_n_per_m,
        )?;
        d.non_negative("lever_damping_n_s_per_m", self.lever_damping_n_s_per_m)?;
        d.at_least("max_substep_s", self.max_substep_s, MIN_SUBSTEP_S)?;
        // The explicit integrator needs ≥ 10 sub-steps per period of the fastest spring–mass mode.
        let m_min = self.bit_mass_kg.min(self.lever_mass_kg);
        let k_sum = self.main_stiffness_n_per_m + self.secondary_stiffness_n_per_m;
        let fastest_period = std::f64::consts::TAU * (m_min / k_sum).sqrt();
        if self.max_substep_s > fastest_period / 10.0 {
            return Err(d.custom(
                "max_substep_s",
                shown(self.max_substep_s),
                &format!(
                    "must be at most a tenth of the fastest spring period ({fastest_period:.3e} s)"
                ),
            ));
        }
        if let Drive::Motor(m) = &self.drive {
            let drive = d.at("drive");
            drive.positive("stall_torque_nm", m.stall_torque_nm)?;
            drive.positive("rated_torque_nm", m.rated_torque_nm)?;
            drive.positive("rotor_inertia_kg_m2", m.rotor_inertia_kg_m2)?;
            drive.at_least("gear_ratio", m.gear_ratio, 1.0)?;
            if m.rated_torque_nm >= m.stall_torque_nm {
                return Err(drive.custom(
                    "rated_torque_nm",
                    shown(m.rated_torque_nm),
                    &format!("must be below the stall torque ({} N·m)", m.stall_torque_nm),
                ));
            }
        }
        Ok(())
    }
}

/// The preload (at most [`MAX_PRELOAD_N`]) and the stem speed (at most [`MAX_RPM`]) of a rotary tool.
fn preload_and_rpm(c: &Checker, preload_n: f64, rpm: f64) -> Result<(), FieldError> {
    c.positive_at_most("preload_n", preload_n, MAX_PRELOAD_N)?;
    c.positive_at_most("rpm", rpm, MAX_RPM)?;
    Ok(())
}

/// The motor's torque–speed line acts on the rotor as a damper of `slope = (stall − rated)/ω` (N·m·s/rad,
/// ω the tool's speed in rad/s); the explicit sub-step h keeps it stable for h·slope/J < 2, and half of
/// that is required. Slow tools make the line steep: this is what bounds `rpm` from below.
fn drive_stability(c: &Checker, rpm: f64, drill: &DrillParams) -> Result<(), FieldError> {
    let Drive::Motor(m) = &drill.drive else {
        return Ok(());
    };
    let omega = rpm * std::f64::consts::TAU / 60.0;
    let slope = (m.stall_torque_nm - m.rated_torque_nm) / omega;
    let growth = drill.max_substep_s * slope / m.rotor_inertia_kg_m2;
    if growth > 1.0 {
        return Err(c.custom(
            "rpm",
            shown(rpm),
            &format!(
                "makes the drive's torque–speed line too steep for the {} s sub-step: slope \
                 (stall − rated)/ω = {slope:.3e} N·m·s/rad on the {} kg·m² rotor gives h·slope/J = \
                 {growth:.3}, must be \
                 at most 1; raise rpm or drill.drive.rotor_inertia_kg_m2, or lower drill.max_substep_s",
                shown(drill.max_substep_s),
                shown(m.rotor_inertia_kg_m2),
            ),
        ));
    }
    Ok(())
}

impl RotaryFrictionParams {
    /// Checks every field at `c` (where the parameters sit, e.g. `tool.RotaryFriction`).
    pub fn check(&self, c: &Checker) -> Result<(), FieldError> {
        preload_and_rpm(c, self.preload_n, self.rpm)?;
        self.drill.check(c)?;
        drive_stability(c, self.rpm, &self.drill)?;
        if let Some(m) = &self.mount {
            m.check(c, self.drill.max_substep_s)?;
        }
        Ok(())
    }
}

impl RotaryPercussiveParams {
    /// Checks every field at `c` (where the parameters sit, e.g. `tool.RotaryPercussive`).
    pub fn check(&self, c: &Checker) -> Result<(), FieldError> {
        preload_and_rpm(c, self.preload_n, self.rpm)?;
        self.drill.check(c)?;
        drive_stability(c, self.rpm, &self.drill)?;
        let i = &self.impact;
        let at = c.at("impact");
        at.non_negative("amplitude_n", i.amplitude_n)?;
        at.positive("frequency_hz", i.frequency_hz)?;
        let per_revolution = f64::from(i.per_revolution);
        at.in_range(
            "per_revolution",
            per_revolution,
            1.0,
            f64::from(MAX_IMPACTS_PER_REVOLUTION),
        )?;
        let substeps = f64::from(i.substeps_per_impact);
        at.in_range(
            "substeps_per_impact",
            substeps,
            1.0,
            f64::from(MAX_SUBSTEPS_PER_IMPACT),
        )?;
        let per_s = self.rpm / 60.0 * per_revolution * substeps;
        if per_s > MAX_IMPACT_SUBSTEPS_PER_S {
            return Err(at.custom(
                "substeps_per_impact",
                i.substeps_per_impact,
                &format!(
                    "gives {per_s:.3e} impact sub-steps per second (rpm/60 · per_revolution · \
                     substeps_per_impact), more than {MAX_IMPACT_SUBSTEPS_PER_S:e}"
                ),
            ));
        }
        let period = 60.0 / (self.rpm * per_revolution);
        let pulse = 0.5 / i.frequency_hz;
        if pulse >= period {
            return Err(at.custom(
                "frequency_hz",
                shown(i.frequency_hz),
                &format!(
                    "gives a {pulse:.3e} s pulse, not shorter than the {period:.3e} s between impacts"
                ),
            ));
        }
        if let Some(m) = &self.mount {
            m.check(c, self.drill.max_substep_s)?;
        }
        Ok(())
    }
}

impl UltrasonicParams {
    /// Checks every field at `c` (where the parameters sit, e.g. `tool.Ultrasonic`).
    pub fn check(&self, c: &Checker) -> Result<(), FieldError> {
        c.in_range("preload_n", self.preload_n, 0.0, MAX_PRELOAD_N)?;
        c.positive_at_most(
            "horn_frequency_hz",
            self.horn_frequency_hz,
            MAX_HORN_FREQUENCY_HZ,
        )?;
        c.non_negative("horn_amplitude_m", self.horn_amplitude_m)?;
        c.positive("horn_mass_kg", self.horn_mass_kg)?;
        c.positive("free_mass_kg", self.free_mass_kg)?;
        c.positive("gap_m", self.gap_m)?;
        c.positive("spring_stiffness_n_per_m", self.spring_stiffness_n_per_m)?;
        c.non_negative("spring_damping_n_s_per_m", self.spring_damping_n_s_per_m)?;
        c.in_range("horn_restitution", self.horn_restitution, 0.0, 1.0)?;
        c.in_range("stem_restitution", self.stem_restitution, 0.0, 1.0)?;
        c.positive("power_w", self.power_w)?;
        c.at_least("max_substep_s", self.max_substep_s, MIN_SUBSTEP_S)?;
        let horn_period = 1.0 / self.horn_frequency_hz;
        if self.max_substep_s > horn_period / 16.0 {
            return Err(c.custom(
                "max_substep_s",
                shown(self.max_substep_s),
                &format!("must be at most a sixteenth of the horn period ({horn_period:.3e} s)"),
            ));
        }
        if self.horn_amplitude_m >= self.gap_m {
            return Err(c.custom(
                "horn_amplitude_m",
                shown(self.horn_amplitude_m),
                &format!("must be smaller than the gap ({} m)", self.gap_m),
            ));
        }
        if let Some(m) = &self.mount {
            m.check(c, self.max_substep_s)?;
        }
        Ok(())
    }
}

/// One of the mount's channels: `inertia` (its field), `stiffness` and `damping` (theirs).
struct Channel {
    inertia: (&'static str, f64),
    stiffness: (&'static str, f64),
    damping: (&'static str, f64),
}

/// Semi-implicit Euler on m·q̈ = F − k·q − c·q̇ with step h is stable when h·(2c/m + h·k/m) < 4 (Jury's
/// test on its characteristic polynomial λ² − (2 − a − b)·λ + (1 − a), a = h·c/m, b = h²·k/m); half of
/// that is required, so the mount's own response is not distorted by the integrator either.
fn mount_channel(c: &Checker, channel: Channel, h: f64) -> Result<(), FieldError> {
    let ((inertia_field, m), (_, k), (_, d)) =
        (channel.inertia, channel.stiffness, channel.damping);
    let growth = h * (2.0 * d / m + h * k / m);
    if growth > 2.0 {
        let (field, value) = if 2.0 * d / m >= h * k / m {
            channel.damping
        } else {
            channel.stiffness
        };
        return Err(c.custom(
            field,
            shown(value),
            &format!(
                "makes the mount unstable at the tool's {h:.3e} s sub-step: h·(2c/m + h·k/m) = \
                 {growth:.3e}, must be at most 2 (with {inertia_field} = {m})"
            ),
        ));
    }
    Ok(())
}

impl MountParams {
    /// Checks every field (under `mount` of the tool's checker `c`), and the mount's stability at the
    /// tool's longest sub-step `max_substep_s`.
    pub(crate) fn check(&self, c: &Checker, max_substep_s: f64) -> Result<(), FieldError> {
        let c = c.at("mount");
        c.positive("body_mass_kg", self.body_mass_kg)?;
        c.positive("body_inertia_kg_m2", self.body_inertia_kg_m2)?;
        c.positive("stiffness_n_per_m", self.stiffness_n_per_m)?;
        c.non_negative("damping_n_s_per_m", self.damping_n_s_per_m)?;
        c.positive(
            "torsional_stiffness_nm_per_rad",
            self.torsional_stiffness_nm_per_rad,
        )?;
        c.non_negative(
            "torsional_damping_nm_s_per_rad",
            self.torsional_damping_nm_s_per_rad,
        )?;
        let linear = Channel {
            inertia: ("body_mass_kg", self.body_mass_kg),
            stiffness: ("stiffness_n_per_m", self.stiffness_n_per_m),
            damping: ("damping_n_s_per_m", self.damping_n_s_per_m),
        };
        mount_channel(&c, linear, max_substep_s)?;
        let torsional = Channel {
            inertia: ("body_inertia_kg_m2", self.body_inertia_kg_m2),
            stiffness: (
                "torsional_stiffness_nm_per_rad",
                self.torsional_stiffness_nm_per_rad,
            ),
            damping: (
                "torsional_damping_nm_s_per_rad",
                self.torsional_damping_nm_s_per_rad,
            ),
        };
        mount_channel(&c, torsional, max_substep_s)
    }
}
