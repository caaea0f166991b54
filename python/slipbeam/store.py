"""The columnar store of a run: Parquet tables plus ``results.json``, read back without solving.

A run written by :func:`slipbeam.output.write_results` (``slipbeam run -o OUT``) holds

* ``OUT/tables/*.parquet``: one table per result array, long format (one row per step and
  location), written with pyarrow one block of steps at a time:

  ======================  ==========================================================  =========
  table                   columns                                                     rows
  ======================  ==========================================================  =========
  ``steps``               step, load_factor, iterations, cuts, uzawa, stage, time,   steps
                          max_penetration, bridge, snap_back, residuals (list)
  ``nodes``               step, node, u_a … gap (:data:`~slipbeam.results.            steps ×
                          NODE_FIELDS`)                                               nodes
  ``points``              step, point, eps_a … V (:data:`~slipbeam.results.           steps ×
                          POINT_FIELDS`)                                              points
  ``connectors``          step, connector, x, slip, gap, shear, normal, element,     steps ×
                          shear_status, uplift_status                                 connectors
  ``contact``             step, point, x, gap, force, weight, element                steps ×
                                                                                      points
  ``reactions``           step, restraint, value                                     steps ×
                                                                                      restraints
  ``bubbles``             step, element, bubble_a, bubble_b                          steps ×
                                                                                      elements
  ``fibers_steel``,       step, point, fiber, strain, stress, status (int8: 0          steps ×
  ``fibers_concrete``     elastic … 4 fractured); no rows for an elastic section      points ×
                                                                                      fibres
  ======================  ==========================================================  =========

  The positions and elements of the nodes and points are in ``results.json`` (``node_x``,
  ``point_x``, ``point_element``),
  once. Steps, points, elements and fibres count from 0 as in the Python API and the CSV
  export; the values are the
  float64 numbers of the run, bit for bit (status codes and element indices as integers).
  The field tables (``points``, ``connectors``, ``contact``, the fibres) have rows only for
  the steps that keep them (the model's ``[output]``: ``field_steps`` in ``results.json``,
  every step by default), and a table not asked for has no rows.
* ``OUT/results.json``: the format tag ``"slipbeam_results": 1``, the units, the summary
  (:meth:`~slipbeam.results.Results.summary_dict`), the model (the normalised spec), what the
  run is besides its arrays (title, notes, stages, events, restraints, layouts, why it ended)
  and an index of the tables: for every table its file, the result array it holds and that
  array's shape. It does not repeat the tables' numbers.

:func:`read` turns such a folder back into the core's result dictionary, so that
:meth:`slipbeam.results.Results.load` returns arrays equal to those of the live run.
"""

from __future__ import annotations

import importlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam import _core

#: Version of the layout of ``results.json`` and the tables.
FORMAT = 1
#: LZ4 without dictionary encoding: of zstd, snappy, LZ4 and none, with and without
#: dictionaries, the fastest to write but one (none) and about as small as zstd (PI4, 100
#: steps: 5.1 MB against 5.1 MB for zstd and 14 MB uncompressed, written in half zstd's time).
_WRITE_OPTIONS = {"compression": "lz4", "use_dictionary": False}
#: Rows per Parquet row group (a block of steps is written at a time; memory stays bounded).
ROWS_PER_GROUP = 1 << 20

_COLUMNS = _core.columns()
#: The per-step scalars of the core's result dictionary, in the ``steps`` table.
STEP_ARRAYS = (
    "load_factor",
    "iterations",
    "cuts",
    "uzawa",
    "stage",
    "time",
    "max_penetration",
    "bridge",
    "snap_back",
)
#: Integer-valued columns (stored as integers, read back as the core's float64).
_INTEGER = {"iterations", "cuts", "uzawa", "stage", "element", "shear_status", "uplift_status", "status"}


def _fields(array: str, width: int) -> list[str]:
    """The field columns of a (steps, locations, fields) result array."""
    named = {
        "nodes": _COLUMNS["nodes"],
        "points": _COLUMNS["points"],
        "connectors": _COLUMNS["connectors"],
        "contact": _COLUMNS["contact"],
        "bubbles": ["bubble_a", "bubble_b"],
    }
    columns = list(named.get(array, ()))
    if len(columns) != width:
        raise ValueError(f"result array {array!r} has {width} fields, expected {len(columns)}")
    return columns


#: (table, result array, name of the location index, a field table of ``[output]``) of the
#: (steps, locations, fields) arrays. The field tables hold the steps that keep them
#: (``field_steps``), the others every step.
_PER_LOCATION = (
    ("nodes", "nodes", "node", False),
    ("points", "points", "point", True),
    ("connectors", "connectors", "connector", True),
    ("contact", "contact", "point", True),
    ("bubbles", "bubbles", "element", False),
)
_FIBERS = (("fibers_steel", "fibers_a"), ("fibers_concrete", "fibers_b"))


