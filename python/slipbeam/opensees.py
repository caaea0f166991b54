"""The equivalent OpenSeesPy model of a slipbeam model, written as a runnable script.

:func:`to_opensees` (``Model.to_opensees``) returns the text of a self-contained OpenSeesPy
script that builds the same discrete model -- the same nodes, fibres, laws, studs, supports,
loads and path control -- and follows the path with full Newton, so that a result can be
cross-checked in OpenSees. Run it with ``python script.py [out.csv]``: it writes (or prints)
``step, load_factor`` and the recorded displacement of every converged increment.
:func:`equivalent` returns the same model as lists of OpenSeesPy calls (what
``bench/opensees_pi4.py`` builds). Units: N, mm, MPa; x along the beam, y upward.

The equivalent model (docs/opensees.md)
---------------------------------------
* **Two beam lines** of ``dispBeamColumn`` elements on slipbeam's nodes: the steel (layer a)
  at y = 0, its reference axis, and the slab (layer b) at y = d = h_a + h_b, its reference
  axis (h_a, h_b as slipbeam resolves them). Both interpolate u linearly and v cubically, as
  slipbeam's ``axial = "linear"`` element, with the same integration rule (``Lobatto`` for
  ``gauss_lobatto``, ``Legendre`` for ``gauss_legendre``, the same number of points).
* **Sections**: a fibre section ``Fiber -noCentroid`` with slipbeam's own fibres (y above the
  layer's reference axis, area; read from the core, so they are slipbeam's bit for bit), or
  ``Elastic(E, A, I)``. ``-noCentroid`` keeps the strains ε = ε₀ − y κ about the reference
  axis, as in slipbeam (by default OpenSees would move the axis to the fibres' centroid).
* **Studs**: one element per stud row, from the steel node to the slab node above it: a
  ``forceBeamColumn`` of length d with one ``UserDefined`` integration point at ξ = h_a / d
  (weight 1) and the section ``Aggregator(P: uplift, Mz: hinge, Vy: shear)``. Three section
  forces for three basic forces make it a kinematic map: its elongation is the gap
  g = v_b − v_a, h_a θ_i + h_b θ_j of its basic rotations is the slip
  s = u_b − u_a + h_a θ_a + h_b θ_b at the interface, and the almost free hinge
  (E I = :data:`HINGE_RATIO` k_s d³) makes its end moments D h_a and D h_b: the rigid arms
  from the layer axes to the interface are built in and rotate with the stud. The section's
  strains are g / d and s / d, so each law of a row of n studs is given with its stiffness
  × n d and its yield strain / d. A plastic law, whose tangent is 0 once it yields, gets an
  elastic spring of :data:`SOFT_RATIO` × its stiffness in parallel (a force-based element
  inverts the section's tangent).
* **Kinematics**: ``Corotational`` transformations (beam lines and studs) for slipbeam's
  co-rotational kinematics, ``Linear`` for its small-displacement theory (``kinematics =
  "auto"`` as slipbeam resolves it). With small displacements the two codes solve the same
  equations: the PI4-size model agrees to 6e-11 over its whole path. Co-rotational, they
  differ by a second-order geometric term: slipbeam measures the slab in the steel chord's
  frame, OpenSees' slab elements have their own chords (1.3e-3 on the PI4-size model at
  12.5 mm, docs/opensees.md).
* **Supports** as slipbeam restrains them (``fix``), **loads** as slipbeam's nodal load vector
  (point loads at their nodes, uniform loads as consistent Hermite loads q L/2, ± q L²/12 per
  element), in global directions; constant (dead) loads in their own pattern, applied in one
  load-controlled increment and held (``loadConst``) before the reference loads.
* **Path**: ``LoadControl`` or ``DisplacementControl`` of the same DOF, from its start to the
  target in increments of target / steps (the last one clamped to the target, as slipbeam);
  full ``Newton`` with the ``NormDispIncr`` test (:data:`NORM_DISP_INCR` [mm, rad]) and
  slipbeam's ``max_iterations``; an increment that fails is halved, at most ``max_cuts``
  times, and grows back after a converged one; ``stop_at_load_drop`` as slipbeam's.

Mapping (per stud for a row of n studs; ε the section strain g / d or s / d):

==========================================  ===============================================
slipbeam                                    OpenSees
==========================================  ===============================================
fibre ``elastic {E}``                       ``Elastic(E)``
fibre ``steel_bilinear {E, fy, Eh}``        ``Steel01(fy, E, b = Eh / E)`` (both take the
                                            post-yield tangent; kinematic hardening)
section ``elastic {E, A, I}``               ``section Elastic(E, A, I)``
shear ``linear {k}``                        ``Vy: Elastic(n k d)``
shear ``elastic_plastic {k, du}``           ``Vy: ElasticPP(n k d, du / (k d))`` ‖ soft
shear ``hardening {k, du, kh}``             ``Vy: Steel01(n du, n k d, kh / k)`` ‖ soft
uplift ``linear {k}`` (bilateral)           ``P: Elastic(n k d)``
uplift ``tension_plastic {k, vu}``          ``P: ElasticPP(n k d, vu / (k d), -1e30)`` ‖ soft
(the stud's hinge)                          ``Mz: Elastic(HINGE_RATIO n k_s d³)``
==========================================  ===============================================

Refused (:class:`NotEquivalentError`, naming the field and why) -- anything without a
faithful OpenSees counterpart, rather than an approximate script:

* ``element.axial = "quadratic"`` (slipbeam's default): its condensed axial bubbles have no
  OpenSees element (``dispBeamColumn`` interpolates u linearly);
* a connection without discrete studs (per unit length, or ``placement = "smeared"``): it is
  integrated inside the elements, where OpenSees can attach no element; and a stud row not at
  a node of the mesh (OpenSees can connect only nodes);
* the laws ``steel_trilinear``, ``concrete_ec2``, ``concrete_popovics``, ``multilinear``
  (fibres) and ``ollgaard``, ``multilinear`` (shear): no OpenSees material follows the same
  curve and unloading rules; a steel given by ``grade`` (give its ``fy``); a stud spring of zero
  stiffness (the force-based stud would be singular);
* ``connection.model = "coupled"``, ``connection.fracture``, ``[contact]``, ``[[stages]]``,
  ``layers.*.time`` (creep and shrinkage), ``arc_length`` and ``dissipation_control``.

Not mapped, and said so in the script's docstring: the snap-back bridge and the refusal of
elastic unloadings (the script stops where slipbeam would bridge), the line search (it changes
the iterates, not the converged states), and the Newton tolerances (OpenSees' test is its own).
"""

