//! The rover's own degrees of freedom against slip (issue 21.3): braked wheels leave today's runs
//! bit for bit; wheel push-back against the bundled sideways shove and a backward one; the wheel
//! position resolution against the kerf clearance; the drive's torque limit; any wheel count; and
//! bad input naming its field.

use crate::common;

use coresim::experiments::stabilize::{StrategyRun, compare, under};
use coresim::experiments::{CoringRun, run_coring};
use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{HOLE_CLEARANCE_M, ProgramSource, prepare};
use coresim::scenario::{self, Strategy};

fn strategy<'a>(runs: &'a [StrategyRun], name: &str) -> &'a StrategyRun {
    runs.iter().find(|r| r.strategy == name).expect(name)
}

/// The final state and coring figures of scenario `s`.
fn coring_run(s: &scenario::Scenario) -> CoringRun {
    run_coring(&common::prepared_from(s, "stabilization"), |_| {}).expect("runs")
}

#[test]
fn braked_strategies_leave_todays_runs_bit_for_bit() {
    // `Arm` is the bundled scenario's own `accommodation: true`; `Brakes` is `accommodation: false`.
    let s = common::scenario("rocky8_slip_accommodation.ron");
    let mut off = s.clone();
    if let scenario::ControllerSpec::Osc(o) = &mut off.arm.controller {
        o.accommodation = false;
    }
    for (today, strategy) in [(&s, Strategy::Arm), (&off, Strategy::Brakes)] {
        let (a, b) = (coring_run(today), coring_run(&under(today, strategy)));
        assert_eq!(a.state.base, b.state.base, "{strategy:?}: chassis pose");
        assert_eq!(a.state.q, b.state.q, "{strategy:?}: joints");
        assert_eq!(
            a.state.friction, b.state.friction,
            "{strategy:?}: wheel friction"
        );
        assert_eq!(
            a.coring, b.coring,
            "{strategy:?}: coring verdict and figures"
        );
    }
}

#[test]
fn wheel_push_back_on_the_bundled_sideways_shove() {
    let s = common::scenario("rocky8_slip_accommodation.ron");
    let c = compare(&s, "rocky8_slip_accommodation.ron");
    assert!(c.refused.is_empty(), "{:?}", c.refused);
    let slip = |name| strategy(&c.runs, name).slip_distance_m;
    // With the arm accommodating, the wheels drive the rover back along their rolling direction after
    // the shove: measured 49.99 → 44.90 mm, a factor 1.113.
    let factor = slip("arm") / slip("arm+wheels");
    eprintln!(
        "slip: brakes {:.3} mm, arm {:.3} mm, wheels {:.3} mm, arm+wheels {:.3} mm; arm / arm+wheels {factor:.3}",
        slip("brakes") * 1e3,
        slip("arm") * 1e3,
        slip("wheels") * 1e3,
        slip("arm+wheels") * 1e3
    );
    assert!(factor > 1.1, "push-back reduces the slip by {factor:.3}×");
    // Both keep the hole: the arm holds the tip in the world.
    for name in ["arm", "arm+wheels"] {
        let r = strategy(&c.runs, name);
        assert_eq!(r.verdict, "held", "{name}: {}", r.detail);
        assert!(
            r.drift_peak_m.unwrap() < 1e-4,
            "{name}: {:?}",
            r.drift_peak_m
        );
    }
    // Without the arm the bit is lost whatever the wheels do: the shove slides the rover before a
    // wheel can stick and drive, and no wheel rolls sideways (the wheels do not steer), so the slip
    // is not reduced (37.08 against the brakes' 36.79 mm).
    for name in ["brakes", "wheels"] {
        let r = strategy(&c.runs, name);
        assert_eq!(r.reason, Some("slip"), "{name}: {}", r.detail);
    }
    assert!((slip("wheels") / slip("brakes") - 1.0).abs() < 0.02);
}

