//! The coring tool in the loop: its load acts at the tool tip every tick and reaches the wheels. The
//! bundled coring scenarios press the tool on a rock body under the operational-space controller: the
//! preload is what the arm pushes through the tool–rock contact, the tool model's dynamic part and
//! drive torque act at the tip.

use crate::common;

use coresim::math::DVec3;
use coresim::runtime::Prepared;
use coresim::sim::State;

/// Means over ticks from `from_s` on of (ΣGRF, the rock's force on the tool, Σ applied force (the
/// tool model's), Σ applied torque, ground moment about z through the tool tip).
fn means(p: &Prepared, from_s: f64) -> (DVec3, DVec3, DVec3, DVec3, f64, State) {
    let (mut grf, mut rock, mut applied, mut torque, mut yaw, mut n) =
        (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO, DVec3::ZERO, 0.0, 0.0);
    let from = (from_s * f64::from(p.model.tick_rate_hz)) as u64;
    let state = common::run(p, None, p.script.duration_s, |s| {
        if s.tick > from {
            let snap = &s.snapshot;
            let tip = snap.applied[0].point;
            grf += snap.wheels.iter().map(|w| w.force).sum::<DVec3>();
            rock += snap.rock.force;
            applied += snap.applied[..snap.applied_count]
                .iter()
                .map(|a| a.wrench.force)
                .sum::<DVec3>();
            torque += snap.applied[..snap.applied_count]
                .iter()
                .map(|a| a.wrench.torque)
                .sum::<DVec3>();
            yaw += snap
                .wheels
                .iter()
                .map(|w| (w.point - tip).cross(w.force).z)
                .sum::<f64>();
            n += 1.0;
        }
    });
    (grf / n, rock / n, applied / n, torque / n, yaw / n, state)
}

#[test]
fn a_vertical_preload_unloads_the_wheels_by_the_preload_and_the_drill_torque_reaches_the_ground() {
    let p = common::prepared("rocky8_core_vertical.ron");
    let (grf, rock, tool, torque, yaw, state) = means(&p, 1.5);
    let weight = p.model.weight_n();
    eprintln!(
        "ΣGRF {grf:.3?} N, rock {rock:.3?} N, tool {tool:.3?} N, tool torque {torque:.4?} N·m, ground yaw moment {yaw:.4} N·m"
    );
    // The arm's force control pushes the 50 N preload down the tool axis. The tool's impacts (200 N
    // half-sines of 0.1 ms, 40 per second: a mean of 200·(2/π)·1e-4·40 = 0.509 N) push the tool back up
    // from the rock; the rock's contact carries the rest of the preload.
    let impacts = 200.0 * (2.0 / std::f64::consts::PI) * 1e-4 * 40.0;
    let up = rock.z + tool.z;
    assert!((up - 50.0).abs() < 0.05, "preload reaction {up:.3} N");
    assert!(
        (tool.z - impacts).abs() < 0.05 && (rock.z - (50.0 - impacts)).abs() < 0.05,
        "impacts {:.3} N, rock {:.3} N",
        tool.z,
        rock.z
    );
    assert!(
        (grf.z - (weight - up)).abs() < 0.005 * weight,
        "ΣFz {:.3} N vs m·g − preload {:.3} N",
        grf.z,
        weight - up
    );
    // The drive's reaction torque about the vertical tool axis is balanced by the ground's yaw moment.
    assert!(
        torque.z.abs() > 0.1,
        "the percussive drill turns against the rock: {:.4} N·m",
        torque.z
    );
    assert!(
        (yaw + torque.z).abs() < 0.05 * torque.z.abs(),
        "ground yaw {yaw:.4} N·m vs tool {:.4} N·m",
        torque.z
    );
    assert!(
        !state.events.failed(),
        "50 N vertical coring neither slips nor tips"
    );
}

#[test]
fn horizontal_coring_holds_at_50_n_percussive_and_slips_at_the_155_n_rotary_friction_preload() {
    let p = common::prepared("rocky8_core_horizontal.ron");
    let state = common::run(&p, None, p.script.duration_s, |_| {});
    assert!(
        state.events.slip.is_none(),
        "50 N is below the ≈ 106 N slip force of the reaching arm"
    );
    assert!(
        state.snapshot.rock.in_contact && (state.snapshot.rock.normal_n - 50.0).abs() < 5.0,
        "the tool is still pressed on the rock: {:?}",
        state.snapshot.rock
    );
    let p = common::prepared("rocky8_core_horizontal_rotary.ron");
    let state = common::run(&p, None, p.script.duration_s, |_| {});
    assert!(
        state.events.slip.is_some(),
        "155 N exceeds the ≈ 106 N slip force"
    );
    // The arm followed the sliding rover and kept the tool on the rock, but the rock gets no more than
    // the ground can react.
    assert!(
        state.snapshot.rock.in_contact && state.snapshot.rock.normal_n < 0.8 * 155.0,
        "rock contact {:?}",
        state.snapshot.rock
    );
    // The ideal tool force on the extended arm under the joint PD: the rover slides back and pulls the
    // tool out of the hole, and the tool's load is gone.
    let p = common::prepared_from(&common::honeybee_ideal_force(), "honeybee");
    let state = common::run(&p, None, p.script.duration_s, |_| {});
    assert!(state.events.slip.is_some());
    assert_eq!(
        state.snapshot.applied_count, 0,
        "the tool should have left the rock"
    );
}

/// Peak-to-peak and mean of the torque the force–torque sensor reads about the tool axis.
fn sensor_torque(p: &Prepared) -> (f64, f64) {
    let (mut lo, mut hi, mut sum, mut n) = (f64::MAX, f64::MIN, 0.0, 0.0);
    common::run(p, None, p.script.duration_s, |s| {
        if s.time_s(&p.model) > 2.0 {
            let axis = s.snapshot.tool_axis;
            let t = s.snapshot.tool_mount_wrench.torque.dot(axis);
            (lo, hi, sum, n) = (lo.min(t), hi.max(t), sum + t, n + 1.0);
        }
    });
    (hi - lo, sum / n)
}

#[test]
fn the_compliant_mount_lowers_the_torque_swings_the_arm_feels_and_keeps_their_mean() {
    let mounted = common::prepared("rocky8_core_horizontal.ron");
    let mut rigid = common::scenario("rocky8_core_horizontal.ron");
    rigid.tool = rigid.tool.as_ref().map(|spec| spec.with_mount(None));
    let rigid = common::prepared_from(&rigid, "rigid");
    let (swing_m, mean_m) = sensor_torque(&mounted);
    let (swing_r, mean_r) = sensor_torque(&rigid);
    eprintln!(
        "sensor torque about the tool axis: rigid swing {swing_r:.3} N·m mean {mean_r:.4}; mounted swing {swing_m:.3} N·m mean {mean_m:.4}"
    );
    assert!(
        swing_m < 0.5 * swing_r,
        "mount swing {swing_m:.3} vs rigid {swing_r:.3} N·m"
    );
    assert!(
        (mean_m - mean_r).abs() < 0.03 * mean_r.abs(),
        "means {mean_m:.4} vs {mean_r:.4} N·m"
    );
}
