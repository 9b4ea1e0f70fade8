//! The slip boundary sweep (paper Fig. 10): slip force against friction, simulated vs quasi-static.

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

use coresim::experiments::slip_boundary::{Failure, sweep};
use coresim::math::DVec3;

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
