//! The coring verdict and core-quality figures, in the console and the summary JSON, as a user runs
//! the bundled coring scenarios.

use crate::common;

/// Runs `coresim run SCENARIO ARGS… --summary FILE` on a bundled scenario and returns (stdout, the
/// summary JSON).
fn run(scenario: &str, args: &[&str], name: &str) -> (String, serde_json::Value) {
    run_file(&common::asset(scenario), args, name)
}

fn run_file(scenario: &std::path::Path, args: &[&str], name: &str) -> (String, serde_json::Value) {
    let summary = common::scratch(name).join("summary.json");
    let (scenario, summary_arg) = (scenario.to_str().unwrap(), summary.to_str().unwrap());
    let mut all = vec!["run", scenario];
    all.extend(args);
    all.extend(["--summary", summary_arg]);
    let out = common::coresim(&all);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (stdout, common::json(&summary))
}

fn f(v: &serde_json::Value, path: &[&str]) -> f64 {
    path.iter()
        .fold(v, |v, k| &v[*k])
        .as_f64()
        .unwrap_or_else(|| panic!("{path:?} is a number in {v}"))
}

#[test]
fn the_slip_event_is_held_with_accommodation_and_aborted_without_it() {
    let (text_on, on) = run(
        "rocky8_slip_accommodation.ron",
        &["--accommodation", "on"],
        "acc_on",
    );
    let (text_off, off) = run(
        "rocky8_slip_accommodation.ron",
        &["--accommodation", "off"],
        "acc_off",
    );
    eprintln!("{text_on}\n{text_off}");
    assert_eq!(on["coring"]["verdict"], "held", "{}", on["coring"]);
    assert_eq!(on["coring"]["started"], true);
    assert!(on["coring"]["reason"].is_null());
    assert!(on["slipped"].as_bool().expect("bool"), "the rover did slip");
    assert_eq!(off["coring"]["verdict"], "aborted", "{}", off["coring"]);
    assert_eq!(off["coring"]["reason"], "slip", "{}", off["coring"]);
    // The abort comes after the shove starts (1.5 s) and before the run ends.
    let t = f(&off, &["coring", "time_s"]);
    assert!(t > 1.5 && t < 4.0, "aborted at {t} s");
    let drift_on = f(&on, &["core_quality", "lateral_drift_peak_m"]);
    assert!(drift_on < 1e-3, "drift with accommodation {drift_on} m");
    for key in ["lateral_drift_rms_m", "tilt_peak_rad", "tilt_rms_rad"] {
        assert!(f(&on, &["core_quality", key]) >= 0.0, "{key}");
    }
    // Loads are those while coring: the preload the arm pushes, 50 N along the tool axis (−x).
    let fx = on["coring"]["rock_force_n"][0].as_f64().expect("number");
    assert!((fx + 50.0).abs() < 2.0, "rock force along x {fx} N");
    assert!(text_on.contains("coring: HELD"), "{text_on}");
    assert!(text_off.contains("coring: ABORTED at t = "), "{text_off}");
    assert!(
        text_on.contains("effective mass at the tool tip along its axis"),
        "{text_on}"
    );
    let m = f(&on, &["coring", "tool_effective_mass_kg"]);
    assert!(
        m > 0.0 && m < 10.0,
        "the arm's effective mass {m} kg (arm and tool: 5.4 kg)"
    );
}

#[test]
fn the_honeybee_over_the_slip_limit_holds_its_hole_but_the_rock_gets_only_what_the_ground_reacts() {
    // 155 N commanded; this pose's slip limit is ≈ 106 N: the rover slides back while the arm extends
    // after it (the hole holds), and from then on the rock gets what the wheels' friction reacts.
    let (text, s) = run("rocky8_core_horizontal_rotary.ron", &[], "rotary");
    assert!(s["slipped"].as_bool().expect("bool"), "{text}");
    assert_eq!(s["coring"]["verdict"], "held", "{text}");
    assert_eq!(f(&s, &["coring", "preload_n"]), 155.0);
    let axial = f(&s, &["coring", "axial_force_n"]);
    let grf_x = s["coring"]["grf_sum_n"][0].as_f64().expect("number");
    assert!(
        axial < 0.95 * 155.0 && axial > 90.0,
        "the rock got {axial:.2} N"
    );
    assert!(
        (axial - grf_x).abs() < 0.02 * axial,
        "what the rock gets ({axial:.2} N) is what the ground reacts ({grf_x:.2} N)"
    );
    assert!(
        text.contains(&format!("the rock got {axial:.1} N of the 155.0 N preload")),
        "{text}"
    );
}

