//! Rocky 8's regression figures — rest loads, the slip force at μ = 0.5 (the README's sweep table),
//! min-mass for horizontal Honeybee and vertical percussive coring, the slip-accommodation drift and
//! Λ at the tool tip — pinned from the commit before the rover became a description (04dbf3a: every
//! bundled scenario's record is byte-identical to it), then reproduced from the tree description
//! `assets/rovers/rocky8.ron`, whose arithmetic differs by rounding.

use coresim::experiments::min_mass::min_mass;
use coresim::experiments::slip_boundary::sweep;
use coresim::math::DVec3;
use coresim::runtime::CoringMonitor;
use coresim::scenario::{self, Rover, Scenario};

use crate::common;

/// The figures a Rocky 8 change must keep.
#[derive(Debug, PartialEq)]
struct Figures {
    /// Wheel loads of `rocky8_flat.ron` in the first tick from the settled start, N.
    rest_loads_n: Vec<f64>,
    /// Simulated slip force at μ = 0.5, backward at the tool tip, N (sweep, 10 bisections).
    slip_force_n: f64,
    /// Min-mass of `rocky8_core_horizontal_rotary.ron` and `rocky8_core_vertical.ron`, kg (`coresim
    /// min-mass`'s defaults: up to 400 kg, to 0.5 kg).
    min_mass_horizontal_kg: f64,
    min_mass_vertical_kg: f64,
    /// Peak lateral hole drift of `rocky8_slip_accommodation.ron`, m.
    accommodation_drift_m: f64,
    /// Effective mass along the tool axis of `rocky8_core_vertical.ron`, kg.
    vertical_axis_mass_kg: f64,
}

/// A bundled scenario with its rover replaced by `rover` (`None`: as bundled).
fn with_rover(name: &str, rover: Option<&Rover>) -> (Scenario, String) {
    let path = common::asset(name);
    let file = path.display().to_string();
    let mut s = scenario::load(&path).expect("bundled scenario");
    if let Some(r) = rover {
        s.rover = r.clone();
        scenario::read_rover(&mut s, &file).expect("the rover file reads");
    }
    (s, file)
}

/// Runs a coring scenario with the coring monitor: (peak lateral drift m, axis effective mass kg).
fn coring(s: &Scenario, file: &str) -> (f64, f64) {
    let p = common::prepared_from(s, file);
    let mut monitor = CoringMonitor::new(s.tool_start_s);
    let model = &p.model;
    let end = common::run(&p, None, s.duration_s, |st| monitor.observe(model, st));
    let (summary, quality) = monitor.report(model, end.time_s(model));
    let mass = summary.tool_effective_mass_kg.expect("a finite axis mass");
    (quality.lateral_drift_peak_m, mass)
}

fn figures(rover: Option<&Rover>) -> Figures {
    let (flat, file) = with_rover("rocky8_flat.ron", rover);
    let p = common::prepared_from(&flat, &file);
    let first = common::run(&p, None, p.model.dt_s, |_| {});
    let rest_loads_n = first.snapshot.wheels.iter().map(|w| w.normal_n).collect();
    let point = sweep(&flat, &file, &[0.5], DVec3::NEG_X, 10, 1, || {})
        .remove(0)
        .expect("the μ = 0.5 point");
    let mass = |name: &str| {
        let (s, file) = with_rover(name, rover);
        min_mass(&s, &file, 400.0, 0.5, || {})
            .expect("search")
            .mass_kg
    };
    let (s, file) = with_rover("rocky8_slip_accommodation.ron", rover);
    let (accommodation_drift_m, _) = coring(&s, &file);
    let (s, file) = with_rover("rocky8_core_vertical.ron", rover);
    let (_, vertical_axis_mass_kg) = coring(&s, &file);
    Figures {
        rest_loads_n,
        slip_force_n: point.slip_force_n,
        min_mass_horizontal_kg: mass("rocky8_core_horizontal_rotary.ron"),
        min_mass_vertical_kg: mass("rocky8_core_vertical.ron"),
        accommodation_drift_m,
        vertical_axis_mass_kg,
    }
}

/// Measured on 04dbf3a (the fixed-size core): its `sweep --mu 0.5` and `min-mass` JSON, the first row
/// of its `rocky8_flat.ron` record and its coring summaries. Re-pinned when the mass matrix became
/// composite rigid bodies and a contact's stiffness one symmetric `Jᵀ·K·J` (issue 23): the drift moved
/// by −1.5e-16 m (−6.5e-12 relative, from 2.316274585191089e-5) and the axis mass by −6.7e-15 kg
/// (−2.0e-15 relative, from 3.368789060537365), rounding; the rest loads, the slip force and both
/// minimum masses did not move. Re-pinned again when a contact's `Jᵀ·K·J` took its chassis columns'
/// products as `K·l` itself and `r₀ × K·l` (issue 23's second pass): the drift moved by −7.0e-17 m
/// (−3.0e-12 relative, from 2.3162745851761465e-5) and the axis mass by +3.1e-15 kg (+9.2e-16
/// relative, from 3.3687890605373583), rounding; nothing else moved.
fn pinned() -> Figures {
    Figures {
        rest_loads_n: vec![
            51.727273936363666,
            33.4974896960088,
            33.49698690467553,
            48.90053759159846,
            30.672132990232363,
            30.67163110589896,
        ],
        slip_force_n: 105.56696557617187,
        min_mass_horizontal_kg: 91.57499999999999,
        min_mass_vertical_kg: 45.6078125,
        accommodation_drift_m: 2.316274585169153e-5,
        vertical_axis_mass_kg: 3.3687890605373614,
    }
}

#[test]
fn rocky_8_from_the_family_keeps_its_figures_bit_for_bit() {
    assert_eq!(figures(None), pinned());
}

#[test]
fn rocky_8_from_its_tree_description_reproduces_them_to_1e_9() {
    let got = figures(Some(&Rover::File("../rovers/rocky8.ron".into())));
    let want = pinned();
    let close = |what: &str, a: f64, b: f64| {
        assert!(
            (a - b).abs() <= 1e-9 * b.abs(),
            "{what}: {a} from rocky8.ron vs {b} pinned"
        )
    };
    for (w, (a, b)) in got.rest_loads_n.iter().zip(&want.rest_loads_n).enumerate() {
        close(&format!("rest load of wheel {w}"), *a, *b);
    }
    close("slip force", got.slip_force_n, want.slip_force_n);
    close(
        "min-mass horizontal",
        got.min_mass_horizontal_kg,
        want.min_mass_horizontal_kg,
    );
    close(
        "min-mass vertical",
        got.min_mass_vertical_kg,
        want.min_mass_vertical_kg,
    );
    // The drift is a few tens of micrometres, a difference of state: compared to 1e-9 m.
    assert!(
        (got.accommodation_drift_m - want.accommodation_drift_m).abs() < 1e-9,
        "accommodation drift {} vs {}",
        got.accommodation_drift_m,
        want.accommodation_drift_m
    );
    close(
        "axis mass",
        got.vertical_axis_mass_kg,
        want.vertical_axis_mass_kg,
    );
}
