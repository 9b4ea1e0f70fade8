//! The whole sampling operation as phases (`operation: [..]`, the bundled
//! `rocky8_sample_operation.ron`): every phase runs in order; each balances its external forces in its
//! quasi-static part; the break-off torque reaches the ground as a yaw moment; the seating force is what
//! the 6-axis sensor reads; a phase that fails stops the operation with its reason; bad phases are
//! refused naming the field.

use crate::common;

use std::sync::Arc;

use coresim::math::DVec3;
use coresim::runtime::operation::{OperationSummary, PhaseVerdict, Reason};
use coresim::runtime::{Prepared, RunOptions, prepare, run};
use coresim::scenario::{self, PhaseSpec, Rover, Scenario};
use coresim::sim::State;

const BUNDLED: &str = "rocky8_sample_operation.ron";

/// Runs `p` to its duration on the physics thread with the operation's watch; returns its summary and
/// the final state.
fn operate(p: &Prepared) -> (OperationSummary, State, serde_json::Value) {
    let model = Arc::new(p.model.clone());
    let out = run(
        model.clone(),
        p.start.clone(),
        p.script.sources().unwrap(),
        RunOptions {
            operation: p.script.operation_monitor(),
            ..RunOptions::new(p.script.ticks(&model))
        },
    )
    .unwrap()
    .join()
    .unwrap();
    let json = serde_json::to_value(&out.summary).unwrap();
    (
        out.summary.operation.expect("an operation"),
        out.state,
        json,
    )
}

/// Per phase, over its quasi-static part (its last quarter): the mean of ΣGRF + rock + applied + m·g
/// (N), the mean ground yaw moment about the vertical through `site` (N·m), the mean sensor force (N)
/// and tool axis, measured here from the snapshots, independently of the operation's own watch.
struct Window {
    n: f64,
    residual: DVec3,
    yaw: f64,
    sensor: DVec3,
    axis: DVec3,
}

fn windows(p: &Prepared) -> Vec<(&'static str, Window)> {
    let plan = p.script.operation.as_ref().unwrap();
    let site = plan.site_world.unwrap().0;
    let mut out: Vec<(&'static str, Window)> = plan
        .phases
        .iter()
        .map(|ph| {
            let w = Window {
                n: 0.0,
                residual: DVec3::ZERO,
                yaw: 0.0,
                sensor: DVec3::ZERO,
                axis: DVec3::ZERO,
            };
            (ph.name, w)
        })
        .collect();
    let mg = p.model.gravity * p.model.mass_kg();
    common::run(p, None, p.script.duration_s, |s| {
        let snap = &s.snapshot;
        let t = snap.time_s;
        for (ph, (_, w)) in plan.phases.iter().zip(out.iter_mut()) {
            if t >= ph.start_s + 0.75 * (ph.end_s - ph.start_s) && t < ph.end_s {
                w.n += 1.0;
                w.residual += snap.grf_sum() + snap.rock.force + snap.applied_force_sum() + mg;
                w.yaw += snap
                    .wheels
                    .iter()
                    .map(|c| (c.point - site).cross(c.force).z)
                    .sum::<f64>();
                w.sensor += snap.tool_mount_wrench.force;
                w.axis += snap.tool_axis;
            }
        }
    });
    for (_, w) in &mut out {
        w.residual /= w.n;
        w.yaw /= w.n;
        w.sensor /= w.n;
        w.axis = w.axis.normalize();
    }
    out
}

fn phase_spec<'a>(s: &'a mut Scenario, name: &str) -> &'a mut PhaseSpec {
    s.operation.iter_mut().find(|p| p.name() == name).unwrap()
}

