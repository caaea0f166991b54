"""Results of an analysis as numpy arrays with their coordinates.

Units: mm, rad, N, N·mm, N/mm. Steps are indexed from 0 (first converged step); ``step=-1`` is
the last converged step.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam import _core
from slipbeam._core import SlipbeamError

_COLUMNS = _core.columns()
#: Columns of the nodal array (the element fields of the core): both layers' displacements,
#: then slip and gap.
NODE_FIELDS: tuple[str, ...] = tuple(_COLUMNS["nodes"])
#: Columns of the integration-point array: generalised strains, then stresses.
POINT_FIELDS: tuple[str, ...] = tuple(_COLUMNS["points"])
#: Units of every field.
UNITS = {
    "u_a": "mm", "v_a": "mm", "theta_a": "rad", "u_b": "mm", "v_b": "mm", "theta_b": "rad",
    "slip": "mm", "gap": "mm", "eps_a": "-", "kappa_a": "1/mm", "eps_b": "-", "kappa_b": "1/mm",
    "N_a": "N", "M_a": "N·mm", "N_b": "N", "M_b": "N·mm", "D": "N/mm", "V": "N/mm",
}  # fmt: skip


#: Columns of the connector array (then the two status codes).
CONNECTOR_FIELDS: tuple[str, ...] = tuple(_COLUMNS["connectors"][:6])
#: Columns of the contact array.
CONTACT_FIELDS: tuple[str, ...] = tuple(_COLUMNS["contact"])
#: Status codes of fibres and connectors.
STATUS_NAMES = ("elastic", "cracked", "yielded", "crushed", "fractured")
#: Columns of the per-step table (``history(field, "steps")``, ``to_dataframe("steps")``).
STEP_FIELDS = (
    "load_factor",
    "total_load",
    "iterations",
    "cuts",
    "uzawa",
    "max_penetration",
    "residual",
    "bridge",
    "snap_back",
    "stage",
    "time",
)
#: Where each nodal and integration-point field lives: ``steel`` (a), ``concrete`` (b) or
#: ``interface`` (slip, gap, connector forces).
FIELD_LAYER = {
    **{f: "steel" for f in ("u_a", "v_a", "theta_a", "eps_a", "kappa_a", "N_a", "M_a")},
    **{f: "concrete" for f in ("u_b", "v_b", "theta_b", "eps_b", "kappa_b", "N_b", "M_b")},
    **{f: "interface" for f in ("slip", "gap", "D", "V")},
}


class ConvergenceError(SlipbeamError):
    """The analysis stopped before reaching its target (the converged steps are kept)."""


class NotStoredError(SlipbeamError, LookupError):
    """A field table that the run did not store at the step asked for: the model's ``[output]``
    leaves it out (``fields``) or keeps it at fewer steps (``every``, :attr:`Results.field_steps`)."""


#: The field tables of a step that ``[output]`` selects (the nodal values, reactions and step
#: columns are stored at every step).
TABLES = ("points", "connectors", "contact", "fibers")


class Results:
    """Converged steps of an analysis.

    Attributes
    ----------
    x : numpy.ndarray
        Node positions [mm], shape (n_nodes,).
    load_factor : numpy.ndarray
        Load factor of every converged step, shape (n_steps,).
    stopped : str or None
        Why the analysis stopped early, or None if it reached its target.
    spec : dict or None
        The normalised model spec the results come from (set by :meth:`Model.run`; None for
        results built from the core's output alone). :meth:`control_point` uses it.
    events : list of dict
        First occurrences along the path, in order: ``step``, ``load_factor``, ``kind``
        (``steel_yields``, ``reinforcement_yields``, ``concrete_cracks``, ``concrete_crushes``,
        ``connectors_yield_in_shear``, ``connectors_yield_in_uplift``), ``layer`` (``steel``,
        ``concrete`` or ``interface``), ``x`` [mm] the governing point (of the points where it
        happens at that step, the one of largest |strain| for yielding, tensile strain for
        cracking, compressive strain for crushing, |slip| or |gap| for connectors), ``x_start``
        and ``x_end`` [mm] the first and last of those points, ``count`` their number, and
        ``what`` (a sentence); then every ``connectors_fracture`` at the step where connectors
        pass their ultimate slip, with ``slip`` [mm] as well: one per stud row (discrete studs,
        ``count`` 1); with a smeared connection one per step and contiguous zone of integration
        points, from ``x_start`` to ``x_end``, ``count`` points, ``slip`` the largest in
        magnitude (at ``x``).
    derived : list of dict
        Values the core derived from the input (stud strengths): ``field``, ``value``, ``unit``,
        ``source``.

    Examples
    --------
    >>> import slipbeam
    >>> r = slipbeam.run("examples/newmark.toml")
    >>> r.node_values("slip").shape == r.x.shape
    True
    """

    def __init__(self, raw: dict[str, Any], spec: dict[str, Any] | None = None) -> None:
        self._raw = raw
        self.spec: dict[str, Any] | None = spec
        self._design: Any = None
        self.title: str = raw["title"]
        #: Notes, one sentence each: values derived from the input (e.g. stud strengths), the
        #: constant-load stage and the snap-back bridges of the path.
        self.notes: list[str] = list(raw["notes"])
        self.x: np.ndarray = raw["node_x"]
        self.elements: np.ndarray = raw["elements"].astype(int)
        self.load_factor: np.ndarray = raw["load_factor"]
        self.iterations: np.ndarray = raw["iterations"].astype(int)
        self.residuals: list[np.ndarray] = raw["residuals"]
        self.point_x: np.ndarray = raw["point_x"]
        self.point_element: np.ndarray = raw["point_element"].astype(int)
        self.restraints: list[dict[str, Any]] = raw["restraints"]
        self.stopped: str | None = raw["stopped"]
        self.ended: str = raw["ended"]
        #: Largest penetration of every step [mm] (contact points and 21 samples per element).
        self.max_penetration: np.ndarray = raw["max_penetration"]
        #: True for the steps taken by a snap-back bridge (indirect control of the softening
        #: hinge, not the displacement control asked for): equilibrium states on the snap-back
        #: branch, where the controlled deflection may fall back (:meth:`controlled_response`).
        self.bridge: np.ndarray = raw["bridge"].astype(bool)
        #: True for the steps on which the controlled deflection went back (against the
        #: direction of the target; under arc length without a control DOF, of the largest
        #: point load): steps on a snap-back branch, whatever the control that took them
        #: (a bridge, the arc length, the dissipation control). A displacement-controlled test
        #: records a vertical drop instead (:meth:`controlled_response`).
        self.snap_back: np.ndarray = raw["snap_back"].astype(bool)
        #: Uzawa multiplier updates of every step.
        self.uzawa: np.ndarray = raw["uzawa"].astype(int)
        self.cuts: np.ndarray = raw["cuts"].astype(int)
        #: The stage of every step (0-based index into :attr:`stages`).
        self.stage: np.ndarray = raw["stage"].astype(int)
        #: The time of every step: the age of the slab's concrete [days] (NaN without a
        #: time-dependent concrete, ``layers.concrete.time``).
        self.time: np.ndarray = np.asarray(raw["time"], dtype=float)
        #: The stages run, in order: ``name``, ``first_step`` (0-based), ``steps`` (how many
        #: converged steps it stored) and ``ended`` (its target, or why the run stopped in it).
        #: A model without construction stages has one stage, ``loading`` (after ``constant
        #: loads`` when it has constant loads).
        self.stages: list[dict[str, Any]] = [dict(s) for s in raw["stages"]]
        #: True when the model has construction stages (``stages`` in the model file).
        self.staged: bool = bool(raw["staged"])
        self.events: list[dict[str, Any]] = [dict(e) for e in raw["events"]]
        for e in self.events:
            e["stage"] = self.stages[int(self.stage[e["step"]])]["name"] if self.n_steps else None
        self.derived: list[dict[str, Any]] = [dict(d) for d in raw["derived"]]
        #: The checkpoint file written by :meth:`~slipbeam.Model.run` with ``save_after``
        #: (None when none was asked for, or the run did not finish that stage).
        self.checkpoint: Path | None = None
        #: Why the checkpoint asked for was not written (None when it was, or none was asked for).
        self.checkpoint_error: str | None = None
        #: The work the run took, discarded attempts included (cut increments, Uzawa passes,
        #: repetitions with refined contact): ``assemblies`` (evaluations of every element),
        #: ``factorisations`` of the tangent and ``solves`` with one.
        self.work: dict[str, int] = {k: int(v) for k, v in dict(raw.get("work", {})).items()}
        #: The steps (0-based, increasing) that keep their field tables (points, connectors,
        #: contact, fibres): every step by default; with the model's ``[output] every = n``,
        #: every n-th step of each stage from its first, each stage's last step and peak
        #: (largest load factor) and every step of :attr:`events`. The rows of the field
        #: tables in :meth:`history`, :meth:`to_dataframe` and :meth:`to_xarray`.
        self.field_steps: np.ndarray = np.asarray(raw.get("field_steps", np.arange(self.n_steps)), dtype=int)
        #: The field tables stored (:data:`TABLES`; the model's ``[output] fields``).
        self.tables: tuple[str, ...] = tuple(raw.get("tables", TABLES))
        self._field_row = {int(k): i for i, k in enumerate(self.field_steps)}

    @classmethod
    def load(cls, outdir: str | Path) -> Results:
        """The results of a run written to ``outdir`` (``slipbeam run -o OUTDIR``,
        :func:`slipbeam.output.write_results`), read back from its Parquet tables without
        solving: the same arrays as the live results (bit for bit), the same spec, stages,
        events and notes.

        Raises
        ------
        ValueError
            When ``outdir`` holds no slipbeam results, results of another format, or no
            Parquet tables (written with ``--format csv`` only).

        Examples
        --------
        >>> import slipbeam, tempfile, pathlib
        >>> from slipbeam.output import write_results
        >>> r = slipbeam.run("examples/newmark.toml")
        >>> out = write_results(r, pathlib.Path(tempfile.mkdtemp()) / "out")
        >>> bool((slipbeam.Results.load(out).node_values("slip") == r.node_values("slip")).all())
        True
        """
        from slipbeam import store

        raw, spec = store.read(outdir)
        return cls(raw, spec=spec)

    def to_xarray(self) -> Any:
        """The results as an ``xarray.Dataset`` (all converged steps).

        Dimensions: ``step`` (every converged step), ``field_step`` (the steps that keep their
        field tables, :attr:`field_steps`: every step unless the model's ``[output]`` thins
        them; its coordinate holds their step numbers); ``node``, ``point`` (integration
        points, element by element), ``connector``, ``contact_point``, ``restraint``,
        ``element``, ``fiber_steel`` and ``fiber_concrete``. Variables: every
        :data:`NODE_FIELDS` (step, node), every :data:`POINT_FIELDS` (field_step, point;
        ``slip`` and ``gap`` there as ``point_slip``, ``point_gap``), the connectors'
        ``connector_x, connector_slip, connector_gap, connector_shear, connector_normal,
        connector_element, shear_status, uplift_status`` (field_step, connector), the contact
        points' ``contact_x, contact_gap, contact_force, contact_weight, contact_element``
        (field_step, contact_point), ``reaction`` (step, restraint), ``bubble_a, bubble_b``
        (step, element), the fibres' ``strain_steel, stress_steel, status_steel`` (field_step,
        point, fiber_steel) and the same for the concrete, and the per-step columns of
        :data:`STEP_FIELDS`. A table that ``[output]`` leaves out has no variables.
        Coordinates: ``x`` (node), ``point_x`` and ``point_element`` (point),
        ``y_steel``/``y_concrete`` and ``area_*`` of the fibres, ``load_factor``, ``time`` and
        ``stage`` (step), ``field_step``. Status codes index :data:`STATUS_NAMES`.
        Attributes: the title, ``units`` (a JSON string of :data:`UNITS`) and ``completed``.
        Write it with ``to_netcdf`` (needs a NetCDF engine: scipy or netCDF4).

        Raises
        ------
        ImportError
            If xarray is not installed (an optional dependency: ``pip install xarray``).
        """
        try:
            xr = importlib.import_module("xarray")
        except ImportError:
            raise ImportError("to_xarray needs xarray: pip install xarray") from None
        import json

        raw = self._raw
        data: dict[str, Any] = {}
        for k, f in enumerate(NODE_FIELDS):
            data[f] = (("step", "node"), raw["nodes"][:, :, k])
        stored = set(self.tables)
        if "points" in stored:
            for k, f in enumerate(POINT_FIELDS):
                name = f"point_{f}" if f in NODE_FIELDS else f
                data[name] = (("field_step", "point"), raw["points"][:, :, k])
        if "connectors" in stored:
            for k, f in enumerate(_COLUMNS["connectors"]):
                name = f if f.endswith("_status") else f"connector_{f}"
                data[name] = (("field_step", "connector"), raw["connectors"][:, :, k])
        if "contact" in stored:
            for k, f in enumerate(CONTACT_FIELDS):
                data[f"contact_{f}"] = (("field_step", "contact_point"), raw["contact"][:, :, k])
        data["reaction"] = (("step", "restraint"), raw["reactions"])
        data["bubble_a"] = (("step", "element"), raw["bubbles"][:, :, 0])
        data["bubble_b"] = (("step", "element"), raw["bubbles"][:, :, 1])
        coords: dict[str, Any] = {
            "x": ("node", self.x),
            "point_x": ("point", self.point_x),
            "point_element": ("point", self.point_element),
            "load_factor": ("step", self.load_factor),
            "time": ("step", self.time),
            "stage": ("step", self.stage),
            "field_step": ("field_step", self.field_steps),
        }
        for layer, key in (("steel", "fibers_a"), ("concrete", "fibers_b")):
            dims = ("field_step", "point", f"fiber_{layer}")
            if "fibers" in stored:
                for f in ("strain", "stress", "status"):
                    data[f"{f}_{layer}"] = (dims, raw[f"{key}_{f}"])
            coords[f"y_{layer}"] = (f"fiber_{layer}", raw[f"{key}_y"])
            coords[f"area_{layer}"] = (f"fiber_{layer}", raw[f"{key}_area"])
        for f in STEP_FIELDS:
            if f not in ("load_factor", "time", "stage"):
                data[f] = (("step",), self._step_columns(f))
        attrs = {"title": self.title, "units": json.dumps(UNITS), "completed": int(self.completed)}
        return xr.Dataset(data, coords=coords, attrs=attrs)

    @property
    def timed(self) -> bool:
        """True when the steps have times (a time-dependent concrete: :attr:`time`)."""
        return bool(self.n_steps) and not bool(np.isnan(self.time).all())

    @property
    def n_steps(self) -> int:
        """Number of converged steps."""
        return len(self.load_factor)

    @property
    def completed(self) -> bool:
        """True if the analysis reached its target."""
        return self.stopped is None

    @property
    def interrupted(self) -> bool:
        """True if a Ctrl-C (or an interrupt raised by the progress callback) stopped the run at
        a step boundary; ``stopped`` then says after which step."""
        return bool(self._raw.get("interrupted", False))

    def stage_index(self, stage: int | str) -> int:
        """The index of a stage in :attr:`stages`, by index (negative counts from the end) or
        by name."""
        if isinstance(stage, str):
            names = [s["name"] for s in self.stages]
            if stage not in names:
                raise KeyError(f"no stage named {stage!r}: the stages are {', '.join(map(repr, names))}")
            return names.index(stage)
        if not -len(self.stages) <= stage < len(self.stages):
            raise IndexError(f"stage {stage} out of range: {len(self.stages)} stages ran")
        return stage % len(self.stages)

    def stage_steps(self, stage: int | str) -> range:
        """The (0-based) steps of a stage, by index or name."""
        s = self.stages[self.stage_index(stage)]
        return range(s["first_step"], s["first_step"] + s["steps"])

    def stage_end(self, stage: int | str) -> int:
        """The last (0-based) step of a stage, by index or name: the state at its end."""
        steps = self.stage_steps(stage)
        if not len(steps):
            raise ConvergenceError(f"stage {self.stages[self.stage_index(stage)]['name']!r} stored no step")
        return steps[-1]

    def raise_if_stopped(self) -> None:
        """Raises :class:`ConvergenceError` if the analysis stopped early."""
        if self.stopped is not None:
            raise ConvergenceError(self.stopped)

    def _step(self, step: int) -> int:
        if self.n_steps == 0:
            raise ConvergenceError(self.stopped or "the analysis has no converged step")
        if not -self.n_steps <= step < self.n_steps:
            raise IndexError(f"step {step} out of range: {self.n_steps} converged steps")
        return step % self.n_steps

    def _require(self, table: str) -> None:
        """Raises :class:`NotStoredError` if the field table ``table`` was not stored."""
        if table not in self.tables:
            stored = ", ".join(self.tables) or "none"
            raise NotStoredError(
                f"the {table} table was not stored: the model's [output] fields are {stored}"
            )

    def _table_row(self, table: str, step: int) -> int:
        """The row of step ``step`` in the field table ``table`` (:attr:`field_steps`)."""
        s = self._step(step)
        self._require(table)
        if s not in self._field_row:
            every = self._raw.get("every", 1)
            raise NotStoredError(
                f"step {s} did not keep its field tables ([output] every = {every}: they are kept at "
                "every n-th step of each stage, its last step, its peak and the steps of events; "
                "Results.field_steps lists them)"
            )
        return self._field_row[s]

    def _table(self, table: str, key: str) -> np.ndarray:
        """The whole field table ``key`` (rows :attr:`field_steps`), if ``table`` was stored."""
        self._require(table)
        return self._raw[key]

    def node_values(self, field: str, step: int = -1) -> np.ndarray:
        """Values of a nodal field at every node, shape (n_nodes,).

        Parameters
        ----------
        field : str
            One of ``u_a, v_a, theta_a, u_b, v_b, theta_b, slip, gap`` (a = steel, b = concrete).
        step : int
            Converged step index (default: the last).
        """
        if field not in NODE_FIELDS:
            raise KeyError(f"unknown nodal field {field!r}: expected one of {', '.join(NODE_FIELDS)}")
        return self._raw["nodes"][self._step(step), :, NODE_FIELDS.index(field)].copy()

    def point_values(self, field: str, step: int = -1) -> np.ndarray:
        """Values of an integration-point field, shape (n_points,), at :attr:`point_x`.

        Parameters
        ----------
        field : str
            One of ``eps_a, kappa_a, eps_b, kappa_b, slip, gap, N_a, M_a, N_b, M_b, D, V``.
        step : int
            Converged step index (default: the last).
        """
        if field not in POINT_FIELDS:
            raise KeyError(f"unknown point field {field!r}: expected one of {', '.join(POINT_FIELDS)}")
        return self._raw["points"][self._table_row("points", step), :, POINT_FIELDS.index(field)].copy()

    def connector_values(self, field: str, step: int = -1) -> np.ndarray:
        """Connector states, shape (n_connectors,): ``x`` [mm], ``slip``, ``gap`` [mm],
        ``shear``, ``normal`` (N/mm when smeared, N per stud when discrete), ``element``."""
        if field not in CONNECTOR_FIELDS:
            raise KeyError(
                f"unknown connector field {field!r}: expected one of {', '.join(CONNECTOR_FIELDS)}"
            )
        row = self._table_row("connectors", step)
        return self._raw["connectors"][row, :, CONNECTOR_FIELDS.index(field)].copy()

    def connector_status(self, step: int = -1) -> list[tuple[str, str]]:
        """(shear status, uplift status) of every connector: elastic or yielded."""
        c = self._raw["connectors"][self._table_row("connectors", step)]
        return [(STATUS_NAMES[int(a)], STATUS_NAMES[int(b)]) for a, b in zip(c[:, 6], c[:, 7], strict=True)]

    def contact_values(self, field: str, step: int = -1) -> np.ndarray:
        """Contact points (empty without contact): ``x`` [mm], ``gap`` [mm], ``force`` per unit
        length [N/mm] (compressive, > 0 where closed), ``weight`` (tributary length [mm]),
        ``element``."""
        if field not in CONTACT_FIELDS:
            raise KeyError(f"unknown contact field {field!r}: expected one of {', '.join(CONTACT_FIELDS)}")
        return self._raw["contact"][self._table_row("contact", step), :, CONTACT_FIELDS.index(field)].copy()

    def contact_status(self, step: int = -1) -> list[str]:
        """``"closed"`` (the contact carries a force) or ``"open"`` at every contact point."""
        return ["closed" if f > 0.0 else "open" for f in self.contact_values("force", step)]

    def fiber_layout(self, layer: str) -> dict[str, np.ndarray]:
        """Fibres of a layer (``"steel"`` or ``"concrete"``): ``y`` [mm] above its reference axis,
        ``area`` [mm²], ``concrete`` (bool). Empty for an elastic section."""
        k = self._layer_key(layer)
        return {
            "y": self._raw[f"fibers_{k}_y"].copy(),
            "area": self._raw[f"fibers_{k}_area"].copy(),
            "concrete": self._raw[f"fibers_{k}_concrete"].astype(bool),
        }

    def fiber_values(self, layer: str, field: str, step: int = -1) -> np.ndarray:
        """Fibre ``strain``, ``stress`` [MPa] or ``status`` (codes of :data:`STATUS_NAMES`) of a layer
        at every integration point, shape (n_points, n_fibres), rows at :attr:`point_x`."""
        if field not in ("strain", "stress", "status"):
            raise KeyError(f"unknown fibre field {field!r}: expected strain, stress or status")
        k = self._layer_key(layer)
        return self._raw[f"fibers_{k}_{field}"][self._table_row("fibers", step)].copy()

    @staticmethod
    def _layer_key(layer: str) -> str:
        if layer not in ("steel", "concrete"):
            raise ValueError(f"layer must be 'steel' or 'concrete', got {layer!r}")
        return "a" if layer == "steel" else "b"

    def deflection(self, x: float, step: int = -1, layer: str = "steel") -> float:
        """Downward deflection −v [mm] at position ``x``, interpolated with the element's cubic
        Hermite functions (exactly the finite-element field).

        Parameters
        ----------
        x : float
            Position along the beam [mm].
        step : int
            Converged step index.
        layer : {"steel", "concrete"}
            Which layer.
        """
        if layer not in ("steel", "concrete"):
            raise ValueError(f"layer must be 'steel' or 'concrete', got {layer!r}")
        return float(-self.value_at("v_a" if layer == "steel" else "v_b", x, step))

    def reactions(self, step: int = -1) -> list[dict[str, Any]]:
        """Support reactions: one dict per restrained DOF with ``x`` [mm], ``layer``, ``dof`` and
        ``value`` [N, or N·mm for θ]; positive along the global axes."""
        values = self._raw["reactions"][self._step(step)]
        return [dict(r, value=float(v)) for r, v in zip(self.restraints, values, strict=True)]

    # ------------------------------------------------------------------ coordinates and histories

    @property
    def length(self) -> float:
        """Length of the beam [mm]."""
        return float(self.x[-1] - self.x[0])

    @property
    def point_index(self) -> np.ndarray:
        """Index of every integration point inside its element (0, 1, …), shape (n_points,)."""
        first = np.searchsorted(self.point_element, self.point_element, side="left")
        return np.arange(len(self.point_element)) - first

    @property
    def point_xi(self) -> np.ndarray:
        """Natural coordinate ξ ∈ [0, 1] of every integration point in its element, shape (n_points,)."""
        i, j = self.elements[self.point_element, 0], self.elements[self.point_element, 1]
        return (self.point_x - self.x[i]) / (self.x[j] - self.x[i])

    def coordinates(self, kind: str = "nodes", layer: str | None = None) -> dict[str, np.ndarray]:
        """Where the values of :meth:`history` (and of ``*_values``) live.

        Parameters
        ----------
        kind : {"nodes", "points", "connectors", "contact", "fibers"}
            ``nodes``: ``x`` [mm] (the layer of a nodal field is in its name, see
            :data:`FIELD_LAYER`); ``points``: ``x`` [mm], ``element``, ``point`` (index in the
            element), ``xi`` (ξ in the element); ``connectors``: ``x`` [mm], ``element``;
            ``contact``: ``x`` [mm], ``element``, ``weight`` (tributary length [mm]); ``fibers``
            (needs ``layer``): ``y`` [mm] above the layer's reference axis, ``area`` [mm²] and
            ``concrete`` of every fibre, with the points' ``x``, ``element`` and ``point``.
        layer : {"steel", "concrete"}, optional
            The layer, for ``kind="fibers"``.

        Returns
        -------
        dict of str to numpy.ndarray
            Element indices count from 0, as everywhere in the Python API.
        """
        if kind == "nodes":
            return {"x": self.x.copy()}
        points = {"x": self.point_x.copy(), "element": self.point_element.copy()}
        if kind == "points":
            return {**points, "point": self.point_index, "xi": self.point_xi}
        if kind in ("connectors", "contact"):
            table = self._table(kind, kind)
            cols = CONNECTOR_FIELDS if kind == "connectors" else CONTACT_FIELDS
            first = table[0] if len(table) else np.zeros((0, len(cols)))
            out = {
                "x": first[:, cols.index("x")].copy(),
                "element": first[:, cols.index("element")].astype(int),
            }
            if kind == "contact":
                out["weight"] = first[:, CONTACT_FIELDS.index("weight")].copy()
            return out
        if kind == "fibers":
            if layer is None:
                raise ValueError("coordinates('fibers') needs layer='steel' or layer='concrete'")
            return {**self.fiber_layout(layer), **points, "point": self.point_index}
        raise ValueError(f"unknown kind {kind!r}: expected nodes, points, connectors, contact or fibers")

    def history(self, field: str, kind: str = "nodes", layer: str | None = None) -> np.ndarray:
        """A field at every converged step: shape (n_steps, n_locations), or
        (n_steps, n_points, n_fibres) for fibres; the locations are :meth:`coordinates`. The
        field tables (points, connectors, contact, fibres) have a row for each of
        :attr:`field_steps` (every step unless the model's ``[output]`` thins them).

        Parameters
        ----------
        field : str
            A column of ``kind``: :data:`NODE_FIELDS`, :data:`POINT_FIELDS`,
            :data:`CONNECTOR_FIELDS`, :data:`CONTACT_FIELDS`, :data:`STEP_FIELDS` or the fibre
            fields ``strain``, ``stress``, ``status``.
        kind : {"nodes", "points", "connectors", "contact", "steps", "fibers"}
            Which table (``slip`` and ``gap`` exist at nodes, points and connectors).
        layer : {"steel", "concrete"}, optional
            The layer, for ``kind="fibers"``.

        Examples
        --------
        >>> import slipbeam
        >>> r = slipbeam.run("examples/newmark.toml")
        >>> r.history("v_a").shape == (r.n_steps, len(r.x))
        True
        """
        tables = {
            "nodes": ("nodes", NODE_FIELDS),
            "points": ("points", POINT_FIELDS),
            "connectors": ("connectors", CONNECTOR_FIELDS),
            "contact": ("contact", CONTACT_FIELDS),
        }
        if kind in tables:
            key, cols = tables[kind]
            if field not in cols:
                raise KeyError(f"unknown {kind} field {field!r}: expected one of {', '.join(cols)}")
            if kind == "nodes":
                return self._raw[key][:, :, cols.index(field)].copy()
            return self._table(kind, key)[:, :, cols.index(field)].copy()
        if kind == "steps":
            return self._step_columns(field)
        if kind == "fibers":
            if field not in ("strain", "stress", "status"):
                raise KeyError(f"unknown fibre field {field!r}: expected strain, stress or status")
            if layer is None:
                raise ValueError("history(..., kind='fibers') needs layer='steel' or layer='concrete'")
            return self._table("fibers", f"fibers_{self._layer_key(layer)}_{field}").copy()
        raise ValueError(
            f"unknown kind {kind!r}: expected nodes, points, connectors, contact, steps or fibers"
        )

    def _step_columns(self, field: str) -> np.ndarray:
        columns: dict[str, Any] = {
            "load_factor": lambda: self.load_factor.copy(),
            "total_load": self.total_load,
            "iterations": lambda: self.iterations.copy(),
            "cuts": lambda: self.cuts.copy(),
            "uzawa": lambda: self.uzawa.copy(),
            "max_penetration": lambda: self.max_penetration.copy(),
            "residual": lambda: np.array([float(r[-1]) if len(r) else np.nan for r in self.residuals]),
            "bridge": lambda: self.bridge.astype(float),
            "snap_back": lambda: self.snap_back.astype(float),
            "stage": lambda: self.stage.astype(float),
            "time": lambda: self.time.copy(),
        }
        if field not in columns:
            raise KeyError(f"unknown step field {field!r}: expected one of {', '.join(STEP_FIELDS)}")
        return np.asarray(columns[field](), dtype=float)

    def total_load(self) -> np.ndarray:
        """Total vertical load of every step [N]: the sum of the vertical reactions, which equals
        the applied vertical load (upward positive reactions, so positive under gravity loads),
        shape (n_steps,)."""
        rows = [k for k, r in enumerate(self.restraints) if r["dof"] == "v"]
        return self._raw["reactions"][:, rows].sum(axis=1) + 0.0 if rows else np.zeros(self.n_steps)

    def history_at(self, field: str, x: float) -> np.ndarray:
        """:meth:`value_at` of ``field`` at ``x`` [mm] for every converged step, shape (n_steps,).

        Examples
        --------
        >>> import slipbeam
        >>> r = slipbeam.run("examples/newmark.toml")
        >>> round(-float(r.history_at("v_a", 2500.0)[-1]), 3)
        4.13
        """
        return np.array([self.value_at(field, x, s) for s in range(self.n_steps)], dtype=float)

    # ------------------------------------------------------------------ fields between nodes

    def value_at(self, field: str, x: float | np.ndarray | list[float], step: int = -1) -> Any:
        """A field at any position, interpolated consistently with the element.

        Nodal fields (:data:`NODE_FIELDS`: ``u_a, v_a, theta_a, u_b, v_b, theta_b, slip, gap``)
        are evaluated by the core with the element's own interpolation and its bubble DOFs
        (``slipbeam_core::element::fields``): linear plus bubble axial displacements, cubic
        Hermite deflections, θ = dv/dx, the slip row of B and the gap measure of the
        kinematics; under co-rotational kinematics the displacements and rotations are global
        (the local fields carried by the element's current frame), the slip is measured in the
        element frame and the gap on the steel section's normal (the rotation-consistent gap
        the contact enforces; the integration-point ``gap`` is the chord-normal one the
        connectors see). They reproduce the nodal values and the element's slip and gap at its
        integration points.

        Integration-point fields (``eps_a, kappa_a, eps_b, kappa_b, N_a, M_a, N_b, M_b, D,
        V``) are interpolated **linearly between the integration points of the element**
        containing x, extrapolated linearly from its two outermost points to its ends (Gauss–
        Legendre points do not reach them); they may jump between elements.

        At an interior node the element to its right is used (the fields are continuous there,
        except the integration-point fields).

        Parameters
        ----------
        field : str
            A nodal or integration-point field (``slip`` and ``gap`` are the nodal ones).
        x : float or array_like
            Position(s) along the beam [mm], within the beam.
        step : int
            Converged step index (default: the last).

        Returns
        -------
        float or numpy.ndarray
            In the field's unit (:data:`UNITS`); an array of the shape of ``x`` for an array.

        Examples
        --------
        >>> import slipbeam
        >>> r = slipbeam.run("examples/newmark.toml")
        >>> round(-r.value_at("v_a", 2500.0), 3)
        4.13
        """
        s = self._step(step)
        xq = np.asarray(x, dtype=float)
        xs = xq.reshape(-1)
        # the core's tolerance: a position it accepted on the beam is on the beam here too
        tol = _core.position_tolerance(float(self.x[-1] - self.x[0]))
        outside = (xs < self.x[0] - tol) | (xs > self.x[-1] + tol) | ~np.isfinite(xs)
        if outside.any():
            bad = xs[outside][0]
            raise ValueError(f"x = {bad} mm is outside the beam [{self.x[0]}, {self.x[-1]}] mm")
        xs = np.clip(xs, self.x[0], self.x[-1])
        e, xi = self._locate(xs)
        if field in NODE_FIELDS:
            out = self.fields_at(e, xi, s)[:, NODE_FIELDS.index(field)]
        elif field in POINT_FIELDS:
            out = self._point_field(field, s, e, xi)
        else:
            raise KeyError(
                f"unknown field {field!r}: expected one of {', '.join(NODE_FIELDS + POINT_FIELDS[:4])}, "
                f"{', '.join(POINT_FIELDS[6:])}"
            )
        return float(out[0]) if xq.ndim == 0 else out.reshape(xq.shape)

    def _locate(self, xs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Element (the one to the right at interior nodes) and ξ ∈ [0, 1] of positions."""
        left = np.clip(np.searchsorted(self.x, xs, side="right") - 1, 0, len(self.x) - 2)
        by_left = np.full(len(self.x), -1)
        by_left[self.elements[:, 0]] = np.arange(len(self.elements))
        e = by_left[left]
        i, j = self.elements[e, 0], self.elements[e, 1]
        return e, np.clip((xs - self.x[i]) / (self.x[j] - self.x[i]), 0.0, 1.0)

    def fields_at(self, element: np.ndarray, xi: np.ndarray, step: int = -1) -> np.ndarray:
        """The nodal fields (columns :data:`NODE_FIELDS`) at natural coordinates ``xi`` ∈ [0, 1]
        of elements ``element`` (0-based), by the core's element interpolation; shape
        (len(xi), 8).

        Raises
        ------
        ValueError
            If an element is not an index of :attr:`elements` (0 ≤ e < n_elements, whole), or ξ
            is not a finite number in [0, 1], or the two have different lengths.
        """
        s = self._step(step)
        e = np.asarray(element, dtype=float).reshape(-1)
        xs = np.asarray(xi, dtype=float).reshape(-1)
        n_el = len(self.elements)
        bad_e = ~np.isfinite(e) | (e < 0) | (e >= n_el) | (e != np.round(e))
        if bad_e.any():
            raise ValueError(f"element = {e[bad_e][0]:g} is not an element index (0 to {n_el - 1})")
        bad_xi = ~np.isfinite(xs) | (xs < 0.0) | (xs > 1.0)
        if bad_xi.any():
            raise ValueError(f"xi = {xs[bad_xi][0]:g} is outside the element: give 0 ≤ xi ≤ 1")
        if len(e) != len(xs):
            raise ValueError(f"element and xi differ in length ({len(e)} and {len(xs)})")
        return _core.fields_at(
            self._raw["kinematics"],
            float(self._raw["layer_distance"]),
            self._raw["element_geometry"],
            self._raw["elements"],
            self._raw["nodes"][s],
            self._raw["bubbles"][s],
            e,
            xs,
        )

    def _point_field(self, field: str, s: int, e: np.ndarray, xi: np.ndarray) -> np.ndarray:
        values = self._raw["points"][self._table_row("points", s), :, POINT_FIELDS.index(field)]
        pxi = self.point_xi
        out = np.empty_like(xi)
        for el in np.unique(e):
            mask = e == el
            idx = np.nonzero(self.point_element == el)[0]
            idx = idx[np.argsort(pxi[idx], kind="stable")]
            out[mask] = _interp_extrapolate(xi[mask], pxi[idx], values[idx])
        return out

    def nearest_point(self, x: float) -> int:
        """Index of the integration point nearest ``x`` [mm]; where two elements share a point
        position (Lobatto points at the nodes), the one of the element :meth:`value_at` uses."""
        d = np.abs(self.point_x - x)
        candidates = np.nonzero(d <= d.min() + 1e-9 * max(self.length, 1.0))[0]
        if len(candidates) > 1 and self.x[0] <= x <= self.x[-1]:
            e = self._locate(np.array([float(x)]))[0][0]
            same = candidates[self.point_element[candidates] == e]
            if len(same):
                return int(same[0])
        return int(candidates[0])

    # ------------------------------------------------------------------ model-dependent facts

    def first_event(self, what: str) -> dict[str, Any] | None:
        """The first event of kind ``what`` (``"steel_yields"``, …, see :attr:`events`) or whose
        description contains ``what`` (``"yield"``, ``"steel yields"``, ``"concrete cracks"``,
        ``"connectors yield in shear"``, …), as a dict with ``step``, ``load_factor``,
        ``kind``, ``layer``, ``x`` [mm] and ``what``; None if it never happened."""
        for ev in self.events:
            if ev["kind"] == what or what in ev["what"]:
                return dict(ev)
        return None

    def control_point(self) -> tuple[float, str]:
        """(x [mm], layer) where the load–deflection curve and the summary measure the deflection:
        the controlled DOF of a displacement-controlled (or controlled arc-length) analysis, else
        the point load with the largest transverse force, else the node of the largest steel
        deflection at the peak; with construction stages, of the last stage that has one. The
        first two need :attr:`spec` (given by :meth:`Model.run`)."""
        spec = self.spec or {}
        # the model's analysis and loads, or each stage's from the last
        tables = [spec] if not spec.get("stages") else list(reversed(spec["stages"]))
        for table in tables:
            control = (table.get("analysis") or {}).get("control")
            if control:
                return float(control["x"]), _layer_name(control.get("layer", "concrete"))
        for table in tables:
            points = [ld for ld in table.get("loads", []) if ld.get("type") == "point" and ld.get("fy")]
            if points:
                big = max(points, key=lambda ld: abs(float(ld["fy"])))
                return float(big["x"]), _layer_name(big.get("layer", "concrete"))
        if self.n_steps == 0:
            return float(self.x[len(self.x) // 2]), "steel"
        peak = self.peak_step()
        return float(self.x[int(np.argmax(np.abs(self.node_values("v_a", peak))))]), "steel"

    def controlled_response(self) -> tuple[np.ndarray, np.ndarray]:
        """(deflection [mm], total load [N]) that a test under displacement control of the
        :meth:`control_point` records: the path where the deflection (downward) grows, and at
        a snap-back, where the path falls back, a vertical drop at the largest deflection
        reached to the load at which the path passes that deflection again (linear between the
        two steps around it). Steps that never pass it again (the run ends on the snap-back)
        contribute nothing. The full path is :meth:`total_load` against the deflection."""
        xc, layer = self.control_point()
        field = "v_a" if layer == "steel" else "v_b"
        w = np.array([-self.value_at(field, xc, s) for s in range(self.n_steps)])
        p = self.total_load()
        out_w: list[float] = []
        out_p: list[float] = []
        reached, back = -np.inf, False
        for k in range(self.n_steps):
            if w[k] > reached:
                if back:
                    t = (reached - w[k - 1]) / (w[k] - w[k - 1])
                    out_w.append(float(reached))
                    out_p.append(float(p[k - 1] + t * (p[k] - p[k - 1])))
                out_w.append(float(w[k]))
                out_p.append(float(p[k]))
                reached, back = w[k], False
            else:
                back = True
        return np.array(out_w), np.array(out_p)

    def layer_offsets(self) -> tuple[float, float]:
        """(h_a, h_b) [mm]: distances of the steel and slab reference axes from the interface, as
        the core resolved them from the model."""
        h_a, h_b = self._raw["h"]
        return float(h_a), float(h_b)

    def _diagram(self, step: int) -> tuple[np.ndarray, Any, float]:
        from slipbeam.design import statics

        if self.spec is None:
            raise ValueError("the moment and shear diagrams need the model (Results.spec)")
        k = self._step(step)
        x = statics.grid(self.spec)
        return x, statics.fe_loads(self.spec, self, k), float(sum(self.spec["beam"]["spans"]))

    def moment_diagram(self, step: int = -1) -> dict[str, Any]:
        """Bending moment of the composite section along the beam at ``step``, by statics of
        the loads and the FE reactions (:func:`slipbeam.design.statics.fe_loads`; exact
        equilibrium, where the integration-point moments of a displacement-based element are
        only so on average): ``x`` [mm] (2001 points, the supports and the loads' ends), ``M``
        [N·mm] (sagging positive, about the steel's axis) and ``method`` (``"statics"``, or
        ``"integration points"``: :meth:`composite_moment` interpolated, where the loads and
        reactions do not close — a stage releasing a support, a resumed run)."""
        from slipbeam.design import statics

        x, loads, length = self._diagram(step)
        if loads is not None:
            return {"x": x, "M": statics.moments(x, loads, length), "method": "statics"}
        order = np.argsort(self.point_x, kind="stable")
        m = np.interp(x, self.point_x[order], self.composite_moment(step)[order])
        return {"x": x, "M": m, "method": "integration points"}

    def shear_diagram(self, step: int = -1) -> dict[str, Any] | None:
        """Transverse shear force of the composite section along the beam at ``step``, V = dM/dx
        by statics (the forces left of the cut, upward positive; :meth:`moment_diagram`): ``x``,
        ``V`` [N]; and ``V_a``, ``V_b`` [N], the part of each layer, by statics of each layer's
        free body with the forces the connectors and the contact pass across the interface
        (:func:`slipbeam.design.statics.layer_shears`; None where the step keeps no connector
        table). None where the loads and reactions do not close (no element shear is stored to
        fall back on)."""
        from slipbeam.design import statics

        x, loads, length = self._diagram(step)
        if loads is None:
            return None
        k = self._step(step)
        layers = statics.layer_shears(self.spec, self, k, x) if self.spec is not None else None
        v_a, v_b = layers if layers is not None else (None, None)
        return {"x": x, "V": statics.shears(x, loads, length), "V_a": v_a, "V_b": v_b, "method": "statics"}

    def composite_moment(self, step: int = -1) -> np.ndarray:
        """Bending moment of the composite section at the integration points [N·mm] (sagging
        positive), shape (n_points,), at :attr:`point_x`: M = M_a + M_b − N_b (h_a + h_b), the
        layers' moments and the couple of their axial forces about the steel's reference axis
        (theory.md §8: M = M_a + M_b + F d with F = N_a = −N_b). Needs the point table at
        ``step`` (:class:`NotStoredError` otherwise)."""
        h_a, h_b = self.layer_offsets()
        m = self.point_values("M_a", step) + self.point_values("M_b", step)
        return m - self.point_values("N_b", step) * (h_a + h_b)

    def connector_strength(self) -> tuple[float, float] | None:
        """(D_u, V_u): shear and tensile strengths of the connection in the units of the
        connector outputs (per unit length [N/mm] for a smeared connection, per stud [N] for
        discrete studs), as the core resolved them (given, or derived from the stud geometry:
        :attr:`derived`). None if a law has no strength (linear laws)."""
        du, vu = self._raw["connector_strength"]
        if du is None or vu is None:
            return None
        return float(du), float(vu)

    # ------------------------------------------------------------------ summaries and tables

    def peak_step(self) -> int:
        """The step of the largest total vertical load in magnitude (:meth:`total_load`; of the
        largest |λ| without a vertical load): the peak of a staged run, where λ restarts in each
        stage, and of a run under an upward reference load (λ < 0) too."""
        total = np.abs(self.total_load())
        # a vertical load, not the round-off of the vertical reactions under axial loads alone
        scale = float(np.abs(self._raw["reactions"]).max(initial=0.0))
        if total.max(initial=0.0) > 1e-9 * scale:
            return int(np.argmax(total))
        return int(np.argmax(np.abs(self.load_factor)))

    def _facts(self) -> list[tuple[str, str]]:
        """What :meth:`__repr__` and the notebook display show."""
        if not self.n_steps:
            return [("status", f"no converged step: {self.stopped}")]
        total = self.total_load()
        peak = self.peak_step()
        xc, layer = self.control_point()
        field = "v_a" if layer == "steel" else "v_b"
        facts = [
            ("status", f"completed: {self.ended}" if self.completed else f"stopped early: {self.stopped}"),
            ("steps", f"{self.n_steps}"),
            (
                "peak",
                f"{total[peak] / 1e3:.4g} kN at step {peak}, deflection "
                f"{-self.value_at(field, xc, peak):.4g} mm at x = {xc:g} mm ({layer})",
            ),
        ]
        facts += [(e["what"], f"λ = {e['load_factor']:.4g} (step {e['step']})") for e in self.events]
        return facts

    def __repr__(self) -> str:
        facts = "; ".join(f"{k}: {v}" for k, v in self._facts())
        return f"Results({self.title or 'untitled'!r}; {facts})"

    def _repr_html_(self) -> str:
        """The notebook display: title, completed or why not, the peak and the events."""
        from slipbeam import _html

        return _html.table("slipbeam results", self.title, self._facts())

    def design_check(self) -> Any:
        """:func:`slipbeam.design.check_model` of the model with these results (the FE peak beside
        the EN 1994 resistances), or None without the model's spec or a converged step;
        computed once."""
        if self.spec is None or not self.n_steps:
            return None
        if self._design is None:
            from slipbeam import design

            self._design = design.check_model(self.spec, self)
        return self._design

    def summary_dict(self) -> dict[str, Any]:
        """Key numbers of the analysis as a JSON-ready dict (also ``summary.json``).

        Keys: ``title, notes, completed, stopped, ended, steps, events, work`` (:attr:`work`:
        assemblies, factorisations and solves, discarded attempts included); with converged steps
        also, at the last step: ``load_factor``, ``newton_iterations`` (whole path),
        ``max_deflection_mm`` (steel, downward) and its ``max_deflection_x_mm``,
        ``max_abs_slip_mm``, ``end_slips_mm``, ``gap_range_mm`` (nodal), ``total_load_N`` (sum
        of the vertical reactions); over the whole path: ``peak_load_factor``, ``peak_step``
        (:meth:`peak_step`: the largest total load), ``peak_total_load_N``,
        ``deflection_at_peak_mm`` (downward, at ``control_x_mm`` on ``control_layer``:
        :meth:`control_point`), ``max_abs_slip_all_steps_mm``,
        ``max_uplift_mm`` (largest positive nodal gap; 0 if none) with ``max_uplift_x_mm`` and
        ``max_uplift_step`` (None if none), ``max_nodal_penetration_mm`` (largest negative nodal gap, as a
        positive depth; 0 if none), ``bridge_steps`` (0-based steps taken by a snap-back bridge:
        :attr:`bridge`), ``snap_back_steps`` (0-based steps on which the controlled deflection
        went back: :attr:`snap_back`), ``max_penetration_mm`` (the core's largest penetration,
        contact points and 21 samples per element; 0 without contact); with contact
        ``penetration_tolerance_mm`` and ``penetration_within_tolerance`` (False where the layers
        penetrate between the contact points by more than the tolerance: the summary text then
        says so in a warning line), ``first_yield`` and
        ``first_nonlinearity`` (the first event mentioning yielding, and the first event of any
        kind, as :meth:`first_event` dicts, or None). With construction stages also ``stages``:
        for each stage its ``name``, ``first_step`` and ``steps`` (0-based), ``ended`` and, at
        its last step ``end_step``, ``load_factor`` (each stage's λ runs from 0),
        ``total_load_N``, ``max_deflection_mm`` with ``max_deflection_x_mm`` and
        ``end_slips_mm`` (and ``age_days``, the concrete's age, with a time-dependent concrete);
        the peak keys then compare load factors of different stages, so read
        ``total_load_N`` across stages. With the model's spec also ``design``: the EN 1994
        resistances of the section beside the FE peak (:func:`slipbeam.design.summary`).
        """
        doc: dict[str, Any] = {
            "title": self.title,
            "notes": self.notes,
            "completed": self.completed,
            "stopped": self.stopped,
            "ended": self.ended,
            "steps": self.n_steps,
            "events": self.events,
            "work": self.work,
        }
        if not self.n_steps:
            return doc
        v_a = self.node_values("v_a")
        k = int(np.argmin(v_a))
        slip = self.node_values("slip")
        gap = self.node_values("gap")
        doc.update(
            load_factor=float(self.load_factor[-1]),
            newton_iterations=int(self.iterations.sum()),
            max_deflection_mm=float(-v_a[k]),
            max_deflection_x_mm=float(self.x[k]),
            max_abs_slip_mm=float(np.abs(slip).max()),
            end_slips_mm=[float(slip[0]), float(slip[-1])],
            gap_range_mm=[float(gap.min()), float(gap.max())],
            peak_load_factor=float(self.load_factor.max()),
            max_penetration_mm=float(self.max_penetration.max()),
        )
        contact = (self.spec or {}).get("contact")
        if contact is not None:
            tol = float(contact.get("tolerance", 1e-3))
            doc.update(
                penetration_tolerance_mm=tol,
                penetration_within_tolerance=bool(doc["max_penetration_mm"] <= tol),
            )
        total = self.total_load()
        peak = self.peak_step()
        xc, layer = self.control_point()
        gaps = self.history("gap")
        up = np.unravel_index(int(np.argmax(gaps)), gaps.shape)
        lifted = bool(gaps[up] > 0.0)
        first_any = dict(self.events[0]) if self.events else None
        doc.update(
            total_load_N=float(total[-1]),
            peak_step=peak,
            peak_total_load_N=float(total[peak]),
            control_x_mm=xc,
            control_layer=layer,
            deflection_at_peak_mm=float(-self.value_at("v_a" if layer == "steel" else "v_b", xc, peak)),
            max_abs_slip_all_steps_mm=float(np.abs(self.history("slip")).max()),
            max_uplift_mm=float(gaps[up]) if lifted else 0.0,
            max_uplift_x_mm=float(self.x[up[1]]) if lifted else None,
            max_uplift_step=int(up[0]) if lifted else None,
            max_nodal_penetration_mm=max(0.0, float(-gaps.min())),
            bridge_steps=[int(k) for k in np.flatnonzero(self.bridge)],
            snap_back_steps=[int(k) for k in np.flatnonzero(self.snap_back)],
            first_yield=self.first_event("yield"),
            first_nonlinearity=first_any,
        )
        if self.staged:
            doc["stages"] = [self._stage_summary(k) for k in range(len(self.stages))]
        check = self.design_check()
        if check is not None:
            from slipbeam import design

            doc["design"] = design.summary(check)
        return doc

    def _stage_summary(self, k: int) -> dict[str, Any]:
        """The state at the end of stage ``k`` (for :meth:`summary_dict`)."""
        s = self.stages[k]
        out: dict[str, Any] = {
            "name": s["name"],
            "first_step": s["first_step"],
            "steps": s["steps"],
            "ended": s["ended"],
        }
        if s["steps"]:
            end = s["first_step"] + s["steps"] - 1
            v_a = self.node_values("v_a", end)
            slip = self.node_values("slip", end)
            i = int(np.argmin(v_a))
            out.update(
                end_step=end,
                load_factor=float(self.load_factor[end]),
                total_load_N=float(self.total_load()[end]),
                max_deflection_mm=float(-v_a[i]),
                max_deflection_x_mm=float(self.x[i]),
                end_slips_mm=[float(slip[0]), float(slip[-1])],
            )
            if self.timed:
                out["age_days"] = float(self.time[end])
        return out

    def to_dataframe(self, kind: str = "nodes") -> Any:
        """A long (tidy) table of all converged steps: one row per step and location.

        Parameters
        ----------
        kind : {"nodes", "points", "connectors", "contact", "steps", "fibers", "reactions"}
            * ``nodes``: step, load_factor, x, node, then :data:`NODE_FIELDS`;
            * ``points``: step, load_factor, x, element, point (index in the element), then
              :data:`POINT_FIELDS`;
            * ``connectors``: step, load_factor, x, connector, element, slip, gap, shear, normal,
              shear_status, uplift_status;
            * ``contact``: step, load_factor, x, element, weight, gap, force, status (no rows
              without contact);
            * ``steps``: step, load_factor, then total_load [N], iterations, cuts, uzawa,
              max_penetration [mm], residual (final residual norm), bridge, snap_back, stage
              (index into :attr:`stages`);
            * ``fibers``: step, load_factor, x, element, point, layer, fiber, y [mm], area
              [mm²], concrete, strain, stress [MPa], status (fibre sections only);
            * ``reactions``: step, load_factor, x, layer, dof, value [N or N·mm].

            Steps, elements, points and nodes count from 0, as in the rest of the Python API
            (the CSV files too). Units: :data:`UNITS`.

        Returns
        -------
        pandas.DataFrame

        Raises
        ------
        ImportError
            If pandas is not installed (it is an optional dependency).

        Examples
        --------
        >>> import slipbeam
        >>> r = slipbeam.run("examples/newmark.toml")
        >>> df = r.to_dataframe("nodes")
        >>> len(df) == r.n_steps * len(r.x)
        True
        """
        try:
            pd = importlib.import_module("pandas")
        except ImportError:
            raise ImportError("to_dataframe needs pandas: pip install pandas") from None
        every = np.arange(self.n_steps)
        # the field tables have rows for the steps that keep them
        steps = self.field_steps if kind in ("points", "connectors", "contact", "fibers") else every
        n_s = len(steps)

        def frame(n: int, columns: dict[str, Any]) -> Any:
            head = {"step": np.repeat(steps, n), "load_factor": np.repeat(self.load_factor[steps], n)}
            return pd.DataFrame({**head, **columns})

        def per_step(a: np.ndarray) -> np.ndarray:
            return np.tile(a, n_s)

        if kind == "nodes":
            n = len(self.x)
            cols = {"x": per_step(self.x), "node": per_step(np.arange(n))}
            return frame(n, {**cols, **{f: self.history(f).reshape(-1) for f in NODE_FIELDS}})
        if kind == "points":
            n = len(self.point_x)
            cols = {"x": per_step(self.point_x), "element": per_step(self.point_element)}
            cols["point"] = per_step(self.point_index)
            return frame(n, {**cols, **{f: self.history(f, "points").reshape(-1) for f in POINT_FIELDS}})
        if kind == "connectors":
            raw = self._table("connectors", "connectors")
            n = raw.shape[1]
            cols = {"x": raw[:, :, 0].reshape(-1), "connector": per_step(np.arange(n))}
            cols["element"] = raw[:, :, 5].reshape(-1).astype(int)
            cols.update({f: raw[:, :, k].reshape(-1) for k, f in enumerate(CONNECTOR_FIELDS[1:5], 1)})
            names = np.array(STATUS_NAMES)
            cols["shear_status"] = names[raw[:, :, 6].reshape(-1).astype(int)]
            cols["uplift_status"] = names[raw[:, :, 7].reshape(-1).astype(int)]
            return frame(n, cols)
        if kind == "contact":
            raw = self._table("contact", "contact")
            n = raw.shape[1]
            get = {f: raw[:, :, k].reshape(-1) for k, f in enumerate(CONTACT_FIELDS)}
            cols = {"x": get["x"], "element": get["element"].astype(int), "weight": get["weight"]}
            cols.update(
                gap=get["gap"], force=get["force"], status=np.where(get["force"] > 0.0, "closed", "open")
            )
            return frame(n, cols)
        if kind == "steps":
            return frame(1, {f: self._step_columns(f) for f in STEP_FIELDS if f != "load_factor"})
        if kind == "fibers":
            self._table("fibers", "fibers_a_strain")
            parts = []
            for layer in ("steel", "concrete"):
                lay = self.fiber_layout(layer)
                nf, npt = len(lay["y"]), len(self.point_x)
                if not nf:
                    continue
                cols = {
                    "x": per_step(np.repeat(self.point_x, nf)),
                    "element": per_step(np.repeat(self.point_element, nf)),
                    "point": per_step(np.repeat(self.point_index, nf)),
                    "layer": np.full(n_s * npt * nf, layer, dtype=object),
                    "fiber": per_step(np.tile(np.arange(nf), npt)),
                    "y": per_step(np.tile(lay["y"], npt)),
                    "area": per_step(np.tile(lay["area"], npt)),
                    "concrete": per_step(np.tile(lay["concrete"], npt)),
                    "strain": self.history("strain", "fibers", layer).reshape(-1),
                    "stress": self.history("stress", "fibers", layer).reshape(-1),
                }
                status = self.history("status", "fibers", layer).reshape(-1).astype(int)
                parts.append(frame(npt * nf, {**cols, "status": np.array(STATUS_NAMES)[status]}))
            if not parts:
                columns = ["step", "load_factor", "x", "element", "point", "layer", "fiber", "y", "area"]
                return pd.DataFrame(columns=[*columns, "concrete", "strain", "stress", "status"])
            return pd.concat(parts, ignore_index=True)
        if kind == "reactions":
            n = len(self.restraints)
            cols = {
                "x": per_step(np.array([float(r["x"]) for r in self.restraints])),
                "layer": per_step(np.array([r["layer"] for r in self.restraints], dtype=object)),
                "dof": per_step(np.array([r["dof"] for r in self.restraints], dtype=object)),
                "value": self._raw["reactions"].reshape(-1),
            }
            return frame(n, cols)
        raise ValueError(
            f"unknown kind {kind!r}: expected nodes, points, connectors, contact, steps, fibers or reactions"
        )

    def summary(self) -> str:
        """A short text summary of the last converged step, in engineering units: loads in kN
        (the sum of the vertical reactions, beside the load factor), moments in kN·m, lengths in
        mm."""
        lines = [self.title or "slipbeam results"]
        lines += [f"note: {n}" for n in self.notes]
        if self.n_steps == 0:
            lines.append(f"no converged step: {self.stopped}")
            return "\n".join(lines)
        d = self.summary_dict()
        # a load in kN, 0 where it is the round-off of the reactions (no vertical load)
        noise = 1e-9 * float(np.abs(self._raw["reactions"]).max(initial=0.0))

        def kn(v: float) -> str:
            return f"{(v if abs(v) > noise else 0.0) / 1e3:.4g}"

        for k, st in enumerate(d.get("stages", [])):
            head = f'stage {k} "{st["name"]}": {st["steps"]} step{"s" if st["steps"] != 1 else ""}'
            if st["steps"]:
                head += (
                    f" (steps {st['first_step']}–{st['end_step']}), at its end: sum of vertical reactions "
                    f"{kn(st['total_load_N'])} kN, max deflection (steel) "
                    f"{st['max_deflection_mm']:.6g} mm at x = {st['max_deflection_x_mm']:.6g} mm, "
                    f"end slips {st['end_slips_mm'][0]:.6g} / "
                    f"{st['end_slips_mm'][1]:.6g} mm"
                )
                if "age_days" in st:
                    head += f", age of the concrete {st['age_days']:.6g} days"
            lines.append(f"{head}; ended: {st['ended']}")
        lines += [
            f"steps converged: {self.n_steps}, load factor {d['load_factor']:.6g}, "
            f"Newton iterations {d['newton_iterations']}",
            f"max deflection (steel): {d['max_deflection_mm']:.6g} mm "
            f"at x = {d['max_deflection_x_mm']:.6g} mm",
            f"max |slip|: {d['max_abs_slip_mm']:.6g} mm, "
            f"slip at ends: {d['end_slips_mm'][0]:.6g} / {d['end_slips_mm'][1]:.6g} mm",
            f"gap range: {d['gap_range_mm'][0]:.6g} to {d['gap_range_mm'][1]:.6g} mm",
            f"sum of vertical reactions: {kn(d['total_load_N'])} kN",
        ]
        if "penetration_tolerance_mm" in d:
            lines.append(
                f"max penetration: {d['max_penetration_mm']:.3g} mm, Uzawa updates {int(self.uzawa.sum())}"
            )
            if not d["penetration_within_tolerance"]:
                lines.append(
                    f"warning: the layers penetrate by up to {d['max_penetration_mm']:.3g} mm between the "
                    f"contact points (tolerance {d['penetration_tolerance_mm']:g} mm; sampled at 21 points "
                    "per element): non-penetration is not met there; refine the mesh, or use "
                    'contact.points = "adaptive" (the default)'
                )
        if d["bridge_steps"] or d["snap_back_steps"]:
            w, p = self.controlled_response()
            drops = [
                f"from {p[k] / 1e3:.4g} to {p[k + 1] / 1e3:.4g} kN at {w[k]:.4g} mm"
                for k in range(len(w) - 1)
                if w[k + 1] == w[k]
            ]
            lines.append(
                f"snap-back: {len(d['snap_back_steps'])} steps on which the controlled deflection went "
                "back (Results.snap_back, steps.csv 'snap_back'), "
                f"{len(d['bridge_steps'])} steps taken by a bridge (Results.bridge, steps.csv 'bridge'), "
                "not under displacement control"
                + (f"; a displacement-controlled test drops {'; '.join(drops)}" if drops else "")
            )
        # the other kinds are first occurrences; a fracture event is one row (or smeared zone) breaking
        total = self.total_load()
        lines += [
            f"{e['what']} {'at' if e['kind'] == 'connectors_fracture' else 'first at'} "
            f"P = {kn(total[e['step']])} kN (load factor {e['load_factor']:.6g})"
            + (f' (stage "{e["stage"]}")' if self.staged else "")
            for e in self.events
        ]
        check = self.design_check()
        if check is not None:
            from slipbeam import design

            lines += design.report(check)
        lines.append(f"ended: {self.ended}" if self.completed else f"status: stopped early: {self.stopped}")
        return "\n".join(lines)


def _interp_extrapolate(xq: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """Piecewise-linear interpolation through (xp, fp), extended linearly beyond both ends."""
    if len(xp) == 1:
        return np.full_like(xq, fp[0])
    out = np.interp(xq, xp, fp)
    lo, hi = xq < xp[0], xq > xp[-1]
    out[lo] = fp[0] + (xq[lo] - xp[0]) * (fp[1] - fp[0]) / (xp[1] - xp[0])
    out[hi] = fp[-1] + (xq[hi] - xp[-1]) * (fp[-1] - fp[-2]) / (xp[-1] - xp[-2])
    return out


def _layer_name(layer: str) -> str:
    """``steel`` or ``concrete`` for a layer name or alias of the model file (``both``: steel)."""
    return "concrete" if layer in ("concrete", "b", "slab") else "steel"
