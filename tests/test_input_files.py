"""Input files (reliability issue, defects 8, 16 (byte-order mark) and 20): only regular files of
at most 64 MiB are read, refused before reading with the reason in words; a sweep's model must be
a .toml or .json file, relative to the sweep file."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam._files import MAX_INPUT_BYTES
from slipbeam.sweep import Sweep, SweepError

ROOT = Path(__file__).resolve().parent.parent
NEWMARK = EXAMPLES / "newmark.toml"


def cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "slipbeam", *args], capture_output=True, text=True, cwd=cwd, timeout=120
    )


@pytest.fixture
def specials(tmp_path: Path) -> dict[str, Path]:
    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)  # no writer: reading it would block for ever
    big = tmp_path / "big.toml"
    with big.open("wb") as f:  # sparse: 64 MiB + 1 byte without writing them
        f.truncate(MAX_INPUT_BYTES + 1)
    folder = tmp_path / "folder.toml"
    folder.mkdir()
    return {
        "/dev/zero": Path("/dev/zero"),
        "/dev/urandom": Path("/dev/urandom"),
        "fifo": fifo,
        "folder": folder,
        "big": big,
    }


REASONS = {
    "/dev/zero": "a character device, not a regular file",
    "/dev/urandom": "a character device, not a regular file",
    "fifo": "a named pipe (FIFO), not a regular file",
    "folder": "a folder, not a regular file",
    "big": f"the file has {MAX_INPUT_BYTES + 1} bytes, more than the {MAX_INPUT_BYTES} (64 MiB)",
}


@pytest.mark.parametrize("kind", list(REASONS))
def test_a_special_or_huge_model_file_is_refused_before_reading(specials, kind):
    start = time.monotonic()
    p = cli("check", str(specials[kind]))
    if kind == "folder":  # the command line's own check of its argument: a usage error
        assert p.returncode == 2 and "is a directory" in p.stderr
        with pytest.raises(slipbeam.ModelError, match=REASONS[kind]):
            slipbeam.Model.from_file(specials[kind])
        return
    assert p.returncode == 4, p.stderr
    assert f"error: cannot read {specials[kind]}: {REASONS[kind]}" in p.stderr
    assert "Traceback" not in p.stderr
    assert time.monotonic() - start < 60  # refused, not read to exhaustion (or blocked on the FIFO)


@pytest.mark.parametrize("kind", list(REASONS))
def test_a_special_or_huge_sweep_model_is_refused(specials, tmp_path, kind):
    sweep = tmp_path / "s.toml"
    model = specials[kind]
    sweep.write_text(
        f'model = "{model}"\n[sampling]\nmethod = "grid"\n'
        '[[parameters]]\npath = "connection.shear.k"\nvalues = [50.0]\n'
    )
    if model.suffix not in (".toml", ".json"):  # the devices: refused by their name already
        with pytest.raises(SweepError, match=r"must name a model file ending in \.toml or \.json"):
            Sweep.from_file(sweep)
        return
    with pytest.raises(OSError, match=r"not a regular file|more than the"):
        Sweep.from_file(sweep)


def test_a_sweep_cannot_read_a_file_that_is_not_a_model(tmp_path):
    sweep = tmp_path / "s.toml"
    sweep.write_text(
        'model = "/etc/passwd"\n[sampling]\nmethod = "grid"\n'
        '[[parameters]]\npath = "connection.shear.k"\nvalues = [50.0]\n'
    )
    p = cli("sweep", str(sweep), "--dry-run")
    assert p.returncode == 3, p.stderr
    assert "sweep.model: must name a model file ending in .toml or .json" in p.stderr
    assert "root:" not in p.stderr  # nothing of the file is shown


def test_a_sweep_model_is_relative_to_the_sweep_file(tmp_path):
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "m.toml").write_text(NEWMARK.read_text())
    sweep = tmp_path / "studies" / "s.toml"
    sweep.parent.mkdir()
    sweep.write_text(
        'model = "../models/m.toml"\n[sampling]\nmethod = "grid"\n'
        '[[parameters]]\npath = "connection.shear.k"\nvalues = [50.0]\n'
    )
    assert Sweep.from_file(sweep).model_file == (tmp_path / "models" / "m.toml").resolve()


@pytest.mark.parametrize("suffix", [".toml", ".json"])
def test_a_byte_order_mark_is_accepted_in_toml_and_json(tmp_path, suffix):
    spec = slipbeam.Model.from_file(NEWMARK).to_dict()
    text = json.dumps(spec) if suffix == ".json" else NEWMARK.read_text(encoding="utf-8")
    path = tmp_path / f"bom{suffix}"
    path.write_bytes(b"\xef\xbb\xbf" + text.encode("utf-8"))
    assert slipbeam.Model.from_file(path).to_dict() == spec
