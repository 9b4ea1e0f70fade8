//! The physics core against force balances, a hand moment balance and the quasi-static slip limit.

use crate::common;

use coresim::math::DVec3;
use coresim::runtime::Prepared;
use coresim::sim::State;

fn settled(p: &Prepared, seconds: f64) -> State {
    common::run(p, None, seconds, |_| {})
}

#[test]
fn at_rest_on_flat_ground_vertical_grfs_sum_to_weight() {
    let p = common::prepared("rocky8_flat.ron");
    let (model, state) = (&p.model, settled(&p, 2.0));
    let sum: DVec3 = state.snapshot.wheels.iter().map(|w| w.force).sum();
    let weight = model.weight_n();
    assert!(
        (model.mass_kg() - 62.0).abs() < 1e-9,
        "Rocky 8 is 62 kg with arm and mast"
    );
    let err = (sum.z - weight).abs() / weight;
    assert!(
        err < 0.005,
        "ΣFz = {:.3} N vs m·g = {weight:.3} N ({:.3} %)",
        sum.z,
        100.0 * err
    );
    assert!(
        sum.truncate().length() < 0.005 * weight,
        "horizontal GRF sum {:?} N at rest",
        sum
    );
}

#[test]
fn on_the_25_degree_slope_normals_sum_to_weight_times_cos_and_friction_holds_the_rest() {
    let p = common::prepared("rocky8_slope25.ron");
    let (model, state) = (&p.model, settled(&p, 3.0));
    let weight = model.weight_n();
    let slope = 25f64.to_radians();
    let normal: f64 = state.snapshot.wheels.iter().map(|w| w.normal_n).sum();
    let err = (normal - weight * slope.cos()).abs() / (weight * slope.cos());
    assert!(
        err < 0.005,
        "ΣN = {normal:.3} N vs m·g·cos25° = {:.3} N ({:.3} %)",
        weight * slope.cos(),
        100.0 * err
    );
    let sum: DVec3 = state.snapshot.wheels.iter().map(|w| w.force).sum();
    let uphill = -sum.dot(model.terrain.downhill);
    let err = (uphill - weight * slope.sin()).abs() / (weight * slope.sin());
    assert!(
        err < 0.005,
        "friction uphill {uphill:.3} N vs m·g·sin25° = {:.3} N",
        weight * slope.sin()
    );
    assert!(
        state.events.slip.is_none(),
        "μ = 0.6 > tan 25° = 0.466: the braked rover must hold"
    );
}

/// Static loads of a rocker-bogie with a differential, every mass lumped at the total centre of mass
/// `(xc, yc)` (rover frame, m): bogies split their load equally (pivot midway); the differential gives
/// both rockers the same moment, so front − middle is the same on both sides; pitch and roll balance
/// fix the rest. Returns loads in lf, lm, lr, rf, rm, rr order, N.
fn hand_moment_balance(weight: f64, xc: f64, yc: f64, spacing: f64, track_half: f64) -> [f64; 6] {
    let d = weight * xc / (2.0 * spacing); // N_front − N_middle on each side
    let left = 0.5 * weight * (1.0 + yc / track_half);
    let right = weight - left;
    let side = |total: f64| {
        let mid = (total - d) / 3.0;
        [mid + d, mid, mid]
    };
    let (l, r) = (side(left), side(right));
    [l[0], l[1], l[2], r[0], r[1], r[2]]
}

/// Total centre of mass in the rover frame at the start, m.
fn rover_frame_com(p: &Prepared) -> DVec3 {
    let model = &p.model;
    let mut kin = coresim::dynamics::Kinematics::default();
    coresim::dynamics::forward(
        &model.tree,
        &p.start.base,
        &p.start.q,
        &[0.0; coresim::dynamics::MAX_NV],
        &mut kin,
    );
    let com = coresim::dynamics::center_of_mass(&model.tree, &kin);
    p.start.base.rotation.inverse() * com
}

#[test]
fn extending_the_arm_front_left_loads_the_front_left_wheel_as_a_moment_balance_predicts() {
    let p = common::prepared("rocky8_flat.ron");
    let (model, state) = (&p.model, settled(&p, 2.0));
    let loads = state
        .snapshot
        .wheels
        .iter()
        .map(|w| w.normal_n)
        .collect::<Vec<_>>();
    // Centre of mass relative to the rocker pivots (x = 0 at the pivots; y = 0 on the centre line).
    let com = rover_frame_com(&p);
    let hand = hand_moment_balance(model.weight_n(), com.x, com.y, 0.38, 0.33);
    assert!(
        com.x > 0.0 && com.y > 0.0,
        "the extended arm moves the centre of mass front-left: {com:?}"
    );
    eprintln!("loads: sim {loads:.2?} N, hand {hand:.2?} N, com {com:.4?} m");
    let max = loads.iter().cloned().fold(f64::MIN, f64::max);
    assert_eq!(loads[0], max, "front left carries the most: {loads:?}");
    for (i, (sim, hand)) in loads.iter().zip(hand).enumerate() {
        // The lumped balance ignores where the wheel, rocker and bogie masses sit: allow 0.5 % of m·g.
        assert!(
            (sim - hand).abs() < 0.005 * model.weight_n(),
            "wheel {i}: sim {sim:.2} N, hand {hand:.2} N"
        );
    }
    // Against the arm stowed over the chassis centre, the shift is toward the front left.
    let mut stowed = common::scenario("rocky8_flat.ron");
    stowed.arm.joint_targets_deg[0] = 180.0; // yaw the arm back over the chassis
    let stowed = common::prepared_from(&stowed, "stowed");
    let stowed_loads = settled(&stowed, 2.0)
        .snapshot
        .wheels
        .iter()
        .map(|w| w.normal_n)
        .collect::<Vec<_>>();
    assert!(
        loads[0] - stowed_loads[0] > 5.0,
        "lf: extended {:.2} N vs stowed {:.2} N",
        loads[0],
        stowed_loads[0]
    );
    assert!(
        loads[5] < stowed_loads[5],
        "rr unloads: extended {:.2} N vs stowed {:.2} N",
        loads[5],
        stowed_loads[5]
    );
}

