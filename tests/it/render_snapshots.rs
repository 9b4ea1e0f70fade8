//! Snapshot tests of hand-built rover scenes against `tests/snapshots/*.png`, and proof that the comparison
//! fails when the picture is wrong (a missing arrow, a wheel of the wrong colour).

use crate::common;

use std::path::Path;

use coresim::render::compare::{Tolerance, compare};
use coresim::render::demo::{ArmPose, RoverScene};
use coresim::render::snapshot::SNAPSHOT_DIR;
use coresim::render::{Camera, CameraPreset, Frame, Image};

use common::render::{check_snapshot, renderer};

fn render(frame: &Frame) -> Image {
    renderer().render(frame).unwrap()
}

fn scene_at_rest() -> RoverScene {
    RoverScene {
        time_s: 0.0,
        ..RoverScene::default()
    }
}

fn scene_arm_extended() -> RoverScene {
    RoverScene {
        arm: ArmPose::Horizontal,
        tool_force_n: 60.0,
        time_s: 12.5,
        ..RoverScene::default()
    }
}

fn scene_two_slipping() -> RoverScene {
    let mut slipping = [false; 6];
    slipping[0] = true; // lf
    slipping[2] = true; // lr
    RoverScene {
        arm: ArmPose::ToolDown,
        tool_force_n: 60.0,
        slipping,
        time_s: 3.25,
        ..RoverScene::default()
    }
}

fn scene_slope() -> RoverScene {
    RoverScene {
        arm: ArmPose::ToolDown,
        slope_deg: 25.0,
        camera: Camera::Preset(CameraPreset::Side),
        time_s: 7.0,
        ..RoverScene::default()
    }
}

fn check(name: &str, scene: RoverScene) {
    check_snapshot(name, &scene.frame());
}

#[test]
fn snapshot_rover_at_rest() {
    check("rover_at_rest", scene_at_rest());
}

#[test]
fn snapshot_arm_extended_with_grf_arrows() {
    check("arm_extended_grf", scene_arm_extended());
}

#[test]
fn snapshot_two_red_wheels() {
    check("two_red_wheels", scene_two_slipping());
}

#[test]
fn snapshot_on_25_degree_slope() {
    check("slope_25deg", scene_slope());
}

/// Compares a changed frame with the committed (or, if absent, freshly rendered) reference of `name`.
fn reference(name: &str, scene: &RoverScene) -> Image {
    Image::read_png(&Path::new(SNAPSHOT_DIR).join(format!("{name}.png")))
        .unwrap_or_else(|_| render(&scene.frame()))
}

#[test]
fn comparison_fails_when_one_grf_arrow_is_missing() {
    let scene = scene_arm_extended();
    let mut frame = scene.frame();
    frame.arrows.remove(0); // the left front wheel's ground reaction force
    let tol = Tolerance::default();
    let c = compare(
        &reference("arm_extended_grf", &scene),
        &render(&frame),
        &tol,
    )
    .unwrap();
    eprintln!(
        "missing arrow: {} px over, mean ΔE {}",
        c.pixels_over, c.mean_delta_e
    );
    assert!(
        !c.passes(&tol),
        "a missing arrow must fail: {} px over, mean ΔE {}",
        c.pixels_over,
        c.mean_delta_e
    );
}

#[test]
fn comparison_fails_when_a_wheel_has_the_wrong_colour() {
    let scene = scene_two_slipping();
    let mut frame = scene.frame();
    frame.primitives[2].color = [0.20, 0.20, 0.22]; // lr drawn as not slipping
    let tol = Tolerance::default();
    let c = compare(&reference("two_red_wheels", &scene), &render(&frame), &tol).unwrap();
    eprintln!(
        "wrong wheel colour: {} px over, mean ΔE {}",
        c.pixels_over, c.mean_delta_e
    );
    assert!(
        !c.passes(&tol),
        "a grey wheel instead of a red one must fail: {} px over",
        c.pixels_over
    );
}

#[test]
fn same_frame_twice_gives_identical_bytes() {
    let frame = scene_two_slipping().frame();
    let (a, b) = (render(&frame), render(&frame));
    assert_eq!(a.rgba.len(), 640 * 480 * 4);
    assert!(a == b, "two renders of one frame differ");
}
