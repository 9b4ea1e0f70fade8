//! Compliant mount between tool and arm (paper section 6: "a compliant mount was used between the tool
//! and force–torque sensor to minimize vibration from the tool to the arm").
//!
//! The tool body (mass m, inertia I about the tool axis) hangs from the arm on a spring–damper in each
//! direction. The tool's own load F_tool (what a rigidly held tool would put on the arm) acts on the body;
//! the arm feels the mount, F_arm = k·q + c·q̇, where q is the body's deflection toward the load:
//!
//! ```text
//! m·q̈ = F_tool − k·q − c·q̇        (axial and both lateral directions: m, k, c)
//! I·φ̈ = T_tool − k_φ·φ − c_φ·φ̇    (about the tool axis)
//! ```
//!
//! Each channel is a second-order low-pass filter with unit gain at zero frequency: it keeps the mean load
//! (over a long run the body does not keep accelerating) and cuts content above √(k/m). The mount starts
//! at rest under the tool's first load, so a steady load passes through with no start-up transient.
//! Semi-implicit Euler, stepped with the tool's own sub-steps.

use super::ToolLoad;
use super::params::MountParams;

/// One mass–spring–damper channel.
#[derive(Clone, Copy, Debug)]
struct Channel {
    /// Mass (kg) or inertia (kg·m²).
    inertia: f64,
    stiffness: f64,
    damping: f64,
    /// Deflection (m or rad) and its rate.
    q: f64,
    rate: f64,
}

impl Channel {
    fn new(inertia: f64, stiffness: f64, damping: f64, initial_load: f64) -> Self {
        Self {
            inertia,
            stiffness,
            damping,
            q: initial_load / stiffness,
            rate: 0.0,
        }
    }

    #[inline]
    fn step(&mut self, h: f64, load: f64) -> f64 {
        let transmitted = self.stiffness * self.q + self.damping * self.rate;
        self.rate += h * (load - transmitted) / self.inertia;
        self.q += h * self.rate;
        self.stiffness * self.q + self.damping * self.rate
    }
}

/// The mount's state: four channels (axial, lateral y, lateral z, torque).
#[derive(Clone, Debug)]
pub struct Mount {
    channels: [Channel; 4],
}

impl Mount {
    /// At rest, already deflected by `initial` (the tool's load at the start).
    pub fn new(p: &MountParams, initial: &ToolLoad) -> Self {
        let linear = |f| Channel::new(p.body_mass_kg, p.stiffness_n_per_m, p.damping_n_s_per_m, f);
        Self {
            channels: [
                linear(initial.axial_force_n),
                linear(initial.lateral_force_n[0]),
                linear(initial.lateral_force_n[1]),
                Channel::new(
                    p.body_inertia_kg_m2,
                    p.torsional_stiffness_nm_per_rad,
                    p.torsional_damping_nm_s_per_rad,
                    initial.torque_nm,
                ),
            ],
        }
    }

    /// Steps `h` seconds under the tool load `tool`; returns the load the arm feels.
    #[inline]
    pub fn step(&mut self, h: f64, tool: &ToolLoad) -> ToolLoad {
        let [a, y, z, t] = &mut self.channels;
        ToolLoad {
            axial_force_n: a.step(h, tool.axial_force_n),
            lateral_force_n: [
                y.step(h, tool.lateral_force_n[0]),
                z.step(h, tool.lateral_force_n[1]),
            ],
            torque_nm: t.step(h, tool.torque_nm),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed form: a sinusoidal force at ω comes through with the transmissibility
    /// |k + i·c·ω| / |k − m·ω² + i·c·ω|.
    #[test]
    fn sinusoidal_load_is_transmitted_with_the_textbook_transmissibility() {
        let p = MountParams::default();
        let (m, k, c) = (p.body_mass_kg, p.stiffness_n_per_m, p.damping_n_s_per_m);
        for freq in [5.0, 16.0, 80.0] {
            let w: f64 = std::f64::consts::TAU * freq;
            let expected = (k * k + (c * w).powi(2)).sqrt()
                / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
            let mut mount = Mount::new(&p, &ToolLoad::default());
            let h = 10e-6;
            let (mut t, mut peak) = (0.0, 0.0_f64);
            while t < 3.0 {
                let out = mount.step(
                    h,
                    &ToolLoad {
                        axial_force_n: (w * t).sin(),
                        ..ToolLoad::default()
                    },
                );
                t += h;
                if t > 2.0 {
                    peak = peak.max(out.axial_force_n.abs());
                }
            }
            assert!(
                (peak - expected).abs() < 0.01 * expected,
                "{freq} Hz: {peak} vs {expected}"
            );
        }
    }

    #[test]
    fn steady_load_passes_unchanged() {
        let load = ToolLoad {
            axial_force_n: 155.0,
            lateral_force_n: [1.0, -2.0],
            torque_nm: 2.0,
        };
        let mut mount = Mount::new(&MountParams::default(), &load);
        for _ in 0..1000 {
            let out = mount.step(1e-4, &load);
            assert!(
                (out.axial_force_n - 155.0).abs() < 1e-9 && (out.torque_nm - 2.0).abs() < 1e-12
            );
            assert!((out.lateral_force_n[1] + 2.0).abs() < 1e-12);
        }
    }
}
