"""The bending-moment diagram of a model by statics: from its loads alone on a statically
determinate beam (before the run), or from its loads and the FE reactions at a step (after it).

Statics, not the integration-point moments, because the moments of a displacement-based element
are in equilibrium only on average: under PI4's point load they are 537 kN·m at mid-span where
statics (P L/4) give 504 kN·m.

Conventions (the model file's): x along the beam [mm], forces upward positive [N], couples
counter-clockwise positive [N·mm], the moment sagging positive about the steel's reference axis
(as :meth:`slipbeam.Results.composite_moment`). From the free body left of the cut,

    M(x) = Σ_{x_k ≤ x} F_k (x − x_k) + Σ q_j (s − a_j)(x − (a_j + s)/2) − Σ_{x_k ≤ x} C_k,

with s = min(x, b_j) for a uniform load q_j over [a_j, b_j] and x > a_j; a horizontal force H
(an axial load ``fx``, a horizontal reaction) at the height e of its layer above the steel's
axis (0 for the steel, h_a + h_b for the slab) is the couple C = −e H. At the right end the value
is the limit from the left (a fixed end's reaction couple closes the diagram to zero there).
The geometry is the undeformed one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from slipbeam.results import Results

#: The loads and reactions of a beam in equilibrium: the sum of the vertical forces closes to
#: this fraction of their magnitudes, or the diagram is not trusted (see :func:`fe_moments`).
CLOSURE = 1e-6

#: The same for the free body of one layer (:func:`layer_shears`). Exact with small
#: displacements (round-off); with co-rotational kinematics the element's frame, the steel chord,
#: also passes a second-order part of the slab's forces to the steel's nodes through the frame's
#: rotation (theory.md §5), which no interface force carries: 3e-5 of the load for PI4 at 50 mm.
LAYER_CLOSURE = 1e-3


@dataclass
class Loads:
    """Point forces (x, F), couples (x, C) and uniform loads (a, b, q) [mm, N, N·mm, N/mm]; the
    horizontal forces enter as couples, and their magnitudes are summed in ``horizontal`` [N]
    for the moment scale."""

    forces: list[tuple[float, float]] = field(default_factory=list)
    couples: list[tuple[float, float]] = field(default_factory=list)
    uniforms: list[tuple[float, float, float]] = field(default_factory=list)
    horizontal: float = 0.0

    def vertical_sum(self) -> tuple[float, float]:
        """(Σ vertical forces, Σ of their magnitudes) [N]."""
        parts = [f for _, f in self.forces] + [q * (b - a) for a, b, q in self.uniforms]
        return float(sum(parts)), float(sum(abs(p) for p in parts))

    def moment_scale(self, length: float) -> float:
        """(Σ|F| + Σ|H|) L + Σ|C| [N·mm]: the size of the moments these loads can make on a
        beam of ``length``, against which a moment is round-off (:data:`ROUND_OFF`)."""
        forces = sum(abs(f) for _, f in self.forces) + sum(abs(q) * (b - a) for a, b, q in self.uniforms)
        return float((forces + self.horizontal) * length + sum(abs(c) for _, c in self.couples))

    def moment_about(self, x0: float) -> float:
        """Σ of the counter-clockwise moments about x0 [N·mm]."""
        m = sum(f * (x - x0) for x, f in self.forces) + sum(c for _, c in self.couples)
        return float(m + sum(q * (b - a) * ((a + b) / 2 - x0) for a, b, q in self.uniforms))


def _layer(name: str) -> str:
    return "concrete" if name in ("concrete", "b", "slab") else "steel"


def layer_lever(lever: float, layer: str) -> float:
    """Height of a layer's reference axis above the steel's [mm]: 0, or ``lever`` = h_a + h_b."""
    return lever if layer in ("concrete", "b", "slab") else 0.0


def add_loads(
    out: Loads,
    items: list[dict[str, Any]],
    factor: float,
    spec: dict[str, Any],
    lever: float,
    layer: str | None = None,
) -> None:
    """The load entries ``items`` of the model times ``factor`` added to ``out`` (only those on
    ``layer``, ``"steel"`` or ``"concrete"``, when it is given)."""
    length = float(sum(spec["beam"]["spans"]))
    for ld in items:
        if layer is not None and _layer(ld.get("layer", "concrete")) != layer:
            continue
        if ld["type"] == "point":
            x = float(ld["x"])
            out.forces.append((x, factor * float(ld.get("fy", 0.0))))
            e = layer_lever(lever, ld.get("layer", "concrete"))
            c = float(ld.get("m", 0.0)) - e * float(ld.get("fx", 0.0))
            out.couples.append((x, factor * c))
            out.horizontal += abs(factor * float(ld.get("fx", 0.0)))
        else:
            b = float(ld["to"]) if ld.get("to") is not None else length
            out.uniforms.append((float(ld.get("from", 0.0)), b, factor * float(ld["qy"])))


def moments(x: np.ndarray, loads: Loads, end: float) -> np.ndarray:
    """M(x) [N·mm] of a beam in equilibrium under ``loads`` (reactions included), x ≤ ``end``
    (the right end of the beam, where the value is the limit from the left)."""
    x = np.asarray(x, dtype=float)
    m = np.zeros_like(x)

    def left_of(xp: float) -> np.ndarray:
        return (x > xp) | ((x == xp) & (xp < end))

    for xp, f in loads.forces:
        m += np.where(left_of(xp), (x - xp) * f, 0.0)
    for a, b, q in loads.uniforms:
        s = np.clip(x, a, b)
        m += np.where(x > a, q * (s - a) * (x - (a + s) / 2), 0.0)
    for xp, c in loads.couples:
        m -= np.where(left_of(xp), c, 0.0)
    return m


#: The DOFs a support preset restrains (the model file's `type`).
PRESETS = {"pin": ["u", "v"], "roller": ["v"], "fixed": ["u", "v", "theta"]}


def shears(x: np.ndarray, loads: Loads, end: float) -> np.ndarray:
    """V(x) = dM/dx [N] of a beam in equilibrium under ``loads``: the sum of the transverse forces
    left of the cut, upward positive (V(x) = Σ_{x_k ≤ x} F_k + Σ q_j (s − a_j)); at a point force
    the value just right of it, at the right end the limit from the left."""
    x = np.asarray(x, dtype=float)
    v = np.zeros_like(x)
    for xp, f in loads.forces:
        v += np.where((x > xp) | ((x == xp) & (xp < end)), f, 0.0)
    for a, b, q in loads.uniforms:
        v += np.where(x > a, q * (np.clip(x, a, b) - a), 0.0)
    return v


def _restrains(s: dict[str, Any]) -> list[str]:
    return list(s.get("restrain") or PRESETS[s["type"]])


def static_moments(spec: dict[str, Any], x: np.ndarray, lever: float) -> tuple[np.ndarray, float] | None:
    """M(x) of the model's growing loads (λ = 1; its constant loads when it has no other) with
    the reactions by statics, on a statically determinate beam: two supports restraining v and
    none θ, or one support restraining v and θ (a cantilever), with the moment scale of the loads
    (:meth:`Loads.moment_scale`); None on another beam, with stages or with axial loads (whose
    horizontal reactions statics cannot place)."""
    if spec.get("stages"):
        return None
    supports = spec["supports"]
    v_at = sorted({float(s["x"]) for s in supports if "v" in _restrains(s)})
    theta_at = sorted({float(s["x"]) for s in supports if "theta" in _restrains(s)})
    growing = [ld for ld in spec.get("loads", []) if not ld.get("constant")]
    items = growing or list(spec.get("loads", []))
    if any(ld["type"] == "point" and float(ld.get("fx", 0.0)) != 0.0 for ld in items):
        return None
    loads = Loads()
    add_loads(loads, items, 1.0, spec, lever)
    total, _ = loads.vertical_sum()
    if len(v_at) == 2 and not theta_at:
        x1, x2 = v_at
        r2 = -loads.moment_about(x1) / (x2 - x1)
        loads.forces += [(x1, -total - r2), (x2, r2)]
    elif len(v_at) == 1 and theta_at == v_at:
        (x0,) = v_at
        loads.forces.append((x0, -total))
        loads.couples.append((x0, -loads.moment_about(x0)))
    else:
        return None
    length = float(sum(spec["beam"]["spans"]))
    return moments(x, loads, length), loads.moment_scale(length)


def held_factor(results: Results, first: int, last: int) -> float:
    """The load factor at which a stage's loads stand over its steps ``first`` to ``last``: the
    last nonzero λ among them (a stage with a ``duration`` holds its loads while the concrete
    creeps, and its held steps report λ = 0), 0 if none."""
    lam = results.load_factor[first : last + 1]
    nonzero = np.flatnonzero(lam != 0.0)
    return float(lam[nonzero[-1]]) if len(nonzero) else 0.0


def applied_at(
    spec: dict[str, Any], results: Results, step: int, lever: float, layer: str | None = None
) -> Loads | None:
    """The loads acting at ``step``: without stages the constant loads and the others times λ;
    with stages those of the stages before at the λ they were held at and the current stage's at
    its λ (:func:`held_factor`); only those on ``layer`` when it is given. None for a resumed run,
    which does not hold the stages before its checkpoint."""
    loads = Loads()
    if not spec.get("stages"):
        lam = float(results.load_factor[step])
        for ld in spec.get("loads", []):
            add_loads(loads, [ld], 1.0 if ld.get("constant") else lam, spec, lever, layer)
        return loads
    if len(results.stages) != len(spec["stages"]):
        return None
    k = int(results.stage[step])
    for j in range(k):
        st = results.stages[j]
        if st["steps"]:
            final = held_factor(results, st["first_step"], st["first_step"] + st["steps"] - 1)
            add_loads(loads, _stage_loads(spec, j, layer), final, spec, lever, layer)
    current = held_factor(results, results.stages[k]["first_step"], step)
    add_loads(loads, _stage_loads(spec, k, layer), current, spec, lever, layer)
    return loads


def _stage_loads(spec: dict[str, Any], j: int, layer: str | None) -> list[dict[str, Any]]:
    """The loads of stage ``j``; for one layer's free body (``layer`` given), those on the slab
    count as the steel's while the slab is absent (activated by a later stage: the wet concrete
    of an unshored beam rests on the steel, and stays there)."""
    items = spec["stages"][j].get("loads", [])
    absent = any("slab" in (st.get("activate") or []) for st in spec["stages"][j + 1 :])
    if layer is None or not absent:
        return list(items)
    return [
        dict(ld, layer="steel") if _layer(ld.get("layer", "concrete")) == "concrete" else ld for ld in items
    ]


def fe_loads(spec: dict[str, Any], results: Results, step: int) -> Loads | None:
    """The applied loads at ``step`` with the FE reactions (vertical, moment, and the horizontal
    ones at their layer's height) when their vertical sum closes within :data:`CLOSURE`; None
    where it does not (while a stage releases a removed support, whose released force is not a
    reaction) or for a resumed run (:func:`applied_at`)."""
    h_a, h_b = results.layer_offsets()
    lever = h_a + h_b
    loads = applied_at(spec, results, step, lever)
    if loads is None:
        return None
    for r in results.reactions(step):
        xr, value = float(r["x"]), float(r["value"])
        if r["dof"] == "v":
            loads.forces.append((xr, value))
        elif r["dof"] == "theta":
            loads.couples.append((xr, value))
        elif r["dof"] == "u":
            loads.couples.append((xr, -layer_lever(lever, r["layer"]) * value))
            loads.horizontal += abs(value)
    total, size = loads.vertical_sum()
    return loads if abs(total) <= CLOSURE * max(size, 1.0) else None


def _rule_weights(xi: np.ndarray) -> np.ndarray:
    """Weights on [0, 1] of the interpolatory quadrature on the points ``xi`` (every Gauss rule
    is one: its weights integrate 1, ξ, …, ξ^(n−1) exactly)."""
    n = len(xi)
    vander = np.vander(xi, n, increasing=True).T
    return np.linalg.solve(vander, 1.0 / np.arange(1, n + 1))


def _chord_angles(results: Results, step: int) -> np.ndarray:
    """β_e [rad] of every element: the rotation of the steel layer's chord, the frame in which
    a co-rotational element measures its interface (0 with small-displacement kinematics)."""
    n_el = len(results._raw["elements"])
    if results._raw["kinematics"] != "corotational":
        return np.zeros(n_el)
    ends = np.asarray(results._raw["elements"], dtype=int)
    x, u, v = results.x, results.node_values("u_a", step), results.node_values("v_a", step)
    i, j = ends[:, 0], ends[:, 1]
    return np.arctan2(v[j] - v[i], x[j] - x[i] + u[j] - u[i])


def interface_forces(results: Results, step: int) -> list[tuple[float, float]] | None:
    """The vertical forces the slab puts on the steel across the interface at ``step``, as point
    forces (x [mm], F [N], upward positive on the steel); the slab takes the opposite ones.

    In the frame of each element's steel chord (rotated by β_e, :func:`_chord_angles`; β_e = 0
    with small displacements) a connector's normal force N (tension > 0) pulls the steel along
    the chord's normal, its shear D along the chord, and a contact point's pressure p pushes the
    steel down the normal, so the vertical force on the steel is N cos β_e + D sin β_e and
    −p cos β_e. A smeared connection's forces per unit length are multiplied by the integration
    weight of their point, the contact pressure by the point's tributary length. Under large
    rotations the D sin β_e terms matter: PI4 at 50 mm passes 6 % of its load through them.
    A smeared connection's rows are its integration points, a discrete connection's its stud
    rows (each row's force times the studs in it, ``per_row``). None where the step keeps no
    connector table, or the model has contact and the step no contact table."""
    step = results._step(step)
    if "connectors" not in results.tables or not np.isin(step, results.field_steps):
        return None
    has_contact = bool((results.spec or {}).get("contact"))
    if has_contact and "contact" not in results.tables:
        return None  # the contact forces were not stored: the transfer is not known
    beta = _chord_angles(results, step)
    x = results.connector_values("x", step)
    normal = results.connector_values("normal", step)
    shear = results.connector_values("shear", step)
    element = results.connector_values("element", step).astype(int)
    studs = ((results.spec or {}).get("connection") or {}).get("studs")
    discrete = isinstance(studs, dict) and studs.get("placement", "smeared") == "discrete"
    if not discrete:  # a connector at every integration point
        lengths = results._raw["element_geometry"][:, 1]
        xi = results.point_xi
        weight = np.empty_like(xi)
        for e in np.unique(element):
            at = element == e
            weight[at] = lengths[e] * _rule_weights(xi[at])
        normal, shear = normal * weight, shear * weight
    else:  # discrete stud rows: the table holds the forces per stud
        per_row = float(studs.get("per_row", 1)) if isinstance(studs, dict) else 1.0
        normal, shear = normal * per_row, shear * per_row
    vertical = normal * np.cos(beta[element]) + shear * np.sin(beta[element])
    out = list(zip(x.tolist(), vertical.tolist(), strict=True))
    cx = results.contact_values("x", step) if has_contact else np.zeros(0)
    if len(cx):
        ce = results.contact_values("element", step).astype(int)
        push = (
            results.contact_values("force", step) * results.contact_values("weight", step) * np.cos(beta[ce])
        )
        out += [(xc, -f) for xc, f in zip(cx.tolist(), push.tolist(), strict=True)]
    return out


def layer_shears(
    spec: dict[str, Any], results: Results, step: int, x: np.ndarray
) -> tuple[np.ndarray, np.ndarray] | None:
    """V_a(x), V_b(x) [N]: the transverse shear force of the steel and of the slab alone, by
    statics of the free body of each layer left of the cut (upward positive, as :func:`shears`):
    the loads on that layer, its reactions and the interface forces (:func:`interface_forces`).
    Their sum is the composite V. None where the loads, reactions and interface forces of a layer
    do not close (:data:`LAYER_CLOSURE`), or where the step has no connector table."""
    step = results._step(step)
    transfer = interface_forces(results, step)
    if transfer is None:
        return None
    h_a, h_b = results.layer_offsets()
    length = float(sum(spec["beam"]["spans"]))
    out = []
    for layer, sign in (("steel", 1.0), ("concrete", -1.0)):
        loads = applied_at(spec, results, step, h_a + h_b, layer)
        if loads is None:
            return None
        loads.forces += [
            (float(r["x"]), float(r["value"]))
            for r in results.reactions(step)
            if r["dof"] == "v" and _layer(r["layer"]) == layer
        ]
        loads.forces += [(xf, sign * f) for xf, f in transfer]
        total, size = loads.vertical_sum()
        if abs(total) > LAYER_CLOSURE * max(size, 1.0):
            return None
        out.append(shears(x, loads, length))
    return out[0], out[1]


def fe_moments(
    spec: dict[str, Any], results: Results, step: int, x: np.ndarray
) -> tuple[np.ndarray, str, float]:
    """M(x) at ``step``, how it was found and the moment scale (:meth:`Loads.moment_scale`):
    ``"statics"`` from :func:`fe_loads`; where those are None, ``"integration points"``
    (:meth:`Results.composite_moment`, interpolated; it raises :class:`NotStoredError` when the
    point table is not stored at ``step``)."""
    length = float(sum(spec["beam"]["spans"]))
    loads = fe_loads(spec, results, step)
    if loads is not None:
        return moments(x, loads, length), "statics", loads.moment_scale(length)
    order = np.argsort(results.point_x, kind="stable")
    m = np.interp(x, results.point_x[order], results.composite_moment(step)[order])
    return m, "integration points", float(np.max(np.abs(m)))


def grid(spec: dict[str, Any]) -> np.ndarray:
    """Where the diagram is evaluated: 2001 points along the beam, the supports and the ends of
    the loads (where the extremes of M lie)."""
    length = float(sum(spec["beam"]["spans"]))
    at = [float(s["x"]) for s in spec["supports"]]
    for ld in [*spec.get("loads", []), *(ld for st in spec.get("stages", []) for ld in st.get("loads", []))]:
        if ld["type"] == "point":
            at.append(float(ld["x"]))
        else:
            at += [float(ld.get("from", 0.0)), float(ld["to"]) if ld.get("to") is not None else length]
    return np.unique(np.concatenate([np.linspace(0.0, length, 2001), np.clip(at, 0.0, length)]))


#: A moment below this fraction of the loads' moment scale (:meth:`Loads.moment_scale`) is
#: round-off, not a moment.
ROUND_OFF = 1e-9
#: Sections within this fraction of the largest moment share it (a span of equal moments: the
#: FE reactions scatter by about 1e-13).
PLATEAU = 1e-9


def sagging_region(x: np.ndarray, m: np.ndarray, scale: float) -> tuple[float, float, float, float] | None:
    """(from, to, zero left, zero right): the sections of the largest sagging moment (one under a
    point load; the span between the loads of four-point bending, within :data:`PLATEAU` of the
    top) and the nearest zero points either side, interpolated where M changes sign, else the
    ends of ``x`` (also where M is round-off there); None without a sagging moment above
    :data:`ROUND_OFF` × ``scale``."""
    tiny = ROUND_OFF * scale
    top = float(np.max(m))
    if top <= tiny:
        return None
    k = int(np.argmax(m))
    k0, k1 = k, k
    while k0 > 0 and m[k0 - 1] >= top * (1.0 - PLATEAU):
        k0 -= 1
    while k1 < len(x) - 1 and m[k1 + 1] >= top * (1.0 - PLATEAU):
        k1 += 1
    left, right = float(x[0]), float(x[-1])
    for i in range(k0, 0, -1):
        if m[i - 1] <= tiny:
            left = float(x[i - 1] + (x[i] - x[i - 1]) * max(-m[i - 1], 0.0) / (m[i] - m[i - 1]))
            left = float(x[0]) if i - 1 == 0 and abs(m[0]) <= tiny else left
            break
    for i in range(k1, len(x) - 1):
        if m[i + 1] <= tiny:
            right = float(x[i] + (x[i + 1] - x[i]) * m[i] / (m[i] - min(m[i + 1], 0.0)))
            right = float(x[-1]) if i + 1 == len(x) - 1 and abs(m[-1]) <= tiny else right
            break
    return float(x[k0]), float(x[k1]), left, right
