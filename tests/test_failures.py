"""Physics-level failures (issue 9, point 2): each stops the run with the reason in words, keeps
and writes the converged path, and exits non-zero from the command line.

Every model below really produces its failure (found by experiment, all small and fast):

* mechanism — supports or connection leaving a rigid-body motion free: found before solving,
  ``ModelError`` from Python, exit 3 from the CLI, the layer and the DOF named in words;
* singular tangent — a cantilever whose steel layer is two elastic–perfectly plastic fibres,
  joined by an elastic–perfectly plastic connection, pulled axially at the tip beyond the load at
  which the tip element and its connectors have all yielded (nothing is left to resist u of the
  steel at the tip); with the paper's element and small displacements (a numerically singular
  global tangent), and with the default element (its condensed bubble loses its stiffness);
* NaN — a fibre law with an infinite initial slope (a multilinear law whose first point is at a
  subnormal strain passes validation; its stress at zero strain is ∞·0 = NaN);
* cuts exhausted — load control beyond the peak load of an elastic–plastic composite beam;
* Uzawa — contact with ``max_updates = 1`` under arc length, whose increments grow until one
  update no longer brings the penetration within the tolerance (under load control the
  penetration per increment is the same at every step of an elastic beam, so a tight tolerance
  fails at step 1 or, with cuts, only by a hair after many; growing arcs fail reliably later).

The messages say where: the DOF without stiffness for a singular tangent (or the layer whose
internal axial DOF failed), and the fibre, its height, its law and its position for a NaN.
"""

import csv
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import newmark_dict

import slipbeam

ROOT = Path(__file__).resolve().parent.parent

EPP_STEEL = {"type": "steel_bilinear", "E": 210000.0, "fy": 355.0}  # Eh = 0: perfectly plastic


def newmark() -> dict:
    """Newmark's elastic beam (tests/conftest.py) on 4 elements: the base of most cases."""
    return newmark_dict(4)


# ----------------------------------------------------------------------------------- mechanisms


def _rollers(s: dict) -> None:
    s["supports"] = [{"x": 0.0, "type": "roller"}, {"x": 5000.0, "type": "roller"}]


def _single_pin(s: dict) -> None:
    s["supports"] = [{"x": 0.0, "type": "pin"}]


def _no_uplift(s: dict) -> None:
    s["connection"]["uplift"] = {"type": "linear", "k": 0.0}


def _no_shear(s: dict) -> None:
    s["connection"]["shear"] = {"type": "linear", "k": 0.0}


def _no_shear_slab_pinned(s: dict) -> None:
    s["connection"]["shear"] = {"type": "linear", "k": 0.0}
    s["supports"] = [{"x": 0.0, "type": "pin", "layer": "concrete"}, {"x": 5000.0, "type": "roller"}]


# (change to the Newmark beam, fragments the message must contain: which layer, which DOF)
MECHANISMS = {
    "no_horizontal_restraint": (_rollers, ["the beam can move horizontally", "restraining u"]),
    "single_pin": (
        _single_pin,
        ["the beam can rotate rigidly about x = 0.0 mm", "restrain v at a second point"],
    ),
    "slab_free_vertically": (
        _no_uplift,
        [
            "the concrete slab can move vertically",
            "restraining v on the concrete",
            "the concrete slab can rotate rigidly",
            "connection.uplift.k = 0",
        ],
    ),
    "slab_free_horizontally": (
        _no_shear,
        [
            "the concrete slab can move horizontally",
            "restraining u on the concrete",
            "connection.shear.k = 0",
        ],
    ),
    "steel_free_horizontally": (
        _no_shear_slab_pinned,
        ["the steel layer can move horizontally", "restraining u on the steel", "connection.shear.k = 0"],
    ),
}


def mechanism_spec(name: str) -> dict:
    s = newmark()
    MECHANISMS[name][0](s)
    return s


@pytest.mark.parametrize("name", MECHANISMS)
def test_mechanism_is_named_in_words_before_solving(name):
    spec, fragments = mechanism_spec(name), MECHANISMS[name][1]
    model = slipbeam.Model.from_dict(spec)  # the fields are valid: only the check and run object
    for call in (model.check, model.run):
        with pytest.raises(slipbeam.ModelError) as err:
            call()
        message = str(err.value)
        assert message.startswith("the model is a mechanism: "), message
        for fragment in fragments:
            assert fragment in message, message


