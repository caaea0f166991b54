"""Writing results to disk: CSV tables, JSON and a text summary, moved into place atomically.

Files (``OUTDIR/``):

* ``nodes.csv`` — per step and node: x, displacements of both layers, slip, gap;
* ``points.csv`` — per step and integration point: generalised strains and stresses;
* ``reactions.csv`` — per step and restrained DOF;
* ``steps.csv`` — load factor, Newton iterations, cuts and final residual of every step;
* ``contact.csv`` — per step and contact point: x, gap, contact force per unit length, status
  closed/open (with contact only);
* ``connectors.csv`` — per step and connector: x, slip, gap, forces, statuses;
* ``fibers.csv`` — per step, integration point and fibre: strain, stress, status (fibre
  sections only);
* ``results.json`` — all of the above in one document;
* ``summary.json`` and ``summary.txt`` — key numbers and whether the run completed.

Everything is first written to a temporary folder beside ``OUTDIR`` and then renamed, so an
interrupted write never leaves a half-written ``OUTDIR``.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam.results import CONNECTOR_FIELDS, NODE_FIELDS, POINT_FIELDS, STATUS_NAMES, Results


def write_results(results: Results, outdir: str | Path, formats: tuple[str, ...] = ("csv", "json")) -> Path:
    """Writes ``results`` into ``outdir`` (replacing a previous output folder).

    Parameters
    ----------
    results : Results
        What to write.
    outdir : str or Path
        Target folder; created if missing.
    formats : tuple of {"csv", "json"}
        Which table formats to write (the summary files are always written).

    Returns
    -------
    Path
        The output folder.
    """
    target = Path(outdir).resolve()
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.tmp-", dir=target.parent))
    try:
        if "csv" in formats:
            _write_csv(results, tmp)
        if "json" in formats:
            _dump(tmp / "results.json", _results_document(results))
        _dump(tmp / "summary.json", summary_document(results))
        (tmp / "summary.txt").write_text(results.summary() + "\n", encoding="utf-8")
        _replace_dir(tmp, target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return target


def _replace_dir(tmp: Path, target: Path) -> None:
    if target.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
        old.rmdir()
        os.replace(target, old)
        os.replace(tmp, target)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.replace(tmp, target)


def _dump(path: Path, doc: Any) -> None:
    path.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n", encoding="utf-8")


def _write_table(path: Path, header: list[str], rows: list[list[Any]]) -> None:
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def _write_csv(r: Results, folder: Path) -> None:
    node_rows, point_rows, reaction_rows, step_rows, conn_rows, fiber_rows = [], [], [], [], [], []
    contact_rows: list[list[float | str]] = []
    for s in range(r.n_steps):
        lam = float(r.load_factor[s])
        nodes = np.column_stack([r.node_values(f, s) for f in NODE_FIELDS])
        node_rows += [[s + 1, lam, float(x), *map(float, row)] for x, row in zip(r.x, nodes, strict=True)]
        pts = np.column_stack([r.point_values(f, s) for f in POINT_FIELDS])
        point_rows += [
            [s + 1, lam, int(e) + 1, float(x), *map(float, row)]
            for e, x, row in zip(r.point_element, r.point_x, pts, strict=True)
        ]
        reaction_rows += [[s + 1, lam, q["x"], q["layer"], q["dof"], q["value"]] for q in r.reactions(s)]
        newton = [int(r.iterations[s]), int(r.cuts[s]), int(r.uzawa[s])]
        step_rows.append([s + 1, lam, *newton, float(r.max_penetration[s]), float(r.residuals[s][-1])])
        cx, cg, cf = (r.contact_values(f, s) for f in ("x", "gap", "force"))
        cs = r.contact_status(s)
        contact_rows += [
            [s + 1, lam, float(x), float(g), float(fc), status]
            for x, g, fc, status in zip(cx, cg, cf, cs, strict=True)
        ]
        conn = np.column_stack([r.connector_values(f, s) for f in CONNECTOR_FIELDS])
        conn_rows += [
            [s + 1, lam, *map(float, row[:5]), int(row[5]) + 1, a, b]
            for row, (a, b) in zip(conn, r.connector_status(s), strict=True)
        ]
        for layer in ("steel", "concrete"):
            y = r.fiber_layout(layer)["y"]
            if not len(y):
                continue
            eps, sig = r.fiber_values(layer, "strain", s), r.fiber_values(layer, "stress", s)
            st = r.fiber_values(layer, "status", s).astype(int)
            for p, x in enumerate(r.point_x):
                fiber_rows += [
                    [
                        s + 1,
                        lam,
                        float(x),
                        layer,
                        float(y[f]),
                        float(eps[p, f]),
                        float(sig[p, f]),
                        STATUS_NAMES[st[p, f]],
                    ]
                    for f in range(len(y))
                ]
    _write_table(folder / "nodes.csv", ["step", "load_factor", "x", *NODE_FIELDS], node_rows)
    _write_table(folder / "points.csv", ["step", "load_factor", "element", "x", *POINT_FIELDS], point_rows)
    _write_table(
        folder / "reactions.csv", ["step", "load_factor", "x", "layer", "dof", "value"], reaction_rows
    )
    _write_table(
        folder / "steps.csv",
        ["step", "load_factor", "iterations", "cuts", "uzawa", "max_penetration", "residual"],
        step_rows,
    )
    if contact_rows:
        header = ["step", "load_factor", "x", "gap", "force", "status"]
        _write_table(folder / "contact.csv", header, contact_rows)
    _write_table(
        folder / "connectors.csv",
        [
            "step",
            "load_factor",
            "x",
            "slip",
            "gap",
            "shear",
            "normal",
            "element",
            "shear_status",
            "uplift_status",
        ],
        conn_rows,
    )
    if fiber_rows:
        _write_table(
            folder / "fibers.csv",
            ["step", "load_factor", "x", "layer", "y", "strain", "stress", "status"],
            fiber_rows,
        )


def _results_document(r: Results) -> dict[str, Any]:
    return {
        "title": r.title,
        "notes": r.notes,
        "units": {"length": "mm", "force": "N", "moment": "N*mm", "stress": "MPa"},
        "x": r.x.tolist(),
        "point_x": r.point_x.tolist(),
        "point_element": (r.point_element + 1).tolist(),
        "steps": [
            {
                "step": s + 1,
                "load_factor": float(r.load_factor[s]),
                "iterations": int(r.iterations[s]),
                "residuals": r.residuals[s].tolist(),
                "nodes": {f: r.node_values(f, s).tolist() for f in NODE_FIELDS},
                "points": {f: r.point_values(f, s).tolist() for f in POINT_FIELDS},
                "reactions": r.reactions(s),
            }
            for s in range(r.n_steps)
        ],
        "completed": r.completed,
        "stopped": r.stopped,
        "ended": r.ended,
        "events": r.events,
    }


def summary_document(r: Results) -> dict[str, Any]:
    """Key numbers of the last converged step as a JSON-ready dict."""
    doc: dict[str, Any] = {
        "title": r.title,
        "notes": r.notes,
        "completed": r.completed,
        "stopped": r.stopped,
        "ended": r.ended,
        "steps": r.n_steps,
        "events": r.events,
    }
    if r.n_steps:
        v_a = r.node_values("v_a")
        k = int(np.argmin(v_a))
        slip = r.node_values("slip")
        gap = r.node_values("gap")
        doc.update(
            load_factor=float(r.load_factor[-1]),
            newton_iterations=int(r.iterations.sum()),
            max_deflection_mm=float(-v_a[k]),
            max_deflection_x_mm=float(r.x[k]),
            max_abs_slip_mm=float(np.abs(slip).max()),
            end_slips_mm=[float(slip[0]), float(slip[-1])],
            gap_range_mm=[float(gap.min()), float(gap.max())],
            peak_load_factor=float(r.load_factor.max()),
            max_penetration_mm=float(r.max_penetration.max()),
        )
    return doc
