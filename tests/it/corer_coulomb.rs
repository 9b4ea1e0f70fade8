//! The exact solution of the one-mass Coulomb stick-slip oscillator, reproduced by the rotary-friction
//! drill configured through a tool spec (the same text, parser and validator as `coresim tool --spec`
//! and a scenario's `tool:`).
//!
//! # The oscillator and its exact limit cycle
//!
//! A mass m on a spring k whose far end moves at constant speed V, on Coulomb friction with static
//! limit F_s and kinetic force F_k < F_s. Let F = k·(V·t − y) be the spring force on the mass (y its
//! position) and Δ = F_s − F_k.
//!
//! - **Stick** (ẏ = 0): F rises at the rate k·V until it reaches F_s.
//! - **Slip** (ẏ > 0): m·ÿ = F − F_k. With u = F − F_k: u̇ = k·(V − ẏ), so ü = −k·ÿ = −ω²·u, ω = √(k/m).
//!   Slip starts with u(0) = Δ and u̇(0) = k·V (the mass is at rest), so
//!   u(t) = R·cos(ω·t − φ), R = √(Δ² + (k·V/ω)²), tan φ = k·V/(ω·Δ),
//!   and ẏ = V − u̇/k = V + (R·ω/k)·sin(ω·t − φ). Since R·ω/k·sin φ = V, ẏ first returns to zero at
//!   ω·t = π + 2φ: the slip lasts t_slip = (π + 2φ)/ω. There u = R·cos(π + φ) = −Δ, so the mass
//!   re-sticks at F = F_k − Δ = 2F_k − F_s, *whatever V is* (|2F_k − F_s| ≤ F_s, so it does stick).
//! - **Stick again**: from 2F_k − F_s back up to F_s takes t_stick = 2Δ/(k·V).
//!
//! Period T = 2Δ/(k·V) + (π + 2φ)/ω. Inside the slip u passes its extremes (at ω·t = φ and π + φ, both
//! before π + 2φ), so the spring force swings between **F_max = F_k + R** and **F_min = F_k − R**. As
//! V → 0, R → Δ and these tend to F_s and 2F_k − F_s, the textbook small-V picture.
//!
//! # The two-mass drill reduced exactly
//!
//! With k2 = 0 and c2 = 0 the lever m2 feels no force at all (it starts at rest and stays there) and
//! adds none to the bit or to the torque, so the bit m1 on k1 *is* this oscillator; no stiff-k2 or
//! tiny-m2 limit is needed. A constant-speed drive moves the spring's far end at V = 2π·rpm/60·r_b;
//! F_s = μ·preload; F_k = kinetic_ratio·F_s (the spec's `Coulomb` law); the torque on the arm is
//! r_b·F. Everything else is the Honeybee drill (m1 = 0.5 kg, k1 = 10⁵ N/m, μ = 0.815, 155 N, 200 RPM).
//!
//! # What is measured, and how exactly
//!
//! The sub-step is 2 µs (ω·h = 8.9·10⁻⁴). The period is timed between successive upward crossings of
//! F = F_k *while stuck*: there F is exactly linear in time, so linear interpolation between sub-steps
//! finds the crossing without error of its own. Each extreme is the vertex of the parabola through the
//! three sub-step samples around it (error ~R·(ω·h)⁴). What remains is the integrator's (explicit
//! midpoint, second order) and the switch location's (slip→stick by linear interpolation of the bit
//! speed; stick→slip is exact, F being linear), both O((ω·h)²).

use coresim::corer::{Corer, Drive, FrictionLawParams, ToolSpec};

/// The drill as a one-mass Coulomb oscillator: Honeybee values, lever cut off, Coulomb friction, the
/// sub-step `substep_s`.
fn spec_text(substep_s: f64) -> String {
    format!(
        "RotaryFriction((
            preload_n: 155.0,
            rpm: 200.0,
            drill: (
                friction_law: Coulomb(kinetic_ratio: 0.6),
                secondary_stiffness_n_per_m: 0.0,
                lever_damping_n_s_per_m: 0.0,
                drive: ConstantSpeed,
                max_substep_s: {substep_s:e},
            ),
        ))"
    )
}

/// The closed form of the module doc, from the spec's own parameters.
struct Exact {
    period_s: f64,
    f_max_n: f64,
    f_min_n: f64,
    /// Kinetic friction F_k, N.
    f_k_n: f64,
    /// Swing amplitude R, N.
    r_n: f64,
}

