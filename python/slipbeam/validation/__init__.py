"""Validation studies: the paper's examples (PI4, CTB1) and the Chapman & Balakrishnan (1964)
beams, run by ``slipbeam validate``, which writes the report ``docs/validation.md``.

Each study is a data file ``studies/<name>.toml`` (the runs, the published references with their
sources, the values compared and the report text; format: ``docs/validation-studies.md``) read
by the one runner :mod:`slipbeam.validation.runner`; :mod:`slipbeam.validation.chapman` holds the
computations of the Chapman study that cannot be data.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from slipbeam.validation.common import Section


def sections(progress: Callable[[str], None] = lambda _: None) -> list[Section]:
    """Runs every study and returns its report sections (about half a minute)."""
    from slipbeam.validation import runner

    return runner.sections(progress)


def validate(
    outdir: str | Path = "docs", progress: Callable[[str], None] = lambda _: None, force: bool = False
) -> Path:
    """Runs all studies and writes ``outdir/validation.md`` with ``outdir/validation/``.

    ``force`` replaces a previous report there (:func:`slipbeam.validation.report.write`); a
    folder that cannot take the report is refused before anything runs.
    """
    from slipbeam import __version__
    from slipbeam.validation import report

    report.check(outdir, force)
    secs = sections(progress)
    progress("writing the report")
    return report.write(secs, outdir, __version__, force)
