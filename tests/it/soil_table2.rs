//! The paper's Table 2 and Earth figure (section 5/7) against the model at θ = 30°.

use coresim::soil::table2::{self, PaperSlope, TABLE2};
use coresim::soil::{DEFAULT_THETA_RAD, Rover, SANDY_LOAM};

fn row(name: &str) -> table2::RowComparison {
    let r = TABLE2.iter().find(|r| r.preset.name == name).unwrap();
    table2::compare_row(r, &Rover::ROCKY8_MARS, table2::PAPER_SLOPE_DEG).unwrap()
}

#[test]
fn default_contact_angle_is_thirty_degrees() {
    assert!((DEFAULT_THETA_RAD.to_degrees() - 30.0).abs() < 1e-12);
}

#[test]
fn vk1_vk2_pf_rows_reproduced_within_1_n_at_theta_30() {
    for name in ["VK1", "VK2", "PF"] {
        let r = row(name);
        assert!(
            (r.model_flat_n - r.paper_flat_n).abs() <= 1.0,
            "{name} flat {}",
            r.model_flat_n
        );
        match r.paper_slope.unwrap() {
            PaperSlope::Slips => assert!(r.model_slope_n < 0.0, "{name} slope {}", r.model_slope_n),
            PaperSlope::Traction(n) => {
                assert!(
                    (r.model_slope_n - n).abs() <= 1.0,
                    "{name} slope {}",
                    r.model_slope_n
                )
            }
        }
        assert!(r.consistent, "{name}");
    }
}

#[test]
fn mer_row_is_inconsistent_with_stated_5_kpa_but_consistent_with_2_5_kpa() {
    let r = row("MER");
    assert!(!r.consistent);
    assert!(
        r.model_flat_n - r.paper_flat_n > 50.0,
        "model {}",
        r.model_flat_n
    );
    // No friction angle can lower the traction to the paper's: c = 5 kPa alone gives more.
    assert_eq!(r.fit_flat.friction_angle_deg, None);
    // One cohesion reproduces both the flat and the slope number: about 2.5 kPa.
    let (c_flat, c_slope) = (
        r.fit_flat.cohesion_pa.unwrap(),
        r.fit_slope.cohesion_pa.unwrap(),
    );
    assert!(
        (c_flat - 2500.0).abs() < 20.0 && (c_slope - 2500.0).abs() < 20.0,
        "{c_flat} {c_slope}"
    );
    let soil = coresim::soil::MER
        .soil()
        .unwrap()
        .with_cohesion(2500.0)
        .unwrap();
    let rover = Rover::ROCKY8_MARS;
    assert!((coresim::soil::rover_traction_n(&soil, &rover, 0.0) - 117.0).abs() <= 1.0);
    let slope = coresim::soil::rover_traction_n(&soil, &rover, 25.0_f64.to_radians());
    assert!((slope - 15.0).abs() <= 1.0, "{slope}");
}

#[test]
fn one_theta_fits_three_rows_but_not_mer() {
    for name in ["VK1", "VK2", "PF"] {
        let t = row(name).fit_flat.theta_deg.unwrap();
        assert!((t - 30.0).abs() < 0.25, "{name}: {t}");
    }
    let t = row("MER").fit_flat.theta_deg.unwrap();
    assert!((t - 30.0).abs() > 5.0, "MER θ {t}");
}

#[test]
fn earth_sandy_loam_gives_262_n() {
    let e = table2::compare_earth(&SANDY_LOAM.soil().unwrap(), &Rover::ROCKY8_MARS);
    assert!((e.model_n - 262.0).abs() <= 1.0, "{}", e.model_n);
    assert!(e.agrees);
}

#[test]
fn other_slopes_are_not_compared_with_the_paper() {
    let r = table2::compare_row(&TABLE2[1], &Rover::ROCKY8_MARS, 20.0).unwrap();
    assert_eq!(r.paper_slope, None);
    assert_eq!(r.slope_agrees, None);
    assert!(
        r.model_slope_n > 25.0,
        "less slope, more net traction than at 25°"
    );
}

#[test]
fn one_degree_away_from_30_some_reproduced_row_fails() {
    // Only θ ≈ 29.85°..30.16° keeps VK1, VK2, PF and Earth within 1 N: the table pins θ to 30°.
    for theta_deg in [29.0_f64, 31.0] {
        let wheel = coresim::soil::WheelSoil {
            contact_angle: coresim::soil::ContactAngle::Fixed {
                theta_rad: theta_deg.to_radians(),
            },
            ..coresim::soil::WheelSoil::ROCKY8
        };
        let rover = Rover {
            wheel,
            ..Rover::ROCKY8_MARS
        };
        let all_agree = TABLE2[..3].iter().all(|r| {
            let c = table2::compare_row(r, &rover, table2::PAPER_SLOPE_DEG).unwrap();
            c.consistent
        }) && table2::compare_earth(&SANDY_LOAM.soil().unwrap(), &rover).agrees;
        assert!(!all_agree, "θ = {theta_deg}° also fits every row");
    }
}
