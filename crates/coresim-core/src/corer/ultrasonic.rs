//! Ultrasonic drill/corer (USDC): horn, free mass and drill stem (paper section 3, Table 1; the model
//! follows the structure of Bao et al., the paper's ref. 4, with the simplifications listed here).
//!
//! One line along the tool axis, x toward the rock, m:
//!
//! ```text
//!  arm ──spring k, damper c── horn body (mass M, position X)      horn tip at X + A·sin(ωt)
//!                                     free mass m at x, X + A·sin(ωt) ≤ x ≤ gap
//!                                     stem top at x = gap (the stem rests on the rock)
//! ```
//!
//! - The horn body is pushed toward the rock by the spring, whose force is `preload − k·X − c·Ẋ`; the arm
//!   feels that force (paper: the reaction follows from the horn's location and the spring constant).
//! - The horn tip vibrates at the horn resonance, amplitude A, about the body. The transducer is held at
//!   its vibration node, so the vibration itself puts no net force on the body.
//! - The free mass flies freely (Mars gravity, 3.7 m/s², changes its 1–2 m/s speed by < 0.4 % per hop and
//!   is left out) and collides with the tip (restitution e_h, momentum exchanged with the horn body) and
//!   with the stem (restitution e_s; the stem is lumped with the rock, which takes the impulse).
//! - Collisions are instantaneous impulses, found by penetration at the end of a sub-step and resolved
//!   with the tip's exact velocity at that instant. The free mass's overshoot is reflected about the
//!   surface and scaled by the restitution, which puts it where it would be had the collision come at
//!   its exact instant (exactly so for a surface moving steadily over the sub-step).
//! - Should the preload press the horn onto the stem (free mass clamped), the horn body stops where its
//!   tip's full stroke reaches the stem, and its own momentum goes to the rock (a perfectly inelastic
//!   stop): the simulation stays bounded, though that is no longer drilling.
//!
//! Integration: semi-implicit Euler for the horn body, exact free flight for the free mass, on sub-steps
//! of at most `max_substep_s` (1 µs: 44 per horn period). The horn phase advances by rotation of
//! (cos, sin) within a tick and is recomputed from the tick's start time, so it never drifts.

use super::ToolLoad;
use super::params::UltrasonicParams;

#[derive(Clone, Debug)]
pub(crate) struct UltrasonicModel {
    p: UltrasonicParams,
    /// Horn angular frequency, rad/s.
    omega: f64,
    /// Horn body position and velocity, m and m/s.
    horn_x: f64,
    horn_v: f64,
    /// Free mass position and velocity, m and m/s.
    free_x: f64,
    free_v: f64,
    /// Free-mass hits on the stem so far.
    stem_hits: u64,
    /// Work done by the horn tip on the free mass so far, J.
    horn_work: f64,
    /// Momentum given to the stem and rock so far, N·s.
    rock_impulse: f64,
}

impl UltrasonicModel {
    /// Horn body at its starting position, free mass resting on the tip, gap open.
    pub(crate) fn new(p: &UltrasonicParams) -> Self {
        Self {
            p: p.clone(),
            omega: std::f64::consts::TAU * p.horn_frequency_hz,
            horn_x: 0.0,
            horn_v: 0.0,
            free_x: 0.0,
            free_v: 0.0,
            stem_hits: 0,
            horn_work: 0.0,
            rock_impulse: 0.0,
        }
    }

    pub(crate) fn stem_hits(&self) -> u64 {
        self.stem_hits
    }

    /// Work the horn tip has done on the free mass, J.
    pub(crate) fn horn_work_j(&self) -> f64 {
        self.horn_work
    }

    /// Momentum delivered to the stem (and rock), N·s.
    pub(crate) fn rock_impulse_n_s(&self) -> f64 {
        self.rock_impulse
    }

    #[cfg(test)]
    pub(crate) fn set_free_mass(&mut self, x: f64, v: f64) {
        self.free_x = x;
        self.free_v = v;
    }

    fn load(&self) -> ToolLoad {
        let p = &self.p;
        let spring = p.preload_n
            - p.spring_stiffness_n_per_m * self.horn_x
            - p.spring_damping_n_s_per_m * self.horn_v;
        ToolLoad {
            axial_force_n: spring,
            lateral_force_n: [0.0, 0.0],
            torque_nm: 0.0,
        }
    }

