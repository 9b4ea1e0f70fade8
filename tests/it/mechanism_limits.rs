//! Mechanism limits and the arm against the ground: stops hold the rockers and bogies of a rover pushed
//! past slip, an arm placed in the ground is refused, and an arm driven into it meets it.

use crate::common;

use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::scenario::Scenario;

/// Peak |differential| and |bogie| angles, rad, under `push`, and whether a suspension stop engaged.
fn peak_suspension(s: &Scenario, push: Program, seconds: f64) -> (f64, f64, bool) {
    let p = common::prepared_from(s, "limits");
    let (mut rocker, mut bogie, mut stop) = (0.0_f64, 0.0_f64, false);
    common::run(&p, Some(push), seconds, |st| {
        let a = st.snapshot.suspension_angles;
        rocker = rocker.max(a[0].abs());
        bogie = bogie.max(a[1].abs()).max(a[2].abs());
        stop |= st.snapshot.at_stop[..p.model.layout.arm.first_dof]
            .iter()
            .any(|x| *x);
    });
    (rocker, bogie, stop)
}

/// A backward push of 250 N at the tool tip: past the 106 N slip limit; ramped in over 1 s.
fn past_slip() -> Program {
    Program::ramp_hold(LoadPoint::ToolTip, DVec3::new(-250.0, 0.0, 0.0), 0.3, 1.0)
}

#[test]
fn a_rover_pushed_past_slip_keeps_its_rockers_and_bogies_within_their_stops() {
    let limited = common::scenario("rocky8_flat.ron");
    let (rocker, bogie, engaged) = peak_suspension(&limited, past_slip(), 3.0);
    let mut free = limited.clone();
    free.limits.rocker_deg = 89.0;
    free.limits.bogie_deg = 89.0;
    let (_, bogie_free, _) = peak_suspension(&free, past_slip(), 3.0);
    eprintln!(
        "peak rocker {:.2}°, bogie {:.2}° (stops 25°, 35°); without stops the bogie reaches {:.1}°",
        rocker.to_degrees(),
        bogie.to_degrees(),
        bogie_free.to_degrees()
    );
    assert!(
        bogie_free.to_degrees() > 60.0,
        "without stops the bogie flips over"
    );
    assert!(engaged, "a suspension stop engaged");
    // The stop is a stiff spring (2e4 N·m/rad): it yields by what the load over that stiffness gives.
    assert!(
        rocker.to_degrees() < 25.0 + 1.0,
        "rocker {:.2}°",
        rocker.to_degrees()
    );
    assert!(
        bogie.to_degrees() < 35.0 + 1.0,
        "bogie {:.2}°",
        bogie.to_degrees()
    );
}

#[test]
fn an_engaged_stop_does_not_chatter() {
    let p = common::prepared("rocky8_flat.ron");
    let (mut transitions, mut was, mut engaged_ticks) = (0, false, 0);
    common::run(&p, Some(past_slip()), 3.0, |st| {
        let now = st.snapshot.at_stop.iter().any(|x| *x);
        transitions += usize::from(now != was);
        engaged_ticks += usize::from(now);
        was = now;
    });
    eprintln!("stop engaged for {engaged_ticks} ticks with {transitions} transitions");
    assert!(
        engaged_ticks >= 50,
        "the stop held for {engaged_ticks} ticks"
    );
    assert!(transitions <= 6, "{transitions} engage/release transitions");
}

#[test]
fn an_arm_placed_in_the_ground_is_refused_with_the_field_and_the_depth() {
    let mut s = common::scenario("rocky8_flat.ron");
    s.arm.joint_targets_deg = vec![0.0, 80.0, 0.0, 0.0, 0.0];
    let e = coresim::runtime::prepare(&s, "down.ron").expect_err("the arm is in the ground");
    let msg = e.to_string();
    assert!(
        msg.starts_with("down.ron: field `arm.joint_targets_deg` = [0.0, 80.0, 0.0, 0.0, 0.0]"),
        "{msg}"
    );
    assert!(msg.contains("m into the ground"), "{msg}");
}

