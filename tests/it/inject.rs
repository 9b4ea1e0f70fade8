//! `coresim inject` and force programs in the loop: several loads at several points balance the
//! ground, a ramp program slips where the sweep says, the effective mass the report gives is what one
//! tick of the dynamics responds with, and bad programs are refused by file and field.

use crate::common;

use coresim::dynamics::effective_mass;
use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{ForceSource, ProgramSource, simulate};
use coresim::sim::probe::{point_jacobian, tick_matrix};

use common::coresim;

use common::json;

const SEVERAL: &str = r#"Program(loads: [
    Load(name: "chassis", point: Chassis, force: [Ramp(start_s: 0.2, end_s: 0.7, to: (-25.0, 10.0, 0.0)), Hold(start_s: 0.7)]),
    Load(name: "tool", point: ToolTip, force: [Step(start_s: 0.4, value: (12.0, -18.0, -5.0))]),
    Load(name: "wheel", point: ContactPatch("rr"), force: [Step(start_s: 0.6, value: (-8.0, -6.0, 0.0))]),
    Load(name: "elbow", point: Body(name: "arm_elbow", offset_m: (0.1, 0.0, 0.0)), frame: Body, force: [Step(start_s: 0.3, value: (0.0, 0.0, -7.0))]),
])"#;

/// `coresim inject` on the default scenario with `script` for `duration` s, writing the summary JSON.
fn inject(
    script: &std::path::Path,
    duration: &str,
    summary: &std::path::Path,
) -> std::process::Output {
    coresim(&[
        "inject",
        common::asset("rocky8_flat.ron").to_str().unwrap(),
        "--script",
        script.to_str().unwrap(),
        "--duration",
        duration,
        "--summary",
        summary.to_str().unwrap(),
    ])
}

#[test]
fn several_loads_at_several_points_are_carried_by_the_ground_in_static_equilibrium() {
    let dir = common::scratch("inject_balance");
    let script = dir.join("several.ron");
    std::fs::write(&script, SEVERAL).unwrap();
    let summary = dir.join("s.json");
    let out = inject(&script, "3", &summary);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in [
        "chassis starts",
        "tool starts",
        "wheel starts",
        "elbow starts",
    ] {
        assert!(stdout.contains(name), "timeline lacks {name}:\n{stdout}");
    }
    let j = json(&summary);
    let applied = &j["run"]["applied_force_n"];
    let grf = &j["run"]["grf_sum_n"];
    let (ax, ay) = (applied[0].as_f64().unwrap(), applied[1].as_f64().unwrap());
    let (gx, gy) = (grf[0].as_f64().unwrap(), grf[1].as_f64().unwrap());
    let injected = (ax * ax + ay * ay).sqrt();
    assert!(injected > 20.0, "the loads are on: {ax}, {ay}");
    let residual = ((ax + gx).powi(2) + (ay + gy).powi(2)).sqrt();
    assert!(
        residual < 0.01 * injected,
        "injected ({ax:.3}, {ay:.3}) N vs ground ({gx:.3}, {gy:.3}) N"
    );
    assert_eq!(j["run"]["slipped"], false);
    assert_eq!(j["injection_points"].as_array().unwrap().len(), 4);
    assert_eq!(j["loads"][1]["name"], "tool");
}

#[test]
fn a_ramp_program_at_the_tool_tip_slips_at_the_force_the_sweep_finds() {
    let s = common::scenario("rocky8_flat.ron");
    let found = coresim::experiments::slip_boundary::point(&s, "flat", 0.5, DVec3::NEG_X, 10)
        .expect("sweep point");
    let dir = common::scratch("inject_ramp");
    let slips = |f: f64| {
        let script = dir.join(format!("ramp_{f}.ron"));
        std::fs::write(
            &script,
            format!("Program(loads: [Load(point: ToolTip, force: [Ramp(start_s: 0.5, end_s: 2.5, to: ({}, 0.0, 0.0)), Hold(start_s: 2.5)])])", -f),
        )
        .unwrap();
        let summary = dir.join(format!("ramp_{f}.json"));
        let out = inject(&script, "5", &summary);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        json(&summary)["run"]["slipped"].as_bool().unwrap()
    };
    let f = found.slip_force_n;
    assert!(!slips(0.99 * f), "holds 1 % below the sweep's {f:.2} N");
    assert!(slips(1.01 * f), "slips 1 % above the sweep's {f:.2} N");
}

