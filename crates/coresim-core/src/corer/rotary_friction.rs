//! The two-mass stick-slip drill of paper eqs. 1–2 (Batako's model, Fig. 3), with a drive that is either
//! an ideal constant-speed one or a motor with a torque–speed line, and optional forced impacts
//! (eqs. 7–10, see [`super::rotary_percussive`]).
//!
//! # Equations
//!
//! Coordinates are lengths along the bit circle of radius r_b, absolute (relative to the rock): drive s,
//! bit y1, lever y2. The paper writes x1 = y1 − s and x2 = y2 − s relative to the drive; with a
//! constant-speed drive the two forms are the same equations. Per eq. 1, 9:
//!
//! ```text
//! m1·ÿ1 = −k1·(y1 − s) − k2·(y1 − y2) − F_r                      (eq. 1 / 9)
//! m2·ÿ2 = −c2·(ẏ2 − ṡ) − k2·(y2 − y1) − Γ(t)                     (eq. 1 / 9; Γ only when percussive)
//! M_d·s̈ = T_m(ṡ/r_b)/r_b + k1·(y1 − s) + c2·(ẏ2 − ṡ)           (motor; M_d = J/r_b²)
//! ```
//!
//! with friction F_r from eq. 2 / 10 and the static limit f_lim = μ·(preload + Γ(t)) (eq. 10: the impact
//! adds μ·Γ to f_st = μ·preload).
//!
//! # The stick branch and its signs
//!
//! While stuck (ẏ1 = 0) the friction balances the springs: F_r = −S with S = k1·(y1 − s) + k2·(y1 − y2),
//! as long as |S| ≤ f_lim. Eq. 2 writes the stick branch as `min[S, f_st]·sgn(S)`, which would put
//! friction *along* the spring force and double it; with eq. 1's `−F_r` the consistent sign is
//! F_r = −S. We use that, and |S| (not S) in the `min`.
//!
//! # Stick/slip switching: event location, not a Karnopp band
//!
//! A Karnopp band treats |v| < Δv as stuck; it needs Δv tuned against the step and lets the bit creep at
//! up to Δv. Here the bit is held *exactly* still while stuck, and each switch is located inside the
//! sub-step where it happens: a slip ends where the bit velocity crosses zero, a stick ends where |S|
//! crosses f_lim (both by linear interpolation between the sub-step's ends); the sub-step is re-taken up
//! to that instant and finished in the new mode. This keeps the stick-slip period accurate to the
//! integrator's order at a fixed sub-step, which the sub-step-halving test measures, costs nothing
//! between switches, and leaves no tuning constant.
//!
//! Integration is explicit midpoint (RK2) on sub-steps of at most `max_substep_s`.
//!
//! # Torque on the arm
//!
//! - Constant-speed drive: the torque it delivers to the stem, r_b·(−k1·(y1 − s) − c2·(ẏ2 − ṡ)).
//! - Motor, direct drive: the torque across stator and rotor, T_m(ω) (paper section 3); the rotor's
//!   inertia lies between it and the stem torque, and smooths it.
//! - Motor behind a gearbox of ratio N: T_stem + (T_m − T_stem)/N, both referred to the output. The
//!   rotating parts' angular momentum is the rotor's J_m·N·ω, not the reflected J_m·N²·ω, so the housing
//!   passes on all but 1/N of what the rotor's inertia holds back.
//!
//! The friction on an annular bit face sums to a pure torque: the lateral force is zero.

use super::ToolLoad;
use super::friction_law::FrictionLaw;
use super::params::{DrillParams, Drive, FrictionLawParams};

/// The drive, resolved to the bit circle.
#[derive(Clone, Copy, Debug)]
pub(crate) enum DriveModel {
    /// Drive speed, m/s along the bit circle.
    ConstantSpeed { speed: f64 },
    /// Torque–speed line T(ω) = stall − slope·ω at the output shaft.
    Motor {
        /// N·m.
        stall_torque: f64,
        /// N·m per rad/s.
        slope: f64,
        /// Rotor inertia over r_b², kg.
        equivalent_mass: f64,
        /// Motor-to-stem gear ratio N ≥ 1.
        gear_ratio: f64,
    },
}

