"""Command line: run/check/schema, outputs on disk, and every bad input of the corpus gives its
expected message, a non-zero exit and no traceback."""

import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam as slipbeam_module

ROOT = Path(__file__).resolve().parent.parent
BAD = sorted(p for p in (ROOT / "tests" / "bad_inputs").iterdir() if p.suffix in {".toml", ".json"})


def expected_message(path: Path) -> str:
    """The `# expect:` fragment: the first line of the file or, for a file that cannot carry a
    comment (JSON, an empty file), of its sidecar NAME.expect. Read as bytes: some files are not
    UTF-8 on purpose."""
    sidecar = path.with_name(path.name + ".expect")
    first = (sidecar if sidecar.exists() else path).read_bytes().split(b"\n", 1)[0].decode("utf-8")
    assert first.startswith("# expect: "), f"{path.name}: no `# expect:` line"
    return first.removeprefix("# expect: ")


def slipbeam(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", *args], capture_output=True, text=True, cwd=cwd, check=False
    )


def test_run_writes_all_outputs(tmp_path):
    out = tmp_path / "out"
    p = slipbeam("run", "python/slipbeam/examples/newmark.toml", "-o", str(out), "--format", "both")
    assert p.returncode == 0, p.stderr
    assert "max deflection (steel): 4.1297 mm" in p.stdout
    for name in ["nodes.csv", "points.csv", "reactions.csv", "steps.csv", "results.json", "summary.json"]:
        assert (out / name).is_file(), name
    rows = list(csv.DictReader((out / "nodes.csv").open()))
    mid = next(r for r in rows if float(r["x"]) == 2500.0)
    # 5 q L⁴/(384 EI) of the beam in partial interaction: theory.md §8.4 (Newmark)
    assert -float(mid["v_a"]) == pytest.approx(4.129711, rel=1e-3)
    # the same number in the Parquet table, and in the results read back
    import pyarrow.parquet as pq

    from slipbeam.results import Results

    nodes = pq.read_table(out / "tables" / "nodes.parquet").to_pydict()
    mid_node = int(np.argmin(np.abs(Results.load(out).x - 2500.0)))
    v_a = [v for n, v in zip(nodes["node"], nodes["v_a"], strict=True) if n == mid_node]
    assert v_a == [float(mid["v_a"])]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["completed"] is True
    assert summary["end_slips_mm"][0] == pytest.approx(-0.4873976, rel=2e-3)
    # one numbering: the CSV rows carry the Parquet tables' index columns, counted from 0 alike
    for table, keys in [
        ("nodes", ["step", "node"]),
        ("points", ["step", "point"]),
        ("reactions", ["step", "restraint"]),
        ("steps", ["step", "stage"]),
    ]:
        rows = list(csv.DictReader((out / f"{table}.csv").open()))
        parquet = pq.read_table(out / "tables" / f"{table}.parquet").to_pydict()
        for key in keys:
            assert [int(r[key]) for r in rows] == [int(v) for v in parquet[key]], (table, key)
        assert int(rows[0]["step"]) == 0
    # the element columns, which the CSV counted from 1 before: those of the results
    r = Results.load(out)
    points = list(csv.DictReader((out / "points.csv").open()))
    last = [p for p in points if int(p["step"]) == r.n_steps - 1]
    assert [int(p["element"]) for p in last] == r.point_element.astype(int).tolist()
    assert [int(p["point"]) for p in last] == list(range(len(r.point_x)))
    connectors = list(csv.DictReader((out / "connectors.csv").open()))
    elements = [int(c["element"]) for c in connectors if int(c["step"]) == r.n_steps - 1]
    assert elements == r.coordinates("connectors")["element"].astype(int).tolist() and min(elements) == 0
    leftovers = [p.name for p in tmp_path.iterdir() if p.name.startswith(".")]
    assert leftovers == []


def test_rerun_with_force_replaces_the_previous_output(tmp_path):
    out = tmp_path / "out"
    assert (
        slipbeam(
            "run", "python/slipbeam/examples/newmark.toml", "-o", str(out), "-q", "--format", "csv"
        ).returncode
        == 0
    )
    assert (out / "nodes.csv").exists() and not (out / "tables").exists()
    p = slipbeam("run", "python/slipbeam/examples/newmark.toml", "-o", str(out), "-q", "--force")
    assert p.returncode == 0, p.stderr
    assert (out / "tables" / "nodes.parquet").exists() and not (out / "nodes.csv").exists()


