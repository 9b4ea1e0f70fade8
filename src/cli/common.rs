//! Pieces the subcommands share: loading a model, parsing vectors, progress, JSON output.

use std::path::Path;

use anyhow::Context;

use crate::input::program::{LoadPointSpec, LoadSpec};
use crate::math::DVec3;
use crate::runtime::{Prepared, prepare};
use crate::scenario::{self, Scenario};

/// Loads a scenario file with the command line's `--set` flags `sets`, applies its other overrides to
/// it, and prepares it.
pub fn load_prepared(
    path: &Path,
    sets: &[String],
    overrides: &ScenarioOverrides,
) -> anyhow::Result<Prepared> {
    let mut s = scenario::set::load_with(path, sets)?;
    overrides.apply(&mut s)?;
    Ok(prepare(&s, &path.display().to_string())?)
}

/// Parses "x,y,z" into a finite vector; `flag` names the option in errors.
pub fn parse_vec3(flag: &str, text: &str) -> anyhow::Result<DVec3> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    anyhow::ensure!(
        parts.len() == 3,
        "{flag} {text:?}: expected three comma-separated numbers"
    );
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = p
            .parse::<f64>()
            .with_context(|| format!("{flag} {text:?}: {p:?} is not a number"))?;
        anyhow::ensure!(slot.is_finite(), "{flag} {text:?}: {p} is not finite");
    }
    Ok(DVec3::from_array(v))
}

/// Most worker threads a command starts per CPU core: more only queue for the same cores (and 10⁸
/// threads never start).
pub const MAX_THREADS_PER_CORE: usize = 4;

/// The `--threads` a command runs with: `given`, at least 1 and at most [`MAX_THREADS_PER_CORE`] per
/// core of this machine, or one per core when not given.
pub fn threads(given: Option<usize>) -> anyhow::Result<usize> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let most = MAX_THREADS_PER_CORE * cores;
    match given {
        None => Ok(cores),
        Some(n) if (1..=most).contains(&n) => Ok(n),
        Some(n) => anyhow::bail!(
            "--threads {n}: must be 1 to {most} ({MAX_THREADS_PER_CORE} per core, {cores} cores here)"
        ),
    }
}

/// A progress bar on stderr, hidden when stderr is not a terminal.
pub fn progress_bar(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(len),
        indicatif::ProgressDrawTarget::stderr(),
    );
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {percent}% ({eta} left)")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message(what.to_string());
    bar
}

