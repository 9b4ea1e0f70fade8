//! `--set PATH=VALUE` on the command line does what the same change written in the scenario file does,
//! byte for byte, and a bad path or value is refused naming the flag, before anything is written.

use crate::common;

use std::path::{Path, PathBuf};

use common::{asset, coresim, scratch};

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// A copy of the bundled scenario `name` in `dir`, with `from` replaced by `to` (which must be there).
fn edited_copy(dir: &Path, name: &str, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(asset(name)).expect("bundled scenario");
    assert!(text.contains(from), "{name} has no {from:?}");
    let path = dir.join(name);
    std::fs::write(&path, text.replacen(from, to, 1)).expect("write the copy");
    path
}

/// The record of `coresim run SCENARIO --duration 0.5 ARGS...` (a push at the tool tip from 0.1 s, so
/// friction matters).
fn record(dir: &Path, label: &str, scenario: &Path, args: &[&str]) -> Vec<u8> {
    let csv = dir.join(format!("{label}.csv"));
    let mut all = vec![
        "run",
        s(scenario),
        "--duration",
        "0.5",
        "--push=-90,0,0",
        "--push-start",
        "0.1",
        "--record",
        s(&csv),
    ];
    all.extend_from_slice(args);
    let out = coresim(&all);
    assert!(
        out.status.success(),
        "{label}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(&csv).expect("record written")
}

/// `--set` flags on the bundled `name` and the copy with `from` written as `to` record the same bytes,
/// and differ from the unmodified scenario.
fn same_as_the_file(label: &str, name: &str, sets: &[&str], from: &str, to: &str) {
    let dir = scratch(&format!("set_flag_{label}"));
    let copy = edited_copy(&dir, name, from, to);
    let mut args = Vec::new();
    for set in sets {
        args.extend(["--set", *set]);
    }
    let flagged = record(&dir, "flagged", &asset(name), &args);
    assert!(
        flagged == record(&dir, "file", &copy, &[]),
        "{label}: --set and the edited file record different runs"
    );
    assert!(
        flagged != record(&dir, "unmodified", &asset(name), &[]),
        "{label}: --set changed nothing"
    );
}

#[test]
fn set_records_the_same_bytes_as_the_file_saying_so() {
    same_as_the_file(
        "friction",
        "rocky8_flat.ron",
        &["friction.static_mu=0.3", "friction.dynamic_mu=0.3"],
        "static_mu: 0.5, dynamic_mu: 0.5",
        "static_mu: 0.3, dynamic_mu: 0.3",
    );
}

#[test]
fn set_creates_a_field_the_file_lacks_and_a_whole_tool() {
    same_as_the_file(
        "mount",
        "rocky8_flat.ron",
        &["arm.mount_m=(0.1,0.0,0.35)"],
        "arm: (joint_targets_deg: (0.0, 0.0, 0.0, 0.0, 0.0)),",
        "arm: (joint_targets_deg: (0.0, 0.0, 0.0, 0.0, 0.0), mount_m: (0.1, 0.0, 0.35)),",
    );
    same_as_the_file(
        "tool",
        "rocky8_flat.ron",
        &[
            "tool=Some(RotaryFriction((preload_n: 100.0)))",
            "tool_start_s=0.2",
        ],
        "duration_s: 3.0,",
        "duration_s: 3.0, tool: Some(RotaryFriction((preload_n: 100.0))), tool_start_s: 0.2,",
    );
}

#[test]
fn set_reaches_through_an_enum_wrapper() {
    same_as_the_file(
        "osc",
        "rocky8_core_osc.ron",
        &["arm.controller.position_hz=4.0"],
        "controller: Osc((accommodation: true)),",
        "controller: Osc((accommodation: true, position_hz: 4.0)),",
    );
}

#[test]
fn set_edits_a_list_element() {
    same_as_the_file(
        "joint",
        "rocky8_flat.ron",
        &["arm.joint_targets_deg[1]=-10"],
        "joint_targets_deg: (0.0, 0.0, 0.0, 0.0, 0.0)",
        "joint_targets_deg: (0.0, -10.0, 0.0, 0.0, 0.0)",
    );
}

/// `coresim run rocky8_flat.ron --set SET --summary F` is refused: status not 0, F not written, and
/// stderr holds each of `names`; returns stderr.
fn refused(label: &str, set: &str, names: &[&str]) -> String {
    let dir = scratch(&format!("set_flag_refused_{label}"));
    let summary = dir.join("summary.json");
    let out = coresim(&[
        "run",
        s(&asset("rocky8_flat.ron")),
        "--duration",
        "0.1",
        "--set",
        set,
        "--summary",
        s(&summary),
    ]);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "{label}: accepted\n{err}");
    assert!(!summary.exists(), "{label}: the summary was written");
    assert!(err.contains(&format!("--set {set}")), "{label}: {err}");
    for name in names {
        assert!(err.contains(name), "{label}: no {name:?} in\n{err}");
    }
    err
}

