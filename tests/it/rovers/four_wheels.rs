//! The four-wheel member of the family: a rocker each side with the differential and no bogies. Its
//! four wheel loads are statically determinate — vertical balance, two moment balances and the
//! differential's (the two rockers' moments about their pivots equal) — so the simulation's rest loads
//! must equal that closed form; its slip force must equal the quasi-static limit analysis; and it
//! can take the bundled coring scenarios' min-mass searches.

use coresim::dynamics::{Kinematics, MAX_NV, center_of_mass, forward};
use coresim::experiments::Outcome;
use coresim::experiments::min_mass::min_mass;
use coresim::experiments::slip_boundary::sweep;
use coresim::math::DVec3;
use coresim::scenario::{self, Rover};

use crate::common;

/// Solves the 4×4 system `a·x = b` (Gaussian elimination with partial pivoting).
fn solve4(mut a: [[f64; 4]; 4], mut b: [f64; 4]) -> [f64; 4] {
    for col in 0..4 {
        let p = (col..4)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap();
        a.swap(col, p);
        b.swap(col, p);
        for r in col + 1..4 {
            let f = a[r][col] / a[col][col];
            let pivot = a[col];
            for (x, p) in a[r].iter_mut().zip(pivot).skip(col) {
                *x -= f * p;
            }
            b[r] -= f * b[col];
        }
    }
    let mut x = [0.0; 4];
    for r in (0..4).rev() {
        let s: f64 = (r + 1..4).map(|c| a[r][c] * x[c]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}

#[test]
fn rest_loads_equal_the_closed_form_statics_of_a_rocker_with_a_differential() {
    let p = common::prepared("rocky8_4wheel_flat.ron");
    let model = &p.model;
    assert_eq!(model.layout.wheel_names, ["lf", "lr", "rf", "rr"]);
    assert_eq!(model.layout.joint_names[0], "differential");
    assert_eq!(
        model.tree.dofs,
        1 + 5,
        "the differential and the arm's five joints"
    );
    let state = common::run(&p, None, model.dt_s, |_| {});
    let g = model.gravity.length();
    let weight = model.weight_n();
    let mut kin = Kinematics::default();
    forward(
        &model.tree,
        &p.start.base,
        &p.start.q,
        &[0.0; MAX_NV],
        &mut kin,
    );
    let com = center_of_mass(&model.tree, &kin);
    let wheels = &state.snapshot.wheels;
    let x = |w: usize| wheels[w].point;
    // Rows: ΣN = W; ΣN·x = W·x_c; ΣN·y = W·y_c; the differential: τ_left = τ_right about +y, each
    // rocker's τ = −Σ N·(x − x_pivot) + w·(x_com − x_pivot) (its own weight w, wheels included).
    let rocker = |side: usize| 1 + side;
    let tau_weight = |side: usize| {
        let b = rocker(side);
        model.tree.bodies[b].mass_kg * g * (kin.com[b].x - kin.pose[b].position.x)
    };
    let lever = |w: usize, side: usize| -(x(w).x - kin.pose[rocker(side)].position.x);
    let a = [
        [1.0; 4],
        [x(0).x, x(1).x, x(2).x, x(3).x],
        [x(0).y, x(1).y, x(2).y, x(3).y],
        [lever(0, 0), lever(1, 0), -lever(2, 1), -lever(3, 1)],
    ];
    let b = [
        weight,
        weight * com.x,
        weight * com.y,
        tau_weight(1) - tau_weight(0),
    ];
    let closed = solve4(a, b);
    let tangential: f64 = wheels
        .iter()
        .map(|w| (w.force - w.normal * w.normal_n).length())
        .fold(0.0, f64::max);
    // The settled rover carries no friction (settling is frictionless): a few µN of rounding.
    assert!(
        tangential < 1e-4,
        "at rest, no tangential load: {tangential} N"
    );
    for (w, n) in closed.iter().enumerate() {
        let sim = wheels[w].normal_n;
        assert!(
            (sim - n).abs() < 1e-4 * n,
            "wheel {}: simulated {sim:.6} N vs closed form {n:.6} N",
            model.layout.wheel_names[w]
        );
    }
    let fz: f64 = wheels.iter().map(|w| w.force.z).sum();
    assert!(
        (fz - weight).abs() < 1e-4 * weight,
        "ΣFz {fz} N vs m·g {weight} N"
    );
    // The arm at the front left loads the front left wheel most, as on six wheels.
    let most = (0..4)
        .max_by(|&i, &j| wheels[i].normal_n.total_cmp(&wheels[j].normal_n))
        .unwrap();
    assert_eq!(model.layout.wheel_names[most], "lf");
}

#[test]
fn its_slip_force_is_the_quasi_static_limit_within_1_percent() {
    let s = common::scenario("rocky8_4wheel_flat.ron");
    let point = sweep(&s, "four wheels", &[0.5], DVec3::NEG_X, 10, 1, || {})
        .remove(0)
        .expect("the μ = 0.5 point");
    let limit = point.quasi_static_n.expect("a slip, with a limit");
    assert!(
        (point.slip_force_n - limit).abs() < 0.01 * limit,
        "simulated {:.2} N vs quasi-static {limit:.2} N",
        point.slip_force_n
    );
    // Off-centre push: the rover yaws, below μ·m·g, as Rocky 8 does.
    assert!(point.slip_force_n < point.mu_weight_n);
}

/// Min-mass of a bundled coring scenario with its rover made the four-wheel member (same mass).
fn four_wheel_min_mass(name: &str) -> (f64, Option<Outcome>) {
    let path = common::asset(name);
    let mut s = scenario::load(&path).unwrap();
    let Rover::Family(r) = &mut s.rover else {
        panic!("the bundled coring scenarios use the family")
    };
    r.wheels = 4;
    let found = min_mass(&s, name, 400.0, 0.5, || {}).expect("search");
    eprintln!(
        "four wheels, {name}: {:.2} kg, below: {:?}",
        found.mass_kg, found.failure_below
    );
    (found.mass_kg, found.failure_below)
}

#[test]
fn four_wheels_core_horizontally_by_slip_and_vertically_by_tipping() {
    let (horizontal, below) = four_wheel_min_mass("rocky8_core_horizontal_rotary.ron");
    assert_eq!(below, Some(Outcome::Slips));
    assert!(
        horizontal > 62.0,
        "155 N horizontally needs more than 62 kg: {horizontal:.1}"
    );
    let (vertical, below) = four_wheel_min_mass("rocky8_core_vertical.ron");
    assert_eq!(below, Some(Outcome::Tips));
    assert!(vertical < horizontal, "{vertical:.1} vs {horizontal:.1}");
}
