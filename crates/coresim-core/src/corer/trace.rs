//! A tool run on its own: the time history of the load on the arm, its statistics, its CSV and the
//! points to plot (the paper's Figs. 4, 6, 7, 8). What `coresim tool` prints and writes.
//!
//! # Statistics
//!
//! - **Steady-state time**: from when on the history looks like its last quarter: smoothed window means
//!   within ±`band` (relative) of that quarter's mean, and samples within its range widened by as much
//!   ([`steady_state_index`]). `None` when the run is shorter than four windows or never settles.
//! - **Mean**: over the steady part (from the steady-state time on; the last half if it never settles).
//! - **Peak**: largest sample over the whole run (start-up included) and over the steady part.
//! - **Event rate**: events per second over the steady part (stick-slip cycles, impacts or hops),
//!   between the first and last event in it.
//!
//! When the events are periodic (stick-slip cycles, impacts), the window is stretched to a whole number
//! of event periods (measured over the run's second half), so that a periodic ripple averages out of
//! the window means instead of looking like an unsettled transient.

use std::io::Write;
use std::path::Path;

use super::{Corer, ToolKind, ToolLoad, ToolSpec};
use crate::check::{Checker, FieldError};
use crate::number::shown;

/// Which load component a statistic is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Torque about the tool axis, N·m.
    Torque,
    /// Axial force, N.
    AxialForce,
}

impl Quantity {
    pub fn of(self, load: &ToolLoad) -> f64 {
        match self {
            Quantity::Torque => load.torque_nm,
            Quantity::AxialForce => load.axial_force_n,
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Quantity::Torque => "torque on the arm",
            Quantity::AxialForce => "axial force on the arm",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            Quantity::Torque => "N·m",
            Quantity::AxialForce => "N",
        }
    }
}

/// How long to run and how to sample and judge the history.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceOptions {
    /// Run length, s.
    pub duration_s: f64,
    /// Sample interval, s: each sample is the mean load over it (one `Corer::advance`).
    pub sample_s: f64,
    /// Window for the steady-state test, s.
    pub window_s: f64,
    /// Relative half-width of the steady-state band.
    pub band: f64,
    /// Whether steady state also asks every sample to lie in the final range (see
    /// [`steady_state_index`]); off for the ultrasonic tool, whose chaotic hops make rare excursions.
    pub range_test: bool,
}

impl TraceOptions {
    /// Defaults per tool: long enough to show start-up and many cycles, sampled finely enough to show
    /// the impacts (percussive: 10 µs against a 100 µs pulse) and the hops (ultrasonic). The ultrasonic
    /// force wanders chaotically (hops of uneven height), so it is judged over longer windows and a
    /// wider band.
    pub fn for_tool(kind: ToolKind) -> Self {
        match kind {
            ToolKind::RotaryFriction => Self {
                duration_s: 0.5,
                sample_s: 20e-6,
                window_s: 0.05,
                band: 0.05,
                range_test: true,
            },
            ToolKind::RotaryPercussive => Self {
                duration_s: 0.5,
                sample_s: 10e-6,
                window_s: 0.025,
                band: 0.05,
                range_test: true,
            },
            ToolKind::Ultrasonic => Self {
                duration_s: 1.0,
                sample_s: 10e-6,
                window_s: 0.1,
                band: 0.1,
                range_test: false,
            },
        }
    }

    /// Checks the options; errors name `trace` and the option.
    pub fn validate(&self) -> Result<(), FieldError> {
        let c = Checker::new("trace");
        c.positive("duration_s", self.duration_s)?;
        c.at_least("sample_s", self.sample_s, 1e-9)?;
        if self.duration_s < 2.0 * self.sample_s {
            return Err(c.custom(
                "duration_s",
                shown(self.duration_s),
                &format!(
                    "is shorter than two samples ({} s each): there would be nothing to plot",
                    shown(self.sample_s)
                ),
            ));
        }
        if self.duration_s / self.sample_s > 2.0e7 {
            return Err(c.custom(
                "duration_s",
                shown(self.duration_s),
                "asks for more than 2·10⁷ samples",
            ));
        }
        if !(self.window_s.is_finite() && self.window_s >= self.sample_s) {
            return Err(c.custom(
                "window_s",
                shown(self.window_s),
                &format!(
                    "must be finite and at least one sample long ({} s)",
                    shown(self.sample_s)
                ),
            ));
        }
        c.positive("band", self.band)?;
        Ok(())
    }
}

/// One sample: the load averaged over the sample interval ending at `t_s`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSample {
    /// End of the sample interval, s.
    pub t_s: f64,
    pub load: ToolLoad,
    /// Stem speed at `t_s`, rev/min (NaN for the ultrasonic tool).
    pub drive_rpm: f64,
    /// Bit sliding speed on the rock at `t_s`, m/s: zero while it sticks (NaN for the ultrasonic tool).
    pub bit_speed_m_per_s: f64,
    /// Events so far (see [`ToolKind::event_name`]).
    pub events: u64,
}

