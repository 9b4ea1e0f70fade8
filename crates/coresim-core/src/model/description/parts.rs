//! A description's values checked one by one: vectors, directions, mass parts and shapes.

use crate::check::Checker;
use crate::math::{DMat3, DVec3};
use crate::model::VisualShape;
use crate::model::mass_props::MassProps;
use crate::scenario::{MassPart, ScenarioError, VisualDescription};

/// A vector field, each component finite.
pub(super) fn vec3(c: &Checker, field: &str, v: [f64; 3]) -> Result<DVec3, ScenarioError> {
    for (i, x) in v.iter().enumerate() {
        c.finite(&format!("{field}[{i}]"), *x)?;
    }
    Ok(DVec3::from_array(v))
}

/// A direction field: finite and not zero, normalised.
pub(super) fn unit(c: &Checker, field: &str, v: [f64; 3]) -> Result<DVec3, ScenarioError> {
    vec3(c, field, v)?
        .try_normalize()
        .ok_or_else(|| c.custom(field, format!("{v:?}"), "must not be zero"))
}

/// A mass part's mass, centre of mass and inertia about it, in its body's frame.
pub(super) fn mass_part(
    c: &Checker,
    field: &str,
    part: &MassPart,
) -> Result<MassProps, ScenarioError> {
    let mass = c.positive(&format!("{field}.mass_kg"), part.mass_kg())?;
    let v3 = |name: &str, v: [f64; 3]| vec3(c, &format!("{field}.{name}"), v);
    Ok(match part {
        MassPart::Inertial {
            com_m,
            inertia_kgm2,
            ..
        } => {
            let i = DMat3::from_cols_array_2d(inertia_kgm2);
            let entries = i.to_cols_array();
            let largest = entries.iter().map(|x| x.abs()).fold(0.0, f64::max);
            let asymmetry = (i - i.transpose())
                .to_cols_array()
                .iter()
                .map(|x| x.abs())
                .fold(0.0, f64::max);
            let symmetric = asymmetry <= 1e-12 * largest;
            let zero = entries.iter().all(|x| *x == 0.0);
            let definite = {
                // Sylvester: the leading minors of a symmetric positive-definite matrix are positive.
                let a = inertia_kgm2;
                let m1 = a[0][0];
                let m2 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
                m1 > 0.0 && m2 > 0.0 && i.determinant() > 0.0
            };
            if !entries.iter().all(|x| x.is_finite()) || !symmetric || !(zero || definite) {
                return Err(c.custom(
                    &format!("{field}.inertia_kgm2"),
                    format!("{inertia_kgm2:?}"),
                    "must be symmetric and positive definite (or all zero for a point mass)",
                ));
            }
            MassProps {
                mass,
                com: v3("com_m", *com_m)?,
                inertia: i,
            }
        }
        MassPart::Box {
            center_m, size_m, ..
        } => {
            for (i, s) in size_m.iter().enumerate() {
                c.positive(&format!("{field}.size_m[{i}]"), *s)?;
            }
            MassProps::boxed(mass, v3("center_m", *center_m)?, *size_m)
        }
        MassPart::Cylinder {
            center_m,
            axis,
            radius_m,
            length_m,
            ..
        } => {
            let a = unit(c, &format!("{field}.axis"), *axis)?;
            MassProps::cylinder(
                mass,
                v3("center_m", *center_m)?,
                a,
                c.positive(&format!("{field}.radius_m"), *radius_m)?,
                c.positive(&format!("{field}.length_m"), *length_m)?,
            )
        }
        MassPart::PointMasses { points_m, .. } => {
            if points_m.is_empty() {
                return Err(c.custom(
                    &format!("{field}.points_m"),
                    "[]",
                    "needs at least one point",
                ));
            }
            let points = points_m
                .iter()
                .enumerate()
                .map(|(k, p)| v3(&format!("points_m[{k}]"), *p))
                .collect::<Result<Vec<_>, _>>()?;
            MassProps::point_masses(mass, &points)
        }
    })
}

pub(super) fn visual(
    c: &Checker,
    field: &str,
    v: &VisualDescription,
) -> Result<VisualShape, ScenarioError> {
    let v3 = |name: &str, x: [f64; 3]| vec3(c, &format!("{field}.{name}"), x);
    Ok(match v {
        VisualDescription::Box {
            center_m,
            half_extents_m,
        } => VisualShape::Box {
            center: v3("center_m", *center_m)?,
            half_extents: v3("half_extents_m", *half_extents_m)?,
        },
        VisualDescription::Cylinder {
            center_m,
            axis,
            radius_m,
            half_length_m,
        } => VisualShape::Cylinder {
            center: v3("center_m", *center_m)?,
            axis: unit(c, &format!("{field}.axis"), *axis)?,
            radius: c.positive(&format!("{field}.radius_m"), *radius_m)?,
            half_length: c.positive(&format!("{field}.half_length_m"), *half_length_m)?,
        },
        VisualDescription::Segment {
            from_m,
            to_m,
            radius_m,
        } => VisualShape::Segment {
            from: v3("from_m", *from_m)?,
            to: v3("to_m", *to_m)?,
            radius: c.positive(&format!("{field}.radius_m"), *radius_m)?,
        },
    })
}
