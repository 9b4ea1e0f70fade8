//! The interactive window end to end, under Xvfb (installed by scripts/setup.sh), driven by
//! `--window-script` in lockstep: a scripted drag on the chassis pushes it with the force a spring to the
//! pointer should, pause holds simulated time, reset brings back the start bit for bit, the screenshot
//! matches its snapshot, and closing or shrinking the window mid-run neither hangs nor panics; with no
//! display the error says what to install.
#![cfg(feature = "window")]

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use coresim::render::camera::ViewCamera;
use coresim::render::{Camera, CameraPreset, Frame, Image};
use serde_json::Value;

/// Longest a window run may take before the test calls it a hang, s.
const HANG_S: u64 = 240;

fn bundled_script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/window/drag_chassis.ron")
}

/// Runs `coresim run <scenario> --window <args>` under xvfb-run; fails the test on a hang.
fn window_run(args: &[&str]) -> Output {
    let mut cmd = Command::new("xvfb-run");
    // Its own process group, so a hang is ended whole (xvfb-run, Xvfb and coresim).
    std::os::unix::process::CommandExt::process_group(&mut cmd, 0);
    cmd.args(["-a", "-s", "-screen 0 1280x1024x24"])
        .arg(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--window",
        ])
        .args(args)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let child = cmd
        .spawn()
        .expect("xvfb-run runs: scripts/setup.sh installs it (apt-get install xvfb)");
    wait_or_fail(child)
}

