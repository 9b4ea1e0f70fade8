//! Reachability of sample containers on the deck (`model::reach`, `coresim reach`): the full arm and its
//! three-DOF variant (yaw and roll at their set-points), the tool tip at the container's mouth with the
//! tool axis straight down.

use crate::common;

use coresim::check::Checker;
use coresim::math::DVec3;
use coresim::model::Model;
use coresim::model::ik::{self, IkArm};
use coresim::model::reach::{self, Deck, Grid, Levels, Variant, Verdict};
use coresim::scenario::ToolTargetSpec;

fn rocky8() -> Model {
    coresim::model::compile(&common::scenario("rocky8_flat.ron"), "rocky8_flat.ron")
        .expect("compiles")
}

/// Rocky 8's deck top (chassis centre 0.32 m up, 0.15 m tall) and a mouth 0.10 m above it, m.
const MOUTH_Z_M: f64 = 0.395 + 0.10;

#[test]
fn the_deck_and_the_yaw_axis_come_from_the_model() {
    let model = rocky8();
    let deck = Deck::of(&model).expect("a chassis box");
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(
        close(deck.x_m.0, -0.30) && close(deck.x_m.1, 0.30),
        "{deck:?}"
    );
    assert!(
        close(deck.y_m.0, -0.20) && close(deck.y_m.1, 0.20),
        "{deck:?}"
    );
    assert!(close(deck.top_m, 0.395), "{deck:?}");
    let yaw = reach::yaw_axis(&model);
    assert!(close(yaw[0], 0.26) && close(yaw[1], 0.14), "{yaw:?}");
    // The default grid runs through the yaw axis every 2 cm over the whole deck.
    let g = Grid::over_deck(&deck, yaw);
    assert_eq!((g.x.n, g.y.n), (31, 21));
    assert!(g.y.values().iter().any(|y| close(*y, 0.14)));
    assert!(close(g.z_m, MOUTH_Z_M));
}

#[test]
fn both_maps_match_the_ik_run_point_by_point() {
    let model = rocky8();
    let deck = Deck::of(&model).unwrap();
    let grid = Grid {
        x: Levels {
            from_m: -0.3,
            to_m: 0.3,
            n: 7,
        },
        // Through the arm's plane (y = 0.14 m) and off it.
        y: Levels {
            from_m: -0.2,
            to_m: 0.14,
            n: 3,
        },
        z_m: MOUTH_Z_M,
        approach: [0.0, 0.0, -1.0],
    };
    let map = reach::map(&model, &deck, &grid, None, || {});
    let c = Checker::new("reach");
    let mut seen = [[0; 2]; 2];
    for (j, y) in grid.y.values().into_iter().enumerate() {
        for (i, x) in grid.x.values().into_iter().enumerate() {
            let t = &map.cells[j][i];
            assert_eq!(t.point_m, [x, y, MOUTH_Z_M]);
            for (k, v) in Variant::BOTH.into_iter().enumerate() {
                let target = ToolTargetSpec {
                    point_m: t.point_m,
                    direction: [0.0, 0.0, -1.0],
                };
                let arm = IkArm::of(&model, ik::task_joints(model.layout.arm, k == 1));
                let solved = ik::solve(&c, &target, &arm, ik::set_points(&model));
                let a = t.attempt(v);
                assert_eq!(
                    solved.is_ok(),
                    a.verdict != Verdict::OutOfReach,
                    "({x}, {y}) {v:?}: {solved:?} against {a:?}"
                );
                seen[k][usize::from(a.reached())] += 1;
                if let Ok(q) = solved {
                    let deg: Vec<f64> = q[..5].iter().map(|q| q.to_degrees()).collect();
                    assert_eq!(deg, a.joints_deg, "({x}, {y}) {v:?}");
                    let (tip, axis) = arm.tool(&q);
                    assert!((tip - DVec3::from_array(t.point_m)).length() <= 1e-3);
                    assert!(axis.angle_between(DVec3::NEG_Z) <= 0.01);
                    if v == Variant::ThreeDof {
                        assert_eq!((q[0], q[4]), (0.0, 0.0), "yaw and roll held");
                    }
                }
            }
        }
    }
    eprintln!("[full, three-DOF] × [missed, reached]: {seen:?}");
    // Each arm reaches some of these and misses some.
    assert!(seen.iter().all(|s| s[0] > 0 && s[1] > 0), "{seen:?}");
}

