//! Allocation behaviour of a frame: validating a good frame allocates nothing, and once the buffers have
//! grown, the number of heap allocations per rendered frame does not depend on how many primitives and
//! arrows it holds (wgpu allocates a fixed amount per submission; the renderer's own per-body work does not).

use crate::common;

use coresim::render::demo::{ArmPose, RoverScene};
use coresim::render::{Frame, Image, Renderer};

use common::counting_alloc::allocations_during;

fn allocations(f: impl FnOnce()) -> usize {
    allocations_during(f).0
}

/// The demo scene with its bodies and arrows repeated `copies` times side by side (1.5 m apart).
fn crowd(copies: usize) -> Frame {
    let one = RoverScene {
        arm: ArmPose::Horizontal,
        tool_force_n: 60.0,
        ..RoverScene::default()
    }
    .frame();
    let mut frame = one.clone();
    for k in 1..copies {
        let shift = glam::Vec3::new(0.0, 1.5 * k as f32, 0.0);
        frame
            .primitives
            .extend(one.primitives.iter().map(|p| coresim::render::Primitive {
                position: p.position + shift,
                ..*p
            }));
        frame
            .arrows
            .extend(one.arrows.iter().map(|a| coresim::render::Arrow {
                origin: a.origin + shift,
                ..*a
            }));
    }
    frame
}

#[test]
fn per_frame_allocations_do_not_grow_with_the_number_of_bodies() {
    let (small, large) = (crowd(1), crowd(10));
    assert!(large.primitives.len() >= 10 * small.primitives.len());
    assert_eq!(
        allocations(|| large.validate().unwrap()),
        0,
        "validating a good frame allocated"
    );

    let mut renderer =
        Renderer::new(640, 480).expect("a Vulkan or GL adapter (lavapipe is enough)");
    let mut image = Image::filled(640, 480, [0; 4]);
    for frame in [&large, &small, &large, &small] {
        renderer.render_into(frame, &mut image).unwrap(); // grow buffers and glyph cache
    }
    let count = |frame: &Frame, renderer: &mut Renderer, image: &mut Image| {
        (0..5)
            .map(|_| allocations(|| renderer.render_into(frame, image).unwrap()))
            .min()
            .unwrap()
    };
    let a_small = count(&small, &mut renderer, &mut image);
    let a_large = count(&large, &mut renderer, &mut image);
    eprintln!(
        "allocations per frame: {} bodies → {a_small}, {} bodies → {a_large}",
        small.primitives.len(),
        large.primitives.len()
    );
    assert_eq!(
        a_small, a_large,
        "allocations grew with the number of bodies"
    );
}
