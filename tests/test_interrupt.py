"""Output safety under interruption (issue 9, point 4): Ctrl-C or SIGTERM stops a run at the next
step boundary and writes the converged part marked incomplete; a killed run (SIGKILL) leaves the
previous complete output untouched; nothing is ever half-written at the target folder."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import EXAMPLES

import slipbeam

ROOT = Path(__file__).resolve().parent.parent


def long_model(tmp_path: Path) -> Path:
    """Newmark's elastic beam with 4000 elements in 1000 load increments (about a minute here):
    long enough to be interrupted while stepping, with small tables for the steps done before."""
    spec = slipbeam.Model.from_file(EXAMPLES / "newmark.toml").to_dict()
    spec["mesh"] = {"elements_per_span": 4000}
    spec["analysis"]["steps"] = 1000
    path = tmp_path / "long.json"
    path.write_text(json.dumps(spec), encoding="utf-8")
    return path


def start(model: Path, out: Path, *extra: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "slipbeam", "run", str(model), "-o", str(out), *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process, from /proc (Linux)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def wait_until_stepping(p: subprocess.Popen[str], out: Path) -> None:
    """Waits until the child has used 2 s of CPU: start-up and model loading take well under
    one, so by then it is stepping (on a loaded machine this takes longer, not wrongly)."""
    deadline = time.monotonic() + 120
    while cpu_seconds(p.pid) < 2.0:
        assert p.poll() is None, "the run ended before it could be interrupted"
        assert time.monotonic() < deadline
        time.sleep(0.05)


def read_table(path: Path) -> list[dict[str, str]]:
    with path.open(newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_an_interrupted_run_writes_the_converged_part_marked_incomplete(tmp_path: Path, sig: int) -> None:
    out = tmp_path / "out"
    p = start(long_model(tmp_path), out, "--format", "both")
    wait_until_stepping(p, out)
    p.send_signal(sig)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert "Traceback" not in err
    assert "interrupted by the user after " in err and " converged steps" in err
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert summary["completed"] is False
    assert "interrupted" in summary["stopped"]
    n = summary["steps"]
    assert 0 < n < 1000
    # every table is complete for the steps it claims: one row per step (and node), parseable
    steps = read_table(out / "steps.csv")
    assert len(steps) == n
    nodes = read_table(out / "nodes.csv")
    n_nodes = len({row["x"] for row in nodes})
    assert len(nodes) == n * n_nodes
    doc = json.loads((out / "results.json").read_text(encoding="utf-8"))
    assert doc["run"]["stopped"] == summary["stopped"]
    assert slipbeam.Results.load(out).n_steps == n
    assert not list(tmp_path.glob(".out.*")), "a temporary folder was left behind"


def test_a_killed_run_leaves_the_previous_output_complete(tmp_path: Path) -> None:
    out = tmp_path / "out"
    first = subprocess.run(
        [
            sys.executable,
            "-m",
            "slipbeam",
            "run",
            str(EXAMPLES / "newmark.toml"),
            "-o",
            str(out),
            "-q",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert first.returncode == 0, first.stderr
    before = {f.relative_to(out): f.read_bytes() for f in out.rglob("*") if f.is_file()}
    p = start(long_model(tmp_path), out, "--force")
    wait_until_stepping(p, out)
    p.kill()
    p.communicate(timeout=60)
    assert p.returncode == -signal.SIGKILL
    after = {f.relative_to(out): f.read_bytes() for f in out.rglob("*") if f.is_file()}
    assert after == before


def test_the_progress_callback_can_stop_a_run_at_a_step_boundary() -> None:
    def stop_at_ten(step: int, load_factor: float, iterations: int, fraction: float) -> None:
        if step == 10:
            raise KeyboardInterrupt

    r = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").run(progress=stop_at_ten)
    assert r.interrupted and not r.completed
    assert r.n_steps == 10
    assert r.stopped == "interrupted by the user after 10 converged steps (they are kept)"


def test_progress_reports_every_step_with_its_fraction_of_the_target() -> None:
    seen: list[tuple[int, float, int, float]] = []
    r = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").run(progress=lambda *a: seen.append(a))
    assert [s[0] for s in seen] == list(range(1, r.n_steps + 1))
    assert [s[1] for s in seen] == list(r.load_factor)
    assert [s[2] for s in seen] == list(r.iterations)
    # displacement control to 50 mm in 100 equal steps: step k is at k/100 of the target
    assert [s[3] for s in seen] == pytest.approx([(k + 1) / 100 for k in range(100)], abs=1e-12)


def test_an_error_in_the_progress_callback_is_raised() -> None:
    def broken(step: int, load_factor: float, iterations: int, fraction: float) -> None:
        raise ValueError("broken callback")

    with pytest.raises(ValueError, match="broken callback"):
        slipbeam.Model.from_file(EXAMPLES / "pi4.toml").run(progress=broken)


def test_progress_true_draws_a_bar_to_the_end(capfd) -> None:
    """``progress=True``: tqdm's bar (text outside a notebook) reaches 100 % with the steps and
    the load factor of the last step; anything but a callable, True or None is refused."""
    r = slipbeam.Model.from_file(EXAMPLES / "newmark.toml").run(progress=True)
    err = capfd.readouterr().err
    assert "100/100 %" in err and f"{r.n_steps} steps, λ = {r.load_factor[-1]:.6g}" in err
    with pytest.raises(TypeError, match="progress: expected a callable, True or None, got str"):
        slipbeam.Model.from_file(EXAMPLES / "newmark.toml").run(progress="yes")  # type: ignore[arg-type]
