"""The size-and-range suite (reliability issue, defects 4, 7, 12, 13 and 16): lengths, counts and
magnitudes at and beyond their documented limits give a message naming the field — never an
allocation failure, a hang or a false reason — and a position the check accepts is usable by
every later lookup. The reproducers of the probe are in ``tests/repro/``."""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import EXAMPLES

import slipbeam

ROOT = Path(__file__).resolve().parent.parent
REPRO = ROOT / "tests" / "repro"


def cli(*args: str, env: dict[str, str] | None = None, memory_mb: int | None = None, cwd: Path = ROOT):
    def cap() -> None:  # an address-space cap, as the probe ran `check` under one
        if memory_mb is not None:
            limit = memory_mb * 2**20
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    return subprocess.run(
        [sys.executable, "-m", "slipbeam", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=300,
        env={**os.environ, **(env or {})},
        preexec_fn=cap,
    )


@pytest.mark.parametrize(
    ("name", "field", "message"),
    [
        ("span_huge_oom", "beam.spans[0]", "must be a length between 0.001 and 1e7 mm"),
        ("span_1e20_false_mechanism", "beam.spans[0]", "must be a length between 0.001 and 1e7 mm"),
        ("h_1e308_false_mechanism", "layers.steel.h", "must be a length between 0 and 1e7 mm"),
        (
            "linear_elastic_16000_elements_no_convergence",
            "mesh.elements_per_span",
            "more than the 5000 per span",
        ),
        ("elements_200000_no_result", "mesh.elements_per_span", "more than the 5000 per span"),
        ("loads_empty", "loads", "give at least one load"),
    ],
)
def test_the_reproducers_are_refused_at_their_field(name, field, message):
    """Under a 1 GiB address-space cap: refused before anything large is allocated (before,
    ``spans = [5e307]`` aborted with a Rust backtrace, exit 134, and 1e20 was a "mechanism")."""
    p = cli("check", str(REPRO / f"{name}.json"), memory_mb=1024)
    assert p.returncode == 3, p.stderr
    assert f": {field}: " in p.stderr and message in p.stderr
    assert "rigid-body motion" not in p.stderr and "panicked" not in p.stderr and "Traceback" not in p.stderr


@pytest.mark.parametrize("span", [5e307, 9e307, 1e308, 1e20, 1.0000001e7])
def test_spans_beyond_the_range_name_the_field(span):
    spec = json.loads((REPRO / "span_huge_oom.json").read_text())
    spec["beam"]["spans"] = [span]
    with pytest.raises(slipbeam.ModelError, match=r"beam\.spans\[0\]: must be a length between"):
        slipbeam.Model(spec).check()


def test_the_largest_length_and_the_per_span_limit_are_accepted(newmark_spec):
    """At the limits: a 10 km span (1e7 mm) and 5000 elements per span build."""
    spec = dict(newmark_spec, beam={"spans": [1e7]})
    spec["supports"] = [{"x": 0.0, "type": "pin"}, {"x": 1e7, "type": "roller"}]
    spec["loads"] = [{"type": "point", "x": 5e6, "fy": -100e3}]
    spec["mesh"] = {"elements_per_span": 5000}
    assert slipbeam.Model(spec).check()["elements"] == 5000


@pytest.mark.parametrize("value", ["abc", "-5", "0", "nan", ""])
def test_a_bad_memory_limit_is_an_error_naming_the_variable(value):
    p = cli("check", "python/slipbeam/examples/newmark.toml", env={"SLIPBEAM_MEMORY_LIMIT_MB": value})
    assert p.returncode == 3, p.stderr
    expected = "SLIPBEAM_MEMORY_LIMIT_MB: must be a positive number of MiB"
    assert f'{expected} (e.g. SLIPBEAM_MEMORY_LIMIT_MB=4096), got "{value}"' in p.stderr


def test_a_tiny_number_is_shown_short_in_messages(newmark_spec):
    spec = dict(newmark_spec, analysis={"type": "load_control", "steps": 3, "target": 5e-324})
    with pytest.raises(slipbeam.ModelError) as err:
        slipbeam.Model(spec).check()
    assert "analysis.target: 5e-324 is too small to step to in 3 steps" in str(err.value)
    assert max(len(w) for w in str(err.value).split()) < 40  # not 330 digits


@pytest.mark.parametrize("name", ["load_x_in_tolerance_band", "control_x_in_tolerance_band"])
def test_a_point_a_hair_outside_the_beam_is_on_the_beam_everywhere(tmp_path, name):
    """x = L + 1e-7 mm (within the core's 1e-9 L): accepted by the check, and so by the summary's
    lookups (before: a ValueError traceback after the run, nothing written)."""
    p = cli("run", str(REPRO / f"{name}.json"), "-o", "out", cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["completed"] is True
    r = slipbeam.Model.from_file(REPRO / f"{name}.json").run()
    end = float(r.x[-1])
    assert r.value_at("v_a", end + 1e-7) == r.value_at("v_a", end)  # clamped onto the end node
    with pytest.raises(ValueError, match="outside the beam"):
        r.value_at("v_a", end + 1e-3)  # beyond the tolerance (5e-6 mm here)


def test_the_disk_check_refuses_a_run_that_would_not_fit(tmp_path, monkeypatch):
    """Output ≈ 6 × the stored results (``OUTPUT_BYTES_PER_RESULT_BYTE``); a disk with less free
    space than that is refused before the run, with nothing written."""
    import shutil
    from collections import namedtuple

    from click.testing import CliRunner

    from slipbeam import cli as cli_module

    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(cli_module.shutil, "disk_usage", lambda path: usage(10**6, 10**6 - 1000, 1000))
    monkeypatch.chdir(tmp_path)
    res = CliRunner().invoke(cli_module.main, ["run", str(EXAMPLES / "pi4.toml"), "-o", "out"])
    assert res.exit_code == 4, res.output
    # the estimate: 6 × the core's bound of the stored results (steps × bytes per step)
    stored = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").check()["result_bytes"]
    need = f"{stored * 6 / 1e9:.3g}"
    assert f"the results would take about {need} GB on disk, more than the 1e-06 GB free" in res.output
    assert not (tmp_path / "out").exists()
    monkeypatch.setattr(cli_module.shutil, "disk_usage", shutil.disk_usage)
