//! Stopping a run cleanly on SIGINT (Ctrl-C) or SIGTERM: the signal only sets a flag; the physics
//! thread reads it once per tick and stops at the tick boundary, the recorder finishes the rows already
//! queued and renames the CSV, and the summary says `"interrupted": true`. A second signal while the
//! first is being handled ends the process at once (exit status 1), leaving `NAME.partial`.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// A stop request: 0 while none, else the number of the signal that asked (or [`StopFlag::MANUAL`]).
#[derive(Clone, Debug, Default)]
pub struct StopFlag(Arc<AtomicUsize>);

impl StopFlag {
    /// The value [`StopFlag::request`] stores (no signal number is this large).
    pub const MANUAL: usize = 1 << 16;

    /// A flag no signal sets (tests, embedding).
    pub fn new() -> Self {
        Self::default()
    }

    /// A flag that SIGINT and SIGTERM set. A second such signal exits the process with status 1.
    pub fn on_signals() -> std::io::Result<Self> {
        let flag = Self::new();
        let seen = Arc::new(AtomicBool::new(false));
        for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // Handlers run in registration order: the shutdown check sees `seen` as the previous
            // signal left it, then this signal sets it.
            signal_hook::flag::register_conditional_shutdown(signal, 1, seen.clone())?;
            signal_hook::flag::register(signal, seen.clone())?;
            signal_hook::flag::register_usize(signal, flag.0.clone(), signal as usize)?;
        }
        Ok(flag)
    }

    /// Asks the run to stop at the next tick boundary.
    pub fn request(&self) {
        self.0.store(Self::MANUAL, Ordering::SeqCst);
    }

    /// Whether a stop was asked for.
    pub fn requested(&self) -> bool {
        self.0.load(Ordering::Relaxed) != 0
    }

    /// The signal that asked, if a signal did.
    pub fn signal(&self) -> Option<i32> {
        match self.0.load(Ordering::SeqCst) {
            0 | Self::MANUAL => None,
            s => i32::try_from(s).ok(),
        }
    }
}

/// A run stopped by a signal before its end; the exit status is 128 + the signal number.
#[derive(Debug, thiserror::Error)]
#[error(
    "interrupted by {name} at t = {time_s:.3} s after {ticks} ticks; the record and summary hold every \
     tick before"
)]
pub struct Interrupted {
    pub name: &'static str,
    pub signal: i32,
    /// Simulated time reached, s.
    pub time_s: f64,
    pub ticks: u64,
}

impl Interrupted {
    pub fn new(signal: Option<i32>, time_s: f64, ticks: u64) -> Self {
        let signal = signal.unwrap_or(signal_hook::consts::SIGINT);
        let name = if signal == signal_hook::consts::SIGTERM {
            "SIGTERM"
        } else {
            "SIGINT"
        };
        Self {
            name,
            signal,
            time_s,
            ticks,
        }
    }

    /// Exit status by the shell convention (130 for SIGINT, 143 for SIGTERM).
    pub fn exit_status(&self) -> u8 {
        u8::try_from(128 + self.signal).unwrap_or(1)
    }
}
