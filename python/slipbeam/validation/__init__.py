"""Validation studies: the paper's examples (PI4, CTB1) and the Chapman & Balakrishnan (1964)
beams, run by ``slipbeam validate``, which writes the report ``docs/validation.md``.

Each study module has ``compute()`` (runs the analyses), ``findings(...)`` (the measured numbers
the tests assert on) and ``section(...)`` (the report text, figures and tables).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from slipbeam.validation.common import Section


def sections(progress: Callable[[str], None] = lambda _: None) -> list[Section]:
    """Runs every study and returns its report sections (about half a minute)."""
    from slipbeam.validation import chapman, ctb1, pi4

    out = []
    for name, module in (("PI4", pi4), ("CTB1", ctb1), ("Chapman & Balakrishnan A1–A6", chapman)):
        progress(f"running {name}")
        out.append(module.section(module.compute()))
    return out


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
