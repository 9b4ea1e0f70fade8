//! Operational-space control of the tool on the rock face: the preload by force control, the hole held
//! across the tool axis, a tip step, and the ground reactions balancing what the arm pushes.

mod common;

use coresim::math::DVec3;
use coresim::runtime::Prepared;
use coresim::scenario::{ControllerSpec, Scenario};

/// The OSC coring scenario without the tool's own dynamics: the arm pushes `preload` on the rock.
fn static_press(preload: f64) -> Scenario {
    let mut s = common::scenario("rocky8_core_osc.ron");
    s.tool = None;
    if let ControllerSpec::Osc(o) = &mut s.arm.controller {
        o.preload_n = Some(preload);
    }
    s
}

/// Means from `from_s` to the end of (rock force on the tool, ΣGRF).
fn means(p: &Prepared, from_s: f64) -> (DVec3, DVec3, f64) {
    let (mut rock, mut grf, mut n, mut drift) = (DVec3::ZERO, DVec3::ZERO, 0.0, 0.0_f64);
    let from = (from_s * f64::from(p.model.tick_rate_hz)) as u64;
    let tip0 = p.start.snapshot.tool_tip;
    common::run(p, None, p.script.duration_s, |s| {
        if s.tick > from {
            rock += s.snapshot.rock.force;
            grf += s.snapshot.grf_sum();
            n += 1.0;
        }
        let d = s.snapshot.tool_tip - tip0;
        drift = drift.max((d - DVec3::X * d.x).length());
    });
    (rock / n, grf / n, drift)
}

#[test]
fn the_osc_holds_a_50_n_preload_on_the_rock_and_the_ground_carries_weight_minus_preload() {
    let p = common::prepared_from(&static_press(50.0), "static_press");
    let (rock, grf, drift) = means(&p, 2.5);
    let weight = p.model.weight_n();
    eprintln!(
        "rock on tool {rock:.4?} N, ΣGRF {grf:.4?} N, weight {weight:.3} N, lateral drift {drift:.2e} m"
    );
    assert!(
        (rock.length() - 50.0).abs() < 0.5,
        "contact force {:.3} N",
        rock.length()
    );
    let residual = grf + rock + p.model.gravity * p.model.mass_kg();
    assert!(
        residual.length() < 0.005 * weight,
        "ΣGRF + rock + m·g = {residual:.4?} N"
    );
}
