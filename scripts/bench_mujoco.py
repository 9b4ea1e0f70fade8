#!/usr/bin/env python3
"""Time MuJoCo's mj_step on a rover exported by `coresim export mjcf`: the MuJoCo half of
scripts/bench_vs_mujoco.sh.

Usage: scripts/bench_mujoco.py ROVER.xml [--steps 20000] [--repeats 7] [--push-n 160]

Cases, each from the settled rover (scripts/mjcf_rest_loads.py's settling):
- rest: the rover held at rest;
- sliding: a constant horizontal push of --push-n newtons (backward, -x) on the chassis, past the
  wheels' friction limit, the state rewound to the settled one before every repeat (as coresim's
  `tick/sliding` rewinds every 2 s).
The steps run inside MuJoCo (`mj_step(m, d, nstep)`), so Python's call overhead is paid once per
repeat. Prints one line per case: `NAME MEDIAN_US MIN_US MAX_US` (µs per step over the repeats).
"""

import argparse
import os
import statistics
import sys
import time

import mujoco
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mjcf_rest_loads import settled  # noqa: E402


def per_step_us(m, d, steps, repeats, start=None):
    """µs per mj_step of `repeats` runs of `steps` steps, each from `start` if given."""
    out = []
    for _ in range(repeats):
        if start is not None:
            mujoco.mj_setState(m, d, start, mujoco.mjtState.mjSTATE_INTEGRATION)
        t = time.perf_counter()
        mujoco.mj_step(m, d, nstep=steps)
        out.append((time.perf_counter() - t) / steps * 1e6)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("xml")
    p.add_argument("--steps", type=int, default=20000)
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--push-n", type=float, default=160.0)
    a = p.parse_args()
    m = mujoco.MjModel.from_xml_path(a.xml)
    d = settled(m, 3.0, 0.5)
    rest = per_step_us(m, d, a.steps, a.repeats)

    d = settled(m, 3.0, 0.5)
    chassis = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "chassis")
    if chassis < 0:
        chassis = 1
    d.xfrc_applied[chassis, 0] = -a.push_n
    spec = mujoco.mjtState.mjSTATE_INTEGRATION
    start = np.zeros(mujoco.mj_stateSize(m, spec))
    # Start from a rover already sliding (0.5 s in), as coresim's bench does.
    mujoco.mj_step(m, d, nstep=round(0.5 / m.opt.timestep))
    mujoco.mj_getState(m, d, start, spec)
    steps = min(a.steps, round(2.0 / m.opt.timestep))
    sliding = per_step_us(m, d, steps, a.repeats, start)
    speed = abs(d.qvel[0])
    for name, xs in [("rest", rest), ("sliding", sliding)]:
        print(f"{name} {statistics.median(xs):.3f} {min(xs):.3f} {max(xs):.3f}")
    print(f"# sliding: chassis speed {speed:.3f} m/s at the end (> 0: it slides)", file=sys.stderr)


if __name__ == "__main__":
    main()