from __future__ import annotations

import csv
import ctypes
import glob
import importlib.util
import inspect
import itertools
import json
import os
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from slipbeam import _core
from slipbeam.results import Results

if TYPE_CHECKING:
    from slipbeam.model import Model

#: E I of the stud's hinge over k_s d³ (k_s the row's initial shear stiffness). The hinge's
#: stiffness is the one term slipbeam does not have: on the PI4-size model with small
#: displacements the paths differ by 4.7e-8 at 1e-6, 4.9e-10 at 1e-8, 6.4e-11 at 1e-9, against
#: a floor of 3.9e-11 (the Newton tolerances) at 1e-10 and below.
HINGE_RATIO = 1e-9
#: Stiffness of the elastic spring in parallel with a plastic stud law, over the law's own.
SOFT_RATIO = 1e-10
#: The compressive "yield" strain of ``tension_plastic`` uplift (never reached: linear in
#: compression, as slipbeam's bilateral spring).
NO_COMPRESSION_YIELD = -1e30
#: OpenSees' convergence test: ``NormDispIncr`` on the correction [mm and rad].
NORM_DISP_INCR = 1e-8
#: The smallest tag base (:class:`Tags`).
MIN_TAG_BASE = 1000
#: Section and integration tags of the steel, the slab and the studs.
STEEL, SLAB, STUD = 1, 2, 3
#: Transformation tags of the beam lines and the studs.
BEAM_TRANSF, STUD_TRANSF = 1, 2
#: Load patterns (and their time series): the constant (dead) loads, the reference loads.
DEAD_PATTERN, REFERENCE_PATTERN = 1, 2

FIBRE_LAWS = ("elastic", "steel_bilinear")
SHEAR_LAWS = ("linear", "elastic_plastic", "hardening")
UPLIFT_LAWS = ("linear", "tension_plastic")
DOF_NUMBER = {"u": 1, "v": 2, "theta": 3}
LAYER_NAMES = {"steel": "steel", "a": "steel", "concrete": "concrete", "b": "concrete", "slab": "concrete"}
LAYER_SUFFIX = {"steel": "a", "concrete": "b"}
TRANSFORMATION = {"linear": "Linear", "corotational": "Corotational"}
INTEGRATION = {"gauss_lobatto": "Lobatto", "gauss_legendre": "Legendre"}

Issue = tuple[str, str]
LoadVector = dict[tuple[str, int], list[float]]


class NotEquivalentError(ValueError):
    """The model uses something OpenSees has no faithful equivalent for; ``issues`` lists the
    ``(field, why)`` pairs, e.g. ``("element.axial", "...")``."""

    def __init__(self, issues: list[Issue]) -> None:
        self.issues = issues
        super().__init__("no faithful OpenSees equivalent: " + "; ".join(f"{f}: {why}" for f, why in issues))


@dataclass(frozen=True)
class Call:
    """One OpenSeesPy command, ``ops.<name>(*args)``."""

    name: str
    args: tuple[Any, ...]

    def render(self) -> str:
        return f"ops.{self.name}({', '.join(literal(a) for a in self.args)})"

    def run(self, ops: Any) -> Any:
        return getattr(ops, self.name)(*self.args)


def call(name: str, *args: Any) -> Call:
    """``ops.<name>(*args)`` with numbers as plain Python numbers (whose repr round-trips)."""
    return Call(name, tuple(_plain(a) for a in args))


def _plain(a: Any) -> Any:
    if isinstance(a, bool | str):
        return a
    if isinstance(a, int | np.integer):
        return int(a)
    if isinstance(a, float | np.floating):
        return float(a)
    return a


def literal(value: Any) -> str:
    """``value`` as Python source: strings double-quoted, numbers by their repr (which
    round-trips), tuples of those."""
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, tuple):
        return "(" + ", ".join(map(literal, value)) + ("," if len(value) == 1 else "") + ")"
    return repr(value)


def run_calls(ops: Any, calls: Sequence[Call]) -> None:
    """Issues ``calls`` to ``ops`` (``openseespy.opensees``) in order."""
    for c in calls:
        c.run(ops)


