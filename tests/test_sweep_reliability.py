"""Reliability of sweeps (reliability issue, defects 5, 6, 15 and 18).

* SIGTERM (and Ctrl-C) during ``slipbeam sweep``: exit 130 with a message, the pool's workers
  terminated (checked by their pids after the sweep's process has exited), the finished runs
  written and marked incomplete; SIGKILL of the sweep's process: the workers die with it.
* A pool worker killed while it runs a sample (as the out-of-memory killer does): that run is
  run again in a new worker, a run lost twice is recorded as failed with the reason, the other
  runs complete.
* Distributions whose samples are not finite numbers are refused when the sweep is read.
* ``--scheduler`` pointing at something that is not a Dask scheduler (a server on a loopback port
  of this test): exit 4 with a message naming the address, no traceback, in bounded time.

The processes are real and every phase is recognised from outside, not by timing: a worker is
"running a sample" once it has used more CPU time (``/proc/PID/stat``) than the fast samples of
the sweep need, and the samples that follow are long (10 000 steps of PI4, about 15 s).
"""

from __future__ import annotations

import csv
import http.server
import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam.sweep import (
    NOT_RUN,
    SchedulerError,
    Sweep,
    SweepError,
    SweepInterrupted,
    Uniform,
    run_sweep,
    sweep_command,
)

ROOT = Path(__file__).resolve().parent.parent
NEWMARK = EXAMPLES / "newmark.toml"
PI4 = EXAMPLES / "pi4.toml"
TICK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
SLOW = 10_000  # steps of a sample that runs for about 15 s
LOST_TWICE = (
    "the worker process running it died twice: killed by SIGKILL (signal 9, e.g. the out-of-memory killer)"
)


# ---- processes seen from outside ----------------------------------------------------------------


def children(pid: int) -> list[int]:
    out: list[int] = []
    try:
        for task in Path(f"/proc/{pid}/task").iterdir():
            out += [int(c) for c in (task / "children").read_text().split()]
    except (FileNotFoundError, ProcessLookupError):
        pass
    return out


def descendants(pid: int) -> list[int]:
    found, todo = [], [pid]
    while todo:
        for c in children(todo.pop()):
            found.append(c)
            todo.append(c)
    return found


def cpu_seconds(pid: int) -> float:
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except (FileNotFoundError, ProcessLookupError):
        return 0.0
    return (int(fields[11]) + int(fields[12])) / TICK  # utime, stime


def dead(pid: int) -> bool:
    """Gone, or a zombie waiting for whoever inherited it."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] == "Z"
    except (FileNotFoundError, ProcessLookupError):
        return True


def wait_for(p: subprocess.Popen[str], condition, what: str, timeout: float = 60.0):
    deadline = time.monotonic() + timeout
    while True:
        got = condition()
        if got:
            return got
        assert p.poll() is None, f"the sweep ended before {what}: {p.communicate()}"
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.02)


def busy_workers(pid: int, seconds: float, n: int = 2) -> list[int] | None:
    """The descendants of ``pid`` that have used at least ``seconds`` of CPU, if there are ``n``."""
    found = descendants(pid)
    _SEEN.update(found)
    hot = [c for c in found if cpu_seconds(c) >= seconds]
    return hot if len(hot) >= n else None


@pytest.fixture
def processes() -> Iterator[list[subprocess.Popen[str]]]:
    """Started sweeps; whatever is left of them (and of the workers seen, by pid) is killed."""
    started: list[subprocess.Popen[str]] = []
    yield started
    for p in started:
        if p.poll() is None:
            p.kill()
            p.wait(10)
        for stream in (p.stdout, p.stderr):
            if stream is not None:
                stream.close()
    for pid in _SEEN:
        if not dead(pid):
            os.kill(pid, signal.SIGKILL)
    _SEEN.clear()


#: Every worker pid a test has seen: killed at the end if it is still there (an orphan).
_SEEN: set[int] = set()


def finish(p: subprocess.Popen[str], timeout: float) -> tuple[str, str]:
    """Waits for the sweep's process to exit, then reads what it wrote (an orphan that holds
    the pipes must not make the test hang)."""
    _SEEN.update(descendants(p.pid))
    try:
        p.wait(timeout)
    except subprocess.TimeoutExpired:
        pytest.fail(f"the sweep did not exit within {timeout} s")
    leftovers = [pid for pid in _SEEN if not dead(pid)]
    if leftovers:  # orphans keep the pipes open: read what is there without waiting for EOF
        for pid in leftovers:
            os.kill(pid, signal.SIGKILL)
        time.sleep(0.5)
    return p.communicate(timeout=10)


def pi4_sweep(tmp_path: Path, steps: list[int]) -> Path:
    """A list sweep of PI4 over ``analysis.steps`` (outputs that need no deflection)."""
    spec = slipbeam.Model.from_file(PI4).to_dict()
    (tmp_path / "pi4.json").write_text(json.dumps(spec), encoding="utf-8")
    text = f"""model = "pi4.json"
