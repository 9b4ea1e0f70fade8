//! What a scenario file (or `coresim tool`) says about a coring tool: parameters in SI units, each with
//! the paper's value or, where the paper gives none, the value chosen here and why.
//!
//! Every struct is `#[serde(default, deny_unknown_fields)]`, so a RON file names only what it changes:
//! `RotaryPercussive((preload_n: 50.0, drill: (bit_mass_kg: 0.2)))`.
//!
//! # Calibration of the two-mass drill (paper section 3, "Rotary-Friction Coring Tool Model")
//!
//! The paper gives no m1, m2, k1, k2, c2 or v_cr; it chose values so that the Honeybee Mini-Corer model
//! gives "about 200 RPM", a 155 N preload and a 2 N·m average torque, and says the choice is not unique.
//! The values here were chosen the same way, with these aims (each checked in `tests/it/corer_claims.rs`):
//! - at 200 RPM the bit speed (0.52 m/s) is below v_cr = 1.25 m/s, on the falling branch of eq. 2, and
//!   the drill settles into a stick-slip limit cycle (83 Hz);
//! - at the percussive tool's 800 RPM (2.1 m/s, above v_cr) the bit slides steadily on the rising
//!   branch, and its oscillation on k1 is underdamped by the friction slope (2·√(m1·k1) = 447 N·s/m
//!   against μ·155 N·(u² − 1)/v_cr ≈ 180 N·s/m, u = v/v_cr), so the ringing after an impact, and the
//!   start-up, die out at a rate that grows with preload;
//! - the lever (k2, m2, c2) is near critically damped and quick (≈ 2 ms), so it does not hide the above;
//! - the mean arm torque is 2.0 N·m at 200 RPM and 155 N. With everything else fixed, the friction
//!   coefficient is the one calibrated number: μ = 0.815 gives 1.998 N·m (1 s run, steady part).
//!
//! The bit radius converts the paper's linear model to rotation: v = ω·r_b, torque = r_b·force. The
//! paper's torque comes from friction alone, so 2 N·m at 155 N fixes μ·r_b ≈ 0.02 m (mean friction is
//! 0.63·f_st in the limit cycle): a large effective radius or μ for a small core bit, since the model
//! lumps cutting resistance into friction. We take r_b = 25 mm and μ = 0.815.
//!
//! The motor's torque–speed line is rated at 2 N·m at the tool's rpm, so the calibrated drill also turns
//! at its 200 RPM on average (for a linear line, mean torque and mean speed fix each other).

use serde::{Deserialize, Serialize};

/// Two-mass stick-slip drill of paper eqs. 1–2 (Fig. 3), shared by the rotary-friction and
/// rotary-percussive tools (the paper: "all the conditions and parameters used in this model are the
/// same as the ones used for the rotary-friction model").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DrillParams {
    /// Coefficient of friction between bit and rock, μ (dimensionless); f_st = μ·preload (paper eq. 4
    /// writes μ·m1·g; the preload is what presses the bit). Default 0.815: the calibrated value (module
    /// doc). Change it for another rock or bit.
    pub friction_coefficient: f64,
    /// Effective friction radius of the bit face, r_b, m: turns the drive's rotation into the linear
    /// speed of eq. 1 and the friction force into torque. Default 0.025 m (module doc).
    pub bit_radius_m: f64,
    /// Critical sliding speed v_cr of the friction law (eq. 2), m/s: friction falls from f_st at rest to
    /// f_st/3 at v_cr, then rises again. Default 1.25 m/s, between the bit speeds at 200 RPM (0.52 m/s,
    /// stick-slip) and 800 RPM (2.1 m/s, steady sliding). Used by [`FrictionLawParams::Batako`] only.
    pub critical_speed_m_per_s: f64,
    /// How kinetic friction depends on the sliding speed. Default [`FrictionLawParams::Batako`], the
    /// paper's eq. 2.
    pub friction_law: FrictionLawParams,
    /// Equivalent mass of the bit tip, m1, kg (bit-head inertia / r_b²). Default 0.5 kg
    /// (3.1·10⁻⁴ kg·m²).
    pub bit_mass_kg: f64,
    /// Mass of the lever (percussive: striker), m2, kg. Default 0.05 kg.
    pub lever_mass_kg: f64,
    /// Main spring k1 (stem and drive train, drive to bit), N/m along the bit circle
    /// (torsional stiffness = k1·r_b²). Default 10⁵ N/m (62.5 N·m/rad; 71 Hz with m1).
    pub main_stiffness_n_per_m: f64,
    /// Secondary spring k2 (bit to lever), N/m. Default 2·10⁴ N/m (100 Hz with m2).
    pub secondary_stiffness_n_per_m: f64,
    /// Dashpot c2 (lever to drive), N·s/m. Default 50 N·s/m (damping ratio 0.8 with k2, m2).
    pub lever_damping_n_s_per_m: f64,
    /// What turns the stem: an ideal constant-speed drive or a motor with a torque–speed line.
    pub drive: Drive,
    /// Longest integration sub-step, s. Default 20 µs (the fastest spring mode has a 10 ms period;
    /// impacts are sub-stepped separately, see [`ImpactParams::substeps_per_impact`]).
    pub max_substep_s: f64,
}

