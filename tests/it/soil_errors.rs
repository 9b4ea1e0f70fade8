//! Bad soil and wheel values are rejected with the field and value named; scenario syntax (RON).

use coresim::soil::{ContactAngle, SoilParams, SoilSpec, WheelSoil};

fn params(c: f64, phi: f64, k: f64) -> SoilParams {
    SoilParams {
        cohesion_pa: c,
        friction_angle_deg: phi,
        shear_modulus_m: k,
        bekker: None,
    }
}

fn err(p: SoilParams) -> String {
    p.compile().unwrap_err().to_string()
}

#[test]
fn friction_angle_at_or_above_90_degrees_is_rejected() {
    assert_eq!(
        err(params(0.0, 90.0, 0.025)),
        "friction_angle_deg = 90: must be in [0, 90)"
    );
    assert_eq!(
        err(params(0.0, 95.0, 0.025)),
        "friction_angle_deg = 95: must be in [0, 90)"
    );
    assert_eq!(
        err(params(0.0, -1.0, 0.025)),
        "friction_angle_deg = -1: must be in [0, 90)"
    );
}

#[test]
fn negative_cohesion_nonpositive_k_and_nan_are_rejected() {
    assert_eq!(
        err(params(-5.0, 20.0, 0.025)),
        "cohesion_pa = -5: must be finite and >= 0"
    );
    assert_eq!(
        err(params(10.0, 20.0, 0.0)),
        "shear_modulus_m = 0: must be finite and > 0"
    );
    assert_eq!(
        err(params(10.0, 20.0, -0.01)),
        "shear_modulus_m = -0.01: must be finite and > 0"
    );
    assert_eq!(
        err(params(f64::NAN, 20.0, 0.025)),
        "cohesion_pa = NaN: must be finite and >= 0"
    );
    assert_eq!(
        err(params(1.0, f64::NAN, 0.025)),
        "friction_angle_deg = NaN: must be in [0, 90)"
    );
    assert_eq!(
        err(params(1.0, 20.0, f64::INFINITY)),
        "shear_modulus_m = inf: must be finite and > 0"
    );
}

#[test]
fn unknown_preset_lists_the_valid_names() {
    let e = SoilSpec::Preset("VK3".into())
        .compile()
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "unknown soil preset `VK3`: valid presets are VK1, VK2, PF, MER, SandyLoam"
    );
}

#[test]
fn bad_bekker_moduli_and_wheels_are_rejected() {
    let mut p = params(1.0, 20.0, 0.025);
    p.bekker = Some(coresim::soil::BekkerParams {
        k_c: 1e3,
        k_phi: 1e5,
        n: 3.0,
    });
    assert_eq!(err(p), "bekker.n = 3: must be in (0, 3)");
    let soil = params(1.0, 20.0, 0.025).compile().unwrap();
    let bekker = WheelSoil {
        contact_angle: ContactAngle::Bekker,
        ..WheelSoil::ROCKY8
    };
    assert!(
        bekker
            .validate(&soil)
            .unwrap_err()
            .to_string()
            .contains("needs the soil's `bekker` moduli")
    );
    let flat = WheelSoil {
        contact_angle: ContactAngle::Fixed { theta_rad: 0.0 },
        ..WheelSoil::ROCKY8
    };
    assert_eq!(
        flat.validate(&soil).unwrap_err().to_string(),
        "theta_rad = 0: must be in (0, pi/2]"
    );
    let thin = WheelSoil {
        width_m: -0.1,
        ..WheelSoil::ROCKY8
    };
    assert_eq!(
        thin.validate(&soil).unwrap_err().to_string(),
        "width_m = -0.1: must be finite and > 0"
    );
    let deep = WheelSoil {
        contact_angle: ContactAngle::SaiSinkage {
            theta_rad: 0.5,
            sinkage_m: 0.2,
        },
        ..WheelSoil::ROCKY8
    };
    assert_eq!(
        deep.validate(&soil).unwrap_err().to_string(),
        "sinkage_m = 0.2: must be in [0, radius_m]"
    );
}

#[test]
fn scenario_ron_preset_and_custom_soil_compile_to_the_same_soil() {
    let preset: SoilSpec = ron::from_str(r#"Preset("vk2")"#).unwrap();
    let custom: SoilSpec = ron::from_str(
        "Custom(( cohesion_pa: 1100.0, friction_angle_deg: 35.0, shear_modulus_m: 0.025 ))",
    )
    .unwrap();
    let (a, b) = (preset.compile().unwrap(), custom.compile().unwrap());
    assert_eq!(a.cohesion_pa(), b.cohesion_pa());
    assert_eq!(a.friction_angle_rad(), b.friction_angle_rad());
    assert_eq!(a.shear_modulus_m(), b.shear_modulus_m());
}

#[test]
fn scenario_ron_unknown_soil_field_is_rejected() {
    let e = ron::from_str::<SoilSpec>(
        "Custom(( cohesion: 1100.0, friction_angle_deg: 35.0, shear_modulus_m: 0.025 ))",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("cohesion"), "{e}");
}

#[test]
fn scenario_ron_contact_angle_forms_parse() {
    let w: WheelSoil = ron::from_str(
        "(radius_m: 0.1, width_m: 0.123, contact_angle: SaiSinkage(theta_rad: 0.5, sinkage_m: 0.01))",
    )
    .unwrap();
    assert_eq!(
        w.contact_angle,
        ContactAngle::SaiSinkage {
            theta_rad: 0.5,
            sinkage_m: 0.01
        }
    );
    let b: ContactAngle = ron::from_str("Bekker").unwrap();
    assert_eq!(b, ContactAngle::Bekker);
    let d: WheelSoil = ron::from_str("(radius_m: 0.1, width_m: 0.123)").unwrap();
    assert_eq!(d.contact_angle, ContactAngle::default());
}