/// The velocity change of the tool tip over one tick with and without a force there, per the force:
/// what the dynamics responds with, against the report's `Λ` as one tick sees it.
#[test]
fn the_effective_mass_at_the_tool_tip_is_what_one_tick_of_the_dynamics_responds_with() {
    let p = common::prepared("rocky8_flat.ron");
    let jac = point_jacobian(&p.model, &p.start, LoadPoint::ToolTip);
    let lambda =
        effective_mass(&tick_matrix(&p.model, &p.start), p.model.tree.nv(), &jac).expect("Λ");
    let tip_velocity = |force: DVec3| {
        let mut state = p.start.clone();
        let push = Program::ramp_hold(LoadPoint::ToolTip, force, 0.0, 0.0);
        let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(ProgramSource(push))];
        simulate(&p.model, &mut state, &mut sources, 1, |_| {}).unwrap();
        state.snapshot.tool_tip_velocity
    };
    let rest = tip_velocity(DVec3::ZERO);
    for f in [DVec3::X, DVec3::Y, DVec3::Z] {
        let accel = (tip_velocity(f * 0.5) - rest) / p.model.dt_s;
        let predicted = lambda.inverse() * (f * 0.5);
        assert!(
            (accel - predicted).length() < 1e-6 * predicted.length(),
            "along {f:?}: probe {accel:?} vs Λ⁻¹·F {predicted:?} m/s²"
        );
    }
}

#[test]
fn the_chassis_presents_at_most_the_whole_rover_and_at_least_the_chassis_in_free_flight() {
    // Gravity 0 and lifted 3 m: no contact, no weight. A force at the chassis' centre of mass moves the
    // chassis alone at least (mass ≤ the whole rover's), and drags the rest along through the joints
    // (mass ≥ the chassis'): Λ⁻¹ ⪰ I/M_total (equality only for a rigid rover pushed at its centre).
    let mut s = common::scenario("rocky8_flat.ron");
    s.gravity_mps2 = 0.0;
    let p = common::prepared_from(&s, "free flight");
    let mut state = p.start.clone();
    state.base.position.z += 3.0;
    let jac = point_jacobian(&p.model, &state, LoadPoint::Chassis);
    let m = coresim::sim::probe::mass_matrix(&p.model, &state);
    let inv = effective_mass(&m, p.model.tree.nv(), &jac)
        .expect("Λ")
        .inverse();
    let total = p.model.mass_kg();
    let chassis = p.model.tree.bodies[0].mass_kg;
    for a in 0..3 {
        let felt = 1.0 / inv.col(a)[a];
        eprintln!("axis {a}: {felt:.3} kg (chassis {chassis:.2}, rover {total:.2})");
        assert!(
            felt <= total * (1.0 + 1e-12) && felt >= chassis,
            "axis {a}: {felt} kg"
        );
    }
}

#[test]
fn bad_programs_are_refused_naming_the_file_and_field() {
    let dir = common::scratch("inject_bad");
    let cases = [
        (
            "nan.ron",
            "Program(loads: [Load(point: Chassis, force: [Step(start_s: 0.0, value: (NaN, 0.0, 0.0))])])",
            "loads[0].force[0]",
        ),
        (
            "huge.ron",
            "Program(loads: [Load(point: Chassis, force: [Step(start_s: 0.0, value: (1e12, 0.0, 0.0))])])",
            "loads[0].force[0]",
        ),
        (
            "body.ron",
            "Program(loads: [Load(point: Body(name: \"arm_elbw\", offset_m: (0.0, 0.0, 0.0)))])",
            "arm_elbw",
        ),
        (
            "order.ron",
            "Program(loads: [Load(point: ToolTip, force: [Step(start_s: 2.0, end_s: 1.0, value: (1.0, 0.0, 0.0))])])",
            "loads[0].force[0]",
        ),
    ];
    for (name, text, field) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let out = coresim(&[
            "inject",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--script",
            path.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains(name) && err.contains(field),
            "{name}: {err}"
        );
    }
}

#[test]
fn an_injection_run_twice_gives_byte_identical_records() {
    let dir = common::scratch("inject_twice");
    let record = |name: &str| {
        let path = dir.join(name);
        let out = coresim(&[
            "inject",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--script",
            concat!(env!("CARGO_MANIFEST_DIR"), "/assets/programs/mixed.ron"),
            "--duration",
            "2",
            "--record",
            path.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read(path).unwrap()
    };
    assert!(record("a.csv") == record("b.csv"));
}

/// The wheel-load redistribution a point reports is the rover's own, measured from the start with the
/// program's loads off: a 1 N step from 1.5 s and a 100 N step over [0.5, 1.0) s report the same.
#[test]
fn the_redistribution_reported_does_not_depend_on_the_program() {
    let dir = common::scratch("inject_redistribution");
    let program = |name: &str, step: &str| {
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!("Program(loads: [Load(name: \"tip\", point: ToolTip, force: [{step}])])"),
        )
        .unwrap();
        let summary = dir.join(format!("{name}.json"));
        let out = inject(&path, "2", &summary);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        assert!(
            stdout.contains("program off, 10 N held 1 s from the start"),
            "{stdout}"
        );
        assert!(stdout.contains("per-tick impedance"), "{stdout}");
        json(&summary)["injection_points"][0]["grf_per_newton"].clone()
    };
    let small_late = program("late.ron", "Step(start_s: 1.5, value: (-1.0, 0.0, 0.0))");
    let big_early = program(
        "early.ron",
        "Step(start_s: 0.5, end_s: 1.0, value: (-100.0, 0.0, 0.0))",
    );
    assert_eq!(small_late, big_early);
}
