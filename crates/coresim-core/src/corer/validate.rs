//! Validation of tool parameters: every check names the field (as a path inside the tool's
//! parameters, e.g. `drill.bit_mass_kg`) and the value, and says what it must be.

use super::ToolParamError;
use super::params::{
    DrillParams, Drive, FrictionLawParams, MountParams, RotaryFrictionParams,
    RotaryPercussiveParams, UltrasonicParams,
};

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

/// What a value must be.
#[derive(Clone, Copy)]
enum Rule {
    Positive,
    NonNegative,
    /// Closed interval.
    Within(f64, f64),
    /// At least this, finite.
    AtLeast(f64),
}

fn check(
    tool: &'static str,
    field: &'static str,
    value: f64,
    rule: Rule,
) -> Result<(), ToolParamError> {
    let (ok, reason) = match rule {
        Rule::Positive => (
            value.is_finite() && value > 0.0,
            "must be finite and greater than zero".into(),
        ),
        Rule::NonNegative => (
            value.is_finite() && value >= 0.0,
            "must be finite and not negative".into(),
        ),
        Rule::Within(lo, hi) => (
            value.is_finite() && (lo..=hi).contains(&value),
            format!(
                "must lie between {} and {}",
                crate::number::shown(lo),
                crate::number::shown(hi)
            ),
        ),
        Rule::AtLeast(lo) => (
            value.is_finite() && value >= lo,
            format!("must be finite and at least {}", crate::number::shown(lo)),
        ),
    };
    if ok {
        Ok(())
    } else {
        Err(ToolParamError::Invalid {
            tool,
            field,
            value,
            reason,
        })
    }
}

fn inconsistent(
    tool: &'static str,
    field: &'static str,
    value: f64,
    reason: String,
) -> ToolParamError {
    ToolParamError::Invalid {
        tool,
        field,
        value,
        reason,
    }
}

impl DrillParams {
    pub(crate) fn validate(&self, tool: &'static str) -> Result<(), ToolParamError> {
        use Rule::*;
        check(
            tool,
            "drill.friction_coefficient",
            self.friction_coefficient,
            Positive,
        )?;
        check(tool, "drill.bit_radius_m", self.bit_radius_m, Positive)?;
        check(
            tool,
            "drill.critical_speed_m_per_s",
            self.critical_speed_m_per_s,
            Positive,
        )?;
        if let FrictionLawParams::Coulomb { kinetic_ratio } = self.friction_law {
            let field = "drill.friction_law.kinetic_ratio";
            check(tool, field, kinetic_ratio, Positive)?;
            check(tool, field, kinetic_ratio, Within(0.0, 1.0))?;
        }
        check(tool, "drill.bit_mass_kg", self.bit_mass_kg, Positive)?;
        check(tool, "drill.lever_mass_kg", self.lever_mass_kg, Positive)?;
        check(
            tool,
            "drill.main_stiffness_n_per_m",
            self.main_stiffness_n_per_m,
            Positive,
        )?;
        check(
            tool,
            "drill.secondary_stiffness_n_per_m",
            self.secondary_stiffness_n_per_m,
            NonNegative,
        )?;
        check(
            tool,
            "drill.lever_damping_n_s_per_m",
            self.lever_damping_n_s_per_m,
            NonNegative,
        )?;
        check(
            tool,
            "drill.max_substep_s",
            self.max_substep_s,
            AtLeast(MIN_SUBSTEP_S),
        )?;
        // The explicit integrator needs ≥ 10 sub-steps per period of the fastest spring–mass mode.
        let m_min = self.bit_mass_kg.min(self.lever_mass_kg);
        let k_sum = self.main_stiffness_n_per_m + self.secondary_stiffness_n_per_m;
        let fastest_period = std::f64::consts::TAU * (m_min / k_sum).sqrt();
        if self.max_substep_s > fastest_period / 10.0 {
            return Err(inconsistent(
                tool,
                "drill.max_substep_s",
                self.max_substep_s,
                format!(
                    "must be at most a tenth of the fastest spring period ({fastest_period:.3e} s)"
                ),
            ));
        }
        if let Drive::Motor(m) = &self.drive {
            check(
                tool,
                "drill.drive.stall_torque_nm",
                m.stall_torque_nm,
                Positive,
            )?;
            check(
                tool,
                "drill.drive.rated_torque_nm",
                m.rated_torque_nm,
                Positive,
            )?;
            check(
                tool,
                "drill.drive.rotor_inertia_kg_m2",
                m.rotor_inertia_kg_m2,
                Positive,
            )?;
            if !(m.gear_ratio.is_finite() && m.gear_ratio >= 1.0) {
                return Err(inconsistent(
                    tool,
                    "drill.drive.gear_ratio",
                    m.gear_ratio,
                    "must be finite and at least 1".into(),
                ));
            }
            if m.rated_torque_nm >= m.stall_torque_nm {
                return Err(inconsistent(
                    tool,
                    "drill.drive.rated_torque_nm",
                    m.rated_torque_nm,
                    format!("must be below the stall torque ({} N·m)", m.stall_torque_nm),
                ));
            }
        }
        Ok(())
    }
}

