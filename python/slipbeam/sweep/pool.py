"""The ``process`` backend: a local pool of worker processes of its own, which die with the
sweep's process (``PR_SET_PDEATHSIG``, a parent watch), and which runs again the run of a
worker that died.
"""

from __future__ import annotations

import collections
import ctypes
import importlib
import multiprocessing
import os
import signal
import sys
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from slipbeam import outdir as _outdir
from slipbeam.sweep.backends import _Progress, _State
from slipbeam.sweep.evaluate import RunOutcome, _execute, _Job


def _mp_context(name: str | None) -> multiprocessing.context.BaseContext:
    """fork on Linux when no other thread is running (fast, and safe then); else forkserver or
    spawn (these re-import ``__main__``: scripts need ``if __name__ == "__main__":``)."""
    if name is not None:
        return multiprocessing.get_context(name)
    methods = multiprocessing.get_all_start_methods()
    if sys.platform.startswith("linux") and threading.active_count() == 1 and "fork" in methods:
        return multiprocessing.get_context("fork")
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


#: How often a run is started before it is recorded as failed when the worker process running
#: it dies (the out-of-memory killer, a crash): a run lost once is run again in a new worker.
MAX_ATTEMPTS = 2
#: Seconds the workers get to exit once the runs are done, before they are terminated.
_STOP_GRACE = 5.0
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def _watch_parent(driver_pid: int) -> None:
    """Makes this worker die with the process that runs the sweep, even when that one is killed
    (SIGKILL, the out-of-memory killer): on Linux the kernel sends SIGKILL to the worker when its
    parent exits (``prctl(PR_SET_PDEATHSIG)``; with forkserver the parent is the fork server,
    which exits with the sweep's process); elsewhere, and also on Linux, a thread checks every
    second that the sweep's process is still there (the core lets other threads run)."""
    parent = os.getppid()
    # a worker of the fork server holds a copy of the end of the pipe whose closing tells the
    # fork server that the sweep's process is gone: without it the server outlives the sweep
    # (and its workers, whose parent it is, with it)
    server = getattr(sys.modules.get("multiprocessing.forkserver"), "_forkserver", None)
    fd = getattr(server, "_forkserver_alive_fd", None)
    if isinstance(fd, int):
        try:
            os.close(fd)
        except OSError:
            pass
        server._forkserver_alive_fd = None  # type: ignore[union-attr]
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - no libc prctl
            pass
    if not _outdir.process_alive(driver_pid):  # it died before prctl took effect
        os._exit(1)

    def poll() -> None:
        while True:
            time.sleep(1.0)
            if os.getppid() != parent or not _outdir.process_alive(driver_pid):
                os._exit(1)

    threading.Thread(target=poll, name="slipbeam-parent-watch", daemon=True).start()


