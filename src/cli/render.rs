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
    let ticks = (args.at * f64::from(model.tick_rate_hz)).round() as u64;
    simulate(&model, &mut state, &mut script.sources()?, ticks, |_| {})?;
    let frame = Extractor::new(&model, &start.snapshot).frame(&model, &state.snapshot, camera);
    renderer.render(&frame)?.write_png(&args.out)?;
    println!(
        "{} at t = {:.3} s → {} ({w}×{h}, {})",
        model.name,
        state.snapshot.time_s,
        args.out.display(),
        renderer.adapter_info().name
    );
    Ok(())
}
