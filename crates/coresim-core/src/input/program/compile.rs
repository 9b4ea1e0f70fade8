//! Validation of a program file into timelines: every error names the file, the field path and the
//! value.

use super::segment::{Segment, Shape, Timeline};
use super::spec::{LoadPointSpec, LoadSpec, SegmentSpec};
use super::{Load, LoadPoint, PointNames};
use crate::check::Checker;
use crate::math::DVec3;
use crate::number::shown;
use crate::scenario::ScenarioError;

/// Largest force a segment may reach, N. Rocky 8 weighs 229 N on Mars and nothing coresim models
/// pushes harder than a few hundred newtons (the Honeybee preload is 155 N, a percussive impact 200
/// N); 1e5 N on the 62 kg rover moves it ≈ 1.6 mm in one 1 ms tick from rest, past what the step's
/// linearised contacts represent. A value beyond it is a typo or a unit slip (kN for N).
pub const MAX_FORCE_N: f64 = 1.0e5;
/// Largest torque a segment may reach, N·m: the force bound at a 0.1 m lever (the wheel radius).
pub const MAX_TORQUE_NM: f64 = 1.0e4;
/// Largest offset of a `Body` point from its body's origin, m: the whole rover fits in 2 m.
pub const MAX_OFFSET_M: f64 = 10.0;
/// Segments closer than this (s) count as touching: a seam, not a gap or an overlap.
const SEAM_S: f64 = 1e-9;

/// Refuses an oscillation (`amplitude` about `offset`) whose peak exceeds `bound` (`unit`).
fn peak_within(
    c: &Checker,
    field: &str,
    amplitude: DVec3,
    offset: DVec3,
    bound: f64,
    unit: &str,
) -> Result<(), ScenarioError> {
    if amplitude.length() + offset.length() > bound {
        return Err(c.custom(
            &format!("{field}.amplitude"),
            format!("{amplitude:?}"),
            &format!("with the offset the peak exceeds the bound {bound:.0e} {unit}"),
        ));
    }
    Ok(())
}

/// `v` as a vector whose every component is finite and whose magnitude is at most `bound` (`unit`).
fn vector(
    c: &Checker,
    field: &str,
    v: [f64; 3],
    bound: f64,
    unit: &str,
) -> Result<DVec3, ScenarioError> {
    let v = DVec3::from_array(v);
    c.ensure(v.is_finite(), field, v, "every component must be finite")?;
    c.ensure(
        v.length() <= bound,
        field,
        v,
        &format!(
            "magnitude {:.4e} {unit} exceeds the bound {bound:.0e} {unit}",
            v.length()
        ),
    )?;
    Ok(v)
}

/// Compiles `loads` (found at `field`, e.g. `loads` in a program file or `pushes` in a scenario).
/// `tick_s` (s) is the physics tick: impulses are laid on its grid and frequencies must stay below
/// its Nyquist limit.
pub(super) fn loads(
    loads: &[LoadSpec],
    file: &str,
    field: &str,
    names: &PointNames,
    tick_s: f64,
) -> Result<Vec<Load>, ScenarioError> {
    let c = Checker::new(file);
    if !(tick_s.is_finite() && tick_s > 0.0) {
        return Err(c.custom("tick", shown(tick_s), "the physics tick must be > 0 s"));
    }
    loads
        .iter()
        .enumerate()
        .map(|(i, spec)| load(&c, spec, &format!("{field}[{i}]"), i, names, tick_s))
        .collect()
}

/// Compiles one load found at `field` (the scenario's `push`).
pub(super) fn one(
    spec: &LoadSpec,
    file: &str,
    field: &str,
    names: &PointNames,
    tick_s: f64,
) -> Result<Load, ScenarioError> {
    load(&Checker::new(file), spec, field, 0, names, tick_s)
}

fn load(
    c: &Checker,
    spec: &LoadSpec,
    field: &str,
    index: usize,
    names: &PointNames,
    tick_s: f64,
) -> Result<Load, ScenarioError> {
    Ok(Load {
        name: if spec.name.is_empty() {
            format!("load {index}")
        } else {
            spec.name.clone()
        },
        point: point(c, &spec.point, &format!("{field}.point"), names)?,
        frame: spec.frame,
        force: timeline(
            c,
            &spec.force,
            &format!("{field}.force"),
            MAX_FORCE_N,
            "N",
            tick_s,
        )?,
        torque: timeline(
            c,
            &spec.torque,
            &format!("{field}.torque"),
            MAX_TORQUE_NM,
            "N·m",
            tick_s,
        )?,
    })
}

/// Resolves a point on its own (a device coupling's); errors name `file` and `field`.
pub(super) fn resolve_point(
    spec: &LoadPointSpec,
    file: &str,
    field: &str,
    names: &PointNames,
) -> Result<LoadPoint, ScenarioError> {
    point(&Checker::new(file), spec, field, names)
}