/// Forced impact pulses (eq. 7): Γ = a0·sin(π·(t − t_k)/τ) for t_k ≤ t < t_k + τ, t_k = k·period.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ImpactModel {
    /// a0, N.
    pub amplitude: f64,
    /// Pulse length τ = 1/(2f), s.
    pub duration: f64,
    /// Time between pulse starts, s.
    pub period: f64,
    /// Sub-steps across one pulse.
    pub substeps: u32,
}

/// Everything the drill needs, SI, resolved from parameters.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DrillConfig {
    pub m1: f64,
    pub m2: f64,
    pub k1: f64,
    pub k2: f64,
    pub c2: f64,
    /// Bit radius, m.
    pub radius: f64,
    /// μ, dimensionless.
    pub mu: f64,
    /// Preload, N.
    pub preload: f64,
    pub law: FrictionLaw,
    pub drive: DriveModel,
    pub impact: Option<ImpactModel>,
    /// Longest sub-step outside impacts, s.
    pub max_substep: f64,
}

impl DrillConfig {
    pub(crate) fn from_params(
        d: &DrillParams,
        preload_n: f64,
        rpm: f64,
        impact: Option<ImpactModel>,
    ) -> Self {
        let omega = rpm * std::f64::consts::TAU / 60.0;
        let drive = match &d.drive {
            Drive::ConstantSpeed => DriveModel::ConstantSpeed {
                speed: omega * d.bit_radius_m,
            },
            Drive::Motor(m) => DriveModel::Motor {
                stall_torque: m.stall_torque_nm,
                slope: (m.stall_torque_nm - m.rated_torque_nm) / omega,
                equivalent_mass: m.rotor_inertia_kg_m2 / (d.bit_radius_m * d.bit_radius_m),
                gear_ratio: m.gear_ratio,
            },
        };
        Self {
            m1: d.bit_mass_kg,
            m2: d.lever_mass_kg,
            k1: d.main_stiffness_n_per_m,
            k2: d.secondary_stiffness_n_per_m,
            c2: d.lever_damping_n_s_per_m,
            radius: d.bit_radius_m,
            mu: d.friction_coefficient,
            preload: preload_n,
            law: match d.friction_law {
                FrictionLawParams::Batako => FrictionLaw::Batako {
                    critical_speed: d.critical_speed_m_per_s,
                },
                FrictionLawParams::Coulomb { kinetic_ratio } => {
                    FrictionLaw::Coulomb { kinetic_ratio }
                }
            },
            drive,
            impact,
            max_substep: d.max_substep_s,
        }
    }
}

/// Whether the bit sticks to the rock or slides, and which way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Mode {
    Stuck,
    /// Sliding with sign(velocity) = the field (±1).
    Slipping(f64),
}

/// [s, ṡ, y1, ẏ1, y2, ẏ2]: m and m/s along the bit circle.
type Vector = [f64; 6];
const S: usize = 0;
const SD: usize = 1;
const Y1: usize = 2;
const U1: usize = 3;
const Y2: usize = 4;
const U2: usize = 5;

/// The drill's state and its integrator.
#[derive(Clone, Debug)]
pub(crate) struct DrillModel {
    cfg: DrillConfig,
    x: Vector,
    mode: Mode,
    /// Slip → stick transitions so far.
    sticks: u64,
    /// Impact pulses begun so far.
    impacts: u64,
    /// Index of the next pulse not yet counted.
    next_pulse: u64,
}

impl DrillModel {
    /// At rest, springs relaxed, bit stuck; a constant-speed drive is already at speed.
    pub(crate) fn new(cfg: DrillConfig) -> Self {
        let mut x = [0.0; 6];
        if let DriveModel::ConstantSpeed { speed } = cfg.drive {
            x[SD] = speed;
        }
        Self {
            cfg,
            x,
            mode: Mode::Stuck,
            sticks: 0,
            impacts: 0,
            next_pulse: 0,
        }
    }

    #[cfg(test)]
    pub(crate) fn mode(&self) -> Mode {
        self.mode
    }

    pub(crate) fn sticks(&self) -> u64 {
        self.sticks
    }

    pub(crate) fn impacts(&self) -> u64 {
        self.impacts
    }

    /// Stem speed, rev/min.
    pub(crate) fn drive_rpm(&self) -> f64 {
        self.x[SD] / self.cfg.radius * 60.0 / std::f64::consts::TAU
    }

