"""Construction stages from Python and the command line: the builder writes the model file's
``stages``, the results say which step belongs to which stage, and the outputs carry it.

References: the bare steel under the wet concrete by hand (5 q L⁴/(384 EI) at mid-span, for an
elastic steel section), the statics of the reactions (q L and the stage's load), and the model
file of ``examples/unshored.toml`` for the builder (the same spec, key for key). The mechanics
against closed forms are in ``crates/slipbeam-core/tests/construction_stages.rs``.
"""

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam.builder import Beam, BuilderTypeError, elastic_section, linear, zone

ROOT = Path(__file__).resolve().parent.parent
EI = 210000.0 * 2.313e8
Q = 6.0  # wet concrete [N/mm]
P = 100e3  # live load [N]


def unshored_beam() -> Beam:
    """The Newmark beam (elastic) built unshored, with a prop at mid-span for the third stage."""
    beam = Beam.simply_supported(5000.0, title="unshored Newmark beam")
    beam.support(2500.0, type="roller", name="prop")
    beam.steel(elastic_section(E=210000.0, A=8446.0, I=2.313e8), h=200.0)
    beam.slab(elastic_section(E=30000.0, A=80000.0, I=800 * 100**3 / 12), h=50.0)
    beam.connect(linear(100.0), linear(1e6))
    with beam.stage("wet concrete, propped"):
        beam.uniform_load(-Q)
    with beam.stage("slab joined", activate=["slab", "connection"]):
        pass
    with beam.stage("prop removed", remove=["prop"]):
        beam.load_control(steps=2)
    with beam.stage("live load"):
        beam.point_load(1250.0, fy=-P)
    return beam


def test_the_builder_writes_stages_and_the_results_tell_them_apart():
    beam = unshored_beam()
    assert repr(beam) == "Beam(spans=[5000.0], supports=3, loads=2, stages=4)"
    spec = beam.to_dict()
    assert spec["stages"][2] == {
        "name": "prop removed",
        "remove": ["prop"],
        "analysis": {"type": "load_control", "steps": 2},
    }
    r = beam.run()
    assert r.completed and r.staged
    assert [s["name"] for s in r.stages] == [
        "wet concrete, propped",
        "slab joined",
        "prop removed",
        "live load",
    ]
    assert [s["steps"] for s in r.stages] == [1, 1, 2, 1]
    assert r.stage.tolist() == [0, 1, 2, 2, 3]
    assert list(r.stage_steps("prop removed")) == [2, 3] and r.stage_end(-1) == 4
    # the propped steel: a two-span beam, middle reaction 5 q L / 8 (statics of the continuous beam)
    prop = next(q for q in r.reactions(r.stage_end(0)) if q["x"] == 2500.0)
    assert prop["value"] == pytest.approx(5 * Q * 5000.0 / 8, rel=1e-9)
    # removed: no reaction; the others carry q L, then q L + P
    assert all(q["value"] == 0.0 for q in r.reactions(r.stage_end(2)) if q["x"] == 2500.0)
    total = r.total_load()
    assert total[r.stage_end(2)] == pytest.approx(Q * 5000.0, rel=1e-9)
    assert total[-1] == pytest.approx(Q * 5000.0 + P, rel=1e-9)
    # the load-deflection curve is measured under the last stage's point load
    assert r.control_point() == (1250.0, "concrete")
    with pytest.raises(KeyError, match="no stage named 'cast'"):
        r.stage_index("cast")


def test_progress_runs_over_the_whole_staged_run():
    fractions: list[float] = []
    unshored_beam().build().run(progress=lambda step, lam, its, fraction: fractions.append(fraction))
    # four stages: each stage's own progress maps into its quarter of the run
    assert fractions == sorted(fractions) and fractions[0] == pytest.approx(0.25) and fractions[-1] == 1.0
    assert fractions[2] == pytest.approx(0.625)  # half of the third stage's two increments


def test_an_absent_slab_is_a_load_on_the_bare_steel():
    beam = Beam.simply_supported(5000.0)
    beam.steel(elastic_section(E=210000.0, A=8446.0, I=2.313e8), h=200.0)
    beam.slab(elastic_section(E=30000.0, A=80000.0, I=800 * 100**3 / 12), h=50.0)
    beam.connect(linear(100.0), linear(1e6))
    with beam.stage("wet concrete"):
        beam.uniform_load(-Q)  # on the slab, which is not there yet
    with beam.stage("composite", activate=["slab", "connection"]):
        beam.point_load(2500.0, fy=-P)
    r = beam.run()
    end = r.stage_end("wet concrete")
    w = -r.value_at("v_a", 2500.0, end)
    assert w == pytest.approx(5 * Q * 5000.0**4 / (384 * EI), rel=1e-9)
    # drawn on the steel, without slip or gap; nothing in the slab or the connectors
    assert np.allclose(r.node_values("v_b", end), r.node_values("v_a", end), atol=1e-12)
    assert np.all(r.point_values("N_b", end) == 0.0) and np.all(r.connector_values("shear", end) == 0.0)
    assert np.all(r.node_values("slip", end) == pytest.approx(0.0, abs=1e-12))
    d = r.summary_dict()
    assert [s["name"] for s in d["stages"]] == ["wet concrete", "composite"]
    assert d["stages"][0]["max_deflection_mm"] == pytest.approx(w, rel=1e-12)
    text = r.summary()
    assert 'stage 0 "wet concrete": 1 step (steps 0–0), at its end: sum of vertical reactions 30 kN' in text