/// The motor's torque–speed line acts on the rotor as a damper of `slope = (stall − rated)/ω` (N·m·s/rad,
/// ω the tool's speed in rad/s); the explicit sub-step h keeps it stable for h·slope/J < 2, and half of
/// that is required. Slow tools make the line steep: this is what bounds `rpm` from below.
fn drive_stability(
    tool: &'static str,
    rpm: f64,
    drill: &DrillParams,
) -> Result<(), ToolParamError> {
    let Drive::Motor(m) = &drill.drive else {
        return Ok(());
    };
    let omega = rpm * std::f64::consts::TAU / 60.0;
    let slope = (m.stall_torque_nm - m.rated_torque_nm) / omega;
    let growth = drill.max_substep_s * slope / m.rotor_inertia_kg_m2;
    if growth > 1.0 {
        return Err(inconsistent(
            tool,
            "rpm",
            rpm,
            format!(
                "makes the drive's torque–speed line too steep for the {} s sub-step: slope \
                 (stall − rated)/ω = {slope:.3e} N·m·s/rad on the {} kg·m² rotor gives h·slope/J = \
                 {growth:.3}, must be \
                 at most 1; raise rpm or drill.drive.rotor_inertia_kg_m2, or lower drill.max_substep_s",
                crate::number::shown(drill.max_substep_s),
                crate::number::shown(m.rotor_inertia_kg_m2),
            ),
        ));
    }
    Ok(())
}

impl RotaryFrictionParams {
    pub fn validate(&self) -> Result<(), ToolParamError> {
        const T: &str = "rotary_friction";
        check(T, "preload_n", self.preload_n, Rule::Positive)?;
        check(
            T,
            "preload_n",
            self.preload_n,
            Rule::Within(0.0, MAX_PRELOAD_N),
        )?;
        check(T, "rpm", self.rpm, Rule::Positive)?;
        check(T, "rpm", self.rpm, Rule::Within(0.0, MAX_RPM))?;
        self.drill.validate(T)?;
        drive_stability(T, self.rpm, &self.drill)?;
        if let Some(m) = &self.mount {
            m.validate(T, self.drill.max_substep_s)?;
        }
        Ok(())
    }
}

