//! The paper's claims about the coring tools (section 3), each under the conditions stated, plus the
//! rotary-friction calibration and sub-step convergence. Numbers in the comments are what the defaults
//! give (run `coresim tool ...` to see them).

use coresim::corer::{
    Drive, ImpactParams, RotaryFrictionParams, RotaryPercussiveParams, ToolSpec, Trace,
    TraceOptions, UltrasonicParams, trace,
};

fn run(spec: ToolSpec, duration_s: f64) -> Trace {
    let options = TraceOptions {
        duration_s,
        ..TraceOptions::for_tool(spec.kind())
    };
    trace(&spec, &options).expect("valid tool")
}

fn friction(preload_n: f64) -> ToolSpec {
    ToolSpec::RotaryFriction(RotaryFrictionParams {
        preload_n,
        ..Default::default()
    })
}

fn percussive(preload_n: f64) -> ToolSpec {
    ToolSpec::RotaryPercussive(RotaryPercussiveParams {
        preload_n,
        ..Default::default()
    })
}

/// Calibration (paper: "about 200 RPM", 155 N, "the average torque (2 N-m)"): steady mean torque within
/// ±2 % of 2 N·m and mean speed within ±2 % of 200 RPM, over a 1 s run. Measured: 1.998 N·m, 200.05 RPM.
#[test]
fn rotary_friction_is_calibrated_to_the_mini_corer() {
    let t = run(friction(155.0), 1.0);
    let s = &t.stats;
    assert!((s.mean - 2.0).abs() < 0.04, "mean torque {} N·m", s.mean);
    let rpm = s.mean_rpm.unwrap();
    assert!((rpm - 200.0).abs() < 4.0, "mean speed {rpm} RPM");
    // And it is a stick-slip limit cycle, as Batako's model is meant to show (83 Hz here).
    assert!(
        s.event_rate_hz > 20.0,
        "stick-slip rate {} Hz",
        s.event_rate_hz
    );
    assert!(
        s.steady_peak > 1.5 * s.mean,
        "torque swings: peak {}",
        s.steady_peak
    );
    // The preload is felt by the arm and taken as constant (paper).
    assert!(
        t.samples
            .iter()
            .all(|x| (x.load.axial_force_n - 155.0).abs() < 1e-9)
    );
}

/// Paper: percussive mean torque (Fig. 6) higher than rotary-friction (Fig. 4).
///
/// Reading taken (the default): the percussive stem turns at the paper's 800 RPM with the same drill
/// parameters. It then slides on the rising branch of the friction law and its mean torque is about
/// 20 % higher (2.40 against 2.00 N·m). That difference is the speed's, not the impacts': switched off,
/// the impacts change the percussive mean by under 1 %.
#[test]
fn percussive_mean_torque_is_higher_than_rotary_friction_at_800_rpm() {
    let rotary = run(friction(155.0), 1.0).stats.mean;
    let perc = run(percussive(155.0), 1.0).stats.mean;
    assert!(
        perc > 1.1 * rotary,
        "percussive {perc} vs rotary-friction {rotary}"
    );
    let no_impacts = run(
        ToolSpec::RotaryPercussive(RotaryPercussiveParams {
            impact: ImpactParams {
                amplitude_n: 0.0,
                ..Default::default()
            },
            ..Default::default()
        }),
        1.0,
    )
    .stats
    .mean;
    assert!(
        ((perc - no_impacts) / perc).abs() < 0.01,
        "impacts' share: {perc} vs {no_impacts}"
    );
}

/// The other reading ("all the conditions and parameters ... are the same as ... the rotary-friction
/// model, except that periodical impact is imposed"): the same 200 RPM. The claim still holds, but only
/// by about a per cent (measured +1.0 %): a 0.1 ms pulse every 25 ms raises the mean normal force, and
/// so the friction, by only 0.3 %, and the pulses nudge the stick-slip cycle.
#[test]
fn percussive_at_the_rotary_speed_is_higher_only_by_the_impacts_share() {
    let rotary = run(friction(155.0), 1.0).stats.mean;
    let same_speed = ToolSpec::RotaryPercussive(RotaryPercussiveParams {
        rpm: 200.0,
        ..Default::default()
    });
    let mut options = TraceOptions::for_tool(same_speed.kind());
    options.duration_s = 1.0;
    // 3 impacts per revolution at 200 RPM would be 10/s; eq. 7's clock gives 40/s: keep eq. 7's 40/s.
    if let ToolSpec::RotaryPercussive(mut p) = same_speed {
        p.impact.per_revolution = 12;
        let t = trace(&ToolSpec::RotaryPercussive(p), &options).unwrap();
        assert!((t.stats.event_rate_hz - 40.0).abs() < 0.5, "{:?}", t.stats);
        let perc = t.stats.mean;
        assert!(
            perc > rotary && perc < 1.02 * rotary,
            "percussive {perc} vs rotary-friction {rotary}"
        );
    }
}

/// Paper: 50 N preload gives a lower mean torque than 155 N (Figs. 6–7). Holds in every reading: the
/// friction scales with the preload. Measured 1.26 against 2.40 N·m.
#[test]
fn lower_preload_gives_lower_mean_torque() {
    let high = run(percussive(155.0), 0.5).stats.mean;
    let low = run(percussive(50.0), 0.5).stats.mean;
    assert!(low < 0.7 * high, "50 N: {low}, 155 N: {high}");
    let high = run(friction(155.0), 0.5).stats.mean;
    let low = run(friction(50.0), 0.5).stats.mean;
    assert!(
        low < 0.7 * high,
        "rotary-friction 50 N: {low}, 155 N: {high}"
    );
}

