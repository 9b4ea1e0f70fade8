//! Tool parameters: scenario-file form (RON, paper defaults, unknown fields refused) and validation
//! errors that name the field and the value.

use coresim::corer::{
    Corer, FrictionLawParams, MountParams, RotaryFrictionParams, RotaryPercussiveParams, ToolSpec,
    UltrasonicParams,
};

/// The field's full path (from the tool's variant) and the value a refusal names; every refusal of a
/// spec checked on its own names the spec as its origin.
fn field_of(err: coresim::check::FieldError) -> (String, String) {
    assert_eq!(err.file, coresim::corer::ORIGIN);
    (err.field, err.value)
}

#[test]
fn ron_names_only_what_it_changes() {
    let spec: ToolSpec = ron::from_str("RotaryPercussive((preload_n: 50.0, rpm: 800.0))").unwrap();
    let expected = RotaryPercussiveParams {
        preload_n: 50.0,
        ..Default::default()
    };
    assert_eq!(spec, ToolSpec::RotaryPercussive(expected));
    let spec: ToolSpec = ron::from_str("RotaryFriction(())").unwrap();
    assert_eq!(
        spec,
        ToolSpec::RotaryFriction(RotaryFrictionParams::default())
    );
    let spec: ToolSpec =
        ron::from_str("Ultrasonic((preload_n: 5.0, mount: Some((stiffness_n_per_m: 1e4))))")
            .unwrap();
    let ToolSpec::Ultrasonic(p) = spec else {
        panic!("ultrasonic")
    };
    assert_eq!(p.preload_n, 5.0);
    assert_eq!(p.mount.unwrap().stiffness_n_per_m, 1e4);
    // Nested: the motor of the drill.
    let spec: ToolSpec =
        ron::from_str("RotaryFriction((drill: (drive: Motor((stall_torque_nm: 12.0)))))").unwrap();
    assert!(spec.validate().is_ok());
    let spec: ToolSpec = ron::from_str("RotaryFriction((drill: (drive: ConstantSpeed)))").unwrap();
    assert!(Corer::new(&spec).is_ok());
}

#[test]
fn unknown_fields_are_refused() {
    let err = ron::from_str::<ToolSpec>("RotaryFriction((preload: 155.0))").unwrap_err();
    assert!(err.to_string().contains("preload"), "{err}");
    assert!(ron::from_str::<ToolSpec>("RotaryPercussive((impact: (amplitude: 1.0)))").is_err());
    assert!(ron::from_str::<ToolSpec>("Ultrasonic((mount: Some((mass: 1.0))))").is_err());
}

#[test]
fn a_preload_no_rover_could_react_is_refused_by_name() {
    // 1e283 N used to run and fail only at the plot ("no finite data points"), naming nothing.
    for spec in [
        ToolSpec::RotaryFriction(RotaryFrictionParams {
            preload_n: 1e283,
            ..Default::default()
        }),
        ToolSpec::Ultrasonic(UltrasonicParams {
            preload_n: 2.0e4,
            ..Default::default()
        }),
    ] {
        let e = spec.validate().unwrap_err().to_string();
        assert!(
            e.contains(".preload_n` = ")
                && (e.ends_with("must be in (0, 10000]") || e.ends_with("must be in [0, 10000]")),
            "{e}"
        );
    }
}

#[test]
fn negative_preload_is_refused_by_name() {
    let spec = ToolSpec::RotaryFriction(RotaryFrictionParams {
        preload_n: -5.0,
        ..Default::default()
    });
    let err = Corer::new(&spec).unwrap_err();
    assert_eq!(
        err.to_string(),
        "tool spec: field `RotaryFriction.preload_n` = -5: must be in (0, 10000]"
    );
    let spec = ToolSpec::Ultrasonic(UltrasonicParams {
        preload_n: -1.0,
        ..Default::default()
    });
    assert_eq!(
        field_of(spec.validate().unwrap_err()),
        ("Ultrasonic.preload_n".into(), "-1".into())
    );
}

#[test]
fn zero_frequencies_are_refused_by_name() {
    let mut p = RotaryPercussiveParams::default();
    p.impact.frequency_hz = 0.0;
    assert_eq!(
        field_of(ToolSpec::RotaryPercussive(p).validate().unwrap_err()),
        ("RotaryPercussive.impact.frequency_hz".into(), "0".into())
    );
    let spec = ToolSpec::Ultrasonic(UltrasonicParams {
        horn_frequency_hz: 0.0,
        ..Default::default()
    });
    assert_eq!(
        field_of(spec.validate().unwrap_err()),
        ("Ultrasonic.horn_frequency_hz".into(), "0".into())
    );
    let spec = ToolSpec::RotaryFriction(RotaryFrictionParams {
        rpm: 0.0,
        ..Default::default()
    });
    assert_eq!(
        field_of(spec.validate().unwrap_err()),
        ("RotaryFriction.rpm".into(), "0".into())
    );
}

