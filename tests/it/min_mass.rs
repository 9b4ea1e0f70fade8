//! The minimum rover mass that can core, cross-checked against the quasi-static slip limit.

use crate::common;

use coresim::experiments::Outcome;
use coresim::experiments::min_mass::{MinMassError, min_mass, outcome_at, prepared_at};
use coresim::experiments::slip_boundary::quasi_static_limit;
use coresim::math::DVec3;
use coresim::scenario;

#[test]
fn the_lightest_rover_that_cores_horizontally_at_155_n_has_a_slip_limit_of_155_n() {
    let path = common::asset("rocky8_core_horizontal_rotary.ron");
    let file = path.display().to_string();
    let s = scenario::load(&path).unwrap();
    let found = min_mass(&s, &file, 200.0, 1.0, || {}).expect("search");
    assert_eq!(found.failure_below, Some(Outcome::Slips));
    assert!(
        found.mass_kg > 62.0,
        "Rocky 8's 62 kg cannot hold 155 N horizontally"
    );
    // Independent check: the quasi-static slip limit of a horizontal push at the tool tip, at the found
    // mass, equals the tool's 155 N preload.
    let mut pushed = s.clone();
    pushed.tool = None;
    let pushed = prepared_at(&pushed, &file, found.mass_kg).unwrap();
    let limit = quasi_static_limit(&pushed, DVec3::NEG_X, 140.0).unwrap();
    eprintln!(
        "min mass {:.2} kg (±{:.2}); quasi-static limit there {limit:.2} N",
        found.mass_kg, found.resolution_kg
    );
    assert!(
        (limit - 155.0).abs() < 0.03 * 155.0,
        "limit at {:.1} kg: {limit:.2} N",
        found.mass_kg
    );
    // And the answer brackets: holds at it, fails a resolution below.
    assert_eq!(
        outcome_at(&s, &file, found.mass_kg).unwrap(),
        Outcome::Holds
    );
    assert_ne!(
        outcome_at(&s, &file, found.mass_kg - found.resolution_kg).unwrap(),
        Outcome::Holds
    );
}

#[test]
fn vertical_coring_at_50_n_fails_by_tipping_below_rocky_8s_mass() {
    let path = common::asset("rocky8_core_vertical.ron");
    let s = scenario::load(&path).unwrap();
    let found = min_mass(&s, &path.display().to_string(), 200.0, 1.0, || {}).expect("search");
    assert!(
        found.mass_kg < 62.0,
        "Rocky 8 cores vertically at 50 N: min {:.1} kg",
        found.mass_kg
    );
    assert_eq!(
        found.failure_below,
        Some(Outcome::Tips),
        "a vertical preload lifts the rover rather than pushing it"
    );
}

#[test]
fn a_scenario_without_a_tool_is_refused() {
    let path = common::asset("rocky8_flat.ron");
    let s = scenario::load(&path).unwrap();
    let err = min_mass(&s, "rocky8_flat.ron", 200.0, 1.0, || {}).unwrap_err();
    assert!(matches!(err, MinMassError::NoTool), "{err}");
}

#[test]
fn a_rover_that_does_not_slip_but_cannot_press_the_preload_on_does_not_hold() {
    // The Honeybee from the nearly straight arm (singular along the tool axis) on the lightest rover:
    // no wheel passes the slip threshold in the 4 s, but the rock gets a fraction of the 155 N.
    let path = common::asset("rocky8_core_horizontal_rotary.ron");
    let file = path.display().to_string();
    let far = ["arm.joint_targets_deg=[0.0, -5.0, 10.0, -5.0, 0.0]".to_string()];
    let s = scenario::set::load_with(&path, &far).unwrap();
    match outcome_at(&s, &file, 20.4).unwrap() {
        Outcome::ShortOfPreload { axial_n, preload_n } => {
            assert_eq!(preload_n, 155.0);
            assert!(axial_n < 0.5 * preload_n, "{axial_n} N reached the rock");
        }
        o => panic!("expected short of preload, got {o:?}"),
    }
    // In the bundled pose, at the bundled minimum mass, the rock gets the preload: it holds.
    let bundled = scenario::load(&path).unwrap();
    assert_eq!(outcome_at(&bundled, &file, 91.6).unwrap(), Outcome::Holds);
}
