"""Design-code checks of composite beams: EN 1994-1-1:2004 (with EN 1993-1-1 for the steel) and
AISC 360-22 Chapter I, computed by the Rust core (``slipbeam_core::design``; docs/design.md).

Units: N, mm, MPa; moments in N·mm. The partial factors are always explicit: :data:`UNITY`
(every γ = 1: resistances with the strengths given, to compare with tests) or
:data:`RECOMMENDED` (γ_M0 = 1.0, γ_C = 1.5, γ_S = 1.15, γ_V = 1.25), or your own
:class:`Factors`.

Each check returns a :class:`Check`: the result with its inputs echoed, the intermediate values
and ``notes``, read by attribute or key (``r.m_pl_rd``, ``r["eta"]``). A bad input raises
:class:`DesignError` naming the input.

:func:`check_model` reads a model's section, materials and connectors as the inputs of the
EN 1994 checks (with the strengths the analysis uses, all γ = 1) and, given the results, sets the
FE peak beside them; ``slipbeam check`` and the run's summary print it.

Examples
--------
An IPE 400 in S355 under a 2 m × 130 mm slab of C25/30: with full connection the plastic
neutral axis lies in the slab, M_pl,Rd = N_pl,a (h/2 + h_c − x/2) = 830.8 kN·m; with η = 0.6 it
moves into the top flange.

>>> from slipbeam import design
>>> steel = design.Steel.rolled("IPE 400", fy=355.0)
>>> beam = design.Beam(steel, design.Slab(b_eff=2000.0, h_c=130.0, fc=25.0))
>>> r = design.sagging(beam, factors=design.RECOMMENDED)
>>> round(r.m_pl_rd / 1e6, 1), r.full.case
(830.8, 'slab')
>>> round(design.sagging(beam, factors=design.RECOMMENDED, eta=0.6).m_rd / 1e6, 1)
770.8
>>> design.eta_min(fy=355.0, l_e=9000.0).eta_min
0.52
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator, Mapping
from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from slipbeam import _core

if TYPE_CHECKING:
    from slipbeam.model import Model
    from slipbeam.results import Results


class DesignError(ValueError):
    """A design check cannot be made: ``field`` names the input, ``message`` says why."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}" if field else message)
        self.field = field
        self.message = message


class Check(Mapping[str, Any]):
    """The result of a check: read-only, by attribute (``r.m_pl_rd``) or key (``r["m_pl_rd"]``);
    nested results are :class:`Check` too. :meth:`to_dict` gives plain dicts."""

    __slots__ = ("_d",)

    def __init__(self, d: Mapping[str, Any]) -> None:
        object.__setattr__(self, "_d", dict(d))

    def __getitem__(self, key: str) -> Any:
        v = self._d[key]
        return Check(v) if isinstance(v, dict) else v

    def __getattr__(self, name: str) -> Any:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(f"the result has no {name!r}: it has {', '.join(self._d)}") from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("a check result is read-only")

    def __iter__(self) -> Iterator[str]:
        return iter(self._d)

    def __len__(self) -> int:
        return len(self._d)

    def __repr__(self) -> str:
        return f"Check({', '.join(self._d)})"

    def to_dict(self) -> dict[str, Any]:
        """The result as plain, JSON-ready dicts and lists (a copy)."""
        out: dict[str, Any] = json.loads(json.dumps(self._d))
        return out


# --------------------------------------------------------------------------------------- inputs


@dataclass(frozen=True)
class Factors:
    """Partial factors: γ_M0 (structural steel), γ_C (concrete), γ_S (reinforcement), γ_V
    (shear connectors)."""

    gamma_m0: float
    gamma_c: float
    gamma_s: float
    gamma_v: float


#: Every factor 1: resistances with the strengths given (to compare with tests).
UNITY = Factors(1.0, 1.0, 1.0, 1.0)
#: The recommended values, persistent and transient situations (EN 1993-1-1 §6.1, EN 1992-1-1
#: Table 2.1N, EN 1994-1-1 §6.6.3.1).
RECOMMENDED = Factors(1.0, 1.5, 1.15, 1.25)


