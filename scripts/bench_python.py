"""Python step() overhead per tick against the Rust tick (issue 22's target: <= 1 us added per tick
when stepping in batches of 1000).

The Rust tick is measured through the same binding, in one call of LONG ticks (the call's own cost
spread over 10^5 ticks is under 0.01 us a tick). Each repetition times that and then each batch size
over as many ticks, back to back, and takes the difference; the medians over REPEATS repetitions are
printed. Times are the calling thread's CPU time (time.thread_time: the ticks run on it, the GIL
released), so other processes on a shared machine do not count. Default scenario at rest."""

import statistics
import sys
import time

import coresim

SCENARIO = "assets/scenarios/rocky8_flat.ron"
LONG = 100_000
BATCHES = (1, 10, 1000)
REPEATS = int(sys.argv[1]) if len(sys.argv) > 1 else 9


def per_tick_us(sim, batch, ticks):
    """CPU time per tick (us) of `ticks` ticks taken `batch` at a time."""
    calls = ticks // batch
    start = time.thread_time()
    for _ in range(calls):
        sim.step(batch)
    return (time.thread_time() - start) / (calls * batch) * 1e6


def main():
    sim = coresim.Sim.load(SCENARIO)
    sim.step(1000)  # past the settled start's first ticks
    rust, took, added = [], {b: [] for b in BATCHES}, {b: [] for b in BATCHES}
    for _ in range(REPEATS):
        r = per_tick_us(sim, LONG, LONG)
        rust.append(r)
        for b in BATCHES:
            t = per_tick_us(sim, b, LONG if b > 1 else LONG // 10)
            took[b].append(t)
            added[b].append(t - r)
    med = statistics.median
    print(f"Rust tick, one step({LONG}) call: {med(rust):.3f} us/tick (median of {REPEATS})")
    for b in BATCHES:
        print(f"step({b}): {med(took[b]):.3f} us/tick, added {med(added[b]):+.3f} us/tick (median)")


if __name__ == "__main__":
    main()
