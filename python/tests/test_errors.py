"""Bad input raises a Python exception carrying the command line's message."""

import pathlib

import pytest

import coresim
from conftest import FLAT, ROOT


def test_a_scenario_error_names_the_file_and_the_field(tmp_path):
    text = (ROOT / FLAT).read_text().replace("static_mu: 0.5", "static_mu: -0.5")
    bad = tmp_path / "bad_mu.ron"
    bad.write_text(text)
    with pytest.raises(ValueError) as e:
        coresim.Sim.load(bad)
    message = str(e.value)
    assert str(bad) in message
    assert "friction.static_mu" in message
    assert "-0.5" in message


def test_a_set_error_names_the_flag_and_the_nearest_field():
    with pytest.raises(ValueError) as e:
        coresim.Sim.load(FLAT, set={"friction.static_muu": 0.6})
    message = str(e.value)
    assert "--set friction.static_muu=0.6" in message
    assert "static_mu" in message


def test_a_missing_file_is_named():
    with pytest.raises(ValueError, match="no_such.ron"):
        coresim.Sim.load("assets/scenarios/no_such.ron")


def test_an_unknown_point_lists_the_points():
    sim = coresim.Sim.load(FLAT)
    with pytest.raises(ValueError, match="expected tool, chassis or one of the rover's wheels, lf"):
        sim.apply("mast", (1.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="not finite"):
        sim.apply("tool", (float("nan"), 0.0, 0.0))


def test_a_bad_duration_is_refused():
    with pytest.raises(ValueError, match="duration -1"):
        coresim.Sim.load(FLAT).run(-1.0)


def test_sweep_arguments_are_checked():
    with pytest.raises(ValueError, match="direction"):
        coresim.sweep(FLAT, mu=[0.5], direction=(0.0, 0.0, 1.0))
    with pytest.raises(ValueError, match="mu 0"):
        coresim.sweep(FLAT, mu=[0.0])