    /// Advances from `t0` by `dt` seconds, calling `sink(h, load)` after each sub-step of length h.
    pub(crate) fn advance(&mut self, t0: f64, dt: f64, sink: &mut impl FnMut(f64, &ToolLoad)) {
        let n = (dt / self.p.max_substep_s - 1e-9).ceil().max(1.0);
        let h = dt / n;
        let (mut sin, mut cos) = (self.omega * t0).sin_cos();
        let (sin_h, cos_h) = (self.omega * h).sin_cos();
        let p = &self.p;
        let (m, big_m, a) = (p.free_mass_kg, p.horn_mass_kg, p.horn_amplitude_m);
        let reduced = m * big_m / (m + big_m);
        for _ in 0..n as u32 {
            // Horn body on its spring (semi-implicit Euler); free mass in free flight.
            let force = p.preload_n
                - p.spring_stiffness_n_per_m * self.horn_x
                - p.spring_damping_n_s_per_m * self.horn_v;
            self.horn_v += h * force / big_m;
            self.horn_x += h * self.horn_v;
            self.free_x += h * self.free_v;
            (sin, cos) = (sin * cos_h + cos * sin_h, cos * cos_h - sin * sin_h);
            let tip_x = self.horn_x + a * sin;
            let tip_v = self.horn_v + a * self.omega * cos;

            // Free mass on the horn tip.
            if self.free_x < tip_x && self.free_v < tip_v {
                let before = self.free_v;
                let impulse = (1.0 + p.horn_restitution) * reduced * (tip_v - self.free_v);
                self.free_v += impulse / m;
                self.horn_v -= impulse / big_m;
                self.free_x = tip_x + p.horn_restitution * (tip_x - self.free_x);
                self.horn_work += 0.5 * m * (self.free_v * self.free_v - before * before);
            }
            // Free mass on the stem.
            if self.free_x > p.gap_m && self.free_v > 0.0 {
                self.rock_impulse += (1.0 + p.stem_restitution) * m * self.free_v;
                self.free_v *= -p.stem_restitution;
                self.free_x = p.gap_m - p.stem_restitution * (self.free_x - p.gap_m);
                self.stem_hits += 1;
            }
            // Horn seated on the stem (overload): the body stops where its tip's full stroke reaches
            // the stem top, and gives its own momentum (not the tip's vibration) to the rock.
            if self.horn_x > p.gap_m - a {
                self.horn_x = p.gap_m - a;
                if self.horn_v > 0.0 {
                    self.rock_impulse += big_m * self.horn_v;
                    self.horn_v = 0.0;
                }
                self.free_x = self.free_x.clamp(self.horn_x + a * sin, p.gap_m);
            }
            sink(h, &self.load());
        }
    }
}

#[cfg(test)]
mod tests {
    //! Closed-form check: a free mass bouncing between a still horn tip and the stem.
    use super::*;

    /// Horn still (no vibration, no preload, a body too heavy to recoil), free mass launched at `v0`.
    fn bouncer(v0: f64, stem_restitution: f64) -> UltrasonicModel {
        let p = UltrasonicParams {
            preload_n: 0.0,
            horn_amplitude_m: 0.0,
            horn_mass_kg: 1.0e12,
            horn_restitution: 1.0,
            stem_restitution,
            ..UltrasonicParams::default()
        };
        let mut model = UltrasonicModel::new(&p);
        model.set_free_mass(0.0, v0);
        model
    }

    /// Times of stem hits over `duration`, found per sub-step.
    fn stem_hit_times(model: &mut UltrasonicModel, duration: f64) -> Vec<f64> {
        let h = model.p.max_substep_s;
        let mut times = Vec::new();
        let mut t = 0.0;
        while t < duration {
            let before = model.stem_hits();
            model.advance(t, h, &mut |_, _| {});
            t += h;
            if model.stem_hits() != before {
                times.push(t);
            }
        }
        times
    }

    #[test]
    fn elastic_free_mass_hops_with_period_two_gaps_over_speed() {
        let v0 = 1.25;
        let mut model = bouncer(v0, 1.0);
        let gap = model.p.gap_m;
        let duration = 0.0195;
        let times = stem_hit_times(&mut model, duration);
        let period = 2.0 * gap / v0; // 1.6 ms; the first hit comes after half of one
        assert_eq!(
            times.len(),
            ((duration - 0.5 * period) / period).floor() as usize + 1
        );
        assert!((times[0] - 0.5 * period).abs() <= 2.0 * model.p.max_substep_s);
        for w in times.windows(2) {
            assert!(
                (w[1] - w[0] - period).abs() <= 1.01 * model.p.max_substep_s,
                "{:?}",
                w
            );
        }
        // Each elastic hit gives the stem 2·m·v.
        let per_hit = model.rock_impulse_n_s() / times.len() as f64;
        assert!((per_hit - 2.0 * model.p.free_mass_kg * v0).abs() < 1e-12);
    }

    #[test]
    fn inelastic_stem_slows_each_hop_by_the_restitution() {
        let e = 0.8;
        let mut model = bouncer(2.0, e);
        let times = stem_hit_times(&mut model, 0.01);
        assert!(times.len() >= 5);
        // After a hit at speed v the free mass returns at e·v: the next interval is 2·gap/(e·v).
        for w in times.windows(3) {
            let ratio = (w[2] - w[1]) / (w[1] - w[0]);
            assert!((ratio - 1.0 / e).abs() < 0.02, "interval ratio {ratio}");
        }
    }
}