@dataclass
class Equivalent:
    """The OpenSees model of a slipbeam model, as groups of calls issued in this order.

    ``beam``: wipe, nodes, supports, fibre materials, sections, beam lines; ``studs``: the stud
    laws, section and elements; ``dead_loads``: the constant loads' pattern (empty without);
    ``solver``: constraints, numberer, system, test, algorithm; ``reference_loads``: the
    pattern the load factor multiplies (issued once the constant loads are held). ``path``:
    the path control that :func:`follow_path` reads. ``x``: slipbeam's nodes k = 0, 1, ...
    [mm]; ``steel_nodes``, ``slab_nodes``: their tags on each line; ``stud_nodes``: the node
    index k of every stud row.
    """

    title: str
    kinematics: str
    x: list[float] = field(default_factory=list)
    beam: list[Call] = field(default_factory=list)
    studs: list[Call] = field(default_factory=list)
    dead_loads: list[Call] = field(default_factory=list)
    solver: list[Call] = field(default_factory=list)
    reference_loads: list[Call] = field(default_factory=list)
    path: dict[str, Any] = field(default_factory=dict)
    steel_nodes: list[int] = field(default_factory=list)
    slab_nodes: list[int] = field(default_factory=list)
    stud_nodes: list[int] = field(default_factory=list)

    @property
    def control(self) -> tuple[int, int]:
        """(node tag, dof) of the controlled (or, under load control, recorded) displacement."""
        node, dof = self.path["record"]
        return int(node), int(dof)


# ---------------------------------------------------------------------------------------------
# What has no faithful equivalent
# ---------------------------------------------------------------------------------------------
def unsupported(spec: dict[str, Any]) -> list[Issue]:
    """The (field, why) of everything in a normalised spec that OpenSees cannot reproduce."""
    issues: list[Issue] = []
    if spec.get("stages"):
        issues.append(("stages", "construction stages (activation, removal, imposed strains) are not mapped"))
    if spec.get("contact") is not None:
        issues.append(
            ("contact", "non-penetration (augmented Lagrangian or penalty) has no counterpart here")
        )
    for layer in ("steel", "concrete"):
        if spec["layers"][layer].get("time") is not None:
            issues.append((f"layers.{layer}.time", "creep and shrinkage of the concrete are not mapped"))
        for material, path in section_materials(spec["layers"][layer]["section"], f"layers.{layer}.section"):
            issues += material_issues(material, path)
    issues += connection_issues(spec["connection"])
    if spec.get("element", {}).get("axial", "quadratic") != "linear":
        issues.append(
            (
                "element.axial",
                "the locking-free quadratic element (the default) has condensed axial bubbles that no "
                'OpenSees element has; axial = "linear" is the dispBeamColumn interpolation',
            )
        )
    kind = spec.get("analysis", {}).get("type", "load_control")
    if kind not in ("load_control", "displacement_control"):
        issues.append(
            (
                "analysis.type",
                f"{kind} is not mapped (its path parametrisation differs from OpenSees' integrators): "
                "use load_control or displacement_control",
            )
        )
    return issues


def section_materials(section: dict[str, Any], path: str) -> list[tuple[dict[str, Any], str]]:
    """Every fibre material of a section spec, with its field path."""
    kind = section["type"]
    if kind in ("rectangle", "deck_slab"):
        bars = section.get("rebars", [])
        return [(section["material"], f"{path}.material")] + [
            (b["material"], f"{path}.rebars[{i}].material") for i, b in enumerate(bars)
        ]
    if kind in ("i_section", "catalogue"):
        names = ("material", "flange_material", "web_material")
        return [(section[n], f"{path}.{n}") for n in names if section.get(n) is not None]
    if kind == "fibres":
        return [(f["material"], f"{path}.fibres[{i}].material") for i, f in enumerate(section["fibres"])]
    return []


def material_issues(material: dict[str, Any], path: str) -> list[Issue]:
    kind = material["type"]
    if kind not in FIBRE_LAWS:
        why = f"{kind} has no OpenSees material with the same curve and unloading rules"
        return [(f"{path}.type", f"{why} (mapped: {', '.join(FIBRE_LAWS)})")]
    if kind == "steel_bilinear" and material.get("fy") is None:
        return [(f"{path}.grade", "a steel by grade: give its fy (the script states the yield stress)")]
    return []


def connection_issues(conn: dict[str, Any]) -> list[Issue]:
    issues: list[Issue] = []
    inside = "is integrated inside the elements, where OpenSees can attach no element"
    studs = conn.get("studs")
    if studs is None:
        issues.append(
            ("connection.studs", f"a connection per unit length {inside}: give discrete studs at nodes")
        )
    elif studs.get("placement") != "discrete":
        issues.append(
            ("connection.studs.placement", f'smeared studs: the connection {inside}; use "discrete" at nodes')
        )
    if conn.get("model", "uncoupled") != "uncoupled":
        issues.append(("connection.model", "the coupled shear-tension interaction has no OpenSees law"))
    if conn.get("fracture") is not None:
        issues.append(("connection.fracture", "stud fracture (damage of both laws) is not mapped"))
    for key, laws in (("shear", SHEAR_LAWS), ("uplift", UPLIFT_LAWS)):
        law = conn[key]
        if law["type"] not in laws:
            why = f"{law['type']} has no OpenSees material with the same curve and unloading"
            issues.append((f"connection.{key}.type", f"{why} (mapped: {', '.join(laws)})"))
        elif not law["k"] > 0.0:
            issues.append(
                (f"connection.{key}.k", "a spring of zero stiffness makes the stud element singular")
            )
    return issues


