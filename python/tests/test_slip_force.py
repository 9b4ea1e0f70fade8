"""A push driven from Python finds the command line's slip force (`coresim sweep`, mu = 0.5)."""

import coresim
from conftest import FLAT

# tests/it/rovers/reference.rs: `coresim sweep --mu 0.5` on the default scenario, 10 bisections.
SLIP_FORCE_N = 105.56696557617187
MU = {"friction.static_mu": 0.5, "friction.dynamic_mu": 0.5}
# The sweep's push (experiments/slip_boundary.rs): from 0.5 s ramped over 2 s, held to 5 s.
START_S, RAMP_S, TICKS = 0.5, 2.0, 5000


def fails(force_n):
    """Pushes backward at the tool tip with `force_n` N, ramped tick by tick from Python, as the
    sweep does; True when the rover slips or tips."""
    sim = coresim.Sim.load(FLAT, set=MU)
    for tick in range(TICKS):
        x = tick * sim.dt_s - START_S
        scale = 0.0 if x < 0.0 else 1.0 if x >= RAMP_S else x / RAMP_S
        sim.apply("tool", (-force_n * scale, 0.0 * scale, 0.0 * scale))
        sim.step(1)
        e = sim.events()
        if e["slip"] or e["tip"]:
            return True
    return False


def test_python_bisection_finds_the_cli_slip_force():
    sim = coresim.Sim.load(FLAT, set=MU)
    lo, hi = 0.0, 1.5 * 0.5 * sim.weight_n
    for _ in range(10):
        mid = 0.5 * (lo + hi)
        if fails(mid):
            hi = mid
        else:
            lo = mid
    assert 0.5 * (lo + hi) == SLIP_FORCE_N


def test_sweep_returns_the_cli_record():
    [point] = coresim.sweep(FLAT, mu=[0.5], threads=1)
    assert point["slip_force_n"] == SLIP_FORCE_N
    assert point["failure"] == "slip"
    assert point["mu"] == 0.5
    # The quasi-static limit within 0.5 % (README, "Where is the slip limit?").
    assert abs(point["quasi_static_n"] - SLIP_FORCE_N) < 0.005 * SLIP_FORCE_N
