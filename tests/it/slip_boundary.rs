//! The slip boundary sweep (paper Fig. 10): slip force against friction, simulated vs quasi-static.

use crate::common;

use std::sync::atomic::{AtomicUsize, Ordering};

use coresim::experiments::slip_boundary::{self, Failure, point, pushed, sweep, with_friction};
use coresim::experiments::{Outcome, REST_DRIFT_MPS, run_for};
use coresim::math::DVec3;
use coresim::runtime::{ProgramSource, prepare};

#[test]
fn the_simulated_boundary_follows_the_quasi_static_limit_and_rises_with_friction() {
    let s = common::scenario("rocky8_flat.ron");
    let done = AtomicUsize::new(0);
    let points: Vec<_> = sweep(&s, "flat", &[0.3, 0.5, 0.7], DVec3::NEG_X, 8, 2, || {
        done.fetch_add(1, Ordering::Relaxed);
    })
    .into_iter()
    .map(|p| p.expect("point"))
    .collect();
    assert_eq!(
        done.load(Ordering::Relaxed),
        3,
        "progress reported once per point"
    );
    for p in &points {
        assert_eq!(p.failure, Failure::Slip, "μ = {}", p.mu);
        let qs = p
            .quasi_static_n
            .expect("a slip point has a quasi-static limit");
        let err = (p.slip_force_n - qs).abs() / qs;
        assert!(
            err < 0.03,
            "μ = {}: sim {:.2} N vs quasi-static {:.2} N",
            p.mu,
            p.slip_force_n,
            qs
        );
        // Off-centre: below μ·m·g.
        assert!(
            p.slip_force_n < p.mu_weight_n,
            "μ = {}: {:.2} N ≥ μ·m·g {:.2} N",
            p.mu,
            p.slip_force_n,
            p.mu_weight_n
        );
    }
    assert!(
        points
            .windows(2)
            .all(|w| w[1].slip_force_n > w[0].slip_force_n),
        "the boundary rises with μ: {points:?}"
    );
    // Results come back in the order asked, whatever thread computed them.
    assert_eq!(
        points.iter().map(|p| p.mu).collect::<Vec<_>>(),
        vec![0.3, 0.5, 0.7]
    );
}

#[test]
fn coresim_sweep_writes_the_table_csv_and_plot() {
    let dir = common::scratch("cli_sweep");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args([
            "sweep",
            common::asset("rocky8_flat.ron").to_str().unwrap(),
            "--mu",
            "0.4,0.6",
            "--iterations",
            "5",
        ])
        .args(["--out", dir.to_str().unwrap()])
        .output()
        .expect("coresim runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("0.40") && stdout.contains("0.60") && stdout.contains("quasi-static"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(dir.join("slip_boundary.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");
    assert!(dir.join("slip_boundary.png").exists() && dir.join("slip_boundary.json").exists());
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_coresim"))
        .args(["sweep", "--mu", "0.4,x"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&bad.stderr).contains("\"x\" is not a number"));
}

#[test]
fn a_soft_grip_that_creeps_past_the_rigid_limit_does_not_hold() {
    // Issue 20, item 7: with a tenth of the default grip the wheels alternate between stick and slide
    // and the rover creeps, each slide short of the 5 mm slip threshold; a held force must also leave
    // the rover at rest, so the sweep finds the limit analysis's answer, not 111.1 N.
    let mut s = common::scenario("rocky8_flat.ron");
    s.friction.grip_n_per_m = 2.0e4;
    let p = point(&s, "soft grip", 0.5, DVec3::NEG_X, 10).expect("point");
    assert_eq!(p.failure, Failure::Slip);
    let qs = p
        .quasi_static_n
        .expect("a slip point has a quasi-static limit");
    // The limit analysis over the soft run's own loads, and the default grip's 105.77 N.
    for limit in [qs, 105.77] {
        assert!(
            (p.slip_force_n - limit).abs() < 0.01 * limit,
            "soft grip holds {:.2} N; limit analysis {limit:.2} N",
            p.slip_force_n
        );
    }
    eprintln!("soft grip: holds {p:?}");
    // 110 N: no wheel slides 5 mm within the push's 5 s (the events alone would say it holds), but the
    // rover is still moving; watched until it rests or stops slowing, it does not hold.
    let prepared = prepare(&with_friction(&s, 0.5), "soft grip").unwrap();
    let push = || vec![Box::new(ProgramSource(slip_boundary::push(DVec3::NEG_X, 110.0))) as _];
    assert_eq!(run_for(&prepared, push(), 5000).unwrap().0, Outcome::Holds);
    let (watched, _) = pushed(&prepared, DVec3::NEG_X, 110.0).unwrap();
    assert!(
        match watched {
            Outcome::Slips => true,
            Outcome::Creeps(v) => v > 10.0 * REST_DRIFT_MPS,
            _ => false,
        },
        "110 N on the soft grip: {watched:?}"
    );
}

#[test]
fn at_the_default_grip_a_held_push_is_at_rest_when_the_hold_ends() {
    // The rest check costs the rigid contacts nothing: 0.2 N under the slip force the drift over the
    // hold's last second is far under the bound, so the run is not extended.
    let s = common::scenario("rocky8_flat.ron");
    let p = prepare(&with_friction(&s, 0.5), "flat").unwrap();
    let (outcome, state) = pushed(&p, DVec3::NEG_X, 105.4).unwrap();
    assert_eq!(outcome, Outcome::Holds);
    assert_eq!(
        state.tick - p.start.tick,
        5000,
        "the 5 s push, not extended"
    );
    assert!(
        state.snapshot.chassis_velocity.length() < 1e-3 * REST_DRIFT_MPS,
        "chassis at {:e} m/s",
        state.snapshot.chassis_velocity.length()
    );
}
