"""Results of an analysis as numpy arrays with their coordinates.

Units: mm, rad, N, N·mm, N/mm. Steps are indexed from 0 (first converged step); ``step=-1`` is
the last converged step.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from slipbeam._core import SlipbeamError

#: Columns of the nodal array: both layers' displacements, then slip and gap.
NODE_FIELDS = ("u_a", "v_a", "theta_a", "u_b", "v_b", "theta_b", "slip", "gap")
#: Columns of the integration-point array: generalised strains, then stresses.
POINT_FIELDS = (
    "eps_a", "kappa_a", "eps_b", "kappa_b", "slip", "gap",
    "N_a", "M_a", "N_b", "M_b", "D", "V",
)  # fmt: skip
#: Units of every field.
UNITS = {
    "u_a": "mm", "v_a": "mm", "theta_a": "rad", "u_b": "mm", "v_b": "mm", "theta_b": "rad",
    "slip": "mm", "gap": "mm", "eps_a": "-", "kappa_a": "1/mm", "eps_b": "-", "kappa_b": "1/mm",
    "N_a": "N", "M_a": "N·mm", "N_b": "N", "M_b": "N·mm", "D": "N/mm", "V": "N/mm",
}  # fmt: skip


#: Columns of the connector array.
CONNECTOR_FIELDS = ("x", "slip", "gap", "shear", "normal", "element")
#: Columns of the contact array.
CONTACT_FIELDS = ("x", "gap", "force", "weight", "element")
#: Status codes of fibres and connectors.
STATUS_NAMES = ("elastic", "cracked", "yielded", "crushed")


class ConvergenceError(SlipbeamError):
    """The analysis stopped before reaching its target (the converged steps are kept)."""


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

    Examples
    --------
    >>> import slipbeam
    >>> r = slipbeam.run("examples/newmark.toml")
    >>> r.node_values("slip").shape == r.x.shape
    True
    """

    def __init__(self, raw: dict[str, Any]) -> None:
        self._raw = raw
        self.title: str = raw["title"]
        #: Values derived from the input (e.g. stud strengths), one sentence each.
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
        #: Uzawa multiplier updates of every step.
        self.uzawa: np.ndarray = raw["uzawa"].astype(int)
        self.cuts: np.ndarray = raw["cuts"].astype(int)
        self.events: list[dict[str, Any]] = [
            {"step": s, "load_factor": lam, "what": what} for s, lam, what in raw["events"]
        ]

    @property
    def n_steps(self) -> int:
        """Number of converged steps."""
        return len(self.load_factor)

    @property
    def completed(self) -> bool:
        """True if the analysis reached its target."""
        return self.stopped is None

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
        return self._raw["points"][self._step(step), :, POINT_FIELDS.index(field)].copy()

    def connector_values(self, field: str, step: int = -1) -> np.ndarray:
        """Connector states, shape (n_connectors,): ``x`` [mm], ``slip``, ``gap`` [mm],
        ``shear``, ``normal`` (N/mm when smeared, N per stud when discrete), ``element``."""
        if field not in CONNECTOR_FIELDS:
            raise KeyError(
                f"unknown connector field {field!r}: expected one of {', '.join(CONNECTOR_FIELDS)}"
            )
        return self._raw["connectors"][self._step(step), :, CONNECTOR_FIELDS.index(field)].copy()

    def connector_status(self, step: int = -1) -> list[tuple[str, str]]:
        """(shear status, uplift status) of every connector: elastic or yielded."""
        c = self._raw["connectors"][self._step(step)]
        return [(STATUS_NAMES[int(a)], STATUS_NAMES[int(b)]) for a, b in zip(c[:, 6], c[:, 7], strict=True)]

    def contact_values(self, field: str, step: int = -1) -> np.ndarray:
        """Contact points (empty without contact): ``x`` [mm], ``gap`` [mm], ``force`` per unit
        length [N/mm] (compressive, > 0 where closed), ``weight`` (tributary length [mm]),
        ``element``."""
        if field not in CONTACT_FIELDS:
            raise KeyError(f"unknown contact field {field!r}: expected one of {', '.join(CONTACT_FIELDS)}")
        return self._raw["contact"][self._step(step), :, CONTACT_FIELDS.index(field)].copy()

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
        return self._raw[f"fibers_{k}_{field}"][self._step(step)].copy()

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
        s = self._step(step)
        if not self.x[0] - 1e-9 <= x <= self.x[-1] + 1e-9:
            raise ValueError(f"x = {x} mm is outside the beam [{self.x[0]}, {self.x[-1]}] mm")
        v_col, t_col = (1, 2) if layer == "steel" else (4, 5)
        nodes = self._raw["nodes"][s]
        e = int(np.clip(np.searchsorted(self.x, x, side="right") - 1, 0, len(self.x) - 2))
        i, j = e, e + 1
        length = self.x[j] - self.x[i]
        xi = (x - self.x[i]) / length
        n1 = 1 - 3 * xi**2 + 2 * xi**3
        n2 = length * (xi - 2 * xi**2 + xi**3)
        n3 = 3 * xi**2 - 2 * xi**3
        n4 = length * (xi**3 - xi**2)
        v = n1 * nodes[i, v_col] + n2 * nodes[i, t_col] + n3 * nodes[j, v_col] + n4 * nodes[j, t_col]
        return float(-v)

    def reactions(self, step: int = -1) -> list[dict[str, Any]]:
        """Support reactions: one dict per restrained DOF with ``x`` [mm], ``layer``, ``dof`` and
        ``value`` [N, or N·mm for θ]; positive along the global axes."""
        values = self._raw["reactions"][self._step(step)]
        return [dict(r, value=float(v)) for r, v in zip(self.restraints, values, strict=True)]

    def summary(self) -> str:
        """A short text summary of the last converged step."""
        lines = [self.title or "slipbeam results"]
        lines += [f"derived: {n}" for n in self.notes]
        if self.n_steps == 0:
            lines.append(f"no converged step: {self.stopped}")
            return "\n".join(lines)
        v_a = self.node_values("v_a")
        slip = self.node_values("slip")
        gap = self.node_values("gap")
        k = int(np.argmin(v_a))
        ry = sum(r["value"] for r in self.reactions() if r["dof"] == "v")
        lines += [
            f"steps converged: {self.n_steps}, load factor {self.load_factor[-1]:.6g}, "
            f"Newton iterations {int(self.iterations.sum())}",
            f"max deflection (steel): {-v_a[k]:.6g} mm at x = {self.x[k]:.6g} mm",
            f"max |slip|: {np.abs(slip).max():.6g} mm, slip at ends: {slip[0]:.6g} / {slip[-1]:.6g} mm",
            f"gap range: {gap.min():.6g} to {gap.max():.6g} mm",
            f"sum of vertical reactions: {ry:.6g} N",
        ]
        if self._raw["contact"].shape[1]:
            lines.append(
                f"max penetration: {self.max_penetration.max():.3g} mm, Uzawa updates {int(self.uzawa.sum())}"
            )
        lines += [f"{e['what']} first at load factor {e['load_factor']:.6g}" for e in self.events]
        lines.append(f"ended: {self.ended}" if self.completed else f"status: stopped early: {self.stopped}")
        return "\n".join(lines)
