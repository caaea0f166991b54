"""Issue: ``Model.to_opensees()`` writes the equivalent OpenSeesPy script (two beam lines, stud
elements, the same fibres; python/slipbeam/opensees.py, docs/opensees.md). The script of the
PI4-size model of ``bench/opensees_pi4.py``, run in its own interpreter, reproduces slipbeam's
path: within 0.5 % with co-rotational kinematics (the codes' frames differ by a second-order
term), to round-off with small displacements; models outside the mapped subset are refused
naming their field. The runs need OpenSeesPy: the test
extras install it on Linux with Python 3.11, where its absence fails the tests; elsewhere they
are skipped, and the run's last lines list every skip (conftest.require_openseespy)."""

from __future__ import annotations

import copy
import csv
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import EXAMPLES, opensees_bench, require_openseespy

import slipbeam
from slipbeam.opensees import NotEquivalentError, to_opensees

ROOT = Path(__file__).resolve().parent.parent


def bench() -> Any:
    """``bench/opensees_pi4.py`` as a module (its PI4-size model)."""
    return opensees_bench()


@pytest.fixture(scope="module")
def openseespy() -> None:
    require_openseespy()


def run_script(model: slipbeam.Model, folder: Path) -> dict[str, np.ndarray]:
    """Writes the model's script, runs it in a new interpreter; its CSV columns by name."""
    script, out = folder / "equivalent.py", folder / "steps.csv"
    model.to_opensees(script)
    done = subprocess.run(
        [sys.executable, str(script), str(out)], capture_output=True, text=True, timeout=300, cwd=folder
    )
    assert done.returncode == 0, done.stderr[-2000:]
    with out.open() as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


def slipbeam_path(model: slipbeam.Model, x: float, field: str = "v_b") -> tuple[np.ndarray, np.ndarray]:
    """(load factor, nodal ``field`` at ``x``) of every step of slipbeam's own run, without cuts."""
    r = model.run()
    assert r.completed and not r.cuts.any(), r.stopped
    k = int(np.argmin(np.abs(r.x - x)))
    v = np.array([r.node_values(field, step=s)[k] for s in range(r.n_steps)])
    return np.asarray(r.load_factor), v


def largest_difference(model: slipbeam.Model, folder: Path, x: float, column: str) -> float:
    """Largest |λ_OpenSees − λ_slipbeam| / max |λ| over the path, checked at equal displacements."""
    lam, v = slipbeam_path(model, x)
    os_ = run_script(model, folder)
    assert len(os_[column]) == len(v)
    np.testing.assert_allclose(os_[column], v, rtol=0, atol=1e-9 * np.max(np.abs(v)))
    return float(np.max(np.abs(os_["load_factor"] - lam)) / np.max(np.abs(lam)))


# ---------------------------------------------------------------------------------------------
# (a) the PI4-size model of the bench
# ---------------------------------------------------------------------------------------------
def test_pi4_script_reproduces_slipbeam_corotational(openseespy: None, tmp_path: Path) -> None:
    b = bench()
    model = slipbeam.Model.from_dict(b.slipbeam_spec(24))
    lam, v = slipbeam_path(model, b.L / 2)
    os_ = run_script(model, tmp_path)
    np.testing.assert_allclose(os_["v_b(x=2500)"], v, rtol=0, atol=1e-9 * 50)
    rel = np.abs(os_["load_factor"] - lam) / np.abs(lam)
    # measured 1.25e-3 (at 12.5 mm): the bench's equivalence, the slab's geometric term
    assert rel.max() <= 5e-3


def test_pi4_script_reproduces_slipbeam_small_displacements(openseespy: None, tmp_path: Path) -> None:
    b = bench()
    model = slipbeam.Model.from_dict(b.slipbeam_spec(24, kinematics="linear"))
    # measured 6.4e-11: the same equations term by term (the stud's hinge is the only extra term)
    assert largest_difference(model, tmp_path, b.L / 2, "v_b(x=2500)") <= 1e-8


