//! A bare sleep-then-spin loop with nothing in it, measured by the same pacer the physics thread uses
//! (`coresim::runtime::pacing::Pacer`): the host's own floor for paced lateness, to compare a paced
//! coresim run against (issue 13's benchmark).
//!
//! ```sh
//! cargo run --release --example pacing_probe -- --seconds 60 --rate 1000 [--margin-us 200]
//!     [--cpu N] [--rt PRIORITY] [--slack-ns NS] [--json FILE]
//! ```
//!
//! Prints p50/p99/p99.9/max start lateness, late ticks and the longest late run, and the same as the
//! summary's `pacing` JSON object.

use std::time::{Duration, Instant};

use clap::Parser;
use coresim::runtime::pacing::{
    Pacer, PacerConfig, pin_to_cpu, set_realtime_priority, set_timer_slack,
};

#[derive(Parser)]
struct Args {
    /// How long to run, s.
    #[arg(long, default_value_t = 60.0)]
    seconds: f64,
    /// Tick rate, Hz.
    #[arg(long, default_value_t = 1000)]
    rate: u32,
    /// Spin margin before each deadline, µs.
    #[arg(long)]
    margin_us: Option<u64>,
    /// Pin the loop to this CPU.
    #[arg(long)]
    cpu: Option<usize>,
    /// Ask for SCHED_FIFO at this priority.
    #[arg(long)]
    rt: Option<i32>,
    /// Timer slack, ns (Linux default 50 000).
    #[arg(long)]
    slack_ns: Option<u64>,
    /// Write the pacing object here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    if let Some(cpu) = args.cpu {
        match pin_to_cpu(cpu) {
            Ok(()) => println!("pinned to CPU {cpu}"),
            Err(e) => println!("{e}"),
        }
    }
    if let Some(priority) = args.rt {
        match set_realtime_priority(priority) {
            Ok(()) => println!("SCHED_FIFO {priority}"),
            Err(e) => println!("{e}"),
        }
    }
    if let Some(ns) = args.slack_ns {
        match set_timer_slack(ns) {
            Ok(()) => println!("timer slack {ns} ns"),
            Err(e) => println!("{e}"),
        }
    }
    let period = Duration::from_secs(1) / args.rate;
    let mut config = PacerConfig::for_period(period);
    if let Some(us) = args.margin_us {
        config.spin_margin = Duration::from_micros(us).min(period);
    }
    let ticks = (args.seconds * f64::from(args.rate)).round() as u64;
    let start = Instant::now();
    let mut pacer = Pacer::new(config, start, 0);
    for tick in 0..ticks {
        pacer.wait(tick);
    }
    let wall = start.elapsed().as_secs_f64();
    let report = pacer.report();
    println!(
        "bare loop, {} Hz, {:.1} s ({wall:.2} s wall), spin margin {} µs",
        args.rate,
        args.seconds,
        config.spin_margin.as_micros()
    );
    println!("{}", report.line());
    let json = serde_json::to_string_pretty(&report)?;
    println!("{json}");
    if let Some(path) = args.json {
        std::fs::write(&path, json)?;
    }
    Ok(())
}
