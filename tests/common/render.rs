//! Rendering helpers: one renderer per test binary, snapshot checks of rendered frames, and pixel counts
//! around a projected point.

use std::sync::{Mutex, MutexGuard, OnceLock};

use coresim::render::camera::ViewCamera;
use coresim::render::snapshot::assert_snapshot;
use coresim::render::{Frame, Image, Renderer};
use glam::Vec3;

/// Width of the images [`renderer`] draws, px.
pub const WIDTH: u32 = 640;
/// Height of the images [`renderer`] draws, px.
pub const HEIGHT: u32 = 480;

/// One [`WIDTH`]×[`HEIGHT`] renderer for the whole test binary (opening an adapter takes longer than a
/// frame); it names the adapter once, when it opens it.
pub fn renderer() -> MutexGuard<'static, Renderer> {
    static R: OnceLock<Mutex<Renderer>> = OnceLock::new();
    R.get_or_init(|| {
        let r = Renderer::new(WIDTH, HEIGHT).expect("a Vulkan or GL adapter (lavapipe is enough)");
        let info = r.adapter_info();
        eprintln!(
            "adapter: {} ({:?}, {:?}), {}x MSAA",
            info.name,
            info.backend,
            info.device_type,
            r.samples()
        );
        Mutex::new(r)
    })
    .lock()
    .unwrap_or_else(|e| e.into_inner())
}

/// Renders `frame` with [`renderer`] and checks it against `tests/snapshots/<name>.png`
/// ([`assert_snapshot`]: panics on a mismatch); returns the image.
pub fn check_snapshot(name: &str, frame: &Frame) -> Image {
    let image = renderer().render(frame).expect("render");
    assert_snapshot(name, &image);
    image
}

/// Pixels of `image` (a render of `frame`) that satisfy `pred`, in the (2r+1)² square centred on the
/// pixel that `world` projects into.
pub fn count_near(
    image: &Image,
    frame: &Frame,
    world: Vec3,
    r: i32,
    pred: impl Fn([u8; 4]) -> bool,
) -> usize {
    let p = ViewCamera::new(frame, image.width, image.height)
        .project(world)
        .expect("point in front of the camera");
    let (cx, cy) = (p.x.floor() as i32, p.y.floor() as i32);
    (cy - r..=cy + r)
        .flat_map(|y| (cx - r..=cx + r).map(move |x| (x, y)))
        .filter(|&(x, y)| x >= 0 && y >= 0)
        .filter(|&(x, y)| image.pixel(x as u32, y as u32).is_some_and(&pred))
        .count()
}
