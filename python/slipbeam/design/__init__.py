"""Design-code checks of composite beams: EN 1994-1-1:2004 (with EN 1993-1-1 for the steel) and
AISC 360-22 Chapter I, computed by the Rust core (``slipbeam_core::design``; docs/design.md).

Units: N, mm, MPa; moments in N·mm. The partial factors are always explicit: :data:`UNITY`
(every γ = 1: resistances with the strengths given, to compare with tests) or
:data:`RECOMMENDED` (γ_M0 = 1.0, γ_C = 1.5, γ_S = 1.15, γ_V = 1.25), or your own
:class:`Factors`.

Each check returns a :class:`Check`: the result with its inputs echoed, the intermediate values
and ``notes``, read by attribute or key (``r.m_pl_rd``, ``r["eta"]``). A bad input raises
:class:`DesignError` naming the input.

:func:`check_model` (:mod:`slipbeam.design.model`) reads a model's section, materials and
connectors as the inputs of the EN 1994 checks (with the strengths the analysis uses, all γ = 1)
and, given the results, sets the FE peak beside them, with the moment diagram by statics
(:mod:`slipbeam.design.statics`); ``slipbeam check`` and the run's summary print it.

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
from typing import Any

from slipbeam import _core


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


from slipbeam.design.model import check_model, report, summary  # noqa: E402 - after the checks it uses

__all__ = [
    "RECOMMENDED",
    "UNITY",
    "Beam",
    "Check",
    "DesignError",
    "Factors",
    "Reinforcement",
    "Slab",
    "Steel",
    "aisc_channel_strength",
    "aisc_flexure",
    "aisc_stud_strength",
    "check_model",
    "deck_parallel",
    "deck_transverse",
    "effective_width",
    "elastic_section",
    "eta_min",
    "eta_min_on_deck",
    "hogging",
    "modular_ratio",
    "report",
    "sagging",
    "section_class",
    "shear",
    "stud_ductility",
    "stud_resistance",
    "summary",
]