fn exact(spec: &ToolSpec) -> Exact {
    let ToolSpec::RotaryFriction(p) = spec else {
        panic!("a rotary-friction spec")
    };
    let d = &p.drill;
    assert_eq!(d.drive, Drive::ConstantSpeed);
    assert_eq!(
        (d.secondary_stiffness_n_per_m, d.lever_damping_n_s_per_m),
        (0.0, 0.0)
    );
    let FrictionLawParams::Coulomb { kinetic_ratio } = d.friction_law else {
        panic!("Coulomb friction")
    };
    let (m, k) = (d.bit_mass_kg, d.main_stiffness_n_per_m);
    let v = p.rpm * std::f64::consts::TAU / 60.0 * d.bit_radius_m;
    let f_s = d.friction_coefficient * p.preload_n;
    let f_k = kinetic_ratio * f_s;
    let delta = f_s - f_k;
    let w = (k / m).sqrt();
    let phi = (k * v / (w * delta)).atan();
    let r = delta.hypot(k * v / w);
    Exact {
        period_s: 2.0 * delta / (k * v) + (std::f64::consts::PI + 2.0 * phi) / w,
        f_max_n: f_k + r,
        f_min_n: f_k - r,
        f_k_n: f_k,
        r_n: r,
    }
}

/// What the drill did: times of upward crossings of F_k while stuck, and the refined extremes of the
/// spring force while slipping (maxima, minima), over `duration_s`.
struct Measured {
    crossings_s: Vec<f64>,
    maxima_n: Vec<f64>,
    minima_n: Vec<f64>,
}

fn run(spec: &ToolSpec, level_n: f64, duration_s: f64) -> Measured {
    let ToolSpec::RotaryFriction(p) = spec else {
        panic!("a rotary-friction spec")
    };
    let (h, radius) = (p.drill.max_substep_s, p.drill.bit_radius_m);
    let mut corer = Corer::new(spec).expect("valid spec");
    // (time s, spring force N, stuck) at each sub-step end; the start: relaxed and stuck.
    let mut prev = [(0.0, 0.0, true); 2];
    let mut out = Measured {
        crossings_s: Vec::new(),
        maxima_n: Vec::new(),
        minima_n: Vec::new(),
    };
    while corer.time_s() < duration_s {
        corer.advance(h);
        let now = (
            corer.time_s(),
            corer.instant_load().torque_nm / radius,
            corer.bit_speed_m_per_s() == Some(0.0),
        );
        let (a, b) = (prev[1], now);
        if a.2 && b.2 && a.1 < level_n && b.1 >= level_n {
            out.crossings_s
                .push(a.0 + (level_n - a.1) / (b.1 - a.1) * (b.0 - a.0));
        }
        let (f0, f1, f2) = (prev[0].1, prev[1].1, now.1);
        if !prev[0].2 && !prev[1].2 && !now.2 {
            let curvature = f0 - 2.0 * f1 + f2;
            let vertex = f1 - (f0 - f2) * (f0 - f2) / (8.0 * curvature);
            if f1 > f0 && f1 >= f2 {
                out.maxima_n.push(vertex);
            } else if f1 < f0 && f1 <= f2 {
                out.minima_n.push(vertex);
            }
        }
        prev = [prev[1], now];
    }
    out
}

/// Worst relative error of the cycle periods, and of the maxima and minima relative to the swing R,
/// against the closed form, at sub-step `substep_s`, over ten cycles.
fn errors(substep_s: f64) -> (f64, f64, f64) {
    let spec = coresim::scenario::parse_tool(&spec_text(substep_s), "corer_coulomb spec").unwrap();
    let e = exact(&spec);
    let m = run(&spec, e.f_k_n, 10.5 * e.period_s);
    let periods: Vec<f64> = m.crossings_s.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(periods.len() >= 10, "{} cycles timed", periods.len());
    assert!(m.maxima_n.len() >= 10 && m.minima_n.len() >= 10);
    let worst =
        |v: &[f64], x: f64, scale: f64| v.iter().map(|y| (y - x).abs() / scale).fold(0.0, f64::max);
    (
        worst(&periods, e.period_s, e.period_s),
        worst(&m.maxima_n, e.f_max_n, e.r_n),
        worst(&m.minima_n, e.f_min_n, e.r_n),
    )
}

/// Period 14.157631 ms, F_max = 203.3139 N, F_min = −51.7239 N (R = 127.52 N). Measured at 2 µs:
/// period within 1.2·10⁻⁷ (relative), extremes within 4·10⁻¹⁰·R; at 4 µs the period error is 4.0 times
/// larger, the integrator's second order, so it is the integration and not the switching or the
/// closed form that is off.
#[test]
fn coulomb_stick_slip_through_a_tool_spec_matches_the_exact_solution() {
    let (period, max, min) = errors(2e-6);
    assert!(period < 2e-7, "period off by {period:.3e} (relative)");
    assert!(max < 1e-9, "maxima off by {max:.3e}·R");
    assert!(min < 1e-9, "minima off by {min:.3e}·R");
    let (coarse, _, _) = errors(4e-6);
    let order = (coarse / period).log2();
    assert!(
        (order - 2.0).abs() < 0.1,
        "period error {coarse:.3e} at 4 µs, {period:.3e} at 2 µs: order {order:.3}"
    );
}
