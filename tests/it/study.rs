//! `coresim study`: a plan's points give what the same points give run by hand; its output is a
//! function of the plan alone (threads, shards merged, a resumed run: the same bytes); the bundled
//! tool-choice plan reproduces the pinned minimum masses; bad plans are refused before anything is
//! written.

use crate::common;

use std::path::{Path, PathBuf};

use common::{asset, coresim, json, scratch};
use coresim::experiments::study::Plan;

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

fn tiny() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/studies/tiny.ron")
}

fn ok(out: std::process::Output) -> String {
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success(),
        "coresim failed: {text}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    text
}

fn err(out: std::process::Output) -> String {
    assert!(!out.status.success(), "expected a refusal");
    String::from_utf8_lossy(&out.stderr).to_string()
}

/// A plan file in `dir` whose base scenario is the bundled `scenario`; `body` is the rest of the plan.
fn plan(dir: &Path, name: &str, scenario: &str, body: &str) -> PathBuf {
    let path = dir.join(name);
    let text = format!(
        "Study(name: \"{name}\", scenario: \"{}\", {body})",
        s(&asset(scenario))
    );
    std::fs::write(&path, text).expect("write plan");
    path
}

fn bytes(dir: &Path, file: &str) -> Vec<u8> {
    std::fs::read(dir.join(file)).unwrap_or_else(|e| panic!("{}/{file}: {e}", dir.display()))
}

#[test]
fn a_slip_force_study_equals_the_sweep_of_the_same_points() {
    let dir = scratch("study_vs_sweep");
    let mu = |m: &str| {
        format!("(label: \"{m}\", set: [\"friction.static_mu={m}\", \"friction.dynamic_mu={m}\"])")
    };
    let p = plan(
        &dir,
        "mu.ron",
        "rocky8_flat.ron",
        &format!(
            "factors: [(name: \"mu\", levels: Cases([{}, {}]))], responses: [SlipForce(iterations: 6)]",
            mu("0.3"),
            mu("0.5")
        ),
    );
    ok(coresim(&["study", s(&p), "--out", s(&dir.join("study"))]));
    ok(coresim(&[
        "sweep",
        s(&asset("rocky8_flat.ron")),
        "--mu",
        "0.3,0.5",
        "--iterations",
        "6",
        "--out",
        s(&dir.join("sweep")),
    ]));
    let study = json(&dir.join("study/study.json"));
    let sweep = json(&dir.join("sweep/slip_boundary.json"));
    for (k, point) in study["points"].as_array().unwrap().iter().enumerate() {
        let r = &point["responses"];
        assert_eq!(r["slip_force_n"], sweep[k]["slip_force_n"], "μ point {k}");
        assert_eq!(r["slip_resolution_n"], sweep[k]["resolution_n"]);
        assert_eq!(r["slip_quasi_static_n"], sweep[k]["quasi_static_n"]);
        assert_eq!(r["slip_failure"], "slip");
    }
    // The reference: 105.57 N at μ = 0.5 to the sweep's resolution (10 steps there, 6 here).
    let f = study["points"][1]["responses"]["slip_force_n"]
        .as_f64()
        .unwrap();
    let res = study["points"][1]["responses"]["slip_resolution_n"]
        .as_f64()
        .unwrap();
    assert!((f - 105.567).abs() <= res, "{f} ± {res}");
}

