#!/usr/bin/env python3
"""Rest loads of a rover exported by `coresim export mjcf`, stepped in MuJoCo.

Usage: scripts/mjcf_rest_loads.py ROVER.xml [--settle-s 3] [--hold-s 1]

Settles the rover the way coresim does before a run (frictionless wheel contacts, every joint and the
free chassis damped), then restores the file's friction, removes the damping and holds it at rest.
Prints JSON: per wheel geom its contact normal force (N, `mj_contactForce`), its penetration (m) and the
normal stiffness the contact has (N/m: K / ((1 - d) * diagApprox) = K / (d * efc_R), see `export::mjcf`).
Needs the `mujoco` Python package (`pip install mujoco`).
"""

import argparse
import json
import sys

import mujoco
import numpy as np

SETTLE_DAMPING = 200.0  # N*s/m on the chassis' translations, N*m*s/rad on its rotations and joints.


def settled(m, settle_s, hold_s):
    """MjData of `m` settled as coresim settles (frictionless, damped), then held `hold_s` at rest
    with the file's friction and no damping; `m` is left as the file describes it."""
    d = mujoco.MjData(m)
    friction = m.geom_friction[:, 0].copy()
    damping = m.dof_damping.copy()
    m.geom_friction[:, 0] = 0.0
    m.dof_damping[:] = SETTLE_DAMPING
    mujoco.mj_step(m, d, nstep=round(settle_s / m.opt.timestep))
    m.geom_friction[:, 0] = friction
    m.dof_damping[:] = damping
    mujoco.mj_step(m, d, nstep=round(hold_s / m.opt.timestep))
    return d


def wheel_contacts(m, d):
    """{wheel geom name: (normal force N, penetration m, stiffness N/m)} of the contacts with the ground."""
    ground = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, "ground")
    out = {}
    f = np.zeros(6)
    for i in range(d.ncon):
        c = d.contact[i]
        wheel = c.geom2 if c.geom1 == ground else c.geom1
        mujoco.mj_contactForce(m, d, i, f)
        row = c.efc_address
        k, imp = -c.solref[0], c.solimp[1]
        # R = (1 - d)/d * diagApprox, so K / ((1 - d) * diagApprox) = K / (d * R).
        stiffness = k / (imp * d.efc_R[row])
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, wheel)
        out[name] = (float(f[0]), float(-c.dist), float(stiffness))
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("xml")
    p.add_argument("--settle-s", type=float, default=3.0)
    p.add_argument("--hold-s", type=float, default=1.0)
    a = p.parse_args()
    try:
        m = mujoco.MjModel.from_xml_path(a.xml)
    except ValueError as e:
        sys.exit(f"{a.xml}: MuJoCo cannot load it: {e}")
    d = settled(m, a.settle_s, a.hold_s)
    contacts = wheel_contacts(m, d)
    print(
        json.dumps(
            {
                "normal_n": {k: v[0] for k, v in contacts.items()},
                "penetration_m": {k: v[1] for k, v in contacts.items()},
                "stiffness_n_per_m": {k: v[2] for k, v in contacts.items()},
                "max_speed": float(np.abs(d.qvel).max()),
                "mass_kg": float(sum(m.body_mass)),
            },
            indent=1,
        )
    )


if __name__ == "__main__":
    main()
