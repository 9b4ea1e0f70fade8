//! What the window adds to the extracted frame: the ground reaction arrows as chosen (total, normal and
//! friction apart, none) and the drag's spring line and proxy.

use glam::Vec3;

use crate::render::{Arrow, ArrowKind, Frame, Primitive, Shape};

/// Colour of the drag's spring line and proxy, sRGB.
const DRAG_COLOR: [f32; 3] = [1.0, 0.85, 0.1];

/// Ground reaction arrows shown (G cycles them: total → normal and friction apart → off).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GrfMode {
    /// One arrow per wheel in contact: the whole ground reaction force (blue).
    Total,
    /// The extractor's pair per wheel in contact: the normal part (blue) and the friction part (green).
    /// The window starts here, as the offscreen frames and the legend draw it.
    Split,
    /// No ground reaction arrows.
    Off,
}

/// Sets the frame's ground reaction arrows as `mode` says. The extractor draws each contact as its
/// normal part ([`ArrowKind::GroundReaction`]) and friction part ([`ArrowKind::GroundFriction`]) from
/// one origin beside the tread: `Split` keeps them, `Total` merges each pair into one
/// `GroundReaction` arrow of their sum, `Off` removes both.
pub fn ground_arrows(frame: &mut Frame, mode: GrfMode) {
    let ground = |a: &Arrow| {
        matches!(
            a.kind,
            ArrowKind::GroundReaction | ArrowKind::GroundFriction
        )
    };
    match mode {
        GrfMode::Split => {}
        GrfMode::Off => frame.arrows.retain(|a| !ground(a)),
        GrfMode::Total => {
            let mut merged: Vec<Arrow> = Vec::with_capacity(frame.arrows.len());
            for a in frame.arrows.drain(..) {
                let pair = merged
                    .iter_mut()
                    .rev()
                    .find(|m| ground(m) && ground(&a) && m.kind != a.kind && m.origin == a.origin);
                match pair {
                    Some(m) => {
                        m.force_n += a.force_n;
                        m.kind = ArrowKind::GroundReaction;
                    }
                    None => merged.push(a),
                }
            }
            frame.arrows = merged;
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
    use crate::input::program::{LoadPoint, Program};
    use crate::math::DVec3;
    use crate::render::extract::Extractor;
    use crate::render::{Camera, CameraPreset};

    fn ground(frame: &Frame, kind: ArrowKind) -> Vec<Arrow> {
        frame
            .arrows
            .iter()
            .filter(|a| a.kind == kind)
            .copied()
            .collect()
    }

    #[test]
    fn each_mode_draws_what_it_says_on_an_extracted_frame() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("assets/scenarios/rocky8_flat.ron");
        let p = crate::runtime::prepare_file(&path).unwrap();
        // 0.3 s under a sideways push on the chassis, so every contact has a friction part.
        let push = Program::ramp_hold(LoadPoint::Chassis, DVec3::new(-40.0, 15.0, 0.0), 0.0, 0.1);
        let mut state = p.start.clone();
        let mut sources: Vec<Box<dyn crate::runtime::ForceSource>> =
            vec![Box::new(crate::runtime::ProgramSource(push))];
        crate::runtime::simulate(&p.model, &mut state, &mut sources, 300, |_| {}).unwrap();
        let snap = &state.snapshot;
        let contacts: Vec<_> = snap.wheels.iter().filter(|w| w.in_contact).collect();
        assert_eq!(contacts.len(), 6, "the rover stands on its six wheels");
        let extracted =
            Extractor::new(&p.model, snap).frame(&p.model, snap, Camera::Preset(CameraPreset::Iso));
        let others = |f: &Frame| {
            f.arrows
                .iter()
                .filter(|a| {
                    !matches!(
                        a.kind,
                        ArrowKind::GroundReaction | ArrowKind::GroundFriction
                    )
                })
                .count()
        };
        assert_eq!(
            others(&extracted),
            1,
            "the push's arrow, which no mode touches"
        );

        // Split: the extractor's frame as it is, one normal and one friction arrow per contact.
        let mut split = extracted.clone();
        ground_arrows(&mut split, GrfMode::Split);
        assert_eq!(split, extracted);
        let (normal, friction) = (
            ground(&split, ArrowKind::GroundReaction),
            ground(&split, ArrowKind::GroundFriction),
        );
        assert_eq!((normal.len(), friction.len()), (6, 6));
        assert!(
            friction.iter().all(|f| f.force_n.length() > 0.1),
            "{friction:?}"
        );

        // Total: one arrow per contact, from the same origin, of the whole ground reaction force.
        let mut total = extracted.clone();
        ground_arrows(&mut total, GrfMode::Total);
        let t = ground(&total, ArrowKind::GroundReaction);
        assert_eq!(t.len(), 6);
        assert!(ground(&total, ArrowKind::GroundFriction).is_empty());
        for ((a, n), w) in t.iter().zip(&normal).zip(&contacts) {
            assert_eq!(a.origin, n.origin);
            let want = w.force.as_vec3();
            assert!(
                (a.force_n - want).length() <= 1e-5 * want.length(),
                "{:?} vs {want:?}",
                a.force_n
            );
        }
        assert_eq!(others(&total), 1);

        // Off: no ground arrows of either kind; the rest stays.
        let mut off = extracted.clone();
        ground_arrows(&mut off, GrfMode::Off);
        assert!(ground(&off, ArrowKind::GroundReaction).is_empty());
        assert!(ground(&off, ArrowKind::GroundFriction).is_empty());
        assert_eq!((others(&off), off.arrows.len()), (1, 1));
    }
}
