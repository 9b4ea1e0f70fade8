//! One load type, one ramp, one point type (issue 18.3): the scenario's `push`, `--push`, the
//! experiments and the tests all apply a force program through `ProgramSource`; every "ramp, then
//! hold" is `math::ramp`; a point is one `LoadPointSpec` compiled to one `LoadPoint`.

use crate::common;

use std::path::Path;

use coresim::cli::ScenarioOverrides;
use coresim::experiments::slip_boundary;
use coresim::math::DVec3;
use coresim::runtime::prepare;

use common::coresim;

/// The files of `tree` whose text contains `needle`.
fn holding<'a>(tree: &'a [(String, String)], needle: &str) -> Vec<&'a str> {
    tree.iter()
        .filter(|(_, text)| text.contains(needle))
        .map(|(p, _)| p.as_str())
        .collect()
}

#[test]
fn the_tree_holds_one_load_type_one_ramp_and_one_point_type() {
    let tree = common::library_sources();
    assert!(tree.len() > 100, "read the sources ({} files)", tree.len());
    for gone in [
        "struct Push ",
        "struct Push{",
        "struct ScriptedPush",
        "struct PushSpec",
        "enum PointSpec",
        "enum ForcePoint",
        "fn force_at(",
        "fn from_push(",
        "fn push_as_load(",
        "fn force_point(",
        "LoadPoint::at(",
        "ForcePoint",
    ] {
        assert_eq!(
            holding(&tree, gone),
            Vec::<&str>::new(),
            "`{gone}` is deleted"
        );
    }
    // One ramp: `math::ramp`, and each ramp-then-hold calls it.
    let ramps = holding(
        &tree,
        "pub fn ramp(t_s: f64, start_s: f64, ramp_s: f64) -> f64",
    );
    assert_eq!(ramps.len(), 1, "one ramp function: {ramps:?}");
    assert!(ramps[0].ends_with("crates/coresim-core/src/math.rs"));
    for user in [
        "crates/coresim-core/src/input/program/segment.rs",
        "crates/coresim-core/src/control/osc.rs",
        "crates/coresim-core/src/runtime/tool_source.rs",
    ] {
        let (_, text) = tree.iter().find(|(p, _)| p.ends_with(user)).expect(user);
        assert!(
            text.contains("math::ramp("),
            "{user} ramps through math::ramp"
        );
    }
    for hand_rolled in [".clamp(0.0, 1.0)", "/ PRESS_ON_S", "/ self.ramp_s"] {
        let found: Vec<_> = holding(&tree, hand_rolled)
            .into_iter()
            .filter(|p| {
                p.ends_with("osc.rs") || p.ends_with("tool_source.rs") || p.ends_with("segment.rs")
            })
            .collect();
        assert_eq!(
            found,
            Vec::<&str>::new(),
            "no hand-rolled `{hand_rolled}` ramp"
        );
    }
    // One place builds the ramp-then-hold segments (`RampHold`, the push, `Program::ramp_hold`).
    assert_eq!(
        holding(&tree, "fn ramp_hold(start_s: f64, ramp_s: f64, to: DVec3)").len(),
        1
    );
    // One point type: a spec and its compiled form.
    assert_eq!(holding(&tree, "pub enum LoadPointSpec").len(), 1);
    assert_eq!(holding(&tree, "pub enum LoadPoint {").len(), 1);
    let mut point_enums: Vec<_> = tree
        .iter()
        .flat_map(|(_, text)| text.lines())
        .filter_map(|l| l.trim_start().strip_prefix("pub enum "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|name| name.ends_with("Point") || name.ends_with("PointSpec"))
        .collect();
    point_enums.sort_unstable();
    assert_eq!(
        point_enums,
        vec!["LoadPoint", "LoadPointSpec"],
        "one spec and one resolved point type"
    );
}

/// Runs `coresim run` on `scenario` (written to its own folder as `s.ron`) and returns the record.
fn record(dir: &Path, scenario: &str, extra: &[&str]) -> Vec<u8> {
    std::fs::create_dir_all(dir).unwrap();
    let file = dir.join("s.ron");
    std::fs::write(&file, scenario).unwrap();
    let csv = dir.join("run.csv");
    let mut args = vec![
        "run",
        file.to_str().unwrap(),
        "--duration",
        "1.2",
        "--record",
        csv.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = coresim(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(csv).unwrap()
}

#[test]
fn push_pushes_and_the_command_lines_push_record_the_same_bytes() {
    let dir = common::scratch("one_load_push");
    let pushed = record(
        &dir.join("push"),
        "Scenario(push: Some((point: ToolTip, force_n: (-60.0, 20.0, -5.0), start_s: 0.2, ramp_s: 0.3)))",
        &[],
    );
    let listed = record(
        &dir.join("pushes"),
        "Scenario(pushes: [Load(name: \"push\", point: ToolTip, force: [RampHold(start_s: 0.2, \
         ramp_s: 0.3, to: (-60.0, 20.0, -5.0))])])",
        &[],
    );
    let flag = record(
        &dir.join("flag"),
        "Scenario()",
        &["--push=-60,20,-5", "--push-start", "0.2", "--ramp", "0.3"],
    );
    assert!(pushed.len() > 1000, "a record was written");
    assert!(pushed == listed, "`push` and the same load in `pushes`");
    assert!(pushed == flag, "`push` and `--push`");
    // A wheel's centre, as `push` and `--push-at` name it.
    let centre = record(
        &dir.join("centre"),
        "Scenario(push: Some((point: WheelCentre(\"lf\"), force_n: (0.0, 0.0, -30.0))))",
        &[],
    );
    let at = record(
        &dir.join("at"),
        "Scenario()",
        &["--push=0,0,-30", "--push-at", "lf", "--push-start", "0"],
    );
    assert!(centre == at, "a wheel's centre is the same point both ways");
}

#[test]
fn the_slip_boundarys_push_is_the_program_the_command_line_runs() {
    let s = common::scenario("rocky8_flat.ron");
    let flags = ScenarioOverrides {
        soil: None,
        push: vec!["-110,0,0".into()],
        push_at: "tool".into(),
        push_start: slip_boundary::PUSH_START_S,
        ramp: slip_boundary::PUSH_RAMP_S,
        accommodation: None,
        stabilization: None,
    };
    let mut edited = s.clone();
    flags.apply(&mut edited).unwrap();
    let cli = prepare(&edited, "flat").unwrap().script.program;
    let experiment = slip_boundary::push(DVec3::NEG_X, 110.0);
    assert_eq!(cli.loads.len(), 1);
    let (a, b) = (&cli.loads[0], &experiment.loads[0]);
    assert_eq!((a.point, a.frame), (b.point, b.frame));
    for k in 0..6000 {
        let t = k as f64 * 1e-3;
        assert_eq!(a.value_at(t), b.value_at(t), "t = {t}");
    }
    // The sweep's slip force, in code and from `coresim sweep`, is where `coresim run --push` starts
    // to slip.
    let found = slip_boundary::point(&s, "flat", 0.5, DVec3::NEG_X, 9).unwrap();
    let f = found.slip_force_n;
    let flat = common::asset("rocky8_flat.ron");
    let out_dir = common::scratch("one_load_sweep");
    let out = coresim(&[
        "sweep",
        flat.to_str().unwrap(),
        "--mu",
        "0.5",
        "--iterations",
        "9",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let table = common::json(&out_dir.join("slip_boundary.json"));
    assert_eq!(
        table[0]["slip_force_n"].as_f64(),
        Some(f),
        "the CLI's sweep"
    );
    let slips = |force: f64| {
        let dir = common::scratch(&format!("one_load_sweep_{force}"));
        let summary = dir.join("s.json");
        let push = format!("--push={},0,0", -force);
        let out = coresim(&[
            "run",
            flat.to_str().unwrap(),
            "--duration",
            "5",
            &push,
            "--push-start",
            "0.5",
            "--ramp",
            "2",
            "--summary",
            summary.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        common::json(&summary)["slipped"].as_bool().unwrap()
    };
    assert!(!slips(0.99 * f), "holds 1 % below the sweep's {f:.2} N");
    assert!(slips(1.01 * f), "slips 1 % above the sweep's {f:.2} N");
}
