//! Gravity 0 is a scenario coresim accepts (free flight, a test rig in orbit): it compiles, runs, and
//! its summary reports what happened without a ratio to a weight of zero.

use coresim::model::compile;
use coresim::runtime::{Summary, simulate};
use coresim::scenario::Scenario;
use coresim::sim::State;

#[test]
fn a_zero_gravity_run_compiles_runs_and_summarises_without_a_ratio_to_zero_weight() {
    let s = Scenario {
        gravity_mps2: 0.0,
        ..Scenario::default()
    };
    let model = compile(&s, "zero_g.ron").expect("gravity 0 compiles");
    assert_eq!(model.weight_n(), 0.0);
    let mut state = State::new(&model);
    simulate(&model, &mut state, &mut [], 200, |_| {}).expect("runs");
    // Nothing presses the rover on the ground: no wheel load, no slip.
    assert!(state.snapshot.wheels.iter().all(|w| w.normal_n == 0.0));
    assert!(state.events.slip.is_none());
    let text = Summary::new(
        &model,
        &model.placement,
        &state,
        &coresim::runtime::RunWatch::new(&model),
        0.01,
        None,
    )
    .to_string();
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
    assert!(!text.contains("% of m·g"), "{text}");
    assert!(!text.contains("the rover tips"), "{text}");
}

#[test]
fn negative_gravity_is_refused_naming_the_field_and_value() {
    let s = Scenario {
        gravity_mps2: -3.693,
        ..Scenario::default()
    };
    let e = compile(&s, "up.ron").expect_err("negative gravity is refused");
    let text = e.to_string();
    assert!(
        text.contains("up.ron") && text.contains("gravity_mps2") && text.contains("-3.693"),
        "{text}"
    );
}