    /// Bit sliding speed on the rock, m/s (signed).
    pub(crate) fn bit_speed(&self) -> f64 {
        self.x[U1]
    }

    /// Spring force on the bit that friction must hold while stuck, N (S in the module doc).
    #[inline]
    fn spring_on_bit(&self, x: &Vector) -> f64 {
        self.cfg.k1 * (x[Y1] - x[S]) + self.cfg.k2 * (x[Y1] - x[Y2])
    }

    /// Static friction limit μ·(preload + Γ), N.
    #[inline]
    fn limit(&self, gamma: f64) -> f64 {
        self.cfg.mu * (self.cfg.preload + gamma)
    }

    #[inline]
    fn motor_torque(stall_torque: f64, slope: f64, speed: f64, radius: f64) -> f64 {
        stall_torque - slope * speed / radius
    }

    #[inline]
    fn derivative(&self, x: &Vector, gamma: f64, mode: Mode) -> Vector {
        let c = &self.cfg;
        let spring1 = c.k1 * (x[Y1] - x[S]);
        let spring2 = c.k2 * (x[Y1] - x[Y2]);
        let damper = c.c2 * (x[U2] - x[SD]);
        let (v1, a1) = match mode {
            Mode::Stuck => (0.0, 0.0),
            Mode::Slipping(dir) => {
                let friction = c.law.kinetic(self.limit(gamma), x[U1].abs()) * dir;
                (x[U1], (-spring1 - spring2 - friction) / c.m1)
            }
        };
        let a2 = (spring2 - damper - gamma) / c.m2;
        let a_drive = match c.drive {
            DriveModel::ConstantSpeed { .. } => 0.0,
            DriveModel::Motor {
                stall_torque,
                slope,
                equivalent_mass,
                ..
            } => {
                let force = Self::motor_torque(stall_torque, slope, x[SD], c.radius) / c.radius;
                (force + spring1 + damper) / equivalent_mass
            }
        };
        [x[SD], a_drive, v1, a1, x[U2], a2]
    }

    /// Γ(t), N, for a pulse that began at `pulse_start` (s); zero without impacts or outside the pulse.
    #[inline]
    fn gamma(&self, t: f64, pulse_start: Option<f64>) -> f64 {
        match (self.cfg.impact, pulse_start) {
            (Some(imp), Some(t0)) => {
                let local = t - t0;
                if (0.0..=imp.duration).contains(&local) {
                    imp.amplitude * (std::f64::consts::PI * local / imp.duration).sin()
                } else {
                    0.0
                }
            }
            _ => 0.0,
        }
    }

    /// One explicit-midpoint step of length `h` from `x` at time `t` in `mode`.
    #[inline]
    fn rk2(&self, x: &Vector, t: f64, h: f64, mode: Mode, pulse: Option<f64>) -> Vector {
        let k1 = self.derivative(x, self.gamma(t, pulse), mode);
        let mut mid = *x;
        for i in 0..6 {
            mid[i] += 0.5 * h * k1[i];
        }
        let k2 = self.derivative(&mid, self.gamma(t + 0.5 * h, pulse), mode);
        let mut out = *x;
        for i in 0..6 {
            out[i] += h * k2[i];
        }
        out
    }