fn wait_or_fail(mut child: std::process::Child) -> Output {
    let t0 = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t0.elapsed() > Duration::from_secs(HANG_S) {
            let group = format!("-{}", child.id());
            let _ = Command::new("kill").args(["-KILL", "--", &group]).status();
            let _ = child.wait();
            panic!("the window run hung for {HANG_S} s");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn json(path: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn vec3(v: &Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [0, 1, 2].map(|i| a[i].as_f64().unwrap())
}

fn script(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_scripted_drag_pushes_the_chassis_back_with_the_springs_force_and_the_screenshot_matches() {
    let dir = common::scratch("window_drag");
    let (summary, shot) = (dir.join("summary.json"), dir.join("last.png"));
    window_run(&[
        "--window-script",
        bundled_script().to_str().unwrap(),
        "--window-screenshot",
        shot.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    let s = json(&summary);
    let w = &s["window"];
    let drag = &w["drags"][0];
    assert_eq!(drag["body"], "chassis", "{w}");
    assert_eq!(w["drags"].as_array().unwrap().len(), 1);
    // The script glides the pointer 15 px to the right while the left button is held. The side camera
    // looks along −y, so image-right is world −x (backward); in the plane through the grabbed point
    // facing the camera, 15 px is 15 / (H / (2·d·tan(fov/2))) m at the point's depth d (pinhole model).
    let p = common::prepared("rocky8_flat.ron");
    let frame = coresim::render::extract::Extractor::new(&p.model, &p.start.snapshot).frame(
        &p.model,
        &p.start.snapshot,
        Camera::Preset(CameraPreset::Side),
    );
    let view = ViewCamera::new(&Frame { ..frame }, 960, 720);
    let grab = glam::DVec3::from_array(vec3(&drag["grab_point_m"]));
    let forward = (view.target - view.eye).normalize().as_dvec3();
    let depth = (grab - view.eye.as_dvec3()).dot(forward);
    let px_per_m = 720.0 / (2.0 * depth * (20f64).to_radians().tan());
    let travel_m = 15.0 / px_per_m;
    let proxy = glam::DVec3::from_array(vec3(&drag["proxy_end_m"]));
    let moved = proxy - grab;
    assert!(
        (moved.x + travel_m).abs() < 0.02 * travel_m && moved.y.abs() < 1e-3 * travel_m,
        "proxy moved {moved:?} m, expected {travel_m:.4} m backward"
    );
    // Held with the rover barely moving (it holds up to 105.6 N), the coupling pulls k·travel backward.
    let k = drag["stiffness_n_per_m"].as_f64().unwrap();
    let peak = glam::DVec3::from_array(vec3(&w["coupling"]["peak_force_n"]));
    let want = k * travel_m;
    eprintln!("peak {peak:?} N, expected {want:.2} N backward (k = {k} N/m, {travel_m:.4} m)");
    assert!(
        peak.x < 0.0 && peak.truncate().y.abs() < 0.05 * peak.length(),
        "{peak:?}"
    );
    assert!(
        (peak.length() - want).abs() < 0.05 * want,
        "|peak| {} vs {want}",
        peak.length()
    );
    assert!(peak.z.abs() < 0.05 * peak.length(), "{peak:?}");
    let mean = w["coupling"]["mean_magnitude_n"].as_f64().unwrap();
    assert!(mean > 0.3 * want && mean < peak.length(), "mean {mean}");
    assert_eq!(s["slipped"], false, "below the slip limit the rover holds");
    // The ground carried the pull: while held the chassis moved well under a millimetre.
    let d = vec3(&s["chassis_displacement_m"]);
    assert!(d[0].abs() < 1e-3, "{d:?}");
    // Mid-drag (F12) and last frames against their snapshots (the mid-drag one is the README's picture).
    let mid = dir.join("last-1.png");
    coresim::render::snapshot::assert_snapshot(
        "window_drag_chassis",
        &Image::read_png(&mid).unwrap(),
    );
    coresim::render::snapshot::assert_snapshot(
        "window_drag_chassis_end",
        &Image::read_png(&shot).unwrap(),
    );
}

#[test]
fn pause_holds_simulated_time_and_steps_take_one_and_ten_ticks() {
    let dir = common::scratch("window_pause");
    let summary = dir.join("summary.json");
    // 10 frames of 40 ticks, then paused for 30 frames, then one tick, then ten.
    let path = script(
        &dir,
        "pause.ron",
        r#"(size: (320, 240), events: [
            (frame: 10, event: Key("space")),
            (frame: 40, event: Key("right")),
            (frame: 41, event: Key("shift+right")),
            (frame: 50, event: Close),
        ])"#,
    );
    window_run(&[
        "--window-script",
        path.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    let s = json(&summary);
    assert_eq!(s["ticks"], 411, "{s}");
    // 411 ticks of 1 ms (the tick count above is the exact check; the time is their f64 sum, which
    // JSON now reads back to the last bit: 0.41100000000000003).
    let t = s["sim_time_s"].as_f64().unwrap();
    assert!((t - 0.411).abs() < 1e-12, "{t}");
    assert_eq!(s["window"]["frames"], 50);
}

#[test]
fn reset_after_a_drag_restores_the_start_bit_for_bit() {
    let dir = common::scratch("window_reset");
    let (summary, plain) = (dir.join("summary.json"), dir.join("plain.json"));
    // Drag, release, reset at frame 40, then 50 frames (2000 ticks) untouched.
    let path = script(
        &dir,
        "reset.ron",
        r#"(size: (320, 240), camera: "side", events: [
            (frame: 2, event: Move(x: 150, y: 150)),
            (frame: 3, event: Press(Left)),
            (frame: 3, event: Glide(x: 190, y: 150, frames: 20)),
            (frame: 30, event: Release(Left)),
            (frame: 40, event: Key("r")),
            (frame: 90, event: Close),
        ])"#,
    );
    let push = ["--push=-60,0,0", "--push-start", "0.5", "--ramp", "1"];
    let mut args = vec![
        "--window-script",
        path.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ];
    args.extend(push);
    window_run(&args);
    let out = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--duration",
            "2",
        ])
        .args(push)
        .args(["--summary", plain.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (mut s, mut fresh) = (json(&summary), json(&plain));
    assert_eq!(s["window"]["resets"], 1);
    assert!(
        s["window"]["coupling"]["peak_magnitude_n"]
            .as_f64()
            .unwrap()
            > 1.0,
        "it dragged"
    );
    for v in [&mut s, &mut fresh] {
        let o = v.as_object_mut().unwrap();
        for wall in ["window", "wall_s", "realtime_factor"] {
            o.remove(wall);
        }
    }
    assert_eq!(
        s, fresh,
        "after the reset the run repeats a fresh run exactly"
    );
}

#[test]
fn closing_or_shrinking_the_window_mid_run_neither_hangs_nor_panics() {
    let dir = common::scratch("window_close");
    let summary = dir.join("summary.json");
    let path = script(
        &dir,
        "close.ron",
        r#"(size: (320, 240), events: [
            (frame: 3, event: Resize(width: 1, height: 1)),
            (frame: 10, event: Resize(width: 200, height: 500)),
            (frame: 15, event: Close),
            (frame: 99, event: Key("space")),
        ])"#,
    );
    window_run(&[
        "--window-script",
        path.to_str().unwrap(),
        "--duration",
        "100",
        "--summary",
        summary.to_str().unwrap(),
    ]);
    let s = json(&summary);
    // Closed at frame 15 of a 100 s run: the physics stopped there and the run was reported.
    assert_eq!(s["ticks"], 15 * 40, "{s}");
    assert_eq!(s["window"]["frames"], 15);
    assert_eq!(
        s["window"]["smallest_window"],
        serde_json::json!([1, 1]),
        "it was drawn at 1×1"
    );
}

#[test]
fn with_no_display_the_error_says_what_to_install() {
    let out = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--window",
        ])
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env("XDG_RUNTIME_DIR", "/tmp")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("no display") && err.contains("apt-get install xvfb"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn record_with_the_window_is_refused_with_the_reason() {
    let dir = common::scratch("window_record");
    let record = dir.join("run.csv");
    // Refused before any window opens, so no display is needed.
    let out = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--window",
            "--record",
            record.to_str().unwrap(),
        ])
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env("XDG_RUNTIME_DIR", "/tmp")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("--record with --window") && err.contains("reset"),
        "{err}"
    );
    assert!(!record.exists(), "nothing recorded");
}