def mapped_everything() -> dict[str, Any]:
    """The PI4-size model with every mapped feature that the bench's lacks: an I-section with its
    own web law, an asymmetric slab (rebars at the top only: the fibres about the reference axis,
    not their centroid), hardening shear and tension-plastic uplift laws, 2 studs per row at a
    uniform spacing, constant loads (a uniform load on the steel, which pulls the studs, and a
    moment), Gauss–Legendre points, small displacements."""
    b = bench()
    spec = copy.deepcopy(b.slipbeam_spec(24, kinematics="linear", target=-30.0, steps=30))
    steel = {"type": "steel_bilinear", "E": 210000.0, "fy": 240.0, "Eh": 1050.0}
    spec["layers"]["steel"]["section"] = {
        "type": "i_section", "h": 400.0, "b": 180.0, "tw": 8.6, "tf": 13.5, "r": 21.0,
        "material": steel, "web_material": {**steel, "fy": 300.0},
    }  # fmt: skip
    spec["layers"]["concrete"]["section"]["rebars"] = spec["layers"]["concrete"]["section"]["rebars"][:1]
    spec["connection"] = {
        "shear": {"type": "hardening", "k": 50.0e3, "du": 40.0e3, "kh": 1.0e3},
        "uplift": {"type": "tension_plastic", "k": 25.0e3, "vu": 2.0e3},
        "studs": {"per_row": 2, "spacing": b.L / 12, "first": b.L / 24, "placement": "discrete"},
    }
    spec["loads"] += [
        {"type": "uniform", "qy": -20.0, "layer": "steel", "constant": True},  # pulls the studs
        {"type": "point", "x": 1250.0, "layer": "steel", "m": 2.0e6, "constant": True},
    ]
    spec["element"]["integration"] = {"rule": "gauss_legendre", "points": 4}
    return spec


def test_every_mapped_feature_reproduces_slipbeam(openseespy: None, tmp_path: Path) -> None:
    model = slipbeam.Model.from_dict(mapped_everything())
    r = model.run()
    assert r.load_factor[0] == 0.0  # the constant loads' step
    events = " ".join(e["what"] for e in r.events)
    for what in ("steel yields", "connectors yield in shear", "connectors yield in uplift"):
        assert what in events  # every plastic branch is used
    assert largest_difference(model, tmp_path, 2500.0, "v_b(x=2500)") <= 1e-8


@pytest.mark.parametrize("ribs", ["parallel", "transverse"])
def test_a_deck_slab_reproduces_slipbeam(openseespy: None, tmp_path: Path, ribs: str) -> None:
    # the slab as a profiled-deck section: topping layers, rib layers (parallel ribs), rebars in
    # slipbeam's fibre order (opensees.fibre_materials)
    spec = mapped_everything()
    concrete = spec["layers"]["concrete"]["section"]
    h = concrete["depth"]
    spec["layers"]["concrete"]["section"] = {
        "type": "deck_slab", "width": concrete["width"], "depth": h, "rib_depth": 0.4 * h,
        "ribs": ribs, "rib_width": 150.0, "rib_pitch": 300.0, "layers": 12, "rib_layers": 6,
        "material": concrete["material"], "rebars": [{**concrete["rebars"][0], "from_top": 0.2 * h}],
    }  # fmt: skip
    model = slipbeam.Model.from_dict(spec)
    assert largest_difference(model, tmp_path, 2500.0, "v_b(x=2500)") <= 1e-8


def test_two_span_uniform_load_under_load_control(openseespy: None, tmp_path: Path) -> None:
    # uniform load as consistent nodal loads, three supports, load control in 4 steps
    model = discrete_variant("two_span.toml", {"type": "load_control", "steps": 4})
    r = model.run()
    os_ = run_script(model, tmp_path)
    np.testing.assert_allclose(os_["load_factor"], r.load_factor, rtol=1e-12)
    # under load control the script records the deflection under the largest vertical load
    (column,) = [c for c in os_ if c not in ("step", "load_factor")]
    field, x = column.removesuffix(")").split("(x=")
    k = int(np.argmin(np.abs(r.x - float(x))))
    deflection = [r.node_values(field, step=s)[k] for s in range(r.n_steps)]
    np.testing.assert_allclose(os_[column], deflection, rtol=1e-8)  # measured 3e-13