#[test]
fn the_bundled_operation_runs_every_phase_in_order() {
    let p = common::prepared(BUNDLED);
    let (op, _, json) = operate(&p);
    let names: Vec<&str> = op.phases.iter().map(|ph| ph.name).collect();
    assert_eq!(names, PhaseSpec::ORDER, "every phase, in the paper's order");
    assert_eq!(op.verdict, PhaseVerdict::Held, "{op:#?}");
    assert!(op.not_run.is_empty());
    let plan = p.script.operation.as_ref().unwrap();
    for (i, (ph, planned)) in op.phases.iter().zip(&plan.phases).enumerate() {
        assert_eq!(ph.verdict, PhaseVerdict::Held, "{} {}", ph.name, ph.detail);
        assert_eq!((ph.start_s, ph.end_s), (planned.start_s, planned.end_s));
        let j = &json["operation"]["phases"][i];
        assert_eq!(j["name"], ph.name);
        assert_eq!(j["verdict"], "held");
        assert!(j["reason"].is_null());
        assert_eq!(j["start_s"].as_f64(), Some(planned.start_s));
        assert_eq!(j["end_s"].as_f64(), Some(planned.end_s));
    }
    assert!((op.depth_m - 0.03).abs() < 1e-12, "cored to 30 mm");
    // The hole held across percussion, coring and break-off: the bit stayed in its kerf.
    for ph in &op.phases[1..4] {
        let q = ph.core_quality.expect("in the hole");
        assert!(q.lateral_drift_peak_m < 2.0e-3, "{}: {q:?}", ph.name);
    }
}

#[test]
fn each_phase_balances_its_external_forces_in_its_quasi_static_part() {
    let p = common::prepared(BUNDLED);
    let weight = p.model.weight_n();
    for (name, w) in windows(&p) {
        let err = w.residual.length() / weight;
        println!("{name:<17} balance error {:.4} %", 100.0 * err);
        assert!(w.n > 100.0, "{name}: a quasi-static part");
        assert!(
            err < 0.005,
            "{name}: ΣGRF + rock + applied + m·g = {:?} N",
            w.residual
        );
    }
}

#[test]
fn the_break_off_torque_shows_in_the_grounds_yaw_moment() {
    let p = common::prepared(BUNDLED);
    let torque = match p.script.operation.as_ref().unwrap().phases[3].kind {
        coresim::runtime::operation::Kind::BreakOff { torque_nm, .. } => torque_nm,
        other => panic!("phase 3 is the break-off, not {other:?}"),
    };
    let w = windows(&p);
    let (before, during) = (&w[1].1, &w[3].1);
    assert_eq!((w[1].0, w[3].0), ("percussion_start", "break_off"));
    // The bit is vertical: the core's torque on it, −axis·T, is a yaw moment +T on the rover that the
    // ground must cancel (about the site; the bending load acts at the site and adds none).
    let axis_z = during.axis.z;
    assert!(axis_z < -0.999, "the bit points down: {:?}", during.axis);
    let expected = torque * axis_z;
    let change = during.yaw - before.yaw;
    println!(
        "ground yaw moment {:.4} → {:.4} N·m (expected change {expected:.3})",
        before.yaw, during.yaw
    );
    assert!(
        (change - expected).abs() < 0.02 * torque,
        "the ground's yaw moment changed by {change:.4} N·m for a {torque} N·m break-off torque"
    );
}

#[test]
fn the_seating_force_is_read_at_the_six_axis_sensor() {
    let p = common::prepared(BUNDLED);
    let seating = match p.script.operation.as_ref().unwrap().phases[7].kind {
        coresim::runtime::operation::Kind::Insert { seating_n } => seating_n,
        other => panic!("phase 7 is the insertion, not {other:?}"),
    };
    let w = windows(&p);
    let insert = &w[7].1;
    assert_eq!(w[7].0, "insert");
    // The sensor reads what the tool puts on the arm: its weight and the groove's push back up the
    // sleeve's axis.
    let weight = p.model.gravity * p.model.tool.mass_kg;
    let read = (insert.sensor - weight).dot(-insert.axis);
    println!("seating {seating} N, sensor {read:.4} N");
    assert!(
        (read - seating).abs() < 0.01 * seating,
        "the sensor reads {read:.3} N of a {seating} N seating force"
    );
}

