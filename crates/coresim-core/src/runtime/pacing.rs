//! Wall-clock pacing of the physics thread, against the monotonic clock (`Instant`).
//!
//! **Wait**: sleep until `deadline − spin_margin`, then spin (`spin_loop`) until the deadline: the
//! sleep gives the CPU away for most of the period, the spin absorbs the OS's wake-up jitter.
//!
//! **Measure** ([`Pacer`]): each tick's start lateness (start − deadline) goes into a fixed-size
//! histogram ([`DurationHistogram`]: p50/p99/p99.9 within 3 %, exact max), with the count of late
//! ticks (lateness above `late_threshold`) and the longest run of consecutive late ticks;
//! [`PacingReport`] is the summary's `pacing` object.
//!
//! **Catch up** (a haptic loop must not burst a backlog into the device): a tick that starts less
//! than `max_behind_ticks + 1` periods late keeps the schedule, so the ticks after it run back to
//! back until they are on time again (a burst of at most `max_behind_ticks` extra ticks). A tick that
//! starts later than that re-anchors the schedule at itself: the next tick is due one period after
//! it, the missed deadlines are counted as skipped and never run, and simulated time falls behind
//! the wall clock by `skipped_deadlines × period` (reported).

mod histogram;
mod os;

pub use histogram::DurationHistogram;
pub use os::{Refused, pin_to_cpu, set_realtime_priority, set_timer_slack};

use serde::Serialize;
use std::time::{Duration, Instant};

/// How the physics thread relates to the wall clock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pacing {
    /// As fast as possible (batch runs, tests).
    Free,
    /// One tick per tick length of wall time (interactive and haptic use).
    Realtime,
}

/// Default spin margin: the last 200 µs before a deadline are spun, not slept. It covers the usual
/// wake-up overshoot of a sleep (Linux's 50 µs timer slack plus scheduling) while spinning a fifth of
/// a 1 ms period; under SCHED_FIFO it gave p99 lateness of 36–42 µs on this 2-core VM, and a 1 ms
/// margin (spinning whole periods) did no better at normal priority (docs/force_input.md).
pub const DEFAULT_SPIN_MARGIN: Duration = Duration::from_micros(200);

/// A paced run whose simulated time falls behind the wall clock by more than this (deadlines the
/// pacer skipped × the tick) has not run in real time and is warned about, s. A warning, not a
/// failure: a loaded machine (CI) falls behind without the run being wrong; a person watching, or a
/// haptic loop, notices a lag this size.
pub const REALTIME_LAG_LIMIT_S: f64 = 0.1;

/// Deadline of tick `tick` for a run that started at `start` with ticks of `period`: computed from
/// the tick count, so pacing error never accumulates.
pub fn deadline(start: Instant, period: Duration, tick: u64) -> Instant {
    let ns = u64::try_from(period.as_nanos())
        .unwrap_or(u64::MAX)
        .saturating_mul(tick);
    start + Duration::from_nanos(ns)
}

/// Sleeps until `due − margin`, then spins until `due`.
pub fn sleep_then_spin(due: Instant, margin: Duration) {
    let now = Instant::now();
    if due <= now {
        return;
    }
    if let Some(sleep) = (due - now).checked_sub(margin) {
        std::thread::sleep(sleep);
    }
    while Instant::now() < due {
        std::hint::spin_loop();
    }
}

/// How a [`Pacer`] paces.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PacerConfig {
    /// Tick length.
    pub period: Duration,
    /// Time before each deadline spent spinning instead of sleeping.
    pub spin_margin: Duration,
    /// A tick starting later than this after its deadline counts as late.
    pub late_threshold: Duration,
    /// Whole periods of lateness caught up by running ticks back to back; a tick more whole periods
    /// late re-anchors the schedule.
    pub max_behind_ticks: u32,
}

impl PacerConfig {
    /// Defaults for ticks of `period`: [`DEFAULT_SPIN_MARGIN`] (at most the period), late above a
    /// tenth of the period (100 µs at 1 kHz, the p99 target), catch up at most 2 ticks.
    pub fn for_period(period: Duration) -> Self {
        Self {
            period,
            spin_margin: DEFAULT_SPIN_MARGIN.min(period),
            late_threshold: period / 10,
            max_behind_ticks: 2,
        }
    }
}

