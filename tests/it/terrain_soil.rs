//! Soil by region: each wheel's traction is its own soil's H at its load, so a pull on the chassis
//! slips at the sum of the per-wheel soil limits.

use crate::common;

use coresim::model::TractionLaw;
use coresim::runtime::Prepared;
use coresim::sim::State;

use common::chassis_pull;

fn pulled(p: &Prepared, force_n: f64) -> State {
    common::run(p, Some(chassis_pull(force_n)), 5.0, |_| {})
}

/// Σ over the wheels of their own soil's break-away traction at their loads now, N.
fn soil_limits(p: &Prepared, state: &State) -> f64 {
    let m = &p.model;
    state
        .snapshot
        .wheels
        .iter()
        .map(|w| m.traction_at(w.point).limits(&m.friction, w.normal_n).0)
        .sum()
}

#[test]
fn viking_1_lies_under_the_rear_wheels_and_viking_2_under_the_others() {
    let p = common::prepared("rocky8_mixed_soil.ron");
    let state = pulled(&p, 0.0);
    for (w, c) in state.snapshot.wheels.iter().enumerate() {
        let TractionLaw::Soil { soil, .. } = p.model.traction_at(c.point) else {
            panic!("{}: no soil", p.model.layout.wheel_names[w])
        };
        let rear = p.model.layout.wheel_names[w].ends_with('r');
        let expected = if rear { 1700.0 } else { 1100.0 };
        assert_eq!(
            soil.cohesion_pa(),
            expected,
            "{}",
            p.model.layout.wheel_names[w]
        );
    }
}

#[test]
fn a_chassis_pull_on_mixed_soil_slips_at_the_sum_of_the_per_wheel_soil_limits() {
    let p = common::prepared("rocky8_mixed_soil.ron");
    let at_rest = soil_limits(&p, &pulled(&p, 0.0));
    let slips = |f: f64| pulled(&p, f).events.slip.is_some();
    let (mut lo, mut hi) = (0.85 * at_rest, 1.15 * at_rest);
    assert!(!slips(lo), "slipped at 85 % of {at_rest:.1} N");
    assert!(slips(hi), "held at 115 % of {at_rest:.1} N");
    for _ in 0..7 {
        let mid = 0.5 * (lo + hi);
        if slips(mid) { hi = mid } else { lo = mid }
    }
    let sim = 0.5 * (lo + hi);
    // The limits at the loads of the largest pull that holds (the pull shifts load toward the rear).
    let predicted = soil_limits(&p, &pulled(&p, lo));
    let err = (sim - predicted) / predicted;
    eprintln!(
        "mixed soil: slip {sim:.2} N, Σ per-wheel soil limits {predicted:.2} N ({:+.2} %), at rest {at_rest:.2} N",
        100.0 * err
    );
    assert!(
        err.abs() < 0.01,
        "sim {sim:.2} N vs Σ limits {predicted:.2} N"
    );
}
