//! Issue 12's reproducers, one test per symptom, each opening with the symptom as it was reported.
//! Every command runs the real `coresim` binary under a time limit, so a hang fails instead of blocking.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Longest a refused or short command may take, s: a hang shows up as a failure.
const LIMIT: Duration = Duration::from_secs(60);

fn command(args: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_coresim"));
    c.args(args).env("XDG_RUNTIME_DIR", "/tmp");
    c
}

fn run_limited(mut c: Command, what: &str) -> Output {
    let child = c
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    common::wait_limited(child, LIMIT, what)
}

fn coresim(args: &[&str]) -> Output {
    run_limited(command(args), &args.join(" "))
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The command failed cleanly (exit 1, no panic) and its message holds every one of `names`.
fn assert_refused(out: &Output, names: &[&str]) {
    let err = stderr(out);
    assert_eq!(
        out.status.code(),
        Some(1),
        "expected a clean refusal:\n{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    for n in names {
        assert!(err.contains(n), "the message should name {n:?}:\n{err}");
    }
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write test file");
    p
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// Runs a one-line scenario for 0.05 s and expects it refused, naming `field`.
fn assert_scenario_refused(test: &str, text: &str, names: &[&str]) {
    let dir = common::scratch(test);
    let file = write(&dir, "s.ron", text);
    let out = coresim(&["run", s(&file), "--duration", "0.05"]);
    assert_refused(&out, names);
}

#[test]
fn record_over_the_scenario_is_refused_and_the_scenario_kept() {
    // `coresim run my.ron --duration 0.2 --record my.ron` overwrote the scenario with CSV, exit 0.
    let dir = common::scratch("rel_record_over_input");
    let scenario = dir.join("my.ron");
    std::fs::copy(common::asset("rocky8_flat.ron"), &scenario).unwrap();
    let before = std::fs::read(&scenario).unwrap();
    let out = coresim(&[
        "run",
        s(&scenario),
        "--duration",
        "0.2",
        "--record",
        s(&scenario),
    ]);
    assert_refused(&out, &["--record", "the scenario"]);
    assert_eq!(std::fs::read(&scenario).unwrap(), before, "scenario intact");
}

#[test]
fn record_and_summary_at_one_path_are_refused() {
    // `--record X --summary X` wrote JSON over the CSV.
    let dir = common::scratch("rel_same_output");
    let x = dir.join("x.out");
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&[
        "run",
        s(&scenario),
        "--duration",
        "0.2",
        "--record",
        s(&x),
        "--summary",
        &format!("{}/./x.out", dir.display()),
    ]);
    assert_refused(&out, &["--summary", "--record"]);
    assert!(!x.exists(), "nothing written");
}

#[test]
fn frames_into_a_used_folder_are_refused_and_overwrite_replaces_the_stale_frames() {
    // `--frames` into a used folder kept stale frames that `--video` then encoded.
    let dir = common::scratch("rel_frames_used");
    let frames = dir.join("frames");
    std::fs::create_dir_all(&frames).unwrap();
    let stale = write(&frames, "frame_00099.png", "stale");
    let notes = write(&frames, "notes.txt", "mine");
    let scenario = common::asset("rocky8_flat.ron");
    let args = [
        "run",
        s(&scenario),
        "--duration",
        "0.08",
        "--frames",
        s(&frames),
        "--size",
        "32x24",
    ];
    let out = coresim(&args);
    assert_refused(&out, &["--frames", "--overwrite"]);
    assert!(stale.exists(), "a refused run removes nothing");

    let out = coresim(&[&args[..], &["--overwrite"]].concat());
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(!stale.exists(), "the earlier run's frame is gone");
    assert!(notes.exists(), "files that are not frames are kept");
    let mut names: Vec<String> = std::fs::read_dir(&frames)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    // 0.08 s at 25 fps: frames at t = 0, 0.04 (tick 0 and tick 40; the run ends at tick 80).
    assert_eq!(names, ["frame_00000.png", "frame_00001.png", "notes.txt"]);
}

/// Waits until `path` holds more than ten lines (the CSV header and rows): the run is under way. With
/// the run's `child` process, fails if it ends first.
fn wait_for_rows(path: &Path, mut child: Option<&mut Child>) {
    let start = Instant::now();
    loop {
        let text = std::fs::read(path).unwrap_or_default();
        if text.iter().filter(|&&b| b == b'\n').count() > 10 {
            return;
        }
        if let Some(status) = child.as_mut().and_then(|c| c.try_wait().unwrap()) {
            panic!("the run ended ({status}) before it was signalled");
        }
        assert!(start.elapsed() < LIMIT, "no rows in {}", path.display());
        std::thread::sleep(Duration::from_millis(10));
    }
}

fn spawn_long_run(record: &Path, summary: &Path) -> Child {
    let scenario = common::asset("rocky8_flat.ron");
    command(&[
        "run",
        s(&scenario),
        "--duration",
        "3000",
        "--record",
        s(record),
        "--summary",
        s(summary),
    ])
    .stdout(Stdio::null())
    .stderr(Stdio::piped())
    .spawn()
    .expect("coresim starts")
}

#[test]
fn a_killed_run_leaves_the_previous_record_and_summary_whole_and_its_rows_in_the_partial() {
    // Killing a run (SIGKILL) left a CSV ending in a torn row beside the summary JSON of an *earlier*
    // run at the same path. Issue 19: the stale-output rule then removed the previous record and
    // summary when a run started, so after a SIGKILL nothing of the last good run survived; now the
    // new outputs replace them only when the run ends.
    let dir = common::scratch("rel_sigkill");
    let (record, summary) = (dir.join("run.csv"), dir.join("summary.json"));
    let scenario = common::asset("rocky8_flat.ron");
    let earlier = coresim(&[
        "run",
        s(&scenario),
        "--duration",
        "0.1",
        "--record",
        s(&record),
        "--summary",
        s(&summary),
    ]);
    assert!(earlier.status.success(), "{}", stderr(&earlier));
    assert!(record.exists() && summary.exists());
    let (last_record, last_summary) = (
        std::fs::read(&record).unwrap(),
        std::fs::read(&summary).unwrap(),
    );

    let mut child = spawn_long_run(&record, &summary);
    let partial = dir.join("run.csv.partial");
    wait_for_rows(&partial, Some(&mut child));
    child.kill().unwrap();
    child.wait().unwrap();
    assert_eq!(
        std::fs::read(&summary).unwrap(),
        last_summary,
        "the earlier run's summary survives, whole"
    );
    assert_eq!(
        std::fs::read(&record).unwrap(),
        last_record,
        "the earlier run's record survives, whole: the killed run never finished"
    );
    assert!(partial.exists(), "the rows so far are in run.csv.partial");
}

#[test]
fn sigint_and_sigterm_stop_at_a_tick_boundary_with_whole_rows_and_an_interrupted_summary() {
    // SIGINT or SIGTERM left a torn CSV row and no summary of the run.
    for (signal, number, status) in [("INT", libc::SIGINT, 130), ("TERM", libc::SIGTERM, 143)] {
        let dir = common::scratch(&format!("rel_sig{signal}"));
        let (record, summary) = (dir.join("run.csv"), dir.join("summary.json"));
        let mut child = spawn_long_run(&record, &summary);
        wait_for_rows(&dir.join("run.csv.partial"), Some(&mut child));
        let pid = libc::pid_t::try_from(child.id()).expect("pid");
        // SAFETY: `kill` with a live child's pid and a valid signal number has no memory effects.
        assert_eq!(unsafe { libc::kill(pid, number) }, 0, "signal sent");
        let out = common::wait_limited(child, LIMIT, "interrupted run");
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(status), "SIG{signal}: {err}");
        assert!(
            err.contains(&format!("interrupted by SIG{signal}")),
            "{err}"
        );

        let text = std::fs::read_to_string(&record).expect("record renamed to its final name");
        assert!(!dir.join("run.csv.partial").exists());
        assert!(text.ends_with('\n'), "the last row is whole");
        let mut lines = text.lines();
        let columns = lines.next().unwrap().split(',').count();
        let rows: Vec<&str> = lines.collect();
        assert!(
            rows.iter().all(|r| r.split(',').count() == columns),
            "torn row"
        );
        let json = common::json(&summary);
        assert_eq!(json["interrupted"], true);
        let ticks = json["ticks"].as_u64().unwrap();
        assert_eq!(rows.len() as u64, ticks, "one row per tick taken");
        assert!(ticks < 3_000_000, "stopped early");
        assert_eq!(
            rows.last().unwrap().split(',').next().unwrap(),
            (ticks - 1).to_string(),
            "the last row is the last tick (rows count ticks from 0)"
        );
    }
}

