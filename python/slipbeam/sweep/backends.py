"""What every backend shares: the progress count and the outcomes of the runs so far; and the
serial backend, which runs them one after the other in this process.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from slipbeam.sweep.evaluate import RunOutcome, _execute, _Job

ProgressCallback = Callable[[int, int], object]


class _Progress:
    """Counts finished runs and reports them to a callback or as stderr lines."""

    def __init__(self, total: int, progress: bool | ProgressCallback | None) -> None:
        self.total, self.done, self.failed = total, 0, 0
        self.callback: ProgressCallback | None = None
        if callable(progress):
            self.callback = progress
        elif progress:
            self.callback = self._line
        self._last = 0.0

    def __call__(self, outcome: RunOutcome) -> None:
        self.done += 1
        self.failed += outcome[0] != "completed"
        if self.callback is not None:
            self.callback(self.done, self.total)

    def _line(self, done: int, total: int) -> None:
        now = time.monotonic()
        if done == total or now - self._last >= 1.0:
            self._last = now
            print(
                f"sweep: {done}/{total} runs done, {self.failed} not completed", file=sys.stderr, flush=True
            )


@dataclass
class _State:
    """What the backends have done so far; still there when the sweep is interrupted."""

    outcomes: list[RunOutcome | None]
    worker_deaths: list[dict[str, Any]]
    address: str | None = None


def _run_serial(job: _Job, values: list[tuple[Any, ...]], notify: _Progress, state: _State) -> None:
    for i, v in enumerate(values):
        outcome = _execute(job, v)
        state.outcomes[i] = outcome
        notify(outcome)
