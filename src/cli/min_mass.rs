//! `coresim min-mass`: the lightest rover that can core with the scenario's tool, pose and ground.

use std::path::PathBuf;

use super::common::{progress_bar, write_json};
use crate::experiments::min_mass::min_mass;
use crate::scenario;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON) naming a tool, e.g. assets/scenarios/rocky8_core_horizontal_rotary.ron.
    pub scenario: PathBuf,
    /// Heaviest rover to consider, kg.
    #[arg(long, default_value_t = 400.0, allow_hyphen_values = true)]
    pub max: f64,
    /// Stop when the bracket is this narrow, kg.
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub resolution: f64,
    /// Also write the answer as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order):
    /// `friction.static_mu=0.3`, `arm.mount_m=(0.1,0.0,0.35)`, `arm.joint_targets_deg[1]=-10`,
    /// `tool=Some(RotaryFriction((preload_n: 100.0)))`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.max.is_finite() && args.max > 0.0,
        "--max {}: must be > 0",
        args.max
    );
    super::outputs::min_mass_plan(&args).prepare()?;
    let file = args.scenario.display().to_string();
    let s = scenario::set::load_with(&args.scenario, &args.set)?;
    let steps = ((args.max / args.resolution).log2().ceil() as u64).max(1) + 2;
    let bar = progress_bar(steps, "bisecting the rover mass");
    let answer = min_mass(&s, &file, args.max, args.resolution, || bar.inc(1))?;
    bar.finish_and_clear();
    if let Some(path) = &args.json {
        write_json(path, &answer)?;
    }
    println!("{}", s.name);
    match &answer.failure_below {
        Some(failure) => {
            println!(
                "  minimum total mass that cores for {:.1} s: {:.1} kg (±{:.1} kg; the paper's Rocky 8 is 62 kg)",
                s.duration_s, answer.mass_kg, answer.resolution_kg
            );
            println!("  just below it the rover {}", failure.describe());
        }
        None => println!(
            "  even the lightest rover that can be built ({:.1} kg: every part but a 1 kg chassis) holds for {:.1} s: \
             this tool does not limit the rover's mass",
            answer.mass_kg, s.duration_s
        ),
    }
    if let Some(path) = &args.json {
        println!("  wrote {}", path.display());
    }
    Ok(())
}