#[test]
fn nan_is_refused_by_name() {
    let mut p = RotaryFrictionParams::default();
    p.drill.bit_mass_kg = f64::NAN;
    let err = ToolSpec::RotaryFriction(p).validate().unwrap_err();
    assert!(
        err.to_string()
            .contains("`RotaryFriction.drill.bit_mass_kg` = NaN"),
        "{err}"
    );
    let spec = ToolSpec::Ultrasonic(UltrasonicParams {
        free_mass_kg: f64::NAN,
        ..Default::default()
    });
    assert_eq!(
        field_of(spec.validate().unwrap_err()).0,
        "Ultrasonic.free_mass_kg"
    );
    let mount = MountParams {
        damping_n_s_per_m: f64::INFINITY,
        ..Default::default()
    };
    let p = RotaryPercussiveParams {
        mount: Some(mount),
        ..Default::default()
    };
    assert_eq!(
        field_of(ToolSpec::RotaryPercussive(p).validate().unwrap_err()).0,
        "RotaryPercussive.mount.damping_n_s_per_m"
    );
}

#[test]
fn inconsistent_values_are_refused_with_the_reason() {
    // A pulse longer than the time between pulses.
    let mut p = RotaryPercussiveParams::default();
    p.impact.frequency_hz = 10.0; // a 50 ms pulse every 25 ms
    let err = ToolSpec::RotaryPercussive(p).validate().unwrap_err();
    assert!(
        err.to_string().contains("impact.frequency_hz")
            && err.to_string().contains("between impacts"),
        "{err}"
    );
    // A sub-step too long for the horn.
    let spec = ToolSpec::Ultrasonic(UltrasonicParams {
        max_substep_s: 1e-5,
        ..Default::default()
    });
    assert_eq!(
        field_of(spec.validate().unwrap_err()).0,
        "Ultrasonic.max_substep_s"
    );
    // Restitution above one would make energy.
    let spec = ToolSpec::Ultrasonic(UltrasonicParams {
        stem_restitution: 1.5,
        ..Default::default()
    });
    assert!(
        spec.validate()
            .unwrap_err()
            .to_string()
            .contains("`Ultrasonic.stem_restitution` = 1.5: must be in [0, 1]")
    );
    // A rated torque at or above stall.
    let spec: ToolSpec = ron::from_str(
        "RotaryFriction((drill: (drive: Motor((stall_torque_nm: 2.0, rated_torque_nm: 2.0)))))",
    )
    .unwrap();
    assert_eq!(
        field_of(spec.validate().unwrap_err()).0,
        "RotaryFriction.drill.drive.rated_torque_nm"
    );
    // A sub-step too long for the drill's springs.
    let mut p = RotaryFrictionParams::default();
    p.drill.max_substep_s = 1e-2;
    assert_eq!(
        field_of(ToolSpec::RotaryFriction(p).validate().unwrap_err()).0,
        "RotaryFriction.drill.max_substep_s"
    );
}

#[test]
fn bundled_honeybee_spec_is_the_rotary_friction_defaults_written_out() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/tools/honeybee.ron");
    let spec = coresim::scenario::load_tool(&path).unwrap();
    assert_eq!(
        spec,
        ToolSpec::RotaryFriction(RotaryFrictionParams::default())
    );
}

#[test]
fn friction_law_is_chosen_in_the_spec_and_its_ratio_checked() {
    let spec = coresim::scenario::parse_tool(
        "RotaryPercussive((drill: (friction_law: Coulomb(kinetic_ratio: 0.6))))",
        "inline",
    )
    .unwrap();
    let ToolSpec::RotaryPercussive(p) = &spec else {
        panic!("percussive")
    };
    assert_eq!(
        p.drill.friction_law,
        FrictionLawParams::Coulomb { kinetic_ratio: 0.6 }
    );
    assert_eq!(
        RotaryFrictionParams::default().drill.friction_law,
        FrictionLawParams::Batako
    );
    for bad in [0.0, -0.1, 1.01, f64::NAN] {
        let mut p = RotaryFrictionParams::default();
        p.drill.friction_law = FrictionLawParams::Coulomb { kinetic_ratio: bad };
        let (field, value) = field_of(ToolSpec::RotaryFriction(p).validate().unwrap_err());
        assert_eq!(field, "RotaryFriction.drill.friction_law.kinetic_ratio");
        assert_eq!(value, coresim::number::shown(bad));
    }
    // The ratio is required: a Coulomb law without one is refused, by name.
    let err = coresim::scenario::parse_tool(
        "RotaryFriction((drill: (friction_law: Coulomb())))",
        "inline",
    )
    .unwrap_err();
    assert!(err.to_string().contains("kinetic_ratio"), "{err}");
}

#[test]
fn a_spec_file_holds_what_a_scenario_tool_field_holds() {
    let tool = "RotaryPercussive((preload_n: 50.0, drill: (friction_law: Coulomb(kinetic_ratio: 0.7), \
                bit_radius_m: 0.02), mount: Some(())))";
    let from_file = coresim::scenario::parse_tool(tool, "inline").unwrap();
    let scenario =
        coresim::scenario::parse(&format!("Scenario(tool: Some({tool}))"), "inline").unwrap();
    assert_eq!(scenario.tool, Some(from_file));
}