/// Writes a value as pretty JSON, atomically, creating the parent folder.
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> anyhow::Result<()> {
    let text = serde_json::to_string_pretty(value)?;
    crate::output::write_bytes(path, (text + "\n").as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

/// What `run` and `render` may change in a scenario: the ground (`--soil`) and the pushes (`--push` and
/// friends).
#[derive(Debug, clap::Args)]
pub struct ScenarioOverrides {
    /// Replace the scenario's ground by this soil preset (VK1, VK2, PF, MER, SandyLoam).
    #[arg(long)]
    pub soil: Option<String>,
    /// Push with this force, N, world frame, "FX,FY,FZ" or "FX,FY,FZ@POINT" (POINT as for --push-at).
    /// May be given several times: the pushes act together and replace the scenario's `push` and
    /// `pushes`.
    #[arg(long, value_name = "FX,FY,FZ[@POINT]", allow_hyphen_values = true)]
    pub push: Vec<String>,
    /// Where a push without "@POINT" acts: tool (tip), chassis, or a wheel name (lf, lm, lr, rf, rm, rr;
    /// at the wheel's centre).
    #[arg(long, default_value = "tool")]
    pub push_at: String,
    /// When the pushes start, s.
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub push_start: f64,
    /// Ramp the pushes linearly from zero over this long, s (0: a step).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub ramp: f64,
    /// Slip accommodation of the operational-space controller: on holds the tool tip in the world
    /// (the rock's frame), off holds it to the chassis. Overrides the scenario's choice.
    #[arg(long, value_parser = ["on", "off"])]
    pub accommodation: Option<String>,
    /// How the rover holds the hole against slip: brakes (braked wheels, the tool held to the chassis),
    /// arm (braked, the arm accommodating), wheels (wheel push-back), arm+wheels. Overrides the
    /// scenario's `stabilization` (its driven wheels kept) and `--accommodation`.
    #[arg(long, value_parser = ["brakes", "arm", "wheels", "arm+wheels"])]
    pub stabilization: Option<String>,
}

/// A `--push-at` or "@POINT" name as a load's point (a wheel's centre for a wheel name).
fn push_point(flag: &str, name: &str, wheels: Option<&[String]>) -> anyhow::Result<LoadPointSpec> {
    Ok(match name {
        "tool" => LoadPointSpec::ToolTip,
        "chassis" => LoadPointSpec::Chassis,
        w => {
            let wheels = wheels.unwrap_or_default();
            anyhow::ensure!(
                wheels.iter().any(|n| n == w),
                "{flag} {w:?}: expected tool, chassis or one of the rover's wheels, {}",
                wheels.join(", ")
            );
            LoadPointSpec::WheelCentre(w.to_string())
        }
    })
}

impl ScenarioOverrides {
    /// Edits the scenario: `--soil` replaces its ground (keeping its `soil_contact_angle`), `--push`
    /// its pushes (`push` goes; each `--push` is a load of `pushes`, a `RampHold`). Flag values are
    /// checked here so errors name the flag.
    pub fn apply(&self, s: &mut Scenario) -> anyhow::Result<()> {
        if let Some(name) = &self.soil {
            let spec = crate::soil::SoilSpec::Preset(name.clone());
            spec.compile().with_context(|| format!("--soil {name}"))?;
            s.soil = Some(spec);
        }
        if let Some(value) = &self.accommodation {
            let crate::scenario::ControllerSpec::Osc(osc) = &mut s.arm.controller else {
                anyhow::bail!(
                    "--accommodation {value}: the scenario's arm is under the joint PD servo; \
                     accommodation needs `arm: (controller: Osc((...)))`"
                );
            };
            osc.accommodation = value == "on";
        }
        if let Some(value) = &self.stabilization {
            let strategy = crate::scenario::Strategy::parse(value).map_err(anyhow::Error::msg)?;
            *s = crate::experiments::stabilize::under(s, strategy);
        }
        if self.push.is_empty() {
            return Ok(());
        }
        anyhow::ensure!(
            self.push_start.is_finite() && self.push_start >= 0.0,
            "--push-start {}: must be >= 0",
            self.push_start
        );
        anyhow::ensure!(
            self.ramp.is_finite() && self.ramp >= 0.0,
            "--ramp {}: must be >= 0",
            self.ramp
        );
        let mut pushes = Vec::with_capacity(self.push.len());
        let wheels = crate::model::wheel_names(&s.rover);
        let wheels = wheels.as_deref();
        for text in &self.push {
            let (vector, point) = match text.split_once('@') {
                Some((v, at)) => (v, push_point("--push", at, wheels)?),
                None => (
                    text.as_str(),
                    push_point("--push-at", &self.push_at, wheels)?,
                ),
            };
            let force = parse_vec3("--push", vector)?;
            anyhow::ensure!(
                force.length() <= crate::input::program::MAX_FORCE_N,
                "--push {text:?}: magnitude {} N exceeds the bound {:e} N on every applied force",
                crate::number::shown(force.length()),
                crate::input::program::MAX_FORCE_N
            );
            pushes.push(LoadSpec::ramp_hold(
                format!("--push {}", pushes.len() + 1),
                point,
                force.to_array(),
                self.push_start,
                self.ramp,
            ));
        }
        s.push = None;
        s.pushes = pushes;
        Ok(())
    }
}

/// Parses a camera (`iso`, ..., or "eye=x,y,z;target=x,y,z[;fov=deg]"); `flag` names it in errors.
pub fn parse_camera(flag: &str, text: &str) -> anyhow::Result<crate::render::Camera> {
    text.parse().with_context(|| flag.to_string())
}

/// Parses "WxH" image sizes.
pub fn parse_size(text: &str) -> anyhow::Result<(u32, u32)> {
    let (w, h) = text
        .split_once('x')
        .with_context(|| format!("--size {text:?}: expected WIDTHxHEIGHT, e.g. 640x480"))?;
    let parse = |s: &str| {
        s.trim()
            .parse::<u32>()
            .with_context(|| format!("--size {text:?}: {s:?} is not a whole number"))
    };
    Ok((parse(w)?, parse(h)?))
}
