//! Each subcommand's inputs and outputs as an [`OutputPlan`], checked before any work starts.

use crate::output::OutputPlan;

/// `coresim run`: the scenario (and a replayed record) in; record, summary, frames and video out.
pub fn run_plan(args: &super::run::Args) -> OutputPlan {
    OutputPlan::new()
        .input("the scenario", Some(&args.scenario))
        .input("--replay", args.replay.as_deref())
        .file("--record", args.record.as_deref())
        .file("--summary", args.summary.as_deref())
        .file("--video", args.video.as_deref())
        .frames("--frames", args.frames.as_deref(), args.overwrite)
}

/// `coresim render`: the scenario in, one still out.
pub fn render_plan(args: &super::render::Args) -> OutputPlan {
    OutputPlan::new()
        .input("the scenario", Some(&args.scenario))
        .file("--out", Some(&args.out))
}

/// `coresim min-mass`: the scenario in, the JSON report out.
pub fn min_mass_plan(args: &super::min_mass::Args) -> OutputPlan {
    OutputPlan::new()
        .input("the scenario", Some(&args.scenario))
        .file("--json", args.json.as_deref())
}
