"""The sweep itself, :class:`Sweep`: a base model, parameters, a sampling method and outputs,
read from a sweep file or given in Python, checked field by field, and its samples drawn.
"""

from __future__ import annotations

import copy
import itertools
import math
import secrets
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam import _core
from slipbeam.model import Model
from slipbeam.sweep.distributions import _parse_distribution
from slipbeam.sweep.errors import SweepError, _known_keys, _model_error_text, _number, _show, _table
from slipbeam.sweep.evaluate import _Job
from slipbeam.sweep.outputs import DEFAULT_OUTPUTS, Point, _parse_output
from slipbeam.sweep.paths import Key, Parameter, _get_path, _PathError, _set_path, format_path, parse_path
from slipbeam.sweep.reading import _read_document

#: Sampling methods.
METHODS = ("grid", "list", "lhs", "random")


#: Columns of every row before the parameters and after them.
_LEAD_COLUMNS, _STATUS_COLUMNS = ("run",), ("status", "reason")
#: A typo guard: a grid that large is almost certainly a mistake.
MAX_RUNS = 1_000_000


class Sweep:
    """A parametric sweep or Monte Carlo study of a model.

    Parameters
    ----------
    model : Model, dict, str or Path
        The base model: a :class:`slipbeam.Model`, a model dict, or a model file (TOML/JSON;
        relative to ``base_dir``). Parameters are applied to the model as written (a dict or the
        file's own tables), so defaults derived from other fields follow the varied values.
    parameters : sequence of Parameter or dict
        The varied inputs; dicts have the keys of a ``[[parameters]]`` table (``path``, ``name``,
        ``values`` or ``distribution``).
    method : {"grid", "list", "lhs", "random"}
        ``grid``: every combination of the parameters' values (the first parameter varies
        slowest); ``list``: the i-th values of all parameters together; ``lhs``: Latin
        hypercube samples of the distributions; ``random``: independent random samples.
    samples : int, optional
        Number of runs of ``lhs`` and ``random``.
    seed : int, optional
        Seed of ``numpy.random.default_rng``; drawn (and recorded in :meth:`to_dict`) if omitted.
    outputs : sequence of str, optional
        Output names (default :data:`DEFAULT_OUTPUTS`).
    point : Point or dict, optional
        Reference point of the deflection outputs (default: the analysis control point, else the
        point load with the largest |fy| on its layer, else the middle of the first span on the
        steel).
    base_dir : str or Path, optional
        Folder that a relative model path is relative to (default: the current folder).

    Raises
    ------
    SweepError
        If a field is invalid; the message names it (``sweep.parameters[1].distribution.std:
        must be > 0, got -1``). An invalid base model is reported under ``sweep.model``.
    OSError
        If the model file cannot be read.

    Examples
    --------
    >>> from slipbeam.sweep import Sweep
    >>> s = Sweep("examples/newmark.toml", [{"path": "loads.0.fy", "values": [-1e3, -2e3]},
    ...                                    {"path": "connection.shear.k", "values": [50, 100, 200]}])
    >>> s.n_runs
    6
    >>> s.samples()[1]
    {'run': 1, 'loads.0.fy': -1000.0, 'connection.shear.k': 100}
    """

    def __init__(
        self,
        model: Model | Mapping[str, Any] | str | Path,
        parameters: Sequence[Parameter | Mapping[str, Any]],
        *,
        method: str = "grid",
        samples: int | None = None,
        seed: int | None = None,
        outputs: Sequence[str] | None = None,
        point: Point | Mapping[str, Any] | None = None,
        base_dir: str | Path | None = None,
        title: str | None = None,
    ) -> None:
        self.title = title
        self.model_file: Path | None = None
        self._defaults: dict[str, Any] = {}
        self._model = self._load_model(model, Path(base_dir) if base_dir is not None else Path.cwd())
        if method not in METHODS:
            expected = ", ".join(f'"{m}"' for m in METHODS)
            raise SweepError("sweep.sampling.method", f"must be one of {expected}, got {_show(method)}")
        self.method = method
        self.n_samples = self._check_samples(samples)
        self.seed = self._check_seed(seed)
        if parameters is None:
            raise SweepError("sweep.parameters", "required: at least one [[parameters]] table with a path")
        if isinstance(parameters, str | bytes | Mapping) or not isinstance(parameters, Sequence):
            raise SweepError("sweep.parameters", "must be a list of [[parameters]] tables")
        if not parameters:
            raise SweepError("sweep.parameters", "give at least one parameter ([[parameters]] with a path)")
        self.parameters: tuple[Parameter, ...] = tuple(
            self._parse_parameter(p, f"sweep.parameters[{i}]") for i, p in enumerate(parameters)
        )
        self._check_parameters()
        self.point = self._parse_point(point)
        self.outputs: tuple[str, ...] = tuple(self._parse_outputs(outputs))
        self._values = self._draw()

    # ---- construction ------------------------------------------------------------------------

    @classmethod
    def from_dict(cls, doc: Mapping[str, Any], base_dir: str | Path | None = None) -> Sweep:
        """A sweep from the tables of a sweep file.

        Parameters
        ----------
        doc : dict
            ``model``, ``[sampling]``, ``[[parameters]]``, ``[outputs]`` and optional ``title``
            (see ``docs/sweeps.md``). ``model`` is a path or an inline model table.
        base_dir : str or Path, optional
            Folder a relative ``model`` path is relative to (default: the current folder).
        """
        doc = _table(doc, "sweep", "{ model = ..., sampling = ..., parameters = [...] }")
        _known_keys(doc, ("title", "model", "sampling", "parameters", "outputs"), "sweep")
        if "model" not in doc:
            raise SweepError("sweep.model", 'required: the model file, e.g. model = "pi4.toml"')
        sampling = _table(doc.get("sampling", {}), "sweep.sampling", '{ method = "grid" }')
        _known_keys(sampling, ("method", "samples", "seed"), "sweep.sampling")
        outputs = _table(doc.get("outputs", {}), "sweep.outputs", '{ names = ["peak_load"] }')
        _known_keys(outputs, ("names", "point"), "sweep.outputs")
        names = outputs.get("names")
        if names is not None and (isinstance(names, str) or not isinstance(names, Sequence)):
            raise SweepError(
                "sweep.outputs.names", f'must be a list of names like ["peak_load"], got {_show(names)}'
            )
        title = doc.get("title")
        if title is not None and not isinstance(title, str):
            raise SweepError("sweep.title", f"must be a text, got {_show(title)}")
        return cls(
            doc["model"],
            doc.get("parameters"),  # type: ignore[arg-type]
            method=sampling.get("method", "grid"),
            samples=sampling.get("samples"),
            seed=sampling.get("seed"),
            outputs=names,
            point=outputs.get("point"),
            base_dir=base_dir,
            title=title,
        )

    @classmethod
    def from_file(cls, path: str | Path) -> Sweep:
        """A sweep from a TOML (or ``.json``) sweep file; the model path is relative to it.

        Raises
        ------
        SweepError
            If the file is not valid TOML/JSON or a field is invalid.
        OSError
            If the sweep file or the model file cannot be read.
        """
        p = Path(path)
        doc = _read_document(p, "sweep")
        return cls.from_dict(doc, base_dir=p.resolve().parent)

    def _load_model(self, model: Any, base_dir: Path) -> dict[str, Any]:
        if isinstance(model, Model):
            try:
                model.check()
            except _core.ModelError as exc:
                raise SweepError("sweep.model", f"the model: {_model_error_text(exc)}") from None
            self._defaults = model.spec
            return model.spec
        if isinstance(model, Mapping):
            raw = copy.deepcopy(dict(model))
            label = "the inline model"
        elif isinstance(model, str | Path):
            path = Path(model)
            if path.suffix.lower() not in (".toml", ".json"):
                raise SweepError(
                    "sweep.model",
                    f"must name a model file ending in .toml or .json (relative to the sweep file), "
                    f"got {_show(model)}",
                )
            if not path.is_absolute():
                path = base_dir / path
            self.model_file = path.resolve()
            raw = _read_document(path, "sweep.model")  # OSError if unreadable
            label = str(model)
            try:  # the model's own reader: TOML/JSON-specific checks (duplicate keys, ...)
                Model.from_file(path)
            except _core.ModelError as exc:
                raise SweepError("sweep.model", f"{label}: {_model_error_text(exc)}") from None
        else:
            raise SweepError("sweep.model", f"must be a model file name or a model table, got {_show(model)}")
        try:
            base = Model.from_dict(raw)
            base.check()  # the values too (E > 0, ...), and mechanisms
            self._defaults = base.spec
        except _core.ModelError as exc:
            raise SweepError("sweep.model", f"{label}: {_model_error_text(exc)}") from None
        return raw

    def _check_samples(self, samples: Any) -> int | None:
        where = "sweep.sampling.samples"
        if self.method in ("grid", "list"):
            if samples is not None:
                raise SweepError(
                    where, f'only for "lhs" and "random" ("{self.method}" runs every value given)'
                )
            return None
        if samples is None:
            raise SweepError(where, f'required for method "{self.method}": the number of runs')
        if not isinstance(samples, int) or isinstance(samples, bool) or samples < 1:
            shown = repr(samples) if isinstance(samples, float) else _show(samples)
            raise SweepError(where, f"must be a whole number ≥ 1, got {shown}")
        if samples > MAX_RUNS:
            raise SweepError(where, f"must be ≤ {MAX_RUNS}, got {samples}")
        return samples

    @staticmethod
    def _check_seed(seed: Any) -> int:
        if seed is None:
            return secrets.randbits(63)
        if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
            shown = repr(seed) if isinstance(seed, float) else _show(seed)
            raise SweepError("sweep.sampling.seed", f"must be a whole number ≥ 0, got {shown}")
        return seed

    def _parse_parameter(self, p: Parameter | Mapping[str, Any], where: str) -> Parameter:
        if isinstance(p, Parameter):
            given = {"path": p.path, "name": p.name, "values": p.values, "distribution": p.distribution}
            table: Mapping[str, Any] = {k: v for k, v in given.items() if v is not None}
        else:
            table = _table(p, where, '{ path = "layers.steel.section.material.fy", values = [235, 355] }')
        _known_keys(table, ("path", "name", "values", "distribution"), where)
        if "path" not in table:
            raise SweepError(f"{where}.path", 'required: where the value goes, e.g. "loads.0.fy"')
        path = table["path"]
        try:
            keys = parse_path(path)
        except ValueError as exc:
            raise SweepError(f"{where}.path", str(exc)) from None
        name = table.get("name", path)
        if not isinstance(name, str) or not name.strip():
            raise SweepError(f"{where}.name", f"must be a non-empty text, got {_show(name)}")
        values, dist = table.get("values"), table.get("distribution")
        if self.method in ("grid", "list"):
            if dist is not None:
                raise SweepError(
                    f"{where}.distribution",
                    f'method "{self.method}" takes `values`; distributions are for "lhs" and "random"',
                )
            if values is None:
                raise SweepError(f"{where}.values", f'required for method "{self.method}"')
            if isinstance(values, str | bytes | Mapping) or not isinstance(values, Sequence) or not values:
                raise SweepError(f"{where}.values", f"must be a non-empty list, got {_show(values)}")
            for j, v in enumerate(values):
                if v is None or (isinstance(v, float) and not math.isfinite(v)):
                    raise SweepError(f"{where}.values[{j}]", f"must be a finite value, got {_show(v)}")
                if isinstance(v, int) and not isinstance(v, bool) and abs(v) > 2**1023:
                    digits = len(str(abs(v)))
                    raise SweepError(
                        f"{where}.values[{j}]", f"must be a finite value, got an integer of {digits} digits"
                    )
            param = Parameter(path, name, values=tuple(values))
        else:
            if values is not None:
                raise SweepError(
                    f"{where}.values",
                    f'method "{self.method}" samples a `distribution`; `values` are for "grid" and "list"',
                )
            if dist is None:
                raise SweepError(f"{where}.distribution", f'required for method "{self.method}"')
            param = Parameter(path, name, distribution=_parse_distribution(dist, f"{where}.distribution"))
        self._check_against_model(param, keys, where)
        return param

    def _check_against_model(self, param: Parameter, keys: tuple[Key, ...], where: str) -> None:
        """Applies the parameter's values (or its median) alone to the base model: a path the
        model does not have is an error of the sweep; other rejected values fail their runs."""
        canon = format_path(keys)
        trials = list(param.values) if param.values is not None else [param.distribution.median()]  # type: ignore[union-attr]
        seen: set[str] = set()
        for value in trials:
            token = _show(value)
            if token in seen:
                continue
            seen.add(token)
            spec = copy.deepcopy(self._model)
            try:
                _set_path(spec, keys, value, self._defaults)
            except _PathError as exc:
                raise SweepError(f"{where}.path", str(exc)) from None
            try:
                Model.from_dict(spec)
            except _core.ModelError as exc:
                for p, m in getattr(exc, "issues", None) or []:
                    on_path = p == "" or canon == p or canon.startswith((p + ".", p + "["))
                    if on_path and "unknown field" in m:
                        raise SweepError(
                            f"{where}.path", f"{param.path} is not in the model: {p}: {m}"
                        ) from None
                    if param.distribution is not None and p == canon and "invalid type" in m:
                        raise SweepError(
                            f"{where}.distribution",
                            f"{p} does not take a number drawn from a distribution: {m}",
                        ) from None

    def _check_parameters(self) -> None:
        seen: dict[str, int] = {}
        for i, p in enumerate(self.parameters):
            canon = format_path(p.keys)
            for other, j in seen.items():
                if (
                    canon == other
                    or canon.startswith((other + ".", other + "["))
                    or other.startswith((canon + ".", canon + "["))
                ):
                    raise SweepError(
                        f"sweep.parameters[{i}].path",
                        f"{p.path} overlaps {self.parameters[j].path} of sweep.parameters[{j}]",
                    )
            seen[canon] = i
        names: dict[str, int] = {}
        for i, p in enumerate(self.parameters):
            if p.name in names:
                raise SweepError(
                    f"sweep.parameters[{i}].name",
                    f"{p.name!r} is already the name of sweep.parameters[{names[p.name]}]",
                )
            if p.name in (*_LEAD_COLUMNS, *_STATUS_COLUMNS):
                raise SweepError(f"sweep.parameters[{i}].name", f"{p.name!r} is reserved for a table column")
            names[p.name] = i
        if self.method == "list":
            n0 = len(self.parameters[0].values or ())
            for i, p in enumerate(self.parameters[1:], start=1):
                if len(p.values or ()) != n0:
                    raise SweepError(
                        f"sweep.parameters[{i}].values",
                        f'method "list" takes the i-th value of every parameter together: '
                        f"{len(p.values or ())} values here, {n0} in sweep.parameters[0]",
                    )
        if self.method == "grid":
            n = math.prod(len(p.values or ()) for p in self.parameters)
            if n > MAX_RUNS:
                raise SweepError("sweep.parameters", f"the grid has {n} combinations, more than {MAX_RUNS}")

    def _parse_point(self, point: Any) -> Point | None:
        where = "sweep.outputs.point"
        if point is None or isinstance(point, Point):
            table = None if point is None else {"x": point.x, "layer": point.layer}
        else:
            table = dict(_table(point, where, '{ x = 2500, layer = "steel" }'))
        if table is None:
            return None
        _known_keys(table, ("x", "layer"), where)
        if "x" not in table:
            raise SweepError(f"{where}.x", "required: the position of the reference point [mm]")
        x = _number(table, "x", where)
        length = sum(float(s) for s in _get_path(self._model, ("beam", "spans")) or [])
        if not 0 <= x <= length:
            raise SweepError(
                f"{where}.x", f"must lie on the beam (0 ≤ x ≤ {_show(length)} mm), got {_show(x)}"
            )
        layer = table.get("layer", "steel")
        if layer not in ("steel", "concrete"):
            raise SweepError(f"{where}.layer", f'must be "steel" or "concrete", got {_show(layer)}')
        return Point(x, layer)

    def _parse_outputs(self, outputs: Sequence[str] | None) -> list[str]:
        names = list(DEFAULT_OUTPUTS if outputs is None else outputs)
        if not names:
            raise SweepError("sweep.outputs.names", "give at least one output name")
        taken = {*_LEAD_COLUMNS, *_STATUS_COLUMNS, *(p.name for p in self.parameters)}
        parsed: list[str] = []
        for i, name in enumerate(names):
            where = f"sweep.outputs.names[{i}]"
            out = _parse_output(name, where)
            if out.name in parsed:
                raise SweepError(where, f"{out.name!r} is listed twice")
            if out.name in taken:
                raise SweepError(
                    where, f"{out.name!r} is already a column (a parameter name or run/status/reason)"
                )
            parsed.append(out.name)
        return parsed

    # ---- sampling -----------------------------------------------------------------------------

    def _draw(self) -> list[tuple[Any, ...]]:
        if self.method == "grid":
            return list(itertools.product(*(p.values or () for p in self.parameters)))
        if self.method == "list":
            return list(zip(*(p.values or () for p in self.parameters), strict=True))
        n = self.n_samples or 0
        rng = np.random.default_rng(self.seed)
        columns: list[np.ndarray] = []
        for k, p in enumerate(self.parameters):
            dist = p.distribution
            assert dist is not None
            where = f"sweep.parameters[{k}].distribution"
            try:
                with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
                    if self.method == "random":
                        column = np.asarray(dist.draw(rng, n), dtype=float)
                    else:  # lhs: one sample per stratum [k/n, (k+1)/n) of each dimension
                        strata = rng.permutation(n)
                        u = (strata + rng.random(n)) / n
                        u = np.clip(u, np.nextafter(0.0, 1.0), np.nextafter(1.0, 0.0))
                        column = np.asarray(dist.ppf(u), dtype=float)
            except (OverflowError, ValueError, ArithmeticError) as exc:
                raise SweepError(where, f"cannot be sampled ({type(exc).__name__}: {exc})") from None
            bad = np.flatnonzero(~np.isfinite(column))
            if len(bad):
                raise SweepError(
                    where,
                    f"gives samples that are not finite numbers ({float(column[bad[0]])!r} for run {bad[0]}, "
                    f"{len(bad)} of {n}): the distribution is too wide for floating point",
                )
            columns.append(column)
        return [tuple(float(c[i]) for c in columns) for i in range(n)]

    @property
    def n_runs(self) -> int:
        """Number of runs."""
        return len(self._values)

    def samples(self) -> list[dict[str, Any]]:
        """The parameter values of every run: ``{"run": i, name: value, ...}``, by run index.

        Drawn once, when the sweep is made: calling this again gives the same values.
        """
        return [
            {"run": i, **{p.name: v for p, v in zip(self.parameters, values, strict=True)}}
            for i, values in enumerate(self._values)
        ]

    @property
    def model(self) -> dict[str, Any]:
        """The base model as a dict (a copy)."""
        return copy.deepcopy(self._model)

    def model_spec(self, run: int) -> dict[str, Any]:
        """The model dict of run ``run``: the base model with that run's parameter values."""
        spec = copy.deepcopy(self._model)
        for p, v in zip(self.parameters, self._values[run], strict=True):
            _set_path(spec, p.keys, copy.deepcopy(v), self._defaults)
        return spec

    def to_dict(self, inline_model: bool = False) -> dict[str, Any]:
        """The resolved sweep (seed included) as a sweep-file dict.

        Parameters
        ----------
        inline_model : bool
            Put the base model itself under ``model`` instead of its file name.
        """
        model: Any = self.model if inline_model or self.model_file is None else str(self.model_file)
        sampling: dict[str, Any] = {"method": self.method, "seed": self.seed}
        if self.n_samples is not None:
            sampling["samples"] = self.n_samples
        outputs: dict[str, Any] = {"names": list(self.outputs)}
        if self.point is not None:
            outputs["point"] = {"x": self.point.x, "layer": self.point.layer}
        doc: dict[str, Any] = {"title": self.title} if self.title else {}
        doc.update(
            model=model,
            sampling=sampling,
            parameters=[p.to_dict() for p in self.parameters],
            outputs=outputs,
        )
        return doc

    def _job(self) -> _Job:
        return _Job(
            base=self._model,
            defaults=self._defaults,
            keys=tuple(p.keys for p in self.parameters),
            outputs=tuple(_parse_output(n, "") for n in self.outputs),
            point=self.point,
        )

    def __repr__(self) -> str:
        names = ", ".join(p.name for p in self.parameters)
        return f"Sweep({self.method}, {self.n_runs} runs, parameters: {names})"
