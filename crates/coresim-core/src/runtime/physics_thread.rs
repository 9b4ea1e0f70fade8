//! The fixed-rate physics thread: samples force sources, steps, publishes every snapshot.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, TrySendError, sync_channel};
use std::time::Instant;

use super::batch::{TickError, tick_once};
use super::control::{Gate, RunControl};
use super::coring::CoringMonitor;
use super::decimate::Decimator;
use super::diagnosis::likely_cause;
use super::force_source::ForceSource;
use super::interrupt::StopFlag;
use super::latest::LatestSnapshot;
use super::mcap_recorder::McapRecorder;
use super::operation::OperationMonitor;
use super::pacing::{Pacer, PacerConfig, Pacing};
use super::recorder::CsvRecorder;
use super::run_watch::RunWatch;
use super::summary::Summary;
use crate::model::Model;
use crate::sim::snapshot::Snapshot;
use crate::sim::{Divergence, State};

/// Snapshots in flight to the recorder before the physics thread waits for it.
const RECORD_QUEUE: usize = 4096;

/// How to run.
pub struct RunOptions {
    /// Ticks to take.
    pub ticks: u64,
    pub pacing: Pacing,
    /// Write every snapshot here as CSV.
    pub record: Option<PathBuf>,
    /// Write every snapshot here as an MCAP log (`McapRecorder`).
    pub mcap: Option<PathBuf>,
    /// Record (CSV and MCAP) every `n`-th tick only, and the ticks where something happened
    /// (`Decimator`); 1 records every tick.
    pub record_every: u64,
    /// Also send every `n`-th snapshot (from tick 0) over the returned channel, e.g. for video frames.
    pub tap_every: Option<u64>,
    /// Offer each snapshot to this slot (never blocks the physics).
    pub latest: Option<LatestSnapshot>,
    /// Ticks done so far, for progress display.
    pub progress: Option<Arc<AtomicU64>>,
    /// Pause, step, reset, pacing rate and stop, checked once per tick (a window's controls).
    pub control: Option<RunControl>,
    /// Stop at the next tick boundary once this is raised (SIGINT/SIGTERM); the outcome is then
    /// marked interrupted.
    pub stop: Option<StopFlag>,
    /// Watch the coring and give its verdict in the summary (`RunScript::coring_monitor`).
    pub coring: Option<CoringMonitor>,
    /// Watch the sampling operation, stop the run when a phase fails, and give its timeline in the
    /// summary (`RunScript::operation_monitor`).
    pub operation: Option<OperationMonitor>,
    /// Pin the physics thread to this CPU.
    pub cpu: Option<usize>,
    /// Run the physics thread at this SCHED_FIFO priority (1–99).
    pub rt_priority: Option<i32>,
}

impl RunOptions {
    /// `ticks` ticks as fast as possible, publishing nothing but the outcome.
    pub fn new(ticks: u64) -> Self {
        Self {
            ticks,
            pacing: Pacing::Free,
            record: None,
            mcap: None,
            record_every: 1,
            tap_every: None,
            latest: None,
            progress: None,
            control: None,
            stop: None,
            coring: None,
            operation: None,
            cpu: None,
            rt_priority: None,
        }
    }
}

/// Why a run could not complete.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error("recording to {path}: {source}")]
    Record {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error(transparent)]
    Input(TickError),
    #[error("the physics thread panicked")]
    Panicked,
}

/// What a run produced.
pub struct RunOutcome {
    pub summary: Summary,
    pub state: State,
    /// Set if the run stopped early because the simulation diverged; the record holds every tick before.
    pub divergence: Option<Divergence>,
}

/// A started run: join it for the outcome; `taps` yields the tapped snapshots while it runs.
pub struct Running {
    pub taps: Option<Receiver<Snapshot>>,
    handle: std::thread::JoinHandle<Result<RunOutcome, RunError>>,
}

impl Running {
    /// Whether the physics thread has ended.
    pub fn is_finished(&self) -> bool {
        self.handle.is_finished()
    }

    pub fn join(self) -> Result<RunOutcome, RunError> {
        self.handle.join().map_err(|_| RunError::Panicked)?
    }
}

