"""The validation suite's report: runs the programmes of :mod:`slipbeam.validation.suite` and
turns their comparisons into report sections (:class:`slipbeam.validation.common.Section`):
one summary (errors per quantity over all beams, the accuracy targets, predicted against
measured ultimate loads on the 45° line, the run time) and one section per programme (a table
per beam, every comparison as CSV, the curves, the discussion written from the runs).

**The statistics.** An error is (predicted − measured)/measured. Per quantity: the number of
comparisons, the mean absolute error and the worst case, over the comparisons with a prediction
(a state the model did not reach is counted apart as "not reached") and without the lower
bounds (a test stopped before failure: checked as predicted ≥ measured, shown, not averaged).

**The accuracy targets** (issue 22), checked on these numbers by ``tests/test_validation_suite.py``:
the elastic stiffness within 10 % for every beam with an elastic curve; the ultimate load within
15 % for every beam with a measured ultimate, their mean absolute error ≤ 8 %, and at least the
measured load where a test was stopped before failure; the Sheehan deflections and end slips
within 15 % at every load level.
"""

from __future__ import annotations

import importlib
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from slipbeam.validation import connectors
from slipbeam.validation.common import Figure, Section
from slipbeam.validation.suite import PROGRAMMES, QUANTITIES, BeamResult, Comparison, Programme, programme

#: Stiffness target: |error| ≤ 10 % for every beam with an elastic curve.
STIFFNESS_BOUND = 0.10
#: Ultimate target: |error| ≤ 15 % for every beam with a measured ultimate ...
ULTIMATE_BOUND = 0.15
#: ... and their mean absolute error ≤ 8 %.
ULTIMATE_MEAN_BOUND = 0.08
#: Sheehan: deflection and end slip within 15 % at every load level.
SHEEHAN_BOUND = 0.15


@dataclass
class SuiteRun:
    """The runs of the suite: per programme key its beams, and its run time [s]."""

    results: dict[str, list[BeamResult]]
    seconds: dict[str, float]
    quick: bool

    def rows(self) -> list[BeamResult]:
        """Every beam, in programme order."""
        return [r for rows in self.results.values() for r in rows]


def run(
    only: Sequence[str] | None = None, quick: bool = False, progress: Callable[[str], None] = lambda _: None
) -> SuiteRun:
    """Runs the programmes ``only`` (keys; all if None) in ``quick`` mode or in full."""
    chosen = [programme(k) for k in only] if only else list(PROGRAMMES)
    results: dict[str, list[BeamResult]] = {}
    seconds: dict[str, float] = {}
    for p in PROGRAMMES:
        if p not in chosen:
            continue
        progress(f"suite: {p.title}")
        t0 = time.perf_counter()
        results[p.key] = importlib.import_module(p.module).suite(quick)
        seconds[p.key] = time.perf_counter() - t0
    return SuiteRun(results, seconds, quick)


# ----------------------------------------------------------------------------- statistics
def counted(rows: Sequence[BeamResult], quantity: str) -> list[tuple[BeamResult, Comparison]]:
    """The comparisons of ``quantity`` that enter the statistics (predicted, not a bound)."""
    return [(r, c) for r in rows for c in r.get(quantity) if c.error is not None and not c.lower_bound]


def stats(rows: Sequence[BeamResult]) -> dict[str, dict[str, Any]]:
    """Per quantity: ``n``, ``mean_abs`` (fraction), ``worst`` (beam, level, error) or None,
    ``not_reached`` (comparisons the model did not reach) and ``bounds`` (lower bounds)."""
    out: dict[str, dict[str, Any]] = {}
    for q in QUANTITIES:
        pairs = counted(rows, q)
        errors = [c.error for _, c in pairs if c.error is not None]
        worst = max(pairs, key=lambda rc: abs(rc[1].error or 0.0)) if pairs else None
        out[q] = {
            "n": len(pairs),
            "mean_abs": float(np.mean(np.abs(errors))) if errors else None,
            "worst": None if worst is None else (worst[0].beam, worst[1].level, worst[1].error),
            "not_reached": sum(1 for r in rows for c in r.get(q) if c.predicted is None),
            "bounds": sum(1 for r in rows for c in r.get(q) if c.lower_bound),
        }
    return out


