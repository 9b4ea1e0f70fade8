//! Malformed scenarios are refused with the file, the line or field, and the value; never a panic.

use coresim::runtime::prepare;
use coresim::scenario::{self, ScenarioError};

fn error_of(text: &str) -> String {
    let file = "bad.ron";
    match scenario::parse(text, file) {
        Err(e) => e.to_string(),
        Ok(s) => match prepare(&s, file) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("scenario was accepted:\n{text}"),
        },
    }
}

#[test]
fn a_syntax_error_names_the_file_and_line() {
    let e = error_of("Scenario(\n  gravity_mps2: 3.693,\n  rover: (total_mass_kg: 62.0\n)\n");
    assert!(e.starts_with("bad.ron:4:"), "{e}");
}

#[test]
fn an_unknown_field_names_the_field_and_line() {
    let e = error_of("Scenario(\n  rover: (\n    wheel_radius: 0.1,\n  ),\n)\n");
    assert!(e.starts_with("bad.ron:3:"), "{e}");
    assert!(e.contains("wheel_radius"), "{e}");
}

#[test]
fn a_negative_mass_names_the_field_and_value() {
    let e = error_of("Scenario(arm: (tool: (length_m: 0.25, mass_kg: -1.5, radius_m: 0.04)))");
    assert_eq!(e, "bad.ron: field `arm.tool.mass_kg` = -1.5: must be > 0");
}

#[test]
fn a_zero_wheel_radius_names_the_field_and_value() {
    let e = error_of("Scenario(rover: (wheel_radius_m: 0.0))");
    assert_eq!(e, "bad.ron: field `rover.wheel_radius_m` = 0: must be > 0");
}

#[test]
fn a_nan_names_the_field() {
    let e = error_of("Scenario(friction: (static_mu: NaN))");
    assert_eq!(
        e,
        "bad.ron: field `friction.static_mu` = NaN: must be a finite number"
    );
}

#[test]
fn a_total_mass_below_the_parts_is_explained() {
    let e = error_of("Scenario(rover: (total_mass_kg: 10.0))");
    assert!(
        e.contains("rover.total_mass_kg") && e.contains("= 10") && e.contains("kg"),
        "{e}"
    );
}

#[test]
fn an_unknown_wheel_name_lists_the_valid_ones() {
    let e =
        error_of("Scenario(push: Some((point: WheelCentre(\"xx\"), force_n: (1.0, 0.0, 0.0))))");
    assert!(
        e.contains("push.point") && e.contains("lf, lm, lr, rf, rm, rr"),
        "{e}"
    );
}

#[test]
fn a_tick_rate_that_does_not_divide_a_second_is_refused() {
    let e = error_of("Scenario(tick_rate_hz: 7)");
    assert!(e.contains("tick_rate_hz") && e.contains("= 7"), "{e}");
}

#[test]
fn a_missing_file_names_it() {
    let e = scenario::load(std::path::Path::new("/nonexistent/scenario.ron")).unwrap_err();
    assert!(matches!(e, ScenarioError::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/scenario.ron"));
}

#[test]
fn every_bundled_scenario_loads_and_compiles() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).expect("assets/scenarios") {
        let path = entry.expect("entry").path();
        let s = scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
        prepare(&s, &path.display().to_string()).unwrap_or_else(|e| panic!("{e}"));
        n += 1;
    }
    assert!(
        n >= 3,
        "expected the flat, slope and tool-vertical scenarios, found {n}"
    );
}