/// The summary's `pacing` object: start lateness of the paced ticks.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PacingReport {
    /// Median start lateness, s.
    pub p50_s: f64,
    /// 99th percentile, s.
    pub p99_s: f64,
    /// 99.9th percentile, s.
    pub p999_s: f64,
    /// Worst, s.
    pub max_s: f64,
    /// Ticks that started later than `late_threshold_s`.
    pub late_ticks: u64,
    /// Longest run of consecutive late ticks.
    pub longest_late_run: u64,
    /// What "late" means, s.
    pub late_threshold_s: f64,
    /// Ticks paced.
    pub ticks: u64,
    /// Deadlines given up by re-anchoring (never run); sim time lags wall time by this × period.
    pub skipped_deadlines: u64,
    /// Times the schedule was re-anchored.
    pub reanchors: u64,
    /// Spin margin used, s.
    pub spin_margin_s: f64,
    /// The catch-up policy, in words.
    pub catch_up: String,
}

impl PacingReport {
    /// One line for `--realtime` output.
    pub fn line(&self) -> String {
        format!(
            "pacing: start lateness p50 {:.1} µs, p99 {:.1} µs, p99.9 {:.1} µs, max {:.1} µs; {} of {} \
             ticks late (> {:.0} µs), longest run {}; {} deadlines skipped",
            self.p50_s * 1e6,
            self.p99_s * 1e6,
            self.p999_s * 1e6,
            self.max_s * 1e6,
            self.late_ticks,
            self.ticks,
            self.late_threshold_s * 1e6,
            self.longest_late_run,
            self.skipped_deadlines
        )
    }
}

/// A measuring pacer with the catch-up policy above. `wait` allocates nothing.
#[derive(Clone, Debug)]
pub struct Pacer {
    config: PacerConfig,
    /// The schedule: tick `anchor_tick` is due at `anchor`, each later one a period after.
    anchor: Instant,
    anchor_tick: u64,
    lateness: DurationHistogram,
    late_ticks: u64,
    late_run: u64,
    longest_late_run: u64,
    skipped: u64,
    reanchors: u64,
}

impl Pacer {
    /// A schedule whose tick `first_tick` is due at `start`.
    pub fn new(config: PacerConfig, start: Instant, first_tick: u64) -> Self {
        Self {
            config,
            anchor: start,
            anchor_tick: first_tick,
            lateness: DurationHistogram::default(),
            late_ticks: 0,
            late_run: 0,
            longest_late_run: 0,
            skipped: 0,
            reanchors: 0,
        }
    }

    /// Starts the schedule afresh with `tick` due at `now`: after a pause, a reset or a rate change
    /// (run control), so the time away is not caught up. Not counted as a re-anchoring.
    pub fn restart(&mut self, now: Instant, tick: u64) {
        self.anchor = now;
        self.anchor_tick = tick;
        self.late_run = 0;
    }

    /// Sets the tick length (slow motion or speed-up); call [`Pacer::restart`] with it.
    pub fn set_period(&mut self, period: Duration) {
        self.config = PacerConfig {
            max_behind_ticks: self.config.max_behind_ticks,
            ..PacerConfig::for_period(period)
        };
    }

    /// When `tick` is due on the current schedule.
    pub fn deadline(&self, tick: u64) -> Instant {
        deadline(
            self.anchor,
            self.config.period,
            tick.saturating_sub(self.anchor_tick),
        )
    }

    /// Waits for `tick`'s deadline, records how late it starts, applies the catch-up policy, and
    /// returns the lateness.
    pub fn wait(&mut self, tick: u64) -> Duration {
        let due = self.deadline(tick);
        sleep_then_spin(due, self.config.spin_margin);
        let now = Instant::now();
        let late = now.saturating_duration_since(due);
        self.record(late);
        let period_ns = self.config.period.as_nanos().max(1);
        let behind = u64::try_from(late.as_nanos() / period_ns).unwrap_or(u64::MAX);
        if behind > u64::from(self.config.max_behind_ticks) {
            self.anchor = now;
            self.anchor_tick = tick;
            self.skipped += behind;
            self.reanchors += 1;
        }
        late
    }

    /// Counts one tick's start lateness (what `wait` measured, or a caller's own).
    pub fn record(&mut self, late: Duration) {
        self.lateness.record(late);
        if late > self.config.late_threshold {
            self.late_ticks += 1;
            self.late_run += 1;
            self.longest_late_run = self.longest_late_run.max(self.late_run);
        } else {
            self.late_run = 0;
        }
    }

