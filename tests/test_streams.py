"""The command line and its standard streams (reliability issue, defects 9 and 14): with stdin,
stdout or stderr closed, or stdout on a full device (``/dev/full``), every command ends with a
documented exit code, never a traceback; a command that cannot write its output to stdout says
so on stderr and exits with 4; the result files are still written."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import EXAMPLES, STREAMS, launch

ROOT = Path(__file__).resolve().parent.parent
NEWMARK = EXAMPLES / "newmark.toml"


@pytest.mark.parametrize("stream", STREAMS)
def test_run_writes_its_files_whatever_the_streams(tmp_path, stream):
    p = launch(["run", str(NEWMARK), "-o", "out"], stream, tmp_path)
    expected = 4 if stream == "full-stdout" else 0
    assert p.returncode == expected, p.stderr
    assert "Traceback" not in (p.stderr or "")
    if stream == "full-stdout":
        assert "error: cannot write to standard output: No space left on device" in p.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["completed"] is True  # the files are written before the summary is printed


@pytest.mark.parametrize("stream", STREAMS)
@pytest.mark.parametrize(
    "args",
    [["schema"], ["check", str(NEWMARK)], ["--help"], ["check", "missing.toml"], ["run", "missing.toml"]],
    ids=["schema", "check", "help", "check-missing", "run-missing"],
)
def test_every_command_ends_with_a_documented_code(tmp_path, stream, args):
    p = launch(args, stream, tmp_path)
    missing = "missing.toml" in args
    if missing:
        expected = {4}  # the file error, whatever the streams
    elif stream == "full-stdout":
        expected = {4}
    else:
        expected = {0}
    assert p.returncode in expected, (p.returncode, p.stderr)
    if stream != "no-stderr":
        assert "Traceback" not in p.stderr
        if p.returncode:
            assert p.stderr.startswith("error: ") and p.stderr.rstrip().splitlines()[-1].startswith("hint: ")


def test_a_closed_stderr_still_shows_no_traceback_on_stdout(tmp_path):
    p = launch(["run", str(NEWMARK)], "no-stderr", tmp_path)
    assert p.returncode == 0 and "max deflection (steel): 4.1297 mm" in p.stdout


def test_the_sweep_dry_run_on_a_full_device(tmp_path):
    sweep = tmp_path / "s.toml"
    sweep.write_text(
        f'model = "{NEWMARK}"\n[sampling]\nmethod = "grid"\n'
        '[[parameters]]\npath = "connection.shear.k"\nvalues = [50.0, 100.0]\n'
    )
    p = launch(["sweep", str(sweep), "--dry-run"], "full-stdout", tmp_path)
    assert p.returncode == 4 and "cannot write to standard output" in p.stderr
