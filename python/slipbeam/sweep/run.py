"""Running a sweep, :func:`run_sweep`: the backend chosen, every run executed, the rows
gathered in run order, and :class:`SweepInterrupted` on an interrupt.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import Any

from slipbeam.sweep.backends import ProgressCallback, _Progress, _run_serial, _State
from slipbeam.sweep.dask_backend import _run_dask
from slipbeam.sweep.document import Sweep
from slipbeam.sweep.pool import _run_process
from slipbeam.sweep.result import SweepResult

#: Where the runs are executed.
BACKENDS = ("process", "serial", "dask")


class SweepInterrupted(KeyboardInterrupt):
    """Raised by :func:`run_sweep` on Ctrl-C (and on SIGTERM in ``slipbeam sweep``); a
    ``KeyboardInterrupt``.

    Attributes
    ----------
    result : SweepResult
        Every run: those that finished, and the others with status ``not_run``;
        ``result.complete`` is False (unless the interrupt came after the last run), and
        :meth:`SweepResult.write` records it in ``sweep.json`` (``"complete": false``).
    """

    def __init__(self, result: SweepResult) -> None:
        super().__init__("the sweep was interrupted")
        self.result = result


#: ``reason`` of the runs an interrupt left without a result.
NOT_RUN = "not run: the sweep was interrupted"


def run_sweep(
    sweep: Sweep | str | Path,
    backend: str | None = None,
    workers: int | None = None,
    scheduler: Any = None,
    progress: bool | ProgressCallback | None = None,
    *,
    mp_context: str | None = None,
) -> SweepResult:
    """Runs every sample of a sweep.

    Parameters
    ----------
    sweep : Sweep, str or Path
        The sweep, or a sweep file.
    backend : {"process", "serial", "dask"}, optional
        ``process`` (default): a local pool of worker processes; ``serial``: in this process,
        one run after the other; ``dask``: a Dask cluster (``scheduler``), or a temporary
        ``distributed.LocalCluster`` when no scheduler is given. Giving ``scheduler`` implies
        ``dask``.
    workers : int, optional
        Processes of the pool or of the temporary local cluster (default: the CPU count; never
        more than the runs). Not for an existing Dask cluster.
    scheduler : str, distributed.Client or cluster, optional
        Scheduler address (``tcp://host:8786``), a connected client (left open) or a cluster
        object such as ``LocalCluster``. The workers need slipbeam installed.
    progress : bool or callable, optional
        ``True``: a line on stderr now and then; a callable: ``progress(done, total)`` after every
        run; ``None``/``False``: silent.
    mp_context : {"fork", "forkserver", "spawn"}, optional
        Start method of the process pool (default: fork on Linux when this process runs a single
        thread, else forkserver or spawn).

    Returns
    -------
    SweepResult
        One row per run, ordered by run index; identical whatever the backend and workers.

    Raises
    ------
    ValueError
        If the backend options contradict each other.
    ImportError
        If the dask backend is asked for and ``distributed`` is not installed.
    SchedulerError
        (an ``OSError``) If the Dask scheduler at the address given cannot be reached within
        :data:`SCHEDULER_TIMEOUT` seconds or what answers there is not a Dask scheduler.
    SweepInterrupted
        (a ``KeyboardInterrupt``) On Ctrl-C: pending runs are cancelled, the pool's workers are
        terminated; ``.result`` holds the runs that finished.
    """
    if not isinstance(sweep, Sweep):
        sweep = Sweep.from_file(sweep)
    if backend is None:
        backend = "dask" if scheduler is not None else "process"
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if scheduler is not None and backend != "dask":
        raise ValueError(f"a scheduler is for the dask backend, not {backend!r}")
    if workers is not None and (not isinstance(workers, int) or isinstance(workers, bool) or workers < 1):
        raise ValueError(f"workers must be a whole number ≥ 1, got {workers!r}")
    if workers is not None and scheduler is not None:
        raise ValueError("workers is set by the Dask cluster itself; give either workers or a scheduler")
    if workers is not None and backend == "serial":
        raise ValueError("the serial backend runs in this process: workers does not apply")
    job, values = sweep._job(), list(sweep._values)
    notify = _Progress(len(values), progress)
    state = _State([None] * len(values), [])
    interrupted = False
    start = time.perf_counter()
    try:
        if backend == "serial":
            _run_serial(job, values, notify, state)
        elif backend == "process":
            _run_process(job, values, workers, notify, mp_context, state)
        else:
            _run_dask(job, values, scheduler, workers, notify, state)
    except KeyboardInterrupt:
        interrupted = True
    elapsed = time.perf_counter() - start
    none = tuple(None for _ in sweep.outputs)
    rows = []
    for i, (vals, outcome) in enumerate(zip(values, state.outcomes, strict=True)):
        status, reason, outs = outcome if outcome is not None else ("not_run", NOT_RUN, none)
        row: dict[str, Any] = {"run": i}
        row.update({p.name: v for p, v in zip(sweep.parameters, vals, strict=True)})
        row.update(status=status, reason=reason)
        row.update(zip(sweep.outputs, outs, strict=True))
        rows.append(row)
    if backend == "process":
        n_workers: int | None = max(1, min(workers or os.cpu_count() or 1, len(values)))
    else:
        n_workers = workers if backend == "dask" else 1
    result = SweepResult(
        sweep,
        rows,
        backend,
        n_workers,
        state.address,
        elapsed,
        complete=all(o is not None for o in state.outcomes),
        worker_deaths=state.worker_deaths,
    )
    if interrupted:
        raise SweepInterrupted(result) from None
    return result
