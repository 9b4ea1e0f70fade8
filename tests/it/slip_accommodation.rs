//! Slip accommodation: on the same scripted slip event (a sideways shove that slides the rover while
//! it cores), the tool tip's drift across the hole with the arm holding the tip in the world
//! (accommodation on) against holding it fixed to the chassis (off).

use crate::common;

use coresim::input::program::{LoadPoint, Program};
use coresim::math::DVec3;
use coresim::runtime::{ForceSource, ProgramSource, simulate};
use coresim::scenario::ControllerSpec;

/// (chassis displacement, m; peak lateral drift of the tip from the hole, m; peak tilt, rad; peak
/// yaw-joint excursion, rad).
fn slip_event(accommodation: bool, three_dof: bool, shove: DVec3) -> (f64, f64, f64, f64) {
    let mut s = common::scenario("rocky8_core_osc.ron");
    s.tool = None;
    if let ControllerSpec::Osc(o) = &mut s.arm.controller {
        o.preload_n = Some(50.0);
        o.accommodation = accommodation;
        o.three_dof = three_dof;
    }
    let p = common::prepared_from(&s, "slip");
    let hole = p.start.snapshot.tool_tip;
    let axis = p.start.snapshot.tool_axis;
    let pulse = |force_n: DVec3, start_s: f64| -> Box<dyn ForceSource> {
        Box::new(ProgramSource(Program::ramp_hold(
            LoadPoint::Chassis,
            force_n,
            start_s,
            0.05,
        )))
    };
    let mut sources = p.script.sources().expect("script");
    sources.push(pulse(shove, 1.5));
    sources.push(pulse(-shove, 1.8));
    let mut state = p.start.clone();
    let (mut drift, mut tilt, mut yaw) = (0.0_f64, 0.0_f64, 0.0_f64);
    let yaw0 = p.start.snapshot.joint_angles[0];
    simulate(&p.model, &mut state, &mut sources, 4000, |st| {
        let d = st.snapshot.tool_tip - hole;
        drift = drift.max((d - axis * d.dot(axis)).length());
        let a = st.snapshot.tool_axis;
        tilt = tilt.max(a.angle_between(axis));
        yaw = yaw.max((st.snapshot.joint_angles[0] - yaw0).abs());
    })
    .expect("run");
    let moved = (state.base.position - p.start.base.position).length();
    (moved, drift, tilt, yaw)
}

#[test]
fn accommodation_keeps_the_tip_in_the_hole_when_the_rover_slips_sideways() {
    // 150 N on the chassis for 0.3 s, across the tool axis: past the 114 N that μ·m·g holds.
    let shove = DVec3::new(0.0, -150.0, 0.0);
    let (moved_off, drift_off, tilt_off, _) = slip_event(false, false, shove);
    let (moved_on, drift_on, tilt_on, _) = slip_event(true, false, shove);
    eprintln!(
        "accommodation off: rover moved {moved_off:.4} m, tip drift {drift_off:.2e} m, tilt {tilt_off:.2e} rad"
    );
    eprintln!(
        "accommodation on:  rover moved {moved_on:.4} m, tip drift {drift_on:.2e} m, tilt {tilt_on:.2e} rad"
    );
    assert!(
        moved_off >= 0.01 && moved_on >= 0.01,
        "the shove slides the rover ≥ 1 cm"
    );
    assert!(drift_on < 1e-3, "drift with accommodation {drift_on:.2e} m");
    assert!(
        drift_on * 10.0 <= drift_off,
        "on {drift_on:.2e} m vs off {drift_off:.2e} m"
    );
}

#[test]
fn the_three_dof_variant_accommodates_with_the_yaw_frozen() {
    let shove = DVec3::new(0.0, -150.0, 0.0);
    let (moved, drift, tilt, yaw) = slip_event(true, true, shove);
    let (_, _, _, yaw5) = slip_event(true, false, shove);
    eprintln!(
        "three-DOF: rover moved {moved:.4} m, tip drift {drift:.2e} m, tilt {tilt:.2e} rad, yaw joint moved {yaw:.2e} rad (five-DOF: {yaw5:.2e} rad)"
    );
    assert!(moved >= 0.01, "the rover slid {moved:.4} m");
    // Frozen: held by its joint servo (8000 N·m/rad) to within a milliradian; the five-DOF arm turns it.
    assert!(
        yaw < 1e-3 && yaw5 > yaw,
        "yaw {yaw:.2e} rad vs five-DOF {yaw5:.2e} rad"
    );
    // The three pitch joints cannot move the tip sideways: the bit's friction in its hole holds it and
    // the rover turns about it instead.
    assert!(drift < 1e-3, "drift {drift:.2e} m");
}
