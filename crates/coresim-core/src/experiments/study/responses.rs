//! What a study measures at a point: each response's columns, computed from the point's scenario by
//! the experiments the commands use (the sweep's bisection, min-mass), or from one observed run of the
//! scenario (verdict, tip margin, peak traction use, core quality). A response that cannot be computed
//! leaves its columns `null` and says why; the others are still computed.

use serde_json::Value;

use super::plan::ResponseSpec;
use super::record::Fields;
use crate::experiments::min_mass::min_mass;
use crate::experiments::slip_boundary::{self, Failure, quasi_static_limit};
use crate::experiments::slip_limit::search_top_n;
use crate::experiments::stabilize::chassis_slip_m;
use crate::experiments::{CoringRun, ExperimentError, Outcome, run_coring};
use crate::math::DVec3;
use crate::runtime::{CoreQuality, Prepared, Reason, prepare_reusing};
use crate::scenario::{ControllerSpec, Scenario};

impl ResponseSpec {
    /// The response's name in error lines.
    pub fn name(&self) -> &'static str {
        match self {
            ResponseSpec::SlipForce { .. } => "slip_force",
            ResponseSpec::MinMass { .. } => "min_mass",
            ResponseSpec::MaxPreload { .. } => "max_preload",
            ResponseSpec::Verdict => "verdict",
            ResponseSpec::TipMargin => "tip_margin",
            ResponseSpec::PeakTraction => "peak_traction",
            ResponseSpec::CoreQuality => "core_quality",
            ResponseSpec::SlipDistance => "slip_distance",
        }
    }

    /// The columns it writes, in order.
    pub fn columns(&self) -> &'static [&'static str] {
        match self {
            ResponseSpec::SlipForce { .. } => &[
                "slip_force_n",
                "slip_resolution_n",
                "slip_failure",
                "slip_quasi_static_n",
            ],
            ResponseSpec::MinMass { .. } => &["min_mass_kg", "min_mass_below"],
            ResponseSpec::MaxPreload { .. } => &["max_preload_n", "max_preload_above"],
            ResponseSpec::Verdict => &["verdict", "verdict_detail", "axial_force_n"],
            ResponseSpec::TipMargin => &["tip_margin_n"],
            ResponseSpec::PeakTraction => &["peak_traction_use"],
            ResponseSpec::CoreQuality => &["drift_peak_m", "drift_rms_m", "tilt_peak_rad"],
            ResponseSpec::SlipDistance => &["slip_distance_m", "slip_peak_m", "within_kerf"],
        }
    }

    /// Whether the response's own parameters make sense; the reason if not.
    pub fn check(&self) -> Result<(), String> {
        match *self {
            ResponseSpec::SlipForce {
                direction,
                iterations,
                ..
            } => {
                let d = DVec3::from_array(direction);
                if !d.is_finite() || d.z != 0.0 || d.length() == 0.0 {
                    return Err(format!(
                        "direction {direction:?}: must be horizontal and non-zero"
                    ));
                }
                if !(1..=40).contains(&iterations) {
                    return Err(format!("iterations {iterations}: must be 1 to 40"));
                }
            }
            ResponseSpec::MinMass {
                max_kg,
                resolution_kg,
            } => {
                let min = crate::experiments::min_mass::MIN_RESOLUTION_KG;
                if !(max_kg.is_finite() && max_kg > 0.0) {
                    return Err(format!("max_kg {max_kg}: must be > 0"));
                }
                if resolution_kg.is_nan() || resolution_kg < min {
                    return Err(format!(
                        "resolution_kg {resolution_kg}: must be at least {min} kg"
                    ));
                }
            }
            ResponseSpec::MaxPreload {
                max_n,
                resolution_n,
            } => {
                if !(max_n.is_finite() && max_n > 0.0) {
                    return Err(format!("max_n {max_n}: must be > 0"));
                }
                if !(resolution_n > 0.0 && resolution_n < max_n) {
                    return Err(format!(
                        "resolution_n {resolution_n}: must be > 0 and below max_n"
                    ));
                }
            }
            _ => {}
        }
        Ok(())
    }
}