def placement_issues(spec: dict[str, Any], built: Built) -> list[Issue]:
    """Stud rows off the nodes, and coincident beam lines, of the model as slipbeam built it."""
    issues: list[Issue] = []
    off = [x for x in built.rows if node_index(built.nodes, x) is None]
    if off:
        studs = spec["connection"]["studs"]
        where = "positions" if studs.get("positions") is not None else "spacing"
        more = f" (and {len(off) - 1} more)" if len(off) > 1 else ""
        issues.append(
            (
                f"connection.studs.{where}",
                f"the stud row at x = {off[0]:g} mm{more} is not at a node of the mesh, and OpenSees "
                "connects nodes only: add a node there (a point load with fy = 0) or a mesh with nodes at "
                "the rows",
            )
        )
    if not built.d > 0.0:
        issues.append(
            ("layers.steel.h", "h_a + h_b = 0: the beam lines coincide, a stud would have no length")
        )
    return issues


# ---------------------------------------------------------------------------------------------
# What slipbeam builds from the model
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Built:
    """What slipbeam's core builds from a model (:func:`built_by_slipbeam`): the nodes' x [mm],
    h_a and h_b [mm], the kinematics (``"linear"`` or ``"corotational"``), the restrained DOFs
    (layer, node index, dof), each layer's fibres (``y`` [mm], ``area`` [mm²]), the stud rows'
    x [mm] and the strengths it derived (field -> value, e.g. ``connection.shear.du``)."""

    nodes: list[float]
    h_a: float
    h_b: float
    kinematics: str
    restraints: list[tuple[str, int, str]]
    fibres: dict[str, dict[str, np.ndarray]]
    rows: list[float]
    derived: dict[str, float]

    @property
    def d(self) -> float:
        """The distance of the two reference axes, h_a + h_b [mm]."""
        return self.h_a + self.h_b

    def node_at(self, x: float) -> int:
        """The index of the node at ``x`` (there is one: a stud row, a controlled DOF)."""
        k = node_index(self.nodes, x)
        if k is None:
            raise ValueError(f"no node at x = {x:g} mm")
        return k


def built_by_slipbeam(spec: dict[str, Any]) -> Built:
    """Reads what the core builds from ``spec`` off one small increment of it (a thousandth of
    its target, after a millionth of its constant loads), instead of re-implementing the
    mesh, section, kinematics and stud rules (the load sizes do not change the mesh)."""
    short = json.loads(json.dumps(spec))
    analysis = short.setdefault("analysis", {"type": "load_control"})
    analysis["target"] = analysis.get("target", 1.0) * 1e-3
    analysis["steps"] = 1
    for load in short.get("loads", []):
        if load.get("constant"):
            for key in ("fx", "fy", "m", "qy"):
                if key in load:
                    load[key] *= 1e-6
    short["output"] = {"fields": ["connectors"]}
    r = Results(_core.run(json.dumps(short), None, None), spec=short)
    if r.n_steps == 0:
        raise RuntimeError(
            f"slipbeam's first small increment of the model failed ({r.stopped}): no model to read"
        )
    h_a, h_b = r.layer_offsets()
    return Built(
        nodes=[float(x) for x in r.x],
        h_a=h_a,
        h_b=h_b,
        kinematics=str(r._raw["kinematics"]),
        restraints=[(LAYER_NAMES[t["layer"]], int(t["node"]), str(t["dof"])) for t in r.restraints],
        fibres={layer: r.fiber_layout(layer) for layer in ("steel", "concrete")},
        rows=[float(x) for x in r.coordinates("connectors")["x"]],
        derived={str(d["field"]): float(d["value"]) for d in r.derived},
    )


def node_index(nodes: Sequence[float], x: float) -> int | None:
    """The index of the node at ``x`` (within slipbeam's position tolerance), or None."""
    tol = _core.position_tolerance(float(nodes[-1] - nodes[0]))
    k = min(range(len(nodes)), key=lambda i: abs(nodes[i] - x))
    return k if abs(nodes[k] - x) <= tol else None


# ---------------------------------------------------------------------------------------------
# The pieces of the OpenSees model
# ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Tags:
    """Node and element tags of a mesh of ``count`` nodes: steel node k -> 1 + k, slab node
    k -> base + 1 + k (base = 1000, or the power of ten above ``count``); a beam element takes
    the tag of its first node; stud row j -> 2 base + 1 + j."""

    count: int

    @property
    def base(self) -> int:
        return max(MIN_TAG_BASE, 10 ** len(str(self.count)))

    def node(self, layer: str, k: int) -> int:
        return 1 + k if layer == "steel" else self.base + 1 + k

    def line(self, layer: str) -> list[int]:
        return [self.node(layer, k) for k in range(self.count)]

    def stud(self, j: int) -> int:
        return 2 * self.base + 1 + j


