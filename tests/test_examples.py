"""Every example runs and shows what its header says (closed-form values stated there)."""

import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam import _examples


def test_every_example_runs():
    files = sorted(f for f in EXAMPLES.glob("*.toml") if not f.name.startswith("sweep_"))
    assert len(files) >= 2
    for f in files:
        assert slipbeam.run(f).completed, f


def test_newmark_example():
    """Newmark (1951): w(L/2) = 4.129711 mm, |s(0)| = 0.4873976 mm (theory.md §8.4)."""
    r = slipbeam.run(EXAMPLES / "newmark.toml")
    assert r.deflection(2500.0) == pytest.approx(4.129711, rel=1e-4)
    assert r.node_values("slip")[0] == pytest.approx(-0.4873976, rel=2e-3)


def test_two_span_example():
    """Closed form (analytical::two_span): R_end = 38 023.77 N, R_mid = 123 952.47 N,
    w(2500) = 1.1433091 mm, s(0) = −0.1777850 mm."""
    r = slipbeam.run(EXAMPLES / "two_span.toml")
    rv = {q["x"]: q["value"] for q in r.reactions() if q["dof"] == "v"}
    assert rv[0.0] == pytest.approx(38023.767, rel=1e-3)
    assert rv[5000.0] == pytest.approx(123952.465, rel=1e-3)
    assert rv[10000.0] == pytest.approx(38023.767, rel=1e-3)
    assert r.deflection(2500.0) == pytest.approx(1.1433091, rel=1e-3)
    assert r.node_values("slip")[0] == pytest.approx(-0.1777850, rel=5e-3)


def test_readme_python_examples_run(monkeypatch, tmp_path):
    """Both Python examples of the README execute as written, in a folder where
    ``slipbeam examples examples`` was run; the builder example writes its figure, and its beam
    carries the load statics require (sum of the reactions = λ)."""
    readme = (EXAMPLES.parents[2] / "README.md").read_text(encoding="utf-8")
    _examples.copy_to(tmp_path / "examples")
    blocks = [part.split("```", 1)[0] for part in readme.split("```python\n")[1:]]
    assert len(blocks) == 2
    spaces = []
    for code in blocks:
        namespace: dict = {}
        monkeypatch.chdir(tmp_path)
        exec(compile(code, "README.md", "exec"), namespace)
        spaces.append(namespace)
    r = spaces[0]["results"]
    assert r.completed
    assert abs(r.total_load()[-1] - r.load_factor[-1]) <= 1e-6 * r.load_factor[-1]
    assert (tmp_path / "pi4.png").stat().st_size > 0


def test_every_example_file_validates_against_the_json_schema():
    """Each example model file, as written (not normalised), is valid by schema/model.schema.json
    (an independent JSON Schema validator, not the program's own reader)."""
    import json

    import jsonschema

    tomllib = pytest.importorskip("tomllib")  # Python ≥ 3.11 (tomli is the same API on 3.10)

    schema = json.loads((EXAMPLES.parents[2] / "schema" / "model.schema.json").read_text(encoding="utf-8"))
    validator = jsonschema.validators.validator_for(schema)(schema)
    files = sorted(f for f in EXAMPLES.glob("*.toml") if not f.name.startswith("sweep_"))
    assert len(files) >= 4
    for f in files:
        doc = tomllib.loads(f.read_text(encoding="utf-8"))
        errors = [f"{list(e.path)}: {e.message}" for e in validator.iter_errors(doc)]
        assert not errors, f"{f.name}: {errors}"
    # and a file the program refuses is refused by the schema too
    bad = tomllib.loads((EXAMPLES / "newmark.toml").read_text(encoding="utf-8"))
    bad["beam"]["spans"] = "5000"
    assert not validator.is_valid(bad)


def test_unshored_example():
    """Stage 1: the bare IPE400 under q = 2.65 N/mm deflects 5 q L⁴/(384 EI_a) (I = 2.313e8 mm⁴;
    the fibre section's I is the catalogue's within 0.1 %), with no connector force; stage 2 ends
    at the target; the reactions carry q L plus the point load (statics)."""
    r = slipbeam.run(EXAMPLES / "unshored.toml")
    end = r.stage_end(0)
    assert r.value_at("v_a", 2500.0, end) == pytest.approx(
        -5 * 2.65 * 5000**4 / (384 * 210000 * 2.313e8), rel=2e-3
    )
    assert abs(r.connector_values("shear", end)).max() == 0.0
    assert r.total_load()[-1] == pytest.approx(2.65 * 5000 + r.load_factor[-1], rel=1e-6)
    assert r.value_at("v_b", 2500.0) == pytest.approx(-50.0, rel=1e-9)


def test_unshored_50_years_example(tmp_path):
    """The times are the stages' (age 0, 28 days, then 28 + τ_k with τ_k = 0.1 (D/0.1)^((k−1)/29),
    D = 18 262.5 days); stage 1 ends at the bare steel's 5 q L⁴/(384 EI_a) and the 28 days of
    hardening, with no slab joined, change nothing; under the sustained load the deflection grows
    at every step; steps.csv and the tables read back carry the times."""
    import csv
    import json
    import subprocess
    import sys

    import numpy as np

    model = EXAMPLES / "unshored_50_years.toml"
    r = slipbeam.run(model)
    assert r.completed and r.timed
    names = [s["name"] for s in r.stages]
    assert names == [
        "steel and wet concrete",
        "hardening",
        "composite: finishes and quasi-permanent load",
        "50 years",
    ]
    d, n = 18262.5, 30
    tau = [0.1 * (d / 0.1) ** ((k - 1) / (n - 1)) for k in range(1, n + 1)]
    assert np.allclose(r.time, [0.0, 28.0, 28.0, 28.0, 28.0, 28.0, *(28.0 + t for t in tau)], rtol=1e-12)
    w = np.array([r.value_at("v_b", 2500.0, s) for s in range(r.n_steps)])
    assert w[0] == pytest.approx(-5 * 2.65 * 5000**4 / (384 * 210000 * 2.313e8), rel=2e-3)
    assert w[1] == pytest.approx(w[0], rel=1e-12)
    sustained = w[r.stage == 3]
    assert (np.diff(sustained) < 0).all()
    out = tmp_path / "out"
    p = subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", "run", str(model), "-o", str(out), "-q", "--format", "both"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader((out / "steps.csv").open()))
    assert float(rows[-1]["time"]) == pytest.approx(28.0 + d, rel=1e-12)
    doc = json.loads((out / "results.json").read_text())
    assert doc["units"]["time"] == "days"
    assert np.array_equal(slipbeam.Results.load(out).time, r.time)


def test_the_examples_are_plain_files_of_the_package():
    """No links (a copied link breaks); every file the package lists is one a copy writes."""
    assert not [f.name for f in EXAMPLES.iterdir() if f.is_symlink()]
    # (the wheel's own copy is checked by .ci/wheel: the files in it, no links)
    assert {"newmark.toml", "pi4.toml", "ctb1.toml", "sweep_pi4.toml"} <= set(_examples.names())
    with pytest.raises(FileNotFoundError, match=r"no example 'nope\.toml'; the examples are ctb1\.toml"):
        _examples.text("nope.toml")
