"""coresim from Python: coring rock from a low-mass Mars rover that may slip while it drills.

Load a scenario, step it and read each tick as numpy arrays::

    import coresim
    sim = coresim.Sim.load("assets/scenarios/rocky8_flat.ron", set={"friction.static_mu": 0.6})
    sim.apply("tool", force=(-50.0, 0.0, 0.0))
    sim.step(1000)
    sim.snapshot()["wheel_grf_n"]      # wheels x 3, N, world frame

or run the command line's experiments: ``coresim.sweep``, ``coresim.min_mass``, ``coresim.study``.
SI units throughout; every key and column names its unit. See docs/python.md.
"""

from ._coresim import Sim, min_mass, study, sweep

__all__ = ["Sim", "sweep", "min_mass", "study"]
