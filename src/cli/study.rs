//! `coresim study PLAN.ron`: a design study — the plan's points run on worker threads into a folder
//! (resumable, shardable), a table on stdout, CSV, JSON and plots in the folder.

use std::io::IsTerminal;
use std::path::PathBuf;

use crate::experiments::study::Plan;
use crate::experiments::study::execute::{self, POINTS_FILE, Shard};
use crate::experiments::study::record::cell_text;
use crate::experiments::study::report::{CSV_FILE, JSON_FILE};
use crate::runtime::StopFlag;

/// Rows printed on stdout; the CSV has them all.
const SHOWN_ROWS: usize = 40;

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Study plan (RON), e.g. assets/studies/arm_mount.ron.
    pub plan: PathBuf,
    /// Output folder (default: out/study/<plan file name>). A rerun into it resumes: points already
    /// there are kept.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads (default: all cores; at most 4 per core). The output does not depend on it.
    #[arg(long, allow_hyphen_values = true)]
    pub threads: Option<usize>,
    /// Compute only the I-th of N interleaved shares (1 ≤ I ≤ N), e.g. one Slurm array task;
    /// `coresim merge` joins the shards.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<Shard>,
    /// Set a field of the base scenario as if its file said so (a RON value; repeatable, applied
    /// after the plan's own `set`): `friction.static_mu=0.3`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let plan = Plan::load(&args.plan, &args.set)?;
    let threads = super::common::threads(args.threads)?;
    let out = args.out.clone().unwrap_or_else(|| {
        let stem = args
            .plan
            .file_stem()
            .map_or("study".into(), |s| s.to_string_lossy().to_string());
        PathBuf::from("out/study").join(stem)
    });
    let share = match args.shard {
        Some(s) => format!(", shard {}/{}", s.index, s.count),
        None => String::new(),
    };
    println!(
        "Study: {} — {} points{share}, factors {}; responses {}; into {}",
        plan.name,
        plan.points.len(),
        plan.factors
            .iter()
            .map(|f| f.name.as_str())
            .collect::<Vec<_>>()
            .join(", "),
        plan.responses
            .iter()
            .map(|r| r.name())
            .collect::<Vec<_>>()
            .join(", "),
        out.display()
    );
    let bar = super::common::progress_bar(0, &format!("study {}", plan.name));
    let logged = std::sync::atomic::AtomicUsize::new(0);
    let terminal = std::io::stderr().is_terminal();
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
        // Without a terminal (a cluster's log), a line at each tenth.
        let tenth = done * 10 / total.max(1);
        if !terminal && logged.fetch_max(tenth + 1, std::sync::atomic::Ordering::Relaxed) <= tenth {
            eprintln!("study {}: {done} of {total} points", plan.name);
        }
    };
    let stop = StopFlag::on_signals()?;
    let done = execute::run(&plan, &out, args.shard, threads, &progress, &|| {
        stop.requested()
    })?;
    bar.finish_and_clear();
    if !done.complete() {
        anyhow::bail!(
            "interrupted: {} of {} points are in {}; run the same command again to resume",
            done.records.len(),
            done.share,
            out.join(POINTS_FILE).display()
        );
    }
    if args.shard.is_none() {
        crate::plot::study::write(&out, &done.meta, &done.records)?;
    }
    if done.kept > 0 {
        println!(
            "  resumed: {} points were already in {}",
            done.kept,
            out.display()
        );
    }
    let columns = plan.columns();
    let header: Vec<&str> = plan
        .factors
        .iter()
        .map(|f| f.name.as_str())
        .chain(
            columns
                .iter()
                .map(String::as_str)
                .filter(|c| !c.ends_with("_detail")),
        )
        .collect();
    println!("  {}", header.join("  "));
    for r in done.records.iter().take(SHOWN_ROWS) {
        let cells: Vec<String> = r
            .factors
            .0
            .iter()
            .map(|(_, v)| cell_text(v))
            .chain(
                columns
                    .iter()
                    .filter(|c| !c.ends_with("_detail"))
                    .map(|c| r.responses.get(c).map_or(String::new(), shown)),
            )
            .collect();
        println!("  {}", cells.join("  "));
    }
    if done.records.len() > SHOWN_ROWS {
        println!(
            "  … {} more rows in {}",
            done.records.len() - SHOWN_ROWS,
            CSV_FILE
        );
    }
    let failed: Vec<_> = done
        .records
        .iter()
        .filter(|r| !r.errors.is_empty())
        .collect();
    for r in failed.iter().take(10) {
        println!("  point {}: {}", r.index, r.errors.join("; "));
    }
    match args.shard {
        Some(s) => println!(
            "wrote shard {}/{} to {}; join the shards with `coresim merge OUT SHARD_DIR...`",
            s.index,
            s.count,
            out.join(POINTS_FILE).display()
        ),
        None => println!(
            "wrote {}, {JSON_FILE} and the plots in {}",
            out.join(CSV_FILE).display(),
            out.display()
        ),
    }
    if !failed.is_empty() {
        println!(
            "  {} of {} points have a response that could not be computed (the errors column says why)",
            failed.len(),
            done.records.len()
        );
    }
    Ok(())
}

/// A value for the terminal: numbers to five significant figures.
fn shown(v: &serde_json::Value) -> String {
    match v.as_f64() {
        Some(x) if v.is_f64() => crate::number::shown(round5(x)),
        _ => cell_text(v),
    }
}

fn round5(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let scale = 10f64.powi(4 - x.abs().log10().floor() as i32);
    (x * scale).round() / scale
}
