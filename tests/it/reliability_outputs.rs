//! Issue 19's reproducers for outputs: every input a command reads is in its output plan, links are
//! written through (or refused), and a path that cannot be a file is refused before the run. Each test
//! opens with the symptom as it was reported and runs the real binary under a time limit.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

/// Longest a refused or short command may take, s: a hang shows up as a failure.
const LIMIT: Duration = Duration::from_secs(60);

fn coresim_in(dir: &Path, args: &[&str]) -> Output {
    let child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(args)
        .current_dir(dir)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    common::wait_limited(child, LIMIT, &args.join(" "))
}

/// The command failed cleanly (exit 1, no panic) and its message holds every one of `names`.
fn assert_refused(out: &Output, names: &[&str]) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "expected a refusal:\n{err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in names {
        assert!(err.contains(n), "the message should name {n:?}:\n{err}");
    }
}

fn flat() -> String {
    common::asset("rocky8_flat.ron").display().to_string()
}

/// Copies a bundled file (relative to `assets/`) into `dir` as `name`.
fn copy_asset(dir: &Path, from: &str, name: &str) -> PathBuf {
    let to = dir.join(name);
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("assets")
            .join(from),
        &to,
    )
    .expect("copy asset");
    to
}

#[test]
fn record_over_the_device_script_is_refused_and_the_script_kept() {
    // `--record F --device script:F` deleted the device script, then failed with "cannot read".
    let dir = common::scratch("rel19_record_over_device");
    let script = copy_asset(&dir, "devices/push_tool.ron", "dev.ron");
    let before = std::fs::read(&script).unwrap();
    let out = coresim_in(
        &dir,
        &[
            "run",
            &flat(),
            "--duration",
            "0.05",
            "--record",
            "dev.ron",
            "--device",
            "script:dev.ron",
        ],
    );
    assert_refused(&out, &["--record", "dev.ron", "--device"]);
    assert_eq!(
        std::fs::read(&script).unwrap(),
        before,
        "the script survives"
    );
}

#[test]
fn summary_over_the_coupling_is_refused_and_the_coupling_kept() {
    // `--summary F --coupling F` deleted the coupling file.
    let dir = common::scratch("rel19_summary_over_coupling");
    copy_asset(&dir, "devices/push_tool.ron", "dev.ron");
    std::fs::write(dir.join("c.ron"), "Coupling()\n").unwrap();
    let out = coresim_in(
        &dir,
        &[
            "run",
            &flat(),
            "--duration",
            "0.05",
            "--device",
            "script:dev.ron",
            "--coupling",
            "./c.ron",
            "--summary",
            "c.ron",
        ],
    );
    assert_refused(&out, &["--summary", "c.ron", "--coupling"]);
    assert_eq!(
        std::fs::read_to_string(dir.join("c.ron")).unwrap(),
        "Coupling()\n"
    );
}

#[test]
fn inject_recording_over_its_program_is_refused_and_the_program_kept() {
    // `inject --script P --record P` overwrote the program with CSV and exited 0.
    let dir = common::scratch("rel19_inject_over_program");
    let program = copy_asset(&dir, "programs/ramp_tool.ron", "p.ron");
    let before = std::fs::read(&program).unwrap();
    let out = coresim_in(
        &dir,
        &[
            "inject",
            &flat(),
            "--script",
            "p.ron",
            "--record",
            "sub/../p.ron",
            "--duration",
            "0.05",
        ],
    );
    assert_refused(&out, &["--record", "--script"]);
    assert_eq!(
        std::fs::read(&program).unwrap(),
        before,
        "the program survives"
    );
}

#[test]
fn tool_outputs_over_the_spec_and_export_over_the_scenario_are_refused() {
    // The tool's spec and the exported scenario were outside any output plan.
    let dir = common::scratch("rel19_tool_export_inputs");
    let spec = copy_asset(&dir, "tools/honeybee.ron", "rotary-friction.csv");
    let before = std::fs::read(&spec).unwrap();
    let out = coresim_in(
        &dir,
        &[
            "tool",
            "--spec",
            "rotary-friction.csv",
            "--out",
            ".",
            "--duration",
            "0.05",
        ],
    );
    assert_refused(&out, &["--out", "--spec"]);
    assert_eq!(std::fs::read(&spec).unwrap(), before, "the spec survives");

    let scenario = copy_asset(&dir, "scenarios/rocky8_flat.ron", "s.ron");
    let before = std::fs::read(&scenario).unwrap();
    let out = coresim_in(&dir, &["export", "mjcf", "s.ron", "-o", "./s.ron"]);
    assert_refused(&out, &["--output", "the scenario"]);
    assert_eq!(std::fs::read(&scenario).unwrap(), before);
}

#[test]
fn a_record_through_a_link_updates_the_target_and_keeps_the_link() {
    // An output path that is a symlink was replaced by a regular file.
    let dir = common::scratch("rel19_record_through_link");
    std::fs::create_dir_all(dir.join("data")).unwrap();
    std::fs::write(dir.join("data/real.csv"), "old\n").unwrap();
    std::os::unix::fs::symlink("data/real.csv", dir.join("link.csv")).unwrap();
    let out = coresim_in(
        &dir,
        &["run", &flat(), "--duration", "0.05", "--record", "link.csv"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let link = std::fs::symlink_metadata(dir.join("link.csv")).unwrap();
    assert!(link.file_type().is_symlink(), "the link is kept");
    let text = std::fs::read_to_string(dir.join("data/real.csv")).unwrap();
    assert!(text.starts_with("tick,"), "the target holds the record");
    assert_eq!(text.lines().count(), 51, "a header and 50 rows");
    assert!(!dir.join("data/real.csv.partial").exists());
}

#[test]
fn a_summary_into_a_link_to_this_process_stream_is_refused_and_the_link_kept() {
    // As root, `--summary /dev/stdout` replaced the system's `/dev/stdout` link by a regular file.
    let dir = common::scratch("rel19_summary_to_stream");
    // Here stdout goes to a file, as in `coresim run ... > out.txt`.
    std::os::unix::fs::symlink("/proc/self/fd/1", dir.join("stdout")).unwrap();
    let printed = std::fs::File::create(dir.join("out.txt")).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(["run", &flat(), "--duration", "0.05", "--summary", "stdout"])
        .current_dir(&dir)
        .stdout(printed)
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    let out = common::wait_limited(child, LIMIT, "run --summary stdout");
    assert_refused(&out, &["--summary", "stdout", "stream"]);
    let link = std::fs::symlink_metadata(dir.join("stdout")).unwrap();
    assert!(link.file_type().is_symlink(), "the link is kept");
    assert!(
        dir.join("out.txt").is_file(),
        "the redirected output is kept"
    );
}

#[test]
fn an_output_ending_in_a_slash_is_refused_before_the_run() {
    // `--record DIR/new/` ran the whole simulation, then failed "Not a directory" and left the partial.
    let dir = common::scratch("rel19_trailing_slash");
    let out = coresim_in(
        &dir,
        &["run", &flat(), "--duration", "0.05", "--record", "new/"],
    );
    assert_refused(&out, &["--record", "new/", "slash"]);
    assert!(
        String::from_utf8_lossy(&out.stdout).is_empty(),
        "nothing ran"
    );
    assert!(!dir.join("new.partial").exists() && !dir.join("new/.partial").exists());
}
