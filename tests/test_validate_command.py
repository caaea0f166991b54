"""The validation's studies (``studies/*.toml``: the paper's examples, the Chapman deep-dive, mesh
objectivity, stud fracture) end to end: run and written as a report with its figures and
numbers, in a folder outside the repository, so the study files and the models they name come
from the package (importlib.resources), as from a wheel. ``slipbeam validate`` in full adds the
suite of five test programmes to these; the suite and the command's ``--quick`` are tested in
``tests/test_validation_suite.py`` (the full run is not repeated in CI: its time is in the
report)."""

import json
import os
import subprocess
import sys
from pathlib import Path

import slipbeam


def test_validate_writes_the_report(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(Path(slipbeam.__file__).resolve().parents[1])}
    script = (
        "from slipbeam import __version__; from slipbeam.validation import report, sections; "
        "report.write(sections(), 'report', __version__)"
    )
    out = subprocess.run(
        [sys.executable, "-c", script],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
        env=env,
    )
    report = tmp_path / "report"
    assert out.returncode == 0, out.stderr
    text = (report / "validation.md").read_text()
    figures = sorted(p.name for p in (report / "validation").glob("*.png"))
    assert len(figures) >= 9
    for name in figures:
        assert f"](validation/{name})" in text
        assert (report / "validation" / name).stat().st_size > 10_000
    assert "reconstructed" in text
    chapman = text[text.index("## Chapman") :]
    assert "Mean absolute error of the ultimate load: **" in chapman
    assert "| beam | P_pl by hand [kN] |" in chapman  # the rigid-plastic check by hand
    numbers = json.loads((report / "validation" / "numbers.json").read_text())
    assert list(numbers) == [
        "PI4: simply supported beam (paper §3.1)",
        "CTB1: two-span continuous beam (paper §3.2)",
        "Chapman & Balakrishnan (1964) beams A1–A6",
        "Mesh objectivity of the regularised concrete",
        "Progressive stud fracture (hand-calculated beam)",
    ]
    for name in ("objectivity_a3_before", "objectivity_a3_after", "fracture_beam"):
        assert f"](validation/{name}.png)" in text
    assert "| peak Q1 |" in text[text.index("## Progressive stud fracture") :]  # against the hand values
    assert not list(report.glob(".validation*"))  # no temporary files left
