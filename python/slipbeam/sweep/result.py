"""The table of a finished sweep, :class:`SweepResult`: its typed columns, and writing it as
Parquet or CSV with ``sweep.json``.
"""

from __future__ import annotations

import csv
import importlib
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam import _core
from slipbeam import outdir as _outdir
from slipbeam.sweep.document import _LEAD_COLUMNS, _STATUS_COLUMNS, Sweep
from slipbeam.sweep.errors import SweepError, _is_number
from slipbeam.sweep.outputs import _parse_output


def _column_kind(values: Sequence[Any]) -> str:
    present = [v for v in values if v is not None]
    if not present:
        return "float"
    if all(isinstance(v, bool) for v in present):
        return "bool"
    if all(isinstance(v, int) and not isinstance(v, bool) and -(2**63) <= v < 2**63 for v in present):
        return "int"
    if all(_is_number(v) for v in present):
        return "float"
    return "str"


def _declared_kind(name: str) -> str | None:
    """The type of a status or output column, whatever its values (None: infer, parameters)."""
    if name == "run":
        return "int"
    if name in _STATUS_COLUMNS:
        return "str"
    try:
        out = _parse_output(name, "")
    except SweepError:
        return None
    if out.kind == "summary":
        return None  # whatever the summary holds
    return {"completed": "bool", "stopped": "str", "n_steps": "int"}.get(out.kind, "float")


def _typed_columns(
    rows: Sequence[Mapping[str, Any]], names: Sequence[str], parameters: Sequence[str] = ()
) -> dict[str, tuple[str, list[Any]]]:
    """Columns with one type each: bool, int, float (ints promoted) or text (tables as JSON).

    Status and output columns have a fixed type; parameter columns (``parameters``) take the
    type of their values.
    """
    out: dict[str, tuple[str, list[Any]]] = {}
    for name in names:
        values = [row.get(name) for row in rows]
        kind = (None if name in parameters else _declared_kind(name)) or _column_kind(values)
        if kind == "float":
            values = [None if v is None else float(v) for v in values]
        elif kind == "str":
            values = [
                None if v is None else v if isinstance(v, str) else json.dumps(v, ensure_ascii=False)
                for v in values
            ]
        out[name] = (kind, values)
    return out


def _csv_cell(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)  # repr of floats: round-trips exactly


