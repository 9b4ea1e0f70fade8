//! The description's wheels: each on a body, one size for all.

use super::{Names, Placed};
use crate::check::Checker;
use crate::model::Wheel;
use crate::model::layout::MAX_WHEELS;
use crate::scenario::{RoverDescription, ScenarioError};

use super::parts::unit;

/// The wheels, their bodies and names, and their one size (radius, width, m).
pub(super) struct Wheels {
    pub wheels: Vec<Wheel>,
    pub bodies: Vec<usize>,
    pub names: Vec<String>,
    /// m.
    pub radius: f64,
    /// m.
    pub width: f64,
}

pub(super) fn wheels(
    c: &Checker,
    d: &RoverDescription,
    names: &Names,
    placed: &[Placed],
) -> Result<Wheels, ScenarioError> {
    // Wheels.
    if d.wheels.is_empty() || d.wheels.len() > MAX_WHEELS {
        return Err(c.custom(
            "rover.wheels",
            format!("{} wheels", d.wheels.len()),
            &format!("a rover has 1 to {MAX_WHEELS} wheels"),
        ));
    }
    let mut wheels = Vec::with_capacity(d.wheels.len());
    let mut wheel_bodies = Vec::with_capacity(d.wheels.len());
    let mut wheel_names: Vec<String> = Vec::with_capacity(d.wheels.len());
    for (w, spec) in d.wheels.iter().enumerate() {
        let f = format!("rover.wheels[{w}]");
        let body = *names.by_name.get(spec.body.as_str()).ok_or_else(|| {
            c.custom::<ScenarioError>(
                &format!("{f}.body"),
                &spec.body,
                "names no body of the rover",
            )
        })?;
        if wheel_names.contains(&spec.name) {
            return Err(c.custom(
                &format!("{f}.name"),
                &spec.name,
                "names a wheel already named",
            ));
        }
        if spec.name.is_empty() || spec.name.contains([':', ',']) {
            return Err(c.custom(
                &format!("{f}.name"),
                &spec.name,
                "must be a short name without `:` or `,` (it heads record columns)",
            ));
        }
        let p = placed[body];
        wheels.push(Wheel {
            dyn_body: p.group,
            center: p.offset,
            axle: unit(c, &format!("{f}.axle"), spec.axle)?,
            radius_m: c.positive(&format!("{f}.radius_m"), spec.radius_m)?,
            width_m: c.positive(&format!("{f}.width_m"), spec.width_m)?,
        });
        wheel_bodies.push(body);
        wheel_names.push(spec.name.clone());
    }
    let (radius, width) = (wheels[0].radius_m, wheels[0].width_m);
    if let Some(w) = wheels
        .iter()
        .position(|x| x.radius_m != radius || x.width_m != width)
    {
        return Err(c.custom(
            &format!("rover.wheels[{w}].radius_m"),
            wheels[w].radius_m,
            "every wheel must have the first one's radius and width (placement and the soil model take one size)",
        ));
    }
    Ok(Wheels {
        wheels,
        bodies: wheel_bodies,
        names: wheel_names,
        radius,
        width,
    })
}