@dataclass(frozen=True)
class Steel:
    """Rolled, doubly symmetric steel I-section: depth h, flange width b, web and flange
    thicknesses t_w, t_f, root radius r [mm] and the yield strength f_y [MPa] (F_y for AISC)."""

    h: float
    b: float
    tw: float
    tf: float
    r: float
    fy: float

    @classmethod
    def rolled(cls, name: str, fy: float) -> Steel:
        """A catalogue section (:func:`slipbeam.sections.get`) with the yield strength ``fy``."""
        from slipbeam import sections

        s = sections.get(name)
        return cls(h=s.h, b=s.b, tw=s.tw, tf=s.tf, r=s.r, fy=float(fy))


@dataclass(frozen=True)
class Slab:
    """Concrete flange: effective width b_eff, depth counted h_c [mm], cylinder strength f_c
    [MPa] (f_ck for EN 1994, f'_c for AISC), and its underside ``gap`` mm above the steel top (a
    haunch, or the ribs of decking)."""

    b_eff: float
    h_c: float
    fc: float
    gap: float = 0.0

    @classmethod
    def on_deck(cls, b_eff: float, h: float, h_p: float, fc: float) -> Slab:
        """A slab of total depth ``h`` on decking of rib depth ``h_p``: only the concrete above
        the ribs is counted."""
        return cls(b_eff=b_eff, h_c=h - h_p, fc=fc, gap=h_p)


@dataclass(frozen=True)
class Reinforcement:
    """Longitudinal bars within b_eff: area A_s [mm²], depth of their centroid below the slab
    top [mm], characteristic yield strength f_sk [MPa]."""

    area: float
    depth: float
    fsk: float


@dataclass(frozen=True)
class Beam:
    """The composite section: steel, slab and (for hogging) the reinforcement."""

    steel: Steel
    slab: Slab
    reinforcement: Reinforcement | None = None


def _plain(v: Any) -> Any:
    if isinstance(v, (Factors, Steel, Slab, Reinforcement, Beam)):
        return asdict(v)
    return v


def _non_finite(v: Any, path: str) -> tuple[str, float] | None:
    """The first NaN or infinite number in ``v`` (JSON has none) with its dotted path."""
    if isinstance(v, float) and not math.isfinite(v):
        return path, v
    if isinstance(v, dict):
        for k, x in v.items():
            bad = _non_finite(x, f"{path}.{k}" if path else str(k))
            if bad:
                return bad
    return None


def _run(check: str, **inputs: Any) -> Check:
    request = {"check": check, **{k: _plain(v) for k, v in inputs.items()}}
    bad = _non_finite(request, "")
    if bad:
        raise DesignError(bad[0], f"must be a finite number, got {bad[1]}")
    try:
        text = json.dumps(request, allow_nan=False)
    except (TypeError, ValueError) as exc:
        raise DesignError("", f"the inputs are not numbers: {exc}") from None
    try:
        out = _core.design_check(text)
    except ValueError as exc:
        field, message = exc.args if len(exc.args) == 2 else ("", str(exc))
        raise DesignError(str(field), str(message)) from None
    return Check(json.loads(out))


def _connection(eta: float | None, n_c: float | None) -> dict[str, Any]:
    if eta is not None and n_c is not None:
        raise DesignError("eta", "give eta or n_c, not both")
    if eta is not None:
        return {"type": "degree", "eta": eta}
    if n_c is not None:
        return {"type": "partial", "n_c": n_c}
    return {"type": "full"}


# --------------------------------------------------------------------------------------- EN 1994


def sagging(
    beam: Beam, *, factors: Factors, eta: float | None = None, n_c: float | None = None, v_ed: float = 0.0
) -> Check:
    """M_pl,Rd (full shear connection) and M_Rd with the degree of connection ``eta`` or the slab
    force ``n_c`` [N] (partial, §6.2.1.3: plastic theory ``m_rd`` and the linear rule
    ``m_rd_linear``); ``v_ed`` [N] the shear at the section (M–V interaction, §6.2.2.4)."""
    return _run("sagging", beam=beam, factors=factors, connection=_connection(eta, n_c), v_ed=v_ed)


def hogging(beam: Beam, *, factors: Factors, v_ed: float = 0.0) -> Check:
    """M_pl,Rd⁻ with the slab reinforcement (§6.2.1.2); ``m_pl_rd`` is its magnitude [N·mm]."""
    return _run("hogging", beam=beam, factors=factors, v_ed=v_ed)


def shear(steel: Steel, *, factors: Factors, v_ed: float = 0.0) -> Check:
    """V_pl,a,Rd (EN 1993-1-1 §6.2.6), the shear-buckling threshold and ρ for ``v_ed`` [N]."""
    return _run("shear", steel=steel, factors=factors, v_ed=v_ed)