#[test]
fn a_stop_request_ends_the_run_at_a_tick_boundary_with_the_record_whole() {
    // What SIGINT/SIGTERM do, without a signal: the run stops between ticks, every queued row is
    // written, the record gets its final name and the summary says it was interrupted.
    use std::sync::Arc;
    let dir = common::scratch("rel_stop_flag");
    let record = dir.join("run.csv");
    let p = common::prepared("rocky8_flat.ron");
    let model = Arc::new(p.model);
    let stop = coresim::runtime::StopFlag::new();
    let total = 10_000_000;
    let running = coresim::runtime::run(
        model,
        p.start,
        Vec::new(),
        coresim::runtime::RunOptions {
            record: Some(record.clone()),
            stop: Some(stop.clone()),
            ..coresim::runtime::RunOptions::new(total)
        },
    )
    .expect("start");
    wait_for_rows(&coresim::output::partial_path(&record), None);
    stop.request();
    let outcome = running.join().expect("run ends cleanly");
    assert!(outcome.summary.interrupted);
    assert!(outcome.divergence.is_none());
    let ticks = outcome.summary.ticks;
    assert!(ticks > 0 && ticks < total, "{ticks} ticks");
    let text = std::fs::read_to_string(&record).expect("record under its final name");
    assert_eq!(
        text.lines().count() as u64,
        ticks + 1,
        "header + one row per tick"
    );
    assert!(text.ends_with('\n'));
}

