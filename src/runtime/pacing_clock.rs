//! The physics thread's wall clock under run control: deadlines from the last re-anchoring (start,
//! resume, reset, rate change) at the current rate, and a histogram of how late each paced tick started.

use std::time::{Duration, Instant};

use super::pacing::{Pacing, deadline, wait};

/// Wall-clock pacing of a run whose rate can change and which can pause: deadlines count from the last
/// re-anchoring (start, resume, reset, rate change), so a pause is not caught up afterwards. Records how
/// late each paced tick started.
pub struct PacingClock {
    pacing: Pacing,
    /// Tick length at rate 1.
    tick: Duration,
    period: Duration,
    anchor: Option<(Instant, u64)>,
    lateness: Lateness,
}

impl PacingClock {
    pub fn new(pacing: Pacing, tick: Duration) -> Self {
        Self {
            pacing,
            tick,
            period: tick,
            anchor: None,
            lateness: Lateness::default(),
        }
    }

    pub(super) fn re_anchor(&mut self) {
        self.anchor = None;
    }

    pub(super) fn set_rate(&mut self, rate: f64) {
        self.period = self.tick.div_f64(rate);
        self.anchor = None;
    }

    /// The lateness of the paced ticks so far (`None`: none paced).
    pub fn lateness(&self) -> Option<LatenessStats> {
        self.lateness.stats()
    }

    /// Waits until `tick`'s deadline when paced; records its lateness.
    pub fn wait(&mut self, tick: u64) {
        if self.pacing == Pacing::Free {
            return;
        }
        let (start, first) = *self.anchor.get_or_insert((Instant::now(), tick));
        let n = tick - first;
        wait(self.pacing, start, self.period, n);
        let late = Instant::now().saturating_duration_since(deadline(start, self.period, n));
        self.lateness.record(late);
    }
}

/// Lateness bins: 1 µs wide up to 1 ms, then 1 ms wide up to 1 s, then one overflow bin.
const FINE_BINS: usize = 1000;
const COARSE_BINS: usize = 1000;

/// A histogram of tick lateness (fixed size: recording allocates nothing).
struct Lateness {
    bins: Box<[u32; FINE_BINS + COARSE_BINS + 1]>,
    count: u64,
    max: Duration,
}

impl Default for Lateness {
    fn default() -> Self {
        Self {
            bins: Box::new([0; FINE_BINS + COARSE_BINS + 1]),
            count: 0,
            max: Duration::ZERO,
        }
    }
}

/// Lateness of the paced ticks of a run: how long after its deadline each tick started.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct LatenessStats {
    /// Paced ticks measured.
    pub ticks: u64,
    /// Median, s (upper edge of its histogram bin: 1 µs bins below 1 ms, 1 ms bins above).
    pub p50_s: f64,
    /// 99th percentile, s.
    pub p99_s: f64,
    /// 99.9th percentile, s.
    pub p999_s: f64,
    /// Largest, s.
    pub max_s: f64,
}

impl Lateness {
    fn record(&mut self, late: Duration) {
        let us = late.as_micros() as usize;
        let bin = if us < FINE_BINS {
            us
        } else {
            (FINE_BINS + us / 1000 - 1).min(FINE_BINS + COARSE_BINS)
        };
        self.bins[bin] += 1;
        self.count += 1;
        self.max = self.max.max(late);
    }

    /// Upper edge of bin `i`, s.
    fn edge_s(i: usize) -> f64 {
        if i < FINE_BINS {
            (i + 1) as f64 * 1e-6
        } else {
            (i - FINE_BINS + 2) as f64 * 1e-3
        }
    }

    fn quantile_s(&self, q: f64) -> f64 {
        let want = ((q * self.count as f64).ceil() as u64).max(1);
        let mut seen = 0;
        for (i, &n) in self.bins.iter().enumerate() {
            seen += u64::from(n);
            if seen >= want {
                return Self::edge_s(i).min(self.max.as_secs_f64());
            }
        }
        self.max.as_secs_f64()
    }

    fn stats(&self) -> Option<LatenessStats> {
        (self.count > 0).then(|| LatenessStats {
            ticks: self.count,
            p50_s: self.quantile_s(0.5),
            p99_s: self.quantile_s(0.99),
            p999_s: self.quantile_s(0.999),
            max_s: self.max.as_secs_f64(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_come_from_the_bins_and_never_exceed_the_maximum() {
        let mut l = Lateness::default();
        for _ in 0..998 {
            l.record(Duration::from_micros(10));
        }
        l.record(Duration::from_micros(500));
        l.record(Duration::from_millis(30));
        let s = l.stats().unwrap();
        assert_eq!(s.ticks, 1000);
        assert!((s.p50_s - 11e-6).abs() < 1e-12, "{s:?}");
        assert!((s.p999_s - 501e-6).abs() < 1e-12, "{s:?}");
        assert!((s.max_s - 0.030).abs() < 1e-12, "{s:?}");
        assert!(Lateness::default().stats().is_none());
    }
}