    /// The figures so far.
    pub fn report(&self) -> PacingReport {
        let h = &self.lateness;
        PacingReport {
            p50_s: h.quantile(0.5).as_secs_f64(),
            p99_s: h.quantile(0.99).as_secs_f64(),
            p999_s: h.quantile(0.999).as_secs_f64(),
            max_s: h.max().as_secs_f64(),
            late_ticks: self.late_ticks,
            longest_late_run: self.longest_late_run,
            late_threshold_s: self.config.late_threshold.as_secs_f64(),
            ticks: h.count(),
            skipped_deadlines: self.skipped,
            reanchors: self.reanchors,
            spin_margin_s: self.config.spin_margin.as_secs_f64(),
            catch_up: format!(
                "a tick less than {} periods late keeps the schedule (the next ticks run back to \
                 back until on time); a later one re-anchors the schedule at itself and the missed \
                 deadlines are skipped, never burst",
                u64::from(self.config.max_behind_ticks) + 1
            ),
        }
    }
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
        assert_eq!(
            deadline(start, period, 5_000_000_000) - start,
            Duration::from_secs(5_000_000),
            "past u32 ticks"
        );
    }

    #[test]
    fn a_paced_tick_never_starts_before_its_deadline() {
        let period = Duration::from_millis(1);
        let start = Instant::now();
        let mut pacer = Pacer::new(PacerConfig::for_period(period), start, 0);
        for tick in 0..50 {
            pacer.wait(tick);
            assert!(Instant::now() >= start + period * tick as u32);
        }
        assert_eq!(pacer.report().ticks, 50);
    }

    #[test]
    fn a_stall_past_the_limit_reanchors_instead_of_bursting() {
        let period = Duration::from_millis(1);
        let config = PacerConfig::for_period(period);
        // The schedule says tick 0 was due 10 periods ago: a 10-tick backlog.
        let start = Instant::now() - period * 10;
        let mut pacer = Pacer::new(config, start, 0);
        let before = Instant::now();
        let late = pacer.wait(0);
        assert!(late >= period * 10);
        let report = pacer.report();
        assert_eq!(report.reanchors, 1);
        let late_periods = (late.as_nanos() / period.as_nanos()) as u64;
        assert!(late_periods >= 10);
        assert_eq!(
            report.skipped_deadlines, late_periods,
            "every missed deadline counted"
        );
        // The backlog is gone: the next tick is due a full period after this one started, not at
        // once.
        assert!(pacer.deadline(1) >= before + period);
        pacer.wait(1);
        let report = pacer.report();
        assert!(report.late_ticks >= 1, "{report:?}");
        assert_eq!(report.ticks, 2);
    }

    #[test]
    fn a_small_lag_is_caught_up_by_keeping_the_schedule() {
        let period = Duration::from_millis(1);
        // Tick 0 due 1.5 periods ago: within the allowance (a wide one, so a preempted test thread
        // cannot push it past).
        let start = Instant::now() - period * 3 / 2;
        let config = PacerConfig {
            max_behind_ticks: 1000,
            ..PacerConfig::for_period(period)
        };
        let mut pacer = Pacer::new(config, start, 0);
        pacer.wait(0);
        pacer.wait(1); // due half a period ago: runs at once
        let report = pacer.report();
        assert_eq!((report.reanchors, report.skipped_deadlines), (0, 0));
        assert_eq!(
            report.longest_late_run, 2,
            "two late ticks in a row: {report:?}"
        );
        assert_eq!(pacer.deadline(2), start + period * 2, "the schedule held");
    }

    #[test]
    fn late_runs_and_the_report_keys_follow_what_was_recorded() {
        let mut pacer = Pacer::new(
            PacerConfig::for_period(Duration::from_millis(1)),
            Instant::now(),
            0,
        );
        let us = Duration::from_micros;
        for late in [us(5), us(150), us(300), us(120), us(2), us(101), us(5)] {
            pacer.record(late);
        }
        let r = pacer.report();
        assert_eq!((r.late_ticks, r.longest_late_run), (4, 3));
        assert_eq!(r.max_s, 300e-6);
        assert_eq!(r.late_threshold_s, 100e-6);
        let json = serde_json::to_value(&r).unwrap();
        for key in [
            "p50_s",
            "p99_s",
            "p999_s",
            "max_s",
            "late_ticks",
            "longest_late_run",
            "late_threshold_s",
            "catch_up",
        ] {
            assert!(json.get(key).is_some(), "{key} in {json}");
        }
    }
}
