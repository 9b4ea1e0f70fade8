use super::*;

const TICK: f64 = 0.001;

/// A rover's names for tests: Rocky 8's wheels and three bodies.
fn with_names<T>(f: impl FnOnce(&PointNames) -> T) -> T {
    let strings = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let wheels = strings(&["lf", "lm", "lr", "rf", "rm", "rr"]);
    let bodies = strings(&[
        "chassis",
        "upper_arm",
        "tool",
        "wheel_lf",
        "wheel_lm",
        "wheel_lr",
    ]);
    f(&PointNames {
        wheels: &wheels,
        bodies: &bodies,
        wheel_bodies: &[3, 4, 5, 6, 7, 8],
    })
}

fn program(text: &str) -> Result<Program, ScenarioError> {
    let spec = parse(text, "p.ron")?;
    with_names(|names| Program::compile(&spec, "p.ron", names, TICK))
}

fn one(text: &str) -> Load {
    let mut p = program(text).expect("valid program");
    assert_eq!(p.loads.len(), 1);
    p.loads.remove(0)
}

fn error(text: &str) -> String {
    program(text).expect_err("must be refused").to_string()
}

#[test]
fn a_ramp_starts_at_from_ends_at_to_and_a_hold_keeps_it() {
    let load = one("Program(loads: [Load(point: ToolTip, force: [
            Ramp(start_s: 0.5, end_s: 5.5, from: (0, 0, 0), to: (-130, 0, 0)),
            Hold(start_s: 5.5),
        ])])");
    let f = |t: f64| load.value_at(t).force;
    assert_eq!(f(0.499_999), DVec3::ZERO, "zero before the start");
    assert_eq!(f(0.5), DVec3::ZERO, "closed at the start: exactly `from`");
    assert_eq!(f(3.0), DVec3::new(-65.0, 0.0, 0.0), "half way");
    assert_eq!(
        f(5.5),
        DVec3::new(-130.0, 0.0, 0.0),
        "the hold applies at the seam"
    );
    assert_eq!(
        f(1000.0),
        DVec3::new(-130.0, 0.0, 0.0),
        "an open hold lasts"
    );
    assert_eq!(load.value_at(3.0).torque, DVec3::ZERO, "no torque timeline");
    assert_eq!(load.span_s(), Some((0.5, f64::INFINITY)));
}

#[test]
fn spans_are_closed_at_the_start_and_open_at_the_end() {
    let load = one("Program(loads: [Load(point: Chassis, torque: [
            Step(start_s: 1.0, end_s: 2.0, value: (0, 0, 1)),
            Step(start_s: 2.0, end_s: 3.0, value: (0, 0, 2)),
        ])])");
    let tz = |t: f64| load.value_at(t).torque.z;
    assert_eq!(tz(1.0), 1.0);
    assert_eq!(tz(2.0), 2.0, "the later segment owns the boundary");
    assert_eq!(tz(3.0), 0.0, "open at the end");
    assert_eq!(tz(0.999_999_999), 0.0);
}

#[test]
fn a_sine_and_a_chirp_follow_their_formulas() {
    let load = one("Program(loads: [Load(point: Chassis,
            force: [Sine(start_s: 1.0, end_s: 3.0, amplitude: (0, 10, 0), frequency_hz: 2.0,
                         phase_deg: 90, offset: (0, 1, 0))],
            torque: [Chirp(start_s: 0.0, end_s: 4.0, amplitude: (0, 0, 3), f0_hz: 1.0, f1_hz: 9.0)],
        )])");
    let fy = |t: f64| load.value_at(t).force.y;
    assert_eq!(fy(1.0), 11.0, "offset + amplitude·sin(90°) at the start");
    assert!(
        (fy(1.25) - (1.0 - 10.0)).abs() < 1e-12,
        "half a period later"
    );
    // A linear chirp from 1 to 9 Hz over 4 s makes (1 + 9)/2 · 4 = 20 cycles: 40 sign changes.
    let mut crossings = 0;
    let mut last = load.value_at(0.0005).torque.z;
    for k in 1..4000 {
        let v = load.value_at(k as f64 * 1e-3 + 0.0005).torque.z;
        if v.signum() != last.signum() {
            crossings += 1;
        }
        last = v;
    }
    assert!((39..=40).contains(&crossings), "{crossings} sign changes");
}

/// Σ value(k·h)·h over the ticks of a run, N·s.
fn delivered(load: &Load, tick_s: f64, ticks: u64) -> DVec3 {
    (0..ticks)
        .map(|k| load.value_at(k as f64 * tick_s).force * tick_s)
        .sum()
}

