//! Each subcommand's inputs and outputs as an [`OutputPlan`], checked before any work starts.

use std::path::Path;

use crate::output::OutputPlan;

/// The scenario at `path` and the files it reads (its rover's description, its DEM) as inputs. A
/// scenario that does not load adds only itself: loading it later reports why, before anything is
/// written.
fn scenario_inputs(plan: OutputPlan, path: &Path) -> OutputPlan {
    let plan = plan.input("the scenario", Some(path));
    match crate::scenario::load(path) {
        Ok(s) => s
            .input_files()
            .iter()
            .fold(plan, |plan, (what, file)| plan.input(what, Some(file))),
        Err(_) => plan,
    }
}

/// `coresim run`: the scenario and what it reads (and a replayed record) in; record, MCAP log,
/// summary, frames and video out.
pub fn run_plan(args: &super::run::Args) -> OutputPlan {
    scenario_inputs(OutputPlan::new(), &args.scenario)
        .input("--replay", args.replay.as_deref())
        .file("--record", args.record.as_deref())
        .file("--mcap", args.mcap.as_deref())
        .file("--summary", args.summary.as_deref())
        .file("--video", args.video.as_deref())
        .frames("--frames", args.frames.as_deref(), args.overwrite)
}

/// `coresim render`: the scenario and what it reads in, one still out.
pub fn render_plan(args: &super::render::Args) -> OutputPlan {
    scenario_inputs(OutputPlan::new(), &args.scenario).file("--out", Some(&args.out))
}

/// `coresim min-mass`: the scenario and what it reads in, the JSON report out.
pub fn min_mass_plan(args: &super::min_mass::Args) -> OutputPlan {
    scenario_inputs(OutputPlan::new(), &args.scenario).file("--json", args.json.as_deref())
}

/// `coresim reach`: the scenario and what it reads in; the CSV, JSON and picture in `--out` out.
pub fn reach_plan(args: &super::reach::Args, csv: &Path, json: &Path, png: &Path) -> OutputPlan {
    scenario_inputs(OutputPlan::new(), &args.scenario)
        .file("--out", Some(csv))
        .file("--out", Some(json))
        .file("--out", Some(png))
}