class Materials:
    """Uniaxial materials, tagged 1, 2, ... in order of first use, one tag per distinct law;
    :meth:`new_calls` hands out the definitions not yet issued."""

    def __init__(self) -> None:
        self._tags: dict[str, int] = {}
        self._calls: list[Call] = []
        self._issued = 0

    def add(self, kind: str, *params: Any) -> int:
        """The tag of ``uniaxialMaterial(kind, tag, *params)``."""
        key = repr((kind, params))
        if key not in self._tags:
            self._tags[key] = len(self._tags) + 1
            self._calls.append(call("uniaxialMaterial", kind, self._tags[key], *params))
        return self._tags[key]

    def new_calls(self) -> list[Call]:
        calls, self._issued = self._calls[self._issued :], len(self._calls)
        return calls

    def fibre_law(self, material: dict[str, Any]) -> int:
        """A fibre law (:data:`FIBRE_LAWS`), stress [MPa] against strain."""
        e = float(material["E"])
        if material["type"] == "elastic":
            return self.add("Elastic", e)
        return self.add("Steel01", float(material["fy"]), e, float(material.get("Eh", 0.0)) / e)

    def soft(self, tag: int, stiffness: float) -> int:
        """Law ``tag`` in parallel with an elastic spring of :data:`SOFT_RATIO` × ``stiffness``."""
        return self.add("Parallel", tag, self.add("Elastic", SOFT_RATIO * stiffness))

    def stud_shear(self, law: dict[str, Any], du: float | None, n: float, d: float) -> int:
        """The shear law of a row of ``n`` studs, against the section strain s / d."""
        k = float(law["k"])
        if law["type"] == "linear":
            return self.add("Elastic", n * k * d)
        assert du is not None
        if law["type"] == "elastic_plastic":
            return self.soft(self.add("ElasticPP", n * k * d, du / (k * d)), n * k * d)
        return self.soft(self.add("Steel01", n * du, n * k * d, float(law["kh"]) / k), n * k * d)

    def stud_uplift(self, law: dict[str, Any], vu: float | None, n: float, d: float) -> int:
        """The uplift law of a row of ``n`` studs, against the section strain g / d."""
        k = float(law["k"])
        if law["type"] == "linear":
            return self.add("Elastic", n * k * d)
        assert vu is not None
        return self.soft(self.add("ElasticPP", n * k * d, vu / (k * d), NO_COMPRESSION_YIELD), n * k * d)


def fibre_materials(section: dict[str, Any], count: int) -> list[dict[str, Any]]:
    """The material of each of the ``count`` fibres slipbeam built for a section, in its order:
    a rectangle's layers, then its rebars; a deck slab's topping layers, its rib layers (parallel
    ribs only), then its rebars; an I-section's flange layers (top and bottom alternately), its
    web layers, then its two lumped root fillets (if r > 0) with the flanges' material; a fibre
    list as listed."""
    kind = section["type"]
    if kind == "rectangle":
        out = [section["material"]] * int(section["layers"]) + [
            b["material"] for b in section.get("rebars", [])
        ]
    elif kind == "deck_slab":
        ribs = int(section.get("rib_layers", 8)) if section.get("ribs") == "parallel" else 0
        out = [section["material"]] * (int(section.get("layers", 20)) + ribs) + [
            b["material"] for b in section.get("rebars", [])
        ]
    elif kind in ("i_section", "catalogue"):
        flange = section.get("flange_material") or section["material"]
        web = section.get("web_material") or section["material"]
        nf, nw = 2 * int(section["flange_layers"]), int(section["web_layers"])
        out = [flange] * nf + [web] * nw + [flange] * (count - nf - nw)
    else:
        out = [f["material"] for f in section["fibres"]]
    if len(out) != count:
        raise RuntimeError(f"slipbeam built {count} fibres for a {kind} section, {len(out)} expected")
    return out


def section_calls(
    tag: int, section: dict[str, Any], fibres: dict[str, Any], materials: Materials
) -> list[Call]:
    """A layer's section: elastic, or ``Fiber -noCentroid`` with slipbeam's fibres (y, area)."""
    if section["type"] == "elastic":
        return [
            call("section", "Elastic", tag, float(section["E"]), float(section["A"]), float(section["I"]))
        ]
    ys, areas = fibres["y"], fibres["area"]
    laws = [materials.fibre_law(m) for m in fibre_materials(section, len(ys))]
    return [call("section", "Fiber", tag, "-noCentroid")] + [
        call("fiber", float(y), 0.0, float(a), law) for y, a, law in zip(ys, areas, laws, strict=True)
    ]


def beam_calls(spec: dict[str, Any], built: Built, tags: Tags, materials: Materials) -> list[Call]:
    """Wipe, the two lines of nodes and their supports, the sections, the beam elements."""
    calls = [call("wipe"), call("model", "basic", "-ndm", 2, "-ndf", 3)]
    for k, x in enumerate(built.nodes):
        calls += [
            call("node", tags.node("steel", k), x, 0.0),
            call("node", tags.node("concrete", k), x, built.d),
        ]
    calls += support_calls(built.restraints, tags)
    sections = []
    for tag, layer in ((STEEL, "steel"), (SLAB, "concrete")):
        sections += section_calls(tag, spec["layers"][layer]["section"], built.fibres[layer], materials)
    calls += materials.new_calls() + sections
    rule = spec.get("element", {}).get("integration", {})
    name, points = INTEGRATION[rule.get("rule", "gauss_lobatto")], int(rule.get("points", 5))
    calls.append(call("geomTransf", TRANSFORMATION[built.kinematics], BEAM_TRANSF))
    for tag, layer in ((STEEL, "steel"), (SLAB, "concrete")):
        calls.append(call("beamIntegration", name, tag, tag, points))
        line = tags.line(layer)
        calls += [
            call("element", "dispBeamColumn", i, i, j, BEAM_TRANSF, tag) for i, j in itertools.pairwise(line)
        ]
    return calls


