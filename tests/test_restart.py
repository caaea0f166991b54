"""Restart: a staged run saved at the end of a stage (``Model.run(save_after=, checkpoint=)``,
``slipbeam run --save-after --checkpoint``) and continued (``slipbeam.resume``,
``slipbeam resume``) gives exactly what the uninterrupted run gives for the later stages.
Model: examples/unshored_50_years.toml (stages, contact, creep and shrinkage). Reference: the
uninterrupted run of the same model, compared bit for bit (numpy.array_equal on every field)."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam.results import NODE_FIELDS, POINT_FIELDS

ROOT = Path(__file__).resolve().parent.parent
MODEL = EXAMPLES / "unshored_50_years.toml"


@pytest.fixture(scope="module")
def full() -> slipbeam.Results:
    return slipbeam.run(MODEL)


def same_tail(full: slipbeam.Results, part: slipbeam.Results) -> None:
    off = full.n_steps - part.n_steps
    assert off > 0
    assert np.array_equal(full.time[off:], part.time)
    assert np.array_equal(full.load_factor[off:], part.load_factor)
    for s in range(part.n_steps):
        for f in NODE_FIELDS:
            assert np.array_equal(full.node_values(f, off + s), part.node_values(f, s)), (f, s)
        for f in POINT_FIELDS:
            assert np.array_equal(full.point_values(f, off + s), part.point_values(f, s)), (f, s)
        assert np.array_equal(
            full.fiber_values("concrete", "stress", off + s), part.fiber_values("concrete", "stress", s)
        )


def test_a_run_saved_after_a_stage_continues_bit_for_bit(full, tmp_path):
    m = slipbeam.Model.from_file(MODEL)
    for stage, left in (("hardening", 2), (2, 1)):
        cp = tmp_path / f"after_{stage}.ckpt"
        saving = m.run(save_after=stage, checkpoint=cp)
        assert saving.checkpoint == cp and cp.stat().st_size > 0
        assert np.array_equal(saving.time, full.time)
        continued = slipbeam.resume(cp)
        assert continued.completed and len(continued.stages) == left
        assert continued.stages[-1]["name"] == "50 years"
        same_tail(full, continued)


def test_a_continued_run_with_other_later_stages(tmp_path):
    m = slipbeam.Model.from_file(MODEL)
    cp = tmp_path / "composite.ckpt"
    m.run(save_after="composite: finishes and quasi-permanent load", checkpoint=cp)
    spec = m.to_dict()
    spec["stages"][3]["duration"] = 3652.5
    ten = slipbeam.Model.from_dict(spec)
    same_tail(ten.run(), slipbeam.resume(cp, ten))
    spec["stages"][2]["loads"][0]["qy"] = -9.0
    with pytest.raises(slipbeam.ModelError, match="differs from the checkpoint's up to its stage 2"):
        slipbeam.resume(cp, spec)


def test_checkpoint_arguments_are_checked(tmp_path):
    m = slipbeam.Model.from_file(MODEL)
    with pytest.raises(TypeError, match="save_after and checkpoint go together"):
        m.run(save_after=1)
    with pytest.raises(ValueError, match="no stage is named 'curing'"):
        m.run(save_after="curing", checkpoint=tmp_path / "c")
    with pytest.raises(slipbeam.ModelError, match="save_after: must name one of the model's 4 stages"):
        m.run(save_after=7, checkpoint=tmp_path / "c")
    with pytest.raises(ValueError, match="save_after: a stage's index counts from 0, got -1"):
        m.run(save_after=-1, checkpoint=tmp_path / "c")
    assert not (tmp_path / "c").exists()
    # checked before the run: a missing folder, a file that is not a checkpoint (kept as it was)
    with pytest.raises(FileNotFoundError, match="the folder of the checkpoint does not exist"):
        m.run(save_after=1, checkpoint=tmp_path / "no" / "c")
    mine = tmp_path / "mine.txt"
    mine.write_text("mine")
    with pytest.raises(FileExistsError, match="is not a slipbeam checkpoint"):
        m.run(save_after=1, checkpoint=mine)
    assert mine.read_text() == "mine"
    bad = tmp_path / "bad.ckpt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(slipbeam.ModelError, match="not a slipbeam checkpoint"):
        slipbeam.resume(bad)


def cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "slipbeam", *args], capture_output=True, text=True, check=False
    )


def test_the_command_line_saves_and_resumes(full, tmp_path):
    cp = tmp_path / "cp.ckpt"
    p = cli(
        "run",
        str(MODEL),
        "--save-after",
        "2",  # stages count from 0, as in Python (save_after=2) and the results
        "--checkpoint",
        str(cp),
        "-o",
        str(tmp_path / "a"),
        "--format",
        "csv",
    )
    assert p.returncode == 0, p.stderr
    assert f"checkpoint written to {cp}" in p.stdout
    p = cli("resume", str(cp), "-o", str(tmp_path / "b"), "-q", "--format", "csv")
    assert p.returncode == 0, p.stderr
    rows = list(csv.DictReader((tmp_path / "b" / "steps.csv").open()))
    assert [float(r["time"]) for r in rows] == full.time[-len(rows) :].tolist()
    whole = list(csv.DictReader((tmp_path / "a" / "nodes.csv").open()))
    part = list(csv.DictReader((tmp_path / "b" / "nodes.csv").open()))
    drop = ("step",)
    assert [{k: v for k, v in r.items() if k not in drop} for r in whole[-len(part) :]] == [
        {k: v for k, v in r.items() if k not in drop} for r in part
    ]
    # a file that is not a checkpoint is never replaced; a wrong stage is a usage error
    other = tmp_path / "notes.txt"
    other.write_text("mine")
    p = cli("run", str(MODEL), "--save-after", "1", "--checkpoint", str(other))
    assert p.returncode == 4 and "is not a slipbeam checkpoint" in p.stderr
    assert other.read_text() == "mine"
    p = cli("run", str(MODEL), "--save-after", "curing", "--checkpoint", str(cp))
    assert p.returncode == 2 and "--save-after: no stage 'curing'" in p.stderr
    p = cli("resume", str(other))
    assert p.returncode == 4 and "not a slipbeam checkpoint" in p.stderr
