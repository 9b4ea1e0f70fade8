//! What the window adds to the extracted frame: the ground reaction arrows as chosen (total, normal and
//! friction apart, none) and the drag's spring line and proxy.

use glam::Vec3;

use crate::render::{Arrow, ArrowKind, Frame, Primitive, Shape};
use crate::sim::snapshot::Snapshot;

/// Colour of the drag's spring line and proxy, sRGB.
const DRAG_COLOR: [f32; 3] = [1.0, 0.85, 0.1];

/// Ground reaction arrows shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GrfMode {
    Total,
    Split,
    Off,
}

/// Replaces the frame's ground reaction arrows as `mode` says: `Split` draws each contact's normal part
/// (`normal · normal_n`) and its friction part (the rest) as two arrows.
pub fn ground_arrows(frame: &mut Frame, snap: &Snapshot, mode: GrfMode) {
    if mode == GrfMode::Total {
        return;
    }
    frame.arrows.retain(|a| a.kind != ArrowKind::GroundReaction);
    if mode == GrfMode::Split {
        for w in snap.wheels.iter().filter(|w| w.in_contact) {
            let normal = w.normal * w.normal_n;
            for f in [normal, w.force - normal] {
                frame
                    .arrows
                    .push(Arrow::from_f64(w.point, f, ArrowKind::GroundReaction));
            }
        }
    }
}

/// The drag's spring line from the grabbed point `at` to the proxy, and the proxy as a small cube.
pub fn spring_line(at: Vec3, proxy: Vec3) -> [Primitive; 2] {
    let d = proxy - at;
    let line = Primitive {
        shape: Shape::Box {
            half_extents: Vec3::new(0.5 * d.length().max(1e-4), 0.004, 0.004),
        },
        position: 0.5 * (at + proxy),
        rotation: glam::Quat::from_rotation_arc(Vec3::X, d.try_normalize().unwrap_or(Vec3::X)),
        color: DRAG_COLOR,
    };
    let marker = Primitive {
        shape: Shape::Box {
            half_extents: Vec3::splat(0.012),
        },
        position: proxy,
        rotation: glam::Quat::IDENTITY,
        color: DRAG_COLOR,
    };
    [line, marker]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec3;

    #[test]
    fn split_arrows_add_up_to_the_ground_reaction() {
        let mut snap = Snapshot::EMPTY;
        snap.wheels[0].in_contact = true;
        snap.wheels[0].normal = DVec3::Z;
        snap.wheels[0].normal_n = 40.0;
        snap.wheels[0].force = DVec3::new(-12.0, 3.0, 40.0);
        let mut frame = Frame::default();
        ground_arrows(&mut frame, &snap, GrfMode::Split);
        assert_eq!(frame.arrows.len(), 2);
        let sum = frame.arrows[0].force_n + frame.arrows[1].force_n;
        assert_eq!(sum, Vec3::new(-12.0, 3.0, 40.0));
        assert_eq!(frame.arrows[0].force_n, Vec3::new(0.0, 0.0, 40.0));
        ground_arrows(&mut frame, &snap, GrfMode::Off);
        assert!(frame.arrows.is_empty());
    }
}
