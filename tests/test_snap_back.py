"""Displacement control through a local snap-back (`analysis.snap_back`).

PI4 (`examples/pi4.toml`, reconstructed materials) on 48 locking-free elements in 400 steps to
50 mm: the top of the slab crushes over one integration point (EN 1992-1-1 law, linear drop to
the residual after ε_cu1), the equilibrium path snaps back, and displacement control alone stops
(measured: at 44.68 mm). The bridge controls the relative rotation of the softening element until
the deflection has passed that point.

References, all independent of the bridged numbers: vertical equilibrium of every bridged state
(reactions = applied load, statics), the crushing strain of the hinge growing through every
bridge (the path is the softening branch, not the elastic unloading a cylindrical arc length
finds there), a deflection that falls back inside a bridge (which no displacement-controlled
increment can produce: the snap-back is real), and the same steps as a run that stops there."""

import re

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam

BRIDGE = re.compile(r"steps (\d+)–(\d+): the controlled DOF could not reach")


def fine_pi4(root, snap_back: str | None = None) -> dict:
    spec = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").to_dict()
    spec["mesh"]["elements_per_span"] = 48
    spec["element"]["axial"] = "quadratic"
    spec["analysis"]["steps"] = 400
    if snap_back is not None:
        spec["analysis"]["snap_back"] = snap_back
    return spec


@pytest.fixture(scope="module")
def bridged(request):
    root = request.config.rootpath
    return slipbeam.Model.from_dict(fine_pi4(root)).run()


def bridges(r) -> list[tuple[int, int]]:
    """(first, last) 0-based step indices of every bridge the notes report."""
    return [(int(m.group(1)), int(m.group(2))) for n in r.notes if (m := BRIDGE.search(n))]


def test_the_bridged_run_reaches_its_target(bridged):
    assert bridged.completed, bridged.stopped
    assert -bridged.history_at("v_b", 2500.0)[-1] == pytest.approx(50.0)
    assert len(bridges(bridged)) >= 1


def test_bridged_states_are_in_equilibrium(bridged):
    for first, last in bridges(bridged):
        for s in range(first, last + 1):
            vertical = sum(r["value"] for r in bridged.reactions(s) if r["dof"] == "v")
            assert vertical == pytest.approx(bridged.load_factor[s], rel=1e-6)


def test_the_hinge_keeps_crushing_through_every_bridge(bridged):
    mask = bridged.fiber_layout("concrete")["concrete"]
    for first, last in bridges(bridged):
        top = [
            -bridged.fiber_values("concrete", "strain", s)[:, mask].min() for s in range(first - 1, last + 1)
        ]
        assert top[-1] > top[0] > 3.5e-3  # beyond ε_cu1: the softening branch
        assert np.all(np.diff(top) > -1e-9)


def test_the_deflection_falls_back_inside_a_bridge(bridged):
    w = -bridged.history_at("v_b", 2500.0)
    backwards = [np.min(np.diff(w[first - 1 : last + 1])) for first, last in bridges(bridged)]
    assert min(backwards) < 0.0


def test_without_the_bridge_the_run_stops_at_the_snap_back(bridged, request):
    root = request.config.rootpath
    stopped = slipbeam.Model.from_dict(fine_pi4(root, "stop")).run()
    first = bridges(bridged)[0][0]
    assert not stopped.completed
    assert "did not converge" in str(stopped.stopped)
    assert stopped.n_steps == first
    np.testing.assert_array_equal(stopped.load_factor, bridged.load_factor[:first])


def test_bridged_steps_are_marked_and_only_they(bridged):
    """``Results.bridge`` is True exactly at the steps of the bridges the notes report, and the
    summary says so."""
    marked = set(np.flatnonzero(bridged.bridge).tolist())
    noted = {s for first, last in bridges(bridged) for s in range(first, last + 1)}
    assert marked and marked == noted
    assert bridged.summary_dict()["bridge_steps"] == sorted(marked)
    assert "snap-back:" in bridged.summary()
    assert bridged.to_dataframe("steps")["bridge"].sum() == len(marked)


def test_the_displacement_controlled_response_drops_vertically(bridged):
    """What a test under displacement control records: the deflection never falls back
    (the definition of that control), the loads are those of the path where it grows, and at
    the snap-back the load drops at constant deflection."""
    w, p = bridged.controlled_response()
    assert np.all(np.diff(w) >= 0.0)
    assert w[-1] == pytest.approx(50.0)
    path_w = -bridged.history_at("v_b", 2500.0)
    path_p = bridged.total_load()
    drops = [k for k in range(len(w) - 1) if w[k + 1] == w[k]]
    assert drops, "no vertical drop at the snap-back"
    for k in drops:
        assert p[k + 1] < p[k]
    others = [k for k in range(len(w)) if k - 1 not in drops]
    for k in others:
        j = int(np.argmin(np.abs(path_w - w[k])))
        assert path_w[j] == w[k] and path_p[j] == pytest.approx(p[k], rel=1e-12)


def test_steps_whose_deflection_goes_back_are_marked_snap_back(bridged):
    """``Results.snap_back`` is True exactly where the controlled deflection fell back (its
    definition), every such step is a bridged one (displacement control cannot go back), and
    the summary, steps table and summary text carry it."""
    w = -bridged.history_at("v_b", 2500.0)
    back = np.concatenate([[False], np.diff(w) < 0.0])
    assert back.any()
    assert np.array_equal(bridged.snap_back, back)
    assert np.all(bridged.bridge[bridged.snap_back])
    assert bridged.summary_dict()["snap_back_steps"] == np.flatnonzero(back).tolist()
    assert bridged.to_dataframe("steps")["snap_back"].sum() == back.sum()
    line = next(ln for ln in bridged.summary().splitlines() if ln.startswith("snap-back:"))
    assert f"{back.sum()} steps on which the controlled deflection went back" in line
