//! Visible truths checked directly on rendered pixels: force arrows are blue/orange where they project,
//! slipping wheels are red, the legend is drawn, hidden arrows still show; and the errors a user meets.

use crate::common;

use coresim::render::camera::ViewCamera;
use coresim::render::demo::{ArmPose, RoverScene};
use coresim::render::{Arrow, ArrowKind, Frame, RenderError, RenderOptions, Renderer};
use glam::Vec3;

use common::render::{HEIGHT as H, WIDTH as W, count_near, renderer};

fn blue(p: [u8; 4]) -> bool {
    p[2] as i32 > p[0] as i32 + 60 && p[2] as i32 > p[1] as i32 + 40
}

fn orange(p: [u8; 4]) -> bool {
    p[0] > 180 && (p[1] as i32) < p[0] as i32 - 50 && (p[2] as i32) < 60
}

fn red(p: [u8; 4]) -> bool {
    p[0] as i32 > p[1] as i32 + 80 && p[0] as i32 > p[2] as i32 + 80
}

/// A point a share `t` along the drawn arrow.
fn along(frame: &Frame, arrow: &Arrow, t: f32) -> Vec3 {
    arrow.origin + arrow.force_n * frame.force_scale_m_per_n * t
}

#[test]
fn grf_arrows_are_blue_where_they_project_and_the_applied_force_orange() {
    let frame = RoverScene {
        arm: ArmPose::Horizontal,
        tool_force_n: 60.0,
        ..RoverScene::default()
    }
    .frame();
    let image = renderer().render(&frame).unwrap();
    // Near the head of the left-front and left-middle wheels' arrows (above the wheels, unoccluded).
    for i in [0, 1] {
        let a = &frame.arrows[i];
        assert_eq!(a.kind, ArrowKind::GroundReaction);
        let n = count_near(&image, &frame, along(&frame, a, 0.85), 3, blue);
        assert!(n >= 5, "arrow {i}: only {n} blue pixels near its head");
    }
    let applied = frame
        .arrows
        .iter()
        .find(|a| a.kind == ArrowKind::Applied)
        .unwrap();
    let n = count_near(&image, &frame, along(&frame, applied, 0.5), 3, orange);
    assert!(
        n >= 5,
        "applied force: only {n} orange pixels at its middle"
    );
    // And no blue far from any arrow: the terrain in the bottom-right corner.
    let corner = (600..640).flat_map(|x| (440..480).map(move |y| (x, y)));
    assert_eq!(
        corner
            .filter(|&(x, y)| blue(image.pixel(x, y).unwrap()))
            .count(),
        0
    );
}

#[test]
fn slipping_wheels_are_red_and_others_are_not() {
    let mut slipping = [false; 6];
    slipping[0] = true;
    let frame = RoverScene {
        slipping,
        grf_arrows: false,
        ..RoverScene::default()
    }
    .frame();
    let image = renderer().render(&frame).unwrap();
    // The outer (+y) face centre of the left wheels faces the iso camera.
    let face = |i: usize| frame.primitives[i].position + Vec3::new(0.0, 0.062, 0.0);
    assert!(
        count_near(&image, &frame, face(0), 2, red) >= 20,
        "lf should be red"
    );
    assert_eq!(
        count_near(&image, &frame, face(1), 2, red),
        0,
        "lm should not be red"
    );
}

#[test]
fn legend_is_drawn_top_left_with_white_text_on_a_darker_panel() {
    let frame = RoverScene {
        time_s: 42.0,
        ..RoverScene::default()
    }
    .frame();
    let image = renderer().render(&frame).unwrap();
    let region = |x0, x1, y0, y1| (x0..x1).flat_map(move |x| (y0..y1).map(move |y| (x, y)));
    let white = region(10, 170, 10, 90)
        .filter(|&(x, y)| image.pixel(x, y).unwrap()[..3].iter().all(|c| *c > 220))
        .count();
    assert!(white > 150, "only {white} text pixels in the legend");
    let luma = |(x, y): (u32, u32)| {
        image.pixel(x, y).unwrap()[..3]
            .iter()
            .map(|c| *c as u32)
            .sum::<u32>()
    };
    // The panel's top padding (no text) is darker than the sky just right of the panel.
    assert!(
        luma((100, 10)) + 150 < luma((300, 10)),
        "panel {} vs sky {}",
        luma((100, 10)),
        luma((300, 10))
    );
}

#[test]
fn an_arrow_hidden_inside_a_body_still_shows_through_it() {
    let mut frame = RoverScene {
        grf_arrows: false,
        ..RoverScene::default()
    }
    .frame();
    let chassis = frame.primitives[6].position;
    let without = renderer().render(&frame).unwrap();
    frame.arrows.push(Arrow {
        origin: chassis - Vec3::X * 0.15,
        force_n: Vec3::X * 30.0,
        kind: ArrowKind::GroundReaction,
    });
    let with = renderer().render(&frame).unwrap();
    let p = ViewCamera::new(&frame, W, H).project(chassis).unwrap();
    let (a, b) = (
        without.pixel(p.x as u32, p.y as u32).unwrap(),
        with.pixel(p.x as u32, p.y as u32).unwrap(),
    );
    let blueness = |p: [u8; 4]| p[2] as i32 - p[0] as i32;
    assert!(
        blueness(b) > blueness(a) + 30,
        "hidden arrow not visible: {a:?} → {b:?}"
    );
}

