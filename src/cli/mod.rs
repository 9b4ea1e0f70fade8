//! Command-line interface: one file per subcommand, each with its clap `Args` and a `run` function.

use clap::{Parser, Subcommand};

mod common;
mod device;
pub mod export;
pub mod fields;
pub use common::ScenarioOverrides;
mod frames;
pub mod inject;
pub mod merge;
pub mod min_mass;
mod outputs;
pub mod process;
pub mod reach;
pub mod render;
mod render_thread;
mod report;
pub mod run;
pub mod slip_limit;
pub mod stabilize;
pub mod study;
pub mod sweep;
pub mod tool;
pub mod traction;
mod window;

#[derive(Debug, Parser)]
#[command(
    name = "coresim",
    version,
    about = "Coring from a low-mass Mars rover: slip, ground reaction forces, tool loads"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate a scenario and report ground reaction forces and slip.
    Run(run::Args),
    /// A force-injection experiment: run a force program, report effective masses and a timeline.
    Inject(inject::Args),
    /// Render one still of a scenario at a given time.
    Render(render::Args),
    /// The lightest rover that can core with the scenario's tool without slipping or tipping.
    MinMass(min_mass::Args),
    /// Reachability: where on the deck the full arm and its three-DOF variant put the tool into a
    /// sample container straight down, as maps.
    Reach(reach::Args),
    /// The scenario under each stabilization strategy (brakes, arm, wheels, arm+wheels): slip
    /// distance, preload achieved, hole drift and verdict for each.
    Stabilize(stabilize::Args),
    /// Slip boundary: the horizontal tool force the braked rover resists, against ground friction.
    Sweep(sweep::Args),
    /// A design study: a plan's factors over any scenario field, its responses at every point.
    Study(study::Args),
    /// Join the shards of a study (`study --shard I/N`) into the whole study's output.
    Merge(merge::Args),
    /// Polar slip limit: the horizontal tool force the braked rover holds in every direction.
    SlipLimit(slip_limit::Args),
    /// Run one coring-tool model on its own and report its torque/force history.
    Tool(tool::Args),
    /// Wheel–soil traction: the paper's Table 2, critical slopes, traction vs slope.
    Traction(traction::Args),
    /// List every scenario field a `--set` or a study factor can name: path, unit, value, bounds, meaning.
    Fields(fields::Args),
    /// Write the scenario's rover for another simulator: `export mjcf SCENARIO -o rover.xml`.
    Export(export::Args),
}

pub use report::error_chain;

pub fn run(cli: Cli) -> anyhow::Result<()> {
    // `run`, `inject` (a run) and `study` stop at a tick (or point) boundary on a signal
    // (`runtime::StopFlag`); the others end at once, without leaving a temporary file.
    if !matches!(
        cli.command,
        Command::Run(_) | Command::Inject(_) | Command::Study(_)
    ) {
        crate::output::temp_files::exit_on_signals()?;
    }
    match cli.command {
        Command::Run(args) => run::run(args),
        Command::Inject(args) => inject::run(args),
        Command::Render(args) => render::run(args),
        Command::MinMass(args) => min_mass::run(args),
        Command::Reach(args) => reach::run(args),
        Command::Stabilize(args) => stabilize::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Study(args) => study::run(args),
        Command::Merge(args) => merge::run(args),
        Command::SlipLimit(args) => slip_limit::run(args),
        Command::Tool(args) => tool::run(args),
        Command::Traction(args) => traction::run(args),
        Command::Fields(args) => fields::run(args),
        Command::Export(args) => export::run(args),
    }
}