#[test]
fn a_container_off_the_arms_plane_is_reached_by_the_full_arm_only() {
    let model = rocky8();
    let deck = Deck::of(&model).unwrap();
    // 0.2 m behind the yaw axis and 0.14 m to its right: the yaw must turn the arm's plane onto it.
    let off = reach::target(&model, &deck, DVec3::new(0.1, 0.0, MOUTH_Z_M), DVec3::NEG_Z);
    assert_eq!(off.full.verdict, Verdict::Reached, "{off:?}");
    assert_eq!(off.three_dof.verdict, Verdict::OutOfReach, "{off:?}");
    assert!(off.three_dof.tip_error_m > 0.05, "{off:?}");
    // In the plane, 0.16 m behind the yaw axis, both reach it (over the shoulder).
    let on = reach::target(
        &model,
        &deck,
        DVec3::new(0.1, 0.14, MOUTH_Z_M),
        DVec3::NEG_Z,
    );
    assert!(on.full.reached() && on.three_dof.reached(), "{on:?}");
}

#[test]
fn a_container_far_out_of_reach_is_unreachable_for_both() {
    let model = rocky8();
    let deck = Deck::of(&model).unwrap();
    for p in [
        DVec3::new(1.5, 0.14, MOUTH_Z_M),
        DVec3::new(0.26, 0.14, 1.6),
        DVec3::new(-0.3, -0.2, MOUTH_Z_M),
    ] {
        let t = reach::target(&model, &deck, p, DVec3::NEG_Z);
        for v in Variant::BOTH {
            assert_eq!(t.attempt(v).verdict, Verdict::OutOfReach, "{p} {v:?}");
        }
    }
}

/// Rocky 8's arm straight down over the deck in closed form: the yaw turns the arm's plane through the
/// mouth (or half a turn on, reaching back), the wrist stands 0.39 m (wrist, flange, tool) over the
/// mouth, and the shoulder (0.08 m over the mount) and elbow place it with 0.30 m links; reachable when
/// some solution keeps shoulder, elbow and wrist within `(100, 160, 120)° + slack`.
fn closed_form(x: f64, y: f64, slack_deg: f64) -> bool {
    let (dx, dy) = (x - 0.26, y - 0.14);
    let wz = MOUTH_Z_M + 0.39 - (0.395 + 0.08);
    let r = dx.hypot(dy);
    let stops = [100.0, 160.0, 120.0].map(|s: f64| (s + slack_deg).to_radians());
    [r, -r].into_iter().any(|wx: f64| {
        let d = wx.hypot(wz);
        if d > 0.6 {
            return false;
        }
        let (base, half) = (wz.atan2(wx), (d / 0.6).acos());
        [base + half, base - half].into_iter().any(|up: f64| {
            let elbow = (wx - 0.3 * up.cos(), wz - 0.3 * up.sin());
            let fore = elbow.1.atan2(elbow.0);
            let (q1, q2) = (-up, up - fore);
            let q3 = (std::f64::consts::FRAC_PI_2 - q1 - q2 + std::f64::consts::PI)
                .rem_euclid(2.0 * std::f64::consts::PI)
                - std::f64::consts::PI;
            q1.abs() <= stops[0] && q2.abs() <= stops[1] && q3.abs() <= stops[2]
        })
    })
}

#[test]
fn the_full_arms_map_agrees_with_rocky8s_closed_form() {
    let model = rocky8();
    let deck = Deck::of(&model).unwrap();
    let mut grid = Grid::over_deck(&deck, reach::yaw_axis(&model));
    // Every 4 cm rather than 2.
    for l in [&mut grid.x, &mut grid.y] {
        l.n = l.n / 2 + 1;
    }
    let map = reach::map(&model, &deck, &grid, None, || {});
    let mut reached = 0;
    for t in map.cells.iter().flatten() {
        let [x, y, _] = t.point_m;
        let got = t.full.verdict != Verdict::OutOfReach;
        reached += usize::from(got);
        // No container the closed form reaches with 0.5° to spare is missed by the IK, and every one
        // the IK reaches the closed form reaches within 2° of the stops (the IK's 1 mm and 0.01 rad).
        if closed_form(x, y, -0.5) {
            assert!(got, "({x}, {y}): the IK missed it: {:?}", t.full);
        }
        if got {
            assert!(closed_form(x, y, 2.0), "({x}, {y}): {:?}", t.full);
        }
    }
    assert!(
        reached > map.containers() / 3,
        "{reached} of {}",
        map.containers()
    );
}

#[test]
fn the_arm_is_checked_against_the_deck() {
    let model = rocky8();
    let deck = Deck::of(&model).unwrap();
    // The tool lying level 3 cm over the deck, pointing back: the IK meets it, but the tool (0.04 m in
    // radius) is in the deck. 10 cm up it clears the deck.
    for (up, verdict) in [(0.03, Verdict::ThroughDeck), (0.10, Verdict::Reached)] {
        let p = DVec3::new(0.0, 0.14, deck.top_m + up);
        let t = reach::target(&model, &deck, p, DVec3::NEG_X);
        for v in Variant::BOTH {
            let a = t.attempt(v);
            assert_eq!(a.verdict, verdict, "{up} m up, {v:?}: {a:?}");
            assert!(a.tip_error_m <= 1e-3, "{a:?}");
            assert_eq!(a.verdict == Verdict::ThroughDeck, a.deck_hit.is_some());
        }
    }
}

