//! `coresim run`: simulate a scenario, print ground reaction forces and slip, optionally record every tick,
//! render frames or a video, or show a live window.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use super::common::{ScenarioOverrides, load_prepared, parse_camera, parse_size, progress_bar};
use super::frames::{FrameWriter, encode_video, ticks_per_frame};
use super::render_thread::RenderThread;

use crate::runtime::{self, Pacing, Prepared, RunOptions, RunOutcome, Summary};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON), e.g. assets/scenarios/rocky8_flat.ron.
    pub scenario: PathBuf,
    /// Simulated time, s (default: the scenario's duration_s).
    #[arg(long, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Pace the physics to the wall clock instead of running as fast as possible.
    #[arg(long)]
    pub realtime: bool,
    /// Write every tick to this CSV file.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Write the run as an MCAP log for Foxglove to this file: body transforms (`/tf`), the rover's
    /// shapes (`/rover`), force arrows (`/forces`), wheel forces, the tool's wrench and wheel events.
    #[arg(long, value_name = "FILE.mcap")]
    pub mcap: Option<PathBuf>,
    /// Record (--record and --mcap) every N-th tick only, and every tick where a wheel starts or stops
    /// slipping or touching or a first event is set (a decimated CSV cannot be replayed).
    #[arg(
        long,
        value_name = "N",
        default_value_t = 1,
        allow_negative_numbers = true
    )]
    pub record_every: i64,
    /// Write the summary as JSON to this file.
    #[arg(long)]
    pub summary: Option<PathBuf>,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order):
    /// `friction.static_mu=0.3`, `arm.mount_m=(0.1,0.0,0.35)`, `arm.joint_targets_deg[1]=-10`,
    /// `tool=Some(RotaryFriction((preload_n: 100.0)))`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
    #[command(flatten)]
    pub overrides: ScenarioOverrides,
    /// Render the run to PNG frames in this folder.
    #[arg(long)]
    pub frames: Option<PathBuf>,
    /// Frames per second of simulated time for --frames and --video.
    #[arg(long, default_value_t = 25, allow_hyphen_values = true)]
    pub fps: u32,
    /// Also encode the frames into this video with ffmpeg (needs --frames).
    #[arg(long, requires = "frames")]
    pub video: Option<PathBuf>,
    /// Camera for frames and window: iso, side, top, follow, or "eye=x,y,z;target=x,y,z[;fov=deg]".
    #[arg(long, default_value = "iso")]
    pub camera: String,
    /// Frame size, pixels.
    #[arg(long, default_value = "640x480")]
    pub size: String,
    /// A haptic device driving a virtual coupling to the rover: `udp:HOST:PORT` (wire format v1, see the
    /// README; e.g. udp:127.0.0.1:47800) or `script:FILE.ron` (a trajectory, e.g.
    /// assets/devices/push_tool.ron). Its reaction is rendered back to it.
    #[arg(long, value_name = "udp:HOST:PORT|script:FILE.ron")]
    pub device: Option<String>,
    /// How the device is coupled (RON `Coupling(...)`: point, workspace scale/offset/rotation, gains,
    /// force scale, homing, guidance); default: at the tool tip, 5× workspace, 2000 N/m.
    #[arg(long, value_name = "FILE.ron", requires = "device")]
    pub coupling: Option<PathBuf>,
    /// Pin the physics thread to this CPU (with --realtime; a clear line when the OS refuses).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub cpu: Option<usize>,
    /// Run the physics thread at this SCHED_FIFO real-time priority, 1–99 (where the OS allows; a
    /// clear line when it does not).
    #[arg(
        long,
        value_name = "PRIORITY",
        value_parser = clap::value_parser!(i32).range(1..=99),
        allow_hyphen_values = true
    )]
    pub rt: Option<i32>,
    /// Re-apply the inputs recorded in this CSV (`--record` of an earlier run of the same scenario)
    /// instead of the scenario's pushes and tool: the record is reproduced bit for bit.
    #[arg(long, value_name = "RUN.csv")]
    pub replay: Option<PathBuf>,
    /// Show the live simulation in a window: drag a body to push it, pause, step, reset (F1 lists the
    /// keys). Paced in real time, until closed or --duration; needs the `window` cargo feature.
    #[arg(long, conflicts_with = "frames")]
    pub window: bool,
    /// Replay the timed input events of this script in the window, the physics in lockstep with its
    /// frames (see assets/window/drag_chassis.ron).
    #[arg(long, requires = "window", value_name = "FILE.ron")]
    pub window_script: Option<PathBuf>,
    /// Save the window's last frame to this PNG (F12 screenshots are numbered beside it).
    #[arg(long, requires = "window", value_name = "FILE.png")]
    pub window_screenshot: Option<PathBuf>,
    /// Let --frames replace the frames in a folder that is not empty.
    #[arg(long)]
    pub overwrite: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let prepared = load_prepared(&args.scenario, &args.set, &args.overrides)?;
    execute(&args, prepared, None, |summary| serde_json::json!(summary))
}

