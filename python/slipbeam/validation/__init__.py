"""Validation: the paper's examples (PI4, CTB1), the studies of ``studies/`` and the suite of
five test programmes (:mod:`slipbeam.validation.suite`: Chapman & Balakrishnan 1964, Viest et
al. 1952, Slutter & Driscoll 1963, Sheehan, Dai & Lam 2018, Suwaed & Karavasilis 2020), run by
``slipbeam validate``, which writes the report ``docs/validation.md``.

Each study is a data file ``studies/<name>.toml`` (the runs, the published references with their
sources, the values compared and the report text; format: ``docs/validation-studies.md``) read
by the one runner :mod:`slipbeam.validation.runner`; :mod:`slipbeam.validation.chapman` holds the
computations of the Chapman study that cannot be data.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from slipbeam.validation.common import Section


def sections(progress: Callable[[str], None] = lambda _: None) -> list[Section]:
    """Runs every study of ``studies/`` and returns its report sections (the paper's examples,
    the Chapman deep-dive, mesh objectivity, stud fracture; a few minutes)."""
    from slipbeam.validation import runner

    return runner.sections(progress)


def validate(
    outdir: str | Path = "docs",
    progress: Callable[[str], None] = lambda _: None,
    force: bool = False,
    only: Sequence[str] | None = None,
    quick: bool = False,
) -> Path:
    """Runs the validation and writes ``outdir/validation.md`` with ``outdir/validation/``.

    In full (no ``only``, not ``quick``): every study of ``studies/`` and the suite of five test
    programmes in full (:mod:`slipbeam.validation.suite_report`). With ``only`` (programme keys,
    :data:`slipbeam.validation.suite.PROGRAMMES`) or ``quick``: the suite only, those programmes,
    in quick mode if asked (the comparisons without the programmes' extra checks).

    ``force`` replaces a previous report there (:func:`slipbeam.validation.report.write`); a
    folder that cannot take the report, or an unknown programme, is refused before anything runs.
    """
    from slipbeam import __version__
    from slipbeam.validation import report, suite, suite_report

    for key in only or ():
        suite.programme(key)  # ValueError naming the keys
    report.check(outdir, force)
    t0 = time.perf_counter()
    secs = [] if (only or quick) else sections(progress)
    sr = suite_report.run(only, quick, progress)
    secs += suite_report.sections(sr, time.perf_counter() - t0)
    progress("writing the report")
    return report.write(secs, outdir, __version__, force)