@pytest.mark.parametrize("name", ["no_horizontal_restraint", "slab_free_vertically"])
def test_mechanism_from_the_cli_exits_3_before_solving(name, tmp_path):
    path = tmp_path / "model.json"
    path.write_text(json.dumps(mechanism_spec(name)))
    out = tmp_path / "out"
    p = cli("run", str(path), "-o", str(out))
    assert p.returncode == 3, p.stderr
    error = one_error_line(p)
    assert error.startswith(f"error: {path}: the model is a mechanism: ")
    for fragment in MECHANISMS[name][1]:
        assert fragment in error
    assert p.stderr.splitlines()[-1] == "hint: every rigid-body motion must be restrained by the supports"
    assert not out.exists()  # nothing solved, nothing written
    p = cli("check", str(path))
    assert p.returncode == 3 and one_error_line(p) == error


# ----------------------------------------------------------------------- failures during the run


def singular_spec(element: str = "linear") -> dict:
    """Cantilever (both layers clamped at x = 0), steel = two EPP fibres (N_y = 1.42e6 N),
    EPP connection (100 N/mm), axial pull 1.5e6 N on the steel at the tip in 4 steps. Once the
    tip element and its connectors have yielded, u of the steel at x = 5000 has no stiffness.
    ``element = "linear"``: the paper's element, small displacements (a singular global tangent);
    ``"default"``: the default element and kinematics (quadratic u, co-rotational)."""
    s = newmark()
    s["title"] = "EPP cantilever pulled beyond its local collapse"
    s["layers"]["steel"] = {
        "h": 100.0,
        "section": {
            "type": "fibres",
            "fibres": [
                {"y": 100.0, "area": 2000.0, "material": EPP_STEEL},
                {"y": -100.0, "area": 2000.0, "material": EPP_STEEL},
            ],
        },
    }
    s["connection"]["shear"] = {"type": "elastic_plastic", "k": 100.0, "du": 100.0}
    s["supports"] = [{"x": 0.0, "type": "fixed", "layer": "both"}]
    s["loads"] = [{"type": "point", "x": 5000.0, "layer": "steel", "fx": 1.5e6}]
    s["analysis"] = {"type": "load_control", "steps": 4}
    if element == "linear":
        s["element"] = {"axial": "linear"}
        s["kinematics"] = "linear"
    return s


def nan_spec() -> dict:
    """Newmark beam whose steel is two fibres, the top one with a multilinear law through
    (5e-324, 355 MPa): valid input, initial slope 355/5e-324 = ∞, stress at zero strain NaN."""
    s = newmark()
    s["title"] = "a fibre law with an infinite initial slope"
    s["layers"]["steel"] = {
        "h": 100.0,
        "section": {
            "type": "fibres",
            "fibres": [
                {
                    "y": 100.0,
                    "area": 2000.0,
                    "material": {"type": "multilinear", "points": [[5e-324, 355.0]]},
                },
                {"y": -100.0, "area": 2000.0, "material": {"type": "elastic", "E": 210000.0}},
            ],
        },
    }
    s["analysis"] = {"type": "load_control", "steps": 4}
    return s


def peak_spec(analysis: dict) -> dict:
    """Simply supported 4 m beam: IPE200 of EPP steel, 600 × 100 EC2 slab, EPP connection, 1 N
    at mid-span; its peak load is about 159 kN (the slab crushes: the EC2 law unregularised, so
    that the peak is sharp whatever the mesh)."""
    return {
        "title": "EPP composite beam",
        "beam": {"spans": [4000.0]},
        "layers": {
            "steel": {
                "section": {
                    "type": "catalogue",
                    "name": "IPE200",
                    "flange_layers": 2,
                    "web_layers": 6,
                    "material": EPP_STEEL,
                }
            },
            "concrete": {
                "section": {
                    "type": "rectangle",
                    "width": 600.0,
                    "depth": 100.0,
                    "layers": 8,
                    "material": {"type": "concrete_ec2", "fcm": 30.0, "regularisation": "none"},
                }
            },
        },
        "connection": {
            "shear": {"type": "elastic_plastic", "k": 200.0, "du": 300.0},
            "uplift": {"type": "linear", "k": 1e5},
        },
        "supports": [{"x": 0.0, "type": "pin"}, {"x": 4000.0, "type": "roller"}],
        "loads": [{"type": "point", "x": 2000.0, "fy": -1.0}],
        "mesh": {"elements_per_span": 6},
        "analysis": analysis,
    }


PEAK_TARGET = 200e3  # N, well beyond the peak


def cuts_spec() -> dict:
    """Load control to 200 kN in 5 steps: beyond the peak, no increment converges at last."""
    return peak_spec({"type": "load_control", "target": PEAK_TARGET, "steps": 5})