fn point(
    c: &Checker,
    spec: &LoadPointSpec,
    field: &str,
    names: &PointNames,
) -> Result<LoadPoint, ScenarioError> {
    let find = |list: &[String], name: &str, what: &str| {
        list.iter().position(|n| *n == name).ok_or_else(|| {
            c.custom::<ScenarioError>(
                field,
                format!("{spec:?}"),
                &format!(
                    "unknown {what} `{name}`; expected one of {}",
                    list.join(", ")
                ),
            )
        })
    };
    Ok(match spec {
        LoadPointSpec::ToolTip => LoadPoint::ToolTip,
        LoadPointSpec::Chassis => LoadPoint::Chassis,
        LoadPointSpec::ContactPatch(name) => {
            LoadPoint::ContactPatch(find(names.wheels, name, "wheel")?)
        }
        LoadPointSpec::WheelCentre(name) => LoadPoint::Body {
            body: names.wheel_bodies[find(names.wheels, name, "wheel")?],
            offset_m: DVec3::ZERO,
        },
        LoadPointSpec::Wheel(name) => {
            return Err(c.custom(
                field,
                format!("{spec:?}"),
                &format!(
                    "`Wheel` no longer names a point (it meant the contact patch in programs and \
                     the wheel's centre in `push`): write ContactPatch({name:?}) or \
                     WheelCentre({name:?}); wheels: {}",
                    names.wheels.join(", ")
                ),
            ));
        }
        LoadPointSpec::Body { name, offset_m } => LoadPoint::Body {
            body: find(names.bodies, name, "body")?,
            offset_m: vector(
                c,
                &format!("{field}.offset_m"),
                *offset_m,
                MAX_OFFSET_M,
                "m",
            )?,
        },
    })
}

fn timeline(
    c: &Checker,
    specs: &[SegmentSpec],
    field: &str,
    bound: f64,
    unit: &str,
    tick_s: f64,
) -> Result<Timeline, ScenarioError> {
    let mut segments: Vec<Segment> = Vec::with_capacity(specs.len());
    for (i, spec) in specs.iter().enumerate() {
        let field = format!("{field}[{i}]");
        let previous = segments.last().copied();
        let mut pieces = segment(c, spec, &field, previous, (bound, unit), tick_s)?;
        let segment = pieces[0];
        if let Some(p) = previous {
            let end = p.start_s + p.duration_s;
            if segment.start_s < end - SEAM_S {
                return Err(c.custom(
                    &format!("{field}.start_s"),
                    shown(segment.start_s),
                    &format!(
                        "starts before the previous segment ends ({end} s): segments must be in time \
                         order and must not overlap"
                    ),
                ));
            }
        }
        pieces[0].joined = joined(previous, &segment);
        segments.extend(pieces);
    }
    Ok(Timeline { segments })
}

/// Start and end (s) of a continuous segment: start ≥ 0, end > start, end finite unless `open`.
fn span(
    c: &Checker,
    field: &str,
    start_s: f64,
    end_s: f64,
    open: bool,
) -> Result<(f64, f64), ScenarioError> {
    let start = c.finite(&format!("{field}.start_s"), start_s)?;
    if start < 0.0 {
        return Err(c.custom(&format!("{field}.start_s"), shown(start), "must be ≥ 0 s"));
    }
    if end_s.is_nan() || (end_s.is_infinite() && !open) {
        return Err(c.custom(
            &format!("{field}.end_s"),
            shown(end_s),
            "must be a finite time, s",
        ));
    }
    if end_s <= start {
        return Err(c.custom(
            &format!("{field}.end_s"),
            shown(end_s),
            &format!("must be after start_s ({start} s)"),
        ));
    }
    Ok((start, end_s - start))
}

fn frequency(c: &Checker, field: &str, f_hz: f64, tick_s: f64) -> Result<f64, ScenarioError> {
    let nyquist = 0.5 / tick_s;
    let f = c.finite(field, f_hz)?;
    if f <= 0.0 || f > nyquist {
        return Err(c.custom(
            field,
            shown(f),
            &format!("must be in (0, {nyquist}] Hz (half the tick rate, above which it aliases)"),
        ));
    }
    Ok(f)
}

