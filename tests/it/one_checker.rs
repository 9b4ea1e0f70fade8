//! One field checker (issue 18, item 3): every validator builds its errors with `check::Checker`, so
//! a bad value is named by its file, its full field path and its value wherever it is checked. The
//! tree holds one checker (the others were deleted, not wrapped); a bad tool parameter inside a
//! scenario keeps its path, where it used to be re-wrapped as `field `tool` = RotaryFriction: tool
//! parameter `rotary_friction.rpm` = ..`.

use std::path::Path;

use crate::common;

use coresim::corer::{Corer, RotaryFrictionParams, ToolSpec};
use coresim::input::device::{ScriptedDevice, parse_trajectory};
use coresim::render::{Camera, Frame};
use coresim::runtime::prepare;
use coresim::scenario;

/// The files (and how often) `pattern` appears in.
fn occurrences(tree: &[(String, String)], pattern: &str) -> Vec<(String, usize)> {
    tree.iter()
        .map(|(p, t)| (p.clone(), t.matches(pattern).count()))
        .filter(|(_, n)| *n > 0)
        .collect()
}

const CHECK: &str = "crates/coresim-core/src/check.rs";

#[test]
fn the_tree_holds_one_checker_and_one_field_error() {
    let tree = common::library_sources();
    for defined in ["struct Checker", "struct FieldError"] {
        assert_eq!(
            occurrences(&tree, defined),
            [(CHECK.to_string(), 1)],
            "`{defined}` must be defined once, in the leaf module check.rs"
        );
    }
    // The leaf depends on nothing in the crate but the number formatting.
    let (_, check) = tree.iter().find(|(p, _)| p == CHECK).expect("check.rs");
    let uses: Vec<&str> = check.lines().filter(|l| l.contains("crate::")).collect();
    assert_eq!(uses, ["use crate::number::shown;"], "check.rs is a leaf");
}

#[test]
fn the_old_validators_are_gone_not_wrapped() {
    let tree = common::library_sources();
    let gone = [
        // model::validate::Checker (its file is gone too, below).
        "validate::Checker",
        // input::program::compile's Ctx.
        "struct Ctx",
        "ctx.invalid(",
        // input/device.rs's closure, and every hand-built scenario error.
        "let invalid = |",
        "fn invalid(",
        "ScenarioError::Invalid {",
        // corer::validate's rules and the error that lost the path.
        "ToolParamError",
        "enum Rule",
        "fn inconsistent(",
        // input::coupling's error and its closure.
        "CouplingError",
        "let err = |field",
        // window::script's closures, which wrote the field into a message by hand.
        "format!(\"field `events[",
        // render::validate's ensure and its own error fields.
        "fn ensure<",
        "InvalidFrame {",
    ];
    for pattern in gone {
        let found = occurrences(&tree, pattern);
        assert!(found.is_empty(), "`{pattern}` is still in {found:?}");
    }
    assert!(
        !tree
            .iter()
            .any(|(p, _)| p == "crates/coresim-core/src/model/validate.rs"),
        "model::validate is deleted"
    );
    // Field errors are built by the checker only: elsewhere `FieldError { .. }` is a pattern.
    for (path, text) in tree.iter().filter(|(p, _)| p != CHECK) {
        for (at, _) in text.match_indices("FieldError {") {
            let rest = &text[at..];
            let close = rest.find('}').expect("a closing brace");
            let after = rest[close + 1..].trim_start();
            let then = after.trim_start_matches([')', ' ']);
            assert!(
                after.starts_with(')') && (then.starts_with("if ") || then.starts_with("=>")),
                "{path}: a FieldError built by hand, not by check::Checker"
            );
        }
    }
}

fn scenario_error(text: &str) -> String {
    let file = "bad.ron";
    let s = scenario::parse(text, file).unwrap_or_else(|e| panic!("{e}"));
    match prepare(&s, file) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("scenario was accepted:\n{text}"),
    }
}