def _pyarrow() -> Any:
    try:
        pa = importlib.import_module("pyarrow")
        pq = importlib.import_module("pyarrow.parquet")
    except ImportError:  # pragma: no cover - pyarrow is a dependency of slipbeam
        raise ImportError("the Parquet tables need pyarrow: pip install pyarrow") from None
    return pa, pq


def _column(pa: Any, name: str, values: np.ndarray) -> Any:
    if values.dtype == bool:
        return pa.array(values)
    if name in _INTEGER:
        return pa.array(values.astype(np.int32 if name != "status" else np.int8))
    return pa.array(values)


def _write_blocks(path: Path, n_steps: int, rows_per_step: int, block: Any) -> None:
    """Writes a table whose rows come step-major, ``block(s0, s1)`` giving the columns (a dict
    name → numpy array) of steps s0..s1, in row groups of about :data:`ROWS_PER_GROUP` rows."""
    pa, pq = _pyarrow()
    per = max(1, ROWS_PER_GROUP // max(rows_per_step, 1))
    writer = None
    try:
        for s0 in range(0, max(n_steps, 1), per):
            s1 = min(n_steps, s0 + per)
            columns = block(s0, s1)
            table = pa.table({k: _column(pa, k, v) for k, v in columns.items()})
            if writer is None:
                writer = pq.ParquetWriter(path, table.schema, **_WRITE_OPTIONS)
            writer.write_table(table)
            if n_steps == 0:
                break
    finally:
        if writer is not None:
            writer.close()


def write(raw: dict[str, Any], folder: Path) -> dict[str, Any]:
    """Writes the result arrays of ``raw`` (the core's result dictionary) as Parquet tables in
    ``folder/tables`` and returns their index (for ``results.json``)."""
    tables = folder / "tables"
    tables.mkdir()
    n_s = len(raw["load_factor"])
    index: dict[str, Any] = {}

    def steps_block(s0: int, s1: int) -> dict[str, np.ndarray]:
        out = {"step": np.arange(s0, s1)}
        out.update({k: np.asarray(raw[k])[s0:s1] for k in STEP_ARRAYS})
        return out

    _write_blocks(tables / "steps.parquet", n_s, 1, steps_block)
    # the residuals (a list per step) as a list column, in the same file's sibling
    pa, pq = _pyarrow()
    residuals = pa.table(
        {
            "step": pa.array(np.arange(n_s)),
            "residuals": pa.array(
                [np.asarray(r, dtype=float) for r in raw["residuals"]], pa.list_(pa.float64())
            ),
        }
    )
    pq.write_table(residuals, tables / "residuals.parquet", **_WRITE_OPTIONS)
    index["steps"] = {"file": "tables/steps.parquet", "arrays": list(STEP_ARRAYS), "shape": [n_s]}
    index["residuals"] = {"file": "tables/residuals.parquet", "arrays": ["residuals"], "shape": [n_s]}

    every_step = np.arange(n_s)
    field_steps = np.asarray(raw.get("field_steps", every_step)).astype(np.int64)
    for table, key, location, thinned in _PER_LOCATION:
        a = np.asarray(raw[key], dtype=float)
        rows, n, width = a.shape
        fields = _fields(key, width)
        numbers = field_steps if thinned else every_step

        def block(
            s0: int,
            s1: int,
            a: np.ndarray = a,
            n: int = n,
            fields: list[str] = fields,
            at: str = location,
            numbers: np.ndarray = numbers,
        ) -> dict[str, np.ndarray]:
            out = {"step": np.repeat(numbers[s0:s1], n), at: np.tile(np.arange(n), s1 - s0)}
            out.update({f: a[s0:s1, :, k].reshape(-1) for k, f in enumerate(fields)})
            return out

        _write_blocks(tables / f"{table}.parquet", rows, n, block)
        index[table] = {"file": f"tables/{table}.parquet", "arrays": [key], "shape": list(a.shape)}

    reactions = np.asarray(raw["reactions"], dtype=float)
    n_r = reactions.shape[1]

    def reactions_block(s0: int, s1: int) -> dict[str, np.ndarray]:
        return {
            "step": np.repeat(np.arange(s0, s1), n_r),
            "restraint": np.tile(np.arange(n_r), s1 - s0),
            "value": reactions[s0:s1].reshape(-1),
        }

    _write_blocks(tables / "reactions.parquet", n_s, n_r, reactions_block)
    index["reactions"] = {"file": "tables/reactions.parquet", "arrays": ["reactions"], "shape": [n_s, n_r]}

    for table, key in _FIBERS:
        strain = np.asarray(raw[f"{key}_strain"], dtype=float)
        stress = np.asarray(raw[f"{key}_stress"], dtype=float)
        status = np.asarray(raw[f"{key}_status"], dtype=float)
        rows, n_p, n_f = strain.shape

        def fibers_block(
            s0: int,
            s1: int,
            e: np.ndarray = strain,
            sg: np.ndarray = stress,
            st: np.ndarray = status,
            n_p: int = n_p,
            n_f: int = n_f,
        ) -> dict[str, np.ndarray]:
            n = n_p * n_f
            return {
                "step": np.repeat(field_steps[s0:s1], n),
                "point": np.tile(np.repeat(np.arange(n_p), n_f), s1 - s0),
                "fiber": np.tile(np.arange(n_f), (s1 - s0) * n_p),
                "strain": e[s0:s1].reshape(-1),
                "stress": sg[s0:s1].reshape(-1),
                "status": st[s0:s1].reshape(-1),
            }

        _write_blocks(tables / f"{table}.parquet", rows, n_p * n_f, fibers_block)
        index[table] = {
            "file": f"tables/{table}.parquet",
            "arrays": [f"{key}_strain", f"{key}_stress", f"{key}_status"],
            "shape": [rows, n_p, n_f],
        }
    return index


#: Keys of the core's result dictionary that are arrays of fixed layout (not per step): kept in
#: ``results.json`` as lists (JSON numbers round-trip float64 exactly).
LAYOUT_ARRAYS = (
    "node_x",
    "elements",
    "point_x",
    "point_element",
    "fibers_a_y",
    "fibers_a_area",
    "fibers_a_concrete",
    "fibers_b_y",
    "fibers_b_area",
    "fibers_b_concrete",
    "element_geometry",
    "field_steps",
)
#: Keys held in the tables.
TABLE_ARRAYS = (
    *STEP_ARRAYS,
    "residuals",
    "nodes",
    "points",
    "connectors",
    "contact",
    "bubbles",
    "reactions",
    *(f"{k}_{f}" for _, k in _FIBERS for f in ("strain", "stress", "status")),
)


def run_document(raw: dict[str, Any]) -> dict[str, Any]:
    """What the run is besides its per-step arrays: every other entry of ``raw``, JSON-ready
    (the layouts as nested lists; a checkpoint's bytes are not kept)."""
    out: dict[str, Any] = {}
    for key, value in raw.items():
        if key in TABLE_ARRAYS or key == "checkpoint":
            continue
        if key in LAYOUT_ARRAYS:
            a = np.asarray(value, dtype=float)
            out[key] = {"shape": list(a.shape), "values": a.reshape(-1).tolist()}
        elif isinstance(value, tuple):
            out[key] = list(value)
        else:
            out[key] = value
    return out


def read(folder: str | Path) -> tuple[dict[str, Any], dict[str, Any] | None]:
    """The core's result dictionary and the model spec (None if the results had none) of a run
    written to ``folder``.

    Raises
    ------
    ValueError
        When ``folder`` holds no slipbeam results, results of another format, or no tables
        (written with ``--format csv`` only).
    """
    folder = Path(folder)
    path = folder / "results.json"
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ValueError(f"{folder}: no results.json, not the output of a slipbeam run") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"{path}: cannot be read as slipbeam results ({exc})") from None
    if not isinstance(doc, dict) or doc.get("slipbeam_results") != FORMAT:
        found = doc.get("slipbeam_results") if isinstance(doc, dict) else None
        raise ValueError(
            f"{path}: expected slipbeam results of format {FORMAT} (key slipbeam_results), found {found!r}"
        )
    if not doc.get("tables"):
        raise ValueError(f"{folder}: written without its Parquet tables (--format csv); nothing to load")
    _, pq = _pyarrow()
    raw: dict[str, Any] = {}
    for key, value in doc["run"].items():
        if key in LAYOUT_ARRAYS:
            raw[key] = np.asarray(value["values"], dtype=float).reshape(value["shape"])
        elif key in ("h", "connector_strength") and isinstance(value, list):
            raw[key] = tuple(value)
        else:
            raw[key] = value
    raw["checkpoint"] = None
    for name, entry in doc["tables"].items():
        table = pq.read_table(folder / entry["file"])
        shape = tuple(entry["shape"])
        if name == "steps":
            for key in entry["arrays"]:
                column = table.column(key).to_numpy()
                raw[key] = column if column.dtype == bool else column.astype(float)
        elif name == "residuals":
            raw["residuals"] = [np.asarray(r, dtype=float) for r in table.column("residuals").to_pylist()]
        elif name == "reactions":
            raw["reactions"] = table.column("value").to_numpy().astype(float).reshape(shape)
        elif name.startswith("fibers_"):
            for key, column in zip(entry["arrays"], ("strain", "stress", "status"), strict=True):
                raw[key] = table.column(column).to_numpy().astype(float).reshape(shape)
        else:
            (key,) = entry["arrays"]
            fields = _fields(key, shape[2])
            columns = [table.column(f).to_numpy().astype(float) for f in fields]
            raw[key] = np.stack(columns, axis=-1).reshape(shape) if columns else np.zeros(shape)
    return raw, doc.get("model")
