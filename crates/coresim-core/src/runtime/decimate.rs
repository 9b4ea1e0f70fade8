//! `--record-every N`: which ticks a decimated record (CSV and MCAP) keeps — every N-th from tick 0,
//! the run's last, and every tick where something happened: a wheel starts or stops slipping or
//! touching the ground, or a first event (break-away, slip, tip, a limit, the arm on the ground) is
//! set. Allocation-free, on the physics thread.

use crate::model::layout::MAX_WHEELS;
use crate::sim::{Events, State};

/// Decides tick by tick whether the snapshot is recorded.
pub struct Decimator {
    every: u64,
    /// Each wheel's (slipping, in contact) at the previous tick.
    wheels: [(bool, bool); MAX_WHEELS],
    events: Events,
}

impl Decimator {
    /// Keeps every `every`-th tick (≥ 1; 1 keeps all) of a run starting from `state`.
    pub fn new(every: u64, state: &State) -> Self {
        let mut wheels = [(false, false); MAX_WHEELS];
        for (w, c) in wheels.iter_mut().zip(state.snapshot.wheels.iter()) {
            *w = (c.slipping, c.in_contact);
        }
        Self {
            every: every.max(1),
            wheels,
            events: state.events,
        }
    }

    /// Whether the snapshot `state` has just published is kept; `last` marks the run's final tick.
    pub fn keep(&mut self, state: &State, last: bool) -> bool {
        let snap = &state.snapshot;
        let mut changed = state.events != self.events;
        self.events = state.events;
        for (w, c) in self.wheels.iter_mut().zip(snap.wheels.iter()) {
            let now = (c.slipping, c.in_contact);
            changed |= now != *w;
            *w = now;
        }
        changed || last || snap.tick.is_multiple_of(self.every)
    }
}
