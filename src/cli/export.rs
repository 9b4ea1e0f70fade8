//! `coresim export`: the scenario's rover in another simulator's format.

use std::path::PathBuf;

use anyhow::Context;

use crate::dynamics::Configuration;
use crate::export::mjcf::mjcf;
use crate::{runtime, scenario};

#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub format: Format,
}

#[derive(Debug, clap::Subcommand)]
pub enum Format {
    /// MJCF (MuJoCo): bodies, inertias, suspension hinges, the differential as an equality, the arm
    /// welded at its settled angles, one sphere contact per wheel.
    Mjcf(MjcfArgs),
}

#[derive(Debug, clap::Args)]
pub struct MjcfArgs {
    /// Scenario file (RON), e.g. assets/scenarios/rocky8_flat.ron.
    pub scenario: PathBuf,
    /// Where to write the MJCF file.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: PathBuf,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order):
    /// `friction.static_mu=0.3`, `contact.stiffness_n_per_m=8e4`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args.format {
        Format::Mjcf(a) => run_mjcf(a),
    }
}

fn run_mjcf(args: MjcfArgs) -> anyhow::Result<()> {
    let file = args.scenario.display().to_string();
    let s = scenario::set::load_with(&args.scenario, &args.set)?;
    let p = runtime::prepare(&s, &file)?;
    super::outputs::export_plan(&args).check()?;
    let at = Configuration {
        base: p.start.base,
        q: p.start.q,
    };
    let xml = mjcf(&p.model, &at)?;
    crate::output::write_bytes(&args.output, xml.as_bytes())
        .with_context(|| format!("writing {}", args.output.display()))?;
    println!(
        "{}: {} bodies, {} wheels, {:.3} kg -> {}",
        s.name,
        p.model.tree.bodies.len(),
        p.model.wheels.len(),
        p.model.mass_kg(),
        args.output.display()
    );
    Ok(())
}