def uzawa_spec(max_updates: int = 1) -> dict:
    """Newmark beam with tension-only studs (k_v = 50) and contact (penalty 1e3, tolerance
    1e-4 mm) under arc length from λ = 1e-4: the increments grow ×2 while Newton is easy, and
    the penetration left after ``max_updates`` Uzawa updates grows with them."""
    s = newmark()
    s["title"] = "contact with one Uzawa update"
    s["connection"]["uplift"] = {"type": "linear", "k": 50.0}
    s["contact"] = {"penalty": 1e3, "tolerance": 1e-4, "max_updates": max_updates}
    s["analysis"] = {
        "type": "arc_length",
        "initial_load_factor": 1e-4,
        "max_steps": 40,
        "target_load_factor": 1.0,
        "newton": {"max_cuts": 2},
    }
    return s


# name: (model, fragments of the current message beyond "step N" with N the failing step)
STOPPED = {
    "singular_tangent": (
        lambda: singular_spec("linear"),
        ["the tangent stiffness is singular", "after halving the increment down to"],
    ),
    "singular_bubble": (
        lambda: singular_spec("default"),
        ["element 3 failed", "bubble", "after halving the increment down to"],
    ),
    "cuts_exhausted": (
        cuts_spec,
        [
            "did not converge in 25 iterations",
            "after halving the increment down to 9.766e-4 of its nominal size",
        ],
    ),
    "uzawa": (
        uzawa_spec,
        [
            "the penetration",
            "still exceeds the tolerance 1.0e-4 mm after 1 Uzawa updates",
            "raise contact.penalty or contact.max_updates",
        ],
    ),
}

_RUNS: dict[str, slipbeam.Results] = {}


def run(name: str) -> slipbeam.Results:
    """The Python run of a stopped case (once per session)."""
    if name not in _RUNS:
        _RUNS[name] = slipbeam.Model.from_dict(STOPPED[name][0]()).run()
    return _RUNS[name]


def failing_step(r: slipbeam.Results) -> str:
    """`step N`, N the step that failed: the index it would have had after the last converged
    step (steps count from 0 everywhere, messages too)."""
    return f"step {r.n_steps}"


@pytest.mark.parametrize("name", STOPPED)
def test_the_run_stops_with_the_reason_and_keeps_the_converged_steps(name):
    r = run(name)
    assert not r.completed and not r.interrupted
    assert r.stopped is not None and r.ended == f"stopped: {r.stopped}"
    assert re.match(rf"{failing_step(r)}\b", r.stopped), r.stopped
    for fragment in STOPPED[name][1]:
        assert fragment in r.stopped, r.stopped
    assert r.n_steps > 0
    assert np.all(np.diff(r.load_factor) > 0)  # the converged path, rising to the failure
    assert np.all(np.isfinite(r.node_values("v_a"))) and np.all(np.isfinite(r.point_values("N_a")))
    with pytest.raises(slipbeam.ConvergenceError):
        r.raise_if_stopped()


def test_singular_tangent_comes_after_yield_of_the_steel():
    """The last converged pull lies between the steel's squash load N_y = 1.42e6 N (the rest is
    carried by the connectors) and N_y + the whole connection's strength (1.92e6 N)."""
    for name in ("singular_tangent", "singular_bubble"):
        r = run(name)
        pull = 1.5e6 * r.load_factor[-1]
        assert 1.42e6 < pull < 1.92e6, (name, pull)


def test_cuts_exhausted_stops_at_the_peak_load():
    """The last converged load is below the failing one and equals the peak found under
    displacement control (which passes it); the failing load factor is in the message."""
    r = run("cuts_exhausted")
    failing = float(re.search(r"\(load factor ([0-9.e+-]+)\)", r.stopped or "").group(1))
    assert r.load_factor[-1] < failing < PEAK_TARGET
    # beyond the peak the load the beam cannot carry is the out-of-balance force: at the load
    assert "largest residual at v of the concrete layer at x = 2000 mm" in r.stopped
    assert "largest correction at v of the" in r.stopped
    passing = slipbeam.Model.from_dict(
        peak_spec(
            {
                "type": "displacement_control",
                "control": {"x": 2000.0, "dof": "v"},
                "target": -100.0,
                "steps": 40,
            }
        )
    ).run()
    assert passing.completed
    peak = float(passing.load_factor.max())
    assert passing.load_factor[-1] < 0.99 * peak  # it did pass a peak
    assert r.load_factor[-1] == pytest.approx(peak, rel=1e-2)


def test_uzawa_failure_is_the_update_limit():
    """The same model with the default 25 updates reaches its target."""
    r = run("uzawa")
    assert r.load_factor[-1] < 1.0 and r.uzawa.max() == 1
    full = slipbeam.Model.from_dict(uzawa_spec(max_updates=25)).run()
    assert full.completed and full.uzawa.max() > 1


