//! Soil traction in the live 3-D simulation: each wheel's traction limit is the soil's H at its current
//! normal load, so the rover slips where `coresim traction` predicts.

use crate::common;

use coresim::model::TractionLaw;
use coresim::runtime::Prepared;
use coresim::soil::{Rover, SoilSpec, rover_traction_n};

fn on_soil(name: &str) -> Prepared {
    let mut s = common::scenario("rocky8_flat.ron");
    s.soil = Some(SoilSpec::Preset(name.into()));
    common::prepared_from(&s, name)
}

use common::chassis_pull;

fn slips(p: &Prepared, force_n: f64) -> bool {
    common::run(p, Some(chassis_pull(force_n)), 5.0, |_| {})
        .events
        .slip
        .is_some()
}

#[test]
fn a_horizontal_pull_on_the_chassis_slips_at_the_predicted_total_traction_on_each_soil() {
    for name in ["VK1", "VK2", "PF", "MER"] {
        let p = on_soil(name);
        let model = &p.model;
        let TractionLaw::Soil { soil, wheel } = model.traction else {
            unreachable!()
        };
        let rover = Rover {
            mass_kg: model.mass_kg(),
            gravity_mps2: model.gravity.length(),
            wheel_count: 6,
            wheel,
        };
        let predicted = rover_traction_n(&soil, &rover, 0.0);
        let (mut lo, mut hi) = (0.85 * predicted, 1.15 * predicted);
        assert!(
            !slips(&p, lo),
            "{name}: slipped at 85 % of {predicted:.1} N"
        );
        assert!(slips(&p, hi), "{name}: held at 115 % of {predicted:.1} N");
        for _ in 0..7 {
            let mid = 0.5 * (lo + hi);
            if slips(&p, mid) { hi = mid } else { lo = mid }
        }
        let sim = 0.5 * (lo + hi);
        let err = (sim - predicted) / predicted;
        eprintln!(
            "{name}: sim slip {sim:.2} N, traction command {predicted:.2} N ({:+.2} %)",
            100.0 * err
        );
        assert!(
            err.abs() < 0.03,
            "{name}: sim {sim:.2} N vs predicted {predicted:.2} N"
        );
    }
}

#[test]
fn braked_on_a_25_degree_slope_the_rover_holds_on_vk2_and_slips_on_vk1() {
    let vk2 = common::prepared("rocky8_slope25_vk2.ron");
    let state = common::run(&vk2, None, 5.0, |_| {});
    assert!(
        state.events.slip.is_none(),
        "VK2 must hold: slid {:?} m",
        state.friction.iter().map(|f| f.slid_m).collect::<Vec<_>>()
    );
    let vk1 = common::prepared("rocky8_slope25_vk1.ron");
    let state = common::run(&vk1, None, 5.0, |_| {});
    let t = state.events.slip.expect("VK1 must slip on 25°").tick as f64 * vk1.model.dt_s;
    // It slides downhill, not across.
    let moved = state.base.position - vk1.start.base.position;
    assert!(
        moved.dot(vk1.model.terrain.downhill) > 0.9 * moved.length(),
        "moved {moved:?}"
    );
    eprintln!(
        "VK1 slipped at {t:.3} s; moved {:.1} mm downhill in 5 s",
        1e3 * moved.length()
    );
}