impl Default for DrillParams {
    fn default() -> Self {
        Self {
            friction_coefficient: 0.815,
            bit_radius_m: 0.025,
            critical_speed_m_per_s: 1.25,
            friction_law: FrictionLawParams::Batako,
            bit_mass_kg: 0.5,
            lever_mass_kg: 0.05,
            main_stiffness_n_per_m: 1.0e5,
            secondary_stiffness_n_per_m: 2.0e4,
            lever_damping_n_s_per_m: 50.0,
            drive: Drive::default(),
            max_substep_s: 20.0e-6,
        }
    }
}

/// Kinetic friction between bit and rock while the bit slides; either way the bit sticks while the
/// spring force on it stays within the static limit f_st = μ·preload (plus μ·Γ during an impact).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum FrictionLawParams {
    /// Batako's law, paper eq. 2: f_st·(1 − |v|/v_cr + |v|³/(3·v_cr³)), with v_cr =
    /// [`DrillParams::critical_speed_m_per_s`]. Falls to f_st/3 at v_cr (which drives stick-slip), then
    /// rises again.
    Batako,
    /// Plain Coulomb friction: `kinetic_ratio`·f_st at any sliding speed, e.g.
    /// `Coulomb(kinetic_ratio: 0.6)`. The textbook stick-slip oscillator, whose limit cycle is known in
    /// closed form (`tests/it/corer_coulomb.rs`).
    Coulomb {
        /// Kinetic over static friction, dimensionless, in (0, 1].
        kinetic_ratio: f64,
    },
}

/// The drive that turns the stem (paper Fig. 3, element 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Drive {
    /// The paper's Fig. 3 drive: exactly the tool's `rpm`, whatever the load. The arm holds the torque
    /// the drive delivers to the stem (spring k1 and dashpot c2).
    ConstantSpeed,
    /// A motor (with its gearbox) whose torque falls linearly with speed; the rotor starts at rest.
    /// The arm holds the torque across stator and rotor (paper: "the torque delivered across the
    /// stator–rotor interface is actually the torque that the robotic arm needs to provide").
    Motor(MotorParams),
}

impl Default for Drive {
    fn default() -> Self {
        Drive::Motor(MotorParams::default())
    }
}

/// A linear torque–speed line through (0, stall torque) and (tool `rpm`, rated torque), at the output.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotorParams {
    /// Output torque at zero speed, N·m. Default 10 N·m.
    pub stall_torque_nm: f64,
    /// Output torque at which the motor turns at the tool's `rpm`, N·m. Default 2 N·m (the Mini-Corer's
    /// average torque, so the calibrated drill runs at its 200 RPM).
    pub rated_torque_nm: f64,
    /// Rotor (and gear) inertia seen at the output shaft, kg·m². Default 10⁻³ kg·m², a direct-drive
    /// torque motor of about 10 cm across. A much lighter rotor lets the drive follow the bit, whose
    /// sliding then stays steady at 200 RPM instead of sticking and slipping.
    pub rotor_inertia_kg_m2: f64,
    /// Gear ratio N between motor and stem (≥ 1). Default 1: direct drive, for which the arm holds the
    /// torque across stator and rotor, as the paper says. Behind a gearbox the housing also takes the
    /// gears' reaction, and the arm holds T_stem + (T_motor − T_stem)/N (both at the output): nearly the
    /// stem torque itself for large N, since the fast rotor's angular momentum is then small.
    pub gear_ratio: f64,
}