impl RotaryPercussiveParams {
    pub fn validate(&self) -> Result<(), ToolParamError> {
        const T: &str = "rotary_percussive";
        check(T, "preload_n", self.preload_n, Rule::Positive)?;
        check(
            T,
            "preload_n",
            self.preload_n,
            Rule::Within(0.0, MAX_PRELOAD_N),
        )?;
        check(T, "rpm", self.rpm, Rule::Positive)?;
        check(T, "rpm", self.rpm, Rule::Within(0.0, MAX_RPM))?;
        self.drill.validate(T)?;
        drive_stability(T, self.rpm, &self.drill)?;
        let i = &self.impact;
        check(T, "impact.amplitude_n", i.amplitude_n, Rule::NonNegative)?;
        check(T, "impact.frequency_hz", i.frequency_hz, Rule::Positive)?;
        if i.per_revolution == 0 {
            return Err(inconsistent(
                T,
                "impact.per_revolution",
                0.0,
                "must be at least 1".into(),
            ));
        }
        if i.per_revolution > MAX_IMPACTS_PER_REVOLUTION {
            return Err(inconsistent(
                T,
                "impact.per_revolution",
                f64::from(i.per_revolution),
                format!("must be at most {MAX_IMPACTS_PER_REVOLUTION}"),
            ));
        }
        if !(1..=MAX_SUBSTEPS_PER_IMPACT).contains(&i.substeps_per_impact) {
            return Err(inconsistent(
                T,
                "impact.substeps_per_impact",
                f64::from(i.substeps_per_impact),
                format!("must be in 1..={MAX_SUBSTEPS_PER_IMPACT}"),
            ));
        }
        let per_s =
            self.rpm / 60.0 * f64::from(i.per_revolution) * f64::from(i.substeps_per_impact);
        if per_s > MAX_IMPACT_SUBSTEPS_PER_S {
            return Err(inconsistent(
                T,
                "impact.substeps_per_impact",
                f64::from(i.substeps_per_impact),
                format!(
                    "gives {per_s:.3e} impact sub-steps per second (rpm/60 · per_revolution · \
                     substeps_per_impact), more than {MAX_IMPACT_SUBSTEPS_PER_S:e}"
                ),
            ));
        }
        let period = 60.0 / (self.rpm * f64::from(i.per_revolution));
        let pulse = 0.5 / i.frequency_hz;
        if pulse >= period {
            return Err(inconsistent(
                T,
                "impact.frequency_hz",
                i.frequency_hz,
                format!(
                    "gives a {pulse:.3e} s pulse, not shorter than the {period:.3e} s between impacts"
                ),
            ));
        }
        if let Some(m) = &self.mount {
            m.validate(T, self.drill.max_substep_s)?;
        }
        Ok(())
    }
}

impl UltrasonicParams {
    pub fn validate(&self) -> Result<(), ToolParamError> {
        use Rule::*;
        const T: &str = "ultrasonic";
        check(T, "preload_n", self.preload_n, Within(0.0, MAX_PRELOAD_N))?;
        check(T, "horn_frequency_hz", self.horn_frequency_hz, Positive)?;
        check(
            T,
            "horn_frequency_hz",
            self.horn_frequency_hz,
            Within(0.0, MAX_HORN_FREQUENCY_HZ),
        )?;
        check(T, "horn_amplitude_m", self.horn_amplitude_m, NonNegative)?;
        check(T, "horn_mass_kg", self.horn_mass_kg, Positive)?;
        check(T, "free_mass_kg", self.free_mass_kg, Positive)?;
        check(T, "gap_m", self.gap_m, Positive)?;
        check(
            T,
            "spring_stiffness_n_per_m",
            self.spring_stiffness_n_per_m,
            Positive,
        )?;
        check(
            T,
            "spring_damping_n_s_per_m",
            self.spring_damping_n_s_per_m,
            NonNegative,
        )?;
        check(
            T,
            "horn_restitution",
            self.horn_restitution,
            Within(0.0, 1.0),
        )?;
        check(
            T,
            "stem_restitution",
            self.stem_restitution,
            Within(0.0, 1.0),
        )?;
        check(T, "power_w", self.power_w, Positive)?;
        check(
            T,
            "max_substep_s",
            self.max_substep_s,
            AtLeast(MIN_SUBSTEP_S),
        )?;
        let horn_period = 1.0 / self.horn_frequency_hz;
        if self.max_substep_s > horn_period / 16.0 {
            return Err(inconsistent(
                T,
                "max_substep_s",
                self.max_substep_s,
                format!("must be at most a sixteenth of the horn period ({horn_period:.3e} s)"),
            ));
        }
        if self.horn_amplitude_m >= self.gap_m {
            return Err(inconsistent(
                T,
                "horn_amplitude_m",
                self.horn_amplitude_m,
                format!("must be smaller than the gap ({} m)", self.gap_m),
            ));
        }
        if let Some(m) = &self.mount {
            m.validate(T, self.max_substep_s)?;
        }
        Ok(())
    }
}