/// Starts the physics thread.
pub fn run(
    model: Arc<Model>,
    mut state: State,
    mut sources: Vec<Box<dyn ForceSource>>,
    mut opts: RunOptions,
) -> Result<Running, RunError> {
    fn opened(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> RunError + '_ {
        move |source| RunError::Record {
            path: path.display().to_string(),
            source,
        }
    }
    let csv = match &opts.record {
        Some(path) => Some(CsvRecorder::create(path, model.clone()).map_err(opened(path))?),
        None => None,
    };
    let mcap = match &opts.mcap {
        Some(path) => Some(McapRecorder::create(path, model.clone()).map_err(opened(path))?),
        None => None,
    };
    let recorder = (csv.is_some() || mcap.is_some()).then_some((csv, mcap));
    let (tap_tx, taps) = match opts.tap_every {
        Some(_) => {
            let (tx, rx) = sync_channel(64);
            (Some(tx), Some(rx))
        }
        None => (None, None),
    };
    let handle = std::thread::Builder::new()
        .name("coresim-physics".into())
        .spawn(move || {
            // The recorder formats on its own thread so the physics never waits on disk, except when it is
            // RECORD_QUEUE ticks behind: then the physics waits, and nothing is dropped.
            let (rec_tx, writer) = match recorder {
                None => (None, None),
                Some((mut csv, mut mcap)) => {
                    let (tx, rx) = sync_channel::<Snapshot>(RECORD_QUEUE);
                    let (csv_path, mcap_path) = (opts.record.clone(), opts.mcap.clone());
                    let handle = std::thread::spawn(move || -> Result<(), RunError> {
                        let fail = |path: &Option<PathBuf>| {
                            let path = path.as_ref().map(|p| p.display().to_string());
                            move |source| RunError::Record {
                                path: path.unwrap_or_default(),
                                source,
                            }
                        };
                        for s in rx {
                            if let Some(rec) = &mut csv {
                                rec.write(&s).map_err(fail(&csv_path))?;
                            }
                            if let Some(rec) = &mut mcap {
                                rec.write(&s).map_err(fail(&mcap_path))?;
                            }
                        }
                        if let Some(rec) = csv {
                            rec.finish().map_err(fail(&csv_path))?;
                        }
                        if let Some(rec) = mcap {
                            rec.finish().map_err(fail(&mcap_path))?;
                        }
                        Ok(())
                    });
                    (Some(tx), Some(handle))
                }
            };
            let pinning = opts.cpu.map(|cpu| match super::pacing::pin_to_cpu(cpu) {
                Ok(()) => format!("pinned to CPU {cpu}"),
                Err(refused) => format!("not pinned: {refused}"),
            });
            let priority =
                opts.rt_priority
                    .map(|p| match super::pacing::set_realtime_priority(p) {
                        Ok(()) => format!("at SCHED_FIFO priority {p}"),
                        Err(refused) => format!("at normal priority: {refused}"),
                    });
            let start_base = state.base;
            let start = Instant::now();
            let end_tick = state.tick + opts.ticks;
            let mut divergence = None;
            let mut input_error = None;
            let mut pacer = (opts.pacing == Pacing::Realtime)
                .then(|| Pacer::new(PacerConfig::for_period(model.tick), start, state.tick));
            let mut frames_dropped = 0u64;
            // Under control, the start state is kept for resets (a copy, not an allocation per tick).
            let restart = opts.control.as_ref().map(|_| state.clone());
            // And the coring monitor's fresh copy, so a reset's verdict is the new run's alone.
            let coring_restart = opts.control.as_ref().and_then(|_| opts.coring.clone());
            let operation_restart = opts.control.as_ref().and_then(|_| opts.operation.clone());
            let _finished = opts.control.as_ref().map(RunControl::finish_guard);
            let mut c_events = state.events;
            let mut decimator = Decimator::new(opts.record_every, &state);
            let mut watch = RunWatch::new(&model);
            while state.tick < end_tick {
                if opts.stop.as_ref().is_some_and(StopFlag::requested) {
                    break;
                }
                let mut paced = pacer.is_some();
                if let (Some(c), Some(restart)) = (&opts.control, &restart) {
                    match c.gate(pacer.as_mut(), model.tick, state.tick) {
                        Gate::Tick => {}
                        Gate::Step => paced = false,
                        Gate::Stop => break,
                        Gate::Reset => {
                            state.clone_from(restart);
                            watch.reset();
                            sources.iter_mut().for_each(|s| s.reset());
                            if let (Some(c), Some(fresh)) = (&mut opts.coring, &coring_restart) {
                                c.clone_from(fresh);
                            }
                            if let (Some(o), Some(fresh)) =
                                (&mut opts.operation, &operation_restart)
                            {
                                o.clone_from(fresh);
                            }
                            if let Some(p) = pacer.as_mut() {
                                p.restart(Instant::now(), state.tick);
                            }
                            if let Some(latest) = &opts.latest {
                                latest.offer(&state.snapshot);
                            }
                            continue;
                        }
                    }
                }
                if let Some(p) = pacer.as_mut().filter(|_| paced) {
                    p.wait(state.tick);
                }
                match tick_once(&model, &mut state, &mut sources) {
                    Ok(()) => {}
                    Err(TickError::Diverged(d)) => {
                        divergence = Some(d);
                        break;
                    }
                    Err(e) => {
                        input_error = Some(RunError::Input(e));
                        break;
                    }
                }
                if let Some(c) = &mut opts.coring {
                    c.observe(&model, &state);
                }
                watch.observe(&state);
                let operation_stopped = opts.operation.as_mut().is_some_and(|o| {
                    o.observe(&model, &state);
                    o.stopped()
                });
                if let Some(c) = &opts.control
                    && c_events != state.events
                {
                    c_events = state.events;
                    c.publish_events(&c_events);
                }
                let snap = &state.snapshot;
                if let Some(tx) = &rec_tx
                    && decimator.keep(&state, state.tick == end_tick)
                    && tx.send(*snap).is_err()
                {
                    break; // the writer failed; its error is reported below
                }
                if let (Some(tx), Some(every)) = (&tap_tx, opts.tap_every)
                    && snap.tick.is_multiple_of(every)
                {
                    // Paced, a slow consumer costs frames, never ticks; free-running, it is waited
                    // for, so headless frames are all there and deterministic.
                    let sent = if pacer.is_some() {
                        match tx.try_send(*snap) {
                            Err(TrySendError::Full(_)) => {
                                frames_dropped += 1;
                                Ok(())
                            }
                            other => other.map_err(|_| ()),
                        }
                    } else {
                        tx.send(*snap).map_err(|_| ())
                    };
                    if sent.is_err() {
                        break;
                    }
                }
                if let Some(latest) = &opts.latest {
                    latest.offer(snap);
                }
                if let Some(p) = &opts.progress {
                    p.store(state.tick, Ordering::Relaxed);
                }
                if operation_stopped {
                    break; // a phase failed: the operation, and the run, stop with its reason
                }
            }
            let wall_s = start.elapsed().as_secs_f64();
            drop(rec_tx);
            if let Some(w) = writer {
                w.join().map_err(|_| RunError::Panicked)??;
            }
            if let Some(e) = input_error {
                return Err(e);
            }
            let mut summary = Summary::new(
                &model,
                &start_base,
                &state,
                &watch,
                wall_s,
                divergence.as_ref().map(|d| d.to_string()),
            );
            summary.interrupted = divergence.is_none()
                && state.tick < end_tick
                && opts.stop.as_ref().is_some_and(StopFlag::requested);
            summary.divergence_cause = divergence.as_ref().map(|_| likely_cause(&model, &state));
            if let Some(c) = &opts.coring {
                summary.add_coring(c.report(&model, state.time_s(&model)));
            }
            if let Some(o) = &mut opts.operation {
                o.finish(&model, &state);
                summary.operation = Some(o.report(&model, state.time_s(&model)));
            }
            summary.pacing = pacer.map(|p| p.report());
            summary.frames_dropped = frames_dropped;
            summary.cpu_pinning = pinning;
            summary.rt_priority = priority;
            Ok(RunOutcome {
                summary,
                state,
                divergence,
            })
        })
        .map_err(|_| RunError::Panicked)?;
    Ok(Running { taps, handle })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The coring verdict and figures of a run, as text (bit for bit).
    fn coring(s: &Summary) -> String {
        format!("{:?} {:?}", s.coring, s.core_quality)
    }

    #[test]
    fn after_a_reset_the_coring_verdict_is_the_new_runs_alone() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../assets/scenarios/rocky8_core_vertical.ron");
        let p = crate::runtime::prepare_file(&path).unwrap();
        let model = Arc::new(p.model.clone());
        // The tool presses on at 0.5 s: both runs core before they end.
        let n = 700;
        let fresh = run(
            model.clone(),
            p.start.clone(),
            p.script.sources().unwrap(),
            RunOptions {
                coring: p.script.coring_monitor(&model),
                ..RunOptions::new(n)
            },
        )
        .unwrap()
        .join()
        .unwrap()
        .summary;
        assert!(fresh.coring.is_some(), "it cores");
        // Controlled: 1500 ticks, reset, n ticks.
        let control = RunControl::new(true);
        let running = run(
            model.clone(),
            p.start.clone(),
            p.script.sources().unwrap(),
            RunOptions {
                coring: p.script.coring_monitor(&model),
                control: Some(control.clone()),
                ..RunOptions::new(u64::MAX / 2)
            },
        )
        .unwrap();
        assert_eq!(control.advance_and_wait(1500), 1500);
        control.reset();
        assert_eq!(control.advance_and_wait(0), 0, "back at tick 0");
        assert_eq!(control.advance_and_wait(n), n);
        control.stop();
        let after = running.join().unwrap().summary;
        assert_eq!(control.resets(), 1);
        assert_eq!(coring(&after), coring(&fresh));
    }
}