#[test]
fn bad_paths_and_values_are_refused_naming_the_flag() {
    refused(
        "unknown",
        "frictoin.static_mu=0.3",
        &["`frictoin`", "did you mean `friction`"],
    );
    refused(
        "not_a_number",
        "friction.static_mu=abc",
        &["field `friction.static_mu`"],
    );
    let err = refused(
        "negative",
        "friction.static_mu=-1",
        &["field `friction.static_mu` = -1: must be >= 0"],
    );
    assert!(!err.contains("unexpected argument"), "{err}");
    refused(
        "into_a_number",
        "gravity_mps2.x=1",
        &["`gravity_mps2`", "not a struct"],
    );
    refused("no_value", "nothing", &["expected PATH=VALUE"]);
}

/// Runs `coresim ARGS...`, which must succeed, and returns the bytes of `file`, which it must write.
fn output(args: &[&str], file: &Path) -> Vec<u8> {
    let out = coresim(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(file).unwrap_or_else(|e| panic!("{args:?}: {}: {e}", file.display()))
}

#[test]
fn inject_sweep_and_min_mass_take_set_as_the_file() {
    let dir = scratch("set_flag_commands");

    let flat = edited_copy(
        &dir,
        "rocky8_flat.ron",
        "grip_n_per_m: 2.0e5",
        "grip_n_per_m: 1e5",
    );
    let sweep = |scenario: &Path, sets: &[&str], out: &str| {
        let out = dir.join(out);
        let mut args = vec!["sweep", s(scenario), "--mu", "0.5", "--iterations", "3"];
        args.extend_from_slice(sets);
        args.extend(["--out", s(&out)]);
        output(&args, &out.join("slip_boundary.json"))
    };
    let set = ["--set", "friction.grip_n_per_m=1e5"];
    let flagged = sweep(&asset("rocky8_flat.ron"), &set, "sweep_flagged");
    assert!(flagged == sweep(&flat, &[], "sweep_file"), "sweep");
    assert!(flagged != sweep(&asset("rocky8_flat.ron"), &[], "sweep_unmodified"));

    let name = "rocky8_core_horizontal_rotary.ron";
    let short = edited_copy(&dir, name, "duration_s: 4.0", "duration_s: 1.0");
    let min_mass = |scenario: &Path, sets: &[&str], json: &str| {
        let json = dir.join(json);
        let mut args = vec![
            "min-mass",
            s(scenario),
            "--max",
            "100",
            "--resolution",
            "25",
        ];
        args.extend_from_slice(sets);
        args.extend(["--json", s(&json)]);
        output(&args, &json)
    };
    let set = ["--set", "duration_s=1.0"];
    assert!(
        min_mass(&asset(name), &set, "flagged.json") == min_mass(&short, &[], "file.json"),
        "min-mass"
    );

    let program = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs/ramp_tool.ron");
    let inject = |scenario: &Path, sets: &[&str], csv: &str| {
        let csv = dir.join(csv);
        let mut args = vec!["inject", s(scenario), "--script", s(&program)];
        args.extend(["--duration", "1.5", "--record", s(&csv)]);
        args.extend_from_slice(sets);
        output(&args, &csv)
    };
    let set = ["--set", "friction.grip_n_per_m=1e5"];
    let flagged = inject(&asset("rocky8_flat.ron"), &set, "flagged.csv");
    assert!(flagged == inject(&flat, &[], "file.csv"), "inject");
    assert!(flagged != inject(&asset("rocky8_flat.ron"), &[], "unmodified.csv"));
}
