//! `coresim render`: simulate a scenario headless up to a time and render that instant to a PNG.

use std::path::PathBuf;

use super::common::{ScenarioOverrides, load_prepared, parse_camera, parse_size};

use crate::render::extract::Extractor;
use crate::runtime::{Prepared, simulate};

#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON).
    pub scenario: PathBuf,
    /// Simulated time of the still, s.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub at: f64,
    /// Output PNG.
    #[arg(long, default_value = "out/frame.png")]
    pub out: PathBuf,
    /// Camera: iso, side, top, follow, or "eye=x,y,z;target=x,y,z[;fov=deg]" (m, degrees).
    #[arg(long, default_value = "iso")]
    pub camera: String,
    /// Image size, pixels.
    #[arg(long, default_value = "640x480")]
    pub size: String,
    /// Set a field of the scenario as if its file said so (a RON value; repeatable, applied in order):
    /// `friction.static_mu=0.3`, `arm.mount_m=(0.1,0.0,0.35)`, `arm.joint_targets_deg[1]=-10`,
    /// `tool=Some(RotaryFriction((preload_n: 100.0)))`.
    #[arg(long = "set", value_name = "PATH=VALUE", allow_hyphen_values = true)]
    pub set: Vec<String>,
    #[command(flatten)]
    pub overrides: ScenarioOverrides,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let Prepared {
        model,
        script,
        start,
    } = load_prepared(&args.scenario, &args.set, &args.overrides)?;
    let max = crate::model::plausibility::MAX_DURATION_S;
    anyhow::ensure!(
        args.at.is_finite() && (0.0..=max).contains(&args.at),
        "--at {}: must be in [0, {max}] s",
        args.at
    );
    let camera = parse_camera("--camera", &args.camera)?;
    let (w, h) = parse_size(&args.size)?;
    super::outputs::render_plan(&args).prepare()?;
    let mut renderer = super::frames::open_renderer(w, h)?;
    let mut state = start.clone();
    // The still is the snapshot of the tick at `--at` (nearest on the tick grid): that tick publishes
    // the configuration at its start with its contact forces, so it runs too — `run --frames` draws
    // its frame k from the same tick.
    let rate = f64::from(model.tick_rate_hz);
    let tick = (args.at * rate).round() as u64;
    if (tick as f64 / rate - args.at).abs() > 1e-9 {
        eprintln!(
            "note: --at {} is between ticks of the {} Hz grid; drawing the nearest, t = {} s",
            args.at,
            model.tick_rate_hz,
            tick as f64 / rate
        );
    }
    simulate(&model, &mut state, &mut script.sources()?, tick + 1, |_| {})?;
    let frame = Extractor::new(&model, &start.snapshot).frame(&model, &state.snapshot, camera);
    renderer.render(&frame)?.write_png(&args.out)?;
    let grf_z: f64 = state.snapshot.wheels.iter().map(|w| w.force.z).sum();
    println!(
        "{} at t = {:.3} s (vertical GRF sum {grf_z:.1} N) → {} ({w}×{h}, {})",
        model.name,
        state.snapshot.time_s,
        args.out.display(),
        renderer.adapter_info().name
    );
    Ok(())
}
