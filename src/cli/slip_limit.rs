//! `coresim slip-limit`: the held force at the tool tip in every horizontal direction, simulated and
//! quasi-static, on the scenario's own ground, as a table, CSV, JSON and a polar plot.

use std::io::Write;
use std::path::PathBuf;

use anyhow::Context;

use super::common::{progress_bar, write_json};
use crate::experiments::slip_boundary::Failure;
use crate::experiments::slip_limit::{
    DirectionLimit, Footprint, footprint, polar_limit, search_top_n,
};
use crate::plot::polar::PolarPlot;
use crate::runtime::prepare;
use crate::scenario;

/// Most directions: one a degree.
const MAX_DIRECTIONS: usize = 360;
/// Most bisection steps: 40 halvings narrow the bracket below 1e-12 of its top, past any physics.
const MAX_ITERATIONS: u32 = 40;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON); its ground (friction or soil), slope, mass and arm pose are kept.
    pub scenario: PathBuf,
    /// Number of directions, equally spaced: direction k at 360·k/N degrees from +x, counter-clockwise
    /// seen from above (180° pushes the rover backward).
    #[arg(long, default_value_t = 36, allow_hyphen_values = true)]
    pub directions: usize,
    /// Bisection steps per direction (each halves the bracket, starting from 1.5 × the ground's traction
    /// under the rover's weight, plus gravity's pull along a slope).
    #[arg(long, default_value_t = 10, allow_hyphen_values = true)]
    pub iterations: u32,
    /// Worker threads (default: all cores; at most 4 per core).
    #[arg(long, allow_hyphen_values = true)]
    pub threads: Option<usize>,
    /// Output folder.
    #[arg(long, default_value = "out/slip_limit")]
    pub out: PathBuf,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order):
    /// `friction.static_mu=0.3`, `arm.mount_m=(0.1,0.0,0.35)`, `arm.joint_targets_deg[1]=-10`,
    /// `tool=Some(RotaryFriction((preload_n: 100.0)))`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

/// The polar plot of `limits` (those with an answer) around the rover's `footprint`.
pub fn plot(title: &str, limits: &[DirectionLimit], footprint: &Footprint) -> PolarPlot {
    let curve = |f: fn(&DirectionLimit) -> Option<f64>| {
        limits
            .iter()
            .filter_map(|l| f(l).map(|r| (l.angle_deg, r)))
            .collect()
    };
    PolarPlot::new(title, "force at the tool tip (N)")
        .curve(
            "simulated held force (slips above)",
            curve(|l| (l.failure == Failure::Slip).then_some(l.force_n)),
        )
        .dashed_curve("quasi-static limit", curve(|l| l.quasi_static_n))
        .markers(
            "simulated tip-over force (a wheel lifts)",
            curve(|l| (l.failure == Failure::Tip).then_some(l.force_n)),
        )
        .footprint(&footprint.wheels, footprint.tool_tip, footprint.heading_deg)
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        (1..=MAX_DIRECTIONS).contains(&args.directions),
        "--directions {}: must be 1 to {MAX_DIRECTIONS}",
        args.directions
    );
    anyhow::ensure!(
        (1..=MAX_ITERATIONS).contains(&args.iterations),
        "--iterations {}: must be 1 to {MAX_ITERATIONS}",
        args.iterations
    );
    let threads = super::common::threads(args.threads)?;
    let file = args.scenario.display().to_string();
    let scenario = scenario::set::load_with(&args.scenario, &args.set)?;
    let p = prepare(&scenario, &file)?;
    let bar = progress_bar(args.directions as u64, "searching directions");
    let top_n = search_top_n(&p)?;
    let results = polar_limit(&p, top_n, args.directions, args.iterations, threads, || {
        bar.inc(1)
    });
    bar.finish_and_clear();
    let (limits, failed): (Vec<_>, Vec<_>) = results.into_iter().partition(Result::is_ok);
    let limits: Vec<DirectionLimit> = limits.into_iter().filter_map(Result::ok).collect();
    let failed: Vec<_> = failed.into_iter().filter_map(Result::err).collect();
    let rover = footprint(&p)?;

    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let csv_path = args.out.join("slip_limit.csv");
    crate::output::write_atomic(&csv_path, |csv| {
        writeln!(
            csv,
            "angle_deg,direction_x,direction_y,force_n,resolution_n,failure,quasi_static_n"
        )?;
        for l in &limits {
            writeln!(
                csv,
                "{},{},{},{},{},{},{}",
                l.angle_deg,
                l.direction_x,
                l.direction_y,
                l.force_n,
                l.resolution_n,
                failure_name(l.failure),
                l.quasi_static_n.map_or(String::new(), |q| q.to_string()),
            )?;
        }
        Ok(())
    })
    .with_context(|| format!("writing {}", csv_path.display()))?;
    write_json(
        &args.out.join("slip_limit.json"),
        &serde_json::json!({ "directions": limits, "footprint": rover }),
    )?;
    let png = args.out.join("slip_limit.png");
    if !limits.is_empty() {
        plot(
            &format!("Held force at the tool tip by direction: {}", scenario.name),
            &limits,
            &rover,
        )
        .write_png(&png)?;
    }
    // The files are written before anything is printed, so `coresim slip-limit | head` loses none.
    println!(
        "Slip limit by direction: {} — horizontal force at the tool tip, angle from +x counter-clockwise",
        scenario.name
    );
    println!("  angle °   holds up to (sim) N   how    quasi-static N   diff");
    for l in &limits {
        let (qs, diff) = match l.quasi_static_n {
            Some(q) => (
                format!("{q:>10.2}"),
                format!("{:+5.2} %", 100.0 * (l.force_n - q) / q),
            ),
            None => (format!("{:>10}", "—"), String::new()),
        };
        println!(
            "  {:>7.1}   {:>8.2} ± {:<5.2}       {:<5}  {qs}       {diff}",
            l.angle_deg,
            l.force_n,
            l.resolution_n,
            match l.failure {
                Failure::Slip => "slip",
                Failure::Tip => "TIP",
            },
        );
    }
    for e in &failed {
        println!("  no answer for {e}");
    }
    println!(
        "wrote {}, slip_limit.json{}",
        csv_path.display(),
        if limits.is_empty() {
            String::new()
        } else {
            format!(", {}", png.display())
        }
    );
    match failed.len() {
        0 => Ok(()),
        n => anyhow::bail!(
            "{n} of {} directions have no answer (listed above); the others were written",
            args.directions
        ),
    }
}

fn failure_name(f: Failure) -> &'static str {
    match f {
        Failure::Slip => "slip",
        Failure::Tip => "tip",
    }
}
