"""Python step() overhead per tick against the Rust tick (issue 22's target: <= 1 us added per tick
when stepping in batches of 1000).

The Rust tick is measured through the same binding, in one call of LONG ticks (the call's own cost
spread over 10^5 ticks is under 0.01 ns a tick); each batch size's overhead is its per-tick time less
that. Medians over REPEATS repetitions, default scenario at rest."""

import statistics
import sys
import time

import coresim

SCENARIO = "assets/scenarios/rocky8_flat.ron"
LONG = 100_000
REPEATS = int(sys.argv[1]) if len(sys.argv) > 1 else 15


def per_tick_us(sim, batch, ticks):
    """Median over REPEATS of the time per tick (us) of `ticks` ticks taken `batch` at a time."""
    times = []
    for _ in range(REPEATS):
        calls = ticks // batch
        start = time.perf_counter()
        for _ in range(calls):
            sim.step(batch)
        times.append((time.perf_counter() - start) / (calls * batch) * 1e6)
    return statistics.median(times)


def main():
    sim = coresim.Sim.load(SCENARIO)
    sim.step(1000)  # warm caches and the settled start's first ticks
    rust = per_tick_us(sim, LONG, LONG)
    print(f"Rust tick (one step({LONG}) call): {rust:.3f} us/tick (median of {REPEATS})")
    for batch, ticks in ((1, 10_000), (10, 20_000), (1000, 100_000)):
        t = per_tick_us(sim, batch, ticks)
        print(f"step({batch}): {t:.3f} us/tick, overhead {t - rust:+.3f} us/tick")


if __name__ == "__main__":
    main()