/// Semi-implicit Euler on m·q̈ = F − k·q − c·q̇ with step h is stable when h·(2c/m + h·k/m) < 4 (Jury's
/// test on its characteristic polynomial λ² − (2 − a − b)·λ + (1 − a), a = h·c/m, b = h²·k/m); half of
/// that is required, so the mount's own response is not distorted by the integrator either.
fn mount_channel(
    tool: &'static str,
    fields: [&'static str; 3],
    inertia: f64,
    stiffness: f64,
    damping: f64,
    h: f64,
) -> Result<(), ToolParamError> {
    let growth = h * (2.0 * damping / inertia + h * stiffness / inertia);
    if growth > 2.0 {
        let [inertia_field, stiffness_field, damping_field] = fields;
        let field = if 2.0 * damping / inertia >= h * stiffness / inertia {
            damping_field
        } else {
            stiffness_field
        };
        let value = if field == damping_field {
            damping
        } else {
            stiffness
        };
        return Err(inconsistent(
            tool,
            field,
            value,
            format!(
                "makes the mount unstable at the tool's {h:.3e} s sub-step: h·(2c/m + h·k/m) = \
                 {growth:.3e}, must be at most 2 (with {inertia_field} = {inertia})"
            ),
        ));
    }
    Ok(())
}

impl MountParams {
    /// Checks every field, and the mount's stability at the tool's longest sub-step `max_substep_s`.
    pub(crate) fn validate(
        &self,
        tool: &'static str,
        max_substep_s: f64,
    ) -> Result<(), ToolParamError> {
        use Rule::*;
        check(tool, "mount.body_mass_kg", self.body_mass_kg, Positive)?;
        check(
            tool,
            "mount.body_inertia_kg_m2",
            self.body_inertia_kg_m2,
            Positive,
        )?;
        check(
            tool,
            "mount.stiffness_n_per_m",
            self.stiffness_n_per_m,
            Positive,
        )?;
        check(
            tool,
            "mount.damping_n_s_per_m",
            self.damping_n_s_per_m,
            NonNegative,
        )?;
        check(
            tool,
            "mount.torsional_stiffness_nm_per_rad",
            self.torsional_stiffness_nm_per_rad,
            Positive,
        )?;
        check(
            tool,
            "mount.torsional_damping_nm_s_per_rad",
            self.torsional_damping_nm_s_per_rad,
            NonNegative,
        )?;
        mount_channel(
            tool,
            [
                "mount.body_mass_kg",
                "mount.stiffness_n_per_m",
                "mount.damping_n_s_per_m",
            ],
            self.body_mass_kg,
            self.stiffness_n_per_m,
            self.damping_n_s_per_m,
            max_substep_s,
        )?;
        mount_channel(
            tool,
            [
                "mount.body_inertia_kg_m2",
                "mount.torsional_stiffness_nm_per_rad",
                "mount.torsional_damping_nm_s_per_rad",
            ],
            self.body_inertia_kg_m2,
            self.torsional_stiffness_nm_per_rad,
            self.torsional_damping_nm_s_per_rad,
            max_substep_s,
        )?;
        Ok(())
    }
}