#[test]
fn no_adapter_is_an_error_naming_what_to_install() {
    let none = RenderOptions {
        backends: Some(wgpu::Backends::METAL | wgpu::Backends::DX12),
    };
    let e = Renderer::with_options(W, H, none)
        .err()
        .expect("no Metal/DX12 adapter on Linux")
        .to_string();
    assert!(
        e.contains("apt-get install mesa-vulkan-drivers libegl1 libegl-mesa0 libgl1-mesa-dri"),
        "{e}"
    );
}

#[test]
fn zero_size_is_an_error_naming_the_field() {
    let e = Renderer::new(0, 480).err().unwrap().to_string();
    assert_eq!(e, "image size width = 0: must be in 1..=16384");
}

#[test]
fn invalid_frame_is_an_error_naming_field_and_value() {
    let mut frame = RoverScene::default().frame();
    frame.terrain.normal = Vec3::ZERO;
    let e = renderer().render(&frame).unwrap_err();
    assert!(matches!(e, RenderError::InvalidFrame(_)));
    assert_eq!(
        e.to_string(),
        "frame: field `terrain.normal` = Vec3(0.0, 0.0, 0.0): must be finite and non-zero"
    );
    frame = RoverScene::default().frame();
    frame.force_scale_m_per_n = -0.01;
    let e = renderer().render(&frame).unwrap_err().to_string();
    assert_eq!(
        e,
        "frame: field `force_scale_m_per_n` = -0.01: must be finite and > 0"
    );
}

/// A small box at `position`, red, axis-aligned.
fn red_box(position: Vec3, half: f32) -> coresim::render::Primitive {
    coresim::render::Primitive {
        shape: coresim::render::Shape::Box {
            half_extents: Vec3::splat(half),
        },
        position,
        rotation: glam::Quat::IDENTITY,
        color: [0.9, 0.05, 0.05],
    }
}

#[test]
fn rows_are_unpadded_at_a_width_that_is_not_a_multiple_of_64() {
    // 330 px = 1320 bytes a row, padded to 1536 on readback: a mistake would shear the image.
    let (w, h) = (330, 250);
    let mut r = Renderer::new(w, h).unwrap();
    let mut frame = Frame {
        camera: "top".parse().unwrap(),
        ..Frame::default()
    };
    frame.primitives.push(red_box(frame.focus, 0.08));
    let image = r.render(&frame).unwrap();
    assert_eq!(
        (image.width, image.height, image.rgba.len()),
        (w, h, (w * h * 4) as usize)
    );
    let centre = ViewCamera::new(&frame, w, h).project(frame.focus).unwrap();
    // Centroid of red pixels within 40 px of the centre (the legend's orange swatch is further away).
    let (mut n, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for y in (centre.y as u32 - 40)..(centre.y as u32 + 40) {
        for x in (centre.x as u32 - 40)..(centre.x as u32 + 40) {
            if red(image.pixel(x, y).unwrap()) {
                (n, sx, sy) = (n + 1.0, sx + x as f32, sy + y as f32);
            }
        }
    }
    assert!(n > 100.0, "box not drawn ({n} red pixels)");
    let (cx, cy) = (sx / n + 0.5, sy / n + 0.5);
    assert!(
        (cx - centre.x).abs() < 1.0 && (cy - centre.y).abs() < 1.0,
        "red centroid ({cx}, {cy}) vs {centre}"
    );
}

#[test]
fn frames_with_more_instances_than_the_first_buffer_are_drawn_whole() {
    // 150 boxes in a row along y (the first instance buffer holds 64); the last one must still show.
    let mut frame = Frame {
        camera: "top".parse().unwrap(),
        ..Frame::default()
    };
    for i in 0..150 {
        frame.primitives.push(red_box(
            Vec3::new(0.0, -0.75 + 0.01 * i as f32, 0.05),
            0.004,
        ));
    }
    let last = frame.primitives[149].position;
    let image = renderer().render(&frame).unwrap();
    assert!(
        count_near(&image, &frame, last, 1, red) >= 3,
        "last of 150 boxes missing"
    );
}

#[test]
fn thumbnails_get_no_legend() {
    // Below 320×200 px the legend would hide the scene: the top-left corner shows the Mars sky (sRGB
    // #c4a07a).
    let frame = RoverScene::default().frame();
    let small = Renderer::new(200, 150).unwrap().render(&frame).unwrap();
    let big = renderer().render(&frame).unwrap();
    let sky = [196, 160, 122];
    let near_sky = |p: [u8; 4]| {
        p[..3]
            .iter()
            .zip(sky)
            .all(|(a, b)| (*a as i32 - b).abs() <= 3)
    };
    assert!(
        near_sky(small.pixel(12, 12).unwrap()),
        "{:?}",
        small.pixel(12, 12)
    );
    assert!(
        !near_sky(big.pixel(12, 12).unwrap()),
        "the 640×480 image should have its legend there"
    );
}