#[test]
fn an_arm_driven_into_the_ground_meets_it() {
    let mut s = common::scenario("rocky8_core_osc.ron");
    s.tool = None;
    s.rock = None;
    if let coresim::scenario::ControllerSpec::Osc(o) = &mut s.arm.controller {
        o.step = Some(coresim::scenario::TargetStepSpec {
            at_s: 0.2,
            offset_m: [0.0, 0.0, -0.8],
        });
    }
    let p = common::prepared_from(&s, "into_ground");
    let (mut deepest, mut lowest_tip) = (0.0_f64, f64::INFINITY);
    let state = common::run(&p, None, 2.0, |st| {
        deepest = deepest.max(st.snapshot.arm_in_ground_m);
        lowest_tip = lowest_tip.min(st.snapshot.tool_tip.z);
    });
    eprintln!("deepest arm point {deepest:.4} m into the ground, lowest tip z {lowest_tip:.4} m");
    assert!(
        state.events.arm_ground.is_some(),
        "the arm reached the ground"
    );
    assert!(
        deepest < 0.02,
        "the arm sank {deepest:.4} m into the ground"
    );
}

#[test]
fn an_actuator_at_its_torque_limit_is_reported_not_silent() {
    // The extended arm's weight needs 9.35 N·m at the shoulder; a 5 N·m actuator cannot hold it.
    let mut s = common::scenario("rocky8_flat.ron");
    s.arm.torque_limit_nm[1] = 5.0;
    let p = common::prepared_from(&s, "weak_shoulder");
    let state = common::run(&p, None, 0.2, |_| {});
    let e = state.events.limit.expect("a limit event");
    assert_eq!(
        (e.kind, e.joint),
        (coresim::sim::LimitKind::Torque, p.model.layout.arm.dof(1)),
        "{e:?}"
    );
    assert!(state.snapshot.joint_saturated[1]);
    assert!((state.snapshot.joint_torques[1].abs() - 5.0).abs() < 1e-9);
}

#[test]
fn the_record_flags_each_limit_from_the_tick_the_summary_names() {
    // A 250 N backward push at the tool tip: the yaw actuator saturates first (the summary's `limit`),
    // then the rockers reach their stops. The record's per-joint flags say the same, tick by tick.
    let dir = common::scratch("limit_columns");
    let (record, summary) = (dir.join("run.csv"), dir.join("summary.json"));
    let out = common::coresim(&[
        "run",
        common::asset("rocky8_flat.ron").to_str().unwrap(),
        "--push=-250,0,0",
        "--duration",
        "3",
        "--record",
        record.to_str().unwrap(),
        "--summary",
        summary.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let limit = &common::json(&summary)["limit"];
    let (tick, joint) = (
        limit["tick"].as_u64().expect("a limit was met"),
        limit["joint"].as_str().expect("named"),
    );
    let suffix = match limit["limit"].as_str().expect("kind") {
        "torque limit" => "_saturated",
        "rate limit" => "_rate_limited",
        _ => "_at_stop",
    };
    let text = std::fs::read_to_string(&record).expect("record");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let flags: Vec<usize> = (0..header.len())
        .filter(|&i| {
            ["_at_stop", "_rate_limited", "_saturated"]
                .iter()
                .any(|s| header[i].ends_with(s))
        })
        .collect();
    assert_eq!(flags.len(), 8 + 8 + 5, "{header:?}");
    let (mut first, mut rocker_stop) = (None, false);
    for line in lines {
        let v: Vec<&str> = line.split(',').collect();
        let on: Vec<&str> = flags
            .iter()
            .filter(|&&i| v[i] == "1")
            .map(|&i| header[i])
            .collect();
        if first.is_none() && !on.is_empty() {
            first = Some((v[0].parse::<u64>().unwrap(), on.clone()));
        }
        rocker_stop |= on.contains(&"differential_at_stop");
    }
    let (first_tick, names) = first.expect("some flag set");
    assert_eq!(
        first_tick, tick,
        "first flagged tick vs the summary's limit"
    );
    assert!(
        names.contains(&format!("{joint}{suffix}").as_str()),
        "{names:?}"
    );
    assert!(rocker_stop, "the rockers reached their stop");
}
