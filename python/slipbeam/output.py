"""Writing results to disk: Parquet tables (or CSV), JSON and a text summary, moved into place
atomically.

Files (``OUTDIR/``):

* ``tables/*.parquet`` (format ``parquet``, the default) — every result array of the run, one
  long table each (:mod:`slipbeam.store`): steps, nodes, points, connectors, contact, reactions,
  bubbles and the fibres of both layers; read back with :meth:`slipbeam.Results.load`;
* ``results.json`` — always: the summary, the model, what the run is besides its arrays (stages,
  events, notes, layouts, the work counts) and the index of the tables (not their numbers);
* the CSV export (format ``csv``): ``nodes.csv`` (per step and node: x, displacements of both
  layers, slip, gap), ``points.csv`` (per step and integration point: generalised strains and
  stresses), ``reactions.csv``, ``steps.csv`` (load factor, Newton iterations, cuts and final
  residual of every step), ``contact.csv`` (with contact only), ``connectors.csv`` and
  ``fibers.csv`` (fibre sections only); everything counted from 0, with the Parquet tables'
  index columns (docs/output-folders.md); the field tables
  (points, connectors, contact, fibres) only as the model's ``[output]`` stores them: a table
  left out has no file, and their rows are those of the steps that keep them;
* ``summary.json`` and ``summary.txt`` — key numbers and whether the run completed.

``OUTDIR`` follows the rules of :mod:`slipbeam.outdir`: a new or empty folder is filled, a previous
slipbeam output is replaced only with ``force=True``, anything else is refused; everything is first
written to a temporary folder beside ``OUTDIR`` that then takes its place in one switch, so an
interrupted write never leaves a half-written ``OUTDIR`` and never touches a file slipbeam did not
write.
"""

from __future__ import annotations

import csv
import json
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam import outdir as _outdir
from slipbeam import store as _store
from slipbeam.results import CONNECTOR_FIELDS, NODE_FIELDS, POINT_FIELDS, STATUS_NAMES, STEP_FIELDS, Results

#: Bytes written per byte of stored results (``Model.check()["result_bytes"]``) at most, for
#: the CSV export (measured 5.4 for PI4, fibre sections, 100 steps); the Parquet tables take
#: less than the stored bytes (PI4: 5.1 MB for 6.2 MB stored). An estimate for the disk check of
#: ``slipbeam run``.
OUTPUT_BYTES_PER_RESULT_BYTE = 6.0
#: The table formats ``write_results`` knows.
FORMATS = ("parquet", "csv")


def write_results(
    results: Results,
    outdir: str | Path,
    formats: tuple[str, ...] = ("parquet",),
    plots: bool = False,
    force: bool = False,
) -> Path:
    """Writes ``results`` into ``outdir``.

    Parameters
    ----------
    results : Results
        What to write.
    outdir : str or Path
        Target folder: a new or empty folder, or (with ``force``) a previous slipbeam output;
        the rules are those of :mod:`slipbeam.outdir`.
    formats : tuple of {"parquet", "csv"}
        Which table formats to write: ``parquet``, the columnar store that
        :meth:`~slipbeam.Results.load` reads back; ``csv``, the export of the tables
        (``results.json`` and the summary files are always written).
    plots : bool
        Also write the standard figures (:func:`slipbeam.plots.standard_figures`) into
        ``outdir/figures``.
    force : bool
        Replace a previous slipbeam output (never a folder slipbeam did not write).

    Returns
    -------
    Path
        The output folder.

    Raises
    ------
    slipbeam.outdir.OutputFolderError
        When ``outdir`` is refused (nothing is written then).
    """
    unknown = [f for f in formats if f not in FORMATS]
    if unknown:
        raise ValueError(f"unknown table format {unknown[0]!r}: expected one of {', '.join(FORMATS)}")
    with _outdir.writing(outdir, "run", force) as tmp:
        index = _store.write(results._raw, tmp) if "parquet" in formats else {}
        if "csv" in formats:
            _write_csv(results, tmp)
        _write_results_json(results, tmp / "results.json", index)
        _dump(tmp / "summary.json", summary_document(results))
        (tmp / "summary.txt").write_text(results.summary() + "\n", encoding="utf-8")
        if plots:
            from slipbeam.plots import standard_figures

            standard_figures(results, tmp / "figures")
    return Path(outdir).resolve()


def _dump(path: Path, doc: Any) -> None:
    path.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n", encoding="utf-8")


