//! Checks on a [`Frame`] before it is drawn, with the one [`Checker`]: every error names the frame,
//! the field's path and its value. Paths are written only when a check fails, so validating a good
//! frame does not allocate.

use glam::Vec3;

use super::RenderError;
use super::frame::{Camera, Frame, Shape};
use coresim_core::check::{Checker, FieldError};

/// What errors name as the values' origin.
const ORIGIN: &str = "frame";

fn finite(c: &Checker, field: &str, v: Vec3) -> Result<(), FieldError> {
    c.ensure(v.is_finite(), field, v, "must be finite")
}

fn positive(c: &Checker, field: &str, v: f32) -> Result<(), FieldError> {
    c.ensure(v.is_finite() && v > 0.0, field, v, "must be finite and > 0")
}

impl Camera {
    /// Checks a free camera: finite eye and target, eye ≠ target, 1° ≤ fov ≤ 170°.
    pub fn validate(&self) -> Result<(), RenderError> {
        Ok(self.check(&Checker::new(ORIGIN).at("camera"))?)
    }

    fn check(&self, c: &Checker) -> Result<(), FieldError> {
        if let Camera::Free {
            eye,
            target,
            fov_y_deg,
        } = *self
        {
            finite(c, "eye", eye)?;
            finite(c, "target", target)?;
            c.ensure(
                eye.distance(target) >= 1e-6,
                "target",
                target,
                "must differ from camera.eye",
            )?;
            c.ensure(
                (1.0..=170.0).contains(&fov_y_deg),
                "fov_y_deg",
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
        Ok(self.check(&Checker::new(ORIGIN))?)
    }

    fn check(&self, c: &Checker) -> Result<(), FieldError> {
        let primitives = c.at("primitives");
        for (i, p) in self.primitives.iter().enumerate() {
            let c = primitives.index(i);
            finite(&c, "position", p.position)?;
            let rotation_ok = p.rotation.is_finite() && p.rotation.length() >= 1e-6;
            c.ensure(
                rotation_ok,
                "rotation",
                p.rotation,
                "must be a finite non-zero quaternion",
            )?;
            c.ensure(
                p.color.iter().all(|v| v.is_finite()),
                "color",
                p.color,
                "must be finite",
            )?;
            match p.shape {
                Shape::Box { half_extents: h } => {
                    let ok = h.is_finite() && h.min_element() > 0.0;
                    c.ensure(ok, "half_extents", h, "must be finite and > 0")?;
                }
                Shape::Cylinder {
                    radius,
                    half_length,
                } => {
                    positive(&c, "radius", radius)?;
                    positive(&c, "half_length", half_length)?;
                }
            }
        }
        let arrows = c.at("arrows");
        for (i, a) in self.arrows.iter().enumerate() {
            let c = arrows.index(i);
            finite(&c, "origin", a.origin)?;
            finite(&c, "force_n", a.force_n)?;
        }
        let t = &self.terrain;
        finite(c, "terrain.point", t.point)?;
        let normal_ok = t.normal.is_finite() && t.normal.length() >= 1e-6;
        c.ensure(
            normal_ok,
            "terrain.normal",
            t.normal,
            "must be finite and non-zero",
        )?;
        positive(c, "terrain.extent_m", t.extent_m)?;
        finite(c, "focus", self.focus)?;
        positive(c, "force_scale_m_per_n", self.force_scale_m_per_n)?;
        c.ensure(
            self.time_s.is_finite(),
            "time_s",
            self.time_s,
            "must be finite",
        )?;
        self.camera.check(&c.at("camera"))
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
            "frame: field `primitives[0].half_length` = 0.0: must be finite and > 0"
        );
        frame.primitives[0].shape = Shape::Cylinder {
            radius: 0.1,
            half_length: 0.1,
        };
        frame.primitives[0].position.x = f32::NAN;
        let e = frame.validate().unwrap_err().to_string();
        assert_eq!(
            e,
            "frame: field `primitives[0].position` = Vec3(NaN, 0.0, 0.0): must be finite"
        );
    }
}