def section_class(
    steel: Steel, bending: str, z_plastic: float, z_elastic: float, flange_restrained: bool = True
) -> Check:
    """Class of the steel (EN 1993-1-1 Table 5.2, EN 1994-1-1 §5.5.2) in ``bending``
    (``"sagging"`` or ``"hogging"``) with the plastic and elastic neutral axes ``z_plastic``,
    ``z_elastic`` mm below the steel top; ``flange_restrained``: the compression flange is held
    by the slab (sagging)."""
    return _run(
        "class",
        steel=steel,
        bending=bending,
        z_plastic=z_plastic,
        z_elastic=z_elastic,
        flange_restrained=flange_restrained,
    )


def effective_width(l_e: float, b_0: float, b_1: float, b_2: float) -> Check:
    """b_eff at mid-span and at an end support (§5.4.1.2) for the length L_e [mm], the distance
    b_0 between the outer studs and the half-widths b_1, b_2 [mm]."""
    return _run("effective_width", l_e=l_e, b_0=b_0, b_1=b_1, b_2=b_2)


def deck_parallel(b_0: float, h_p: float) -> dict[str, Any]:
    """Ribs parallel to the beam (k_l of §6.6.4.1): rib width b_0, depth h_p [mm]."""
    return {"type": "parallel", "b_0": b_0, "h_p": h_p}


def deck_transverse(b_0: float, h_p: float, n_r: int, k_t_max: float) -> dict[str, Any]:
    """Ribs transverse to the beam (k_t of §6.6.4.2): rib width b_0, depth h_p [mm], studs per
    rib n_r and k_t,max of Table 6.2."""
    return {"type": "transverse", "b_0": b_0, "h_p": h_p, "n_r": n_r, "k_t_max": k_t_max}


def stud_resistance(
    d: float,
    h_sc: float,
    fu: float,
    fck: float,
    ecm: float,
    *,
    factors: Factors,
    deck: dict[str, Any] | None = None,
) -> Check:
    """P_Rd of one headed stud (§6.6.3.1) with the decking reduction of §6.6.4 (``deck``: None
    for a solid slab, :func:`deck_parallel` or :func:`deck_transverse`)."""
    return _run(
        "stud_resistance",
        d=d,
        h_sc=h_sc,
        fu=fu,
        fck=fck,
        ecm=ecm,
        deck=deck or {"type": "none"},
        factors=factors,
    )


def eta_min(fy: float, l_e: float) -> Check:
    """η_min of §6.6.1.2(1) for ductile studs, equal flanges, f_y [MPa] and the sagging length
    L_e [mm]."""
    return _run("eta_min", fy=fy, l_e=l_e)


def eta_min_on_deck(
    fy: float, l_e: float, d: float, h_sc: float, b_0: float, h_p: float, studs_per_rib: int = 1
) -> Check:
    """η_min of §6.6.1.2(3) for 19 mm studs through sheeting transverse to the beam (ribs b_0 ×
    h_p [mm]): ``deck`` (1 − (355/f_y)(1.0 − 0.04 L_e) ≥ 0.4), ``general`` (§6.6.1.2(1)), the
    ``conditions`` with their results, ``applies`` and the ``eta_min`` that applies."""
    return _run("eta_min_deck", fy=fy, l_e=l_e, d=d, h_sc=h_sc, b_0=b_0, h_p=h_p, studs_per_rib=studs_per_rib)


def stud_ductility(d: float, h_sc: float, fy: float, l_e: float, eta: float) -> Check:
    """Whether studs of d, h_sc [mm] count as ductile at the degree ``eta`` (§6.6.1.1(5),
    §6.6.1.2)."""
    return _run("ductility", d=d, h_sc=h_sc, fy=fy, l_e=l_e, eta=eta)


def modular_ratio(e_a: float, e_cm: float, loading: str = "short_term", phi_t: float = 0.0) -> Check:
    """n_0 = E_a/E_cm and n_L = n_0 (1 + ψ_L φ_t) (§5.4.2.2) for ``loading`` ``short_term``,
    ``permanent``, ``shrinkage`` or ``imposed_deformation``."""
    return _run("modular_ratio", e_a=e_a, e_cm=e_cm, loading=loading, phi_t=phi_t)


