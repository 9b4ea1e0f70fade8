//! Reading the record's input columns back (`coresim run --replay`), and the load point as a field,
//! both ways. The columns themselves are [`super::columns::INPUTS`]: per load slot, per coupling
//! spring, then the generalised forces; empty slots are empty fields. Numbers are Rust's shortest
//! round-trip form, so parsing gives back the same bits.

use std::fmt::Write as _;

use super::columns;
use crate::input::program::{MAX_FORCE_N, MAX_OFFSET_M, MAX_TORQUE_NM};
use crate::math::DVec3;
use crate::model::{LoadPoint, Model};
use crate::sim::{ExternalLoad, Inputs, LoadError, MAX_APPLIED, MAX_SPRINGS, Spring};

/// Fields per load slot and per spring slot, `_at` included.
const PER_LOAD: usize = columns::width(columns::LOAD_FIELDS);
const PER_SPRING: usize = columns::width(columns::SPRING_FIELDS);
/// Number of input columns for `model` (one generalised force per coordinate of its velocity).
pub fn input_columns(model: &Model) -> usize {
    MAX_APPLIED * PER_LOAD + MAX_SPRINGS * PER_SPRING + model.tree.nv()
}

/// Appends where a load acts, as a field, to `out` (allocates nothing beyond `out`'s growth).
pub fn write_point(model: &Model, p: LoadPoint, out: &mut String) {
    let _ = match p {
        LoadPoint::ToolTip => write!(out, "tool"),
        LoadPoint::Chassis => write!(out, "chassis"),
        LoadPoint::Body { body, offset_m } => write!(
            out,
            "body:{}:{}:{}:{}",
            model.bodies[body].name, offset_m.x, offset_m.y, offset_m.z
        ),
        LoadPoint::ContactPatch(w) => write!(out, "patch:{}", model.layout.wheel_names[w]),
    };
}

/// Parses a field written by [`write_point`].
pub fn parse_point(model: &Model, text: &str) -> Option<LoadPoint> {
    let mut parts = text.split(':');
    Some(match parts.next()? {
        "tool" => LoadPoint::ToolTip,
        "chassis" => LoadPoint::Chassis,
        "patch" => LoadPoint::ContactPatch(model.layout.wheel_index(parts.next()?)?),
        "body" => {
            let name = parts.next()?;
            let body = model.bodies.iter().position(|b| b.name == name)?;
            let mut v = [0.0_f64; 3];
            for x in &mut v {
                *x = parts.next()?.parse().ok()?;
            }
            // A NaN or absurd offset is not a point on the body (`input::program::MAX_OFFSET_M`).
            if !v.iter().all(|x| x.abs() <= MAX_OFFSET_M) {
                return None;
            }
            LoadPoint::Body {
                body,
                offset_m: DVec3::from_array(v),
            }
        }
        _ => return None,
    })
}

/// Why a row's input fields could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ParseError {
    #[error("column `{column}` = {value:?}: {reason}")]
    Field {
        column: String,
        value: String,
        reason: &'static str,
    },
    #[error(transparent)]
    Refused(#[from] LoadError),
}

/// Rebuilds the inputs from the input fields `fields` (in [`header`] order).
pub fn parse_fields(model: &Model, fields: &[&str], inputs: &mut Inputs) -> Result<(), ParseError> {
    let bad = |i: usize, reason| ParseError::Field {
        column: columns::names(model, columns::INPUTS.iter()).swap_remove(i),
        value: fields[i].to_string(),
        reason,
    };
    let number = |i: usize| fields[i].parse::<f64>().map_err(|_| bad(i, "not a number"));
    let vec3 =
        |i: usize| Ok::<_, ParseError>(DVec3::new(number(i)?, number(i + 1)?, number(i + 2)?));
    inputs.clear();
    for slot in 0..MAX_APPLIED {
        let i = slot * PER_LOAD;
        if fields[i].is_empty() {
            continue;
        }
        let point = parse_point(model, fields[i]).ok_or_else(|| bad(i, "not a load point"))?;
        let force = vec3(i + 1)?;
        let torque = vec3(i + 4)?;
        if !force.is_finite() || force.length() > MAX_FORCE_N {
            return Err(bad(
                i + 1,
                "a force beyond 1e5 N (the bound on every applied force)",
            ));
        }
        if !torque.is_finite() || torque.length() > MAX_TORQUE_NM {
            return Err(bad(
                i + 4,
                "a torque beyond 1e4 N·m (the bound on every applied torque)",
            ));
        }
        inputs.push(ExternalLoad {
            point,
            force,
            torque,
        })?;
    }
    for slot in 0..MAX_SPRINGS {
        let i = MAX_APPLIED * PER_LOAD + slot * PER_SPRING;
        if fields[i].is_empty() {
            continue;
        }
        let point = parse_point(model, fields[i]).ok_or_else(|| bad(i, "not a load point"))?;
        inputs.add_spring(Spring {
            point,
            anchor_m: vec3(i + 1)?,
            anchor_velocity_mps: vec3(i + 4)?,
            stiffness_n_per_m: number(i + 7)?,
            damping_ns_per_m: number(i + 8)?,
        })?;
    }
    let g0 = MAX_APPLIED * PER_LOAD + MAX_SPRINGS * PER_SPRING;
    let nv = model.tree.nv();
    for k in 0..nv {
        let value = number(g0 + k)?;
        if value != 0.0 {
            inputs.add_generalized(k, value, nv)?;
        }
    }
    Ok(())
}
