"""The progress bar of ``Model.run(progress=True)`` and ``slipbeam.resume(..., progress=True)``:
tqdm's, which draws a widget in a Jupyter notebook (with ipywidgets) and a text bar elsewhere.

The bar runs from 0 to 100 % of the path (the ``fraction`` of the progress callback: the control
over its target; with construction stages, over the whole run) and shows the converged steps and
the load factor of the last one.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

Callback = Callable[[int, float, int, float], object]


@contextmanager
def bar(progress: Callback | bool | None) -> Iterator[Callback | None]:
    """The callback to give the core: ``progress`` itself when it is a callable or None (False),
    a tqdm bar's when it is True (closed when the block ends, however it ends)."""
    if progress is None or progress is False:
        yield None
        return
    if progress is True:
        from tqdm.auto import tqdm

        shown = tqdm(total=100.0, unit="%", bar_format="{l_bar}{bar}| {n:.0f}/100 % [{elapsed}{postfix}]")
        try:
            yield _updater(shown)
        finally:
            shown.close()
        return
    if not callable(progress):
        raise TypeError(f"progress: expected a callable, True or None, got {type(progress).__name__}")
    yield progress


def _updater(shown: Any) -> Callback:
    def update(step: int, load_factor: float, iterations: int, fraction: float) -> None:
        shown.set_postfix_str(f"{step} steps, λ = {load_factor:.6g}", refresh=False)
        shown.update(max(0.0, min(100.0, 100.0 * fraction)) - shown.n)

    return update
