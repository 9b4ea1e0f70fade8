//! `coresim run --window`: the live simulation in a winit window (cargo feature `window`).

use crate::model::Model;
use crate::render::Camera;
use crate::runtime::{LatestSnapshot, Running};
use crate::sim::snapshot::Snapshot;

#[cfg(feature = "window")]
pub fn show(
    model: &Model,
    start: &Snapshot,
    latest: &LatestSnapshot,
    running: &Running,
    camera: Camera,
    (w, h): (u32, u32),
) -> anyhow::Result<()> {
    let extractor = crate::render::extract::Extractor::new(model, start);
    let mut shown_last = false;
    crate::render::window::show(w, h, &model.name, || {
        // One more frame after the run ends, so the window closes on the final state.
        if shown_last {
            return None;
        }
        shown_last = running.is_finished();
        latest.get().map(|s| extractor.frame(model, &s, camera))
    })?;
    Ok(())
}

#[cfg(not(feature = "window"))]
pub fn show(
    _: &Model,
    _: &Snapshot,
    _: &LatestSnapshot,
    _: &Running,
    _: Camera,
    _: (u32, u32),
) -> anyhow::Result<()> {
    anyhow::bail!(
        "--window needs coresim built with the `window` feature: cargo run --release --features window -- run ..."
    )
}
