//! A fixed-size log-linear histogram of durations (after HdrHistogram): recording is a few integer
//! operations into a preallocated array (no allocation), and quantiles are within 1/32 (3.1 %) of
//! the true value, reported as the upper edge of their bin (never optimistic). The maximum is
//! exact.

use std::time::Duration;

/// Linear sub-bins per power of two: the relative resolution is 1/SUB.
const SUB: u64 = 32;
/// Highest power of two covered, ns: 2^40 ns ≈ 18 min; longer values land in the last bin.
const TOP_BIT: u32 = 40;
/// Values below 2·SUB ns have a bin each; each further power of two has SUB bins.
const BINS: usize = (2 * SUB + (TOP_BIT as u64 - 5) * SUB) as usize;

/// Counts of durations in log-linear bins, ns resolution.
#[derive(Clone, Debug)]
pub struct DurationHistogram {
    counts: [u64; BINS],
    total: u64,
    max_ns: u64,
}

impl Default for DurationHistogram {
    fn default() -> Self {
        Self {
            counts: [0; BINS],
            total: 0,
            max_ns: 0,
        }
    }
}

/// The bin of `ns`: exact below 64 ns, then 32 bins per power of two.
fn bin(ns: u64) -> usize {
    let msb = 63 - ns.max(1).leading_zeros();
    if msb < 6 {
        return ns as usize;
    }
    let shift = (msb - 5).min(TOP_BIT - 5);
    let sub = (ns >> shift).min(2 * SUB - 1) - SUB;
    (2 * SUB + u64::from(shift - 1) * SUB + sub) as usize
}

/// The largest value (ns) that falls in bin `i`.
fn upper_edge(i: usize) -> u64 {
    let i = i as u64;
    if i < 2 * SUB {
        return i;
    }
    let shift = (i - 2 * SUB) / SUB + 1;
    let sub = (i - 2 * SUB) % SUB + SUB;
    ((sub + 1) << shift) - 1
}

impl DurationHistogram {
    /// Counts one duration. Allocation-free.
    pub fn record(&mut self, d: Duration) {
        let ns = u64::try_from(d.as_nanos()).unwrap_or(u64::MAX);
        self.counts[bin(ns)] += 1;
        self.total += 1;
        self.max_ns = self.max_ns.max(ns);
    }

    /// How many durations were counted.
    pub fn count(&self) -> u64 {
        self.total
    }

    /// The largest duration counted (exact).
    pub fn max(&self) -> Duration {
        Duration::from_nanos(self.max_ns)
    }

    /// The `q` quantile (0 < q ≤ 1): the upper edge of the bin holding the ⌈q·n⌉-th smallest value,
    /// capped at the exact maximum; zero when empty.
    pub fn quantile(&self, q: f64) -> Duration {
        if self.total == 0 {
            return Duration::ZERO;
        }
        let rank = ((q * self.total as f64).ceil() as u64).clamp(1, self.total);
        let mut seen = 0;
        for (i, &n) in self.counts.iter().enumerate() {
            seen += n;
            if seen >= rank {
                return Duration::from_nanos(upper_edge(i).min(self.max_ns));
            }
        }
        self.max()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_lands_in_a_bin_whose_edges_hold_it_within_a_thirty_second() {
        let mut v = 0u64;
        while v < 1 << 39 {
            let i = bin(v);
            assert!(i < BINS);
            let hi = upper_edge(i);
            let lo = if i == 0 { 0 } else { upper_edge(i - 1) + 1 };
            assert!(lo <= v && v <= hi, "{v} in bin {i} [{lo}, {hi}]");
            assert!(
                (hi - lo) as f64 <= (v as f64 / SUB as f64).max(0.0) + 1e-9,
                "{v}: width {}",
                hi - lo
            );
            v = v * 9 / 8 + 1;
        }
    }

    #[test]
    fn quantiles_of_a_known_spread_are_within_the_resolution() {
        let mut h = DurationHistogram::default();
        for us in 1..=10_000u64 {
            h.record(Duration::from_micros(us));
        }
        for (q, truth_us) in [(0.5, 5000.0), (0.99, 9900.0), (0.999, 9990.0)] {
            let got = h.quantile(q).as_secs_f64() * 1e6;
            assert!(
                got >= truth_us && got <= truth_us * (1.0 + 1.0 / 32.0),
                "q {q}: {got} µs"
            );
        }
        assert_eq!(h.max(), Duration::from_micros(10_000));
        assert_eq!(
            h.quantile(1.0),
            h.max(),
            "the top quantile is the exact maximum"
        );
        assert_eq!(h.count(), 10_000);
    }

    #[test]
    fn a_rare_long_stall_shows_in_the_tail_only() {
        let mut h = DurationHistogram::default();
        for _ in 0..9990 {
            h.record(Duration::from_micros(5));
        }
        for _ in 0..10 {
            h.record(Duration::from_millis(13));
        }
        assert!(h.quantile(0.99) <= Duration::from_nanos(5_200));
        assert!(h.quantile(0.9995) >= Duration::from_millis(13) - Duration::from_micros(500));
        assert_eq!(DurationHistogram::default().quantile(0.5), Duration::ZERO);
    }
}