/// Statistics of one history (module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct TraceStats {
    pub quantity: Quantity,
    /// Mean over the steady part.
    pub mean: f64,
    /// Mean over the whole run.
    pub mean_all: f64,
    /// Largest sample, whole run.
    pub peak: f64,
    /// Largest sample, steady part.
    pub steady_peak: f64,
    /// Smallest sample, steady part.
    pub steady_min: f64,
    /// Steady-state time, s.
    pub steady_state_s: Option<f64>,
    /// Events per second over the steady part.
    pub event_rate_hz: f64,
    /// Mean stem speed over the steady part, rev/min (rotary tools).
    pub mean_rpm: Option<f64>,
    /// Mean mechanical power from the horn to the free mass over the whole run, W (ultrasonic).
    pub horn_power_w: Option<f64>,
    /// Mean force the free mass puts on the stem and rock over the whole run, N (ultrasonic).
    pub rock_force_n: Option<f64>,
}

/// A run's history and statistics.
#[derive(Clone, Debug)]
pub struct Trace {
    pub spec: ToolSpec,
    pub options: TraceOptions,
    pub samples: Vec<TraceSample>,
    pub stats: TraceStats,
}

/// Runs `spec` on its own for `options.duration_s`.
pub fn trace(spec: &ToolSpec, options: &TraceOptions) -> Result<Trace, FieldError> {
    trace_with_progress(spec, options, |_| {})
}

/// As [`trace`], calling `progress(fraction done)` about a hundred times along the way.
pub fn trace_with_progress(
    spec: &ToolSpec,
    options: &TraceOptions,
    mut progress: impl FnMut(f64),
) -> Result<Trace, FieldError> {
    options.validate()?;
    let mut corer = Corer::new(spec)?;
    let n = (options.duration_s / options.sample_s).round().max(1.0) as usize;
    let report_every = (n / 100).max(1);
    let mut samples = Vec::with_capacity(n);
    for i in 0..n {
        let load = corer.advance(options.sample_s);
        samples.push(TraceSample {
            t_s: corer.time_s(),
            load,
            drive_rpm: corer.drive_rpm().unwrap_or(f64::NAN),
            bit_speed_m_per_s: corer.bit_speed_m_per_s().unwrap_or(f64::NAN),
            events: corer.events(),
        });
        if (i + 1) % report_every == 0 {
            progress((i + 1) as f64 / n as f64);
        }
    }
    let stats = statistics(spec.kind(), &samples, options, &corer);
    Ok(Trace {
        spec: spec.clone(),
        options: options.clone(),
        samples,
        stats,
    })
}

fn statistics(
    kind: ToolKind,
    samples: &[TraceSample],
    options: &TraceOptions,
    corer: &Corer,
) -> TraceStats {
    let quantity = kind.primary();
    let values: Vec<f64> = samples.iter().map(|s| quantity.of(&s.load)).collect();
    let sample_s = options.sample_s;
    // A window of whole event periods (stick-slip cycles, impacts) averages a periodic ripple away.
    let late = event_rate(&samples[samples.len() / 2..]);
    let window_s = match late {
        Some(rate) if rate > 0.0 => (options.window_s * rate).round().max(1.0) / rate,
        _ => options.window_s,
    };
    let window = ((window_s / sample_s).round() as usize).max(1);
    let steady_from = steady_state_index(&values, window, options.band, options.range_test);
    let first = steady_from.unwrap_or(values.len() / 2);
    let steady = &values[first..];
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let rpm: Vec<f64> = samples[first..].iter().map(|s| s.drive_rpm).collect();
    let elapsed = corer.time_s();
    TraceStats {
        quantity,
        mean: mean(steady),
        mean_all: mean(&values),
        peak: values.iter().copied().fold(f64::MIN, f64::max),
        steady_peak: steady.iter().copied().fold(f64::MIN, f64::max),
        steady_min: steady.iter().copied().fold(f64::MAX, f64::min),
        steady_state_s: steady_from.map(|i| i as f64 * sample_s),
        event_rate_hz: event_rate(&samples[first..]).unwrap_or(0.0),
        mean_rpm: corer.drive_rpm().map(|_| mean(&rpm)),
        horn_power_w: corer.horn_work_j().map(|w| w / elapsed),
        rock_force_n: corer.rock_impulse_n_s().map(|p| p / elapsed),
    }
}

/// Events per second between the first and the last sample at which the event count rose; `None` with
/// fewer than two such samples.
fn event_rate(samples: &[TraceSample]) -> Option<f64> {
    let rose = |w: &&[TraceSample]| w[1].events > w[0].events;
    let first = &samples.windows(2).find(rose)?[1];
    let last = &samples.windows(2).rev().find(rose)?[1];
    if last.t_s <= first.t_s {
        return None;
    }
    Some((last.events - first.events) as f64 / (last.t_s - first.t_s))
}