/// The bundled operation on a 20 kg rover with a 20 N preload (so it does not tip while pressing on)
/// and a 12 N·m break-off torque: the wheels cannot hold the torque and the bending load.
fn too_light() -> Scenario {
    let mut s = common::scenario(BUNDLED);
    match &mut s.rover {
        Rover::Family(f) => f.total_mass_kg = 20.0,
        other => panic!("the bundled rover is the family's: {other:?}"),
    }
    if let Some(coresim::corer::ToolSpec::RotaryPercussive(t)) = &mut s.tool {
        t.preload_n = 20.0;
    }
    if let PhaseSpec::BreakOff(b) = phase_spec(&mut s, "break_off") {
        b.torque_nm = 12.0;
    }
    s
}

#[test]
fn a_rover_too_light_for_the_break_off_stops_the_operation_there() {
    let p = common::prepared_from(&too_light(), "too_light");
    let (op, state, json) = operate(&p);
    assert_eq!(op.verdict, PhaseVerdict::Failed, "{op:#?}");
    assert_eq!(op.failed_phase, Some("break_off"));
    assert_eq!(op.reason, Some(Reason::Slip));
    let ran: Vec<&str> = op.phases.iter().map(|ph| ph.name).collect();
    assert_eq!(ran, ["approach", "percussion_start", "core", "break_off"]);
    assert_eq!(op.not_run, PhaseSpec::ORDER[4..]);
    let last = op.phases.last().unwrap();
    assert!(last.detail.contains("slipped"), "{}", last.detail);
    assert!(last.end_s < last.planned_end_s);
    // The run stopped with the operation.
    assert!(
        state.snapshot.time_s <= last.end_s + 1e-9,
        "{}",
        state.snapshot.time_s
    );
    let j = &json["operation"];
    assert_eq!(j["failed_phase"], "break_off");
    assert_eq!(j["reason"], "slip");
    assert_eq!(j["phases"][3]["verdict"], "failed");
    assert_eq!(j["phases"][3]["reason"], "slip");
    assert_eq!(
        j["phases"].as_array().unwrap().len(),
        4,
        "the JSON lists the phases that ran"
    );
}

/// The error a broken copy of the bundled operation gets.
fn refused(edit: impl FnOnce(&mut Scenario)) -> String {
    let mut s = common::scenario(BUNDLED);
    edit(&mut s);
    match prepare(&s, "op.ron") {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted"),
    }
}

#[test]
fn phases_out_of_order_are_refused() {
    let e = refused(|s| s.operation.swap(1, 2));
    assert!(
        e.starts_with("op.ron: field `operation[2]` = percussion_start: is out of order after operation[1] (core)"),
        "{e}"
    );
}

#[test]
fn overlapping_phases_are_refused() {
    let e = refused(|s| {
        if let PhaseSpec::Core(c) = phase_spec(s, "core") {
            c.start_s = 5.0;
        }
    });
    assert_eq!(
        e,
        "op.ron: field `operation[2].start_s` = 5: overlaps operation[1] (percussion_start), which ends at 5.5 s"
    );
}

#[test]
fn a_depth_beyond_the_bit_is_refused() {
    let e = refused(|s| {
        if let PhaseSpec::Core(c) = phase_spec(s, "core") {
            c.depth_m = 0.08;
        }
    });
    assert!(
        e.starts_with("op.ron: field `operation[2].depth_m` = 0.08: is beyond the bit's length (operation[2].bit_length_m = 0.05 m)"),
        "{e}"
    );
}

#[test]
fn a_container_out_of_reach_is_refused() {
    let e = refused(|s| {
        if let Rover::Family(f) = &mut s.rover {
            f.sample_container.mouth_m = [-0.28, -0.18, 0.455];
        }
    });
    assert!(
        e.starts_with("op.ron: field `rover.sample_container.mouth_m` = [-0.28, -0.18, 0.455]: the sample container is out of the arm's reach"),
        "{e}"
    );
}

#[test]
fn a_core_site_out_of_reach_is_refused() {
    let e = refused(|s| {
        if let PhaseSpec::Approach(a) = phase_spec(s, "approach") {
            a.site_m = [1.5, 0.14, 0.083];
        }
    });
    assert!(
        e.starts_with("op.ron: field `operation[0].site_m` = [1.5, 0.14, 0.083]:"),
        "{e}"
    );
}