def elastic_section(beam: Beam, n: float, cracked: bool = False) -> Check:
    """The transformed section with the modular ratio ``n``: area, neutral axis, I; ``cracked``
    neglects the concrete (steel and reinforcement)."""
    return _run("elastic", beam=beam, n=n, cracking="cracked" if cracked else "uncracked")


# --------------------------------------------------------------------------------------- AISC 360


def aisc_flexure(steel: Steel, slab: Slab, sum_qn: float | None = None) -> Check:
    """AISC 360-22 I3.2a plastic flexural strength M_n, φ_b M_n (φ_b = 0.90) and M_n/Ω_b
    (Ω_b = 1.67), with ΣQ_n [N] of the anchors (None: full composite action)."""
    return _run("aisc_flexure", steel=steel, slab=slab, sum_qn=sum_qn)


def aisc_stud_strength(d: float, fc: float, ec: float, fu: float, rg: float = 1.0, rp: float = 0.75) -> float:
    """AISC 360-22 I8.2a nominal strength Q_n of one steel headed stud anchor [N] (R_g, R_p of
    Table I8.1; solid slab: R_g = 1.0, R_p = 0.75)."""
    return float(_run("aisc_stud", d=d, fc=fc, ec=ec, fu=fu, rg=rg, rp=rp)["qn"])


def aisc_channel_strength(tf: float, tw: float, la: float, fc: float, ec: float) -> float:
    """AISC 360-22 I8.2b nominal strength Q_n of one hot-rolled channel anchor [N]."""
    return float(_run("aisc_channel", tf=tf, tw=tw, la=la, fc=fc, ec=ec)["qn"])


# --------------------------------------------------------------------------------------- a model


def _vertical_supports(spec: dict[str, Any]) -> list[tuple[float, bool]]:
    """(x, restrains θ) of the supports that restrain v."""
    out = []
    for s in spec["supports"]:
        dofs = (
            s.get("restrain") or {"pin": ["u", "v"], "roller": ["v"], "fixed": ["u", "v", "theta"]}[s["type"]]
        )
        if "v" in dofs:
            out.append((float(s["x"]), "theta" in dofs))
    return out


#: Point forces a uniform load is lumped into for the moment diagram: exact at their midpoints'
#: boundaries, within (span/n)² q/8 between them.
UNIFORM_POINTS = 400


#: A hogging moment below this fraction of the sagging one is not reported (the round-off of the
#: integration-point moments at an end support with stages).
HOGGING_REPORTED = 0.01


def _applied(
    spec: dict[str, Any], factor: float
) -> tuple[list[tuple[float, float]], list[tuple[float, float]]]:
    """The model's transverse loads at the load factor ``factor``: the reference loads times it
    and the constant loads, as point forces (x, F upward [N]) and couples (x, M counter-clockwise
    [N·mm]); a uniform load as :data:`UNIFORM_POINTS` forces."""
    length = float(sum(spec["beam"]["spans"]))
    forces: list[tuple[float, float]] = []
    couples: list[tuple[float, float]] = []
    for ld in spec.get("loads", []):
        f = 1.0 if ld.get("constant") else factor
        if ld["type"] == "point":
            forces.append((float(ld["x"]), f * float(ld.get("fy", 0.0))))
            couples.append((float(ld["x"]), f * float(ld.get("m", 0.0))))
        else:
            a = float(ld.get("from", 0.0))
            b = float(ld["to"]) if ld.get("to") is not None else length
            w = (b - a) / UNIFORM_POINTS
            forces.extend((a + (k + 0.5) * w, f * float(ld["qy"]) * w) for k in range(UNIFORM_POINTS))
    return forces, couples


def _moments(
    x: np.ndarray, forces: list[tuple[float, float]], couples: list[tuple[float, float]]
) -> np.ndarray:
    """Bending moment [N·mm] (sagging positive) at ``x`` of a beam in equilibrium under the
    forces (x_k, F_k upward) and couples (x_k, C_k counter-clockwise), reactions included: from
    the free body left of the cut, M(x) = Σ_{x_k ≤ x} F_k (x − x_k) − Σ_{x_k ≤ x} C_k (at a couple
    the value just right of it: at a fixed left end its reaction's moment)."""
    m = np.zeros_like(x, dtype=float)
    for xp, p in forces:
        m += np.where(x >= xp, (x - xp) * p, 0.0)
    for xp, c in couples:
        m -= np.where(x >= xp, c, 0.0)
    return m