def targets(rows: Sequence[BeamResult]) -> list[dict[str, Any]]:
    """The accuracy targets of the module docstring: per target its ``name``, ``bound``, the
    ``values`` checked ((beam, level, error), ...), ``misses`` (those outside) and ``met``."""

    def target(name: str, bound: float, values: list[tuple[str, str, float | None]]) -> dict[str, Any]:
        misses = [v for v in values if v[2] is None or abs(v[2]) > bound]
        return {"name": name, "bound": bound, "values": values, "misses": misses, "met": not misses}

    stiff = [(r.beam, c.level, c.error) for r in rows for c in r.get("stiffness")]
    ult = [(r.beam, c.level, c.error) for r in rows for c in r.get("ultimate") if not c.lower_bound]
    bounds = [
        (r.beam, f"{c.level} (lower bound)", c.error)
        for r in rows
        for c in r.get("ultimate")
        if c.lower_bound
    ]
    errs = [abs(e) for _, _, e in ult if e is not None]
    mean = float(np.mean(errs)) if errs else math.nan
    sheehan = [
        (r.beam, f"{c.quantity} {c.level}", c.error)
        for r in rows
        if r.programme == "sheehan"
        for c in r.comparisons
        if c.quantity in ("deflection", "slip")
    ]
    out = [
        target("elastic stiffness, every beam with an elastic curve", STIFFNESS_BOUND, stiff),
        target("ultimate load, every beam with a measured ultimate", ULTIMATE_BOUND, ult),
        {
            "name": "ultimate load, a test stopped before failure: predicted ≥ measured",
            "bound": 0.0,
            "values": bounds,
            "misses": [v for v in bounds if v[2] is None or v[2] < 0.0],
            "met": all(v[2] is not None and v[2] >= 0.0 for v in bounds),
        },
        {
            "name": "ultimate load, mean absolute error",
            "bound": ULTIMATE_MEAN_BOUND,
            "values": [("all", f"{len(errs)} beams", mean)],
            "misses": [] if mean <= ULTIMATE_MEAN_BOUND else [("all", f"{len(errs)} beams", mean)],
            "met": mean <= ULTIMATE_MEAN_BOUND,
        },
    ]
    if sheehan:
        out.append(target("Sheehan deflection and end slip, every load level", SHEEHAN_BOUND, sheehan))
    return out


# ----------------------------------------------------------------------------- formatting
def _num(v: float, unit_scale: float) -> str:
    x = v / unit_scale
    return f"{x:.3g}" if abs(x) < 100 else f"{x:.0f}"


def value(c: Comparison, v: float | None) -> str:
    """A value in the report's SI unit, with the programme's US (or imperial) unit beside."""
    if v is None:
        return "not reached"
    unit, scale = QUANTITIES[c.quantity]
    text = f"{_num(v, scale)} {unit}"
    if c.us is not None:
        text += f" ({_num(v, c.us[1])} {c.us[0]})"
    return text


def pct(e: float | None) -> str:
    return "—" if e is None else f"{100.0 * e:+.1f}"


def _cell(cs: list[Comparison]) -> tuple[str, str, str]:
    """Test, model, error of a once-per-beam quantity (— when not measured)."""
    if not cs:
        return "—", "—", "—"
    c = cs[0]
    mark = "≥ " if c.lower_bound else ""
    return (
        mark + value(c, c.measured),
        value(c, c.predicted),
        pct(c.error) + (" (bound)" if c.lower_bound else ""),
    )


def _levels(cs: list[Comparison]) -> str:
    """n, mean |error| and the worst of a per-level quantity."""
    if not cs:
        return "—"
    errs = [c.error for c in cs if c.error is not None]
    missing = len(cs) - len(errs)
    if not errs:
        return f"{len(cs)} levels, none reached"
    worst = max(cs, key=lambda c: abs(c.error) if c.error is not None else -1.0)
    mean = 100 * float(np.mean(np.abs(errs)))
    text = f"{len(errs)}: mean {mean:.1f} %, worst {pct(worst.error)} % at {worst.level}"
    return text + (f"; {missing} not reached" if missing else "")


def beam_table(rows: Sequence[BeamResult]) -> str:
    """The per-beam Markdown table of one programme."""
    head = (
        "| beam | K test | K model | err % | P_y test | P_y model | err % | P_u test | P_u model | err % "
        "| deflection (levels) | slip (levels) | run |"
    )
    lines = [head, "|" + "---|" * 13]
    for r in rows:
        cells = [r.beam]
        for q in ("stiffness", "first_yield", "ultimate"):
            cells.extend(_cell(r.get(q)))
        cells.append(_levels(r.get("deflection")))
        cells.append(_levels(r.get("slip")))
        cells.append(("" if r.completed else "**stopped**: ") + r.stopped.split(":")[0][:60])
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def comparison_rows(rows: Sequence[BeamResult]) -> tuple[list[str], list[list[Any]]]:
    """Every comparison as a CSV table (SI: N, mm, N/mm)."""
    header = ["programme", "beam", "quantity", "level", "measured", "predicted", "error", "lower_bound"]
    out = [
        [r.programme, r.beam, c.quantity, c.level, c.measured, c.predicted, c.error, c.lower_bound]
        for r in rows
        for c in r.comparisons
    ]
    return header, out