fn segment(
    c: &Checker,
    spec: &SegmentSpec,
    field: &str,
    previous: Option<Segment>,
    (bound, unit): (f64, &str),
    tick_s: f64,
) -> Result<Vec<Segment>, ScenarioError> {
    let vec3 = |name: &str, v: [f64; 3]| vector(c, &format!("{field}.{name}"), v, bound, unit);
    let phase = |deg: f64| {
        c.finite(&format!("{field}.phase_deg"), deg)
            .map(f64::to_radians)
    };
    let (start_s, duration_s, shape) = match *spec {
        SegmentSpec::RampHold {
            start_s,
            ramp_s,
            to,
        } => {
            let start = non_negative(c, &format!("{field}.start_s"), start_s)?;
            let ramp = non_negative(c, &format!("{field}.ramp_s"), ramp_s)?;
            return Ok(super::segment::ramp_hold(start, ramp, vec3("to", to)?));
        }
        SegmentSpec::Hold { start_s, end_s } => {
            let (start, duration) = span(c, field, start_s, end_s, true)?;
            let Some(p) = previous else {
                return Err(c.custom(
                    field,
                    "Hold",
                    "a Hold keeps the previous segment's end value, and there is none",
                ));
            };
            (start, duration, Shape::Constant(p.end_value()))
        }
        SegmentSpec::Step {
            start_s,
            end_s,
            value,
        } => {
            let (start, duration) = span(c, field, start_s, end_s, true)?;
            (start, duration, Shape::Constant(vec3("value", value)?))
        }
        SegmentSpec::Ramp {
            start_s,
            end_s,
            from,
            to,
        } => {
            let (start, duration) = span(c, field, start_s, end_s, false)?;
            let (from, to) = (vec3("from", from)?, vec3("to", to)?);
            (
                start,
                duration,
                Shape::Ramp {
                    from,
                    delta: to - from,
                },
            )
        }
        SegmentSpec::Sine {
            start_s,
            end_s,
            amplitude,
            frequency_hz,
            phase_deg,
            offset,
        } => {
            let (start, duration) = span(c, field, start_s, end_s, true)?;
            let (amplitude, offset) = (vec3("amplitude", amplitude)?, vec3("offset", offset)?);
            peak_within(c, field, amplitude, offset, bound, unit)?;
            let omega = std::f64::consts::TAU
                * frequency(c, &format!("{field}.frequency_hz"), frequency_hz, tick_s)?;
            (
                start,
                duration,
                Shape::Sine {
                    offset,
                    amplitude,
                    omega,
                    phase: phase(phase_deg)?,
                },
            )
        }
        SegmentSpec::Chirp {
            start_s,
            end_s,
            amplitude,
            f0_hz,
            f1_hz,
            phase_deg,
            offset,
        } => {
            let (start, duration) = span(c, field, start_s, end_s, false)?;
            let (amplitude, offset) = (vec3("amplitude", amplitude)?, vec3("offset", offset)?);
            peak_within(c, field, amplitude, offset, bound, unit)?;
            let f0 = frequency(c, &format!("{field}.f0_hz"), f0_hz, tick_s)?;
            let f1 = frequency(c, &format!("{field}.f1_hz"), f1_hz, tick_s)?;
            let shape = Shape::Chirp {
                offset,
                amplitude,
                f0_hz: f0,
                rate_hz_per_s: (f1 - f0) / duration,
                phase: phase(phase_deg)?,
            };
            (start, duration, shape)
        }
        SegmentSpec::Impulse {
            start_s,
            width_s,
            area,
        } => {
            let tick = tick_s;
            let start = c.finite(&format!("{field}.start_s"), start_s)?;
            if start < 0.0 {
                return Err(c.custom(&format!("{field}.start_s"), shown(start), "must be ≥ 0 s"));
            }
            let width = c.finite(&format!("{field}.width_s"), width_s)?;
            if width <= 0.0 {
                return Err(c.custom(&format!("{field}.width_s"), shown(width), "must be > 0 s"));
            }
            let area_field = format!("{field}.area");
            let area = vector(c, &area_field, area, bound, &format!("{unit}·s"))?;
            let first_tick = (start / tick - SEAM_S / tick).ceil() as i64;
            let ticks = ((width / tick).round() as i64).max(1);
            let value = area / (ticks as f64 * tick);
            if value.length() > bound {
                return Err(c.custom(
                    &area_field,
                    format!("{area:?}"),
                    &format!(
                        "over {ticks} tick(s) of {tick} s its height {:.4e} {unit} exceeds the bound \
                         {bound:.0e} {unit}; widen it",
                        value.length()
                    ),
                ));
            }
            let shape = Shape::Impulse {
                value,
                first_tick,
                ticks,
                tick_s: tick,
            };
            (first_tick as f64 * tick, ticks as f64 * tick, shape)
        }
    };
    Ok(vec![Segment {
        start_s,
        duration_s,
        joined: false,
        shape,
    }])
}

/// Whether `segment` starts where `previous` ends (within [`SEAM_S`]), so it skips its lower bound
/// test; impulses, on the tick grid, never join.
fn joined(previous: Option<Segment>, segment: &Segment) -> bool {
    previous.is_some_and(|p| {
        !matches!(p.shape, Shape::Impulse { .. })
            && !matches!(segment.shape, Shape::Impulse { .. })
            && (segment.start_s - (p.start_s + p.duration_s)).abs() <= SEAM_S
    })
}

/// A finite time ≥ 0 s.
fn non_negative(c: &Checker, field: &str, x: f64) -> Result<f64, ScenarioError> {
    let x = c.finite(field, x)?;
    if x < 0.0 {
        return Err(c.custom(field, shown(x), "must be ≥ 0 s"));
    }
    Ok(x)
}
