"""min_mass and study return the command line's records."""

import coresim


def test_min_mass_is_the_reference_figure():
    # tests/it/rovers/reference.rs: vertical percussive coring at 50 N needs 45.6078125 kg (it tips below).
    answer = coresim.min_mass("assets/scenarios/rocky8_core_vertical.ron")
    assert answer["mass_kg"] == 45.6078125
    assert answer["resolution_kg"] <= 0.5
    assert answer["failure_below"] == "tips"
    assert answer["lightest_holds"] is False