#[test]
fn a_rotary_attempt_that_slips_off_the_rock_is_aborted_for_slip_with_the_loads_before() {
    // The ideal tool force on the extended arm under the joint PD: nothing follows the sliding rover.
    let path = common::scratch("honeybee_ideal").join("honeybee.ron");
    std::fs::write(&path, common::HONEYBEE_IDEAL_FORCE_RON).unwrap();
    let (text, s) = run_file(&path, &[], "honeybee_ideal_run");
    assert_eq!(s["coring"]["verdict"], "aborted", "{text}");
    assert_eq!(s["coring"]["reason"], "slip", "{text}");
    // While coring, before the abort, the wheels carried the 155 N preload's reaction.
    let grf_x = s["coring"]["grf_sum_n"][0].as_f64().expect("number");
    assert!(
        grf_x > 100.0,
        "ground pushed forward by {grf_x} N while coring"
    );
}

#[test]
fn accommodation_needs_the_operational_space_controller() {
    let flat = common::asset("rocky8_flat.ron");
    let out = common::coresim(&["run", flat.to_str().unwrap(), "--accommodation", "on"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--accommodation on: the scenario's arm is under the joint PD servo"),
        "{err}"
    );
}

#[test]
fn the_record_holds_the_rocks_force_on_the_tool_and_the_arms_depth_in_the_ground() {
    let dir = common::scratch("rock_columns");
    let record = dir.join("run.csv");
    let (_, summary) = run(
        "rocky8_core_vertical.ron",
        &["--record", record.to_str().unwrap()],
        "rock_columns_run",
    );
    let text = std::fs::read_to_string(&record).expect("record written");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("column {name} in {header:?}"))
    };
    let (t, on, fz, depth) = (
        col("time_s"),
        col("rock_in_contact"),
        col("rock_fz_n"),
        col("arm_in_ground_m"),
    );
    let (mut sum, mut n) = (0.0, 0.0);
    for line in lines {
        let v: Vec<&str> = line.split(',').collect();
        let num = |i: usize| v[i].parse::<f64>().expect("a number");
        assert_eq!(num(depth), 0.0, "the arm stays clear of the ground: {line}");
        if num(t) >= 1.0 {
            assert_eq!(v[on], "1", "the bit is on the rock at {} s", v[t]);
            sum += num(fz);
            n += 1.0;
        }
    }
    // The record's mean is the verdict's: the rock pushes the tool up by the preload less the impacts.
    let mean = sum / n;
    let verdict = summary["coring"]["rock_force_n"][2]
        .as_f64()
        .expect("number");
    assert!(
        (mean - verdict).abs() < 0.01,
        "record {mean:.4} N vs summary {verdict:.4} N"
    );
    assert!((mean - 49.49).abs() < 0.5, "rock pushes up by {mean:.3} N");
}

#[test]
fn a_run_that_ends_before_the_press_on_says_coring_did_not_start() {
    let (text, s) = run("rocky8_core_osc.ron", &["--duration", "0.4"], "not_started");
    assert!(
        text.contains("coring: NOT STARTED: the run ended at t = 0.400 s"),
        "{text}"
    );
    assert_eq!(
        s["coring"]["verdict"], "held",
        "nothing was lost: {}",
        s["coring"]
    );
    assert!(
        s["coring"]["detail"]
            .as_str()
            .unwrap()
            .starts_with("not started"),
        "{}",
        s["coring"]
    );
    assert_eq!(f(&s, &["coring", "cored_s"]), 0.0);
    assert_eq!(s["coring"]["started"], false);
}
