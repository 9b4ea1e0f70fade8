//! Pieces the subcommands share: loading a model, parsing vectors, progress, JSON output.

use std::path::Path;

use anyhow::Context;

use crate::math::DVec3;
use crate::model::layout::{WHEEL_NAMES, wheel_index};
use crate::runtime::{Prepared, prepare};
use crate::scenario::{self, PointSpec, PushSpec, Scenario};

/// Loads a scenario file, applies the command line's overrides to it, and prepares it.
pub fn load_prepared(path: &Path, overrides: &ScenarioOverrides) -> anyhow::Result<Prepared> {
    let mut s = scenario::load(path)?;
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

/// Writes a value as pretty JSON, creating the parent folder.
pub fn write_json(path: &Path, value: &impl serde::Serialize) -> anyhow::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let text = serde_json::to_string_pretty(value)?;
    std::fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))
}

/// What `run` and `render` may change in a scenario: the ground (`--soil`) and a push (`--push` and friends).
#[derive(Debug, clap::Args)]
pub struct ScenarioOverrides {
    /// Replace the scenario's ground by this soil preset (VK1, VK2, PF, MER, SandyLoam).
    #[arg(long)]
    pub soil: Option<String>,
    /// Push with this force, N, world frame, "FX,FY,FZ" (replaces the scenario's push).
    #[arg(long, value_name = "FX,FY,FZ", allow_hyphen_values = true)]
    pub push: Option<String>,
    /// Where the push acts: tool (tip), chassis, or a wheel name (lf, lm, lr, rf, rm, rr).
    #[arg(long, default_value = "tool")]
    pub push_at: String,
    /// When the push starts, s.
    #[arg(long, default_value_t = 0.5)]
    pub push_start: f64,
    /// Ramp the push linearly from zero over this long, s (0: a step).
    #[arg(long, default_value_t = 0.0)]
    pub ramp: f64,
    /// Slip accommodation of the operational-space controller: on holds the tool tip in the world
    /// (the rock's frame), off holds it to the chassis. Overrides the scenario's choice.
    #[arg(long, value_parser = ["on", "off"])]
    pub accommodation: Option<String>,
}

impl ScenarioOverrides {
    /// Edits the scenario: `--soil` replaces its ground (keeping its `soil_contact_angle`), `--push` its
    /// push. Flag values are checked here so errors name the flag.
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
        let Some(text) = &self.push else {
            return Ok(());
        };
        let force_n = parse_vec3("--push", text)?;
        let point = match self.push_at.as_str() {
            "tool" => PointSpec::ToolTip,
            "chassis" => PointSpec::Chassis,
            w => {
                wheel_index(w).with_context(|| {
                    format!(
                        "--push-at {w:?}: expected tool, chassis or one of {}",
                        WHEEL_NAMES.join(", ")
                    )
                })?;
                PointSpec::Wheel(w.to_string())
            }
        };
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
        s.push = Some(PushSpec {
            point,
            force_n: force_n.to_array(),
            start_s: self.push_start,
            ramp_s: self.ramp,
            duration_s: None,
        });
        Ok(())
    }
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
