//! The one road from a scenario to a run: compile the plant, compile the run script, settle the rover.
//! Every caller — the CLI with its overrides, the sweep, min-mass, tests — edits the *scenario* and
//! comes through here, so two routes to the same scenario cannot disagree.

use std::path::Path;

use super::script::RunScript;
use super::settled_cache;
use crate::check::Checker;
use crate::model::{Model, anchor_to_start, compile};
use crate::scenario::{self, ControllerSpec, Scenario, ScenarioError};
use crate::sim::{Divergence, SETTLE_DAMPING_NS_PER_M, State, settle};

/// A scenario made ready to run.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The plant.
    pub model: Model,
    /// What the run does.
    pub script: RunScript,
    /// The settled start: at rest, loads and joint angles at equilibrium, stick springs unloaded.
    pub start: State,
}

/// Compiles and settles `s`; `file` names it in errors.
pub fn prepare(s: &Scenario, file: &str) -> Result<Prepared, ScenarioError> {
    prepare_with(s, file, false)
}

/// [`prepare`], taking the settled start from an earlier `prepare_reusing` of a scenario that
/// settles the same (`settled_cache`): a study's points that differ only in friction, soil, tool,
/// preload or pushes settle once. The files a scenario names must not change meanwhile.
pub fn prepare_reusing(s: &Scenario, file: &str) -> Result<Prepared, ScenarioError> {
    prepare_with(s, file, true)
}

fn prepare_with(s: &Scenario, file: &str, reuse: bool) -> Result<Prepared, ScenarioError> {
    let mut model = compile(s, file)?;
    let mut script = RunScript::compile(s, &model, file)?;
    let variant = settling_variant(s);
    let key = reuse.then(|| settled_cache::key(&variant, file));
    let rest = match key.as_deref().and_then(settled_cache::get) {
        Some(rest) => rest,
        None => {
            let settling = compile(&variant, file)?;
            let rest = settle(&settling).map_err(|d| {
                Checker::new(file).custom::<ScenarioError>(
                    settling_suspect(&d, &settling),
                    "the rover at rest",
                    &format!("cannot stand: {d}"),
                )
            })?;
            if let Some(key) = key {
                settled_cache::put(key, rest);
            }
            rest
        }
    };
    anchor_to_start(&mut model, s, file, &rest)?;
    if let Some(plan) = &mut script.operation {
        plan.install(&mut model, &rest);
    }
    let start = State::at(&model, &rest);
    Ok(Prepared {
        model,
        script,
        start,
    })
}

/// The field a failed settling points to: the rover (its masses and inertias) when the mass matrix
/// broke down, else the stiffer of the wheel springs (nothing else acts while the rover settles).
fn settling_suspect(d: &Divergence, settling: &Model) -> &'static str {
    if d.what.contains("pivot") {
        "rover"
    } else if settling.friction.grip_n_per_m > settling.contact.stiffness_n_per_m {
        "friction.grip_n_per_m"
    } else {
        "contact.stiffness_n_per_m"
    }
}

/// Loads, compiles and settles a scenario file.
pub fn prepare_file(path: &Path) -> Result<Prepared, ScenarioError> {
    prepare(&scenario::load(path)?, &path.display().to_string())
}

/// The scenario the rover settles in: the same plant with frictionless, viscous wheel contacts (no soil),
/// nothing applied, no rock face (a cored terrain rock stays: the ground has it, and a tool tip resting
/// on it is held by it, not by the arm–ground contact), and the arm held by its joint servo at its
/// set-points (the operational-space task is then anchored where the settled arm holds the tool).
fn settling_variant(s: &Scenario) -> Scenario {
    let mut v = s.clone();
    v.friction.static_mu = 0.0;
    v.friction.dynamic_mu = 0.0;
    v.friction.viscous_ns_per_m = SETTLE_DAMPING_NS_PER_M;
    v.soil = None;
    v.push = None;
    v.pushes.clear();
    v.tool = None;
    v.rock = v.rock.filter(|r| r.shape.terrain_index().is_some());
    v.arm.controller = ControllerSpec::JointPd;
    v.stabilization = None;
    v
}
