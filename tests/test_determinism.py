"""Determinism (issue 9, point 5): the same model gives bit-identical results across runs, processes
and thread settings (the core is single-threaded: faer runs with `Par::Seq`)."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import slipbeam

ROOT = Path(__file__).resolve().parent.parent
MODEL = ROOT / "examples" / "pi4.toml"  # fibre sections, contact with Uzawa updates, step cutting


def digest(folder: Path) -> dict[str, str]:
    """Hashes of the result files (not of the output marker, which holds the writer's pid)."""
    files = (f for f in sorted(folder.rglob("*")) if f.is_file() and f.name != ".slipbeam-output.json")
    return {f.relative_to(folder).as_posix(): hashlib.sha256(f.read_bytes()).hexdigest() for f in files}


def test_two_runs_in_one_process_are_bit_identical() -> None:
    a = slipbeam.Model.from_file(MODEL).run()
    b = slipbeam.Model.from_file(MODEL).run()
    assert a.load_factor.tobytes() == b.load_factor.tobytes()
    for field in ("v_a", "slip", "gap"):
        for s in (0, a.n_steps // 2, -1):
            assert a.node_values(field, s).tobytes() == b.node_values(field, s).tobytes()


def test_output_files_are_byte_identical_across_processes_and_thread_settings(tmp_path: Path) -> None:
    digests = []
    for i, env in enumerate(
        [
            {"RAYON_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "PYTHONHASHSEED": "1"},
            {"RAYON_NUM_THREADS": "2", "OMP_NUM_THREADS": "2", "PYTHONHASHSEED": "2"},
        ]
    ):
        out = tmp_path / f"run{i}"
        p = subprocess.run(
            [sys.executable, "-m", "slipbeam", "run", str(MODEL), "-o", str(out), "-q", "--format", "both"],
            env={**os.environ, **env},
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert p.returncode == 0, p.stderr
        digests.append(digest(out))
    assert digests[0] == digests[1]
    assert "fibers.csv" in digests[0] and "results.json" in digests[0]
    assert "tables/fibers_concrete.parquet" in digests[0]