#[test]
fn a_bad_tool_parameter_in_a_scenario_names_its_full_path() {
    // Was: "bad.ron: field `tool` = RotaryFriction: tool parameter `rotary_friction.drill.bit_mass_kg`
    // = -0.5: must be finite and greater than zero".
    assert_eq!(
        scenario_error("Scenario(tool: Some(RotaryFriction((drill: (bit_mass_kg: -0.5)))))"),
        "bad.ron: field `tool.RotaryFriction.drill.bit_mass_kg` = -0.5: must be > 0"
    );
    assert_eq!(
        scenario_error(
            "Scenario(tool: Some(RotaryPercussive((mount: Some((damping_n_s_per_m: -2.0))))))"
        ),
        "bad.ron: field `tool.RotaryPercussive.mount.damping_n_s_per_m` = -2: must be >= 0"
    );
    assert_eq!(
        scenario_error("Scenario(tool: Some(Ultrasonic((horn_frequency_hz: 1e300))))"),
        "bad.ron: field `tool.Ultrasonic.horn_frequency_hz` = 1e300: must be in (0, 100000]"
    );
}

#[test]
fn a_set_flag_that_spoils_the_tool_is_named_with_the_full_path() {
    let sets = ["tool.rpm=5000".to_string()];
    let e = scenario::set::from_text_with(
        "Scenario(tool: Some(RotaryFriction(())))",
        Path::new("s.ron"),
        &sets,
    )
    .expect_err("refused");
    assert_eq!(
        e.to_string(),
        "--set tool.rpm=5000: field `tool.RotaryFriction.rpm` = 5000: must be in (0, 3000]"
    );
}

#[test]
fn a_tool_file_and_a_tool_spec_name_the_path_from_the_variant() {
    let e = scenario::parse_tool("RotaryPercussive((impact: (per_revolution: 0)))", "t.ron")
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "t.ron: field `RotaryPercussive.impact.per_revolution` = 0: must be in [1, 100]"
    );
    let spec = ToolSpec::RotaryFriction(RotaryFrictionParams {
        rpm: f64::NAN,
        ..Default::default()
    });
    assert_eq!(
        Corer::new(&spec).unwrap_err().to_string(),
        "tool spec: field `RotaryFriction.rpm` = NaN: must be a finite number"
    );
}

#[test]
fn a_bad_device_script_names_file_path_and_a_short_value() {
    // Was: the value written out in full, 301 digits.
    let text = "Trajectory(limits: (max_force_n: 1, max_stiffness_n_per_m: 1, \
                max_damping_ns_per_m: -1e300), waypoints: [(t_s: 0, position_m: (0, 0, 0))])";
    let e = ScriptedDevice::new(&parse_trajectory(text, "d.ron").unwrap(), "d.ron")
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "d.ron: field `limits.max_damping_ns_per_m` = -1e300: must be > 0"
    );
    let text =
        "Trajectory(waypoints: [(t_s: 0, position_m: (0, 0, 0)), (t_s: 0, position_m: (0, 0, 0))])";
    let e = ScriptedDevice::new(&parse_trajectory(text, "d.ron").unwrap(), "d.ron")
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "d.ron: field `waypoints[1].t_s` = 0: must be finite, ≥ 0 and after the previous waypoint's"
    );
}

#[test]
fn a_bad_program_segment_names_file_path_and_a_short_value() {
    // Was: the frequency written out in full, 301 digits.
    let e = scenario_error(
        "Scenario(pushes: [Load(point: ToolTip, force: [Sine(start_s: 0.0, amplitude: (1.0, 0.0, \
         0.0), frequency_hz: 1e300)])])",
    );
    assert!(
        e.starts_with("bad.ron: field `pushes[0].force[0].frequency_hz` = 1e300: must be in (0, "),
        "{e}"
    );
}

#[test]
fn a_bad_frame_names_the_frame_the_path_and_the_value() {
    // Was: "frame primitives[..]" without the checker's `field` and quotes.
    let mut frame = Frame::default();
    frame.terrain.extent_m = -1.0;
    assert_eq!(
        frame.validate().unwrap_err().to_string(),
        "frame: field `terrain.extent_m` = -1.0: must be finite and > 0"
    );
    let e = "eye=1,1,1;target=1,1,1".parse::<Camera>().unwrap_err();
    assert_eq!(
        e.to_string(),
        "frame: field `camera.target` = Vec3(1.0, 1.0, 1.0): must differ from camera.eye"
    );
}