#[test]
fn a_failed_write_leaves_the_previous_file_whole() {
    // A full disk left a 0-byte summary JSON.
    let dir = common::scratch("rel_full_disk");
    let path = write(&dir, "summary.json", "{\"earlier\": true}\n");
    let full = coresim::output::write_atomic(&path, |f| {
        use std::io::Write;
        f.write_all(b"{\"new")?;
        Err(std::io::Error::new(
            std::io::ErrorKind::StorageFull,
            "No space left on device",
        ))
    });
    assert!(full.is_err());
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        "{\"earlier\": true}\n",
        "the old file is untouched"
    );
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(left.len(), 1, "no temporary file left behind");
}

#[test]
fn an_unwritable_summary_folder_fails_before_the_run() {
    // `--summary` into a read-only folder failed only after the whole run.
    let dir = common::scratch("rel_unwritable");
    let not_a_folder = write(&dir, "file", "");
    let record = dir.join("run.csv");
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&[
        "run",
        s(&scenario),
        "--duration",
        "2",
        "--record",
        s(&record),
        "--summary",
        &format!("{}/s.json", not_a_folder.display()),
    ]);
    assert_refused(&out, &["--summary", "cannot write there"]);
    assert!(
        !record.exists() && !dir.join("run.csv.partial").exists(),
        "the run never started"
    );
}

#[test]
fn an_image_larger_than_the_adapter_allows_is_refused_not_a_panic() {
    // `run … --frames D --size 8200x8200` panicked inside wgpu (readback buffer larger than the device
    // allows).
    let dir = common::scratch("rel_big_image");
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&[
        "run",
        s(&scenario),
        "--duration",
        "0.04",
        "--frames",
        s(&dir.join("frames")),
        "--size",
        "8200x8200",
    ]);
    assert_refused(&out, &["--size 8200x8200", "limit"]);
}

#[test]
fn a_500_mhz_tick_rate_is_refused_not_a_hang() {
    // `tick_rate_hz: 500000000` hung.
    assert_scenario_refused(
        "rel_tick_rate_high",
        "(tick_rate_hz: 500000000)",
        &["tick_rate_hz", "500000000", "20000"],
    );
}

#[test]
fn a_duration_of_1e300_is_refused_not_a_hang() {
    // `duration_s: 1e300` hung.
    assert_scenario_refused(
        "rel_duration",
        "(duration_s: 1e300)",
        &["duration_s", "1e300", "3600"],
    );
}

#[test]
fn reading_dev_zero_stops_at_the_size_limit() {
    // `run /dev/zero`: memory grew without limit.
    let out = coresim(&["run", "/dev/zero"]);
    assert_refused(&out, &["/dev/zero", "1048576 bytes"]);
}