def _write_csv(r: Results, folder: Path) -> None:
    """Writes the tables step by step (memory stays at one step's rows whatever the run length).

    The columns are those of the Parquet tables (:mod:`slipbeam.store`) with their readable
    companions (``load_factor`` in every table, ``x``, ``layer``, ``dof``, ``y``, status names in
    words): steps, nodes, integration points, elements, connectors, restraints, fibres and stages
    count from 0, as in the Python API. The ``point`` and ``element`` columns tell apart the rows
    of two element ends at one x (Gauss–Lobatto points).
    """
    # the field tables the run stored (the model's [output]), with rows at its field steps
    stored, keeps = set(r.tables), set(r.field_steps.tolist())
    tables = {
        "nodes": ["step", "load_factor", "node", "x", *NODE_FIELDS],
        "reactions": ["step", "load_factor", "restraint", "node", "x", "layer", "dof", "value"],
        # the per-step columns of Results but the total load (the reactions table has it)
        "steps": ["step", *(f for f in STEP_FIELDS if f != "total_load")],
    }
    if "points" in stored:
        tables["points"] = ["step", "load_factor", "point", "element", "x", *POINT_FIELDS]
    if "connectors" in stored:
        tables["connectors"] = [
            "step",
            "load_factor",
            "connector",
            *CONNECTOR_FIELDS,
            "shear_status",
            "uplift_status",
        ]
    has_contact = "contact" in stored and len(keeps) > 0 and len(r.contact_values("x", min(keeps))) > 0
    if has_contact:
        tables["contact"] = [
            "step",
            "load_factor",
            "point",
            "element",
            "x",
            "gap",
            "force",
            "weight",
            "status",
        ]
    fiber_layers = [(layer, r.fiber_layout(layer)["y"].tolist()) for layer in ("steel", "concrete")]
    fiber_layers = [(layer, y) for layer, y in fiber_layers if y and "fibers" in stored]
    if fiber_layers:
        tables["fibers"] = [
            "step",
            "load_factor",
            "point",
            "element",
            "x",
            "layer",
            "fiber",
            "y",
            "strain",
            "stress",
            "status",
        ]
    with ExitStack() as stack:
        writers = {}
        for name, header in tables.items():
            f = stack.enter_context((folder / f"{name}.csv").open("w", newline="", encoding="utf-8"))
            writers[name] = csv.writer(f)
            writers[name].writerow(header)
        x, px = r.x.tolist(), r.point_x.tolist()
        pe = r.point_element.astype(int).tolist()
        for step in range(r.n_steps):
            lam = float(r.load_factor[step])
            nodes = np.column_stack([r.node_values(f, step) for f in NODE_FIELDS]).tolist()
            writers["nodes"].writerows(
                [step, lam, n, xi, *row] for n, (xi, row) in enumerate(zip(x, nodes, strict=True))
            )
            fields = step in keeps
            if fields and "points" in writers:
                pts = np.column_stack([r.point_values(f, step) for f in POINT_FIELDS]).tolist()
                writers["points"].writerows(
                    [step, lam, p, e, xi, *row]
                    for p, (e, xi, row) in enumerate(zip(pe, px, pts, strict=True))
                )
            writers["reactions"].writerows(
                [step, lam, i, q["node"], q["x"], q["layer"], q["dof"], q["value"]]
                for i, q in enumerate(r.reactions(step))
            )
            newton = [int(r.iterations[step]), int(r.cuts[step]), int(r.uzawa[step])]
            writers["steps"].writerow(
                [
                    step,
                    lam,
                    *newton,
                    float(r.max_penetration[step]),
                    float(r.residuals[step][-1]),
                    int(r.bridge[step]),
                    int(r.snap_back[step]),
                    int(r.stage[step]),
                    "" if np.isnan(r.time[step]) else float(r.time[step]),
                ]
            )
            if not fields:
                continue
            if has_contact:
                cx, cg, cf, cw = (r.contact_values(f, step).tolist() for f in ("x", "gap", "force", "weight"))
                ce = r.contact_values("element", step).astype(int).tolist()
                rows = zip(ce, cx, cg, cf, cw, r.contact_status(step), strict=True)
                writers["contact"].writerows([step, lam, p, *row] for p, row in enumerate(rows))
            if "connectors" in writers:
                conn = np.column_stack([r.connector_values(f, step) for f in CONNECTOR_FIELDS]).tolist()
                writers["connectors"].writerows(
                    [step, lam, c, *row[:5], int(row[5]), a, b]
                    for c, (row, (a, b)) in enumerate(zip(conn, r.connector_status(step), strict=True))
                )
            for layer, y in fiber_layers:
                eps = r.fiber_values(layer, "strain", step).tolist()
                sig = r.fiber_values(layer, "stress", step).tolist()
                st = r.fiber_values(layer, "status", step).astype(int).tolist()
                for p, (e, xp) in enumerate(zip(pe, px, strict=True)):
                    writers["fibers"].writerows(
                        [step, lam, p, e, xp, layer, i, yf, ef, sg, STATUS_NAMES[k]]
                        for i, (yf, ef, sg, k) in enumerate(zip(y, eps[p], sig[p], st[p], strict=True))
                    )


def _write_results_json(r: Results, path: Path, tables: dict[str, Any]) -> None:
    """Writes results.json: the summary, the model, the run besides its arrays and the index of
    the ``tables`` written (:mod:`slipbeam.store`)."""
    doc = {
        "slipbeam_results": _store.FORMAT,
        "units": {"length": "mm", "force": "N", "moment": "N*mm", "stress": "MPa", "time": "days"},
        "summary": r.summary_dict(),
        "model": r.spec,
        "run": _store.run_document(r._raw),
        "tables": tables,
    }
    _dump(path, doc)


def summary_document(r: Results) -> dict[str, Any]:
    """Key numbers of the analysis as a JSON-ready dict: :meth:`Results.summary_dict`."""
    return r.summary_dict()
