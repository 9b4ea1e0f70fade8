//! Limits and closed forms of the paper's wheel traction law (section 5) and its extensions.

use coresim::soil::{
    ContactAngle, Rover, Soil, SoilParams, WheelSoil, critical_slope_rad, rover_traction_n,
    traction_n,
};

fn soil(c: f64, phi_deg: f64, k: f64) -> Soil {
    SoilParams {
        cohesion_pa: c,
        friction_angle_deg: phi_deg,
        shear_modulus_m: k,
        bekker: None,
    }
    .compile()
    .unwrap()
}

fn fixed(theta_deg: f64) -> WheelSoil {
    WheelSoil {
        contact_angle: ContactAngle::Fixed {
            theta_rad: theta_deg.to_radians(),
        },
        ..WheelSoil::ROCKY8
    }
}

#[test]
fn cohesionless_traction_is_w_tan_phi_times_mobilisation() {
    for (phi, theta, w) in [(20.0, 30.0, 38.16), (35.0, 10.0, 5.0), (29.0, 60.0, 101.4)] {
        let s = soil(0.0, phi, 0.025);
        let wheel = fixed(theta);
        let th = f64::to_radians(theta);
        let expected = w * f64::to_radians(phi).tan() * (1.0 - (-0.1 * th / (2.0 * 0.025)).exp());
        let got = traction_n(&s, &wheel, w);
        assert!(
            (got - expected).abs() <= 1e-12 * expected,
            "{got} vs {expected}"
        );
    }
}

#[test]
fn traction_grows_with_load_cohesion_and_friction_angle() {
    let wheel = WheelSoil::ROCKY8;
    let increasing = |v: &[f64]| v.windows(2).all(|p| p[1] > p[0]);
    let by_load: Vec<f64> = (1..20)
        .map(|i| traction_n(&soil(1100.0, 35.0, 0.025), &wheel, 5.0 * f64::from(i)))
        .collect();
    let by_c: Vec<f64> = (0..20)
        .map(|i| traction_n(&soil(250.0 * f64::from(i), 35.0, 0.025), &wheel, 38.0))
        .collect();
    let by_phi: Vec<f64> = (0..20)
        .map(|i| traction_n(&soil(1100.0, 4.0 * f64::from(i), 0.025), &wheel, 38.0))
        .collect();
    assert!(increasing(&by_load), "{by_load:?}");
    assert!(increasing(&by_c), "{by_c:?}");
    assert!(increasing(&by_phi), "{by_phi:?}");
}

#[test]
fn unloaded_wheel_has_no_traction() {
    let s = soil(5000.0, 20.0, 0.025);
    for w in [0.0, -10.0, f64::NAN] {
        assert_eq!(traction_n(&s, &WheelSoil::ROCKY8, w), 0.0);
    }
}

#[test]
fn critical_slope_of_cohesionless_fully_mobilised_soil_is_phi() {
    // k = 1 µm: r·θ/(2k) ≈ 26 000, so 1 − exp(−r·θ/(2k)) = 1 (full mobilisation).
    for phi in [15.0_f64, 20.0, 35.0, 45.0] {
        let s = soil(0.0, phi, 1e-6);
        let slope = critical_slope_rad(&s, &Rover::ROCKY8_MARS).unwrap();
        assert!(
            (slope - phi.to_radians()).abs() < 1e-9,
            "phi {phi}: {}",
            slope.to_degrees()
        );
    }
}

#[test]
fn critical_slope_is_where_net_traction_vanishes_and_cohesion_raises_it() {
    let rover = Rover::ROCKY8_MARS;
    let mut last = 0.0;
    for c in [0.0, 1000.0, 2000.0, 4000.0] {
        let s = soil(c, 30.0, 0.025);
        let slope = critical_slope_rad(&s, &rover).unwrap();
        assert!(rover_traction_n(&s, &rover, slope).abs() < 1e-9);
        assert!(slope > last, "c = {c}: {slope} !> {last}");
        last = slope;
    }
    // A frictionless, cohesionless soil holds nothing, even on flat ground.
    assert_eq!(
        critical_slope_rad(&soil(0.0, 0.0, 0.025), &rover),
        Some(0.0)
    );
}

#[test]
fn bekker_sinkage_satisfies_the_rigid_wheel_load_equation() {
    // W = (3 − n)/3 · (k_c + b·k_φ) · √D · z^((2n+1)/2) (Bekker; Wong ch. 2), inverted by the model.
    let sandy = coresim::soil::SANDY_LOAM.soil().unwrap();
    let wheel = WheelSoil {
        contact_angle: ContactAngle::Bekker,
        ..WheelSoil::ROCKY8
    };
    let bk = *sandy.bekker().unwrap();
    for w in [10.0, 38.16, 101.4, 400.0] {
        let z = wheel.bekker_sinkage_m(&sandy, w);
        let back = (3.0 - bk.n) / 3.0
            * (bk.k_c + 0.123 * bk.k_phi)
            * 0.2_f64.sqrt()
            * z.powf((2.0 * bk.n + 1.0) / 2.0);
        assert!((back - w).abs() < 1e-9 * w, "W {w}: z {z} gives {back}");
        let c = wheel.contact(&sandy, w);
        assert!((c.theta_rad - (1.0 - z / 0.1).acos()).abs() < 1e-15);
    }
    // Heavier load → deeper sinkage → larger contact angle → more traction.
    let (c1, c2) = (wheel.contact(&sandy, 50.0), wheel.contact(&sandy, 100.0));
    assert!(c2.theta_rad > c1.theta_rad, "{c1:?} {c2:?}");
    assert!(traction_n(&sandy, &wheel, 100.0) > traction_n(&sandy, &wheel, 50.0));
}

#[test]
fn bekker_sinkage_is_capped_at_the_wheel_radius() {
    let sandy = coresim::soil::SANDY_LOAM.soil().unwrap();
    let wheel = WheelSoil {
        contact_angle: ContactAngle::Bekker,
        ..WheelSoil::ROCKY8
    };
    let z = wheel.bekker_sinkage_m(&sandy, 1e9);
    assert_eq!(z, 0.1);
    assert!((wheel.contact(&sandy, 1e9).theta_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
}

#[test]
fn sai_sinkage_grows_area_and_matches_paper_without_sinkage() {
    let s = soil(1100.0, 35.0, 0.025);
    let th = 30.0_f64.to_radians();
    let sai = |z: f64| WheelSoil {
        contact_angle: ContactAngle::SaiSinkage {
            theta_rad: th,
            sinkage_m: z,
        },
        ..WheelSoil::ROCKY8
    };
    assert_eq!(
        traction_n(&s, &sai(0.0), 38.0),
        traction_n(&s, &fixed(30.0), 38.0)
    );
    let c = sai(0.01).contact(&s, 38.0);
    assert!((c.area_m2 - 0.123 * (0.1 * th + 0.02)).abs() < 1e-15);
    assert!(traction_n(&s, &sai(0.02), 38.0) > traction_n(&s, &sai(0.01), 38.0));
}

#[test]
fn slope_traction_is_traction_under_cos_load_minus_sin_weight() {
    let s = soil(1100.0, 35.0, 0.025);
    let rover = Rover::ROCKY8_MARS;
    let a = 25.0_f64.to_radians();
    let w = 62.0 * 3.693;
    let expected = 6.0 * traction_n(&s, &rover.wheel, w * a.cos() / 6.0) - w * a.sin();
    assert_eq!(rover_traction_n(&s, &rover, a), expected);
}