def _curves(rows: Sequence[BeamResult]) -> Callable[[Any], None]:
    def draw(ax: Any) -> None:
        w_max = max(float(np.max(r.measured.deflection)) for r in rows)
        for i, r in enumerate(rows):
            color = f"C{i % 10}"
            m, p = r.measured, r.predicted
            ax.plot(m.deflection, m.load / m.load_scale, "o", ms=3, color=color, label=f"{r.beam} test")
            keep = p.deflection <= 1.6 * w_max
            ax.plot(p.deflection[keep], p.load[keep] / p.load_scale, "-", lw=1, color=color)
        ax.set_xlim(0.0, 1.6 * w_max)
        ax.set_xlabel("deflection [mm]")
        ax.set_ylabel(rows[0].measured.load_label)
        ax.legend(fontsize=6, ncol=2)

    return draw


def _ultimate_figure(rows: Sequence[BeamResult]) -> Callable[[Any], None]:
    def draw(ax: Any) -> None:
        keys = [p.key for p in PROGRAMMES]
        top = 0.0
        for r in rows:
            for c in r.get("ultimate"):
                if c.predicted is None:
                    continue
                i = keys.index(r.programme)
                x, y = c.measured / 1e3, c.predicted / 1e3
                top = max(top, x, y)
                label = f"{programme(r.programme).title}" + (
                    " (test stopped: bound)" if c.lower_bound else ""
                )
                ax.plot(x, y, "^" if c.lower_bound else "o", color=f"C{i}", label=label)
        top *= 1.1
        ax.plot([0, top], [0, top], "k-", lw=0.8)
        for f in (1 - ULTIMATE_BOUND, 1 + ULTIMATE_BOUND):
            ax.plot([0, top], [0, f * top], "k:", lw=0.6)
        handles, labels = ax.get_legend_handles_labels()
        unique = dict(zip(labels, handles, strict=True))
        ax.legend(unique.values(), unique.keys(), fontsize=6)
        ax.set_xlim(0, top)
        ax.set_ylim(0, top)
        ax.set_aspect("equal")
        ax.set_xlabel("measured ultimate load [kN]")
        ax.set_ylabel("predicted ultimate load [kN]")

    return draw


RULES = f"""**The rule per connector kind** (`slipbeam.validation.connectors`, one function per kind; no
beam and no programme in them; `tests/test_validation_rule.py`):

* **studs** (`stud`): a measured push-out backbone → `multilinear` through it, then the push-out
  ultimate at {connectors.ULTIMATE_SLIP:g} mm (EN 1994-1-1 §6.6.1.1(5)); only a stiffness k and
  the ultimate → `elastic_plastic`; only the ultimate → Ollgaard et al. (1971), β = 18 /in,
  α = 0.4. Uplift `tension_plastic`, k_v = {connectors.STUD_UPLIFT_K / 1e3:g} kN/mm, V_u = ACI 318
  pull-out (a headed stud) or the shank's tensile strength (an L-stud); contact against
  penetration.
* **channels** (`channel`): `multilinear` through the push-out loads, then the push-out ultimate at
  {connectors.ULTIMATE_SLIP:g} mm; uplift a stiff bilateral spring ({connectors.STIFF_UPLIFT_K:.0e} N/mm).
* **friction bolts** (`friction_bolt`): linear to the friction load with the geometric mean of the
  measured initial stiffnesses, then the push-out's fitted bearing curve to its slip capacity;
  uplift the stiff spring.

Every other value of a beam comes from its programme's rule (each programme's section and module
docstring): materials from the measured strengths, documented defaults for what was not measured,
unshored beams built in stages. Every run to failure uses displacement control with the line
search and ends at a 10 % load drop after the peak, at the rule's deflection target, or where the
tension steel has reached f_u (no strength left)."""