#[test]
fn a_drill_sub_step_of_1e_300_s_is_refused_not_a_hang() {
    // A drill `max_substep_s: 1e-300` hung.
    assert_scenario_refused(
        "rel_substep",
        "(tool: Some(RotaryFriction((drill: (max_substep_s: 1e-300)))))",
        &["drill.max_substep_s", "1e-300", "1e-7"],
    );
}

#[test]
fn four_billion_impact_sub_steps_are_refused_not_a_hang() {
    // `impact.substeps_per_impact: 4294967295` hung.
    assert_scenario_refused(
        "rel_impact_substeps",
        "(tool: Some(RotaryPercussive((impact: (substeps_per_impact: 4294967295)))))",
        &["impact.substeps_per_impact", "4294967295", "1000"],
    );
}

#[test]
fn joint_targets_of_1e300_degrees_are_refused() {
    // Joint targets of 1e300° were accepted without a word.
    assert_scenario_refused(
        "rel_joint_target",
        "(arm: (joint_targets_deg: (0, 1e300, 0, 0, 0)))",
        &["arm.joint_targets_deg[1]", "1e300", "180"],
    );
}

#[test]
fn a_contact_so_soft_the_wheels_sink_kilometres_is_refused_with_the_sinkage() {
    // Contact stiffness 1e-6 N/m: wheels sank 3.8e7 m and the report said "no slip".
    assert_scenario_refused(
        "rel_soft_contact",
        "(contact: (stiffness_n_per_m: 1e-6))",
        &["contact.stiffness_n_per_m", "3.816e7 m", "wheel radius"],
    );
}

#[test]
fn wheel_radii_of_a_nanometre_or_a_thousand_kilometres_are_refused() {
    // Wheel radius 1e-9 m or 1e6 m was accepted.
    for (r, shown) in [("1e-9", "1e-9"), ("1e6", "1000000")] {
        assert_scenario_refused(
            "rel_wheel_radius",
            &format!("(rover: (wheel_radius_m: {r}))"),
            &["rover.wheel_radius_m", shown, "[0.01, 1] m"],
        );
    }
}

#[test]
fn a_one_hertz_tick_is_refused_as_too_long_for_the_stiffest_spring() {
    // `tick_rate_hz: 1` was accepted.
    assert_scenario_refused(
        "rel_tick_rate_low",
        "(tick_rate_hz: 1)",
        &[
            "tick_rate_hz",
            "stiffest spring",
            "friction.grip_n_per_m",
            "period",
        ],
    );
}

#[test]
fn a_tool_at_a_billion_rpm_is_refused() {
    // Tool rpm 1e9 was accepted.
    assert_scenario_refused(
        "rel_rpm",
        "(tool: Some(RotaryFriction((rpm: 1e9))))",
        &["field `tool.RotaryFriction.rpm` = 1000000000", "3000"],
    );
}

#[test]
fn a_zero_tick_run_is_an_error() {
    // A 0-tick run (`--duration 0.0004`) reported zero forces with exit 0.
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&["run", s(&scenario), "--duration", "0.0004"]);
    assert_refused(&out, &["--duration 0.0004", "0 ticks", "at least one tick"]);
}

/// A force source that takes 3 ms per 1 ms tick, as a stalled haptic device would.
struct Slow;
impl coresim::runtime::ForceSource for Slow {
    fn apply(
        &mut self,
        _: &coresim::model::Model,
        _: f64,
        _: &coresim::sim::snapshot::Snapshot,
        _: &mut coresim::sim::Inputs,
    ) -> Result<(), coresim::sim::LoadError> {
        std::thread::sleep(Duration::from_millis(3));
        Ok(())
    }
}

#[test]
fn a_realtime_run_that_falls_behind_says_so() {
    // `--realtime` falling behind ended with exit 0 and no word. A run paced at 1 kHz whose ticks take
    // 3 ms ends ≈ 0.2 s behind after 100 ticks, and `fell_behind` (what `coresim run` warns with) says
    // by how much; a free run of the same source is not paced and gets no warning.
    use std::sync::Arc;
    let p = common::prepared("rocky8_flat.ron");
    let model = Arc::new(p.model);
    let outcome = |pacing| {
        coresim::runtime::run(
            model.clone(),
            p.start.clone(),
            vec![Box::new(Slow) as Box<dyn coresim::runtime::ForceSource>],
            coresim::runtime::RunOptions {
                pacing,
                ..coresim::runtime::RunOptions::new(100)
            },
        )
        .expect("start")
        .join()
        .expect("run")
    };
    let paced = outcome(coresim::runtime::Pacing::Realtime);
    let warning = coresim::runtime::fell_behind(&paced.summary, model.dt_s).expect("a warning");
    assert!(
        warning.contains("--realtime") && warning.contains("fell behind"),
        "{warning}"
    );
    let skipped = paced.summary.pacing.as_ref().unwrap().skipped_deadlines;
    assert!(
        skipped as f64 * model.dt_s > coresim::runtime::REALTIME_LAG_LIMIT_S,
        "{skipped}"
    );
    let free = outcome(coresim::runtime::Pacing::Free);
    assert_eq!(
        coresim::runtime::fell_behind(&free.summary, model.dt_s),
        None
    );
}

