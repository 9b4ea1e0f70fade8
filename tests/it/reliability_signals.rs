//! Issue 19 item 2: temporary files removed on every exit path, signals included. Every command runs
//! the real `coresim` binary under a time limit.

use crate::common;

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Longest one command may take: a hang fails.
const LIMIT: Duration = Duration::from_secs(60);

/// The names in `dir`.
fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

#[test]
fn sigterm_to_a_long_tool_run_removes_its_temporary_csv_and_keeps_the_earlier_one() {
    // SIGTERM to a long `coresim tool … --duration 60` left an 80 MB temporary file.
    let dir = common::scratch("rel_tool_sigterm");
    let csv = dir.join("rotary-friction.csv");
    std::fs::write(&csv, "an earlier run's table\n").unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(["tool", "rotary-friction", "--duration", "60", "--out"])
        .arg(&dir)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    // Signalled while the table is being written: its temporary file exists and is growing.
    let start = Instant::now();
    while !names(&dir).iter().any(|n| n.contains(".tmp-")) {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the tool run ended before its table was being written"
        );
        assert!(start.elapsed() < LIMIT, "no temporary file appeared");
        std::thread::sleep(Duration::from_millis(2));
    }
    let pid = libc::pid_t::try_from(child.id()).expect("pid");
    // SAFETY: `kill` with a live child's pid and a valid signal number has no memory effects.
    assert_eq!(unsafe { libc::kill(pid, libc::SIGTERM) }, 0, "signal sent");
    let out = common::wait_limited(child, LIMIT, "tool after SIGTERM");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "128 + SIGTERM: {err}");
    assert!(err.contains("interrupted by SIGTERM"), "{err}");
    assert_eq!(
        names(&dir),
        ["rotary-friction.csv"],
        "the temporary file is removed and the earlier table kept"
    );
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        "an earlier run's table\n"
    );
}

#[test]
fn sigterm_to_inject_stops_its_run_at_a_tick_boundary_like_run() {
    // The commands without a tick boundary end at once on a signal; `inject` is a run and must stop
    // cleanly, with its summary saying so.
    let dir = common::scratch("rel_inject_sigterm");
    let (record, summary) = (dir.join("run.csv"), dir.join("summary.json"));
    let scenario = common::asset("rocky8_flat.ron");
    let program = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/programs/ramp_tool.ron");
    let child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .arg("inject")
        .arg(&scenario)
        .arg("--script")
        .arg(&program)
        .args(["--duration", "3000", "--record"])
        .arg(&record)
        .arg("--summary")
        .arg(&summary)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    let partial = dir.join("run.csv.partial");
    let start = Instant::now();
    while std::fs::read(&partial).map_or(0, |t| t.len()) < 100_000 {
        assert!(start.elapsed() < LIMIT, "no rows in {}", partial.display());
        std::thread::sleep(Duration::from_millis(10));
    }
    let pid = libc::pid_t::try_from(child.id()).expect("pid");
    // SAFETY: `kill` with a live child's pid and a valid signal number has no memory effects.
    assert_eq!(unsafe { libc::kill(pid, libc::SIGTERM) }, 0, "signal sent");
    let out = common::wait_limited(child, LIMIT, "inject after SIGTERM");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "{err}");
    assert_eq!(common::json(&summary)["run"]["interrupted"], true, "{err}");
    assert!(
        record.is_file() && !partial.exists(),
        "the record renamed whole"
    );
}
