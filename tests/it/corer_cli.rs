//! `coresim tool ...` end to end: the binary's summary, CSV and PNGs, and its errors.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn out_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("corer_cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn coresim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(args)
        .output()
        .expect("coresim runs")
}

fn check_png(path: &Path) {
    let (w, h, pixels) = coresim::image_io::read_rgba_png(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert_eq!((w, h), (900, 560));
    // Something besides the white background was drawn.
    assert!(
        pixels.chunks(4).filter(|p| p[0] < 128).count() > 2000,
        "{} looks empty",
        path.display()
    );
}

/// Runs `coresim tool ARGS... --out DIR`, which must succeed; returns its stdout, which must contain
/// every one of `expected`.
fn run_ok(args: &[&str], dir: &Path, expected: &[&str]) -> String {
    let mut all = args.to_vec();
    all.extend(["--out", dir.to_str().unwrap()]);
    let out = coresim(&all);
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "{all:?}\nstdout: {stdout}\nstderr: {stderr}"
    );
    for e in expected {
        assert!(stdout.contains(e), "{all:?}: no `{e}` in\n{stdout}");
    }
    stdout
}

#[test]
fn percussive_run_prints_its_summary_and_writes_csv_and_plots() {
    let dir = out_dir("percussive");
    let expected = [
        "rotary-percussive corer: preload 155 N, 800 RPM",
        "torque on the arm: steady mean 2.4",
        "steady state after",
        "impacts: 40.0 per second",
    ];
    run_ok(
        &["tool", "rotary-percussive", "--duration", "0.2"],
        &dir,
        &expected,
    );

    let csv = std::fs::read_to_string(dir.join("rotary-percussive.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(coresim::corer::trace::CSV_HEADER));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 20_000); // 0.2 s at 10 µs
    let last: Vec<f64> = rows[rows.len() - 1]
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    assert!(
        (last[0] - 0.2).abs() < 1e-9 && last[7] == 8.0,
        "last row {last:?}"
    );
    // The bit slides steadily at 800 RPM (2.1 m/s at 25 mm): it never sticks in the second half.
    let bit_speed = |row: &&str| row.split(',').nth(6).unwrap().parse::<f64>().unwrap();
    let slowest = rows[10_000..]
        .iter()
        .map(bit_speed)
        .fold(f64::MAX, f64::min);
    assert!(slowest > 1.0, "slowest bit speed {slowest} m/s");
    for plot in ["", "-zoom", "-impact"] {
        check_png(&dir.join(format!("rotary-percussive{plot}.png")));
    }
}

#[test]
fn friction_and_ultrasonic_runs_with_options() {
    let dir = out_dir("friction");
    let args = [
        "tool",
        "rotary-friction",
        "--preload",
        "155",
        "--rpm",
        "200",
        "--duration",
        "0.3",
        "--mount",
    ];
    let expected = [
        "compliant mount",
        "stick-slip cycles",
        "rigidly held, for comparison",
    ];
    run_ok(&args, &dir, &expected);
    assert!(dir.join("rotary-friction-mount.csv").exists());
    check_png(&dir.join("rotary-friction-mount.png"));

    let dir = out_dir("ultrasonic");
    let expected = [
        "axial force on the arm: steady mean",
        "free-mass hops:",
        "device rating 40 W",
    ];
    run_ok(
        &["tool", "ultrasonic", "--duration", "0.2"],
        &dir,
        &expected,
    );
    check_png(&dir.join("ultrasonic.png"));
    check_png(&dir.join("ultrasonic-zoom.png"));
}

#[test]
fn bad_values_give_clear_errors() {
    let dir = out_dir("errors");
    let d = dir.to_str().unwrap();
    let cases: [(&[&str], &str); 7] = [
        (
            &["tool", "rotary-friction", "--preload", "-5", "--out", d],
            "--preload -5",
        ),
        (
            &["tool", "rotary-percussive", "--rpm", "0", "--out", d],
            "--rpm 0",
        ),
        (
            &["tool", "ultrasonic", "--rpm", "100", "--out", d],
            "--rpm does not apply",
        ),
        (
            &["tool", "rotary-friction", "--duration", "0", "--out", d],
            "--duration 0: the simulated time",
        ),
        (
            &["tool", "rotary-friction", "--duration", "nan", "--out", d],
            "--duration NaN",
        ),
        (
            &["tool", "rotary-friction", "--duration", "1e6", "--out", d],
            "more than 2·10⁷ samples",
        ),
        (
            &["tool", "rotary-friction", "--preload", "0", "--out", d],
            "--preload 0: field `RotaryFriction.preload_n` = 0: must be in (0, 10000]",
        ),
    ];
    for (args, expected) in cases {
        let out = coresim(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
    assert!(!dir.exists(), "nothing written on error");
}

/// The bundled spec file, wherever the test runs from.
fn honeybee() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/tools/honeybee.ron")
        .display()
        .to_string()
}

/// The line of the summary that carries the mean torque.
fn torque_line(stdout: &str) -> &str {
    stdout
        .lines()
        .find(|l| l.contains("torque on the arm: steady mean"))
        .unwrap_or_else(|| panic!("no mean torque in\n{stdout}"))
}

#[test]
fn spec_file_runs_the_same_tool_as_the_named_one_and_flags_win_over_it() {
    let (by_name, by_spec) = (out_dir("by-name"), out_dir("by-spec"));
    let duration = ["--duration", "0.2"];
    let named = run_ok(
        &[&["tool", "rotary-friction"], &duration[..]].concat(),
        &by_name,
        &[],
    );
    let spec = honeybee();
    let from_file = run_ok(
        &[&["tool", "--spec", spec.as_str()], &duration[..]].concat(),
        &by_spec,
        &["rotary-friction corer: preload 155 N, 200 RPM, motor drive"],
    );
    assert_eq!(torque_line(&from_file), torque_line(&named));
    let csv = |dir: &Path| std::fs::read_to_string(dir.join("rotary-friction.csv")).unwrap();
    assert!(
        csv(&by_spec) == csv(&by_name),
        "the histories differ: honeybee.ron is not the rotary-friction defaults"
    );

    let dir = out_dir("spec-flags");
    let args = [
        "tool",
        "--spec",
        spec.as_str(),
        "--preload",
        "100",
        "--constant-speed",
    ];
    let stdout = run_ok(
        &[&args[..], &duration[..]].concat(),
        &dir,
        &["preload 100 N, 200 RPM, constant-speed drive"],
    );
    assert_ne!(torque_line(&stdout), torque_line(&named));

    // A spec with a mount runs through it, the rigidly held tool beside it, as `--mount` does.
    let mounted = spec_file("mounted.ron", "RotaryFriction((mount: Some(())))");
    let dir = out_dir("spec-mount");
    run_ok(
        &[&["tool", "--spec", mounted.as_str()], &duration[..]].concat(),
        &dir,
        &["compliant mount", "rigidly held, for comparison"],
    );
    assert!(dir.join("rotary-friction-mount.csv").exists());
}

/// A spec file with `body` in it, under the test's output folder; returns its path.
fn spec_file(name: &str, body: &str) -> String {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("corer_cli_specs");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, body).unwrap();
    path.display().to_string()
}

#[test]
fn bad_spec_files_give_errors_naming_file_field_and_value() {
    let unknown = spec_file(
        "unknown-field.ron",
        "RotaryFriction((\n    preload_n: 155.0,\n    drill: (bit_mas_kg: 0.5),\n))\n",
    );
    let bad_value = spec_file(
        "bad-value.ron",
        "RotaryFriction((\n    drill: (bit_mass_kg: -0.5),\n))\n",
    );
    let bad_law = spec_file(
        "bad-law.ron",
        "RotaryPercussive((drill: (friction_law: Coulomb(kinetic_ratio: 1.5))))\n",
    );
    let dir = out_dir("spec-errors");
    let d = dir.to_str().unwrap();
    let cases = [
        (
            unknown.clone(),
            format!("{unknown}:3:13: Unexpected field named `bit_mas_kg` in `DrillParams`"),
        ),
        (
            bad_value.clone(),
            format!("{bad_value}: field `RotaryFriction.drill.bit_mass_kg` = -0.5: must be > 0"),
        ),
        (
            bad_law.clone(),
            format!(
                "{bad_law}: field `RotaryPercussive.drill.friction_law.kinetic_ratio` = 1.5: must \
                 be in (0, 1]"
            ),
        ),
    ];
    for (file, expected) in cases {
        let out = coresim(&["tool", "--spec", &file, "--out", d]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{file} ran");
        assert!(stderr.contains(&expected), "{file}: {stderr}");
    }
    // A flag that spoils a good file is named as the culprit.
    let spec = honeybee();
    let out = coresim(&["tool", "--spec", &spec, "--rpm", "-3", "--out", d]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("--rpm -3: field `RotaryFriction.rpm` = -3: must be in (0, 3000]"),
        "{stderr}"
    );
    assert!(!dir.exists(), "nothing written on error");
}
