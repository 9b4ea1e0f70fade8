//! Run control: a handle a window (or any controller of a live run) shares with the physics thread, which
//! checks it once per tick: pause and resume, step N ticks while paused, reset to the start state, the
//! pacing rate (slow motion, speed-up), stop. The check is one atomic load while nothing is asked; only
//! then does the physics thread take the lock, and it waits (parks) only while paused with no ticks
//! granted, between ticks, never inside one.
//!
//! *Lockstep*: a run started paused and driven by [`RunControl::advance_and_wait`] takes exactly the ticks
//! granted between two frames, so what a scripted window shows and does is keyed to simulated ticks and
//! is the same on a loaded machine as on an idle one.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use super::pacing::Pacer;
use crate::sim::Events;

/// Slowest and fastest pacing rates (simulated seconds per wall second).
pub const MIN_RATE: f64 = 1.0 / 64.0;
pub const MAX_RATE: f64 = 8.0;

/// What the controller has asked for; guarded by the mutex.
#[derive(Debug)]
struct Asked {
    paused: bool,
    /// Ticks granted while paused (single steps, lockstep frames).
    budget: u64,
    reset: bool,
    stop: bool,
    /// Simulated seconds per wall second.
    rate: f64,
    rate_changed: bool,
    /// The physics thread is waiting at the gate.
    parked: bool,
    /// The physics thread has ended.
    finished: bool,
    /// Resets carried out so far.
    resets: u64,
    /// Tick the physics thread is about to take (after its last gate).
    tick: u64,
    /// The run's first break-away, slip and tip so far (published when they change).
    events: Events,
}

impl Asked {
    fn needs_attention(&self) -> bool {
        self.paused || self.reset || self.stop || self.rate_changed
    }

    /// The physics thread has taken every tick granted and is waiting, or has ended.
    fn settled(&self) -> bool {
        self.finished || (self.parked && self.budget == 0 && !self.reset)
    }
}

struct Inner {
    asked: Mutex<Asked>,
    changed: Condvar,
    /// Mirrors `Asked::needs_attention`, so the tick's check is one atomic load.
    attention: AtomicBool,
}

/// The shared handle. Clone it: every clone controls the same run.
#[derive(Clone)]
pub struct RunControl {
    inner: Arc<Inner>,
}

/// What the physics thread does next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Gate {
    /// Take the tick, paced.
    Tick,
    /// Take the tick at once (a step granted while paused).
    Step,
    /// Restore the start state (and reset the sources), then come back to the gate.
    Reset,
    /// End the run now.
    Stop,
}

impl RunControl {
    /// A handle for a run that starts running, or paused (lockstep).
    pub fn new(paused: bool) -> Self {
        let asked = Asked {
            paused,
            budget: 0,
            reset: false,
            stop: false,
            rate: 1.0,
            rate_changed: false,
            parked: false,
            finished: false,
            resets: 0,
            tick: 0,
            events: Events::default(),
        };
        let attention = AtomicBool::new(asked.needs_attention());
        Self {
            inner: Arc::new(Inner {
                asked: Mutex::new(asked),
                changed: Condvar::new(),
                attention,
            }),
        }
    }

    fn lock(&self) -> MutexGuard<'_, Asked> {
        self.inner
            .asked
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// Applies `change` and wakes the physics thread.
    fn ask(&self, change: impl FnOnce(&mut Asked)) {
        let mut a = self.lock();
        change(&mut a);
        self.inner
            .attention
            .store(a.needs_attention(), Ordering::Release);
        self.inner.changed.notify_all();
    }

    pub fn pause(&self) {
        self.ask(|a| a.paused = true);
    }

    pub fn resume(&self) {
        self.ask(|a| a.paused = false);
    }

    pub fn toggle_pause(&self) {
        self.ask(|a| a.paused = !a.paused);
    }

    pub fn is_paused(&self) -> bool {
        self.lock().paused
    }

    /// Grants `ticks` more ticks while paused (no effect on a running run's pace).
    pub fn step(&self, ticks: u64) {
        self.ask(|a| a.budget += ticks);
    }

    /// Asks for the start state back; the physics thread restores it at its next gate.
    pub fn reset(&self) {
        self.ask(|a| a.reset = true);
    }

    /// Ends the run at the next gate (e.g. the window was closed).
    pub fn stop(&self) {
        self.ask(|a| a.stop = true);
    }

