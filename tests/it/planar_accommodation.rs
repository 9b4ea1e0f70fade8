//! Planar accommodation on a slope (issue 21.4). The paper: "if slippage occurs along the gravity
//! vector projected onto a ground plane, then accommodation in a plane is all that will be required"
//! of a three-DOF arm. On the 25° slope, facing downhill and coring straight down (along the slope's
//! normal) with the arm's vertical plane holding the fall line, the five-DOF arm and the three-DOF
//! variant (yaw and roll frozen) against (a) a push down the fall line
//! (`rocky8_slope25_planar.ron`) and (b) a sideways shove across it
//! (`rocky8_slope25_planar_shove.ron`).

use crate::common;

use coresim::experiments::run_coring;
use coresim::math::DVec3;
use coresim::model::PRESS_ON_S;
use coresim::runtime::{HOLE_CLEARANCE_M, Reason, Verdict};
use coresim::scenario::ControllerSpec;

/// One run's figures.
#[derive(Debug)]
struct Planar {
    /// The chassis's displacement from its start at the end, m, world.
    moved: DVec3,
    /// Its component down the fall line, m.
    along_fall_line_m: f64,
    /// Its component across the fall line (out of the arm's plane), m (magnitude).
    across_m: f64,
    /// Peak drift of the tip from the hole across the hole's axis while coring, m.
    drift_peak_m: f64,
    /// Peak drift of the tip out of the arm's vertical plane while coring, m.
    out_of_plane_peak_m: f64,
    /// Peak excursion of the yaw joint from its angle at the hole while coring, rad.
    yaw_peak_rad: f64,
    verdict: Verdict,
    reason: Option<Reason>,
}

/// The fall line of the bundled slope: 25° descending toward world +x, m/m.
fn fall_line() -> DVec3 {
    let a = 25f64.to_radians();
    DVec3::new(a.cos(), 0.0, -a.sin())
}

fn planar(file: &str, three_dof: bool) -> Planar {
    let mut s = common::scenario(file);
    let ControllerSpec::Osc(o) = &mut s.arm.controller else {
        panic!("{file}: the bundled scenario runs under OSC");
    };
    o.three_dof = three_dof;
    let hole_at_s = s.tool_start_s + PRESS_ON_S;
    let p = common::prepared_from(&s, file);
    let start = p.start.base.position;
    // The arm's vertical plane at yaw 0 holds the chassis's x and z; its normal is the chassis's y.
    let normal = p.start.base.rotation * DVec3::Y;
    let mut hole: Option<DVec3> = None;
    let mut hole_yaw: Option<f64> = None;
    // (time, s; tip − hole, m; yaw − its angle at the hole, rad)
    let mut tips: Vec<(f64, DVec3, f64)> = Vec::new();
    let run = run_coring(&p, |st| {
        let t = st.snapshot.time_s;
        if t + 1e-9 >= hole_at_s {
            let tip = st.snapshot.tool_tip;
            let yaw = st.snapshot.joint_angles[0];
            let h = *hole.get_or_insert(tip);
            let y = *hole_yaw.get_or_insert(yaw);
            tips.push((t, tip - h, yaw - y));
        }
    })
    .expect("runs");
    let (summary, quality) = run.coring.expect("the scenario cores");
    let coring = || tips.iter().filter(|(t, _, _)| *t <= summary.time_s + 1e-9);
    let out_of_plane_peak_m = coring()
        .map(|(_, d, _)| d.dot(normal).abs())
        .fold(0.0, f64::max);
    let yaw_peak_rad = coring().map(|(_, _, y)| y.abs()).fold(0.0, f64::max);
    let moved = run.state.base.position - start;
    let along = moved.dot(fall_line());
    let figures = Planar {
        moved,
        along_fall_line_m: along,
        across_m: (moved - fall_line() * along).length(),
        drift_peak_m: quality.lateral_drift_peak_m,
        out_of_plane_peak_m,
        yaw_peak_rad,
        verdict: summary.verdict,
        reason: summary.reason,
    };
    eprintln!(
        "{file}, {}: slip {:.2} mm ({:.2} down the fall line, {:.2} across), hole drift peak {:.3} mm, out of plane {:.3} mm, yaw {:.2e} rad, {:?} {:?}",
        if three_dof { "three-DOF" } else { "five-DOF" },
        figures.moved.length() * 1e3,
        figures.along_fall_line_m * 1e3,
        figures.across_m * 1e3,
        figures.drift_peak_m * 1e3,
        figures.out_of_plane_peak_m * 1e3,
        figures.yaw_peak_rad,
        figures.verdict,
        figures.reason
    );
    figures
}

#[test]
fn fall_line_slip_is_held_by_the_three_dof_arm_as_by_the_five_dof_arm() {
    for three_dof in [false, true] {
        let r = planar("rocky8_slope25_planar.ron", three_dof);
        // The rover slides at least 2 cm, and down the fall line: what crosses it is under 5 % of it.
        assert!(r.along_fall_line_m > 0.02, "{r:?}");
        assert!(r.across_m < 0.05 * r.along_fall_line_m, "{r:?}");
        // The hole holds to well under a millimetre: the slip lies in the plane the pitches move in.
        assert_eq!(r.verdict, Verdict::Held, "{r:?}");
        assert!(r.drift_peak_m < 1e-3, "{r:?}");
        // The slip and its correction stay in the arm's plane: the tip leaves it by under 0.1 mm.
        assert!(r.out_of_plane_peak_m < 1e-4, "{r:?}");
    }
}

#[test]
fn a_sideways_shove_loses_the_three_dof_arms_hole_and_not_the_five_dof_arms() {
    let five = planar("rocky8_slope25_planar_shove.ron", false);
    let three = planar("rocky8_slope25_planar_shove.ron", true);
    // The shove slides the rover out of the arm's plane (and, with gravity, down the slope too).
    assert!(
        five.across_m > 0.01 && three.across_m > 0.005,
        "{five:?} {three:?}"
    );
    // The five-DOF arm turns its yaw with the slip and holds the hole to under a millimetre; the
    // three-DOF arm's yaw is held by its joint servo to within a milliradian.
    assert!(
        three.yaw_peak_rad < 1e-3 && five.yaw_peak_rad > 10.0 * three.yaw_peak_rad,
        "{five:?} {three:?}"
    );
    assert_eq!(five.verdict, Verdict::Held, "{five:?}");
    assert!(five.drift_peak_m < 1e-3, "{five:?}");
    // The three-DOF arm cannot follow out of its plane: the tip is dragged to the kerf clearance
    // and the bit leaves its hole.
    assert_eq!(three.verdict, Verdict::Aborted, "{three:?}");
    assert!(three.reason.is_some(), "{three:?}");
    assert!(
        three.out_of_plane_peak_m > 0.5 * HOLE_CLEARANCE_M,
        "{three:?}"
    );
    // The ordering: the three-DOF arm's drift out of its plane is over ten times the five-DOF arm's.
    assert!(
        three.out_of_plane_peak_m > 10.0 * five.out_of_plane_peak_m,
        "{three:?} {five:?}"
    );
}