/// Every response of `responses` at scenario `s` (`file` names it in messages): the columns in order,
/// and one line per response that could not be computed.
pub fn evaluate(s: &Scenario, file: &str, responses: &[ResponseSpec]) -> (Fields, Vec<String>) {
    let mut fields = Vec::new();
    let mut errors = Vec::new();
    let prepared = prepare_reusing(s, file);
    let mut run: Option<Result<RunFigures, String>> = None;
    for r in responses {
        let values = match (&prepared, r) {
            (
                _,
                ResponseSpec::MinMass {
                    max_kg,
                    resolution_kg,
                },
            ) => min_mass(s, file, *max_kg, *resolution_kg, || {})
                .map(|m| {
                    let below = m
                        .failure_below
                        .map_or("the lightest rover holds".to_string(), |o| o.describe());
                    vec![number(m.mass_kg), Value::String(below)]
                })
                .map_err(|e| e.to_string()),
            (
                _,
                ResponseSpec::MaxPreload {
                    max_n,
                    resolution_n,
                },
            ) => max_preload(s, file, *max_n, *resolution_n),
            (
                _,
                ResponseSpec::SlipForce {
                    direction,
                    iterations,
                    with_tool: false,
                },
            ) => {
                let mut bare = s.clone();
                bare.tool = None;
                bare.rock = None;
                prepare_reusing(&bare, file)
                    .map_err(|e| e.to_string())
                    .and_then(|p| {
                        held_force(&p, DVec3::from_array(*direction).normalize(), *iterations)
                    })
            }
            (Err(e), _) => Err(e.to_string()),
            (
                Ok(p),
                ResponseSpec::SlipForce {
                    direction,
                    iterations,
                    with_tool: true,
                },
            ) => held_force(p, DVec3::from_array(*direction).normalize(), *iterations),
            (Ok(p), other) => run
                .get_or_insert_with(|| observed_run(p).map_err(|e| e.to_string()))
                .as_ref()
                .map(|f| f.columns(other))
                .map_err(Clone::clone),
        };
        let columns = r.columns();
        match values {
            Ok(v) => fields.extend(columns.iter().map(|c| c.to_string()).zip(v)),
            Err(e) => {
                errors.push(format!("{}: {e}", r.name()));
                fields.extend(columns.iter().map(|c| (c.to_string(), Value::Null)));
            }
        }
    }
    (Fields(fields), errors)
}