#[test]
fn an_unknown_phase_field_is_named() {
    let text = "Scenario(\n  operation: [\n    Stow((start_s: 0.0, end_s: 1.0, speed_mps: 2.0)),\n  ],\n)\n";
    let e = scenario::parse(text, "op.ron").unwrap_err().to_string();
    assert!(e.starts_with("op.ron:3:"), "{e}");
    assert!(e.contains("speed_mps"), "{e}");
}

#[test]
fn coresim_run_prints_the_timeline_and_records_the_phase() {
    let dir = common::scratch("operation_run");
    let (csv, summary) = (dir.join("run.csv"), dir.join("summary.json"));
    let scenario = common::asset(BUNDLED);
    let out = common::coresim(&[
        "run",
        scenario.to_str().unwrap(),
        "--record",
        csv.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("operation: DONE, every phase held"), "{text}");
    for name in PhaseSpec::ORDER {
        assert!(text.contains(&format!("    {name} ")), "{name} in\n{text}");
    }
    let record = std::fs::read_to_string(&csv).unwrap();
    let mut lines = record.lines();
    assert!(lines.next().unwrap().ends_with(",phase"));
    let phases: Vec<&str> = lines.map(|l| l.rsplit(',').next().unwrap()).collect();
    let mut seen: Vec<&str> = Vec::new();
    for ph in phases {
        if seen.last() != Some(&ph) {
            seen.push(ph);
        }
    }
    assert_eq!(
        seen,
        PhaseSpec::ORDER,
        "the record's phase column, in order"
    );
    let json = common::json(&summary);
    assert_eq!(json["operation"]["phases"][2]["name"], "core");
}

#[test]
fn a_run_without_an_operation_has_no_phase_column_and_no_operation() {
    let dir = common::scratch("operation_none");
    let (csv, summary) = (dir.join("run.csv"), dir.join("summary.json"));
    let scenario = common::asset("rocky8_core_vertical.ron");
    let out = common::coresim(&[
        "run",
        scenario.to_str().unwrap(),
        "--duration",
        "0.2",
        "--record",
        csv.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let record = std::fs::read_to_string(&csv).unwrap();
    assert!(!record.lines().next().unwrap().contains("phase"));
    assert!(common::json(&summary).get("operation").is_none());
}

#[test]
fn an_operations_record_replays_bit_for_bit() {
    let dir = common::scratch("operation_replay");
    let (first, again) = (dir.join("first.csv"), dir.join("again.csv"));
    let scenario = common::asset(BUNDLED);
    let scenario = scenario.to_str().unwrap();
    let out = common::coresim(&["run", scenario, "--record", first.to_str().unwrap()]);
    assert!(out.status.success());
    let out = common::coresim(&[
        "run",
        scenario,
        "--replay",
        first.to_str().unwrap(),
        "--record",
        again.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("operation: DONE, every phase held"));
    assert_eq!(
        std::fs::read(&first).unwrap(),
        std::fs::read(&again).unwrap()
    );
}

#[test]
fn frames_name_the_phase_going_on() {
    use coresim::render::extract::Extractor;
    use coresim::render::{Camera, CameraPreset};
    let p = common::prepared(BUNDLED);
    let extractor = Extractor::new(&p.model, &p.start.snapshot);
    let mut seen: Vec<String> = Vec::new();
    common::run(&p, None, p.script.duration_s, |s| {
        if s.snapshot.tick % 1000 != 500 {
            return;
        }
        let frame = extractor.frame(&p.model, &s.snapshot, Camera::Preset(CameraPreset::Iso));
        let line = frame
            .overlay_lines
            .iter()
            .find_map(|l| l.strip_prefix("phase: "))
            .expect("a frame names the phase")
            .to_string();
        if seen.last() != Some(&line) {
            seen.push(line);
        }
    });
    assert_eq!(
        seen,
        PhaseSpec::ORDER,
        "one frame a second names each phase in turn"
    );
    // Without an operation a frame names none.
    let plain = common::prepared("rocky8_core_vertical.ron");
    let frame = Extractor::new(&plain.model, &plain.start.snapshot).frame(
        &plain.model,
        &plain.start.snapshot,
        Camera::Preset(CameraPreset::Iso),
    );
    assert!(frame.overlay_lines.iter().all(|l| !l.starts_with("phase:")));
}