# ------------------------------------------------------------------------------ the command line


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "slipbeam", *args], capture_output=True, text=True, cwd=ROOT, check=False
    )


def one_error_line(p: subprocess.CompletedProcess) -> str:
    """The single `error:` line of stderr, followed by a `hint:` line; no traceback or panic."""
    assert "Traceback" not in p.stderr and "panicked" not in p.stderr, p.stderr
    lines = p.stderr.splitlines()
    errors = [i for i, line in enumerate(lines) if line.startswith("error: ")]
    assert len(errors) == 1, p.stderr
    assert lines[errors[0] + 1 :] and lines[errors[0] + 1].startswith("hint: "), p.stderr
    return lines[errors[0]]


def read_csv(path: Path) -> list[dict[str, str]]:
    with path.open(newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("name", STOPPED)
def test_the_cli_exits_1_and_writes_the_converged_steps(name, tmp_path):
    spec = STOPPED[name][0]()
    r = run(name)
    path = tmp_path / "model.json"
    path.write_text(json.dumps(spec))
    out = tmp_path / "out"
    p = cli("run", str(path), "-o", str(out), "--format", "both")
    assert p.returncode == 1, p.stderr
    assert one_error_line(p) == f"error: the analysis stopped early: {r.stopped}"
    assert p.stderr.splitlines()[-1].startswith(f"hint: {r.n_steps} converged steps are kept")

    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is False
    assert summary["stopped"] == r.stopped and summary["steps"] == r.n_steps
    assert r.stopped in (out / "summary.txt").read_text()
    document = json.loads((out / "results.json").read_text())
    assert document["summary"]["completed"] is False and document["run"]["stopped"] == r.stopped
    assert document["tables"]["steps"]["shape"] == [r.n_steps]
    # the converged part reads back from the tables as it was
    loaded = slipbeam.Results.load(out)
    assert loaded.stopped == r.stopped and loaded.n_steps == r.n_steps
    assert np.array_equal(loaded.history("v_a"), r.history("v_a"))

    steps = read_csv(out / "steps.csv")
    assert [int(row["step"]) for row in steps] == list(range(r.n_steps))
    assert [float(row["load_factor"]) for row in steps] == pytest.approx(r.load_factor.tolist())
    n_nodes, n_points = len(r.x), len(r.point_x)
    per_step = {
        "nodes": n_nodes,
        "points": n_points,
        "reactions": len(r.restraints),
        "connectors": n_points,  # smeared: one connector per integration point
    }
    if spec["layers"]["steel"]["section"]["type"] != "elastic":
        per_step["fibers"] = n_points * len(r.fiber_layout("steel")["y"]) + n_points * len(
            r.fiber_layout("concrete")["y"]
        )
    if "contact" in spec and r.n_steps > 0:
        per_step["contact"] = len(r.contact_values("x", 0))
    for table, count in per_step.items():
        rows = read_csv(out / f"{table}.csv")
        assert len(rows) == count * r.n_steps, table
    if r.n_steps:
        last = [row for row in read_csv(out / "nodes.csv") if int(row["step"]) == r.n_steps - 1]
        assert [float(row["v_a"]) for row in last] == pytest.approx(r.node_values("v_a").tolist())


# ------------------------------------------------------- what the messages should say, not yet


def test_singular_tangent_names_the_dof_without_stiffness():
    """Nothing resists u of the steel layer at the loaded tip x = 5000 mm: a good message says
    so (as the structural case does: 'no stiffness against u of the steel layer at x = … mm')."""
    message = run("singular_tangent").stopped or ""
    assert "steel" in message and "x = 5000" in message, message


def test_bubble_failure_is_in_words_and_names_the_layer():
    message = run("singular_bubble").stopped or ""
    assert "element 3" in message  # counted from 0, as in the results
    assert re.search(r"\b[A-Z][a-z]+[A-Z]\w*", message) is None, message  # no CamelCase identifier
    assert "steel" in message, message


def test_a_law_that_would_give_nan_is_refused_before_solving():
    """The one input found to give NaN stresses (a multilinear law through (5e-324, 355 MPa),
    infinite initial slope) is now refused by validation; where a NaN still arises, the message
    names the fibre, its height, its law and its position (tested in the core:
    crates/slipbeam-core/tests/non_finite_location.rs)."""
    with pytest.raises(slipbeam.ModelError) as info:
        slipbeam.Model.from_dict(nan_spec()).check()
    assert "layers.steel.section.fibres[0].material.points[0]: the initial slope" in str(info.value)
