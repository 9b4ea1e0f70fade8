"""The package is built on the physics core alone: `pip install ./python` compiles no graphics crate."""

import subprocess

from conftest import ROOT

GRAPHICS = ("wgpu", "naga", "winit", "plotters", "ab_glyph", "ttf-parser")


def test_the_package_has_no_graphics_crate_in_its_tree():
    out = subprocess.run(
        ["cargo", "tree", "--locked", "-e", "normal", "--prefix", "none", "-p", "coresim-python"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    crates = {line.split()[0] for line in out.splitlines() if line.strip()}
    assert {"coresim-core", "pyo3", "numpy"} <= crates
    assert "coresim" not in crates, "the root package (renderer, CLI) is not a dependency"
    found = sorted(c for c in crates if c.startswith(GRAPHICS))
    assert found == [], found