def test_check_and_schema():
    p = slipbeam("check", "python/slipbeam/examples/newmark.toml")
    assert p.returncode == 0 and "valid; 17 nodes, 16 elements" in p.stdout
    p = slipbeam("schema")
    assert p.returncode == 0 and json.loads(p.stdout)["title"] == "ModelSpec"


def test_help_has_examples():
    p = slipbeam("--help")
    assert p.returncode == 0 and "slipbeam run examples/newmark.toml" in p.stdout


def test_stopped_run_exits_1_and_keeps_output(tmp_path):
    model = tmp_path / "m.toml"
    text = (EXAMPLES / "newmark.toml").read_text()
    newton = (
        "newton = { max_iterations = 1, tolerance = 1e-300, displacement_tolerance = 1e-300, max_cuts = 1 }"
    )
    model.write_text(text + f'\n[analysis]\ntype = "load_control"\nsteps = 2\n{newton}\n')
    p = slipbeam("run", str(model), "-o", str(tmp_path / "out"))
    assert p.returncode == 1
    assert "error: the analysis stopped early" in p.stderr and "Traceback" not in p.stderr
    assert json.loads((tmp_path / "out" / "summary.json").read_text())["completed"] is False


def test_unwritable_output_is_a_clean_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    p = slipbeam("run", "python/slipbeam/examples/newmark.toml", "-o", str(blocker / "sub"))
    assert p.returncode == 4 and "error: cannot create" in p.stderr and "Traceback" not in p.stderr


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_input_is_reported(path):
    expect = expected_message(path)
    p = slipbeam("check", str(path))
    assert p.returncode == 3, p.stderr
    assert expect in p.stderr
    assert "Traceback" not in p.stderr and "panicked" not in p.stderr
    assert p.stderr.splitlines()[-1].startswith("hint: ")


def test_bad_input_corpus_is_large_enough():
    assert len(BAD) >= 110


def test_a_missing_file_is_a_file_error_named_once(tmp_path):
    missing = tmp_path / "missing.toml"
    p = slipbeam("check", str(missing))
    assert p.returncode == 4, p.stderr
    first = p.stderr.splitlines()[0]
    assert first.startswith(f"error: cannot read {missing}")
    assert first.count(str(missing)) == 1
    assert "Traceback" not in p.stderr


def test_examples_copies_the_installed_models_and_they_run(tmp_path):
    """``slipbeam examples DIR`` writes every example as a plain file, the copy runs (Newmark's
    closed form 4.129711 mm at mid-span, theory.md §8.4), and a second copy into the same
    folder is refused unless --force; a folder with a file of the user's is never replaced."""
    p = slipbeam("examples", "ex", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "7 example models written to ex:" in p.stdout and "  newmark.toml" in p.stdout
    names = sorted(f.name for f in (tmp_path / "ex").glob("*.toml"))
    assert names == sorted(f.name for f in EXAMPLES.glob("*.toml"))
    assert not [f for f in (tmp_path / "ex").iterdir() if f.is_symlink()]
    assert (tmp_path / "ex" / "pi4.toml").read_text() == (EXAMPLES / "pi4.toml").read_text()
    assert slipbeam("run", "ex/newmark.toml", "-o", "out", "-q", cwd=tmp_path).returncode == 0
    r = slipbeam_module.Results.load(tmp_path / "out")
    assert r.deflection(2500.0) == pytest.approx(4.129711, rel=1e-4)
    again = slipbeam("examples", "ex", cwd=tmp_path)
    assert again.returncode == 4 and "previous slipbeam examples output: add --force" in again.stderr
    assert slipbeam("examples", "ex", "--force", cwd=tmp_path).returncode == 0
    (tmp_path / "ex" / "mine.toml").write_text("# the user's\n")
    refused = slipbeam("examples", "ex", "--force", cwd=tmp_path)
    assert refused.returncode == 4 and "other files were added (mine.toml)" in refused.stderr
    assert (tmp_path / "ex" / "mine.toml").exists()
    # an output of another kind is never replaced, not even with --force
    assert slipbeam("run", "ex/newmark.toml", "-o", "run", "-q", cwd=tmp_path).returncode == 0
    other = slipbeam("examples", "run", "--force", cwd=tmp_path)
    assert other.returncode == 4 and "slipbeam run output, not one of examples" in other.stderr
    assert (tmp_path / "run" / "results.json").exists()
    (tmp_path / "file").write_text("x")
    p = slipbeam("examples", "file", cwd=tmp_path)
    assert p.returncode == 4 and "error: " in p.stderr and "Traceback" not in p.stderr
