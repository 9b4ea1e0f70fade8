"""The Python snapshot and record are the command line's, bit for bit."""

import subprocess

import numpy as np

import coresim
from conftest import FLAT, read_csv

# A push ramped in from the start, so forces, joint rates and the tool's wrench all move.
PUSH = {"push": "Some((point: ToolTip, force_n: (-60.0, 10.0, 0.0), start_s: 0.0, ramp_s: 0.1))"}
DURATION_S = 0.2


def cli_record(coresim_bin, tmp_path):
    out = tmp_path / "run.csv"
    args = [coresim_bin, "run", FLAT, "--duration", str(DURATION_S), "--record", str(out)]
    for k, v in PUSH.items():
        args += ["--set", f"{k}={v}"]
    subprocess.run(args, check=True, capture_output=True)
    return read_csv(out)


def test_run_columns_equal_the_cli_record(coresim_bin, tmp_path):
    cli = cli_record(coresim_bin, tmp_path)
    py = coresim.Sim.load(FLAT, set=PUSH).run(DURATION_S)
    assert list(py) == list(cli), "same columns in the same order"
    assert len(py["tick"]) == len(cli["tick"]) == 200
    for name, cells in cli.items():
        try:
            expected = np.array([float(c) if c else np.nan for c in cells])
        except ValueError:  # a column of names: `load0_at`
            assert py[name] == cells, name
            continue
        assert np.array_equal(py[name], expected, equal_nan=True), name
    assert py["load0_at"][-1] == "tool", "the push is recorded where it acts"


def test_snapshot_equals_the_cli_record_at_the_same_tick(coresim_bin, tmp_path):
    cli = cli_record(coresim_bin, tmp_path)
    sim = coresim.Sim.load(FLAT, set=PUSH)
    sim.step(150)
    s = sim.snapshot()
    row = cli["tick"].index(str(s["tick"]))
    assert s["tick"] == 149, "the last tick taken publishes its own index"
    at = lambda name: float(cli[name][row])  # noqa: E731
    assert s["time_s"] == at("time_s")
    chassis = [at(f"chassis_{a}_m") for a in "xyz"]
    quat = [at(f"chassis_q{a}") for a in "wxyz"]
    assert s["body_positions_m"][0].tolist() == chassis
    assert s["body_quaternions_wxyz"][0].tolist() == quat
    grf = [[at(f"{w}_f{a}_n") for a in "xyz"] for w in sim.wheel_names]
    assert s["wheel_grf_n"].shape == (6, 3)
    assert s["wheel_grf_n"].tolist() == grf
    assert s["joint_positions_rad"].tolist() == [at(f"{j}_rad") for j in sim.joint_names]
    assert s["joint_rates_radps"].tolist() == [at(f"{j}_radps") for j in sim.joint_names]
    assert s["tool_force_n"].tolist() == [at(f"tool_f{a}_n") for a in "xyz"]
    assert s["tool_torque_nm"].tolist() == [at(f"tool_t{a}_nm") for a in "xyz"]
    assert s["applied_force_n"].tolist() == [at(f"applied_f{a}_n") for a in "xyz"]
    # The push is well under way and the rover stands on its wheels: not a record of zeros.
    assert s["applied_force_n"][0] == -60.0
    weight = sim.weight_n
    assert abs(s["wheel_grf_n"][:, 2].sum() - weight) < 0.005 * weight


def test_apply_acts_as_the_same_push_from_the_scenario():
    """A load held from Python is the scenario's push, tick for tick, once the ramp is over."""
    scripted = coresim.Sim.load(FLAT, set={"push": "Some((point: Chassis, force_n: (20.0, 0.0, 0.0)))"})
    held = coresim.Sim.load(FLAT)
    held.apply("chassis", (20.0, 0.0, 0.0))
    scripted.step(300)
    held.step(300)
    a, b = scripted.snapshot(), held.snapshot()
    for key in ("wheel_grf_n", "body_positions_m", "joint_positions_rad", "tool_force_n"):
        assert np.array_equal(a[key], b[key]), key
    held.apply("chassis", (0.0, 0.0, 0.0))
    held.step(1)
    assert held.snapshot()["applied_force_n"].tolist() == [0.0, 0.0, 0.0], "zeros remove the load"