impl Default for MotorParams {
    fn default() -> Self {
        Self {
            stall_torque_nm: 10.0,
            rated_torque_nm: 2.0,
            rotor_inertia_kg_m2: 1.0e-3,
            gear_ratio: 1.0,
        }
    }
}

/// Rotary-friction corer (Honeybee Mini-Corer), paper eqs. 1–2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotaryFrictionParams {
    /// Axial preload of the bit on the rock, N; also felt by the arm, taken as constant (paper). 155 N.
    pub preload_n: f64,
    /// Stem speed, rev/min (constant-speed drive: exact; motor: the speed at its rated torque). 200.
    pub rpm: f64,
    pub drill: DrillParams,
    /// A compliant mount between tool and arm (paper section 6); `None`: rigidly held.
    pub mount: Option<MountParams>,
}

impl Default for RotaryFrictionParams {
    fn default() -> Self {
        Self {
            preload_n: 155.0,
            rpm: 200.0,
            drill: DrillParams::default(),
            mount: None,
        }
    }
}

/// Rotary-percussive corer, paper eqs. 7–10: the same drill plus forced impacts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotaryPercussiveParams {
    /// Axial preload, N. 155 N (paper Fig. 6; Fig. 7 uses 50 N).
    pub preload_n: f64,
    /// Stem speed, rev/min. 800 (paper: "the rotation speed of the stem is about 800 RPM").
    pub rpm: f64,
    pub drill: DrillParams,
    pub impact: ImpactParams,
    pub mount: Option<MountParams>,
}

impl Default for RotaryPercussiveParams {
    fn default() -> Self {
        Self {
            preload_n: 155.0,
            rpm: 800.0,
            drill: DrillParams::default(),
            impact: ImpactParams::default(),
            mount: None,
        }
    }
}

impl RotaryPercussiveParams {
    /// Time between impacts, s (eq. 7: 0.025 s at 800 RPM and 3 per revolution).
    pub fn impact_period_s(&self) -> f64 {
        60.0 / (self.rpm * f64::from(self.impact.per_revolution))
    }
}

/// The forced impacts of paper eq. 7: half-sine pulses Γ(t) = a0·sin(2πf·t) from a cam on the stem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ImpactParams {
    /// Pulse amplitude a0, N. 200 N (paper).
    pub amplitude_n: f64,
    /// Pulse frequency f, Hz; the pulse is one half-period, 1/(2f), long. 5000 Hz (paper), i.e. 0.1 ms.
    pub frequency_hz: f64,
    /// Impacts per stem revolution (cam lobes). 3 (paper).
    pub per_revolution: u32,
    /// Integration sub-steps across one pulse. Default 20 (5 µs each at 5 kHz).
    pub substeps_per_impact: u32,
}

impl Default for ImpactParams {
    fn default() -> Self {
        Self {
            amplitude_n: 200.0,
            frequency_hz: 5000.0,
            per_revolution: 3,
            substeps_per_impact: 20,
        }
    }
}