def _static_moments(spec: dict[str, Any], x: np.ndarray) -> np.ndarray | None:
    """The moment diagram of the model's loads (λ = 1) on a statically determinate beam (two
    supports restraining v, neither θ), the reactions by statics; None on another beam or with
    construction stages."""
    supports = _vertical_supports(spec)
    xs = sorted({x for x, _ in supports})
    if len(xs) != 2 or any(fixed for _, fixed in supports) or spec.get("stages"):
        return None
    forces, couples = _applied(spec, 1.0)
    x1, x2 = xs
    r2 = -(sum(p * (xp - x1) for xp, p in forces) + sum(c for _, c in couples)) / (x2 - x1)
    r1 = -sum(p for _, p in forces) - r2
    return _moments(x, [*forces, (x1, r1), (x2, r2)], couples)


def _fe_moments(spec: dict[str, Any], results: Results, step: int, x: np.ndarray) -> np.ndarray:
    """The moment diagram at ``step`` from the FE reactions and the applied loads (statics, so
    exact where the integration-point moments of a displacement-based element are not), in the
    undeformed geometry; the horizontal reactions are taken on the steel's axis. With construction
    stages (whose loads accumulate) the composite moment at the integration points instead."""
    if spec.get("stages"):
        order = np.argsort(results.point_x, kind="stable")
        return np.interp(x, results.point_x[order], results.composite_moment(step)[order])
    forces, couples = _applied(spec, float(results.load_factor[step]))
    for r in results.reactions(step):
        if r["dof"] == "v":
            forces.append((float(r["x"]), r["value"]))
        elif r["dof"] == "theta":
            couples.append((float(r["x"]), r["value"]))
    return _moments(x, forces, couples)


def _grid(spec: dict[str, Any]) -> np.ndarray:
    """Where the moment diagram is evaluated: 2001 points along the beam, the supports and the
    point loads (where the extremes of M lie)."""
    length = float(sum(spec["beam"]["spans"]))
    at = [float(s["x"]) for s in spec["supports"]]
    for ld in [*spec.get("loads", []), *(ld for st in spec.get("stages", []) for ld in st.get("loads", []))]:
        at.extend([float(ld["x"])] if ld["type"] == "point" else [float(ld.get("from", 0.0))])
    return np.unique(np.concatenate([np.linspace(0.0, length, 2001), np.clip(at, 0.0, length)]))


def _sagging_region(x: np.ndarray, m: np.ndarray) -> tuple[float, float, float] | None:
    """(x of the largest sagging moment, zero point left, zero point right): the zero points
    interpolated where M changes sign, else the ends of ``x``; None without sagging."""
    k = int(np.argmax(m))
    if not m[k] > 0.0:
        return None
    left, right = float(x[0]), float(x[-1])
    for i in range(k, 0, -1):
        if m[i - 1] <= 0.0:
            left = float(x[i - 1] + (x[i] - x[i - 1]) * (-m[i - 1]) / (m[i] - m[i - 1]))
            break
    for i in range(k, len(x) - 1):
        if m[i + 1] <= 0.0:
            right = float(x[i] + (x[i + 1] - x[i]) * m[i] / (m[i] - m[i + 1]))
            break
    return float(x[k]), left, right


