//! Wall-clock pacing of the physics thread.

use std::time::{Duration, Instant};

/// How the physics thread relates to the wall clock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pacing {
    /// As fast as possible (batch runs, tests).
    Free,
    /// One tick per tick length of wall time (interactive and haptic use).
    Realtime,
}

/// A paced run whose ticks start later than this behind the wall clock has fallen behind real time
/// and is reported as a failure, s. Large enough that scheduler jitter on a loaded machine does not
/// trip it; a person watching, or a haptic loop, notices a lag of this size.
pub const REALTIME_LAG_LIMIT_S: f64 = 0.1;

/// Deadline of tick `tick` for a run that started at `start` with ticks of `period`: computed from the
/// tick count, so pacing error never accumulates.
pub fn deadline(start: Instant, period: Duration, tick: u64) -> Instant {
    start + period.saturating_mul(u32::try_from(tick).unwrap_or(u32::MAX))
}

/// Sleeps until the deadline of `tick` when pacing in real time; returns how late the tick starts
/// (zero when on time or not paced).
pub fn wait(pacing: Pacing, start: Instant, period: Duration, tick: u64) -> Duration {
    if pacing == Pacing::Realtime {
        let due = deadline(start, period, tick);
        let now = Instant::now();
        if due > now {
            std::thread::sleep(due - now);
        } else {
            return now - due;
        }
    }
    Duration::ZERO
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn deadlines_follow_the_tick_count_exactly() {
        let start = Instant::now();
        let period = Duration::from_micros(1000);
        assert_eq!(deadline(start, period, 0), start);
        assert_eq!(
            deadline(start, period, 1500) - start,
            Duration::from_millis(1500)
        );
    }
}