/// Ultrasonic drill/corer (USDC), paper section 3 and Table 1, after Bao et al. (the paper's ref. 4).
///
/// The horn (transducer, horn and housing) hangs from the arm on a spring and vibrates at its tip; a free
/// mass hops between the horn tip and the top of the drill stem; the stem rests on the rock. The arm
/// feels the spring (paper: "the reaction force can be calculated with the location of the ultrasonic
/// horn and the spring constant").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UltrasonicParams {
    /// Spring force on the horn toward the rock at its starting position, N. The paper states none;
    /// default 8 N, chosen (as the drill's unknowns were) so that the free mass hops at about the paper's
    /// 1 kHz. USDCs are run at a few newtons, which is their selling point.
    pub preload_n: f64,
    /// Horn resonance, Hz. 22 500 Hz (Table 1).
    pub horn_frequency_hz: f64,
    /// Horn-tip vibration amplitude, m. Not in the paper; default 10 µm (tip speed amplitude 1.4 m/s).
    pub horn_amplitude_m: f64,
    /// Moving mass on the spring, kg: Table 1's 0.3 kg device less the drill stem (about 0.05 kg, resting
    /// on the rock) and the free mass. Default 0.25 kg.
    pub horn_mass_kg: f64,
    /// Free mass, kg. 2 g (Table 1).
    pub free_mass_kg: f64,
    /// Gap between horn tip (at rest) and stem top at the start, m: the free mass's travel. Default 1 mm,
    /// about where the horn settles under the default preload.
    pub gap_m: f64,
    /// Stiffness of the spring from arm to horn, N/m. Default 2000 N/m (14 Hz with the horn).
    pub spring_stiffness_n_per_m: f64,
    /// Damping in parallel with that spring, N·s/m. Default 20 N·s/m (damping ratio 0.45 with the
    /// spring alone).
    pub spring_damping_n_s_per_m: f64,
    /// Coefficient of restitution, free mass on horn tip. Default 0.9 (steel on titanium).
    pub horn_restitution: f64,
    /// Coefficient of restitution, free mass on stem (the rest of its energy goes to the rock). 0.5.
    pub stem_restitution: f64,
    /// Electrical power, W. 40 W (Table 1). Not an input to the dynamics; the mechanical power the horn
    /// gives the free mass is reported and must stay below it.
    pub power_w: f64,
    /// Longest integration sub-step, s. Default 1 µs (44 per horn period).
    pub max_substep_s: f64,
    pub mount: Option<MountParams>,
}

impl Default for UltrasonicParams {
    fn default() -> Self {
        Self {
            preload_n: 8.0,
            horn_frequency_hz: 22_500.0,
            horn_amplitude_m: 10.0e-6,
            horn_mass_kg: 0.25,
            free_mass_kg: 0.002,
            gap_m: 1.0e-3,
            spring_stiffness_n_per_m: 2000.0,
            spring_damping_n_s_per_m: 20.0,
            horn_restitution: 0.9,
            stem_restitution: 0.5,
            power_w: 40.0,
            max_substep_s: 1.0e-6,
            mount: None,
        }
    }
}

/// The compliant mount of the paper's testbed (section 6): the tool body on a spring–damper to the arm.
/// Translation (axial and both lateral directions alike) and rotation about the tool axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MountParams {
    /// Tool body mass, kg. Default 2 kg.
    pub body_mass_kg: f64,
    /// Tool body inertia about the tool axis, kg·m². Default 2·10⁻³ kg·m².
    pub body_inertia_kg_m2: f64,
    /// Translational stiffness, N/m. Default 2·10⁴ N/m (16 Hz with the body).
    pub stiffness_n_per_m: f64,
    /// Translational damping, N·s/m. Default 120 N·s/m (damping ratio 0.3).
    pub damping_n_s_per_m: f64,
    /// Torsional stiffness about the tool axis, N·m/rad. Default 20 N·m/rad (16 Hz with the body).
    pub torsional_stiffness_nm_per_rad: f64,
    /// Torsional damping, N·m·s/rad. Default 0.12 (damping ratio 0.3).
    pub torsional_damping_nm_s_per_rad: f64,
}

impl Default for MountParams {
    fn default() -> Self {
        Self {
            body_mass_kg: 2.0,
            body_inertia_kg_m2: 2.0e-3,
            stiffness_n_per_m: 2.0e4,
            damping_n_s_per_m: 120.0,
            torsional_stiffness_nm_per_rad: 20.0,
            torsional_damping_nm_s_per_rad: 0.12,
        }
    }
}
