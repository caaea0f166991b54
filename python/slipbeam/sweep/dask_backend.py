"""The ``dask`` backend: a Dask cluster, given by its scheduler or a temporary local one, and
the check that an address given is a Dask scheduler (:class:`SchedulerError`).
"""

from __future__ import annotations

import asyncio
import importlib
import os
import threading
from typing import Any

from slipbeam.sweep.backends import _Progress, _State
from slipbeam.sweep.evaluate import _execute, _Job


class SchedulerError(OSError):
    """The Dask scheduler cannot be reached, or what answers at its address is not one; the
    message names the address."""


#: Seconds to connect to a Dask scheduler given by its address and to hear its answer.
SCHEDULER_TIMEOUT = 10.0


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    line = text[0] if text else ""
    line = line if len(line) <= 200 else line[:199] + "…"
    return f"{type(exc).__name__}: {line}" if line else type(exc).__name__


def _probe_scheduler(address: str, timeout: float) -> None:
    """Connects to ``address`` and asks it who it is, all within ``timeout`` seconds; raises
    :class:`SchedulerError` unless a Dask scheduler answers. (``distributed.Client`` alone waits
    forever for a server that accepts the connection and says nothing, and lets the errors of
    one that answers something else through: a 3 EiB allocation for an HTTP reply.)"""
    connect = importlib.import_module("distributed.comm").connect
    result: dict[str, Any] = {}

    async def ask() -> Any:
        comm = await connect(address, timeout=timeout)
        try:
            await comm.write({"op": "identity", "reply": True})
            return await comm.read()
        finally:
            comm.abort()

    budget = timeout + 2.0  # connect() gives up after `timeout`; its handshake never does

    def probe() -> None:
        try:
            result["identity"] = asyncio.run(asyncio.wait_for(ask(), budget))
        except asyncio.TimeoutError:
            result["silent"] = True
        except BaseException as exc:  # reported below, whatever it is
            result["error"] = exc

    thread = threading.Thread(target=probe, name="slipbeam-scheduler-probe", daemon=True)
    thread.start()
    thread.join(budget + 3.0)
    if thread.is_alive() or result.get("silent"):
        raise SchedulerError(
            f"{address} accepted the connection but did not answer within {budget:g} s: it is not "
            "a Dask scheduler (or a very busy one)"
        )
    exc = result.get("error")
    if isinstance(exc, OSError):
        raise SchedulerError(f"cannot reach the Dask scheduler {address}: {_first_line(exc)}")
    if exc is not None:
        raise SchedulerError(f"{address} answered, but it is not a Dask scheduler ({_first_line(exc)})")
    identity = result.get("identity")
    kind = identity.get("type") if isinstance(identity, dict) else None
    if kind != "Scheduler":
        got = f"a Dask {kind}" if isinstance(kind, str) else f"{type(identity).__name__} {identity!r:.80}"
        raise SchedulerError(f"{address} answered, but it is not a Dask scheduler (it is {got})")


def _run_dask(
    job: _Job,
    values: list[tuple[Any, ...]],
    scheduler: Any,
    workers: int | None,
    notify: _Progress,
    state: _State,
) -> None:
    try:
        distributed = importlib.import_module("distributed")
    except ModuleNotFoundError:
        raise ImportError(
            "the dask backend needs dask.distributed: pip install 'dask[distributed]'"
        ) from None
    owned: list[Any] = []  # what we opened and must close
    try:
        if scheduler is None:
            cluster = distributed.LocalCluster(
                n_workers=workers or os.cpu_count() or 1,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
            )
            owned.append(cluster)
            client = distributed.Client(cluster)
            owned.insert(0, client)
        elif isinstance(scheduler, distributed.Client):
            client = scheduler
        elif isinstance(scheduler, str):
            _probe_scheduler(scheduler, SCHEDULER_TIMEOUT)
            try:
                client = distributed.Client(scheduler, timeout=f"{SCHEDULER_TIMEOUT}s")
            except (OSError, ValueError, MemoryError) as exc:
                raise SchedulerError(
                    f"cannot connect to the Dask scheduler {scheduler}: {_first_line(exc)}"
                ) from None
            owned.append(client)
        elif hasattr(scheduler, "scheduler_address"):  # a LocalCluster or another cluster object
            client = distributed.Client(scheduler)
            owned.append(client)
        else:
            raise TypeError(
                "scheduler must be an address (tcp://...), a distributed.Client or a cluster, "
                f"got {scheduler!r}"
            )
        state.address = str(client.scheduler.address)
        job_future = client.scatter(job, broadcast=True, hash=False)
        futures = client.map(_execute, [job_future] * len(values), values, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for fut in distributed.as_completed(futures):
                try:
                    outcome = fut.result()
                except Exception as exc:  # a worker died or the task could not run
                    none = tuple(None for _ in job.outputs)
                    outcome = ("failed", f"dask: {type(exc).__name__}: {exc}", none)
                state.outcomes[index[fut.key]] = outcome
                notify(outcome)
        except BaseException:
            client.cancel(futures)
            raise
    finally:
        for thing in owned:
            thing.close()
