//! `coresim sweep`: the slip boundary (paper Fig. 10) — slip force against ground friction, simulated
//! and quasi-static, as a table, CSV, JSON and a plot.

use std::io::Write;
use std::path::PathBuf;

use anyhow::Context;

use super::common::{parse_vec3, progress_bar, write_json};
use crate::experiments::slip_boundary::{BoundaryPoint, Failure, sweep};
use crate::plot::LinePlot;
use crate::scenario;

/// Most bisection steps: 40 halvings narrow the bracket below 1e-12 of its top, past any physics.
const MAX_ITERATIONS: u32 = 40;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON); its arm pose, mass and slope are kept, its friction is swept (a soil is
    /// replaced by Coulomb friction).
    #[arg(default_value = "assets/scenarios/rocky8_flat.ron")]
    pub scenario: PathBuf,
    /// Friction coefficients to sweep, comma separated.
    #[arg(
        long,
        default_value = "0.2,0.3,0.4,0.5,0.6,0.7,0.8",
        allow_hyphen_values = true
    )]
    pub mu: String,
    /// Direction of the horizontal force at the tool tip, "X,Y,Z" (normalised; −x pushes the rover back,
    /// as a rock's reaction to a horizontal tool does).
    #[arg(long, default_value = "-1,0,0", allow_hyphen_values = true)]
    pub direction: String,
    /// Bisection steps per point (each halves the bracket, starting from 1.5·μ·m·g).
    #[arg(long, default_value_t = 10, allow_hyphen_values = true)]
    pub iterations: u32,
    /// Worker threads (default: all cores; at most 4 per core).
    #[arg(long, allow_hyphen_values = true)]
    pub threads: Option<usize>,
    /// Output folder.
    #[arg(long, default_value = "out/sweep")]
    pub out: PathBuf,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order):
    /// `friction.static_mu=0.3`, `arm.mount_m=(0.1,0.0,0.35)`, `arm.joint_targets_deg[1]=-10`,
    /// `tool=Some(RotaryFriction((preload_n: 100.0)))`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let file = args.scenario.display().to_string();
    let scenario = scenario::set::load_with(&args.scenario, &args.set)?;
    let mus = args
        .mu
        .split(',')
        .map(|m| {
            let v: f64 = m
                .trim()
                .parse()
                .with_context(|| format!("--mu {:?}: {m:?} is not a number", args.mu))?;
            anyhow::ensure!(
                v.is_finite() && v > 0.0 && v <= crate::model::MAX_MU,
                "--mu {:?}: {} must be in (0, {}]",
                args.mu,
                crate::number::shown(v),
                crate::model::MAX_MU
            );
            Ok(v)
        })
        .collect::<anyhow::Result<Vec<f64>>>()?;
    let direction = parse_vec3("--direction", &args.direction)?;
    anyhow::ensure!(
        direction.z == 0.0 && direction.length() > 0.0,
        "--direction {:?}: must be horizontal and non-zero",
        args.direction
    );
    anyhow::ensure!(
        (1..=MAX_ITERATIONS).contains(&args.iterations),
        "--iterations {}: must be 1 to {MAX_ITERATIONS}",
        args.iterations
    );
    let direction = direction.normalize();
    let threads = super::common::threads(args.threads)?;
    let bar = progress_bar(mus.len() as u64, "sweeping friction");
    let results = sweep(
        &scenario,
        &file,
        &mus,
        direction,
        args.iterations,
        threads,
        || bar.inc(1),
    );
    bar.finish_and_clear();
    let (points, failed): (Vec<_>, Vec<_>) = results.into_iter().partition(Result::is_ok);
    let points: Vec<BoundaryPoint> = points.into_iter().filter_map(Result::ok).collect();
    let failed: Vec<_> = failed.into_iter().filter_map(Result::err).collect();
    if points.is_empty() {
        for e in &failed {
            eprintln!("  no point for {e}");
        }
        if let Some(note) = tool_note(&scenario) {
            eprintln!("  {note}");
        }
        anyhow::bail!(
            "{}: none of the {} points has an answer (reasons above); nothing was written",
            file,
            mus.len()
        );
    }
    let on_slope = scenario.terrain.slope_deg > 0.0;

    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let csv_path = args.out.join("slip_boundary.csv");
    crate::output::write_atomic(&csv_path, |csv| {
        writeln!(
            csv,
            "mu,slip_force_n,resolution_n,failure,quasi_static_n,mu_weight_n"
        )?;
        for p in &points {
            writeln!(
                csv,
                "{},{},{},{},{},{}",
                p.mu,
                p.slip_force_n,
                p.resolution_n,
                match p.failure {
                    Failure::Slip => "slip",
                    Failure::Tip => "tip",
                },
                p.quasi_static_n.map_or(String::new(), |q| q.to_string()),
                p.mu_weight_n
            )?;
        }
        Ok(())
    })
    .with_context(|| format!("writing {}", csv_path.display()))?;
    write_json(&args.out.join("slip_boundary.json"), &points)?;
    let series = |f: &dyn Fn(&BoundaryPoint) -> Option<f64>| {
        points
            .iter()
            .filter_map(|p| f(p).map(|y| (p.mu, y)))
            .collect()
    };
    let png = args.out.join("slip_boundary.png");
    LinePlot::new(
        "Slip boundary: horizontal tool force the braked rover resists",
        "wheel–ground friction μ",
        "force at the tool tip (N)",
    )
    .series(
        "simulated slip force (slips above)",
        series(&|p| (p.failure == Failure::Slip).then_some(p.slip_force_n)),
    )
    .series(
        "simulated tip-over force (a wheel lifts)",
        series(&|p| (p.failure == Failure::Tip).then_some(p.slip_force_n)),
    )
    .series("quasi-static limit", series(&|p| p.quasi_static_n))
    .series(
        "μ·m·g (push through the wheel centre)",
        series(&|p| (!on_slope).then_some(p.mu_weight_n)),
    )
    .write_png(&png)?;
    // The files are written before anything is printed, so `coresim sweep | head` loses none of them.
    println!(
        "Slip boundary: {} — force at the tool tip along ({:.2}, {:.2}, {:.2}){}",
        scenario.name,
        direction.x,
        direction.y,
        direction.z,
        if on_slope {
            format!(
                ", on a {}° slope (quasi-static limit includes gravity's pull along the ground)",
                scenario.terrain.slope_deg
            )
        } else {
            String::new()
        }
    );
    if let Some(note) = tool_note(&scenario) {
        println!("  {note}");
    }
    println!(
        "    μ   fails at (sim) N     how    quasi-static N   diff{}",
        if on_slope { "" } else { "     μ·m·g N" }
    );
    for p in &points {
        let (qs, diff) = match p.quasi_static_n {
            Some(q) => (
                format!("{q:>10.2}"),
                format!("{:+5.2} %", 100.0 * (p.slip_force_n - q) / q),
            ),
            None => (format!("{:>10}", "—"), "       ".to_string()),
        };
        let mu_weight = if on_slope {
            String::new()
        } else {
            format!("   {:>8.2}", p.mu_weight_n)
        };
        println!(
            "  {:.2}   {:>8.2} ± {:<5.2}   {:<5}  {qs}   {diff}{mu_weight}",
            p.mu,
            p.slip_force_n,
            p.resolution_n,
            match p.failure {
                Failure::Slip => "slip",
                Failure::Tip => "TIP",
            },
        );
    }
    println!(
        "  below the curve the rover holds; above it, it slips (or, marked TIP, lifts a wheel first)"
    );
    for e in &failed {
        println!("  no point for {e}");
    }
    println!(
        "wrote {}, slip_boundary.json, {}",
        csv_path.display(),
        png.display()
    );
    match failed.len() {
        0 => Ok(()),
        n => anyhow::bail!(
            "{n} of {} points have no answer (listed above); the others were written",
            mus.len()
        ),
    }
}

/// What the scenario's tool does to the sweep, when it has one: it presses on during every push.
fn tool_note(scenario: &scenario::Scenario) -> Option<String> {
    scenario.tool.as_ref().map(|tool| {
        format!(
            "the scenario's {} tool presses on during every push: the forces are on top of its load \
             (`--set tool=None` sweeps the bare rover)",
            tool.kind().name()
        )
    })
}