    /// Sets the pacing rate, simulated seconds per wall second, clamped to [`MIN_RATE`]..=[`MAX_RATE`].
    pub fn set_rate(&self, rate: f64) {
        let rate = if rate.is_finite() {
            rate.clamp(MIN_RATE, MAX_RATE)
        } else {
            1.0
        };
        self.ask(|a| {
            a.rate = rate;
            a.rate_changed = true;
        });
    }

    /// The pacing rate asked for, simulated seconds per wall second.
    pub fn rate(&self) -> f64 {
        self.lock().rate
    }

    /// Resets carried out so far.
    pub fn resets(&self) -> u64 {
        self.lock().resets
    }

    /// Whether the physics thread has ended.
    pub fn is_finished(&self) -> bool {
        self.lock().finished
    }

    /// The run's first break-away, slip and tip so far.
    pub fn events(&self) -> Events {
        self.lock().events
    }

    /// Physics side: publishes the run's events (call when they change; a reset clears them).
    pub fn publish_events(&self, events: &Events) {
        self.lock().events = *events;
    }

    /// Lockstep: grants `ticks` ticks (and any reset asked) and waits until the physics thread has taken
    /// them and parked again, or has ended. Returns the tick it will take next.
    pub fn advance_and_wait(&self, ticks: u64) -> u64 {
        let mut a = self.lock();
        a.budget += ticks;
        self.inner
            .attention
            .store(a.needs_attention(), Ordering::Release);
        self.inner.changed.notify_all();
        while !a.settled() {
            a = self
                .inner
                .changed
                .wait(a)
                .unwrap_or_else(|poisoned| poisoned.into_inner());
        }
        a.tick
    }

    /// Physics side, once before every tick: returns at once unless something was asked; parks while
    /// paused with no ticks granted. `tick` is the tick about to be taken; `pacer` (a paced run's)
    /// restarts its schedule after a pause or a rate change, at `base_period` / rate.
    pub fn gate(&self, mut pacer: Option<&mut Pacer>, base_period: Duration, tick: u64) -> Gate {
        if !self.inner.attention.load(Ordering::Acquire) {
            return Gate::Tick;
        }
        let mut a = self.lock();
        a.tick = tick;
        let mut restart = false;
        loop {
            if a.stop {
                return Gate::Stop;
            }
            if a.reset {
                a.reset = false;
                a.resets += 1;
                self.inner
                    .attention
                    .store(a.needs_attention(), Ordering::Release);
                return Gate::Reset;
            }
            if a.rate_changed {
                a.rate_changed = false;
                if let Some(p) = pacer.as_deref_mut() {
                    p.set_period(base_period.div_f64(a.rate));
                }
                restart = true;
            }
            if !a.paused {
                self.inner
                    .attention
                    .store(a.needs_attention(), Ordering::Release);
                // After a pause or at a new rate the schedule starts at this tick, now.
                if let (true, Some(p)) = (restart, pacer.as_deref_mut()) {
                    p.restart(Instant::now(), tick);
                }
                return Gate::Tick;
            }
            restart = true;
            if a.budget > 0 {
                a.budget -= 1;
                return Gate::Step;
            }
            a.parked = true;
            self.inner.changed.notify_all();
            a = self
                .inner
                .changed
                .wait(a)
                .unwrap_or_else(|poisoned| poisoned.into_inner());
            a.parked = false;
        }
    }

    /// A guard the physics thread holds for the run: on drop (the run ended, also by a panic) it marks
    /// the run finished and wakes anyone waiting.
    pub fn finish_guard(&self) -> FinishGuard {
        FinishGuard {
            control: self.clone(),
        }
    }
}

/// See [`RunControl::finish_guard`].
pub struct FinishGuard {
    control: RunControl,
}

impl Drop for FinishGuard {
    fn drop(&mut self) {
        self.control.ask(|a| a.finished = true);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_paused_gate_parks_until_a_step_is_granted() {
        let control = RunControl::new(true);
        let physics = control.clone();
        let handle = std::thread::spawn(move || {
            let mut tick = 0;
            loop {
                match physics.gate(None, Duration::from_millis(1), tick) {
                    Gate::Tick | Gate::Step => tick += 1,
                    Gate::Reset => tick = 0,
                    Gate::Stop => return tick,
                }
            }
        });
        assert_eq!(control.advance_and_wait(7), 7);
        assert_eq!(control.advance_and_wait(0), 7, "no grant, no tick");
        control.reset();
        assert_eq!(control.advance_and_wait(3), 3);
        assert_eq!(control.resets(), 1);
        control.stop();
        assert_eq!(handle.join().unwrap(), 3);
    }
}
