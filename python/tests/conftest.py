"""Shared fixtures: the repository root (tests run from it) and the command line's binary."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FLAT = "assets/scenarios/rocky8_flat.ron"


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    """Scenario paths are relative to the repository root, as on the command line."""
    monkeypatch.chdir(ROOT)


@pytest.fixture(scope="session")
def coresim_bin():
    """The `coresim` binary: $CORESIM, else target/debug/coresim, built if missing."""
    path = pathlib.Path(os.environ.get("CORESIM", ROOT / "target" / "debug" / "coresim"))
    if not path.exists():
        subprocess.run(["cargo", "build", "--locked", "--bin", "coresim"], cwd=ROOT, check=True)
    return str(path)


def read_csv(path):
    """A record CSV as {column: list of cell texts}."""
    lines = pathlib.Path(path).read_text().splitlines()
    header = lines[0].split(",")
    cols = {name: [] for name in header}
    for line in lines[1:]:
        for name, cell in zip(header, line.split(",")):
            cols[name].append(cell)
    return cols