#[test]
fn a_signal_ends_the_window_run_with_the_interrupted_status_and_one_pacing_line() {
    let dir = common::scratch("window_signal");
    let (summary, shot) = (dir.join("summary.json"), dir.join("shot.png"));
    let rc = dir.join("rc");
    // Paced in real time (not lockstep) until the signal: the F12 at frame 2 says it is drawing.
    let path = script(
        &dir,
        "live.ron",
        r#"(size: (160, 120), lockstep: false, events: [
            (frame: 2, event: Key("f12")),
            (frame: 1000000, event: Close),
        ])"#,
    );
    // Under xvfb-run, a shell starts the run, sends it SIGTERM once the screenshot is there and keeps
    // its exit status.
    let wrapper = r#""$@" & p=$!
        while [ ! -f "$SHOT" ] && kill -0 "$p" 2>/dev/null; do sleep 0.1; done
        kill -TERM "$p"; wait "$p"; echo $? > "$RC""#;
    let mut cmd = Command::new("xvfb-run");
    std::os::unix::process::CommandExt::process_group(&mut cmd, 0);
    cmd.args([
        "-a",
        "-s",
        "-screen 0 1280x1024x24",
        "sh",
        "-c",
        wrapper,
        "sh",
    ])
    .arg(env!("CARGO_BIN_EXE_coresim"))
    .args([
        "run",
        common::asset("rocky8_flat.ron").to_str().unwrap(),
        "--window",
        "--duration",
        "100",
        "--window-script",
        path.to_str().unwrap(),
        "--window-screenshot",
        shot.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ])
    .env("SHOT", dir.join("shot-1.png"))
    .env("RC", &rc)
    .env("XDG_RUNTIME_DIR", "/tmp")
    .stdout(Stdio::piped())
    .stderr(Stdio::piped());
    let out = wait_or_fail(cmd.spawn().expect("xvfb-run runs"));
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    let status = std::fs::read_to_string(&rc).unwrap();
    // 128 + SIGTERM, as `coresim run` ends an interrupted run.
    assert_eq!(status.trim(), "143", "{stdout}\n{stderr}");
    assert!(stdout.contains("INTERRUPTED"), "{stdout}");
    assert_eq!(
        stdout.matches("pacing: start lateness").count(),
        1,
        "the pacing line once: {stdout}"
    );
    let s = json(&summary);
    assert_eq!(s["interrupted"], true, "{s}");
    assert!(s["window"]["frames"].as_u64().unwrap() >= 2, "{s}");
    assert!(shot.exists(), "the last frame saved");
}
