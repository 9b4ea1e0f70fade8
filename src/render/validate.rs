//! Checks on a [`Frame`] before it is drawn: every error names the field and its value. Field names are
//! formatted only when a check fails, so validating a good frame does not allocate.

use std::fmt::Debug;

use glam::Vec3;

use super::RenderError;
use super::frame::{Camera, Frame, Shape};

/// `Ok` if `ok`, else an error naming `field()` and `value`.
fn ensure<F: FnOnce() -> String>(
    ok: bool,
    field: F,
    value: impl Debug,
    reason: &'static str,
) -> Result<(), RenderError> {
    if ok {
        return Ok(());
    }
    Err(RenderError::InvalidFrame {
        field: field(),
        value: format!("{value:?}"),
        reason,
    })
}

fn finite<F: FnOnce() -> String>(field: F, v: Vec3) -> Result<(), RenderError> {
    ensure(v.is_finite(), field, v, "must be finite")
}

fn positive<F: FnOnce() -> String>(field: F, v: f32) -> Result<(), RenderError> {
    ensure(v.is_finite() && v > 0.0, field, v, "must be finite and > 0")
}

fn name(s: &str) -> impl FnOnce() -> String + '_ {
    move || s.to_string()
}

impl Camera {
    /// Checks a free camera: finite eye and target, eye ≠ target, 1° ≤ fov ≤ 170°.
    pub fn validate(&self) -> Result<(), RenderError> {
        if let Camera::Free {
            eye,
            target,
            fov_y_deg,
        } = *self
        {
            finite(name("camera.eye"), eye)?;
            finite(name("camera.target"), target)?;
            ensure(
                eye.distance(target) >= 1e-6,
                name("camera.target"),
                target,
                "must differ from camera.eye",
            )?;
            ensure(
                (1.0..=170.0).contains(&fov_y_deg),
                name("camera.fov_y_deg"),
                fov_y_deg,
                "must be in 1..=170",
            )?;
        }
        Ok(())
    }
}

impl Frame {
    /// Checks every field the renderer relies on; the error names the field and its value.
    pub fn validate(&self) -> Result<(), RenderError> {
        for (i, p) in self.primitives.iter().enumerate() {
            let field = |f: &'static str| move || format!("primitives[{i}].{f}");
            finite(field("position"), p.position)?;
            let rotation_ok = p.rotation.is_finite() && p.rotation.length() >= 1e-6;
            ensure(
                rotation_ok,
                field("rotation"),
                p.rotation,
                "must be a finite non-zero quaternion",
            )?;
            ensure(
                p.color.iter().all(|c| c.is_finite()),
                field("color"),
                p.color,
                "must be finite",
            )?;
            match p.shape {
                Shape::Box { half_extents: h } => {
                    let ok = h.is_finite() && h.min_element() > 0.0;
                    ensure(ok, field("half_extents"), h, "must be finite and > 0")?;
                }
                Shape::Cylinder {
                    radius,
                    half_length,
                } => {
                    positive(field("radius"), radius)?;
                    positive(field("half_length"), half_length)?;
                }
            }
        }
        for (i, a) in self.arrows.iter().enumerate() {
            let field = |f: &'static str| move || format!("arrows[{i}].{f}");
            finite(field("origin"), a.origin)?;
            finite(field("force_n"), a.force_n)?;
        }
        let t = &self.terrain;
        finite(name("terrain.point"), t.point)?;
        let normal_ok = t.normal.is_finite() && t.normal.length() >= 1e-6;
        ensure(
            normal_ok,
            name("terrain.normal"),
            t.normal,
            "must be finite and non-zero",
        )?;
        positive(name("terrain.extent_m"), t.extent_m)?;
        finite(name("focus"), self.focus)?;
        positive(name("force_scale_m_per_n"), self.force_scale_m_per_n)?;
        ensure(
            self.time_s.is_finite(),
            name("time_s"),
            self.time_s,
            "must be finite",
        )?;
        self.camera.validate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::frame::Primitive;
    use glam::Quat;

    #[test]
    fn default_frame_is_valid() {
        assert!(Frame::default().validate().is_ok());
    }

    #[test]
    fn errors_name_the_primitive_field_and_value() {
        let mut frame = Frame::default();
        frame.primitives.push(Primitive {
            shape: Shape::Cylinder {
                radius: 0.1,
                half_length: 0.0,
            },
            position: Vec3::ZERO,
            rotation: Quat::IDENTITY,
            color: [0.5; 3],
        });
        let e = frame.validate().unwrap_err().to_string();
        assert_eq!(
            e,
            "frame primitives[0].half_length = 0.0: must be finite and > 0"
        );
        frame.primitives[0].shape = Shape::Cylinder {
            radius: 0.1,
            half_length: 0.1,
        };
        frame.primitives[0].position.x = f32::NAN;
        let e = frame.validate().unwrap_err().to_string();
        assert_eq!(
            e,
            "frame primitives[0].position = Vec3(NaN, 0.0, 0.0): must be finite"
        );
    }
}
