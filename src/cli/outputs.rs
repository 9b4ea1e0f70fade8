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

/// `coresim run` and `inject`: the scenario and what it reads, a replayed record, the force program
/// (`inject --script`), the device script and its coupling, and the window script in; record, MCAP log,
/// summary, frames and video out.
pub fn run_plan(args: &super::run::Args, program: Option<&Path>) -> OutputPlan {
    let device_script = args
        .device
        .as_deref()
        .and_then(|d| d.strip_prefix("script:"))
        .map(Path::new);
    scenario_inputs(OutputPlan::new(), &args.scenario)
        .input("--replay", args.replay.as_deref())
        .input("--script", program)
        .input("--device", device_script)
        .input("--coupling", args.coupling.as_deref())
        .input("--window-script", args.window_script.as_deref())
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

/// `coresim stabilize`: the scenario and what it reads in; `--json` out.
pub fn stabilize_plan(args: &super::stabilize::Args) -> OutputPlan {
    scenario_inputs(OutputPlan::new(), &args.scenario).file("--json", args.json.as_deref())
}

/// `coresim reach`: the scenario and what it reads in; the CSV, JSON and picture in `--out` out.
pub fn reach_plan(args: &super::reach::Args, csv: &Path, json: &Path, png: &Path) -> OutputPlan {
    scenario_inputs(OutputPlan::new(), &args.scenario)
        .file("--out", Some(csv))
        .file("--out", Some(json))
        .file("--out", Some(png))
}

/// `coresim export mjcf`: the scenario and what it reads in, the MJCF file out.
pub fn export_plan(args: &super::export::MjcfArgs) -> OutputPlan {
    scenario_inputs(OutputPlan::new(), &args.scenario).file("--output", Some(&args.output))
}

/// `coresim tool`: the tool spec in; the CSV and the plots named `stem` in `--out` out.
pub fn tool_plan(spec: Option<&Path>, out: &Path, stem: &str) -> OutputPlan {
    ["{}.csv", "{}.png", "{}-zoom.png", "{}-impact.png"]
        .iter()
        .fold(OutputPlan::new().input("--spec", spec), |plan, name| {
            plan.file("--out", Some(&out.join(name.replace("{}", stem))))
        })
}
