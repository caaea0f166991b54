"""`slipbeam validate` end to end: runs every study and writes the report with its figures and
numbers (the CI run of the whole validation)."""

import json
import subprocess
import sys


def test_validate_writes_the_report(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", "validate", "-o", str(tmp_path)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    text = (tmp_path / "validation.md").read_text()
    figures = sorted(p.name for p in (tmp_path / "validation").glob("*.png"))
    assert len(figures) >= 9
    for name in figures:
        assert f"](validation/{name})" in text
        assert (tmp_path / "validation" / name).stat().st_size > 10_000
    assert "reconstructed" in text
    chapman = text[text.index("## Chapman") :]
    assert "Mean absolute error of the ultimate load: **" in chapman
    assert "| beam | P_pl by hand [kN] |" in chapman  # the rigid-plastic check by hand
    numbers = json.loads((tmp_path / "validation" / "numbers.json").read_text())
    assert len(numbers) == 3
    assert not list(tmp_path.glob(".validation*"))  # no temporary files left
