//! The Mars scene: heightfield and rocks drawn as meshes, ground reaction forces as normal and friction
//! components beside each tread, a marker on a lifted wheel, and a world-fixed camera that shows a
//! slide. Snapshots in `tests/snapshots/terrain_*.png`.

use crate::common;

use coresim::math::DVec3;
use coresim::render::camera::ViewCamera;
use coresim::render::extract::Extractor;
use coresim::render::palette::LIFTED;
use coresim::render::{ArrowKind, Camera, CameraPreset, Frame};
use coresim::runtime::Prepared;
use coresim::sim::snapshot::Snapshot;

use common::render::{HEIGHT, WIDTH, check_snapshot, count_near, renderer};

fn frame(p: &Prepared, snap: &Snapshot, camera: Camera) -> Frame {
    Extractor::new(&p.model, &p.start.snapshot).frame(&p.model, snap, camera)
}

#[test]
fn rough_ground_with_rocks_is_drawn_as_a_mesh_with_split_ground_forces() {
    let p = common::prepared("rocky8_rough.ron");
    let snap = common::run(&p, None, 1.0, |_| {}).snapshot;
    let f = frame(&p, &snap, Camera::Preset(CameraPreset::Iso));
    let ground = f.ground.as_ref().expect("a ground mesh");
    assert!(ground.replaces_plane);
    // Every wheel: a normal arrow along its contact normal and a friction arrow across it, both from
    // one point beside the tread (not inside the wheel).
    let normals: Vec<_> = f
        .arrows
        .iter()
        .filter(|a| a.kind == ArrowKind::GroundReaction)
        .collect();
    let frictions: Vec<_> = f
        .arrows
        .iter()
        .filter(|a| a.kind == ArrowKind::GroundFriction)
        .collect();
    assert_eq!((normals.len(), frictions.len()), (6, 6));
    for (w, (n, t)) in normals.iter().zip(&frictions).enumerate() {
        assert_eq!(n.origin, t.origin);
        assert!(n.force_n.dot(t.force_n).abs() < 1e-3 * n.force_n.length_squared().max(1.0));
        let beside = (n.origin.as_dvec3() - snap.wheels[w].point).length();
        assert!(
            beside > 0.5 * p.model.wheels[w].width_m,
            "wheel {w}: arrow inside the tread"
        );
    }
    check_snapshot("terrain_rough", &f);
}

#[test]
fn a_lifted_wheel_is_marked_and_named() {
    // Lifting the tool tip (ahead of the left front wheel) by 120 N raises the left front wheel.
    let p = common::prepared("rocky8_flat.ron");
    let lift = common::tool_push(DVec3::new(0.0, 0.0, 120.0));
    let snap = common::run(&p, Some(lift), 2.6, |_| {}).snapshot;
    assert!(!snap.wheels[0].in_contact, "lf must be off the ground");
    let f = frame(&p, &snap, Camera::Preset(CameraPreset::Iso));
    assert!(
        f.overlay_lines.iter().any(|l| l.contains("lifted: lf")),
        "{:?}",
        f.overlay_lines
    );
    let marker = f
        .primitives
        .iter()
        .find(|q| q.color == LIFTED)
        .expect("a marker");
    let image = renderer().render(&f).expect("render");
    let yellow = |px: [u8; 4]| px[0] > 200 && px[1] > 170 && px[2] < 90;
    let n = count_near(&image, &f, marker.position, 4, yellow);
    assert!(n >= 20, "only {n} yellow pixels at the marker");
}

#[test]
fn the_world_camera_stays_put_while_the_rover_slides_through_the_picture() {
    let p = common::prepared("rocky8_flat.ron");
    let push = common::tool_push(DVec3::new(-160.0, 0.0, 0.0));
    let snap = common::run(&p, Some(push), 3.0, |_| {}).snapshot;
    let world = frame(&p, &snap, Camera::Preset(CameraPreset::World));
    let start = frame(&p, &p.start.snapshot, Camera::Preset(CameraPreset::World));
    let (a, b) = (
        ViewCamera::new(&world, WIDTH, HEIGHT),
        ViewCamera::new(&start, WIDTH, HEIGHT),
    );
    assert_eq!(a.eye, b.eye, "the world camera moved");
    let moved = world.focus - start.focus;
    assert!(moved.length() > 0.05, "the rover slid only {moved}");
    // The rover's centre has moved across the image; the legend says how far.
    let (pa, pb) = (
        a.project(world.focus).unwrap(),
        b.project(start.focus).unwrap(),
    );
    assert!(pa.distance(pb) > 10.0, "{pa} vs {pb}");
    // `focus` is the chassis plus a fixed offset: its horizontal motion is the chassis's.
    let readout = format!("moved {:.1} mm", 1e3 * moved.truncate().length());
    assert!(
        world.overlay_lines.iter().any(|l| l.ends_with(&readout)),
        "{:?} lacks {readout}",
        world.overlay_lines
    );
    check_snapshot("terrain_world_camera_slide", &world);
}

#[test]
fn coring_a_terrain_rock_draws_the_rock_once_and_its_push_on_the_tool_in_magenta() {
    let p = common::prepared("rocky8_core_vertical.ron");
    let snap = common::run(&p, None, 2.0, |_| {}).snapshot;
    let f = frame(&p, &snap, Camera::Preset(CameraPreset::Side));
    // The cored block is drawn with the ground (a mesh), not again as a primitive of its own.
    assert!(f.ground.is_some(), "the terrain rock is in the ground mesh");
    assert!(
        !f.primitives
            .iter()
            .any(|q| q.color == coresim::render::palette::ROCK),
        "the rock is drawn twice"
    );
    let rock = f
        .arrows
        .iter()
        .find(|a| a.kind == ArrowKind::RockReaction)
        .expect("an arrow for the rock's push on the tool");
    assert!(
        (rock.origin.as_dvec3() - snap.rock.point).length() < 1e-6 && rock.force_n.z > 49.0,
        "{rock:?}"
    );
    let image = check_snapshot("terrain_coring", &f);
    // Magenta where the arrow's middle projects (it shows through the tool). The snapshot was accepted
    // by looking at it: the block under the tool, the arrow up the tool, the legend's "rock on tool".
    let mid = rock.origin + rock.force_n * (0.5 * f.force_scale_m_per_n);
    // Magenta seen through the yellow tool is about (191, 105, 124): red, and more blue than green,
    // which neither the tool, the regolith (r > g > b) nor the grey rock has.
    let magenta = |px: [u8; 4]| px[0] > 150 && i32::from(px[2]) > i32::from(px[1]) + 10;
    let n = count_near(&image, &f, mid, 4, magenta);
    assert!(n >= 5, "only {n} magenta pixels at the rock arrow's middle");
}
