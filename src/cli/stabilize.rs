//! `coresim stabilize`: the scenario under each stabilization strategy (brakes, arm accommodation,
//! wheel push-back, both), as a table and `--json`.

use std::path::PathBuf;

use super::common::write_json;
use crate::experiments::stabilize::{Comparison, compare};
use crate::scenario;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON) with a tool pressing on a rock, e.g.
    /// assets/scenarios/rocky8_slip_accommodation.ron.
    pub scenario: PathBuf,
    /// Also write the comparison as JSON here.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order),
    /// e.g. `wheel_drive.resolution_rad=0.02`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    super::outputs::stabilize_plan(&args).prepare()?;
    let file = args.scenario.display().to_string();
    let s = scenario::set::load_with(&args.scenario, &args.set)?;
    // The scenario itself must compile, so that its own errors name their fields once.
    crate::runtime::prepare(&s, &file)?;
    let answer = compare(&s, &file);
    if let Some(path) = &args.json {
        write_json(path, &answer)?;
    }
    println!("{}", s.name);
    print!("{}", table(&answer));
    if let Some(path) = &args.json {
        println!("  wrote {}", path.display());
    }
    anyhow::ensure!(!answer.runs.is_empty(), "no strategy could run on {file}");
    Ok(())
}

/// The comparison as text: one line per strategy, then the strategies that could not run.
pub fn table(c: &Comparison) -> String {
    let mm = |m: Option<f64>| m.map_or("—".to_string(), |m| format!("{:.3}", m * 1e3));
    let n = |f: Option<f64>| f.map_or("—".to_string(), |f| format!("{f:.2}"));
    let mut out = String::from(
        "  strategy     slip (mm)  peak slip (mm)  preload (N)  on the rock (N)  hole drift peak (mm)  verdict\n",
    );
    for r in &c.runs {
        out += &format!(
            "  {:<11} {:>10.3} {:>15.3} {:>12} {:>16} {:>21}  {}{}\n",
            r.strategy,
            r.slip_distance_m * 1e3,
            r.slip_peak_m * 1e3,
            n(r.preload_n),
            n(r.axial_force_n),
            mm(r.drift_peak_m),
            r.verdict,
            r.reason
                .map_or(String::new(), |why| format!(" ({why}: {})", r.detail)),
        );
    }
    out += &format!(
        "  (slip: the chassis's distance along the ground from its start at the end; the bit loses its \
         hole beyond {:.1} mm across it, the kerf clearance)\n",
        crate::runtime::HOLE_CLEARANCE_M * 1e3
    );
    for r in &c.refused {
        out += &format!("  {}: not run: {}\n", r.strategy, r.error);
    }
    out
}
