//! Paced lateness on this host: a bare sleep-then-spin loop with nothing in it (the host's own
//! floor), and, with `--scenario`, coresim's tick loop paced the same way right after it in the
//! same process (the scenario's ticks, a force program, and with `--device` the UDP device link
//! polled and answered every tick), both measured by the pacer the physics thread is to use
//! (`coresim::runtime::pacing::Pacer`). For issue 13's benchmark.
//!
//! ```sh
//! cargo run --release --example pacing_probe -- --seconds 60 --rate 1000 [--margin-us 200]
//!     [--scenario assets/scenarios/rocky8_flat.ron [--program assets/programs/ramp_tool.ron]
//!      [--device udp:127.0.0.1:47800]] [--cpu N] [--rt PRIORITY] [--slack-ns NS] [--json FILE]
//! ```
//!
//! Prints p50/p99/p99.9/max start lateness, late ticks and the longest late run of each loop, and
//! the same as the summary's `pacing` JSON object. Drive `--device` with `examples/udp_device`.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use clap::Parser;
use coresim::input::coupling::{CouplingParams, Mapping, VirtualCoupling};
use coresim::input::device::DeviceLimits;
use coresim::input::program::{self, PointNames, Program, body_names};
use coresim::input::udp::{LinkTiming, UdpLink, parse_device};
use coresim::input::wire::{FEEDBACK_ACTIVE, FEEDBACK_SATURATED, FeedbackDatagram};
use coresim::math::{DQuat, DVec3};
use coresim::runtime::pacing::{
    Pacer, PacerConfig, PacingReport, pin_to_cpu, set_realtime_priority, set_timer_slack,
};
use coresim::runtime::{ForceSource, ProgramSource, prepare_file, tick_once};

#[derive(Parser)]
struct Args {
    /// How long to run each loop, s.
    #[arg(long, default_value_t = 60.0)]
    seconds: f64,
    /// Tick rate of the bare loop, Hz (a scenario's loop runs at its own rate).
    #[arg(long, default_value_t = 1000)]
    rate: u32,
    /// Spin margin before each deadline, µs.
    #[arg(long)]
    margin_us: Option<u64>,
    /// Also pace this scenario's ticks.
    #[arg(long)]
    scenario: Option<PathBuf>,
    /// A force program applied in the scenario's loop.
    #[arg(long)]
    program: Option<PathBuf>,
    /// Poll and answer a UDP device link in the scenario's loop (`udp:HOST:PORT`).
    #[arg(long)]
    device: Option<String>,
    /// Pin to this CPU.
    #[arg(long)]
    cpu: Option<usize>,
    /// Ask for SCHED_FIFO at this priority.
    #[arg(long)]
    rt: Option<i32>,
    /// Timer slack, ns (Linux default 50 000).
    #[arg(long)]
    slack_ns: Option<u64>,
    /// Write the pacing objects here (`{"bare": .., "coresim": ..}`).
    #[arg(long)]
    json: Option<PathBuf>,
}

fn config(args: &Args, period: Duration) -> PacerConfig {
    let mut config = PacerConfig::for_period(period);
    if let Some(us) = args.margin_us {
        config.spin_margin = Duration::from_micros(us).min(period);
    }
    config
}

fn bare(args: &Args) -> PacingReport {
    let period = Duration::from_secs(1) / args.rate;
    let ticks = (args.seconds * f64::from(args.rate)).round() as u64;
    let mut pacer = Pacer::new(config(args, period), Instant::now(), 0);
    for tick in 0..ticks {
        pacer.wait(tick);
    }
    pacer.report()
}

fn coresim_loop(args: &Args, scenario: &std::path::Path) -> anyhow::Result<PacingReport> {
    let prepared = prepare_file(scenario)?;
    let model = &prepared.model;
    let mut sources: Vec<Box<dyn ForceSource>> = prepared.script.sources()?;
    if let Some(path) = &args.program {
        let bodies = body_names(model);
        let names = PointNames::of(model, &bodies);
        let file = path.display().to_string();
        let program = Program::compile(&program::load(path)?, &file, &names, model.dt_s)?;
        sources.push(Box::new(ProgramSource(program)));
    }
    let mut link = match &args.device {
        Some(d) => Some(UdpLink::bind(parse_device(d)?, LinkTiming::default())?),
        None => None,
    };
    // A soft coupling at the tool tip, for the link's replies (not applied: the step gains its
    // implicit coupling in the lead's wiring).
    let mut coupling = VirtualCoupling::new(
        CouplingParams {
            mapping: Mapping {
                scale: 5.0,
                offset_m: DVec3::ZERO,
                rotation: DQuat::IDENTITY,
            },
            stiffness_n_per_m: 1000.0,
            damping_ns_per_m: 5.0,
            force_scale: 0.1,
            homing_s: 0.5,
            guidance: None,
            guidance_stiffness_n_per_m: 0.0,
        },
        DeviceLimits::default(),
    )?;
    let period = Duration::from_secs_f64(model.dt_s);
    let ticks = (args.seconds / model.dt_s).round() as u64;
    let mut state = prepared.start.clone();
    let start = Instant::now();
    let mut pacer = Pacer::new(config(args, period), start, state.tick);
    for _ in 0..ticks {
        pacer.wait(state.tick);
        let device = link.as_mut().map(|l| l.poll(start.elapsed().as_secs_f64()));
        tick_once(model, &mut state, &mut sources)?;
        if let (Some(link), Some(status)) = (link.as_mut(), device) {
            let s = &state.snapshot;
            coupling.set_gain(status.gain);
            let terms = coupling.update(
                state.time_s(model),
                &status.device.unwrap_or_default(),
                s.tool_tip,
            );
            let feedback = coupling.feedback(terms.force(s.tool_tip, s.tool_tip_velocity));
            let active = if coupling.active() {
                FEEDBACK_ACTIVE
            } else {
                0
            };
            let saturated = if feedback.saturated {
                FEEDBACK_SATURATED
            } else {
                0
            };
            link.reply(&FeedbackDatagram {
                flags: active | saturated,
                sequence: status.sequence.unwrap_or(0),
                tick: state.tick,
                force_n: feedback.force_n,
                point_m: s.tool_tip,
                ground_reaction_n: s.grf_sum(),
            });
        }
    }
    if let Some(link) = &link {
        println!("device link: {:?}", link.counters());
    }
    Ok(pacer.report())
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
    let bare = bare(&args);
    println!(
        "bare loop, {} Hz, {} s: {}",
        args.rate,
        args.seconds,
        bare.line()
    );
    let mut out = serde_json::json!({ "bare": bare });
    if let Some(scenario) = &args.scenario {
        let report = coresim_loop(&args, scenario)?;
        println!("coresim loop, {} s: {}", args.seconds, report.line());
        out["coresim"] = serde_json::to_value(&report)?;
    }
    let json = serde_json::to_string_pretty(&out)?;
    println!("{json}");
    if let Some(path) = &args.json {
        std::fs::write(path, json)?;
    }
    Ok(())
}
