use super::*;
use crate::input::device::BUTTON_ENGAGED;
use crate::input::program::LoadPoint;

const LIMITS: DeviceLimits = DeviceLimits {
    max_force_n: 12.0,
    max_stiffness_n_per_m: 14_500.0,
    max_damping_ns_per_m: 20.0,
};

fn params() -> CouplingParams {
    CouplingParams {
        mapping: Mapping {
            scale: 5.0,
            offset_m: DVec3::new(1.0, 0.0, 0.5),
            rotation: DQuat::from_rotation_z(0.7),
        },
        stiffness_n_per_m: 2000.0,
        damping_ns_per_m: 20.0,
        force_scale: 0.1,
        homing_s: 0.5,
        guidance: None,
        guidance_stiffness_n_per_m: 0.0,
    }
}

fn engaged(position_m: DVec3) -> DeviceState {
    DeviceState {
        position_m,
        velocity_mps: DVec3::ZERO,
        buttons: BUTTON_ENGAGED,
    }
}

/// Engages at the origin with the point at `point`, runs homing to its end, and returns the
/// coupling.
fn homed(params: CouplingParams, point: DVec3) -> VirtualCoupling {
    let mut c = VirtualCoupling::new(params, LIMITS).expect("within the device's limits");
    let mut t = 0.0;
    while !c.active() {
        c.update(t, &engaged(DVec3::ZERO), point);
        t += 1e-3;
        assert!(t < 1.0, "homing ends");
    }
    c
}

#[test]
fn the_device_feels_minus_the_rover_force_times_the_scale_within_its_limit() {
    let p = params();
    let point = DVec3::new(1.4, 0.2, 0.5);
    let mut c = homed(p, point);
    let mut saturated = 0;
    // A deterministic spread of handle positions up to 4 cm: rover forces from 0 to ~400 N.
    for i in 0..400 {
        let a = i as f64 * 0.37;
        let handle =
            DVec3::new(a.sin(), (1.3 * a).cos(), (0.7 * a).sin()) * (0.04 * i as f64 / 400.0);
        let terms = c.update(1.0, &engaged(handle), point);
        let rover = terms.force(point, DVec3::ZERO);
        let fb = c.feedback(rover);
        let wanted = p.mapping.rotation.inverse() * rover * -p.force_scale;
        assert!(
            fb.force_n.length() <= LIMITS.max_force_n * (1.0 + 1e-12),
            "{fb:?}"
        );
        if wanted.length() <= LIMITS.max_force_n {
            assert!(!fb.saturated);
            assert!(
                (fb.force_n - wanted).length() < 1e-12,
                "{fb:?} vs {wanted:?}"
            );
        } else {
            saturated += 1;
            assert!(fb.saturated);
            assert!(
                fb.force_n.normalize().dot(wanted.normalize()) > 1.0 - 1e-12,
                "direction kept"
            );
        }
        // The rover force is the spring on the mapped handle motion: k · scale · R·δ.
        let expected = p.mapping.rotation * handle * (p.mapping.scale * p.stiffness_n_per_m);
        assert!(
            (rover - expected).length() < 1e-9,
            "{rover:?} vs {expected:?}"
        );
    }
    assert!(
        saturated > 50 && saturated < 350,
        "both regimes covered: {saturated} saturated"
    );
}