def support_calls(restraints: list[tuple[str, int, str]], tags: Tags) -> list[Call]:
    """``fix`` of every node that slipbeam restrains, with its u, v, θ flags."""
    fixed: dict[int, list[int]] = {}
    for layer, k, dof in restraints:
        fixed.setdefault(tags.node(layer, k), [0, 0, 0])[DOF_NUMBER[dof] - 1] = 1
    return [call("fix", node, *flags) for node, flags in sorted(fixed.items())]


def stud_calls(spec: dict[str, Any], built: Built, tags: Tags, materials: Materials) -> list[Call]:
    """The laws of a stud row, its Aggregator section, and one stud element per row."""
    conn = spec["connection"]
    n, d = float(conn["studs"].get("per_row", 1)), built.d
    shear, uplift = conn["shear"], conn["uplift"]
    du = shear.get("du", built.derived.get("connection.shear.du"))
    vu = uplift.get("vu", built.derived.get("connection.uplift.vu"))
    p = materials.stud_uplift(uplift, vu, n, d)
    mz = materials.add("Elastic", HINGE_RATIO * n * float(shear["k"]) * d**3)
    vy = materials.stud_shear(shear, du, n, d)
    calls = [
        *materials.new_calls(),
        call("section", "Aggregator", STUD, p, "P", mz, "Mz", vy, "Vy"),
        call("beamIntegration", "UserDefined", STUD, 1, STUD, built.h_a / d, 1.0),
        call("geomTransf", TRANSFORMATION[built.kinematics], STUD_TRANSF),
    ]
    for j, x in enumerate(built.rows):
        k = built.node_at(x)
        steel, slab = tags.node("steel", k), tags.node("concrete", k)
        calls.append(call("element", "forceBeamColumn", tags.stud(j), steel, slab, STUD_TRANSF, STUD))
    return calls


def nodal_loads(loads: list[dict[str, Any]], nodes: Sequence[float], constant: bool) -> LoadVector:
    """slipbeam's load vector of the constant or of the varying loads, (layer, node index) ->
    [fx, fy, m]: point loads at their nodes, uniform loads q L/2 and ± q L²/12 at the ends of
    every element whose middle lies in (from, to)."""
    out: LoadVector = {}

    def add(layer: str, k: int, f: tuple[float, float, float]) -> None:
        total = out.setdefault((layer, k), [0.0, 0.0, 0.0])
        for i in range(3):
            total[i] += f[i]

    for load in loads:
        if bool(load.get("constant", False)) != constant:
            continue
        layer = LAYER_NAMES[load.get("layer", "concrete")]
        if load["type"] == "point":
            k = node_index(nodes, float(load["x"]))
            if k is not None:
                fx, fy, m = (float(load.get(key, 0.0)) for key in ("fx", "fy", "m"))
                add(layer, k, (fx, fy, m))
            continue
        lo, hi, q = float(load.get("from", 0.0)), float(load.get("to", nodes[-1])), float(load["qy"])
        for i in range(len(nodes) - 1):
            if lo < 0.5 * (nodes[i] + nodes[i + 1]) < hi:
                le = nodes[i + 1] - nodes[i]
                add(layer, i, (0.0, q * le / 2.0, q * le * le / 12.0))
                add(layer, i + 1, (0.0, q * le / 2.0, -q * le * le / 12.0))
    return out


def load_calls(pattern: int, vector: LoadVector, tags: Tags) -> list[Call]:
    """A ``Plain`` pattern with its ``Linear`` time series and the non-zero nodal loads."""
    calls = [call("timeSeries", "Linear", pattern), call("pattern", "Plain", pattern, pattern)]
    for (layer, k), f in sorted(vector.items(), key=lambda item: (item[0][1], item[0][0])):
        if any(f):
            calls.append(call("load", tags.node(layer, k), *f))
    return calls


def recorded_dof(vector: LoadVector, restrained: set[tuple[str, int, str]]) -> tuple[str, int, str]:
    """(layer, node index, dof) that a load-controlled path records: the deflection v under the
    largest free vertical reference load (without one, the u under the largest free axial load,
    else the rotation under the largest free moment)."""
    for i, dof in ((1, "v"), (0, "u"), (2, "theta")):
        free = [
            (abs(f[i]), layer, k) for (layer, k), f in vector.items() if (layer, k, dof) not in restrained
        ]
        size, layer, k = max(free, default=(0.0, "", 0), key=lambda t: t[0])
        if size > 0.0:
            return layer, k, dof
    raise NotEquivalentError([("loads", "the reference loads are all zero on free DOFs")])


def path_of(
    spec: dict[str, Any], built: Built, tags: Tags, reference: LoadVector, dead: bool
) -> dict[str, Any]:
    """The path control, as :func:`follow_path` reads it. It records the controlled
    displacement, or under load control that of :func:`recorded_dof`."""
    analysis = spec["analysis"]
    newton = analysis.get("newton", {})
    by_displacement = analysis["type"] == "displacement_control"
    if by_displacement:
        c = analysis["control"]
        k = built.node_at(float(c["x"]))  # the core makes a node at the controlled DOF
        layer, dof = LAYER_NAMES[c.get("layer", "concrete")], c.get("dof", "v")
    else:
        layer, k, dof = recorded_dof(reference, set(built.restraints))
    return {
        "control": "displacement" if by_displacement else "load",
        "target": float(analysis.get("target", 1.0)),
        "steps": int(analysis.get("steps", 100 if by_displacement else 1)),
        "max_iterations": int(newton.get("max_iterations", 25)),
        "max_cuts": int(newton.get("max_cuts", 10)),
        "stop_at_load_drop": newton.get("stop_at_load_drop"),
        "dead_loads": dead,
        "pattern": REFERENCE_PATTERN,
        "record": (tags.node(layer, k), DOF_NUMBER[dof]),
        "record_name": f"{dof}_{LAYER_SUFFIX[layer]}(x={built.nodes[k]:g})",
    }