[sampling]
method = "list"
[[parameters]]
path = "analysis.steps"
name = "steps"
values = {json.dumps(steps)}
[outputs]
names = ["n_steps", "completed", "peak_load"]
"""
    path = tmp_path / "sweep.toml"
    path.write_text(text, encoding="utf-8")
    return path


def start(processes: list, argv: list[str], cwd: Path) -> subprocess.Popen[str]:
    p = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    processes.append(p)
    return p


def sweep_cli(processes: list, path: Path, out: Path, *extra: str) -> subprocess.Popen[str]:
    argv = [sys.executable, "-m", "slipbeam", "sweep", str(path), "-o", str(out), "-j", "2", *extra]
    return start(processes, argv, path.parent)


def read_runs(out: Path) -> list[dict[str, str]]:
    with (out / "runs.csv").open(encoding="utf-8") as f:
        return list(csv.DictReader(f))


# ---- (5) SIGTERM, Ctrl-C and SIGKILL of a running sweep -----------------------------------------------


@pytest.mark.parametrize(
    ("sig", "name"), [(signal.SIGTERM, "SIGTERM"), (signal.SIGINT, "Ctrl-C (SIGINT)")], ids=["term", "int"]
)
def test_a_signal_stops_the_sweep_terminates_the_workers_and_keeps_the_finished_runs(
    tmp_path, processes, sig, name
):
    path = pi4_sweep(tmp_path, [2, 2, 2, 2, SLOW, SLOW, SLOW, SLOW])
    out = tmp_path / "out"
    p = sweep_cli(processes, path, out, "-q", "--format", "csv")
    # each worker is inside a slow sample: the four fast ones have finished
    workers = wait_for(p, lambda: busy_workers(p.pid, 1.0), "two workers in slow samples")
    os.kill(p.pid, sig)
    try:
        p.wait(30)
    except subprocess.TimeoutExpired:
        pytest.fail("the sweep did not stop within 30 s")
    # no orphan: the workers were terminated before the sweep's process exited
    assert [pid for pid in workers if not dead(pid)] == []
    _, stderr = finish(p, 10)
    assert p.returncode == 130, stderr
    assert "Traceback" not in stderr
    assert stderr.startswith(f"error: interrupted by {name} after 4 of 8 runs\n"), stderr
    assert "marked incomplete" in stderr
    meta = json.loads((out / "sweep.json").read_text(encoding="utf-8"))
    assert meta["complete"] is False
    assert meta["counts"] == {"completed": 4, "stopped": 0, "failed": 0, "not_run": 4}
    rows = read_runs(out)
    assert [r["status"] for r in rows] == ["completed"] * 4 + ["not_run"] * 4
    assert {r["reason"] for r in rows[4:]} == {NOT_RUN}
    assert [int(r["n_steps"]) > 0 for r in rows[:4]] == [True] * 4


@pytest.mark.parametrize("context", ["fork", "forkserver", "spawn"])
def test_the_workers_die_with_a_killed_sweep(tmp_path, processes, context):
    path = pi4_sweep(tmp_path, [2, 2, SLOW, SLOW, SLOW])
    if context == "fork":  # the command line (fork: it runs a single thread)
        p = sweep_cli(processes, path, tmp_path / "out", "-q")
    else:
        code = (
            "import sys\nfrom slipbeam.sweep import Sweep, run_sweep\n"
            "run_sweep(Sweep.from_file(sys.argv[1]), workers=2, mp_context=sys.argv[2])\n"
        )
        p = start(processes, [sys.executable, "-c", code, str(path), context], tmp_path)
    workers = wait_for(p, lambda: busy_workers(p.pid, 1.5), "two workers in slow samples")
    everything = descendants(p.pid)  # workers, and the fork server / resource tracker
    _SEEN.update(everything)
    os.kill(p.pid, signal.SIGKILL)
    p.wait(10)
    # a slow sample has more than 10 s to go: only the parent-death signal ends the workers now
    deadline = time.monotonic() + 5.0
    while any(not dead(pid) for pid in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert [pid for pid in workers if not dead(pid)] == [], "orphaned workers"
    deadline = time.monotonic() + 10.0
    while any(not dead(pid) for pid in everything) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert [pid for pid in everything if not dead(pid)] == []


def test_ctrl_c_in_python_gives_the_finished_runs():
    s = Sweep(NEWMARK, [{"path": "loads.0.fy", "values": [-1e3 * i for i in range(1, 41)]}])

    def interrupt(done, total):
        if done == 3:
            raise KeyboardInterrupt

    with pytest.raises(SweepInterrupted) as caught:
        run_sweep(s, backend="process", workers=2, progress=interrupt)
    result = caught.value.result
    assert isinstance(caught.value, KeyboardInterrupt) and result.complete is False
    c = result.counts()
    assert c["completed"] >= 3 and c["completed"] + c["not_run"] == 40 and c["not_run"] > 0
    assert result.metadata()["complete"] is False
    serial = run_sweep(s, backend="serial")
    for row, ref in zip(result.rows, serial.rows, strict=True):
        assert row == ref or (row["status"] == "not_run" and row["reason"] == NOT_RUN)
    import multiprocessing

    assert multiprocessing.active_children() == []  # the workers are gone


# ---- (6) a worker killed while it runs a sample --------------------------------------------------------


@pytest.mark.parametrize("kills", [1, 2], ids=["killed-once", "killed-twice"])
def test_a_killed_worker_loses_only_its_run_which_is_run_again(tmp_path, processes, kills):
    """SIGKILL to the worker running a sample (as the out-of-memory killer does); with two kills
    the second is sent to the new worker, which runs the lost sample again."""
    steps = 1200  # about 2 s a sample; a worker is killed after 0.3 s of CPU in its first one
    path = pi4_sweep(tmp_path, [steps] * 4)
    out = tmp_path / "out"
    p = sweep_cli(processes, path, out, "--format", "csv")
    wait_for(p, lambda: len(children(p.pid)) >= 2, "two workers")
    seen: set[int] = set()  # workers that were running when the last one was killed
    for _ in range(kills):

        def fresh_busy() -> int | None:
            hot = [c for c in children(p.pid) if c not in seen and cpu_seconds(c) >= 0.3]
            return hot[0] if hot else None

        # the first kill: either worker, inside its first sample; the second: the new worker,
        # which runs the sample the first one lost (the other worker is still in its first)
        victim = wait_for(p, fresh_busy, "a worker inside its sample")
        seen.update(children(p.pid))
        _SEEN.update(seen)
        os.kill(victim, signal.SIGKILL)
        wait_for(p, lambda victim=victim: dead(victim), "the killed worker to be gone")
    _, stderr = finish(p, 60)
    assert p.returncode == 0, stderr
    assert "Traceback" not in stderr
    meta = json.loads((out / "sweep.json").read_text(encoding="utf-8"))
    deaths = meta["worker_deaths"]
    assert len(deaths) == kills and len({d["run"] for d in deaths}) == 1
    how = "killed by SIGKILL (signal 9, e.g. the out-of-memory killer)"
    assert all(d["how"] == how for d in deaths)
    assert f"note: {kills} worker process" in stderr
    rows = read_runs(out)
    lost = deaths[0]["run"]
    reference = slipbeam.Model.from_dict(Sweep.from_file(path).model_spec(0)).run()
    for row in rows:
        if kills == 2 and int(row["run"]) == lost:
            assert row["status"] == "failed" and row["reason"] == LOST_TWICE
            assert row["n_steps"] == ""
        else:  # the others (and a run lost once, run again) are complete and exact
            assert row["status"] == "completed", row
            assert int(row["n_steps"]) == reference.n_steps
            assert float(row["peak_load"]) == float(reference.load_factor.max())
    expected = {"completed": 4 - (kills == 2), "stopped": 0, "failed": int(kills == 2)}
    assert meta["counts"] == expected
    if kills == 2:
        failed = list(csv.DictReader((out / "failed.csv").open(encoding="utf-8")))
        assert [(int(r["run"]), r["reason"]) for r in failed] == [(lost, LOST_TWICE)]
        assert f"run {lost} failed: {LOST_TWICE}" in stderr


# ---- (15) distributions that floating point cannot sample ---------------------------------------------

WIDE = [
    (
        "random",
        {"type": "uniform", "low": -1.7e308, "high": 1.7e308},
        "sweep.parameters[0].distribution: high − low must be finite, got 1.7e+308 − (-1.7e+308) = inf",
    ),
    (
        "lhs",
        {"type": "uniform", "low": -1.7e308, "high": 1.7e308},
        "sweep.parameters[0].distribution: high − low must be finite",
    ),
    (
        "random",
        {"type": "normal", "mean": 0, "std": 1.7e308},
        "sweep.parameters[0].distribution: gives samples that are not finite numbers (-inf for run 3",
    ),
    (
        "lhs",
        {"type": "normal", "mean": 1.7e308, "std": 1e307},
        "sweep.parameters[0].distribution: gives samples that are not finite numbers (inf for run",
    ),
    (
        "random",
        {"type": "lognormal", "median": 1e300, "sigma": 100},
        "sweep.parameters[0].distribution: gives samples that are not finite numbers (inf for run",
    ),
    (
        "lhs",
        {"type": "lognormal", "median": 1e300, "sigma": 100},
        "sweep.parameters[0].distribution: gives samples that are not finite numbers",
    ),
    (
        "random",
        {"type": "lognormal", "mean": 1e300, "sigma": 1e200},
        "sweep.parameters[0].distribution.sigma: too large for a lognormal",
    ),
    (
        "lhs",
        {"type": "lognormal", "median": 1e300, "cov": 1e300},
        "sweep.parameters[0].distribution: gives samples that are not finite numbers",
    ),
]


def wide_sweep_text(method: str, dist: dict) -> str:
    table = ", ".join(f"{k} = {json.dumps(v)}" for k, v in dist.items())
    return (
        f'model = "{NEWMARK.as_posix()}"\n[sampling]\nmethod = "{method}"\nsamples = 20\nseed = 1\n'
        f'[[parameters]]\npath = "connection.shear.k"\ndistribution = {{ {table} }}\n'
    )


@pytest.mark.parametrize(
    ("method", "dist", "message"), WIDE, ids=[f"{m}-{d['type']}-{i}" for i, (m, d, _) in enumerate(WIDE)]
)
def test_distributions_with_samples_that_are_not_finite_are_refused(tmp_path, method, dist, message):
    path = tmp_path / "sweep.toml"
    path.write_text(wide_sweep_text(method, dist), encoding="utf-8")
    with pytest.raises(SweepError) as err:
        Sweep.from_file(path)
    assert str(err.value).startswith(message), str(err.value)
    for args in ([str(path), "--dry-run"], [str(path), "-o", str(tmp_path / "out")]):
        p = subprocess.run(
            [sys.executable, "-m", "slipbeam", "sweep", *args], capture_output=True, text=True, timeout=60
        )
        assert p.returncode == 3, p.stderr
        assert p.stderr.startswith(f"error: {path}: {message}") and "Traceback" not in p.stderr
        assert p.stdout == "" and not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("parameter", "message"),
    [
        (
            {"values": [-1e3, 10**400]},
            "sweep.parameters[0].values[1]: must be a finite value, got an integer of 401 digits",
        ),
        (
            {"distribution": {"type": "normal", "mean": 0, "std": 10**400}},
            "sweep.parameters[0].distribution.std: must be a finite number, got an integer of 401 digits",
        ),
    ],
    ids=["values", "distribution"],
)
def test_integers_beyond_floating_point_are_refused(tmp_path, parameter, message):
    """JSON has integers of any size; TOML's stop at 64 bits."""
    method = "grid" if "values" in parameter else "lhs"
    doc = {"model": str(NEWMARK), "sampling": {"method": method}, "parameters": [{"path": "loads.0.fy"}]}
    doc["parameters"][0].update(parameter)
    if method == "lhs":
        doc["sampling"]["samples"] = 3
    path = tmp_path / "sweep.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    with pytest.raises(SweepError) as err:
        Sweep.from_file(path)
    assert str(err.value) == message
    p = subprocess.run(
        [sys.executable, "-m", "slipbeam", "sweep", str(path), "--dry-run"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert p.returncode == 3 and p.stderr.startswith(f"error: {path}: {message}\n"), p.stderr


def test_integers_beyond_64_bits_are_written_as_floats(tmp_path):
    s = Sweep(NEWMARK, [{"path": "loads.0.fy", "values": [-1000, -(10**29)]}], outputs=["n_steps"])
    result = run_sweep(s, backend="serial")
    import pyarrow.parquet as pq  # a test extra (pyproject.toml)

    table = pq.read_table(result.write(tmp_path / "out") / "runs.parquet")
    assert str(table.schema.field("loads.0.fy").type) == "double"
    assert table.column("loads.0.fy").to_pylist() == [-1000.0, -1e29]


def test_wide_but_finite_distributions_are_sampled():
    # cov = 1e200: cov² overflows, σ = √(ln(1 + cov²)) does not
    s = Sweep(
        NEWMARK,
        [
            {
                "path": "connection.shear.k",
                "distribution": {"type": "lognormal", "median": 100, "cov": 1e200},
            },
            {"path": "loads.0.fy", "distribution": {"type": "uniform", "low": -8e307, "high": 8e307}},
        ],
        method="lhs",
        samples=50,
        seed=4,
    )
    sigma = s.parameters[0].distribution.sigma
    assert sigma == pytest.approx(np.sqrt(2 * np.log(1e200)), rel=1e-12)
    values = np.array([[row[p.name] for p in s.parameters] for row in s.samples()])
    assert np.isfinite(values).all()
    assert (np.abs(values[:, 1]) <= 8e307).all()


def test_a_distribution_object_is_checked_too():
    with pytest.raises(SweepError, match=r"^sweep\.parameters\[0\]\.distribution: high − low must be finite"):
        Sweep(
            NEWMARK, [{"path": "loads.0.fy", "distribution": Uniform(-1e308, 1e308)}], method="lhs", samples=3
        )


# ---- (18) a --scheduler that is not a Dask scheduler -------------------------------------------------


@pytest.fixture
def server(request) -> Iterator[str]:
    """A server on a loopback port: ``junk`` sends bytes that are no Dask message, ``http`` is a
    web server answering 400 to what it is sent, ``silent`` accepts and says nothing; closed at
    the end of the test."""
    kind = request.param
    stop = threading.Event()
    if kind == "http":

        class Handler(http.server.BaseHTTPRequestHandler):
            def handle(self) -> None:
                self.request.recv(65536)
                self.request.sendall(b"HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n")

        httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        threading.Thread(target=httpd.serve_forever, daemon=True).start()
        yield f"tcp://127.0.0.1:{httpd.server_address[1]}"
        httpd.shutdown()
        httpd.server_close()
        return
    listener = socket.create_server(("127.0.0.1", 0))
    listener.settimeout(0.2)
    held: list[socket.socket] = []

    def serve() -> None:
        while not stop.is_set():
            try:
                conn, _ = listener.accept()
            except (TimeoutError, OSError):
                continue
            held.append(conn)
            if kind == "junk":
                try:
                    conn.sendall(b"\xff" * 64 + b"not a dask message " * 50)
                except OSError:
                    pass

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    yield f"tcp://127.0.0.1:{listener.getsockname()[1]}"
    stop.set()
    thread.join(5)
    for conn in held:
        conn.close()
    listener.close()


def small_sweep_file(tmp_path: Path) -> Path:
    path = tmp_path / "sweep.toml"
    path.write_text(
        f'model = "{NEWMARK.as_posix()}"\n[[parameters]]\npath = "loads.0.fy"\nvalues = [-1e3, -2e3]\n',
        encoding="utf-8",
    )
    return path


@pytest.mark.parametrize("server", ["junk", "http"], indirect=True)
def test_a_server_that_is_not_a_dask_scheduler_exits_4(tmp_path, server):
    import distributed  # noqa: F401  (a test extra: the Dask backend)

    out = tmp_path / "out"
    t0 = time.monotonic()
    p = subprocess.run(
        [sys.executable, "-m", "slipbeam", "sweep", str(small_sweep_file(tmp_path)), "-o", str(out),
         "--scheduler", server, "-q"],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert time.monotonic() - t0 < 30
    assert p.returncode == 4, p.stderr
    lines = p.stderr.splitlines()
    assert lines[0].startswith(f"error: {server} answered, but it is not a Dask scheduler ("), p.stderr
    assert len(lines) == 2 and lines[1].startswith("hint: ") and "Traceback" not in p.stderr
    assert not out.exists()


@pytest.mark.parametrize("server", ["silent"], indirect=True)
def test_a_silent_server_times_out(server, monkeypatch):
    import distributed  # noqa: F401  (a test extra: the Dask backend)

    monkeypatch.setattr("slipbeam.sweep.dask_backend.SCHEDULER_TIMEOUT", 1.0)
    sweep = Sweep(NEWMARK, [{"path": "loads.0.fy", "values": [-1e3]}])
    t0 = time.monotonic()
    with pytest.raises(SchedulerError) as err:
        run_sweep(sweep, scheduler=server)
    assert time.monotonic() - t0 < 10  # 1 s to connect, 2 s for its answer
    assert str(err.value) == (
        f"{server} accepted the connection but did not answer within 3 s: it is not a Dask "
        "scheduler (or a very busy one)"
    )
    assert isinstance(err.value, OSError)


def test_a_closed_port_cannot_be_reached(monkeypatch, tmp_path):
    import distributed  # noqa: F401  (a test extra: the Dask backend)

    monkeypatch.setattr("slipbeam.sweep.dask_backend.SCHEDULER_TIMEOUT", 1.0)
    with socket.create_server(("127.0.0.1", 0)) as s:
        port = s.getsockname()[1]  # closed when the block ends: nothing listens there
    address = f"tcp://127.0.0.1:{port}"
    with pytest.raises(SchedulerError, match=f"^cannot reach the Dask scheduler {address}: "):
        run_sweep(Sweep(NEWMARK, [{"path": "loads.0.fy", "values": [-1e3]}]), scheduler=address)
    from click.testing import CliRunner

    res = CliRunner().invoke(sweep_command, [str(small_sweep_file(tmp_path)), "-o", str(tmp_path / "o"),
                                             "--scheduler", address, "-q"])  # fmt: skip
    assert res.exit_code == 4 and res.stderr.startswith(f"error: cannot reach the Dask scheduler {address}: ")