/// The pure-Coulomb (μ_s = μ_d = 0.5) slip force of a horizontal push backward at the tool tip, from the
/// quasi-static limit (`statics::planar_slip_limit`) over the wheel loads the simulation carries under a
/// push of `below_n`.
fn quasi_static_limit(p: &Prepared, below_n: f64) -> f64 {
    coresim::experiments::slip_boundary::quasi_static_limit(p, DVec3::NEG_X, below_n)
        .expect("holds")
}

#[test]
fn the_slip_force_matches_the_quasi_static_limit_and_is_below_mu_m_g() {
    // Exactly the sweep's point at μ = 0.5 (`coresim sweep`'s defaults: 10 halvings of [0, 1.5·μ·m·g]
    // over pushes ramped in over 2 s and held 2.5 s), so the README quotes one figure for this case.
    let s = common::scenario("rocky8_flat.ron");
    let point = coresim::experiments::slip_boundary::point(&s, "flat", 0.5, DVec3::NEG_X, 10)
        .expect("slips");
    let (sim, limit, mu_m_g) = (
        point.slip_force_n,
        point.quasi_static_n.expect("a slip, not a tip"),
        point.mu_weight_n,
    );
    // The push is off-centre (arm at the front left): the rover fails by yawing, below μ·m·g.
    assert!(
        limit < 0.97 * mu_m_g,
        "limit {limit:.2} N vs μ·m·g {mu_m_g:.2} N"
    );
    let err = (sim - limit).abs() / limit;
    eprintln!(
        "slip force: sim {sim:.2} ± {:.2} N, quasi-static {limit:.2} N ({:+.2} %), μ·m·g {mu_m_g:.2} N",
        point.resolution_n,
        100.0 * (sim - limit) / limit
    );
    assert!(
        err < 0.03,
        "simulated slip force {sim:.2} N vs quasi-static {limit:.2} N ({:.2} %)",
        100.0 * err
    );
}

#[test]
fn below_the_slip_force_the_braked_rover_does_not_creep_and_above_it_slips() {
    let p = common::prepared("rocky8_flat.ron");
    let limit = quasi_static_limit(&p, 0.85 * p.model.friction.static_mu * p.model.weight_n());
    // 90 %: the push is fully on from t = 2.5 s; creep is measured from t = 3 s to t = 13 s.
    let mut at_3s = DVec3::ZERO;
    let state = common::run(
        &p,
        Some(common::tool_push(DVec3::new(-0.9 * limit, 0.0, 0.0))),
        13.0,
        |s| {
            if s.tick == 3000 {
                at_3s = s.base.position;
            }
        },
    );
    let creep = (state.base.position - at_3s).length();
    eprintln!(
        "creep at 90 %: {:.3e} m over 10 s; elastic offset {:.3} mm",
        creep,
        1e3 * (state.base.position - p.start.base.position).length()
    );
    assert!(
        creep < 1e-4,
        "creep {:.4} mm over 10 s at 90 % of the slip force",
        creep * 1e3
    );
    assert!(state.events.slip.is_none());
    // 110 %: it slips.
    let state = common::run(
        &p,
        Some(common::tool_push(DVec3::new(-1.1 * limit, 0.0, 0.0))),
        5.0,
        |_| {},
    );
    assert!(
        state.events.slip.is_some(),
        "110 % of the slip force must slip"
    );
}

#[test]
fn the_shoulder_holds_the_extended_arm_against_its_weight() {
    let p = common::prepared("rocky8_flat.ron");
    let (model, state) = (&p.model, settled(&p, 2.0));
    // Hand moment balance about the shoulder pitch axis: every link beyond it, and the tool, at its
    // horizontal distance (all horizontal at zero joint angles).
    let spec = coresim::scenario::ArmSpec::default();
    let (mut x, mut moment) = (0.0, 0.0);
    for link in &spec.links[1..] {
        moment += link.mass_kg * (x + 0.5 * link.length_m);
        x += link.length_m;
    }
    moment += spec.tool.mass_kg * (x + 0.5 * spec.tool.length_m);
    moment *= model.gravity.length();
    let shoulder = state.snapshot.joint_torques[1];
    // Positive pitch tips the arm down, so holding it up takes a negative torque.
    assert!(
        (shoulder + moment).abs() < 0.005 * moment,
        "shoulder {shoulder:.4} N·m vs weight moment {moment:.4} N·m"
    );
    // The yaw and roll axes carry no gravity moment with the arm straight and level.
    assert!(
        state.snapshot.joint_torques[0].abs() < 0.01
            && state.snapshot.joint_torques[4].abs() < 0.01
    );
}