def solver_calls(spec: dict[str, Any]) -> list[Call]:
    """The solution components: full Newton, with slipbeam's iteration limit."""
    iterations = int(spec["analysis"].get("newton", {}).get("max_iterations", 25))
    return [
        call("constraints", "Plain"),
        call("numberer", "RCM"),
        call("system", "BandGeneral"),
        call("test", "NormDispIncr", NORM_DISP_INCR, iterations),
        call("algorithm", "Newton"),
    ]


def equivalent(model: Model | dict[str, Any]) -> Equivalent:
    """The OpenSees model of ``model`` (a :class:`~slipbeam.Model`, or its dict) as calls.

    Raises
    ------
    NotEquivalentError
        A :class:`ValueError` naming each field that has no faithful OpenSees equivalent.
    slipbeam.ModelError
        If the model is invalid.
    """
    spec = model.spec if not isinstance(model, dict) else _normalised(model)
    issues = unsupported(spec)
    if issues:
        raise NotEquivalentError(issues)
    built = built_by_slipbeam(spec)
    issues = placement_issues(spec, built)
    if issues:
        raise NotEquivalentError(issues)
    tags, materials = Tags(len(built.nodes)), Materials()
    loads = spec.get("loads", [])
    dead, reference = nodal_loads(loads, built.nodes, True), nodal_loads(loads, built.nodes, False)
    has_dead = any(any(f) for f in dead.values())
    return Equivalent(
        title=spec.get("title", ""),
        kinematics=built.kinematics,
        x=built.nodes,
        beam=beam_calls(spec, built, tags, materials),
        studs=stud_calls(spec, built, tags, materials),
        dead_loads=load_calls(DEAD_PATTERN, dead, tags) if has_dead else [],
        solver=solver_calls(spec),
        reference_loads=load_calls(REFERENCE_PATTERN, reference, tags),
        path=path_of(spec, built, tags, reference, has_dead),
        steel_nodes=tags.line("steel"),
        slab_nodes=tags.line("concrete"),
        stud_nodes=[built.node_at(x) for x in built.rows],
    )


def _normalised(spec: dict[str, Any]) -> dict[str, Any]:
    from slipbeam.model import Model

    return Model.from_dict(spec).spec


# ---------------------------------------------------------------------------------------------
# The functions the script carries (their source is copied into it: keep them self-contained)
# ---------------------------------------------------------------------------------------------
def load_openseespy() -> Any:
    """``openseespy.opensees``, after preloading the shared libraries its Linux wheel bundles in
    ``site-packages/openseespylinux/lib`` (so that ``LD_LIBRARY_PATH`` need not be set)."""
    spec = importlib.util.find_spec("openseespylinux")
    if spec is not None and spec.submodule_search_locations:
        lib = os.path.join(next(iter(spec.submodule_search_locations)), "lib")
        for pattern in ("libquadmath*", "libgfortran*", "libgomp*", "libblas*", "liblapack*"):
            for f in sorted(glob.glob(os.path.join(lib, pattern))):
                ctypes.CDLL(f, mode=ctypes.RTLD_GLOBAL)
    return importlib.import_module("openseespy.opensees")


def follow_path(
    ops: Any, path: dict[str, Any], reference_loads: Callable[[Any], None]
) -> tuple[list, str, bool]:
    """Follows ``path`` on the model built in ``ops``. Returns the converged steps as rows
    (step, load factor, recorded displacement), why the path ended and whether it reached its
    target.

    The constant loads first (if any): one load-controlled increment, then held. Then the
    controlled value (the load factor, or the displacement ``path["record"]``) goes from its
    start to the target in increments of target / steps, the last one clamped to the target;
    an increment that fails is halved (at most ``max_cuts`` times) and grows back after a
    converged one; the path stops when the load factor falls below (1 - stop_at_load_drop)
    times its peak."""
    node, dof = path["record"]
    rows: list[tuple[int, float, float]] = []
    if path["dead_loads"]:
        ops.integrator("LoadControl", 1.0)
        ops.analysis("Static")
        if ops.analyze(1) != 0:
            return rows, "the constant loads did not converge", False
        ops.loadConst("-time", 0.0)
        rows.append((1, 0.0, ops.nodeDisp(node, dof)))
    reference_loads(ops)
    by_displacement = path["control"] == "displacement"
    target, drop = path["target"], path["stop_at_load_drop"]
    nominal = target / path["steps"]
    size, increment, peak = 1.0, 0.0, 0.0
    while True:
        lam = ops.getLoadFactor(path["pattern"])
        now = ops.nodeDisp(node, dof) if by_displacement else lam
        if abs(now) >= abs(target) * (1.0 - 1e-12):
            return rows, f"target {target:g} reached", True
        if drop is not None and abs(lam) < (1.0 - drop) * peak:
            return rows, f"the load factor fell below {1.0 - drop:g} times its peak {peak:.6g}", False
        nxt = now + nominal * size
        if (nxt - target) * (1.0 if nominal > 0.0 else -1.0) > -1e-6 * abs(nominal):
            nxt = target
        if abs(nxt - now - increment) > 1e-9 * abs(nominal):  # the first, a cut, a regrowth
            increment = nxt - now
            if by_displacement:
                ops.integrator("DisplacementControl", node, dof, increment)
            else:
                ops.integrator("LoadControl", increment)
            ops.analysis("Static")
        if ops.analyze(1) == 0:
            lam = ops.getLoadFactor(path["pattern"])
            peak = max(peak, abs(lam))
            rows.append((len(rows) + 1, lam, ops.nodeDisp(node, dof)))
            size = min(1.0, 2.0 * size)
            continue
        size *= 0.5
        if size < 0.5 ** path["max_cuts"]:
            why = f"no convergence from {now:.6g} after {path['max_cuts']} cuts"
            return rows, why + " (at a snap-back slipbeam bridges: not mapped)", False