class SweepResult:
    """The rows of a finished sweep.

    Attributes
    ----------
    sweep : Sweep
        What was run.
    rows : list of dict
        One dict per run, by run index: ``run``, the parameters (by name), ``status``
        (``completed``, ``stopped`` or ``failed``; ``not_run`` in an interrupted sweep),
        ``reason`` (why it stopped or failed, else None) and the outputs (None where a value
        does not exist, e.g. for a failed run).
    backend : str
        ``serial``, ``process`` or ``dask``.
    workers : int or None
        Processes used (None for an existing Dask cluster).
    scheduler : str or None
        Address of the Dask scheduler.
    wall_time : float
        Seconds for all runs.
    complete : bool
        False if the sweep was interrupted (:class:`SweepInterrupted`): the runs without a
        result have status ``not_run``.
    worker_deaths : list of dict
        Pool workers that died while running a run (``{"run": i, "how": "killed by SIGKILL
        (signal 9, …)"}``, in order): a run lost once was run again in a new worker, a run lost
        :data:`MAX_ATTEMPTS` times is recorded as failed.
    """

    def __init__(
        self,
        sweep: Sweep,
        rows: list[dict[str, Any]],
        backend: str,
        workers: int | None,
        scheduler: str | None,
        wall_time: float,
        *,
        complete: bool = True,
        worker_deaths: Sequence[Mapping[str, Any]] = (),
    ) -> None:
        self.sweep = sweep
        self.rows = rows
        self.backend = backend
        self.workers = workers
        self.scheduler = scheduler
        self.wall_time = wall_time
        self.complete = complete
        self.worker_deaths = [dict(d) for d in worker_deaths]

    @property
    def columns(self) -> list[str]:
        """Column names of :attr:`rows`."""
        return [
            *_LEAD_COLUMNS,
            *(p.name for p in self.sweep.parameters),
            *_STATUS_COLUMNS,
            *self.sweep.outputs,
        ]

    @property
    def failed_rows(self) -> list[dict[str, Any]]:
        """Runs that did not complete (failed or stopped early): run, parameters, status, reason."""
        keep = [*_LEAD_COLUMNS, *(p.name for p in self.sweep.parameters), *_STATUS_COLUMNS]
        return [{k: row[k] for k in keep} for row in self.rows if row["status"] != "completed"]

    @property
    def table(self) -> Any:
        """The runs as a ``pandas.DataFrame`` if pandas is installed, else :attr:`rows`."""
        return self._frame(self.rows, self.columns)

    @property
    def failed(self) -> Any:
        """The runs that did not complete, as a DataFrame if pandas is installed, else a list."""
        keep = [*_LEAD_COLUMNS, *(p.name for p in self.sweep.parameters), *_STATUS_COLUMNS]
        return self._frame(self.failed_rows, keep)

    @property
    def _parameter_names(self) -> list[str]:
        return [p.name for p in self.sweep.parameters]

    def _frame(self, rows: list[dict[str, Any]], names: list[str]) -> Any:
        try:
            pd = importlib.import_module("pandas")
        except ModuleNotFoundError:
            return rows
        cols = _typed_columns(rows, names, self._parameter_names)
        return pd.DataFrame({k: v for k, (_, v) in cols.items()}, columns=names)

    def counts(self) -> dict[str, int]:
        """Number of runs per status: ``completed``, ``stopped``, ``failed`` (and ``not_run``
        when the sweep was interrupted)."""
        c = {"completed": 0, "stopped": 0, "failed": 0}
        for row in self.rows:
            c[row["status"]] = c.get(row["status"], 0) + 1
        return c

    def column(self, name: str) -> np.ndarray:
        """One column as a numpy array (numbers as float with NaN for missing values)."""
        if name not in self.columns:
            raise KeyError(f"no column {name!r}: the columns are {', '.join(self.columns)}")
        kind, values = _typed_columns(self.rows, [name], self._parameter_names)[name]
        if kind in ("float", "int"):
            return np.array([math.nan if v is None else v for v in values], dtype=float)
        return np.array(values, dtype=object)

    def write(self, out_dir: str | Path, format: str = "auto", force: bool = False) -> Path:
        """Writes ``runs.parquet`` (or ``runs.csv``), ``failed.csv`` and ``sweep.json``.

        ``out_dir`` follows the rules of :mod:`slipbeam.outdir`: a new or empty folder is
        filled, a previous slipbeam output is replaced only with ``force``, anything else is
        refused; the files are written into a temporary folder beside ``out_dir`` that then takes
        its place in one switch, so an interrupted write never leaves a half-written folder.

        Parameters
        ----------
        out_dir : str or Path
            Target folder.
        format : {"auto", "parquet", "csv"}
            Table format of the runs; ``auto``: Parquet if pyarrow is installed, else CSV.
        force : bool
            Replace a previous slipbeam output (never a folder slipbeam did not write).

        Returns
        -------
        Path
            The output folder.

        Raises
        ------
        slipbeam.outdir.OutputFolderError
            When ``out_dir`` is refused (nothing is written then).
        """
        if format not in ("auto", "parquet", "csv"):
            raise ValueError(f"format must be auto, parquet or csv, got {format!r}")
        pa = pq = None
        if format in ("auto", "parquet"):
            try:
                pa = importlib.import_module("pyarrow")
                pq = importlib.import_module("pyarrow.parquet")
            except ModuleNotFoundError:
                if format == "parquet":
                    raise ValueError("format='parquet' needs pyarrow (pip install pyarrow)") from None
        with _outdir.writing(out_dir, "sweep", force) as tmp:
            if pa is not None and pq is not None:
                table_name = "runs.parquet"
                self._write_parquet(tmp / table_name, pa, pq)
            else:
                table_name = "runs.csv"
                _write_csv(tmp / table_name, self.rows, self.columns, self._parameter_names)
            keep = [*_LEAD_COLUMNS, *(p.name for p in self.sweep.parameters), *_STATUS_COLUMNS]
            _write_csv(tmp / "failed.csv", self.failed_rows, keep, self._parameter_names)
            doc = self.metadata()
            doc["files"] = {"runs": table_name, "failed": "failed.csv"}
            (tmp / "sweep.json").write_text(
                json.dumps(doc, indent=1, allow_nan=False, ensure_ascii=False) + "\n", encoding="utf-8"
            )
        return Path(out_dir).resolve()

    def _write_parquet(self, path: Path, pa: Any, pq: Any) -> None:
        types = {"bool": pa.bool_(), "int": pa.int64(), "float": pa.float64(), "str": pa.string()}
        cols = _typed_columns(self.rows, self.columns, self._parameter_names)
        arrays = [pa.array(values, type=types[kind]) for kind, values in cols.values()]
        table = pa.Table.from_arrays(arrays, names=list(cols))
        table = table.replace_schema_metadata(
            {"slipbeam.sweep": json.dumps(self.sweep.to_dict(), allow_nan=False)}
        )
        pq.write_table(table, path)

    def metadata(self) -> dict[str, Any]:
        """What ``sweep.json`` holds: the resolved sweep (model inline, seed), the model file,
        whether every run was run (``complete``), counts, the pool workers that died, backend,
        workers, scheduler, wall time and the slipbeam and numpy versions."""
        model_file = self.sweep.model_file
        return {
            "slipbeam_version": _core.__version__,
            "numpy_version": np.__version__,
            "sweep": self.sweep.to_dict(inline_model=True),
            "model_file": None if model_file is None else str(model_file),
            "complete": self.complete,
            "runs": len(self.rows),
            "counts": self.counts(),
            "worker_deaths": self.worker_deaths,
            "backend": self.backend,
            "workers": self.workers,
            "scheduler": self.scheduler,
            "wall_time_s": round(self.wall_time, 3),
            "columns": self.columns,
        }

    def __repr__(self) -> str:
        c = self.counts()
        not_run = f", {c['not_run']} not run (interrupted)" if c.get("not_run") else ""
        return (
            f"SweepResult({len(self.rows)} runs: {c['completed']} completed, {c['stopped']} stopped, "
            f"{c['failed']} failed{not_run}; {self.backend})"
        )

    def _repr_html_(self) -> str:
        """The notebook display: the runs by status, the backend and the wall time."""
        from slipbeam import _html

        c = self.counts()
        rows = [(k.replace("_", " "), str(v)) for k, v in c.items()]
        rows += [
            ("backend", f"{self.backend}, {self.workers} workers"),
            ("wall time", f"{self.wall_time:.3g} s"),
        ]
        return _html.table("slipbeam sweep", f"{len(self.rows)} runs", rows)


def _write_csv(
    path: Path, rows: Sequence[Mapping[str, Any]], names: Sequence[str], parameters: Sequence[str]
) -> None:
    cols = _typed_columns(rows, names, parameters)
    with path.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(names)
        for i in range(len(rows)):
            w.writerow([_csv_cell(cols[n][1][i]) for n in names])