#[test]
fn threads_shards_and_a_resumed_run_give_the_same_bytes() {
    let dir = scratch("study_bytes");
    let plan = tiny();
    let run = |out: &str, extra: &[&str]| {
        let out = dir.join(out);
        let mut args = vec!["study", s(&plan), "--out", s(&out)];
        args.extend_from_slice(extra);
        ok(coresim(&args));
        out
    };
    let one = run("one", &["--threads", "1"]);
    let two = run("two", &["--threads", "2"]);
    let a = run("a", &["--shard", "1/2"]);
    let b = run("b", &["--shard", "2/2"]);
    let merged = dir.join("merged");
    ok(coresim(&["merge", s(&merged), s(&b), s(&a)]));
    // A run cut short: two records and half a line left in its folder.
    let resumed = dir.join("resumed");
    std::fs::create_dir_all(&resumed).unwrap();
    std::fs::copy(one.join("study_meta.json"), resumed.join("study_meta.json")).unwrap();
    let lines = String::from_utf8(bytes(&one, "points.jsonl")).unwrap();
    let kept: Vec<&str> = lines.lines().take(2).collect();
    let cut = format!(
        "{}\n{}",
        kept.join("\n"),
        &lines.lines().nth(2).unwrap()[..40]
    );
    std::fs::write(resumed.join("points.jsonl"), cut).unwrap();
    let text = ok(coresim(&[
        "study",
        s(&tiny()),
        "--out",
        s(&resumed),
        "--threads",
        "2",
    ]));
    assert!(text.contains("resumed: 2 points were already in"), "{text}");
    for file in [
        "study.csv",
        "study.json",
        "points.jsonl",
        "tip_margin_n_map.png",
    ] {
        let reference = bytes(&one, file);
        for other in [&two, &merged, &resumed] {
            assert!(
                bytes(other, file) == reference,
                "{file} differs between {} and {}",
                one.display(),
                other.display()
            );
        }
    }
    // The table says what the physics says: μ = 0.2 cannot hold a 60 N push, μ = 0.5 can.
    let csv = String::from_utf8(bytes(&one, "study.csv")).unwrap();
    let verdicts: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap())
        .collect();
    assert_eq!(verdicts, ["slip", "slip", "held", "held"], "{csv}");
    // Each point is the run `coresim run BASE --set (plan's) --set (point's)` makes: the same slip,
    // at the same wheel.
    let study = json(&one.join("study.json"));
    let base = asset("rocky8_flat.ron");
    for p in study["points"].as_array().unwrap() {
        let f = &p["factors"];
        let summary = dir.join(format!("run_{}.json", p["index"]));
        let sets = [
            "duration_s=0.6".to_string(),
            "arm.mount_m=(0.26, 0.14, 0.395)".into(),
            "friction.dynamic_mu=0.2".into(),
            "push=Some((point: ToolTip, force_n: (-60.0, 0.0, 0.0), start_s: 0.1, ramp_s: 0.2))"
                .into(),
            format!("friction.static_mu={}", f["friction.static_mu"]),
            format!("arm.mount_m[1]={}", f["arm.mount_m[1]"]),
        ];
        let mut args = vec!["run", s(&base), "--summary", s(&summary)];
        for set in &sets {
            args.extend(["--set", set.as_str()]);
        }
        ok(coresim(&args));
        let run = json(&summary);
        let r = &p["responses"];
        match run["events"]["slip"]["wheel"].as_str() {
            Some(w) => {
                assert_eq!(r["verdict"], "slip", "point {}", p["index"]);
                assert_eq!(r["verdict_detail"], format!("wheel {w} slipped"));
            }
            None => assert_eq!(r["verdict"], "held", "point {}", p["index"]),
        }
    }
    // A shard's folder is not the whole study's: rerunning the whole study into it is refused.
    let e = err(coresim(&["study", s(&tiny()), "--out", s(&a)]));
    assert!(e.contains("holds shard 1/2 of this study"), "{e}");
}

#[test]
fn the_tool_choice_plan_reproduces_the_pinned_minimum_masses() {
    let plan = Plan::load(&asset("../studies/tool_choice.ron"), &[]).expect("bundled plan");
    let find = |direction: &str, tool: &str| {
        plan.points
            .iter()
            .position(|p| {
                p.labels[0] == direction && p.labels[1].contains(tool) && p.labels[2] == "None"
            })
            .unwrap_or_else(|| panic!("no point {direction} {tool}"))
    };
    for (direction, tool, kg) in [
        ("horizontal", "RotaryFriction", 91.575),
        ("vertical", "RotaryPercussive", 45.6078125),
    ] {
        let r = plan.evaluate(find(direction, tool));
        let m = r.responses.get("min_mass_kg").and_then(|v| v.as_f64());
        assert!(
            m.is_some_and(|m| (m - kg).abs() < 1e-9),
            "{direction} {tool}: {m:?} kg, pinned {kg} kg; errors {:?}",
            r.errors
        );
    }
}