def check_model(model: Model | dict[str, Any], results: Results | None = None) -> Check:
    """The EN 1994-1-1 checks of ``model``'s section (a :class:`Model` or its normalised spec,
    :attr:`Results.spec`) with the strengths its analysis uses and
    every γ = 1 (docs/design.md "The checks of a model").

    Keys: ``available`` (False with ``field`` and ``message`` when the model's section cannot be
    read, e.g. an elastic or fibre section); else ``design`` (the inputs as read, with its
    ``notes``), ``sagging`` (full connection), ``critical`` (at the section of largest sagging
    moment: ``region`` ``{x, zero}``, ``n_c``, ``l_e``, ``sagging`` with η and M_Rd, ``eta_min``,
    ``ductility``; None when it cannot be found), ``hogging`` (with bars), ``shear``,
    ``class_sagging``, ``class_hogging``, ``elastic`` (uncracked, n₀), ``elastic_cracked``,
    ``notes``, ``region_from`` (``"results"``, ``"statics"`` or None). With ``results`` also
    ``fe``: the moment diagram at the peak step, by statics from the FE reactions and the loads
    (with stages: :meth:`Results.composite_moment` at the integration points) —
    ``peak_step``, ``m_sagging`` [N·mm] at ``x_sagging``, ``m_hogging`` (the largest hogging
    magnitude; 0 if none or below :data:`HOGGING_REPORTED` of m_sagging) at ``x_hogging``,
    ``ratio_m_pl_rd`` = m_sagging / M_pl,Rd,
    ``ratio_m_rd`` = m_sagging / M_Rd (partial connection), ``ratio_hogging`` and
    ``load_at_m_pl_rd``, ``load_at_m_rd`` [N]: the total load at which the section's moment would
    reach them, scaled linearly from the peak (exact for a statically determinate beam without constant
    loads or stages).

    The region of largest sagging moment comes from that diagram with results, else from statics
    of the model's loads (λ = 1, constant loads included) on a beam with two supports; on a
    continuous beam or with stages it is then not found (``critical`` None).
    """
    spec = model if isinstance(model, dict) else model.spec
    region: tuple[float, float, float] | None = None
    region_from: str | None = None
    fe: dict[str, Any] | None = None
    notes: list[str] = []
    grid = _grid(spec)
    from slipbeam.results import NotStoredError

    if results is not None and results.n_steps:
        peak = int(np.argmax(results.load_factor))
        try:
            ms = _fe_moments(spec, results, peak, grid)
        except NotStoredError as exc:  # with stages, the point table at the peak step
            notes.append(f"the FE moment is not compared: {exc}")
        else:
            region = _sagging_region(grid, ms)
            region_from = "results" if region else None
            ks, kh = int(np.argmax(ms)), int(np.argmin(ms))
            fe = {
                "peak_step": peak,
                "peak_total_load_N": float(results.total_load()[peak]),
                "m_sagging": max(0.0, float(ms[ks])),
                "x_sagging": float(grid[ks]),
                "m_hogging": max(0.0, float(-ms[kh])),
                "x_hogging": float(grid[kh]),
            }
    if region is None and fe is None:
        ms_static = _static_moments(spec, grid)
        if ms_static is not None:
            region = _sagging_region(grid, ms_static)
            region_from = "statics" if region else None
        else:
            notes.append(
                "the section of largest sagging moment is not found before the run on a statically "
                "indeterminate beam or with stages: the degree of connection comes with the results"
            )
    out = json.loads(_core.model_design(json.dumps(spec), region))
    if "field" in out:
        return Check({"available": False, **out})
    out["available"] = True
    out["region_from"] = region_from
    out["notes"] = out["notes"] + notes
    if fe is not None:
        m_pl = out["sagging"]["m_pl_rd"]
        crit = out.get("critical")
        m_rd = crit["sagging"]["m_rd"] if crit else None
        p = fe["peak_total_load_N"]
        fe["ratio_m_pl_rd"] = fe["m_sagging"] / m_pl
        fe["ratio_m_rd"] = fe["m_sagging"] / m_rd if m_rd else None
        hog = out.get("hogging")
        if fe["m_hogging"] < HOGGING_REPORTED * fe["m_sagging"]:
            fe["m_hogging"] = 0.0
        fe["ratio_hogging"] = fe["m_hogging"] / hog["m_pl_rd"] if hog and fe["m_hogging"] > 0 else None
        scale = p / fe["m_sagging"] if fe["m_sagging"] > 0 else None
        fe["load_at_m_pl_rd"] = m_pl * scale if scale else None
        fe["load_at_m_rd"] = m_rd * scale if scale and m_rd else None
        out["fe"] = fe
    return Check(out)