# ---------------------------------------------------------------------------------------------
# (b) valid scripts, and the clear refusal of what has no equivalent
# ---------------------------------------------------------------------------------------------
def discrete_variant(name: str, analysis: dict[str, Any] | None = None) -> slipbeam.Model:
    """An example with elastic layers (16 elements per 5 m span), made mappable: the paper's
    element, and the connection per unit length as a stud row at every node, each with the
    law × the element length e."""
    spec = slipbeam.Model.from_file(EXAMPLES / name).spec
    e = 5000.0 / 16
    spec["element"] = {"axial": "linear"}
    for key in ("shear", "uplift"):
        spec["connection"][key]["k"] *= e
    spec["connection"]["studs"] = {"spacing": e, "first": e, "placement": "discrete"}
    if analysis is not None:
        spec["analysis"] = analysis
    return slipbeam.Model.from_dict(spec)


@pytest.mark.parametrize("name", ["newmark.toml", "two_span.toml"])
def test_script_is_valid_python(name: str) -> None:
    text = discrete_variant(name).to_opensees()
    compile(text, f"{name}.py", "exec")
    assert 'ops.element("dispBeamColumn"' in text and 'ops.element("forceBeamColumn"' in text
    assert 'ops.geomTransf("Linear", 1)' in text  # all elastic: "auto" is the linear theory


#: Every example model as it stands is outside the mapped subset, each for these fields (among others).
REFUSED = {
    "newmark.toml": ["connection.studs", "element.axial"],
    "two_span.toml": ["connection.studs", "element.axial"],
    "pi4.toml": ["contact", "connection.studs.placement", "layers.concrete.section.material.type"],
    "ctb1.toml": ["contact", "connection.studs.placement", "layers.concrete.section.material.type"],
    "unshored.toml": ["stages", "contact", "element.axial"],
    "unshored_50_years.toml": ["stages", "layers.concrete.time"],
}


@pytest.mark.parametrize("name", sorted(REFUSED))
def test_examples_outside_the_subset_are_refused_naming_the_field(name: str) -> None:
    model = slipbeam.Model.from_file(EXAMPLES / name)
    with pytest.raises(ValueError, match="no faithful OpenSees equivalent") as err:
        model.to_opensees()
    assert isinstance(err.value, NotEquivalentError)
    fields = [path for path, _ in err.value.issues]
    for f in REFUSED[name]:
        assert f in fields, (f, err.value.issues)
        assert f"{f}: " in str(err.value)


def pi4_with(change: str) -> dict[str, Any]:
    spec = copy.deepcopy(bench().slipbeam_spec(24))
    if change == "quadratic":
        spec["element"]["axial"] = "quadratic"
    elif change == "off node":
        spec["connection"]["studs"]["positions"][0] += 100.0
    elif change == "grade":
        spec["layers"]["steel"]["section"]["material"] = {
            "type": "steel_bilinear",
            "E": 210000.0,
            "grade": "S355",
        }
    elif change == "ollgaard":
        spec["connection"]["shear"] = {"type": "ollgaard", "du": 102.0e3}
    elif change == "arc length":
        spec["analysis"] = {"type": "arc_length", "max_steps": 10}
    elif change == "coupled":
        spec["connection"]["model"] = "coupled"
        spec["connection"]["uplift"] = {"type": "tension_plastic", "k": 50.0e3, "vu": 127.6e3}
    return spec


@pytest.mark.parametrize(
    ("change", "field", "why"),
    [
        ("quadratic", "element.axial", "bubbles"),
        ("off node", "connection.studs.positions", "not at a node"),
        ("grade", "layers.steel.section.material.grade", "give its fy"),
        ("ollgaard", "connection.shear.type", "ollgaard has no OpenSees material"),
        ("arc length", "analysis.type", "arc_length is not mapped"),
        ("coupled", "connection.model", "interaction"),
    ],
)
def test_one_unmapped_field_is_named(change: str, field: str, why: str) -> None:
    with pytest.raises(NotEquivalentError) as err:
        to_opensees(slipbeam.Model.from_dict(pi4_with(change)))
    assert [path for path, _ in err.value.issues] == [field]
    assert why in str(err.value)


def test_written_whole_through_a_temporary_file(tmp_path: Path) -> None:
    model = slipbeam.Model.from_dict(bench().slipbeam_spec(24))
    target = tmp_path / "pi4_opensees.py"
    target.write_text("old")
    text = model.to_opensees(target)
    assert target.read_text() == text
    assert os.listdir(tmp_path) == ["pi4_opensees.py"]
    with pytest.raises(NotEquivalentError):
        slipbeam.Model.from_dict(pi4_with("quadratic")).to_opensees(tmp_path / "refused.py")
    assert os.listdir(tmp_path) == ["pi4_opensees.py"]
