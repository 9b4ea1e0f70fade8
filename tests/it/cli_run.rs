//! `coresim run` and `coresim render` end to end, as a user calls them.

use crate::common;

use std::process::Command;

use common::coresim;

#[test]
fn run_prints_the_wheel_loads_and_writes_the_summary_and_record() {
    let dir = common::scratch("cli_run");
    let (summary, record) = (dir.join("summary.json"), dir.join("run.csv"));
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&[
        "run",
        scenario.to_str().unwrap(),
        "--duration",
        "4",
        "--push=-140,0,0",
        "--ramp",
        "2",
        "--summary",
        summary.to_str().unwrap(),
        "--record",
        record.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for wheel in ["lf", "lm", "lr", "rf", "rm", "rr"] {
        assert!(stdout.contains(wheel), "{stdout}");
    }
    assert!(
        stdout.contains("slip              t ="),
        "140 N is past the 105.6 N slip force:\n{stdout}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
    assert_eq!(json["mass_kg"], 62.0);
    assert_eq!(json["gravity_mps2"], 3.693);
    assert_eq!(json["wheel_normal_n"].as_array().unwrap().len(), 6);
    assert_eq!(json["grf_sum_n"].as_array().unwrap().len(), 3);
    assert_eq!(json["slipped"], true);
    let slip = &json["events"]["slip"];
    let t = slip["time_s"].as_f64().unwrap();
    assert!(t > 0.5 && t < 4.0, "slip at {t} s");
    // The push ramps from 0 at 0.5 s to 140 N at 2.5 s: the force recorded at slip is the ramp's then.
    let f = slip["applied_force_magnitude_n"].as_f64().unwrap();
    let ramp = 140.0 * ((t - 0.5) / 2.0).min(1.0);
    assert!(
        (f - ramp).abs() < 0.1,
        "slip at {t} s with {f} N, ramp {ramp} N"
    );
    let breakaway = json["events"]["breakaway"]["time_s"].as_f64().unwrap();
    assert!(
        breakaway <= t,
        "break-away {breakaway} s precedes slip {t} s"
    );
    // Sliding on at 140 N the rover may later lift a wheel; it did not tip before it slipped.
    let tip = &json["events"]["tip"]["time_s"];
    assert!(
        tip.is_null() || tip.as_f64().unwrap() > t,
        "tip {tip} before slip {t}"
    );
    assert_eq!(json["ticks"], 4000);
    assert!(json["wall_s"].as_f64().unwrap() > 0.0);
    let rows = std::fs::read_to_string(&record).unwrap().lines().count();
    assert_eq!(rows, 4001);
}

#[test]
fn run_without_a_push_holds_and_says_so() {
    let out = coresim(&[
        "run",
        common::asset("rocky8_flat.ron").to_str().unwrap(),
        "--duration",
        "1",
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("verdict: holds"),
        "{stdout}"
    );
    let percent: f64 = stdout
        .split("vertical ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no vertical share in:\n{stdout}"));
    assert!((percent - 100.0).abs() < 0.5, "ΣFz is {percent} % of m·g");
}

#[test]
fn bad_arguments_are_refused_with_the_flag_and_value() {
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&["run", scenario.to_str().unwrap(), "--push", "1,x,3"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("--push") && stderr.contains("\"x\""),
        "{stderr}"
    );
    let out = coresim(&[
        "run",
        scenario.to_str().unwrap(),
        "--push-at",
        "nose",
        "--push",
        "1,0,0",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("nose") && stderr.contains("lf, lm"),
        "{stderr}"
    );
    let out = coresim(&["run", "/nonexistent.ron"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent.ron"));
}

#[test]
fn render_writes_a_still_and_run_writes_frames_of_a_slip() {
    let dir = common::scratch("cli_render");
    let png = dir.join("still.png");
    let scenario = common::asset("rocky8_flat.ron");
    let out = coresim(&[
        "render",
        scenario.to_str().unwrap(),
        "--at",
        "0.5",
        "--out",
        png.to_str().unwrap(),
        "--size",
        "320x240",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (w, h, _) = coresim::image_io::read_rgba_png(&png).unwrap();
    assert_eq!((w, h), (320, 240));
    let frames = dir.join("frames");
    let out = coresim(&[
        "run",
        scenario.to_str().unwrap(),
        "--duration",
        "2",
        "--push=-140,0,0",
        "--push-start",
        "0.2",
        "--frames",
        frames.to_str().unwrap(),
        "--fps",
        "10",
        "--size",
        "320x240",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let n = std::fs::read_dir(&frames).unwrap().count();
    assert_eq!(n, 20, "2 s at 10 fps");
    // The last frame shows red (slipping) wheels: count strongly red pixels.
    let (_, _, rgba) = coresim::image_io::read_rgba_png(&frames.join("frame_00019.png")).unwrap();
    let red = rgba
        .chunks_exact(4)
        .filter(|p| p[0] > 150 && p[1] < 60 && p[2] < 60)
        .count();
    assert!(red > 50, "slipping wheels are drawn red: {red} red pixels");
    let (_, _, first) = coresim::image_io::read_rgba_png(&frames.join("frame_00000.png")).unwrap();
    let red0 = first
        .chunks_exact(4)
        .filter(|p| p[0] > 150 && p[1] < 60 && p[2] < 60)
        .count();
    assert!(
        red0 < red / 10,
        "at rest the wheels are not red: {red0} red pixels"
    );
}

#[test]
fn rendering_frames_does_not_change_the_physics() {
    let dir = common::scratch("cli_frames_physics");
    let scenario = common::asset("rocky8_flat.ron");
    let run = |record: &std::path::Path, frames: Option<&std::path::Path>| {
        let mut args = vec![
            "run",
            scenario.to_str().unwrap(),
            "--duration",
            "1.5",
            "--push=-150,0,0",
            "--push-start",
            "0.2",
        ];
        args.extend(["--record", record.to_str().unwrap()]);
        if let Some(f) = frames {
            args.extend([
                "--frames",
                f.to_str().unwrap(),
                "--fps",
                "20",
                "--size",
                "320x240",
            ]);
        }
        let out = coresim(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read(record).unwrap()
    };
    let plain = run(&dir.join("plain.csv"), None);
    let rendered = run(&dir.join("rendered.csv"), Some(&dir.join("frames")));
    assert!(
        plain == rendered,
        "the record changed when frames were rendered"
    );
}

#[test]
fn video_without_ffmpeg_says_what_to_install_and_keeps_the_frames() {
    let dir = common::scratch("cli_video");
    let frames = dir.join("frames");
    let scenario = common::asset("rocky8_flat.ron");
    let out = Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "run",
            scenario.to_str().unwrap(),
            "--duration",
            "0.2",
            "--fps",
            "10",
            "--size",
            "160x120",
        ])
        .args([
            "--frames",
            frames.to_str().unwrap(),
            "--video",
            dir.join("run.mp4").to_str().unwrap(),
        ])
        .env("PATH", dir.to_str().unwrap()) // no ffmpeg here
        .env("XDG_RUNTIME_DIR", "/tmp")
        .output()
        .expect("coresim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "must fail without ffmpeg");
    assert!(
        stderr.contains("apt-get install ffmpeg") && stderr.contains(frames.to_str().unwrap()),
        "{stderr}"
    );
    assert_eq!(
        std::fs::read_dir(&frames).unwrap().count(),
        2,
        "the frames stay"
    );
}

#[test]
fn a_negative_number_reaches_the_validator_which_names_its_flag() {
    let flat = common::asset("rocky8_flat.ron");
    let vertical = common::asset("rocky8_core_vertical.ron");
    let (flat, vertical) = (flat.to_str().unwrap(), vertical.to_str().unwrap());
    let out = common::scratch("negative_numbers");
    let png = out.join("x.png");
    let png = png.to_str().unwrap();
    let cases: [(&[&str], &str); 11] = [
        (
            &["run", flat, "--push=1,0,0", "--push-start", "-1"],
            "--push-start",
        ),
        (&["run", flat, "--push=1,0,0", "--ramp", "-1"], "--ramp"),
        (&["run", flat, "--fps", "-1"], "--fps"),
        (&["run", flat, "--cpu", "-1"], "--cpu"),
        (&["run", flat, "--rt", "-1"], "--rt"),
        (&["render", flat, "--at", "-1", "--out", png], "--at"),
        (&["min-mass", vertical, "--max", "-1"], "--max"),
        (
            &["min-mass", vertical, "--resolution", "-1"],
            "--resolution",
        ),
        (&["sweep", flat, "--mu", "-0.5"], "--mu"),
        (&["sweep", flat, "--iterations", "-1"], "--iterations"),
        (&["sweep", flat, "--threads", "-1"], "--threads"),
    ];
    for (args, flag) in cases {
        let run = common::coresim(args);
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{args:?} was accepted");
        assert!(
            err.contains(flag) && !err.contains("unexpected argument"),
            "{args:?}: {err}"
        );
    }
}
