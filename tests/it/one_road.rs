//! Regressions for answers that were wrong or ambiguous before every route into a model went through
//! `runtime::prepare` (issue "One road into the model"). Each test opens with the symptom.

use crate::common;

use coresim::cli::ScenarioOverrides;
use coresim::experiments::Outcome;
use coresim::experiments::min_mass::{MinMassError, min_mass, outcome_at};
use coresim::experiments::slip_boundary::{Failure, point, sweep};
use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::model::TractionLaw;
use coresim::soil::{ContactAngle, SoilSpec};

fn overrides(soil: Option<&str>) -> ScenarioOverrides {
    ScenarioOverrides {
        soil: soil.map(str::to_string),
        push: Vec::new(),
        push_at: "tool".into(),
        push_start: 0.5,
        ramp: 0.0,
        accommodation: None,
        stabilization: None,
    }
}

/// Symptom: `coresim run rocky8_slope25.ron --soil VK2` and `rocky8_slope25_vk2.ron` started from
/// different states (settling zeroed μ, which soil traction never reads) and ended with wheel loads
/// 0.6 N apart.
#[test]
fn soil_from_the_command_line_and_from_the_file_give_the_same_run() {
    let mut by_flag = common::scenario("rocky8_slope25.ron");
    overrides(Some("VK2")).apply(&mut by_flag).unwrap();
    let mut by_file = common::scenario("rocky8_slope25_vk2.ron");
    // The two files differ only in name and duration besides the ground.
    by_file.name = by_flag.name.clone();
    by_flag.duration_s = by_file.duration_s;
    let (a, b) = (
        common::prepared_from(&by_flag, "flag"),
        common::prepared_from(&by_file, "file"),
    );
    assert_eq!(a.start.configuration(), b.start.configuration());
    let (ra, rb) = (
        common::run(&a, None, 5.0, |_| {}),
        common::run(&b, None, 5.0, |_| {}),
    );
    assert_eq!(ra.snapshot, rb.snapshot, "the same scenario, two routes");
}

/// Symptom: `--soil` dropped the scenario's `soil_contact_angle`.
#[test]
fn the_soil_flag_keeps_the_scenarios_contact_angle() {
    let mut s = common::scenario("rocky8_flat.ron");
    let angle = ContactAngle::Fixed {
        theta_rad: 25f64.to_radians(),
    };
    s.soil_contact_angle = angle;
    overrides(Some("VK1")).apply(&mut s).unwrap();
    assert_eq!(s.soil, Some(SoilSpec::Preset("VK1".into())));
    let p = common::prepared_from(&s, "angle");
    let TractionLaw::Soil { wheel, .. } = p.model.traction else {
        panic!("--soil gives soil traction")
    };
    assert_eq!(wheel.contact_angle, angle);
    let err = overrides(Some("VK9")).apply(&mut s).unwrap_err();
    assert!(format!("{err:#}").contains("--soil VK9"), "{err:#}");
}

/// Symptom: `coresim sweep` on a slope printed a quasi-static limit of 106.8 N against 23.8 N simulated:
/// it ignored the downhill pull of gravity.
#[test]
fn the_sweep_on_a_slope_includes_gravitys_pull_in_the_quasi_static_limit() {
    let s = common::scenario("rocky8_slope25.ron");
    let p = point(&s, "slope", 0.6, DVec3::NEG_X, 9).expect("point");
    let qs = p.quasi_static_n.expect("slides");
    eprintln!(
        "slope 25°, μ 0.6: sim {:.2} N, quasi-static {qs:.2} N",
        p.slip_force_n
    );
    assert_eq!(p.failure, Failure::Slip);
    assert!(
        (p.slip_force_n - qs).abs() < 0.03 * qs,
        "sim {:.2} N vs quasi-static {qs:.2} N",
        p.slip_force_n
    );
    // Pushing downhill on a slope takes far less than on flat ground: gravity does most of the work.
    assert!(p.slip_force_n < 0.3 * p.mu_weight_n);
}

/// Symptoms: `coresim sweep --mu 1.5` reported the force at which a wheel *lifts* as the slip force;
/// `--mu 0.5,5` diverged on one point and lost every point.
#[test]
fn high_friction_points_report_tip_over_and_keep_the_other_points() {
    let s = common::scenario("rocky8_flat.ron");
    let points = sweep(&s, "flat", &[0.5, 1.5, 5.0], DVec3::NEG_X, 7, 2, || {});
    assert_eq!(points.len(), 3);
    let p = points[0].as_ref().expect("μ = 0.5 slips");
    assert_eq!(p.failure, Failure::Slip);
    for r in &points[1..] {
        let p = r.as_ref().expect("a tipping point still has an answer");
        assert_eq!(p.failure, Failure::Tip, "μ = {}", p.mu);
        assert!(p.quasi_static_n.is_none(), "no slip limit for tip-over");
        assert!(p.slip_force_n < p.mu_weight_n);
    }
}

/// Symptom: `coresim min-mass` on a horizontal ultrasonic scenario answered "20.8 kg, slips below"
/// without running the lower bound; a 19.5 kg rover holds.
#[test]
fn min_mass_runs_the_lightest_rover_and_says_when_it_holds() {
    let mut s = common::scenario("rocky8_core_horizontal.ron");
    s.tool = Some(ron::from_str("Ultrasonic((preload_n: 8.0))").unwrap());
    s.duration_s = 2.0;
    let found = min_mass(&s, "ultrasonic", 200.0, 0.5, || {}).expect("search");
    assert!(
        found.lightest_holds && found.failure_below.is_none(),
        "{found:?}"
    );
    assert_eq!(
        outcome_at(&s, "ultrasonic", found.mass_kg).unwrap(),
        Outcome::Holds
    );
    assert!(found.mass_kg < 21.0, "{found:?}");
}

/// Symptom: `coresim min-mass --resolution 1e-15` never ended.
#[test]
fn min_mass_refuses_a_resolution_finer_than_rounding() {
    let s = common::scenario("rocky8_core_horizontal_rotary.ron");
    let err = min_mass(&s, "rotary", 200.0, 1e-15, || {}).unwrap_err();
    assert!(matches!(err, MinMassError::Resolution(_)), "{err}");
    assert!(err.to_string().contains("1e-15"), "{err}");
}

/// Symptom: the same case read 104 N (a step push), 105.6 N (sweep), 114.5 N (the demo's ramp) and red
/// wheels from 70 N. Now: the first break-away, the slip and the tip are separate events, each with the
/// force applied at that moment; a ramp's force at slip is above the held slip force.
#[test]
fn break_away_precedes_slip_and_a_ramp_overshoots_the_held_slip_force() {
    let p = common::prepared("rocky8_flat.ron");
    let s = common::scenario("rocky8_flat.ron");
    let held = point(&s, "flat", 0.5, DVec3::NEG_X, 9)
        .expect("point")
        .slip_force_n;
    let ramp = Program::ramp_hold(LoadPoint::ToolTip, DVec3::new(-130.0, 0.0, 0.0), 0.5, 5.0);
    let state = common::run(&p, Some(ramp), 6.0, |_| {});
    let (b, sl) = (state.events.breakaway.unwrap(), state.events.slip.unwrap());
    let (fb, fs) = (b.applied_force_n.length(), sl.applied_force_n.length());
    eprintln!("break-away {fb:.2} N, slip {fs:.2} N under the ramp; held slip force {held:.2} N");
    assert!(
        b.tick < sl.tick && fb < held,
        "break-away {fb:.2} N before the slip force"
    );
    assert!(fs > held, "the ramp adds force while the wheels slide 5 mm");
}