def write_rows(rows: list, record_name: str, out: str | None) -> None:
    """The steps as CSV (``step,load_factor,<record_name>``) to the file ``out``, or printed."""
    lines = [["step", "load_factor", record_name]] + [[repr(v) for v in row] for row in rows]
    if out is None:
        print("\n".join(",".join(line) for line in lines))
        return
    with open(out, "w", newline="") as f:
        csv.writer(f).writerows(lines)


def run_script(
    build: Callable[[Any], None],
    reference_loads: Callable[[Any], None],
    path: dict[str, Any],
    argv: list[str],
) -> int:
    """The script's ``__main__``: builds the model, follows the path, writes the steps to the
    CSV file ``argv[0]`` (prints them without one); 0 when the target was reached, else 1."""
    ops = load_openseespy()
    build(ops)
    rows, ended, reached = follow_path(ops, path, reference_loads)
    write_rows(rows, path["record_name"], argv[0] if argv else None)
    print(f"{len(rows)} steps; {ended}", file=sys.stderr)
    return 0 if reached else 1


#: What the script carries besides its model.
CARRIED: tuple[Callable[..., Any], ...] = (load_openseespy, follow_path, write_rows, run_script)
SCRIPT_IMPORTS = """from __future__ import annotations

import csv
import ctypes
import glob
import importlib.util
import os
import sys
from collections.abc import Callable
from typing import Any
"""


# ---------------------------------------------------------------------------------------------
# The script
# ---------------------------------------------------------------------------------------------
def to_opensees(model: Model | dict[str, Any]) -> str:
    """The text of a runnable, self-contained OpenSeesPy script equivalent to ``model``
    (:func:`equivalent`; module docstring): ``python script.py [steps.csv]``.

    Raises
    ------
    NotEquivalentError
        A :class:`ValueError` naming each field that has no faithful OpenSees equivalent.
    slipbeam.ModelError
        If the model is invalid.
    """
    eq = equivalent(model)
    build = function(
        "build",
        "The model: nodes, supports, sections, beam lines, studs, constant loads, solver.",
        [
            ("the two beam lines on slipbeam's nodes, their supports and sections", eq.beam),
            ("one stud element per stud row", eq.studs),
            ("the constant (dead) loads", eq.dead_loads),
            ("full Newton", eq.solver),
        ],
    )
    loads = function("reference_loads", "The loads the load factor multiplies.", [("", eq.reference_loads)])
    entries = "".join(f"    {literal(key)}: {literal(value)},\n" for key, value in eq.path.items())
    path = f"#: The path control (follow_path).\nPATH = {{\n{entries}}}\n"
    main = (
        'if __name__ == "__main__":\n    sys.exit(run_script(build, reference_loads, PATH, sys.argv[1:]))\n'
    )
    parts = [
        script_docstring(eq) + "\n\n" + SCRIPT_IMPORTS,
        path,
        build,
        loads,
        *map(inspect.getsource, CARRIED),
        main,
    ]
    return "\n\n\n".join(p.rstrip("\n") for p in parts) + "\n"


def script_docstring(eq: Equivalent) -> str:
    """The script's first lines: what it is, what is not mapped, how to run it."""
    title = (eq.title or "untitled").replace("\\", "/").replace('"""', "'''")
    p = eq.path
    return f'''#!/usr/bin/env python3
"""OpenSeesPy equivalent of the slipbeam model "{title}".

Written by slipbeam {_core.__version__} (slipbeam.opensees.to_opensees, docs/opensees.md); units N, mm,
MPa. Two lines of dispBeamColumn on slipbeam's nodes (steel at y = 0, slab at y = h_a + h_b),
sections with slipbeam's fibres (-noCentroid), one force-based stud element per stud row,
{eq.kinematics} kinematics; {p["control"]} control to {p["target"]:g} in {p["steps"]} steps, full Newton.
Not mapped: slipbeam's snap-back bridge and its refusal of elastic unloadings (the script
stops where slipbeam would bridge), its line search and its own Newton tolerances.

Run: python this_script.py [steps.csv] -- the converged steps (step, load_factor,
{p["record_name"]}) to the CSV file, or printed; exit status 0 when the target is reached.
"""'''


def function(name: str, doc: str, groups: list[tuple[str, list[Call]]]) -> str:
    """The source of ``def name(ops)`` issuing the calls of ``groups`` (comment, calls)."""
    lines = [f"def {name}(ops: Any) -> None:", f'    """{doc}"""']
    for comment, calls in groups:
        if calls and comment:
            lines.append(f"    # {comment}")
        lines += [f"    {c.render()}" for c in calls]
    return "\n".join(lines) + "\n"