#[test]
fn homing_eases_the_proxy_onto_the_point_before_any_force() {
    let p = params();
    let mut c = VirtualCoupling::new(p, LIMITS).unwrap();
    let point = DVec3::new(1.3, -0.4, 0.2); // 0.5 m from where the handle maps: no slam
    let handle_world = p.mapping.point(DVec3::ZERO);
    let released = c.update(0.0, &DeviceState::default(), point);
    assert_eq!(released.stiffness_n_per_m, 0.0, "released: no coupling");
    let mut last_gap = f64::INFINITY;
    let mut t = 0.1;
    while t < 0.1 + p.homing_s - 1e-9 {
        let terms = c.update(t, &engaged(DVec3::ZERO), point);
        assert!(c.homing());
        assert_eq!(
            terms.force(point, DVec3::ZERO),
            DVec3::ZERO,
            "no force while homing, t = {t}"
        );
        assert_eq!(
            c.feedback(terms.force(point, DVec3::ZERO)).force_n,
            DVec3::ZERO
        );
        let gap = (terms.anchor_m - point).length();
        assert!(
            gap < last_gap || gap == 0.0,
            "the proxy closes in: {gap} after {last_gap}"
        );
        last_gap = gap;
        t += 1e-3;
    }
    assert!((handle_world - point).length() > 0.4);
    let terms = c.update(0.1 + p.homing_s, &engaged(DVec3::ZERO), point);
    assert!(c.active(), "homed after homing_s");
    assert!(
        (terms.anchor_m - point).length() < 1e-12,
        "the proxy sits on the point"
    );
    assert_eq!(terms.stiffness_n_per_m, p.stiffness_n_per_m);
    // From here force builds from zero with the handle's motion: 1 mm of handle is k·scale·1 mm.
    let terms = c.update(0.7, &engaged(DVec3::new(0.001, 0.0, 0.0)), point);
    let f = terms.force(point, DVec3::ZERO).length();
    assert!(
        (f - p.stiffness_n_per_m * p.mapping.scale * 0.001).abs() < 1e-9,
        "{f} N"
    );
    // Releasing the button drops the coupling at once.
    let released = c.update(0.8, &DeviceState::default(), point);
    assert_eq!(released.stiffness_n_per_m, 0.0);
    assert!(!c.active());
}

#[test]
fn a_guidance_plane_removes_the_normal_component() {
    let point = DVec3::new(1.4, 0.2, 0.5);
    let normal = DVec3::new(0.0, 0.0, 2.0);
    let mut p = params();
    p.guidance = Some(Guidance::Plane {
        point_m: point,
        normal,
    });
    p.guidance_stiffness_n_per_m = 1000.0;
    let mut c = homed(p, point);
    // The handle moves 1 cm in device x and 2 cm in device z (world z: the plane's normal).
    let handle = DVec3::new(0.01, 0.0, 0.02);
    let mut device = engaged(handle);
    device.velocity_mps = DVec3::new(0.0, 0.0, 0.3);
    let terms = c.update(1.0, &device, point);
    let rover = terms.force(point, DVec3::ZERO);
    assert!(
        rover.z.abs() < 1e-12,
        "no force across the plane: {rover:?}"
    );
    let in_plane = p.mapping.rotation * DVec3::new(0.01, 0.0, 0.0) * p.mapping.scale;
    let expected = in_plane * p.stiffness_n_per_m;
    assert!(
        (rover - expected).length() < 1e-9,
        "{rover:?} vs {expected:?}"
    );
    // The device feels the fixture: 2 cm off it at 1000 N/m pulls back 20 N, clipped to 12 N, along
    // −z.
    let fb = c.feedback(DVec3::ZERO);
    assert!(
        fb.saturated && (fb.force_n - DVec3::new(0.0, 0.0, -12.0)).length() < 1e-9,
        "{fb:?}"
    );
    // A point that leaves the plane is pulled back onto it.
    let off = terms.force(point + DVec3::new(0.0, 0.0, 0.01), DVec3::ZERO);
    assert!(off.z < 0.0);
}

#[test]
fn a_line_fixture_keeps_only_the_component_along_it() {
    let point = DVec3::new(1.4, 0.2, 0.5);
    let axis = DVec3::new(1.0, 1.0, 0.0);
    // Set on engage, as the wiring does for the tool axis.
    let mut c = homed(params(), point);
    let zero = Guidance::Line {
        point_m: point,
        direction: DVec3::ZERO,
    };
    assert!(
        c.set_guidance(Some(zero)).is_err(),
        "a zero direction is refused"
    );
    c.set_guidance(Some(Guidance::Line {
        point_m: point,
        direction: axis,
    }))
    .unwrap();
    let terms = c.update(1.0, &engaged(DVec3::new(0.01, -0.02, 0.005)), point);
    let rover = terms.force(point, DVec3::ZERO);
    assert!(
        rover.cross(axis).length() < 1e-9,
        "along the axis only: {rover:?}"
    );
}

