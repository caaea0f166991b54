"""Determinism (issue 9, point 5): the same model gives bit-identical results across runs, processes
and thread settings (faer runs with `Par::Seq`; the elements of large models are evaluated in
parallel and added in beam order, bit-identical whatever the thread count)."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

from conftest import EXAMPLES

import slipbeam

ROOT = Path(__file__).resolve().parent.parent
MODEL = EXAMPLES / "pi4.toml"  # fibre sections, contact with Uzawa updates, step cutting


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


def _fine_pi4() -> slipbeam.Model:
    """PI4 on 96 elements (more than the core's 64 from which it evaluates the elements in
    parallel), to 10 mm in 10 steps."""
    spec = slipbeam.Model.from_file(MODEL).to_dict()
    spec["mesh"]["elements_per_span"] = 96
    spec["analysis"].update(target=-10.0, steps=10)
    return slipbeam.Model.from_dict(spec)


def _run_in_child(conn) -> None:  # type: ignore[no-untyped-def]
    r = _fine_pi4().run()
    conn.send(r.history("v_a").tobytes())
    conn.close()


def test_a_process_forked_after_a_parallel_run_is_not_stuck() -> None:
    """The parent's run starts the core's thread pool (2 threads); a process forked from it (a
    sweep worker) has the pool's memory but not its threads: the core sees that and evaluates
    the elements serially there, with the same results (without the check the child would wait
    forever for threads that do not exist)."""
    parent = subprocess.run(  # the parent side in its own process, so that its pool has 2 threads
        [
            sys.executable,
            "-c",
            "import multiprocessing as mp, sys; sys.path.insert(0, 'tests');"
            "import test_determinism as t;"
            "a = t._fine_pi4().run().history('v_a').tobytes();"
            "ctx = mp.get_context('fork'); r, w = ctx.Pipe(False);"
            "p = ctx.Process(target=t._run_in_child, args=(w,), daemon=True); p.start();"
            "ok = r.poll(120); b = r.recv() if ok else None; p.join(5);"
            "print('same' if b == a else ('timeout' if not ok else 'different'))",
        ],
        cwd=ROOT,
        env={**os.environ, "RAYON_NUM_THREADS": "2"},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert parent.returncode == 0, parent.stderr
    assert parent.stdout.strip() == "same", parent.stdout + parent.stderr