#[test]
fn a_mount_damping_of_1e9_is_refused_at_compile_naming_the_field_once() {
    // Mount damping 1e9 stopped at tick 1 with "external load at ToolTip is not finite", naming no
    // field, printed twice.
    let dir = common::scratch("rel_mount_damping");
    let file = write(
        &dir,
        "s.ron",
        "(tool: Some(RotaryPercussive((mount: Some((damping_n_s_per_m: 1e9))))))",
    );
    let out = coresim(&["run", s(&file), "--duration", "0.05"]);
    assert_refused(&out, &["mount.damping_n_s_per_m", "unstable", "sub-step"]);
    let err = stderr(&out);
    assert!(!err.contains("not finite"), "{err}");
    assert_eq!(err.matches("unstable").count(), 1, "said once: {err}");
}

#[test]
fn an_io_error_prints_its_reason_once() {
    // Several I/O errors printed their reason twice.
    let out = coresim(&["run", "/nonexistent/scenario.ron"]);
    assert_refused(&out, &["/nonexistent/scenario.ron"]);
    let err = stderr(&out);
    assert_eq!(err.matches("No such file or directory").count(), 1, "{err}");
}

#[test]
fn sweep_into_a_closed_pipe_ends_quietly_and_keeps_its_files() {
    // `coresim sweep … | head` panicked on the broken pipe.
    let dir = common::scratch("rel_sweep_pipe");
    let mut child = command(&[
        "sweep",
        s(&common::asset("rocky8_flat.ron")),
        "--mu",
        "0.5",
        "--iterations",
        "2",
        "--out",
        s(&dir),
    ])
    .stdout(Stdio::piped())
    .stderr(Stdio::piped())
    .spawn()
    .expect("coresim starts");
    drop(child.stdout.take()); // `head` has read what it wanted and gone
    let out = common::wait_limited(child, LIMIT, "sweep | head");
    let err = stderr(&out);
    assert!(!err.contains("panicked"), "{err}");
    assert_ne!(out.status.code(), Some(101), "{err}");
    for f in [
        "slip_boundary.csv",
        "slip_boundary.json",
        "slip_boundary.png",
    ] {
        assert!(
            dir.join(f).exists(),
            "{f} written before stdout was touched"
        );
    }
}

#[test]
fn a_headless_render_prints_no_driver_noise() {
    // Every rendering run printed an XDG_RUNTIME_DIR error twice.
    let dir = common::scratch("rel_xdg");
    let mut c = command(&[
        "render",
        s(&common::asset("rocky8_flat.ron")),
        "--at",
        "0.01",
        "--size",
        "32x24",
        "--out",
        s(&dir.join("still.png")),
    ]);
    c.env_remove("XDG_RUNTIME_DIR");
    let out = run_limited(c, "render without XDG_RUNTIME_DIR");
    assert!(out.status.success(), "{}", stderr(&out));
    assert_eq!(stderr(&out), "", "stderr of a headless render");
}

#[test]
fn a_divergence_names_the_applied_force_against_the_weight() {
    // A diverging run's hint named no cause ("check applied forces and contact stiffness"). (Issue
    // 19 bounds every applied force at 1e5 N, so the push is the bound itself, which still diverges.)
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&[
        "run",
        s(&scenario),
        "--duration",
        "0.2",
        "--push=-1e5,0,0",
        "--push-start",
        "0",
    ]);
    assert_refused(
        &out,
        &[
            "diverged",
            "likely cause",
            "100000 N",
            "436.7×",
            "228.97 N",
            "push.force_n",
        ],
    );
}