/// Index of the first sample from which the history looks like its own last quarter, in two ways at
/// once: every smoothed window mean lies within ±`band`·|m| of that quarter's mean m, and (with
/// `range_test`) every sample lies within that quarter's range widened by `band`·|m| each way. `None` when there are fewer than four
/// windows or when even the end fails.
///
/// The smoothing is a window mean of window means (a triangular window `2·window` long): of a ripple
/// faster than the window it leaves less than a tenth of what one plain window mean leaves, whether or
/// not its period divides the window. The range test catches start-up spikes too short to move a mean.
pub fn steady_state_index(
    values: &[f64],
    window: usize,
    band: f64,
    range_test: bool,
) -> Option<usize> {
    if window == 0 || values.len() < 4 * window {
        return None;
    }
    let tail = &values[values.len() - values.len() / 4..];
    let reference = tail.iter().sum::<f64>() / tail.len() as f64;
    let tolerance = band * reference.abs().max(f64::MIN_POSITIVE);
    let low = tail.iter().copied().fold(f64::MAX, f64::min) - tolerance;
    let high = tail.iter().copied().fold(f64::MIN, f64::max) + tolerance;
    let box_means = |v: &[f64]| -> Vec<f64> {
        let mut sum: f64 = v[..window].iter().sum();
        let mut out = Vec::with_capacity(v.len() - window + 1);
        out.push(sum / window as f64);
        for i in window..v.len() {
            sum += v[i] - v[i - window];
            out.push(sum / window as f64);
        }
        out
    };
    let smoothed = box_means(&box_means(values));
    let mean_from = smoothed
        .iter()
        .rposition(|m| (m - reference).abs() > tolerance)
        .map_or(0, |i| i + 1);
    let outside = |v: &f64| range_test && !(low..=high).contains(v);
    let range_from = values.iter().rposition(outside).map_or(0, |i| i + 1);
    let from = mean_from.max(range_from);
    (from < smoothed.len()).then_some(from)
}

/// Columns of [`Trace::write_csv`]: time (s), the load on the arm (N·m, N), stem speed (rev/min), bit
/// sliding speed (m/s) and the event count; the two speeds are empty cells for the ultrasonic tool
/// (it has neither), so the file holds no non-finite number.
pub const CSV_HEADER: &str =
    "t_s,torque_nm,axial_force_n,lateral_y_n,lateral_z_n,drive_rpm,bit_speed_m_per_s,events";

/// A CSV cell: the value with `.1` decimals, or empty for NaN (a quantity the tool does not have).
struct Cell(f64, usize);

impl std::fmt::Display for Cell {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.0.is_nan() {
            Ok(())
        } else {
            write!(f, "{:.*}", self.1, self.0)
        }
    }
}

impl Trace {
    /// Writes [`CSV_HEADER`] and one row per sample.
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        let mut out = crate::output::AtomicFile::create(path)?;
        writeln!(out, "{CSV_HEADER}")?;
        for s in &self.samples {
            let l = &s.load;
            writeln!(
                out,
                "{:.6},{:.6},{:.6},{:.6},{:.6},{},{},{}",
                s.t_s,
                l.torque_nm,
                l.axial_force_n,
                l.lateral_force_n[0],
                l.lateral_force_n[1],
                Cell(s.drive_rpm, 3),
                Cell(s.bit_speed_m_per_s, 6),
                s.events
            )?;
        }
        out.commit()
    }

    /// End time of the sample in which the last event began, s.
    pub fn last_event_s(&self) -> Option<f64> {
        self.samples
            .windows(2)
            .rev()
            .find(|w| w[1].events > w[0].events)
            .map(|w| w[1].t_s)
    }

    /// Points (t, `q`) with `from_s ≤ t ≤ to_s`, thinned to at most about `max_points` by keeping each
    /// bin's extremes, so that spikes survive.
    pub fn points(
        &self,
        q: Quantity,
        from_s: f64,
        to_s: f64,
        max_points: usize,
    ) -> Vec<(f64, f64)> {
        let lo = self.samples.partition_point(|s| s.t_s < from_s);
        let hi = self.samples.partition_point(|s| s.t_s <= to_s);
        let samples = &self.samples[lo..hi.max(lo)];
        let bins = (max_points / 2).max(1);
        let per_bin = samples.len().div_ceil(bins).max(1);
        let mut points = Vec::with_capacity(2 * bins);
        for chunk in samples.chunks(per_bin) {
            let value = |s: &TraceSample| q.of(&s.load);
            let (mut low, mut high) = (&chunk[0], &chunk[0]);
            for s in chunk {
                if value(s) < value(low) {
                    low = s;
                }
                if value(s) > value(high) {
                    high = s;
                }
            }
            let (a, b) = if low.t_s <= high.t_s {
                (low, high)
            } else {
                (high, low)
            };
            points.push((a.t_s, value(a)));
            if b.t_s != a.t_s {
                points.push((b.t_s, value(b)));
            }
        }
        points
    }
}