def summary_section(sr: SuiteRun, total: float | None = None) -> Section:
    """The overall section: statistics, targets, the 45° figure, run times (``total``: the whole
    validation's wall time [s], if more than the suite ran)."""
    rows = sr.rows()
    st = stats(rows)
    lines = [
        f"{len(sr.results)} of the {len(PROGRAMMES)} programmes of published tests "
        "(`python/slipbeam/validation/data/`: copies of `shared/data/experiments/` and "
        f"`chapman1964.json`), {len(rows)} beams, each modelled by its programme's rule, fixed before "
        "the comparison and the same for every beam. Errors are (model − test)/test. "
        + ("Quick mode: the comparisons only. " if sr.quick else "")
        + "Lengths in mm and forces in kN, with the programme's own units in brackets.",
        "",
        RULES,
        "",
        "| quantity | comparisons | mean abs. error [%] | worst [%] (beam, where) | not reached "
        "| lower bounds |",
        "|---|---|---|---|---|---|",
    ]
    for q, s in st.items():
        worst = (
            "—" if s["worst"] is None else f"{pct(s['worst'][2])} ({s['worst'][0]}, {s['worst'][1] or '—'})"
        )
        mean = "—" if s["mean_abs"] is None else f"{100 * s['mean_abs']:.1f}"
        lines.append(f"| {q} | {s['n']} | {mean} | {worst} | {s['not_reached']} | {s['bounds']} |")
    lines += [
        "",
        "**The accuracy targets** (issue 22):",
        "",
        "| target | bound | met | outside |",
        "|---|---|---|---|",
    ]
    tg = targets(rows)
    for t in tg:
        outside = ", ".join(f"{b} {lvl} {pct(e)} %".replace("  ", " ") for b, lvl, e in t["misses"]) or "—"
        lines.append(
            f"| {t['name']} | {100 * t['bound']:.0f} % | {'yes' if t['met'] else '**no**'} | {outside} |"
        )
    suite_total = sum(sr.seconds.values())
    lines += [
        "",
        "{fig:suite_ultimate}",
        "",
        f"Run time ({'quick' if sr.quick else 'full'} mode, this machine): "
        + ", ".join(f"{programme(k).title} {s:.0f} s" for k, s in sr.seconds.items())
        + f"; {suite_total:.0f} s for the suite"
        + ("." if total is None else f", {total:.0f} s for the whole validation."),
    ]
    ult_rows = [r for r in rows if r.get("ultimate")]
    figures = (
        [
            Figure(
                "suite_ultimate",
                "Predicted against measured ultimate loads, all beams (45° line, ±15 % dotted).",
                _ultimate_figure(ult_rows),
            )
        ]
        if ult_rows
        else []
    )
    if not figures:
        lines = [ln for ln in lines if ln != "{fig:suite_ultimate}"]
    numbers = {
        "stats": {q: {k: v for k, v in s.items()} for q, s in st.items()},
        "targets": [
            {"name": t["name"], "bound": t["bound"], "met": t["met"], "misses": t["misses"]} for t in tg
        ],
        "seconds": sr.seconds,
        "quick": sr.quick,
        "beams": len(rows),
    }
    return Section("Validation suite: five test programmes", "\n".join(lines), figures, {}, numbers)


def programme_section(p: Programme, rows: list[BeamResult], seconds: float) -> Section:
    """The section of one programme."""
    module = importlib.import_module(p.module)
    notes = [f"* {r.beam}: " + "; ".join(r.notes) for r in rows if r.notes]
    body = [
        f"{len(rows)} beam{'' if len(rows) == 1 else 's'}, {p.connectors} (module `{p.module}`; "
        f"every comparison in `validation/suite_{p.key}.csv`). Run time {seconds:.0f} s.",
        "",
        beam_table(rows),
        "",
        f"{{fig:suite_{p.key}_curves}}",
        "",
        "**What limits the agreement.**",
        "",
        module.discussion(rows),
    ]
    if notes:
        body += ["", "Notes of the runs:", "", *notes]
    fig = Figure(
        f"suite_{p.key}_curves",
        f"{p.title}: measured (points) and predicted (lines) load–deflection, to 1.6 × the measured range.",
        _curves(rows),
    )
    numbers = {
        "seconds": seconds,
        "beams": {
            r.beam: {
                "completed": r.completed,
                "ended": r.stopped,
                "comparisons": [
                    {
                        "quantity": c.quantity,
                        "level": c.level,
                        "measured": c.measured,
                        "predicted": c.predicted,
                        "error": c.error,
                        "lower_bound": c.lower_bound,
                    }
                    for c in r.comparisons
                ],
            }
            for r in rows
        },
    }
    return Section(
        f"Suite: {p.title}", "\n".join(body), [fig], {f"suite_{p.key}": comparison_rows(rows)}, numbers
    )


def sections(sr: SuiteRun, total: float | None = None) -> list[Section]:
    """The summary, then one section per programme run (``total``: see :func:`summary_section`)."""
    out = [summary_section(sr, total)]
    for p in PROGRAMMES:
        if p.key in sr.results:
            out.append(programme_section(p, sr.results[p.key], sr.seconds[p.key]))
    return out
