//! The polar slip limit (`coresim slip-limit`): the held force at the tool tip in every horizontal
//! direction, simulated and quasi-static, on the scenario's own ground.

use crate::common;

use std::path::Path;

use coresim::experiments::slip_boundary::{Failure, point};
use coresim::math::DVec3;
use coresim::render::Image;
use coresim::render::snapshot::assert_snapshot;

/// One CSV row: angle, deg; held force, N; its resolution, N; failure; quasi-static limit, N.
struct Row {
    angle_deg: f64,
    force_n: f64,
    resolution_n: f64,
    failure: String,
    quasi_static_n: Option<f64>,
}

fn rows(csv: &str) -> Vec<Row> {
    csv.lines()
        .skip(1)
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            Row {
                angle_deg: f[0].parse().unwrap(),
                force_n: f[3].parse().unwrap(),
                resolution_n: f[4].parse().unwrap(),
                failure: f[5].to_string(),
                quasi_static_n: f[6].parse().ok(),
            }
        })
        .collect()
}

/// `coresim slip-limit` on the default scenario into `out`; its stdout.
fn slip_limit(out: &Path, extra: &[&str]) -> String {
    let scenario = common::asset("rocky8_flat.ron");
    let mut args = vec!["slip-limit", scenario.to_str().unwrap()];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--out", out.to_str().unwrap()]);
    let o = common::coresim(&args);
    let stdout = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(
        o.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    stdout
}

#[test]
fn the_backward_limit_equals_the_sweeps_and_every_slip_direction_follows_the_limit_analysis() {
    let (one, two) = (
        common::scratch("slip_limit_1_thread"),
        common::scratch("slip_limit_2_threads"),
    );
    let stdout = slip_limit(&one, &["--directions", "4", "--threads", "1"]);
    slip_limit(&two, &["--directions", "4", "--threads", "2"]);
    eprintln!("{stdout}");
    let csv = std::fs::read(one.join("slip_limit.csv")).unwrap();
    assert_eq!(
        csv,
        std::fs::read(two.join("slip_limit.csv")).unwrap(),
        "1 and 2 threads give the same CSV bytes"
    );
    let rows = rows(&String::from_utf8(csv).unwrap());
    assert_eq!(
        rows.iter().map(|r| r.angle_deg).collect::<Vec<_>>(),
        vec![0.0, 90.0, 180.0, 270.0]
    );
    // Backward (180°): the sweep's bisection on the same ground (μ = 0.5), so the same number.
    let s = common::scenario("rocky8_flat.ron");
    let sweep = point(&s, "rocky8_flat.ron", 0.5, DVec3::NEG_X, 10).expect("sweep point");
    let back = &rows[2];
    assert!(
        (back.force_n - sweep.slip_force_n).abs() < 1e-9,
        "polar {:.4} N vs sweep {:.4} N",
        back.force_n,
        sweep.slip_force_n
    );
    assert_eq!(back.resolution_n, sweep.resolution_n);
    assert!(
        (back.force_n - 105.57).abs() < 0.01,
        "the README's 105.57 N: {:.3}",
        back.force_n
    );
    assert_eq!(sweep.failure, Failure::Slip);
    for r in rows.iter().filter(|r| r.failure == "slip") {
        let qs = r
            .quasi_static_n
            .expect("a slip direction has a quasi-static limit");
        let err = (r.force_n - qs).abs() / qs;
        assert!(
            err < 0.01,
            "{}°: sim {:.2} N vs quasi-static {qs:.2} N",
            r.angle_deg,
            r.force_n
        );
    }
    // The arm is mounted front left: pushing left (90°) and right (270°) load the rover differently.
    let (left, right) = (&rows[1], &rows[3]);
    assert!(
        (left.force_n - right.force_n).abs() > 4.0 * left.resolution_n,
        "left {:.2} N, right {:.2} N",
        left.force_n,
        right.force_n
    );
    let json = common::json(&one.join("slip_limit.json"));
    assert_eq!(json["directions"].as_array().unwrap().len(), 4);
    assert_eq!(json["footprint"]["wheels"].as_array().unwrap().len(), 6);
    let (w, h, rgba) = coresim::image_io::read_rgba_png(&one.join("slip_limit.png")).unwrap();
    let inked = rgba
        .chunks(4)
        .filter(|p| p[0] < 200 || p[1] < 200 || p[2] < 200)
        .count();
    assert!(
        inked > (w * h) as usize / 100,
        "the plot is drawn: {inked} of {} pixels inked",
        w * h
    );
}

#[test]
fn the_readme_polar_plot_of_12_directions() {
    let out = common::scratch("slip_limit_12");
    let stdout = slip_limit(&out, &["--directions", "12"]);
    eprintln!("{stdout}");
    let rows = rows(&std::fs::read_to_string(out.join("slip_limit.csv")).unwrap());
    assert_eq!(rows.len(), 12);
    let (width, height, rgba) =
        coresim::image_io::read_rgba_png(&out.join("slip_limit.png")).unwrap();
    // The README's picture: written when missing (or with UPDATE_SNAPSHOTS=1), compared otherwise.
    assert_snapshot(
        "slip_limit_polar",
        &Image {
            width,
            height,
            rgba,
        },
    );
}

#[test]
fn absurd_arguments_are_refused_naming_the_flag() {
    let scenario = common::asset("rocky8_flat.ron");
    let path = scenario.to_str().unwrap();
    for (flag, value) in [
        ("--directions", "0"),
        ("--directions", "100000"),
        ("--directions", "-4"),
        ("--iterations", "0"),
        ("--iterations", "1000"),
        ("--threads", "0"),
    ] {
        let o = common::coresim(&["slip-limit", path, flag, value]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{flag} {value} accepted");
        assert!(stderr.contains(flag), "{flag} {value}: {stderr}");
    }
}