/// The study plan's table: (resolution, slip left at the end, within the kerf).
fn resolution_study() -> Vec<(f64, f64, bool)> {
    let out = common::scratch("wheel_resolution_study");
    let plan = common::scenario_dir().join("../studies/wheel_resolution.ron");
    let run = common::coresim(&[
        "study",
        plan.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let csv = std::fs::read_to_string(out.join("study.csv")).expect("study.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name| header.iter().position(|h| *h == name).expect(name);
    let (res, slip, kerf) = (
        col("wheel_drive.resolution_rad"),
        col("slip_distance_m"),
        col("within_kerf"),
    );
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (
                cells[res].parse().unwrap(),
                cells[slip].parse().unwrap(),
                cells[kerf] == "true",
            )
        })
        .collect()
}

#[test]
fn the_resolution_study_leaves_more_slip_the_coarser_the_wheels_and_marks_the_kerf() {
    let rows = resolution_study();
    // Without push-back the backward shove leaves the rover this far from its start.
    let braked = {
        let mut s = common::scenario("rocky8_slip_pushback.ron");
        s.stabilization = None;
        let p = common::prepared_from(&s, "braked");
        let CoringRun { state, .. } = run_coring(&p, |_| {}).expect("runs");
        coresim::experiments::stabilize::chassis_slip_m(&p.model, &state)
    };
    let radius_m = common::scenario("rocky8_slip_pushback.ron")
        .rover
        .family()
        .expect("Rocky 8 is of the family")
        .wheel_radius_m;
    eprintln!("braked: {:.3} mm; {rows:?}", braked * 1e3);
    // A wheel moves in whole steps of r·resolution: what is left is at most half a step (plus the
    // servo's 0.35 mm floor) while half a step is below the slide, and the whole slide once it is not
    // (the wheels never move).
    for &(res, slip, _) in &rows {
        let half_step = radius_m * res / 2.0;
        if half_step < braked {
            assert!(
                slip <= half_step + 3.5e-4,
                "resolution {res}: {slip} m left"
            );
        } else {
            assert!(
                (slip - braked).abs() < 1e-6,
                "resolution {res}: {slip} m left"
            );
        }
    }
    // Monotone from 0.01 rad up (below, the servo's floor decides: 0.24, 0.32, 0.18 mm).
    let coarse: Vec<f64> = rows.iter().filter(|r| r.0 >= 0.01).map(|r| r.1).collect();
    assert!(coarse.windows(2).all(|w| w[0] <= w[1]), "{coarse:?}");
    // The kerf clearance is crossed once: fine resolutions keep the bit's offset inside it.
    let kerf: Vec<bool> = rows.iter().map(|r| r.2).collect();
    assert!(kerf[0] && !kerf[kerf.len() - 1], "{kerf:?}");
    assert!(kerf.windows(2).all(|w| w[0] || !w[1]), "{kerf:?}");
    for &(_, slip, within) in &rows {
        assert_eq!(within, slip <= HOLE_CLEARANCE_M);
    }
}

#[test]
fn a_sticking_driven_wheel_holds_at_most_its_torque_limit_and_moves_in_whole_steps() {
    let mut s = common::scenario("rocky8_slip_pushback.ron");
    s.wheel_drive.motor_torque_limit_nm = 0.002; // 0.2 N·m at the wheel: 2 N at the rim
    let limit_nm = s.wheel_drive.motor_torque_limit_nm * s.wheel_drive.gear_ratio;
    let resolution = s.wheel_drive.resolution_rad;
    let p = common::prepared_from(&s, "torque_limit");
    let mut peak = 0.0_f64;
    let CoringRun { state, .. } = run_coring(&p, |st| {
        for (w, c) in st.snapshot.wheels.iter().enumerate() {
            // The limit holds while the contact sticks; a sliding contact carries the ground's
            // sliding force whatever the drive (a drive that weak is outside the model).
            if !c.slipping {
                peak = peak.max(c.drive_torque_nm.abs());
            }
            let steps = st.spin[w].command_rad / resolution;
            assert!(
                (steps - steps.round()).abs() < 1e-9,
                "command {steps} steps"
            );
        }
    })
    .expect("runs");
    assert!(peak <= limit_nm * (1.0 + 1e-12), "peak {peak} N·m");
    assert!(
        peak > 0.99 * limit_nm,
        "the limit is reached: peak {peak} N·m"
    );
    assert!(
        state.spin.iter().any(|sp| sp.command_rad != 0.0),
        "a wheel was commanded"
    );
}

#[test]
fn push_back_uses_the_models_wheels_on_a_four_wheel_rover() {
    let mut s = common::scenario("rocky8_4wheel_flat.ron");
    s.duration_s = 3.0;
    let shove = Program::ramp_hold(LoadPoint::Chassis, DVec3::new(-150.0, 0.0, 0.0), 0.5, 0.05);
    let slip_after = |strategy| {
        let p = prepare(&under(&s, strategy), "4wheel").expect("compiles");
        assert_eq!(p.model.wheels.len(), 4);
        let mut sources = p.script.sources().expect("script");
        sources.push(Box::new(ProgramSource(shove.clone())));
        sources.push(Box::new(ProgramSource(Program::ramp_hold(
            LoadPoint::Chassis,
            DVec3::new(150.0, 0.0, 0.0),
            0.7,
            0.05,
        ))));
        let mut state = p.start.clone();
        coresim::runtime::simulate(&p.model, &mut state, &mut sources, 3000, |_| {}).expect("run");
        let turned = state
            .snapshot
            .wheels
            .iter()
            .filter(|w| w.drive_angle_rad != 0.0)
            .count();
        (
            coresim::experiments::stabilize::chassis_slip_m(&p.model, &state),
            turned,
        )
    };
    let (braked, none) = slip_after(Strategy::Brakes);
    let (pushed, turned) = slip_after(Strategy::Wheels);
    eprintln!(
        "four wheels: braked {:.3} mm, pushed back {:.3} mm",
        braked * 1e3,
        pushed * 1e3
    );
    assert_eq!((none, turned), (0, 4), "every wheel of the four drives");
    assert!(braked > 5e-3, "the shove slides the rover: {braked} m");
    assert!(
        pushed < braked / 5.0,
        "pushed back to {pushed} m of {braked} m"
    );
}

fn error_of(text: &str) -> String {
    let s = scenario::parse(text, "bad.ron").expect("parses");
    match prepare(&s, "bad.ron") {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted: {text}"),
    }
}

#[test]
fn bad_input_names_the_field() {
    let e = error_of(
        "Scenario(rover: (wheels: 4), stabilization: Some((strategy: Wheels, wheels: [\"lf\", \"lm\"])))",
    );
    assert_eq!(
        e,
        "bad.ron: field `stabilization.wheels[1]` = \"lm\": the rover has no such wheel; its 4 wheels \
         are lf, lr, rf, rr"
    );
    for (field, value) in [
        ("motor_torque_limit_nm", "0.0"),
        ("gear_ratio", "-3.0"),
        ("resolution_rad", "0.0"),
    ] {
        let e = error_of(&format!("Scenario(wheel_drive: ({field}: {value}))"));
        let shown = value.trim_end_matches(".0");
        assert_eq!(
            e,
            format!("bad.ron: field `wheel_drive.{field}` = {shown}: must be > 0")
        );
    }
    let e = error_of("Scenario(stabilization: Some((strategy: Arm)))");
    assert!(
        e.starts_with("bad.ron: field `stabilization.strategy` = Arm: arm accommodation needs"),
        "{e}"
    );
    let run = common::coresim(&[
        "run",
        common::asset("rocky8_flat.ron").to_str().unwrap(),
        "--stabilization",
        "steer",
    ]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        !run.status.success() && err.contains("--stabilization"),
        "{err}"
    );
}

#[test]
fn stabilize_prints_every_strategy_and_writes_its_json() {
    let json = common::scratch("stabilize").join("stabilize.json");
    let run = common::coresim(&[
        "stabilize",
        common::asset("rocky8_slip_accommodation.ron")
            .to_str()
            .unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    let out = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    for name in ["brakes", "arm", "wheels", "arm+wheels"] {
        assert!(
            out.lines().any(|l| l.trim_start().starts_with(name)),
            "{out}"
        );
    }
    let j = common::json(&json);
    let runs = j["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 4);
    assert_eq!(runs[1]["strategy"], "arm");
    assert_eq!(runs[1]["verdict"], "held");
    assert!((runs[1]["axial_force_n"].as_f64().unwrap() - 49.05).abs() < 0.01);
}