#[test]
fn the_link_gain_scales_the_coupling_and_zero_turns_it_off() {
    let point = DVec3::new(1.4, 0.2, 0.5);
    let mut c = homed(params(), point);
    let handle = engaged(DVec3::new(0.01, 0.0, 0.0));
    let full = c.update(1.0, &handle, point).force(point, DVec3::ZERO);
    c.set_gain(0.25);
    let quarter = c.update(1.001, &handle, point).force(point, DVec3::ZERO);
    assert!((quarter - full * 0.25).length() < 1e-12);
    c.set_gain(0.0);
    assert_eq!(c.update(1.002, &handle, point).stiffness_n_per_m, 0.0);
    assert!(!c.active());
}

#[test]
fn gains_beyond_the_device_are_refused_with_a_clear_error() {
    let mut p = params();
    // 2000 N/m × 5 × 0.1 = 1000 N/m at the device: fine. 30 000 N/m gives 15 000 N/m: refused.
    p.stiffness_n_per_m = 30_000.0;
    let e = VirtualCoupling::new(p, LIMITS).unwrap_err().to_string();
    assert_eq!(
        e,
        "coupling: field `stiffness_n_per_m` = 30000: × workspace scale 5 × force scale 0.1 = 15000 N/m at the \
         device, above its max stiffness 14500 N/m; lower the stiffness, the scale or the force scale"
    );
    p.stiffness_n_per_m = 29_000.0; // exactly 14 500 N/m at the device: accepted
    assert!(VirtualCoupling::new(p, LIMITS).is_ok());
    p.damping_ns_per_m = 50.0;
    let e = VirtualCoupling::new(p, LIMITS).unwrap_err().to_string();
    assert!(
        e.contains("`damping_ns_per_m` = 50: × workspace scale 5 × force scale 0.1 = 25 N·s/m"),
        "{e}"
    );
    let mut p = params();
    p.guidance_stiffness_n_per_m = 20_000.0;
    let e = VirtualCoupling::new(p, LIMITS).unwrap_err().to_string();
    assert!(
        e.contains("above the device's max stiffness 14500 N/m"),
        "{e}"
    );
    let mut p = params();
    p.mapping.scale = f64::NAN;
    let e = VirtualCoupling::new(p, LIMITS).unwrap_err().to_string();
    assert!(e.contains("`mapping.scale` = NaN"), "{e}");
    let mut p = params();
    p.guidance = Some(Guidance::Line {
        point_m: DVec3::ZERO,
        direction: DVec3::ZERO,
    });
    assert!(
        VirtualCoupling::new(p, LIMITS).is_err(),
        "a zero direction is refused"
    );
}

/// A 0.5 kg point (a light arm link's effective mass) on a 5·10⁶ N/m coupling at 1 kHz, h·ω = 3.2,
/// past explicit Euler's limit h·ω < 2 (k < 4·m/h² = 2·10⁶ N/m): it gains energy every tick; the
/// implicit form the step uses settles on the anchor.
#[test]
fn the_documented_implicit_form_keeps_a_stiff_coupling_stable_at_1_khz() {
    let terms = CouplingTerms {
        anchor_m: DVec3::new(0.0, 0.0, 0.01),
        anchor_velocity_mps: DVec3::ZERO,
        stiffness_n_per_m: 5.0e6,
        damping_ns_per_m: 5.0,
    };
    let spring = terms.spring(crate::model::LoadPoint::ToolTip);
    let (m, h) = (0.5, 1e-3);
    let (mut xe, mut ve) = (DVec3::ZERO, DVec3::ZERO);
    let (mut xi, mut vi) = (DVec3::ZERO, DVec3::ZERO);
    for _ in 0..100 {
        // Explicit (semi-implicit Euler): v⁺ = v + h·F(x, v)/m.
        ve += terms.force(xe, ve) * (h / m);
        xe += ve * h;
        // As the step does it: (m + h·(c + h·k))·v⁺ = m·v + h·f₀.
        vi = (vi * m + spring.force0(xi, h) * h) / (m + h * spring.gain(h));
        xi += vi * h;
    }
    assert!(xe.length() > 1.0, "explicit diverges: {xe:?}");
    assert!(
        (xi - terms.anchor_m).length() < 1e-6,
        "implicit settles on the anchor: {xi:?}"
    );
    // The force received over the last tick, F(x⁺, v⁺), equals f₀ − (c + h·k)·v⁺.
    let received = spring.force0(xi - vi * h, h) - vi * spring.gain(h);
    assert!((received - terms.force(xi, vi)).length() < 1e-9);
}