/// Runs `prepared` as `args` say: prints the summary, then calls `report` with it and writes what it
/// returns as the summary JSON (`--summary`). `program` is the force program it runs (`inject
/// --script`), so no output replaces it.
pub fn execute(
    args: &Args,
    prepared: Prepared,
    program: Option<&std::path::Path>,
    report: impl FnOnce(&Summary) -> serde_json::Value,
) -> anyhow::Result<()> {
    let Prepared {
        model,
        script,
        start,
    } = prepared;
    let replay = match &args.replay {
        Some(path) => {
            let r = crate::runtime::Replay::load(path, &model)?;
            if let Some(d) = r.start_difference(&start.snapshot) {
                eprintln!(
                    "warning: --replay {}: recorded from another start: {d}. Its loads are \
                     re-applied to this scenario's start, so the run will not reproduce the record",
                    path.display()
                );
            }
            Some(r)
        }
        None => None,
    };
    let ramped = replay.is_none() && !script.program.loads.is_empty();
    if args.window {
        let prepared = Prepared {
            model,
            script,
            start,
        };
        return super::window::run(args, prepared, program, replay, ramped, report);
    }
    let duration = match &replay {
        Some(r) => args.duration.unwrap_or(r.len() as f64 * model.dt_s),
        None => args.duration.unwrap_or(script.duration_s),
    };
    let ticks = crate::model::plausibility::run_ticks(duration, model.tick_rate_hz)
        .map_err(|reason| anyhow::anyhow!("--duration {duration}: {reason}"))?;
    let camera = parse_camera("--camera", &args.camera)?;
    let size = parse_size(&args.size)?;
    anyhow::ensure!(
        args.record_every >= 1,
        "--record-every {}: must be a whole number of ticks ≥ 1",
        args.record_every
    );
    anyhow::ensure!(
        args.record_every == 1 || args.record.is_some() || args.mcap.is_some(),
        "--record-every {}: decimates --record and --mcap, and neither is given",
        args.record_every
    );
    let record_every = args.record_every as u64;
    super::outputs::run_plan(args, program).prepare()?;
    let stop = runtime::StopFlag::on_signals()?;
    let tap_every = match &args.frames {
        Some(_) => Some(ticks_per_frame(model.tick_rate_hz, args.fps)?),
        None => None,
    };
    let model = Arc::new(model);
    // Frames are rendered on their own thread, below the physics when paced (`render_thread`).
    let frames = match &args.frames {
        Some(dir) => {
            let (dir, m, snapshot) = (dir.clone(), model.clone(), start.snapshot);
            Some(RenderThread::start(
                move || FrameWriter::new(&dir, &m, &snapshot, camera, size),
                model.clone(),
                stop.clone(),
                args.realtime,
            )?)
        }
        None => None,
    };
    let progress = Arc::new(AtomicU64::new(0));
    let mut sources = match replay {
        Some(r) => vec![Box::new(r) as Box<dyn runtime::ForceSource>],
        None => script.sources()?,
    };
    let device = match &args.device {
        Some(d) => {
            let (source, report) =
                super::device::device_source(&model, d, args.coupling.as_deref())?;
            sources.push(Box::new(source));
            Some(report)
        }
        None => None,
    };
    let mut running = runtime::run(
        model.clone(),
        start.clone(),
        sources,
        RunOptions {
            ticks,
            pacing: if args.realtime {
                Pacing::Realtime
            } else {
                Pacing::Free
            },
            record: args.record.clone(),
            mcap: args.mcap.clone(),
            record_every,
            tap_every,
            latest: None,
            progress: Some(progress.clone()),
            control: None,
            stop: Some(stop.clone()),
            coring: script.coring_monitor(&model),
            operation: script.operation_monitor(),
            cpu: args.cpu,
            rt_priority: args.rt,
        },
    )?;
    let bar = progress_bar(
        ticks,
        if frames.is_some() {
            "simulating + rendering"
        } else {
            "simulating"
        },
    );
    if let (Some(render), Some(taps)) = (&frames, running.taps.take()) {
        render.feed(taps);
    }
    while !running.is_finished() {
        bar.set_position(progress.load(Ordering::Relaxed));
        std::thread::sleep(Duration::from_millis(50));
    }
    let frames = frames.map(RenderThread::finish).transpose()?;
    bar.finish_and_clear();
    let mut outcome = running.join()?;
    if let Some(report) = device {
        outcome.summary.device = Some(*report.lock().unwrap_or_else(|e| e.into_inner()));
    }
    let json = report(&outcome.summary);
    print_outcome(args, &outcome.summary, &json, model.dt_s, ramped, &[])?;
    if let Some(writer) = &frames {
        println!(
            "  frames: {} PNGs in {} ({} fps)",
            writer.written(),
            writer.dir().display(),
            args.fps
        );
        match &args.video {
            Some(video) if !outcome.summary.interrupted => {
                encode_video(writer.dir(), args.fps, video)?;
                println!("  video: {}", video.display());
            }
            // An earlier run's video must not stay beside this run's frames.
            Some(video) => {
                let _ = std::fs::remove_file(crate::output::atomic::through_links(video));
            }
            None => {}
        }
    }
    run_result(outcome, &stop)
}