/// A finite number as JSON (`null` otherwise).
fn number(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

/// The sweep's bisection at the scenario's own ground, over [0, the polar limit's search top]
/// (1.5·μ_s·m·g on flat Coulomb ground, the sweep's; 1.5 × the soil's traction plus gravity's pull
/// along a slope otherwise).
fn held_force(p: &Prepared, direction: DVec3, iterations: u32) -> Result<Vec<Value>, String> {
    let top = search_top_n(p).map_err(|e| e.to_string())?;
    let (force, resolution, failure) =
        slip_boundary::held_force(p, direction, top, iterations).map_err(|e| e.to_string())?;
    let quasi = match failure {
        Failure::Slip => number(
            quasi_static_limit(p, direction, (force - resolution).max(0.0))
                .map_err(|e| e.to_string())?,
        ),
        Failure::Tip => Value::Null,
    };
    let how = match failure {
        Failure::Slip => "slip",
        Failure::Tip => "tip",
    };
    Ok(vec![
        number(force),
        number(resolution),
        Value::String(how.into()),
        quasi,
    ])
}

/// The largest preload, bisected in [0, `max_n`] to `resolution_n`, at which the rover cores for the
/// scenario's duration without slipping or tipping and the hole holds.
fn max_preload(
    s: &Scenario,
    file: &str,
    max_n: f64,
    resolution_n: f64,
) -> Result<Vec<Value>, String> {
    if s.tool.is_none() {
        return Err("the scenario names no tool: there is no preload to raise".into());
    }
    let at = |preload: f64| -> Result<(bool, String), String> {
        let mut v = s.clone();
        if let Some(tool) = v.tool.as_mut() {
            *tool.preload_mut() = preload;
        }
        if let ControllerSpec::Osc(o) = &mut v.arm.controller {
            o.preload_n = o.preload_n.map(|_| preload);
        }
        let p = prepare_reusing(&v, file).map_err(|e| e.to_string())?;
        let f = observed_run(&p).map_err(|e| e.to_string())?;
        let why = if f.rover_holds {
            f.detail.clone()
        } else {
            format!("the rover {}", f.outcome)
        };
        Ok((f.holds(), why))
    };
    let (top_holds, top_why) = at(max_n)?;
    if top_holds {
        let above = format!("holds up to max_n = {max_n} N, the top of the search");
        return Ok(vec![number(max_n), Value::String(above)]);
    }
    let (mut lo, mut hi, mut above) = (0.0, max_n, top_why);
    while hi - lo > resolution_n {
        let mid = 0.5 * (lo + hi);
        match at(mid)? {
            (true, _) => lo = mid,
            (false, why) => (hi, above) = (mid, why),
        }
    }
    if lo == 0.0 {
        return Err(format!("fails even at {hi:.2} N: {above}"));
    }
    Ok(vec![number(lo), Value::String(above)])
}

/// What one run of the scenario for its duration showed.
struct RunFigures {
    /// held, slip, tip, limit, lost_contact or thrown.
    verdict: &'static str,
    detail: String,
    /// Mean push of the tool on the rock along the hole's axis while coring, N (`None` without a
    /// tool): short of the preload where the ground or the arm cannot react it.
    axial_force_n: Option<f64>,
    /// Whether the rover neither slipped nor tipped.
    rover_holds: bool,
    /// What the rover did, in words ("slips", "lifts a wheel (tips)").
    outcome: String,
    /// Least wheel normal load over the run, N.
    tip_margin_n: f64,
    /// Largest |tangential force| / traction limit of a wheel in contact over the run.
    peak_traction: f64,
    quality: Option<CoreQuality>,
    /// The chassis's distance along the ground from its start at the end, and its largest, m.
    slip_m: (f64, f64),
}

impl RunFigures {
    fn holds(&self) -> bool {
        self.rover_holds && self.verdict == "held"
    }

    fn columns(&self, r: &ResponseSpec) -> Vec<Value> {
        match r {
            ResponseSpec::Verdict => vec![
                Value::String(self.verdict.into()),
                Value::String(self.detail.clone()),
                self.axial_force_n.map_or(Value::Null, number),
            ],
            ResponseSpec::TipMargin => vec![number(self.tip_margin_n)],
            ResponseSpec::PeakTraction => vec![number(self.peak_traction)],
            ResponseSpec::CoreQuality => match &self.quality {
                Some(q) => vec![
                    number(q.lateral_drift_peak_m),
                    number(q.lateral_drift_rms_m),
                    number(q.tilt_peak_rad),
                ],
                None => vec![Value::Null; 3],
            },
            ResponseSpec::SlipDistance => vec![
                number(self.slip_m.0),
                number(self.slip_m.1),
                Value::Bool(self.slip_m.0 <= crate::runtime::HOLE_CLEARANCE_M),
            ],
            _ => unreachable!("computed by their own experiments"),
        }
    }
}

/// Runs `p` for its script's duration, watching the coring, the wheel loads and the traction use.
fn observed_run(p: &Prepared) -> Result<RunFigures, ExperimentError> {
    let model = &p.model;
    let (mut least, mut peak, mut slip_peak) = (f64::INFINITY, 0.0_f64, 0.0_f64);
    let CoringRun {
        outcome,
        state,
        coring,
    } = run_coring(p, |st| {
        slip_peak = slip_peak.max(chassis_slip_m(model, st));
        for w in &st.snapshot.wheels {
            least = least.min(w.normal_n);
            if w.in_contact && w.traction_limit_n > 0.0 {
                let tangential = w.force - w.normal * w.normal_n;
                peak = peak.max(tangential.length() / w.traction_limit_n);
            }
        }
    })?;
    let wheel = |w: usize| &model.layout.wheel_names[w];
    let mut axial_force_n = None;
    let (verdict, detail, quality) = match (&outcome, coring) {
        (Outcome::Thrown(d), _) => ("thrown", d.clone(), None),
        (Outcome::ShortOfPreload { axial_n, .. }, coring) => {
            axial_force_n = Some(*axial_n);
            (
                "short_of_preload",
                outcome.describe(),
                coring.map(|(_, q)| q),
            )
        }
        (_, Some((c, q))) => {
            axial_force_n = c.axial_force_n;
            let v = match c.reason {
                None => "held",
                Some(Reason::Slip) => "slip",
                Some(Reason::Tip) => "tip",
                Some(Reason::Limit) => "limit",
                Some(Reason::LostContact) => "lost_contact",
            };
            (v, c.detail, Some(q))
        }
        (Outcome::Holds, None) => ("held", "no wheel slipped or lifted".into(), None),
        (Outcome::Slips | Outcome::Creeps(_), None) => {
            let w = state.events.slip.map_or(0, |e| e.wheel);
            ("slip", format!("wheel {} slipped", wheel(w)), None)
        }
        (Outcome::Tips, None) => {
            let w = state.events.tip.map_or(0, |e| e.wheel);
            ("tip", format!("wheel {} left the ground", wheel(w)), None)
        }
    };
    Ok(RunFigures {
        verdict,
        detail,
        axial_force_n,
        rover_holds: outcome.holds(),
        outcome: outcome.describe(),
        tip_margin_n: least,
        peak_traction: peak,
        quality,
        slip_m: (chassis_slip_m(model, &state), slip_peak),
    })
}
