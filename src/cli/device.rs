//! `--device` and `--coupling` on `run` and `inject`: which haptic device drives the virtual coupling,
//! and how it is coupled to the rover.

use std::path::Path;

use crate::input::coupling::CouplingSpec;
use crate::input::device::{DeviceLimits, HapticDevice, ScriptedDevice, load_trajectory};
use crate::input::program::{PointNames, body_names};
use crate::input::udp::{LinkTiming, UdpLink, parse_device};
use crate::model::Model;
use crate::runtime::{Device, DeviceSource};

/// Builds the device source `--device` names (`udp:HOST:PORT` or `script:FILE.ron`), coupled as
/// `--coupling FILE.ron` says (default: the tool tip; see `input::coupling::CouplingSpec`).
pub fn device_source(
    model: &Model,
    device: &str,
    coupling: Option<&Path>,
) -> anyhow::Result<(
    DeviceSource,
    std::sync::Arc<std::sync::Mutex<crate::runtime::DeviceReport>>,
)> {
    let (device, limits) = if let Some(file) = device.strip_prefix("script:") {
        let path = Path::new(file);
        let d = ScriptedDevice::new(&load_trajectory(path)?, file)?;
        let limits = d.limits();
        (Device::Scripted(d), limits)
    } else if device.starts_with("udp:") {
        let addr = parse_device(device)?;
        let link = UdpLink::bind(addr, LinkTiming::default())?;
        // Port 0 asks for any free port: the device driver needs to be told which.
        let bound = link
            .local_addr()
            .map_or_else(|_| addr.to_string(), |a| a.to_string());
        eprintln!("--device: listening on udp:{bound}");
        (Device::Udp(Box::new(link)), DeviceLimits::default())
    } else {
        anyhow::bail!(
            "--device {device:?}: expected udp:HOST:PORT (e.g. udp:127.0.0.1:47800) or script:FILE.ron"
        );
    };
    let (spec, file) = match coupling {
        Some(path) => {
            let file = path.display().to_string();
            let text = crate::scenario::read_text(path)?;
            let spec: CouplingSpec = crate::scenario::from_ron(&text, &file)?;
            (spec, file)
        }
        None => (CouplingSpec::default(), "(default coupling)".to_string()),
    };
    let bodies = body_names(model);
    let names = PointNames::of(model, &bodies);
    let (point, coupling) = spec.compile(&file, "coupling", &names, limits)?;
    Ok(DeviceSource::new(device, coupling, point))
}
