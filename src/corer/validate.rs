//! Validation of tool parameters: every check names the field (as a path inside the tool's
//! parameters, e.g. `drill.bit_mass_kg`) and the value, and says what it must be.

use super::ToolParamError;
use super::params::{
    DrillParams, Drive, FrictionLawParams, MountParams, RotaryFrictionParams,
    RotaryPercussiveParams, UltrasonicParams,
};

/// What a value must be.
#[derive(Clone, Copy)]
enum Rule {
    Positive,
    NonNegative,
    /// Closed interval.
    Within(f64, f64),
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
            format!("must lie between {lo} and {hi}"),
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
        check(tool, "drill.max_substep_s", self.max_substep_s, Positive)?;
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

impl RotaryFrictionParams {
    pub fn validate(&self) -> Result<(), ToolParamError> {
        const T: &str = "rotary_friction";
        check(T, "preload_n", self.preload_n, Rule::Positive)?;
        check(T, "rpm", self.rpm, Rule::Positive)?;
        self.drill.validate(T)?;
        if let Some(m) = &self.mount {
            m.validate(T)?;
        }
        Ok(())
    }
}

impl RotaryPercussiveParams {
    pub fn validate(&self) -> Result<(), ToolParamError> {
        const T: &str = "rotary_percussive";
        check(T, "preload_n", self.preload_n, Rule::Positive)?;
        check(T, "rpm", self.rpm, Rule::Positive)?;
        self.drill.validate(T)?;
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
        if i.substeps_per_impact == 0 {
            return Err(inconsistent(
                T,
                "impact.substeps_per_impact",
                0.0,
                "must be at least 1".into(),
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
            m.validate(T)?;
        }
        Ok(())
    }
}

impl UltrasonicParams {
    pub fn validate(&self) -> Result<(), ToolParamError> {
        use Rule::*;
        const T: &str = "ultrasonic";
        check(T, "preload_n", self.preload_n, NonNegative)?;
        check(T, "horn_frequency_hz", self.horn_frequency_hz, Positive)?;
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
        check(T, "max_substep_s", self.max_substep_s, Positive)?;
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
            m.validate(T)?;
        }
        Ok(())
    }
}

impl MountParams {
    pub(crate) fn validate(&self, tool: &'static str) -> Result<(), ToolParamError> {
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
        Ok(())
    }
}
