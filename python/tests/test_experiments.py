"""min_mass and study return the command line's records."""

import json
import subprocess

import coresim
from conftest import ROOT


def test_min_mass_is_the_reference_figure():
    # tests/it/rovers/reference.rs: vertical percussive coring at 50 N needs 45.6078125 kg (it tips below).
    answer = coresim.min_mass("assets/scenarios/rocky8_core_vertical.ron")
    assert answer["mass_kg"] == 45.6078125
    assert answer["resolution_kg"] <= 0.5
    assert answer["failure_below"] == "tips"
    assert answer["lightest_holds"] is False


def test_study_records_are_the_cli_study_points(coresim_bin, tmp_path):
    plan = tmp_path / "mu.ron"
    plan.write_text(
        f"""Study(
    name: "friction",
    scenario: "{ROOT / 'assets/scenarios/rocky8_flat.ron'}",
    set: ["friction.dynamic_mu=0.3"],
    factors: [(path: "friction.static_mu", levels: Numbers([0.4, 0.6]))],
    design: Grid,
    responses: [SlipForce(direction: (-1.0, 0.0, 0.0), with_tool: false), TipMargin],
)"""
    )
    subprocess.run(
        [coresim_bin, "study", str(plan), "--out", str(tmp_path / "cli")], check=True, capture_output=True
    )
    lines = (tmp_path / "cli" / "points.jsonl").read_text().splitlines()
    cli = sorted((json.loads(line) for line in lines), key=lambda r: r["index"])
    flat = [{"index": r["index"], **r["factors"], **r["responses"], "errors": r["errors"]} for r in cli]
    records = coresim.study(plan, out=tmp_path / "py")
    assert records == flat
    assert [r["friction.static_mu"] for r in records] == [0.4, 0.6]
    # More friction holds more: the slip force grows with mu.
    assert records[0]["slip_force_n"] < records[1]["slip_force_n"]
