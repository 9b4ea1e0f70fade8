//! The virtual coupling's spring in the step (`sim::Spring`): implicit, so a stiff coupling is stable at
//! 1 kHz, and its force is the one the rover feels (force balance with the ground).

use crate::common;

use coresim::math::DVec3;
use coresim::model::LoadPoint;
use coresim::runtime::{ForceSource, Prepared, simulate};
use coresim::sim::snapshot::Snapshot;
use coresim::sim::{Inputs, LoadError, Spring};

/// Couples a point to a fixed anchor every tick.
struct Coupled {
    spring: Spring,
}

impl ForceSource for Coupled {
    fn apply(
        &mut self,
        _: &coresim::model::Model,
        _: f64,
        _: &Snapshot,
        inputs: &mut Inputs,
    ) -> Result<(), LoadError> {
        inputs.add_spring(self.spring)
    }
}

fn coupled(
    p: &Prepared,
    point: LoadPoint,
    anchor: DVec3,
    k: f64,
    c: f64,
    seconds: f64,
) -> Snapshot {
    let spring = Spring {
        point,
        anchor_m: anchor,
        anchor_velocity_mps: DVec3::ZERO,
        stiffness_n_per_m: k,
        damping_ns_per_m: c,
    };
    let mut state = p.start.clone();
    let mut sources: Vec<Box<dyn ForceSource>> = vec![Box::new(Coupled { spring })];
    let ticks = (seconds * f64::from(p.model.tick_rate_hz)).round() as u64;
    simulate(&p.model, &mut state, &mut sources, ticks, |_| {}).expect("stable");
    state.snapshot
}

#[test]
fn a_coupling_spring_at_rest_is_balanced_by_the_ground_and_pulls_by_its_stretch() {
    let p = common::prepared("rocky8_flat.ron");
    // Anchor 2 mm behind and 1 mm left of the chassis centre of mass: a 40 N pull at 2·10⁴ N/m, well
    // inside the 105 N the wheels hold.
    let chassis = p.start.snapshot.body_poses[0].position;
    let anchor = chassis + DVec3::new(-2e-3, 1e-3, 0.0);
    let snap = coupled(&p, LoadPoint::Chassis, anchor, 2.0e4, 400.0, 3.0);
    let f = snap.spring_forces[0];
    let grf = snap.grf_sum();
    eprintln!("spring {f:.4?} N, ΣGRF {grf:.4?} N");
    assert!(f.x < -30.0 && f.y > 10.0, "pulls back and left: {f:?}");
    // Horizontal force balance: the spring's pull is carried by the wheels' friction.
    let (fh, gh) = (f.truncate(), grf.truncate());
    assert!(
        (fh + gh).length() < 0.01 * fh.length(),
        "spring {fh:?} vs ground {gh:?}"
    );
    // At rest the force is the spring's stretch times its stiffness.
    let x = snap.applied[snap.applied_count - 1].point;
    let stretch_force = (anchor - x) * 2.0e4;
    assert!(
        (f - stretch_force).length() < 1e-3 * f.length(),
        "{f:?} vs k·stretch {stretch_force:?}"
    );
}

#[test]
fn a_stiff_coupling_at_the_tool_tip_is_stable_at_one_kilohertz() {
    // k = 10⁷ N/m on the arm's tip: an explicit (symplectic Euler) spring on the tip's ≤ 1 kg effective
    // mass is stable only for h < 2/√(k/m) ≤ 0.63 ms; treated implicitly it settles at 1 ms.
    let p = common::prepared("rocky8_flat.ron");
    let tip = p.start.snapshot.tool_tip;
    let anchor = tip + DVec3::new(0.0, 0.0, 2e-6);
    let snap = coupled(&p, LoadPoint::ToolTip, anchor, 1.0e7, 0.0, 2.0);
    let f = snap.spring_forces[0];
    assert!(f.is_finite() && f.z > 0.0 && f.length() < 100.0, "{f:?}");
    assert!(
        snap.tool_tip_velocity.length() < 1e-4,
        "settled: {:?}",
        snap.tool_tip_velocity
    );
    let x = snap.applied[snap.applied_count - 1].point;
    assert!(
        ((anchor - x) * 1.0e7 - f).length() < 1e-2 * f.length(),
        "k·stretch"
    );
}

#[test]
fn a_bad_spring_is_refused_naming_the_point() {
    let mut inputs = Inputs::default();
    let err = inputs
        .add_spring(Spring {
            point: LoadPoint::ToolTip,
            anchor_m: DVec3::new(f64::NAN, 0.0, 0.0),
            anchor_velocity_mps: DVec3::ZERO,
            stiffness_n_per_m: 1.0,
            damping_ns_per_m: 0.0,
        })
        .unwrap_err();
    assert!(
        err.to_string().contains("ToolTip") && err.to_string().contains("not finite"),
        "{err}"
    );
}
