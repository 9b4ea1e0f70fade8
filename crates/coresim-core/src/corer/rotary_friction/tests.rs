//! Closed-form check: one mass on a spring dragged over Coulomb friction by a constant-speed drive.
//!
//! With k2 = c2 = 0 the bit is a single mass m on spring k behind a drive at speed v, on friction with
//! static limit f_s and kinetic level f_k. Its limit cycle is known exactly (e.g. Den Hartog): while
//! stuck the spring force rises at k·v from 2f_k − f_s to f_s, taking t_stick = 2(f_s − f_k)/(k·v);
//! the slip is harmonic about f_k with ω = √(k/m), amplitude R = √((f_s − f_k)² + (k·v/ω)²), and
//! lasts t_slip = (π + 2·atan(k·v/(ω·(f_s − f_k))))/ω; the drive force swings between f_k ± R.
use super::*;

fn coulomb_oscillator(h: f64) -> (DrillModel, f64, f64, f64) {
    let (m, k, v, fs, ratio) = (0.1, 2.0e4, 0.3, 100.0, 0.6);
    let cfg = DrillConfig {
        m1: m,
        m2: 1.0,
        k1: k,
        k2: 0.0,
        c2: 0.0,
        radius: 1.0,
        mu: 1.0,
        preload: fs,
        law: FrictionLaw::Coulomb {
            kinetic_ratio: ratio,
        },
        drive: DriveModel::ConstantSpeed { speed: v },
        impact: None,
        max_substep: h,
    };
    let fk = ratio * fs;
    let w = (k / m).sqrt();
    let t_stick = 2.0 * (fs - fk) / (k * v);
    let t_slip = (std::f64::consts::PI + 2.0 * (k * v / (w * (fs - fk))).atan()) / w;
    let r = ((fs - fk).powi(2) + (k * v / w).powi(2)).sqrt();
    (DrillModel::new(cfg), t_stick + t_slip, fk + r, fk - r)
}

#[test]
fn coulomb_stick_slip_period_and_force_extremes_match_closed_form() {
    let h = 20e-6;
    let (mut model, period, f_max, f_min) = coulomb_oscillator(h);
    // Run past the first cycle (which starts from a relaxed spring), then time stick onsets.
    let (mut t, dt) = (0.0, 1e-3);
    let mut onsets = Vec::new();
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    let mut last_sticks = 0;
    while t < 0.2 {
        let mut tick_lo = f64::MAX;
        let mut tick_hi = f64::MIN;
        model.advance(t, dt, &mut |_, load| {
            tick_lo = tick_lo.min(load.torque_nm);
            tick_hi = tick_hi.max(load.torque_nm);
        });
        if model.sticks() != last_sticks {
            onsets.push(t);
            last_sticks = model.sticks();
        }
        if t > 0.05 {
            lo = lo.min(tick_lo);
            hi = hi.max(tick_hi);
        }
        t += dt;
    }
    // Stick onsets are only known to the tick here; average over many cycles.
    let n = onsets.len() - 2;
    let measured = (onsets[onsets.len() - 1] - onsets[1]) / n as f64;
    assert!(
        (measured - period).abs() < 1.5e-3 / n as f64 + 1e-4,
        "period {measured} vs {period}"
    );
    assert!((hi - f_max).abs() < 0.2, "max {hi} vs {f_max}");
    assert!((lo - f_min).abs() < 0.2, "min {lo} vs {f_min}");
}

#[test]
fn coulomb_stick_slip_period_is_exact_to_the_substep() {
    // Finer check on the located switch times: time between two stick onsets, found inside ticks.
    let h = 20e-6;
    let (mut model, period, _, _) = coulomb_oscillator(h);
    let mut t = 0.0;
    let mut onsets = Vec::new();
    let mut was_stuck = true;
    while t < 0.1 {
        model.advance(t, h, &mut |_, _| {});
        t += h;
        let stuck = model.mode() == Mode::Stuck;
        if stuck && !was_stuck {
            onsets.push(t);
        }
        was_stuck = stuck;
    }
    for w in onsets.windows(2).skip(1) {
        assert!(
            (w[1] - w[0] - period).abs() <= 1.01 * h,
            "cycle {} vs {period}",
            w[1] - w[0]
        );
    }
}

/// Regression: late in a long run a pulse boundary rounded onto a tick's start once gave an empty
/// segment and an endless loop (the first benchmark never finished). Ticks must advance and count
/// each pulse once, however late.
#[test]
fn late_ticks_advance_and_count_each_pulse_once() {
    let p = crate::corer::RotaryPercussiveParams::default();
    for start in [1_600.0, 36_000.0, 3.6e6] {
        let mut model = crate::corer::rotary_percussive::model(&p);
        let before = model.impacts();
        let mut substeps = 0u64;
        // Half a tick off the pulse grid, so the second holds exactly 40 pulse starts.
        for i in 0..1000 {
            let t = start + 0.5e-3 + f64::from(i) * 1e-3;
            model.advance(t, 1e-3, &mut |_, _| substeps += 1);
        }
        assert_eq!(
            model.impacts() - before,
            40,
            "pulses in the second after t = {start} s"
        );
        assert!(substeps < 1000 * 80, "{substeps} sub-steps");
    }
}