#[test]
fn an_impulse_delivers_its_area_when_sampled_at_the_tick_rate() {
    for (rate_hz, start_s, width_s) in [
        (1000.0, 0.5, 0.01),
        (1000.0, 0.5003, 0.0104),
        (1000.0, 0.2, 0.0001),
        (400.0, 0.3337, 0.02),
    ] {
        let tick = 1.0 / rate_hz;
        let text = format!(
            "Program(loads: [Load(point: ToolTip, force: [
                Impulse(start_s: {start_s}, width_s: {width_s}, area: (2.0, 0, -0.5))])])"
        );
        let spec = parse(&text, "p.ron").unwrap();
        let program = with_names(|names| Program::compile(&spec, "p.ron", names, tick)).unwrap();
        let load = &program.loads[0];
        let area = delivered(load, tick, (rate_hz as u64) * 2);
        assert!(
            (area - DVec3::new(2.0, 0.0, -0.5)).length() < 1e-12,
            "{rate_hz} Hz, start {start_s}, width {width_s}: delivered {area:?}"
        );
        let (first, _) = load.span_s().unwrap();
        assert!(first >= start_s - 1e-12, "never before its start");
    }
}

#[test]
fn a_ramp_hold_gives_exactly_the_values_the_old_push_gave() {
    // What the deleted `runtime::Push` computed, written out as the reference.
    let old = |f: DVec3, start_s: f64, ramp_s: f64, t: f64| {
        let x = t - start_s;
        if x < 0.0 {
            DVec3::ZERO
        } else if ramp_s <= 0.0 || x >= ramp_s {
            f
        } else {
            f * (x / ramp_s)
        }
    };
    let force = DVec3::new(-130.0, 3.0, 0.1);
    for (start_s, ramp_s) in [(0.5, 5.0), (0.1, 0.3), (0.0, 0.0), (1.25, 0.0), (0.7, 1e-3)] {
        let written = one(&format!(
            "Program(loads: [Load(point: ToolTip, force: [RampHold(start_s: {start_s:?}, \
             ramp_s: {ramp_s:?}, to: (-130, 3, 0.1))])])"
        ));
        let coded = Program::ramp_hold(LoadPoint::ToolTip, force, start_s, ramp_s);
        let boundaries = [
            start_s,
            start_s + ramp_s,
            (start_s + ramp_s).next_up(),
            start_s.next_down(),
        ];
        let ticks = (0..8000).map(|k| k as f64 * 1e-3);
        for t in ticks.chain(boundaries) {
            let want = old(force, start_s, ramp_s, t);
            assert_eq!(
                written.value_at(t).force,
                want,
                "t = {t}, {start_s} {ramp_s}"
            );
            assert_eq!(coded.loads[0].value_at(t).force, want, "t = {t}");
            assert_eq!(written.value_at(t).torque, DVec3::ZERO);
        }
    }
}