    /// Advances one sub-step of length `h` from time `t`, locating and crossing stick/slip switches.
    fn substep(&mut self, t: f64, h: f64, pulse: Option<f64>) {
        let mut t = t;
        let mut remaining = h;
        // A sub-step crosses at most a few switches; the bound keeps a pathological case finite.
        for _ in 0..4 {
            let end = self.rk2(&self.x, t, remaining, self.mode, pulse);
            let fraction = match self.mode {
                Mode::Slipping(dir) => {
                    let (g0, g1) = (self.x[U1] * dir, end[U1] * dir);
                    if g1 >= 0.0 {
                        None
                    } else {
                        Some(g0 / (g0 - g1))
                    }
                }
                Mode::Stuck => {
                    let g0 = self.spring_on_bit(&self.x).abs() - self.limit(self.gamma(t, pulse));
                    let g1 = self.spring_on_bit(&end).abs()
                        - self.limit(self.gamma(t + remaining, pulse));
                    if g1 <= 0.0 {
                        None
                    } else {
                        Some((-g0 / (g1 - g0)).clamp(0.0, 1.0))
                    }
                }
            };
            let Some(fraction) = fraction else {
                self.x = end;
                return;
            };
            let h1 = fraction.clamp(0.0, 1.0) * remaining;
            self.x = self.rk2(&self.x, t, h1, self.mode, pulse);
            t += h1;
            remaining -= h1;
            let spring = self.spring_on_bit(&self.x);
            let limit = self.limit(self.gamma(t, pulse));
            self.mode = match self.mode {
                Mode::Slipping(_) => {
                    self.x[U1] = 0.0;
                    if spring.abs() > limit {
                        Mode::Slipping(-spring.signum())
                    } else {
                        self.sticks += 1;
                        Mode::Stuck
                    }
                }
                Mode::Stuck => Mode::Slipping(-spring.signum()),
            };
            if remaining <= 0.0 {
                return;
            }
        }
        self.x = self.rk2(&self.x, t, remaining, self.mode, pulse);
    }

    /// Load on the arm now (after a sub-step ending at `t`).
    fn load(&self, t: f64, pulse: Option<f64>) -> ToolLoad {
        let c = &self.cfg;
        let gamma = self.gamma(t, pulse);
        // Torque the drive delivers to the stem (spring k1 and dashpot c2 at the drive).
        let stem = c.radius * (-c.k1 * (self.x[Y1] - self.x[S]) - c.c2 * (self.x[U2] - self.x[SD]));
        let torque = match c.drive {
            DriveModel::ConstantSpeed { .. } => stem,
            DriveModel::Motor {
                stall_torque,
                slope,
                gear_ratio,
                ..
            } => {
                let motor = Self::motor_torque(stall_torque, slope, self.x[SD], c.radius);
                stem + (motor - stem) / gear_ratio
            }
        };
        ToolLoad {
            axial_force_n: c.preload + gamma,
            lateral_force_n: [0.0, 0.0],
            torque_nm: torque,
        }
    }

    /// Advances from `t0` by `dt` seconds, calling `sink(h, load)` after each sub-step of length h.
    /// Sub-steps are at most `max_substep` long, and across each impact pulse exactly `substeps` long.
    pub(crate) fn advance(&mut self, t0: f64, dt: f64, sink: &mut impl FnMut(f64, &ToolLoad)) {
        let t1 = t0 + dt;
        let mut t = t0;
        while t < t1 {
            let (segment_end, pulse, h_max) = match self.cfg.impact {
                None => (t1, None, self.cfg.max_substep),
                Some(imp) => self.impact_segment(t, &imp),
            };
            // Rounding at a pulse boundary can leave an empty segment: never stall on one.
            let end = if segment_end > t {
                segment_end.min(t1)
            } else {
                (t + h_max).min(t1)
            };
            let n = ((end - t) / h_max - 1e-9).ceil().max(1.0);
            let h = (end - t) / n;
            for i in 0..n as u32 {
                let ts = t + f64::from(i) * h;
                self.substep(ts, h, pulse);
                sink(h, &self.load(ts + h, pulse));
            }
            t = end;
        }
    }

    /// The stretch of time from `t` that is uniformly inside or outside one impact pulse: its end, the
    /// pulse's start time if inside, and the longest sub-step to use. Counts pulses as they begin.
    fn impact_segment(&mut self, t: f64, imp: &ImpactModel) -> (f64, Option<f64>, f64) {
        let mut k = (t / imp.period).floor().max(0.0);
        if (k + 1.0) * imp.period <= t {
            k += 1.0; // the division rounded down across a pulse start
        }
        let start = k * imp.period;
        if t < start {
            // The division rounded up: `t` lies just before pulse k.
            (start, None, self.cfg.max_substep)
        } else if t < start + imp.duration {
            let index = k as u64;
            if index >= self.next_pulse {
                self.impacts += 1;
                self.next_pulse = index + 1;
            }
            (
                start + imp.duration,
                Some(start),
                imp.duration / f64::from(imp.substeps),
            )
        } else {
            (start + imp.period, None, self.cfg.max_substep)
        }
    }
}

#[cfg(test)]
mod tests;
