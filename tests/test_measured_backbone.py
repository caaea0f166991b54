"""A measured push-out curve whose first segment is less steep than a later one (issue 20: a
curve read off a chart, coarse near the origin) — refused before — is read as measured
(``material/backbone.rs``): the connectors follow the points on first loading, unload with the
steepest slope, and the model says so in a note. Reference: the input curve itself (a
connector loaded monotonically carries σ_b(|s|) of the points, exactly), and the law-level
identity with the curve made valid by hand once past its second point (Rust unit tests)."""

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam

PI4 = EXAMPLES / "pi4.toml"

# per stud [mm, N]: slopes 150, 200, 100, 30, 10, 1.75 kN/mm — the second steeper than the first
MEASURED = [[0.1, 15e3], [0.25, 45e3], [0.5, 70e3], [1.0, 85e3], [2.0, 95e3], [6.0, 102e3]]


def measured_pi4(points, steps=40):
    spec = slipbeam.Model.from_file(PI4).to_dict()
    spec["connection"]["shear"] = {"type": "multilinear", "points": points}
    spec["analysis"]["steps"] = steps
    return slipbeam.Model.from_dict(spec)


# PI4's studs are smeared, one per 400 mm: the connectors carry forces per unit length [N/mm]
PER_MM = 1.0 / 400.0


def backbone(s):
    """σ_b(|s|) of the measured points per unit length, through the origin, constant beyond the
    last point."""
    x = [0.0] + [p[0] for p in MEASURED]
    y = [0.0] + [p[1] * PER_MM for p in MEASURED]
    return np.sign(s) * np.interp(np.abs(s), x, y)


@pytest.fixture(scope="module")
def run():
    return measured_pi4(MEASURED).run()


def test_the_model_says_how_the_curve_is_read():
    notes = measured_pi4(MEASURED).check()["notes"]
    note = [n for n in notes if n.startswith("connection.shear.points: ")]
    assert len(note) == 1, notes
    assert "(slope 150000)" in note[0] and "(slope 200000 up to point [1])" in note[0], note
    assert "unloading and reloading use the steepest slope 200000" in note[0], note
    # the same curve made concave by hand (first point raised onto 200 kN/mm) gets no note
    concave = [[0.1, 20e3], *MEASURED[1:]]
    assert not [n for n in measured_pi4(concave).check()["notes"] if "connection.shear" in n]


def test_runs_to_the_target(run):
    assert run.completed, run.stop_reason
    assert run.history("v_b", "nodes").min() == pytest.approx(-50.0, abs=1e-9)


def test_connectors_follow_the_measured_points_on_first_loading(run):
    """Every connector whose slip is at its largest so far carries σ_b(|s|) of the points, in
    every step; on the first segment that is 150 kN/mm · s, not the steepest slope."""
    slip = run.history("slip", "connectors")
    shear = run.history("shear", "connectors")
    reached = np.maximum.accumulate(np.abs(slip), axis=0)
    loading = np.abs(slip) >= reached * (1.0 - 1e-12)
    assert loading.sum() > 0.5 * loading.size
    np.testing.assert_allclose(shear[loading], backbone(slip[loading]), rtol=1e-9, atol=1e-6)
    first = loading & (np.abs(slip) < 0.1) & (np.abs(slip) > 1e-3)
    assert first.sum() >= 10, "the first segment is exercised"
    np.testing.assert_allclose(shear[first], 150e3 * PER_MM * slip[first], rtol=1e-9)
    assert (np.abs(slip) > 1.0).any(), "the run reaches the flat part of the curve"