def test_zones_of_the_connection_join_where_they_are():
    """Connectors post-installed over the right half carry nothing of what came before."""
    beam = unshored_beam()
    spec = beam.to_dict()
    spec["stages"][1]["activate"] = ["slab", zone(0.0, 2500.0)]
    spec["stages"][3]["activate"] = [zone(2500.0, 5000.0)]
    r = slipbeam.Model.from_dict(spec).run()
    assert r.completed
    x = r.connector_values("x", 0)
    before = r.connector_values("shear", r.stage_end(2))
    assert np.all(before[x > 2500.0 + 1e-9] == 0.0) and np.any(before[x < 2500.0] != 0.0)
    after = r.connector_values("shear", -1)
    assert np.any(after[x > 2500.0 + 1e-9] != 0.0)


def test_builder_stage_errors_name_the_argument():
    beam = Beam(5000.0)
    with pytest.raises(
        BuilderTypeError, match=r"stages\[0\]\.activate\[0\]: must be a part name or a zone dict"
    ):
        with beam.stage(activate=[3]):
            pass
    beam = Beam(5000.0)
    with beam.stage("one"):
        with pytest.raises(BuilderTypeError, match="stages do not nest"):
            with beam.stage("two"):
                pass
    with beam.stage("two"):
        with pytest.raises(BuilderTypeError, match=r"stages\[1\]\.loads\[0\]\.fy: must be a number"):
            beam.point_load(1.0, fy="1")


def test_the_unshored_example_from_the_builder_is_the_example_file():
    text = (EXAMPLES / "unshored.toml").read_text(encoding="utf-8")
    example = slipbeam.Model.from_toml(text).to_dict()
    beam = Beam.simply_supported(5000.0, title=example["title"])
    beam.update({k: example[k] for k in ("layers", "connection", "mesh", "element", "contact")})
    with beam.stage("steel and wet concrete"):
        beam.uniform_load(-0.65, layer="steel")
        beam.uniform_load(-2.0, layer="concrete")
    with beam.stage("composite: point load to 50 mm", activate=["slab", "connection"]):
        beam.point_load(2500.0, fy=-1.0, layer="concrete")
        beam.displacement_control(x=2500.0, target=-50.0, steps=100, layer="concrete", dof="v")
    assert beam.build().to_dict() == example


def test_the_command_line_writes_the_stages(tmp_path):
    out = tmp_path / "out"
    model = tmp_path / "staged.toml"
    unshored_beam().save(model)
    p = subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", "run", str(model), "-o", str(out), "-q", "--format", "both"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader((out / "steps.csv").open()))
    # the CSV, results.json and the Parquet tables count from 0, as the Python API does
    assert [int(r["stage"]) for r in rows] == [0, 1, 2, 2, 3]
    doc = json.loads((out / "results.json").read_text())
    assert [s["first_step"] for s in doc["run"]["stages"]] == [0, 1, 2, 4]
    assert slipbeam.Results.load(out).stage.tolist() == [0, 1, 2, 2, 3]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["stages"][2]["name"] == "prop removed"
    assert 'stage 2 "prop removed": 2 steps' in (out / "summary.txt").read_text()
    unshored = slipbeam.run(EXAMPLES / "unshored.toml")
    assert unshored.first_event("steel yields")["stage"] == "composite: point load to 50 mm"
    yields = next(line for line in unshored.summary().splitlines() if line.startswith("steel yields"))
    assert yields.endswith('(stage "composite: point load to 50 mm")')
    p = subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", "check", str(model)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert p.returncode == 0 and "construction stages: 'wet concrete, propped', 'slab joined'" in p.stdout


def test_shrinkage_strains_the_concrete_not_the_rebars():
    """A reinforced slab shrinking on the composite beam: the bars' strain is the total strain at
    their height (they do not shrink), the concrete fibres' is the total minus ε_sh (kinematics of
    the fibre section), so the bars end in compression; no axial load, so N_a + N_b = 0."""
    spec = slipbeam.Model.from_file(EXAMPLES / "unshored.toml").to_dict()
    spec["stages"][1].update(loads=[], analysis={"type": "load_control"})
    spec["stages"].append(
        {
            "name": "shrinkage",
            "imposed": {"slab_strain": -3e-4},
            "analysis": {"type": "load_control", "steps": 4},
        }
    )
    r = slipbeam.Model.from_dict(spec).run()
    assert r.completed
    layout = r.fiber_layout("concrete")
    k = r.nearest_point(2500.0)
    eps_b, kappa_b = r.point_values("eps_b")[k], r.point_values("kappa_b")[k]
    total = eps_b - layout["y"] * kappa_b
    strain, stress = r.fiber_values("concrete", "strain")[k], r.fiber_values("concrete", "stress")[k]
    bars = ~layout["concrete"].astype(bool)
    assert np.allclose(strain[bars], total[bars], rtol=0, atol=1e-15)
    assert np.allclose(strain[~bars], total[~bars] + 3e-4, rtol=0, atol=1e-15)
    assert np.all(stress[bars] < -40.0)  # by hand about E_s × (−2.5e-4) = −50 MPa
    n_a = r.point_values("N_a")[k]
    assert abs(n_a + r.point_values("N_b")[k]) < 1e-6 * abs(n_a)
