//! Issue 19's reproducers for bounds and refusals: every refusal names its flag or field with a
//! readable value, every input is bounded before it can hang a run, fill memory or fling the rover,
//! and a device cannot fling it either. Each test opens with the symptom as it was reported and runs
//! the real binary under a time limit, so a hang fails instead of blocking.

use crate::common;

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use coresim::input::wire::DeviceDatagram;
use coresim::math::DVec3;

/// Longest a refused or short command may take, s: a hang shows up as a failure.
const LIMIT: Duration = Duration::from_secs(60);

fn coresim(args: &[&str]) -> Output {
    let child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(args)
        .env("XDG_RUNTIME_DIR", "/tmp")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    common::wait_limited(child, LIMIT, &args.join(" "))
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The command failed cleanly (exit 1, no panic) and its message holds every one of `names`.
fn assert_refused(out: &Output, names: &[&str]) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(1), "expected a refusal:\n{err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in names {
        assert!(err.contains(n), "the message should name {n:?}:\n{err}");
    }
}

fn asset(name: &str) -> String {
    common::asset(name).display().to_string()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn non_finite_and_negative_flag_values_are_refused_by_their_flag() {
    // `-inf` for traction and tool flags (and for `run --duration`, `render --at`, ...) got clap's
    // "unexpected argument '-i' found", naming no flag.
    let flat = asset("rocky8_flat.ron");
    let cases: [(&[&str], &[&str]); 8] = [
        (&["traction", "--slope", "-inf"], &["--slope", "-inf"]),
        (&["traction", "--mass", "-nan"], &["--mass"]),
        (
            &["tool", "rotary-friction", "--preload", "-inf"],
            &["--preload", "-inf"],
        ),
        (
            &["tool", "ultrasonic", "--duration", "-inf"],
            &["--duration"],
        ),
        (
            &["run", &flat, "--duration", "-inf"],
            &["--duration", "-inf"],
        ),
        (
            &["render", &flat, "--at", "-inf", "--out", "/tmp/x.png"],
            &["--at", "-inf"],
        ),
        (&["min-mass", &flat, "--max", "-inf"], &["--max", "-inf"]),
        (&["sweep", &flat, "--mu", "-0.5"], &["--mu", "-0.5"]),
    ];
    for (args, names) in cases {
        let out = coresim(args);
        let err = stderr(&out);
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
        assert_refused(&out, names);
    }
}

#[test]
fn an_empty_soil_a_bad_camera_and_a_header_only_replay_name_their_flag_or_file() {
    // `traction --soil ""` named no flag; camera errors did not name `--camera`; a replay file with
    // only a header said "--duration 0: must be > 0" when no `--duration` was given.
    assert_refused(&coresim(&["traction", "--soil", ""]), &["--soil"]);
    let flat = asset("rocky8_flat.ron");
    let dir = common::scratch("rel19_named_refusals");
    let frames = dir.join("frames");
    let out = coresim(&[
        "run",
        &flat,
        "--duration",
        "0.05",
        "--camera",
        "front",
        "--frames",
        s(&frames),
    ]);
    assert_refused(&out, &["--camera", "front", "iso"]);

    let record = dir.join("run.csv");
    let out = coresim(&["run", &flat, "--duration", "0.01", "--record", s(&record)]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = std::fs::read_to_string(&record).unwrap();
    let header_only = dir.join("header.csv");
    std::fs::write(&header_only, format!("{}\n", text.lines().next().unwrap())).unwrap();
    let out = coresim(&["run", &flat, "--replay", s(&header_only)]);
    assert_refused(&out, &["header.csv", "no rows"]);
    assert!(!stderr(&out).contains("--duration"), "{}", stderr(&out));
}

#[test]
fn huge_values_are_refused_by_field_and_printed_readably() {
    // μ 1e300, kp 1e300, `track_half_m` 1e9, `chassis_height_m` 1e6 and an OSC `preload_n` of 1e300
    // all ran; huge numbers printed as 300-digit decimals.
    let flat = asset("rocky8_flat.ron");
    let osc = asset("rocky8_core_horizontal.ron");
    let cases: [(&str, &str, &str); 6] = [
        (&flat, "friction.static_mu=1e300", "friction.static_mu"),
        (
            &flat,
            "arm.kp_nm_per_rad=[1e300, 8000.0, 5000.0, 2000.0, 300.0]",
            "arm.kp_nm_per_rad[0]",
        ),
        (&flat, "rover.track_half_m=1e9", "rover.track_half_m"),
        (
            &flat,
            "rover.chassis_height_m=1e6",
            "rover.chassis_height_m",
        ),
        (&flat, "arm.links[1].length_m=1e3", "arm.links[1].length_m"),
        (
            &osc,
            "arm.controller=Osc((accommodation: true, preload_n: Some(1e300)))",
            "arm.controller.preload_n",
        ),
    ];
    for (scenario, set, field) in cases {
        let out = coresim(&["run", scenario, "--duration", "0.05", "--set", set]);
        assert_refused(&out, &[field]);
        let err = stderr(&out);
        assert!(
            !err.contains("0000000000"),
            "a huge value printed in full: {err}"
        );
    }
}

#[test]
fn one_force_bound_for_pushes_scenario_pushes_and_replays() {
    // Programs refused more than 1e5 N, but `--push`, `push:` and replayed forces were caught only
    // when the run diverged.
    let flat = asset("rocky8_flat.ron");
    let out = coresim(&["run", &flat, "--duration", "0.05", "--push=1e9,0,0"]);
    assert_refused(&out, &["--push", "1e5 N"]);
    let out = coresim(&[
        "run",
        &flat,
        "--duration",
        "0.05",
        "--set",
        "push=Some((point: ToolTip, force_n: (0.0, 1e300, 0.0)))",
    ]);
    assert_refused(&out, &["push.force_n", "1e5 N"]);

    let dir = common::scratch("rel19_replay_force");
    let record = dir.join("run.csv");
    let out = coresim(&[
        "run",
        &flat,
        "--duration",
        "0.01",
        "--push=-10,0,0",
        "--push-start",
        "0",
        "--record",
        s(&record),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = std::fs::read_to_string(&record).unwrap();
    assert!(text.contains(",-10,"), "the record holds the push");
    let edited = dir.join("edited.csv");
    std::fs::write(&edited, text.replace(",-10,", ",-1e9,")).unwrap();
    let out = coresim(&["run", &flat, "--replay", s(&edited)]);
    assert_refused(&out, &["edited.csv:2", "1e5 N"]);
}

#[test]
fn thread_and_iteration_counts_are_bounded() {
    // `sweep --threads 100000000` started 10⁸ threads; `--iterations 4294967295` had no bound.
    let flat = asset("rocky8_flat.ron");
    let start = Instant::now();
    let out = coresim(&["sweep", &flat, "--mu", "0.5", "--threads", "100000000"]);
    assert_refused(&out, &["--threads 100000000", "per core"]);
    let out = coresim(&["sweep", &flat, "--mu", "0.5", "--iterations", "4294967295"]);
    assert_refused(&out, &["--iterations 4294967295", "1 to 40"]);
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "refused before any work"
    );
}

#[test]
fn a_fifo_as_scenario_or_replay_and_an_oversized_replay_are_refused_at_once() {
    // A FIFO with no writer as the scenario or the replay blocked forever; `--replay` read any size
    // into memory (`/dev/zero` grew to 4 GB before "out of memory").
    let dir = common::scratch("rel19_fifo");
    let fifo = dir.join("pipe");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo runs");
    assert!(made.success());
    let start = Instant::now();
    assert_refused(&coresim(&["run", s(&fifo)]), &["pipe", "FIFO"]);
    let flat = asset("rocky8_flat.ron");
    assert_refused(
        &coresim(&["run", &flat, "--replay", s(&fifo)]),
        &["pipe", "FIFO"],
    );
    assert_refused(
        &coresim(&["run", &flat, "--replay", "/dev/zero"]),
        &["/dev/zero", "not a regular file"],
    );
    let big = dir.join("big.csv");
    let file = std::fs::File::create(&big).unwrap();
    file.set_len(300 << 20).unwrap(); // sparse: no disk used
    assert_refused(
        &coresim(&["run", &flat, "--replay", s(&big)]),
        &["big.csv", "314572800 bytes", "268435456"],
    );
    assert!(start.elapsed() < Duration::from_secs(20), "refused at once");
}

#[test]
fn craters_rocks_slopes_and_rock_placement_are_bounded() {
    // 1000 craters: 43 s of set-up; `height_scale_m` 1e12: every wheel 0 N, "TIPPED" at t = 0; a rock
    // plane placed behind the tool tip flung the rover 1.5 m in 0.2 s and exited 0.
    let rough = asset("rocky8_rough.ron");
    let craters = format!(
        "terrain.surface.source.craters=[{}]",
        vec!["(center_m: (0.0, 0.0), radius_m: 0.1, depth_m: 0.01)"; 1000].join(", ")
    );
    let start = Instant::now();
    let out = coresim(&["run", &rough, "--duration", "0.05", "--set", &craters]);
    assert_refused(&out, &["craters", "1000 craters", "at most 64"]);
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "refused before set-up"
    );

    let dem = asset("rocky8_dem.ron");
    let out = coresim(&[
        "run",
        &dem,
        "--duration",
        "0.05",
        "--set",
        "terrain.surface.source.height_scale_m=1e12",
    ]);
    assert_refused(&out, &["terrain.surface.HeightField", "60°"]);

    let horizontal = asset("rocky8_core_horizontal.ron");
    let behind = "rock=Some((shape: Plane, placement: At(point_m: (0.5, 0.0, 0.0), normal: (-1.0, \
                  0.0, 0.0))))";
    let out = coresim(&["run", &horizontal, "--duration", "0.2", "--set", behind]);
    assert_refused(&out, &["rock.placement", "inside", "outside the rock"]);
}

/// The summary's `device` object of a run.
fn device_report(summary: &Path) -> serde_json::Value {
    common::json(summary)["device"].clone()
}

#[test]
fn a_scripted_handle_far_away_cannot_fling_the_rover() {
    // A device reporting a finite but absurd position (1 m at a workspace scale of 5: a 5 m stretch,
    // 17 kN) diverged the simulation.
    let dir = common::scratch("rel19_device_far");
    let script = dir.join("far.ron");
    std::fs::write(
        &script,
        "Trajectory(waypoints: [(t_s: 0.0, position_m: (0.0, 0.0, 0.0), buttons: 1), (t_s: 0.6, \
         position_m: (0.0, 0.0, 0.0), buttons: 1), (t_s: 0.7, position_m: (1.0, 0.0, 0.0), buttons: \
         1), (t_s: 2.0, position_m: (1.0, 0.0, 0.0), buttons: 1)])\n",
    )
    .unwrap();
    let summary = dir.join("summary.json");
    let device = format!("script:{}", s(&script));
    let out = coresim(&[
        "run",
        &asset("rocky8_flat.ron"),
        "--duration",
        "1.5",
        "--device",
        &device,
        "--summary",
        s(&summary),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let d = device_report(&summary);
    // The push is clipped where the tick starts (10 N/kg × 62 kg); the implicit step adds what the
    // point moves within the tick (here ≈ 10 %). Unclipped, the 5 m stretch would pull 10 kN.
    let bound = 10.0 * 62.0;
    let peak = d["peak_rover_force_n"].as_f64().unwrap();
    assert!(
        peak <= bound * 1.25,
        "peak {peak} N far above the bound {bound} N"
    );
    assert!(d["rover_clipped_ticks"].as_u64().unwrap() > 100, "{d}");
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("clipped to its bound"),
        "the console says so"
    );
}

#[test]
fn udp_port_zero_prints_its_port_and_absurd_datagrams_are_counted_malformed() {
    // `udp:127.0.0.1:0` bound a port it never printed; a velocity of 1e300 or an absurd position
    // diverged the simulation (1 m, within the largest devices' reach, is clipped on the rover side:
    // see `a_scripted_handle_far_away_cannot_fling_the_rover`; 3 m is malformed).
    let dir = common::scratch("rel19_udp_absurd");
    let summary: PathBuf = dir.join("summary.json");
    let mut child = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            &asset("rocky8_flat.ron"),
            "--realtime",
            "--duration",
            "1.0",
            "--device",
            "udp:127.0.0.1:0",
            "--summary",
            s(&summary),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("coresim starts");
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    let port = loop {
        let line = lines.next().expect("a line naming the port").unwrap();
        if let Some(addr) = line.strip_prefix("--device: listening on udp:") {
            let addr: std::net::SocketAddr = addr.trim().parse().expect("an address");
            assert_ne!(addr.port(), 0);
            break addr;
        }
    };
    let client = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    let start = Instant::now();
    let mut sequence = 1;
    while start.elapsed() < Duration::from_millis(700) {
        for (position_m, velocity_mps) in [
            (DVec3::new(3.0, 0.0, 0.0), DVec3::ZERO),
            (DVec3::ZERO, DVec3::new(1e300, 0.0, 0.0)),
        ] {
            let d = DeviceDatagram {
                flags: 1,
                sequence,
                device_time_s: sequence as f64 * 1e-3,
                position_m,
                velocity_mps,
            };
            let _ = client.send_to(&d.encode(), port);
            sequence += 1;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let rest: Vec<String> = lines.map_while(Result::ok).collect();
    let out = common::wait_limited(child, LIMIT, "run --device udp:127.0.0.1:0");
    assert!(out.status.success(), "{}", rest.join("\n"));
    let link = device_report(&summary)["link"].clone();
    assert!(link["malformed"].as_u64().unwrap() > 50, "{link}");
    assert_eq!(link["accepted"].as_u64().unwrap(), 0, "{link}");
}

#[test]
fn a_rover_that_cannot_stand_names_a_field_not_model() {
    // Settling failures named the field `(model)`. (A wheel's mass placed 1.8e19 m away: found by the
    // fuzz test.)
    let dir = common::scratch("rel19_settling_field");
    let rover = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/rovers/rocky8.ron"),
    )
    .unwrap();
    let wheel = "center_m: (0.0, 0.0, 0.0), axis: (0.0, 1.0, 0.0), radius_m: 0.1, length_m: 0.123";
    assert!(
        rover.contains(wheel),
        "the description has the wheel's mass"
    );
    let far = rover.replacen(
        wheel,
        "center_m: (0.0, 0.0, 18446744073709551616), axis: (0.0, 1.0, 0.0), radius_m: 0.1, \
         length_m: 0.123",
        1,
    );
    let scenario = dir.join("s.ron");
    std::fs::write(&scenario, format!("Scenario(rover: {far})")).unwrap();
    let out = coresim(&["run", s(&scenario), "--duration", "0.1"]);
    assert_refused(&out, &["field `rover`", "cannot stand"]);
    assert!(!stderr(&out).contains("(model)"), "{}", stderr(&out));
}