def summary(check: Check) -> dict[str, Any]:
    """The key numbers of :func:`check_model` as a small JSON-ready dict (the ``design`` entry
    of ``summary.json``): ``available`` (else ``field``, ``message``); ``m_pl_rd`` [N·mm],
    ``n_c_f`` [N], ``critical`` (``x``, ``n_c``, ``eta``, ``m_rd``, ``m_rd_linear``,
    ``eta_min``, ``l_e``, or None), ``m_pl_rd_hogging`` (None without bars), ``v_pl_a_rd``
    [N], ``class_sagging``, ``class_hogging``, ``fe`` (as in :func:`check_model`, or None),
    ``notes``. Every γ = 1 and the strengths of the analysis."""
    if not check["available"]:
        return {"available": False, "field": check["field"], "message": check["message"]}
    crit = check.get("critical")
    hog = check.get("hogging")
    cls_h = check.get("class_hogging")
    return {
        "available": True,
        "code": "EN 1994-1-1, every partial factor 1, the strengths of the analysis",
        "m_pl_rd": check["sagging"]["m_pl_rd"],
        "n_c_f": check["sagging"]["n_c_f"],
        "critical": None
        if not crit
        else {
            "x": crit["region"]["x"],
            "n_c": crit["n_c"],
            "eta": crit["sagging"]["eta"],
            "m_rd": crit["sagging"]["m_rd"],
            "m_rd_linear": crit["sagging"]["m_rd_linear"],
            "eta_min": crit["eta_min"]["eta_min"],
            "l_e": crit["l_e"],
        },
        "m_pl_rd_hogging": hog["m_pl_rd"] if hog else None,
        "v_pl_a_rd": check["shear"]["v_pl_a_rd"],
        "class_sagging": check["class_sagging"]["class"],
        "class_hogging": cls_h["class"] if cls_h else None,
        "fe": check["fe"].to_dict() if check.get("fe") else None,
        "notes": list(check["design"]["notes"]) + list(check["notes"]),
    }


def _kNm(v: float) -> str:
    return f"{v / 1e6:.4g} kN·m"


def report(check: Check) -> list[str]:
    """The lines ``slipbeam check`` and the run's summary print for :func:`check_model`."""
    if not check["available"]:
        return [f"design checks: not available ({check['field']}: {check['message']})"]
    s = check["sagging"]
    steel = check["design"]["beam"]["steel"]
    lines = [
        "design checks (EN 1994-1-1, every γ = 1, with the strengths of the analysis):",
        f"  M_pl,Rd = {_kNm(s['m_pl_rd'])} (full connection; N_c,f = {s['n_c_f'] / 1e3:.4g} kN, "
        f"plastic neutral axis in the {s['full']['case'].replace('_', ' ')})",
    ]
    crit = check.get("critical")
    if crit:
        p = crit["sagging"]
        where = "the FE peak's" if check["region_from"] == "results" else "statics of the loads,"
        lines.append(
            f"  at x = {crit['region']['x']:g} mm ({where} largest sagging moment): "
            f"N_c = {crit['n_c'] / 1e3:.4g} kN, "
            f"η = {p['eta']:.3g}, M_Rd = {_kNm(p['m_rd'])} (linear rule {_kNm(p['m_rd_linear'])}); "
            f"η_min = {crit['eta_min']['eta_min']:.3g} for L_e = {crit['l_e']:g} mm"
            + ("" if p["eta"] >= crit["eta_min"]["eta_min"] else " — η < η_min")
        )
    if check.get("hogging"):
        lines.append(f"  M_pl,Rd⁻ = {_kNm(check['hogging']['m_pl_rd'])} (with the reinforcement)")
    lines.append(
        f"  V_pl,a,Rd = {check['shear']['v_pl_a_rd'] / 1e3:.4g} kN; class in sagging "
        f"{check['class_sagging']['class']}"
        + (f", in hogging {check['class_hogging']['class']}" if check.get("class_hogging") else "")
        + f" (f_y = {steel['fy']:g} MPa)"
    )
    el = check["elastic"]
    lines.append(
        f"  elastic, short term: n₀ = {el['n']:.4g}, I = {el['second_moment']:.4g} mm⁴, neutral axis "
        f"{el['na_below_slab_top']:.4g} mm below the slab top"
    )
    fe = check.get("fe")
    if fe:
        text = (
            f"  FE peak: M = {_kNm(fe['m_sagging'])} at x = {fe['x_sagging']:g} mm, "
            f"M/M_pl,Rd = {fe['ratio_m_pl_rd']:.3f}"
        )
        if fe.get("ratio_m_rd") is not None:
            text += f", M/M_Rd = {fe['ratio_m_rd']:.3f}"
        lines.append(text)
        if fe.get("ratio_hogging") is not None:
            lines.append(
                f"  FE peak hogging: |M| = {_kNm(fe['m_hogging'])} at x = {fe['x_hogging']:g} mm, "
                f"|M|/M_pl,Rd⁻ = {fe['ratio_hogging']:.3f}"
            )
    for note in check["design"]["notes"] + check["notes"]:
        lines.append(f"  note: {note}")
    return lines
