//! Snapshot tests of rendered *simulation* states (the path `coresim render` and `--frames` take):
//! Model + Snapshot → Frame → image, compared perceptually with `tests/snapshots/sim_*.png`.

use crate::common;

use coresim::math::DVec3;
use coresim::render::compare::{Tolerance, compare};
use coresim::render::extract::Extractor;
use coresim::render::{Camera, CameraPreset, Frame};
use coresim::runtime::Prepared;
use coresim::sim::snapshot::Snapshot;

use common::render::{check_snapshot, renderer};

/// The snapshot at `seconds`, with an optional backward push at the tool tip (N).
fn simulated(p: &Prepared, push_n: Option<f64>, seconds: f64) -> Snapshot {
    let push = push_n.map(|f| common::tool_push(DVec3::new(-f, 0.0, 0.0)));
    common::run(p, push, seconds, |_| {}).snapshot
}

fn frame(p: &Prepared, snap: &Snapshot, preset: CameraPreset) -> Frame {
    Extractor::new(&p.model, &p.start.snapshot).frame(&p.model, snap, Camera::Preset(preset))
}

#[test]
fn sim_rover_at_rest() {
    let model = common::prepared("rocky8_flat.ron");
    let snap = simulated(&model, None, 1.0);
    assert!(snap.wheels.iter().all(|w| !w.slipping));
    check_snapshot(
        "sim_rover_at_rest",
        &frame(&model, &snap, CameraPreset::Iso),
    );
}

#[test]
fn sim_arm_extended_with_grf_arrows_and_push() {
    let model = common::prepared("rocky8_flat.ron");
    let snap = simulated(&model, Some(80.0), 3.0);
    let f = frame(&model, &snap, CameraPreset::Iso);
    assert_eq!(
        f.arrows.len(),
        13,
        "six ground reaction normal and six friction components, and the push"
    );
    check_snapshot("sim_arm_extended_push", &f);
}

#[test]
fn sim_mid_slip_wheels_turn_red_and_a_grey_wheel_fails_the_comparison() {
    let model = common::prepared("rocky8_flat.ron");
    let snap = simulated(&model, Some(140.0), 2.6);
    assert!(
        snap.wheels.iter().filter(|w| w.slipping).count() >= 2,
        "mid-slip: {:?}",
        snap.wheels.iter().map(|w| w.slipping).collect::<Vec<_>>()
    );
    let f = frame(&model, &snap, CameraPreset::Side);
    let reference = check_snapshot("sim_mid_slip", &f);
    // The same frame with the slipping wheels painted as if they held must not pass.
    let mut wrong = f.clone();
    for p in &mut wrong.primitives {
        if p.color == coresim::render::palette::SLIPPING {
            p.color = coresim::render::palette::WHEEL;
        }
    }
    let c = compare(
        &reference,
        &renderer().render(&wrong).expect("render"),
        &Tolerance::default(),
    )
    .expect("same size");
    assert!(
        !c.passes(&Tolerance::default()),
        "grey instead of red wheels passed: {} px over",
        c.pixels_over
    );
    // And with the ground reaction arrows gone.
    let mut no_arrows = f.clone();
    no_arrows
        .arrows
        .retain(|a| a.kind != coresim::render::ArrowKind::GroundReaction);
    let c = compare(
        &reference,
        &renderer().render(&no_arrows).expect("render"),
        &Tolerance::default(),
    )
    .expect("same size");
    assert!(
        !c.passes(&Tolerance::default()),
        "missing GRF arrows passed: {} px over",
        c.pixels_over
    );
}

#[test]
fn sim_on_the_25_degree_slope() {
    let model = common::prepared("rocky8_slope25_vk2.ron");
    let snap = simulated(&model, None, 1.0);
    check_snapshot(
        "sim_slope_25deg_vk2",
        &frame(&model, &snap, CameraPreset::Side),
    );
}