#[test]
fn bad_plans_are_refused_naming_what_is_wrong_and_nothing_is_written() {
    let dir = scratch("study_bad");
    let out = dir.join("out");
    let refused = |name: &str, body: &str, expect: &[&str]| {
        let p = plan(&dir, name, "rocky8_flat.ron", body);
        let e = err(coresim(&["study", s(&p), "--out", s(&out)]));
        for x in expect {
            assert!(e.contains(x), "{name}: expected {x:?} in: {e}");
        }
        assert!(!out.exists(), "{name}: {} was written", out.display());
    };
    refused(
        "unknown.ron",
        "factors: [(path: \"friction.static_muu\", levels: Numbers([0.3]))], responses: [Verdict]",
        &["friction.static_muu", "static_mu"],
    );
    refused(
        "bounds.ron",
        "factors: [(path: \"friction.static_mu\", levels: Numbers([0.5, -1.0]))], responses: [Verdict]",
        &["friction.static_mu", "-1"],
    );
    refused(
        "empty.ron",
        "factors: [(path: \"friction.static_mu\", levels: Numbers([]))], responses: [Verdict]",
        &["factor 1", "no levels"],
    );
    refused(
        "nothing.ron",
        "factors: [(path: \"duration_s\", levels: Numbers([1.0]))], responses: []",
        &["responses: none"],
    );
    let e = err(coresim(&[
        "study",
        s(&tiny()),
        "--shard",
        "3/2",
        "--out",
        s(&out),
    ]));
    assert!(e.contains("--shard") && e.contains("3/2"), "{e}");
    assert!(!out.exists());
    // Shards of two different plans do not merge.
    let other = plan(
        &dir,
        "other.ron",
        "rocky8_flat.ron",
        "set: [\"duration_s=0.2\"], factors: [(path: \"friction.static_mu\", levels: Numbers([0.4, 0.5]))], responses: [TipMargin]",
    );
    let (x, y) = (dir.join("x"), dir.join("y"));
    ok(coresim(&[
        "study",
        s(&tiny()),
        "--shard",
        "1/2",
        "--out",
        s(&x),
    ]));
    ok(coresim(&[
        "study",
        s(&other),
        "--shard",
        "2/2",
        "--out",
        s(&y),
    ]));
    let e = err(coresim(&["merge", s(&out), s(&x), s(&y)]));
    assert!(e.contains("is a shard of another study"), "{e}");
    let e = err(coresim(&["merge", s(&out), s(&x)]));
    assert!(e.contains("shard 2/2 is missing"), "{e}");
    assert!(!out.exists());
}

#[test]
fn the_arm_mount_study_maps_the_slip_force_over_the_deck() {
    let dir = scratch("study_arm_mount");
    let plan = asset("../studies/arm_mount.ron");
    ok(coresim(&["study", s(&plan), "--out", s(&dir)]));
    let study = json(&dir.join("study.json"));
    let at = |x: f64, y: f64, column: &str| {
        let p = study["points"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["factors"]["arm.mount_m[0]"] == x && p["factors"]["arm.mount_m[1]"] == y)
            .unwrap_or_else(|| panic!("no point ({x}, {y})"));
        p["responses"][column].as_f64().unwrap()
    };
    // A push along the centre line yaws nothing: every wheel slides at once, at μ·m·g (114.48 N),
    // wherever along the deck the arm stands; off the centre line the push yaws the rover and it slips
    // sooner.
    let mu_weight = 0.5 * 62.0 * 3.693;
    for x in [-0.26, 0.0, 0.26] {
        let centre = at(x, 0.0, "slip_force_n");
        assert!(
            (centre - mu_weight).abs() / mu_weight < 0.005,
            "x = {x}: {centre} N"
        );
        for y in [-0.14, 0.14] {
            assert!(at(x, y, "slip_force_n") < centre - 5.0, "({x}, {y})");
        }
    }
    // The default mount is a point of the grid: it needs the pinned 91.6 kg.
    assert!((at(0.26, 0.14, "min_mass_kg") - 91.575).abs() < 1e-9);
    assert!(
        at(0.0, 0.0, "min_mass_kg") < 88.0,
        "the centre mount needs less"
    );
    // The README's picture.
    let (width, height, rgba) =
        coresim::image_io::read_rgba_png(&dir.join("slip_force_n_map.png")).expect("the heatmap");
    let image = coresim::render::Image {
        width,
        height,
        rgba,
    };
    coresim::render::snapshot::assert_snapshot("study_arm_mount_slip_force", &image);
}