#[test]
fn points_resolve_against_the_names_given() {
    let p = program(
        "Program(loads: [
            Load(point: ContactPatch(\"rm\"), force: [Step(start_s: 0, value: (1, 0, 0))]),
            Load(name: \"elbow\", point: Body(name: \"upper_arm\", offset_m: (0.1, 0, 0.02)), frame: Body),
        ])",
    )
    .unwrap();
    assert_eq!(p.loads[0].point, LoadPoint::ContactPatch(4));
    assert_eq!(p.loads[0].name, "load 0");
    assert_eq!(
        p.loads[1].point,
        LoadPoint::Body {
            body: 1,
            offset_m: DVec3::new(0.1, 0.0, 0.02)
        }
    );
    assert_eq!(p.loads[1].frame, Frame::Body);
    assert_eq!(p.loads[1].span_s(), None, "no segments: never acts");
}

#[test]
fn bad_values_are_refused_with_field_path_and_value() {
    let cases = [
        (
            "Step(start_s: 0, value: (NaN, 0, 0))",
            "`loads[0].force[0].value` = DVec3(NaN, 0.0, 0.0): every component must be finite",
        ),
        (
            "Step(start_s: 0, value: (1e12, 0, 0))",
            "`loads[0].force[0].value` = DVec3(1000000000000.0, 0.0, 0.0): magnitude 1.0000e12 N exceeds the bound 1e5 N",
        ),
        (
            "Ramp(start_s: 2, end_s: 1, to: (1, 0, 0))",
            "`loads[0].force[0].end_s` = 1: must be after start_s (2 s)",
        ),
        (
            "Ramp(start_s: 1, end_s: inf, to: (1, 0, 0))",
            "`loads[0].force[0].end_s` = inf: must be a finite time",
        ),
        (
            "Step(start_s: -1, value: (1, 0, 0))",
            "`loads[0].force[0].start_s` = -1: must be ≥ 0 s",
        ),
        (
            "Step(start_s: 0, end_s: 2, value: (1, 0, 0)), Step(start_s: 1.5, value: (2, 0, 0))",
            "`loads[0].force[1].start_s` = 1.5: starts before the previous segment ends (2 s)",
        ),
        (
            "Hold(start_s: 1)",
            "`loads[0].force[0]` = Hold: a Hold keeps the previous segment's end value, and there is none",
        ),
        (
            "Sine(start_s: 0, amplitude: (1, 0, 0), frequency_hz: 700)",
            "`loads[0].force[0].frequency_hz` = 700: must be in (0, 500] Hz",
        ),
        (
            "Impulse(start_s: 0, width_s: 0.001, area: (500, 0, 0))",
            "`loads[0].force[0].area` = DVec3(500.0, 0.0, 0.0): over 1 tick(s) of 0.001 s its height 5.0000e5 N exceeds",
        ),
    ];
    for (segment, expected) in cases {
        let text = format!("Program(loads: [Load(point: ToolTip, force: [{segment}])])");
        let message = error(&text);
        assert!(message.starts_with("p.ron: field "), "{message}");
        assert!(
            message.contains(expected),
            "{segment}\n  got: {message}\n  want: {expected}"
        );
    }
}

#[test]
fn unknown_names_and_fields_are_refused() {
    let m = error("Program(loads: [Load(point: ContactPatch(\"xx\"))])");
    assert!(
        m.contains("`loads[0].point` = ContactPatch(\"xx\"): unknown wheel `xx`; expected one of lf, lm, lr, rf, rm, rr"),
        "{m}"
    );
    let m = error("Program(loads: [Load(point: WheelCentre(\"xx\"))])");
    assert!(m.contains("unknown wheel `xx`"), "{m}");
    let m = error("Program(loads: [Load(point: Body(name: \"forearm\", offset_m: (0, 0, 0)))])");
    assert!(
        m.contains("unknown body `forearm`; expected one of chassis, upper_arm, tool"),
        "{m}"
    );
    let m = error("Program(loads: [Load(point: Body(name: \"tool\", offset_m: (50, 0, 0)))])");
    assert!(
        m.contains("`loads[0].point.offset_m`") && m.contains("exceeds the bound 1e1 m"),
        "{m}"
    );
    let m = error(
        "Program(loads: [Load(point: ToolTip,\n force: [Step(start_s: 0, valeu: (1, 0, 0))])])",
    );
    assert!(m.starts_with("p.ron:2:") && m.contains("valeu"), "{m}");
}

#[test]
fn a_wheel_is_named_as_its_centre_or_its_contact_patch_and_bare_wheel_says_which_to_write() {
    let p = program(
        "Program(loads: [Load(point: WheelCentre(\"lr\")), Load(point: ContactPatch(\"lr\"))])",
    )
    .unwrap();
    // The centre is the wheel body's origin; the patch is resolved each tick.
    assert_eq!(
        p.loads[0].point,
        LoadPoint::Body {
            body: 5,
            offset_m: DVec3::ZERO
        }
    );
    assert_eq!(p.loads[1].point, LoadPoint::ContactPatch(2));
    let m = error("Program(loads: [Load(point: Wheel(\"lf\"))])");
    assert!(
        m.contains("`loads[0].point`")
            && m.contains("write ContactPatch(\"lf\") or WheelCentre(\"lf\")"),
        "{m}"
    );
}

#[test]
fn no_gap_opens_at_a_seam_whatever_the_rounding() {
    // 0.1 + 0.2 is not 0.3 in binary: a file may write a seam one way on one side and the other way
    // on the other. Within 1 ns the segments touch, and no time near the seam falls between them.
    let load = one("Program(loads: [Load(point: Chassis, force: [
            Ramp(start_s: 0.1, end_s: 0.3, from: (1, 0, 0), to: (2, 0, 0)),
            Step(start_s: 0.30000000000000004, end_s: 0.7, value: (2, 0, 0)),
            Hold(start_s: 0.7),
        ])])");
    for seam in [0.3_f64, 0.30000000000000004, 0.7] {
        let mut t = seam;
        for _ in 0..50 {
            t = t.next_down();
        }
        for _ in 0..100 {
            let fx = load.value_at(t).force.x;
            assert!((1.99..=2.0).contains(&fx), "t = {t:e}: {fx}");
            t = t.next_up();
        }
    }
}
