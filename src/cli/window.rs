//! `coresim run --window`: the live simulation in a winit window (cargo feature `window`): drag to push,
//! pause/step/reset, HUD; `--window-script` replays input in lockstep, `--window-screenshot` saves the
//! last frame. The summary JSON gets a `window` section (frames, drags, the coupling force's history)
//! beside the run's own fields (its `pacing` has the physics thread's lateness).

use super::run::Args;
use crate::runtime::{Prepared, Replay, Summary};

/// Runs `prepared` in the window as `args` say, then ends it as `coresim run` does
/// ([`super::run::print_outcome`], [`super::run::run_result`]): the summary JSON is what `report` makes of
/// the summary, with the window's section added as `window`.
#[cfg(feature = "window")]
pub fn run(
    args: &Args,
    prepared: Prepared,
    program: Option<&std::path::Path>,
    replay: Option<Replay>,
    ramped: bool,
    report: impl FnOnce(&Summary) -> serde_json::Value,
) -> anyhow::Result<()> {
    use std::sync::Arc;

    use super::common::{parse_camera, parse_size};
    use crate::runtime::{self, LatestSnapshot, Pacing, RunControl, RunOptions};
    use crate::window::{DragHandle, Session, SessionParts, WindowScript};

    anyhow::ensure!(
        args.device.is_none(),
        "--device with --window: not supported yet (the window drives its own coupling by the mouse)"
    );
    anyhow::ensure!(
        args.mcap.is_none(),
        "--mcap with --window: not supported (a reset, R, starts the run over inside the same log, \
         so its times would repeat); log without --window"
    );
    anyhow::ensure!(
        args.record.is_none(),
        "--record with --window: not supported (a reset, R, starts the run over inside the same \
         record, so its ticks would repeat); record without --window, or take --summary"
    );
    let Prepared {
        model,
        script,
        start,
    } = prepared;
    let window_script = match &args.window_script {
        Some(path) => Some(WindowScript::load(path)?),
        None => None,
    };
    let camera_text = window_script
        .as_ref()
        .and_then(|s| s.camera.clone())
        .unwrap_or_else(|| args.camera.clone());
    let flag = match window_script.as_ref().and_then(|s| s.camera.as_ref()) {
        Some(_) => "the window script's `camera`",
        None => "--camera",
    };
    let camera = parse_camera(flag, &camera_text)?;
    let size = match window_script.as_ref().and_then(|s| s.size) {
        Some(s) => s,
        None => parse_size(&args.size)?,
    };
    let lockstep = window_script.as_ref().is_some_and(|s| s.lockstep);
    // Until closed, unless --duration.
    let ticks = match args.duration {
        Some(d) => crate::model::plausibility::run_ticks(d, model.tick_rate_hz)
            .map_err(|reason| anyhow::anyhow!("--duration {d}: {reason}"))?,
        None => u64::MAX / 2,
    };
    super::outputs::run_plan(args, program)
        .file("--window-screenshot", args.window_screenshot.as_deref())
        .prepare()?;
    let (drag, drag_source) = DragHandle::new();
    let mut sources: Vec<Box<dyn runtime::ForceSource>> = vec![Box::new(drag_source)];
    match replay {
        Some(r) => sources.push(Box::new(r)),
        None => sources.extend(script.sources()?),
    }
    let model = Arc::new(model);
    let latest = LatestSnapshot::default();
    let control = RunControl::new(lockstep);
    // SIGINT/SIGTERM: the physics stops at a tick boundary and the window closes.
    let stop = runtime::StopFlag::on_signals()?;
    let running = runtime::run(
        model.clone(),
        start.clone(),
        sources,
        RunOptions {
            ticks,
            pacing: if lockstep {
                Pacing::Free
            } else {
                Pacing::Realtime
            },
            record: None, // refused above
            mcap: None,   // refused above
            record_every: 1,
            tap_every: None,
            latest: Some(latest.clone()),
            progress: None,
            control: Some(control.clone()),
            stop: Some(stop.clone()),
            coring: script.coring_monitor(&model),
            operation: script.operation_monitor(),
            cpu: args.cpu,
            rt_priority: args.rt,
        },
    )?;
    let mut session = Session::new(SessionParts {
        model: model.clone(),
        start: start.snapshot,
        latest,
        control: control.clone(),
        drag,
        camera,
        size,
        script: window_script,
        screenshot: args.window_screenshot.clone(),
        interrupt: Some(stop.clone()),
    });
    let shown = crate::render::window::show(size.0, size.1, &model.name, &mut session);
    // However the window ended (closed, script done, error), stop the physics and report.
    control.stop();
    let outcome = running.join()?;
    shown?;
    let window = session.finish()?;
    let mut json = report(&outcome.summary);
    let section = serde_json::to_value(&window)?;
    match &mut json {
        serde_json::Value::Object(fields) => {
            fields.insert("window".into(), section);
        }
        other => *other = serde_json::json!({ "run": other.take(), "window": section }),
    }
    let line = format!(
        "  window: {} frames at {:.1} frames/s ({}x{}); coupling peak {:.2} N, mean {:.2} N over {} ticks",
        window.frames,
        window.frames_per_s,
        window.size.0,
        window.size.1,
        window.coupling.peak_magnitude_n,
        window.coupling.mean_magnitude_n,
        window.coupling.active_ticks
    );
    super::run::print_outcome(args, &outcome.summary, &json, model.dt_s, ramped, &[line])?;
    super::run::run_result(outcome, &stop)
}

#[cfg(feature = "window")]
impl crate::render::window::WindowApp for crate::window::Session {
    fn input(&mut self, event: crate::window::controls::InputEvent) {
        crate::window::Session::input(self, event);
    }
    fn next_frame(&mut self) -> Option<crate::render::Frame> {
        crate::window::Session::next_frame(self)
    }
    fn drawn(&mut self, image: &mut crate::render::Image) {
        crate::window::Session::drawn(self, image);
    }
    fn take_resize(&mut self) -> Option<(u32, u32)> {
        crate::window::Session::take_resize(self)
    }
}

#[cfg(not(feature = "window"))]
pub fn run(
    _: &Args,
    _: Prepared,
    _: Option<&std::path::Path>,
    _: Option<Replay>,
    _: bool,
    _: impl FnOnce(&Summary) -> serde_json::Value,
) -> anyhow::Result<()> {
    anyhow::bail!(
        "--window needs coresim built with the `window` feature: cargo run --release --features window -- run ..."
    )
}