/// Writes the summary JSON `json` (`--summary`), then prints the summary, the `extra` lines, a warning
/// when the paced physics fell behind the wall clock, the note on slip under a rising push (`ramped`),
/// and where the record and the summary went. Files first, then stdout: `coresim run ... | head` must
/// not lose the summary. Shared by `execute` and the window (`cli::window`).
pub(super) fn print_outcome(
    args: &Args,
    summary: &Summary,
    json: &serde_json::Value,
    dt_s: f64,
    ramped: bool,
    extra: &[String],
) -> anyhow::Result<()> {
    // A summary that cannot be written (a full disk) is reported after the console summary, which
    // still says what the run did.
    let mut summary_error = None;
    if let Some(path) = &args.summary
        && let Err(e) = super::common::write_json(path, json)
    {
        // The record is this run's: an earlier run's summary must not stay beside it.
        let _ = std::fs::remove_file(crate::output::atomic::through_links(path));
        summary_error = Some(e);
    }
    println!("{summary}");
    for line in extra {
        println!("{line}");
    }
    if let Some(warning) = runtime::fell_behind(summary, dt_s) {
        eprintln!("warning: {warning}");
    }
    if ramped && summary.slipped {
        println!(
            "  note: under a rising push the force at slip includes what was added while the wheels slid {:.1} mm;\n        \
             the force the rover holds (ramp, then hold) is what `coresim sweep` bisects for",
            1e3 * summary.slip_threshold_m
        );
    }
    let which = match args.record_every {
        1 => format!("{} ticks", summary.ticks),
        n => format!(
            "every {n}th of {} ticks and the ticks where something happened",
            summary.ticks
        ),
    };
    match &args.record {
        Some(path) if summary.record_error.is_some() => println!(
            "  record: {} (stopped early, see above)",
            crate::output::partial_path(path).display()
        ),
        Some(path) => println!("  record: {} ({which})", path.display()),
        None => {}
    }
    if let Some(path) = &args.mcap {
        println!(
            "  mcap: {} ({which}, on {}; open in Foxglove)",
            path.display(),
            runtime::MCAP_TOPICS.join(", ")
        );
    }
    match summary_error {
        // The record's failure is the run's error (`run_result`); this one is said beside it.
        Some(e) if summary.record_error.is_some() => eprintln!("error: {}", super::error_chain(&e)),
        Some(e) => return Err(e),
        None => {
            if let Some(path) = &args.summary {
                println!("  summary: {}", path.display());
            }
        }
    }
    Ok(())
}

/// How the run ends for the shell: a record that failed (a full disk) is an error saying what its
/// `.partial` keeps; an interrupt is [`runtime::Interrupted`] (exit status 130 or 143), a
/// divergence an error naming its likely cause; otherwise `Ok`. Shared by `execute` and the window.
pub(super) fn run_result(outcome: RunOutcome, stop: &runtime::StopFlag) -> anyhow::Result<()> {
    if let Some(e) = outcome.summary.record_error {
        return Err(anyhow::anyhow!(e).context(format!(
            "the record stopped the run at t = {:.3} s after {} ticks",
            outcome.summary.sim_time_s, outcome.summary.ticks
        )));
    }
    if outcome.summary.interrupted {
        return Err(runtime::Interrupted::new(
            stop.signal(),
            outcome.summary.sim_time_s,
            outcome.summary.ticks,
        )
        .into());
    }
    if let Some(d) = outcome.divergence {
        let cause = outcome.summary.divergence_cause.unwrap_or_default();
        return Err(anyhow::anyhow!("{d}; likely cause: {cause}")
            .context("the run stopped early; everything before the divergence was recorded"));
    }
    Ok(())
}