def _worker_main(conn: Any, job: _Job, driver_pid: int) -> None:
    """A worker of the process pool: runs the samples it is sent, ``(run, values)``, one at a
    time, and sends back ``(run, outcome)``; stops on ``None`` or when the pipe closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is for the sweep's process: it stops us
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the handler a forked worker inherits
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _outdir.INTERRUPTS)  # held while the pool started us
    _watch_parent(driver_pid)
    # the workers are the sweep's parallelism: each analysis on one thread (the core evaluates
    # the elements of large models on RAYON_NUM_THREADS threads; a forked worker runs serially
    # anyway, the core does not use a thread pool it did not start in this process)
    os.environ.setdefault("RAYON_NUM_THREADS", "1")
    none = tuple(None for _ in job.outputs)
    while True:
        try:
            task = conn.recv()
        except (EOFError, OSError):
            return
        if task is None:
            return
        run, values = task
        try:
            outcome = _execute(job, values)
        except BaseException as exc:  # whatever it is, it is this run's failure
            outcome = ("failed", f"{type(exc).__name__}: {exc}", none)
        try:
            conn.send((run, outcome))
        except (EOFError, OSError):
            return
        except Exception as exc:  # an output that cannot be pickled
            conn.send((run, ("failed", f"sending the outputs: {type(exc).__name__}: {exc}", none)))


def _how_it_died(exitcode: int | None) -> str:
    """``killed by SIGKILL (signal 9, e.g. the out-of-memory killer)``, ``exited with code 1``."""
    if exitcode is None:
        return "stopped answering"
    if exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = "an unknown signal"
        text = f"killed by {name} (signal {-exitcode}"
        return text + (", e.g. the out-of-memory killer)" if -exitcode == signal.SIGKILL else ")")
    return f"exited with code {exitcode}"


_TIMES = {1: "once", 2: "twice"}


def _lost_reason(hows: Sequence[str]) -> str:
    times = _TIMES.get(len(hows), f"{len(hows)} times")
    return f"the worker process running it died {times}: {'; '.join(dict.fromkeys(hows))}"


@dataclass
class _Worker:
    process: Any  # multiprocessing.process.BaseProcess
    conn: Any  # multiprocessing.connection.Connection
    run: int | None = None


class _Pool:
    """The local process pool: worker processes that each run one sample at a time, sent over
    a pipe. The pool knows which run each worker has, so a worker that dies (the out-of-memory
    killer, a crash) loses that run only: a new worker takes its place and the run is run again,
    up to :data:`MAX_ATTEMPTS` times; the other workers go on undisturbed. An interrupt
    terminates the workers at once."""

    def __init__(self, job: _Job, values: list[tuple[Any, ...]], state: _State, notify: _Progress, ctx: Any):
        self.job, self.values, self.state, self.notify, self.ctx = job, values, state, notify, ctx
        self.workers: list[_Worker] = []
        self.todo: collections.deque[int] = collections.deque(range(len(values)))
        self.lost: dict[int, list[str]] = {}
        self.none = tuple(None for _ in job.outputs)

    def start(self) -> _Worker:
        parent_end, child_end = self.ctx.Pipe()
        process = self.ctx.Process(
            target=_worker_main,
            args=(child_end, self.job, os.getpid()),
            name="slipbeam-sweep-worker",
            daemon=True,
        )
        with _outdir.signals_blocked():  # the worker is in the list before an interrupt can be raised
            try:
                process.start()
            finally:
                child_end.close()
            worker = _Worker(process, parent_end)
            self.workers.append(worker)
        return worker

    def give(self, worker: _Worker) -> None:
        """Sends the next run to ``worker`` (a worker found dead first is replaced, free)."""
        while self.todo:
            if worker.process.exitcode is not None:  # died while idle: no run lost
                worker = self._replace(worker)
                continue
            run = self.todo.popleft()
            worker.run = run
            try:
                worker.conn.send((run, self.values[run]))
            except (EOFError, OSError):
                pass  # it died: seen by wait() on its sentinel
            return

    def _replace(self, worker: _Worker) -> _Worker:
        worker.process.join(1.0)
        worker.conn.close()
        self.workers.remove(worker)
        return self.start()

    def died(self, worker: _Worker) -> None:
        run = worker.run
        worker.process.join(1.0)
        how = _how_it_died(worker.process.exitcode)
        worker.conn.close()
        self.workers.remove(worker)
        if run is not None:
            self.state.worker_deaths.append({"run": run, "how": how})
            hows = self.lost.setdefault(run, [])
            hows.append(how)
            if len(hows) >= MAX_ATTEMPTS:
                outcome: RunOutcome = ("failed", _lost_reason(hows), self.none)
                self.state.outcomes[run] = outcome
                self.notify(outcome)
            else:
                self.todo.appendleft(run)
        if self.todo:
            try:
                self.give(self.start())
            except OSError:  # cannot start a process now: go on with the others
                if not self.workers:
                    raise

    def run(self, n: int) -> None:
        wait = importlib.import_module("multiprocessing.connection").wait
        for _ in range(n):
            self.start()
        for w in list(self.workers):
            self.give(w)
        while True:
            busy = [w for w in self.workers if w.run is not None]
            if not busy:
                return
            ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy]))
            for w in busy:
                if w.conn in ready:
                    try:
                        run, outcome = w.conn.recv()
                    except (EOFError, OSError):  # it died while sending
                        self.died(w)
                        continue
                    w.run = None
                    self.state.outcomes[run] = outcome
                    self.notify(outcome)
                    self.give(w)
                elif w.process.sentinel in ready:
                    self.died(w)

    def stop(self, graceful: bool) -> None:
        """Ends every worker: asked to exit (``graceful``, after the last run), else terminated
        at once (an interrupt: their current runs are abandoned); SIGKILL for any that lingers."""
        with _outdir.signals_blocked():
            if graceful:
                for w in self.workers:
                    try:
                        w.conn.send(None)
                    except (EOFError, OSError):
                        pass
                deadline = time.monotonic() + _STOP_GRACE
                for w in self.workers:
                    w.process.join(max(0.0, deadline - time.monotonic()))
            for w in self.workers:
                if w.process.exitcode is None:
                    w.process.terminate()
            for w in self.workers:
                w.process.join(2.0)
                if w.process.exitcode is None:
                    w.process.kill()
                    w.process.join()
                w.conn.close()
            self.workers.clear()


def _run_process(
    job: _Job,
    values: list[tuple[Any, ...]],
    workers: int | None,
    notify: _Progress,
    mp_context: str | None,
    state: _State,
) -> None:
    if not values:
        return
    n = max(1, min(workers or os.cpu_count() or 1, len(values)))
    pool = _Pool(job, values, state, notify, _mp_context(mp_context))
    graceful = False
    try:
        pool.run(n)
        graceful = True
    finally:
        pool.stop(graceful)