#[test]
fn a_four_joint_arm_is_mapped_with_its_own_joint_count() {
    let s = common::scenario("rocky8_arm4_flat.ron");
    let model = coresim::model::compile(&s, "arm4").expect("compiles");
    let deck = Deck::of(&model).unwrap();
    let t = reach::target(
        &model,
        &deck,
        DVec3::new(0.0, 0.14, MOUTH_Z_M),
        DVec3::NEG_Z,
    );
    for v in Variant::BOTH {
        assert_eq!(t.attempt(v).joints_deg.len(), 4, "{v:?}");
    }
    assert!(Variant::ThreeDof.describe(&model).contains("2 pitches"));
}

#[test]
fn the_command_prints_both_maps_and_writes_the_files() {
    let dir = common::scratch("reach_cli");
    let out = dir.join("out");
    let scenario = common::asset("rocky8_flat.ron");
    let run = common::coresim(&[
        "reach",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--station",
        "0.0,-0.1,0.495",
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    eprintln!("{stdout}{}", String::from_utf8_lossy(&run.stderr));
    assert!(run.status.success());
    let json = common::json(&out.join("reach.json"));
    let arms = json["arms"].as_array().unwrap();
    let count = |k: usize| arms[k]["reached"].as_u64().unwrap();
    assert_eq!(arms[0]["containers"], 651);
    for arm in arms {
        let line = format!(
            "{}: {} of 651 containers reached",
            arm["description"].as_str().unwrap(),
            arm["reached"]
        );
        assert!(stdout.contains(&line), "{line}");
    }
    assert!(count(0) > 10 * count(1) && count(1) > 0, "{arms:?}");
    assert_eq!(arms[0]["station_reached"], true);
    assert_eq!(arms[1]["station_reached"], false);
    let csv = std::fs::read_to_string(out.join("reach.csv")).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().starts_with(
        "place,x_m,y_m,z_m,arm,reachable,verdict,tip_error_m,axis_error_rad,joint1_deg"
    ));
    // Two arms at 651 containers and at the station.
    assert_eq!(lines.count(), 2 * 652);
    let reached_rows = csv.lines().filter(|l| l.contains(",full,1,")).count() as u64;
    assert_eq!(reached_rows, count(0) + 1);
    // The README's picture.
    let (width, height, rgba) =
        coresim::image_io::read_rgba_png(&out.join("reach.png")).expect("the map");
    let image = coresim::render::Image {
        width,
        height,
        rgba,
    };
    coresim::render::snapshot::assert_snapshot("reach_rocky8", &image);
}

#[test]
fn set_turns_the_three_dof_arms_plane_with_the_yaw_set_point() {
    let out = common::scratch("reach_set").join("out");
    let scenario = common::asset("rocky8_flat.ron");
    let run = common::coresim(&[
        "reach",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--x",
        "0.2,0.3,6",
        "--y",
        "-0.2,0.2,11",
        "--set",
        "arm.joint_targets_deg[0]=-90",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let csv = std::fs::read_to_string(out.join("reach.csv")).unwrap();
    let reached: Vec<&str> = csv
        .lines()
        .filter(|l| l.contains(",three_dof,1,"))
        .collect();
    // The arm held pointing right: its plane is x = 0.26 m, through the yaw axis.
    assert!(!reached.is_empty());
    for l in &reached {
        assert!(l.starts_with("grid,0.260000,"), "{l}");
        // The yaw held at its set-point.
        assert!(l.contains(",-90.0000,"), "{l}");
    }
}

#[test]
fn a_bad_flag_is_refused_naming_it_and_nothing_is_written() {
    let dir = common::scratch("reach_bad");
    let out = dir.join("out");
    let scenario = common::asset("rocky8_flat.ron");
    for (flag, value, says) in [
        ("--x", "1,0,0", "--x \"1,0,0\": N = 0 must be 1 to 200"),
        ("--x", "1,0,5", "--x \"1,0,5\": FROM must not exceed TO"),
        ("--y", "0,0.1", "--y \"0,0.1\": expected FROM,TO,N"),
        (
            "--y",
            "0,0.1,2.5",
            "--y \"0,0.1,2.5\": N = \"2.5\" is not a whole number",
        ),
        (
            "--z",
            "-0.1",
            "--z -0.1: the mouths' height above the deck must be ≥ 0 m",
        ),
        ("--approach", "0,0,0", "--approach"),
        (
            "--station",
            "0,0",
            "--station \"0,0\": expected three comma-separated numbers",
        ),
    ] {
        let run = common::coresim(&[
            "reach",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            flag,
            value,
        ]);
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{flag} {value}");
        assert!(stderr.contains(says), "{flag} {value}: {stderr}");
        assert!(!out.exists(), "{flag} {value}: wrote {}", out.display());
    }
}