/// With the anchor moving at `ȧ`, the step's force over a tick is the spring's at the tick's end, the
/// anchor advanced too: `f₀ − (c + h·k)·v⁺ = k·((a + h·ȧ) − (x + h·v⁺)) + c·(ȧ − v⁺)`.
#[test]
fn the_implicit_split_advances_a_moving_anchor_over_the_tick() {
    let terms = CouplingTerms {
        anchor_m: DVec3::new(0.1, -0.2, 0.3),
        anchor_velocity_mps: DVec3::new(0.5, 0.25, -1.0),
        stiffness_n_per_m: 4.0e3,
        damping_ns_per_m: 30.0,
    };
    let spring = terms.spring(crate::model::LoadPoint::ToolTip);
    let (h, x, v) = (
        1e-3,
        DVec3::new(0.05, -0.1, 0.2),
        DVec3::new(-0.3, 0.7, 0.1),
    );
    let step = spring.force0(x, h) - v * spring.gain(h);
    let advanced = CouplingTerms {
        anchor_m: terms.anchor_m + terms.anchor_velocity_mps * h,
        ..terms
    };
    let at_end = advanced.force(x + v * h, v);
    assert!((step - at_end).length() < 1e-9, "{step:?} vs {at_end:?}");
}

fn from_file(text: &str) -> Result<(LoadPoint, VirtualCoupling), crate::scenario::ScenarioError> {
    let spec: CouplingSpec = ron::Options::default().from_str(text).expect("parses");
    let strings = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let wheels = strings(&["lf", "lm", "lr", "rf", "rm", "rr"]);
    let bodies = strings(&["chassis", "arm_elbow", "tool"]);
    let names = crate::input::program::PointNames {
        wheels: &wheels,
        bodies: &bodies,
        wheel_bodies: &[],
    };
    spec.compile("c.ron", "device.coupling", &names, LIMITS)
}

#[test]
fn a_coupling_file_states_only_what_it_changes_and_bad_values_name_the_field() {
    let (point, _) = from_file("Coupling()").expect("the defaults fit the default device");
    assert_eq!(point, LoadPoint::ToolTip);
    let (point, _) = from_file("Coupling(point: ContactPatch(\"rf\"), guidance: Some(Line(point_m: (0, 0, 0), direction: (1, 0, 0))))").unwrap();
    assert_eq!(point, LoadPoint::ContactPatch(3));
    // The device frame turned 90° about z: the device's +x moves the proxy along world +y.
    let (_, mut turned) =
        from_file("Coupling(workspace_rotation_deg: (0, 0, 90), homing_s: 0)").unwrap();
    let handle = engaged(DVec3::new(0.01, 0.0, 0.0));
    turned.update(0.0, &engaged(DVec3::ZERO), DVec3::ZERO);
    let f = turned
        .update(0.001, &handle, DVec3::ZERO)
        .force(DVec3::ZERO, DVec3::ZERO);
    assert!(
        (f - DVec3::new(0.0, 0.01 * 5.0 * 2000.0, 0.0)).length() < 1e-9,
        "{f:?}"
    );
    let e = from_file("Coupling(stiffness_n_per_m: 40000)")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with(
            "c.ron: field `device.coupling.stiffness_n_per_m` = 40000: × workspace scale 5 × force \
             scale 0.1 = 20000 N/m at the device, above its max stiffness 14500 N/m"
        ),
        "{e}"
    );
    let e = from_file("Coupling(workspace_scale: -1)")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("field `device.coupling.workspace_scale` = -1: must be > 0"),
        "{e}"
    );
    let e = from_file("Coupling(point: Body(name: \"forearm\", offset_m: (0, 0, 0)))")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("field `device.coupling.point`") && e.contains("unknown body `forearm`"),
        "{e}"
    );
}
