//! What the run summary needs from the ticks as they go (their snapshots are gone by the end): the
//! rock's push on the tool at each first event, and the ground reaction over the run's last moments.

use crate::math::DVec3;
use crate::model::Model;
use crate::sim::State;

/// Length of the window the end-of-run mean ground reaction is taken over, s: one tick's jolt
/// (a stick-slip release) cannot stand for the run's end.
pub const END_MEAN_S: f64 = 0.5;

/// What the summary needs from the ticks as they go, since their snapshots are gone by the end: the
/// rock's push on the tool (N) at the tick of each first event, and the ground reaction of the last
/// [`END_MEAN_S`].
#[derive(Clone, Debug)]
pub struct RunWatch {
    seen: crate::sim::Events,
    pub(super) breakaway: Option<f64>,
    pub(super) slip: Option<f64>,
    pub(super) tip: Option<f64>,
    /// ΣGRF of the last ticks, N, a ring sized once at the start (no allocation per tick).
    grf: Vec<DVec3>,
    ticks: usize,
}

impl RunWatch {
    /// A watch for runs of `model`.
    pub fn new(model: &Model) -> Self {
        let window = ((END_MEAN_S * f64::from(model.tick_rate_hz)).round() as usize).max(1);
        Self {
            seen: Default::default(),
            breakaway: None,
            slip: None,
            tip: None,
            grf: vec![DVec3::ZERO; window],
            ticks: 0,
        }
    }

    /// Forgets everything seen (a reset of the run), keeping the ring.
    pub fn reset(&mut self) {
        (self.seen, self.breakaway, self.slip, self.tip) = (Default::default(), None, None, None);
        self.ticks = 0;
    }

    /// Mean ΣGRF over the last [`END_MEAN_S`] (or the whole run, if shorter), N, and that span, s.
    pub(super) fn end_mean(&self, dt_s: f64) -> ([f64; 3], f64) {
        let n = self.ticks.min(self.grf.len()).max(1);
        let sum: DVec3 = self.grf[..n].iter().sum();
        ((sum / n as f64).to_array(), n as f64 * dt_s)
    }

    /// Takes in the tick `state` has just published.
    pub fn observe(&mut self, state: &State) {
        let slot = self.ticks % self.grf.len();
        self.grf[slot] = state.snapshot.grf_sum();
        self.ticks += 1;
        if state.events == self.seen {
            return;
        }
        let f = state.snapshot.rock.force.length();
        let ev = &state.events;
        for (slot, now) in [
            (&mut self.breakaway, &ev.breakaway),
            (&mut self.slip, &ev.slip),
            (&mut self.tip, &ev.tip),
        ] {
            if slot.is_none() && now.is_some() {
                *slot = Some(f);
            }
        }
        self.seen = state.events;
    }
}