/// Paper: "the impact rate is about 40 impacts per second" (3 per revolution at 800 RPM). Eq. 7 puts the
/// impacts on a clock, so this holds exactly; the motor meanwhile turns the stem at 760 RPM under load.
#[test]
fn impact_rate_is_forty_per_second() {
    let t = run(percussive(155.0), 0.5);
    assert!(
        (t.stats.event_rate_hz - 40.0).abs() < 0.1,
        "{} impacts/s",
        t.stats.event_rate_hz
    );
    assert_eq!(t.samples.last().unwrap().events, 20);
    // Each impact shows on the arm's axial force as preload + a 200 N pulse.
    let peak = t
        .samples
        .iter()
        .map(|s| s.load.axial_force_n)
        .fold(0.0, f64::max);
    assert!(peak > 155.0 + 190.0 && peak <= 355.0, "axial peak {peak} N");
}

/// Paper: "when the preload is higher, the dynamic torque reaches its steady state faster" (Figs. 6–7).
///
/// Holds here, for the percussive tool at 800 RPM, with either drive: the bit slides on the rising branch
/// of the friction law, where friction grows with speed and so damps the start-up (motor speed, bit
/// ringing) at a rate proportional to the preload. Measured, motor: 0.036 s at 155 N against 0.046 s at
/// 50 N; constant speed: 0.016 s against 0.039 s. It is a property of that regime, not a law: where the
/// friction slope overdamps the bit on its spring (b = μ·P·(u² − 1)/v_cr above 2·√(m1·k1)), the slow
/// root k1/b shrinks as the preload grows, and a higher preload settles more slowly.
#[test]
fn higher_preload_reaches_steady_state_faster() {
    for drive in [Drive::default(), Drive::ConstantSpeed] {
        let at = |preload_n: f64| {
            let mut p = RotaryPercussiveParams {
                preload_n,
                ..Default::default()
            };
            p.drill.drive = drive.clone();
            run(ToolSpec::RotaryPercussive(p), 0.5)
                .stats
                .steady_state_s
                .expect("settles")
        };
        let (high, low) = (at(155.0), at(50.0));
        assert!(
            high < 0.9 * low,
            "{drive:?}: 155 N settles at {high} s, 50 N at {low} s"
        );
    }
}

/// Paper: the free mass hops "at frequencies around 1000 Hz". Measured 945 hops/s at the default 8 N
/// (which was chosen for it, as the paper gives no preload); 655 at 5 N, 1160 at 10 N.
/// The mechanical power the horn gives the free mass (≈ 6 W) stays below the device's 40 W (Table 1),
/// and the free mass passes the arm's force on to the rock (momentum balance).
#[test]
fn ultrasonic_free_mass_hops_at_about_a_kilohertz() {
    for preload in [5.0, 8.0, 10.0] {
        let t = run(
            ToolSpec::Ultrasonic(UltrasonicParams {
                preload_n: preload,
                ..Default::default()
            }),
            1.0,
        );
        let s = &t.stats;
        assert!(
            (500.0..2000.0).contains(&s.event_rate_hz),
            "{preload} N: {} hops/s",
            s.event_rate_hz
        );
        assert!(
            s.horn_power_w.unwrap() < 40.0,
            "{preload} N: {} W",
            s.horn_power_w.unwrap()
        );
        let rock = s.rock_force_n.unwrap();
        assert!(
            (rock - s.mean_all).abs() < 0.05 * s.mean_all,
            "rock {rock} N vs arm {} N",
            s.mean_all
        );
    }
}

fn halved_substep(spec: &ToolSpec) -> ToolSpec {
    let mut fine = spec.clone();
    match &mut fine {
        ToolSpec::RotaryFriction(p) => p.drill.max_substep_s /= 2.0,
        ToolSpec::RotaryPercussive(p) => {
            p.drill.max_substep_s /= 2.0;
            p.impact.substeps_per_impact *= 2;
        }
        ToolSpec::Ultrasonic(p) => p.max_substep_s /= 2.0,
    }
    fine
}

/// Halving every sub-step changes the mean load by less than 1 %. The rotary tools are compared on the
/// steady mean torque (measured change < 0.01 %, both drives); the ultrasonic tool on the whole-run mean
/// force over 5 s, since its hops are chaotic and only their statistics converge: means over 5–10 s
/// scatter by 0.2–0.5 % between sub-steps of 1, 0.5 and 0.25 µs (over 2 s, by up to 1.2 %).
#[test]
fn halving_the_substep_changes_the_mean_by_under_one_percent() {
    let constant = |mut p: RotaryPercussiveParams| {
        p.drill.drive = Drive::ConstantSpeed;
        p
    };
    let cases = [
        (friction(155.0), 0.5),
        (percussive(155.0), 0.5),
        (
            ToolSpec::RotaryPercussive(constant(RotaryPercussiveParams::default())),
            0.5,
        ),
        (ToolSpec::Ultrasonic(UltrasonicParams::default()), 5.0),
    ];
    for (spec, duration) in cases {
        let (coarse, fine) = (
            run(spec.clone(), duration),
            run(halved_substep(&spec), duration),
        );
        let pick = |t: &Trace| {
            if matches!(spec, ToolSpec::Ultrasonic(_)) {
                t.stats.mean_all
            } else {
                t.stats.mean
            }
        };
        let change = (pick(&fine) - pick(&coarse)).abs() / pick(&coarse).abs();
        assert!(
            change < 0.01,
            "{:?}: {} vs {} ({:.3} %)",
            spec.kind(),
            pick(&coarse),
            pick(&fine),
            100.0 * change
        );
    }
}
