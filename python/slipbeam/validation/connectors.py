"""The validation rule of each connector kind: one function per kind turns what a programme's
push-out tests give into the per-connector laws of the model. No beam and no programme appears
here; every study of the suite (:mod:`slipbeam.validation.suite`) builds its connectors through
these functions, and ``tests/test_validation_rule.py`` checks that equal push-out data give equal
laws whoever asks.

Units: N, mm, MPa (a programme converts its data at its own boundary before calling).

**Studs** (:func:`stud`; headed studs and L-shaped studs alike): the shear law follows the
push-out evidence, the more of it the closer:

* a measured load–slip backbone → ``multilinear`` through its points (sorted by slip), then the
  push-out ultimate at :data:`ULTIMATE_SLIP` (6 mm, EN 1994-1-1's characteristic slip capacity
  δ_uk of a ductile connector, §6.6.1.1(5)) when the backbone ends below it, constant beyond;
* only a secant stiffness k and the ultimate D_u → ``elastic_plastic`` (k, D_u);
* only the ultimate → Ollgaard et al. (1971), D = D_u (1 − e^{−β s})^α with their
  β = 18 /in = 0.709 /mm and α = 0.4, linear to s₀ = 0.03 mm (the program's ``ollgaard``).

Uplift: ``tension_plastic`` with k_v = 50 kN/mm per stud and the tensile strength V_u the caller
gives (:func:`stud_tension`), and non-penetration by contact (the study adds ``[contact]``).

**Channels** (:func:`channel`): ``multilinear`` through the push-out loads at their slips, then the
push-out ultimate at :data:`ULTIMATE_SLIP`, constant beyond; without a measured ultimate, the
nominal strength of AISC 360-22 I8.2b, Q_n = 0.3 (t_f + 0.5 t_w) l_a √(f'_c E_c)
(:func:`slipbeam.design` has it; :func:`channel_strength` here). Uplift: a stiff bilateral spring
(10⁶ N/mm per channel): a channel's flange is anchored over its whole length, no separation.

**Friction bolts** (:func:`friction_bolt`; pretensioned bolts whose clamp transfers shear by
friction, then by bearing): linear from the origin to the friction (slip) load P_f with the
geometric mean of the push-out's range of initial stiffnesses; from there a straight line to
the start of the push-out's fitted bearing curve; along that curve (sampled every 0.5 mm) to the
measured slip capacity, constant beyond; no fracture. Uplift: the stiff bilateral spring (the
preload clamps the slab to the flange).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

#: Slip at which a backbone that ends early reaches the push-out ultimate [mm] (EN 1994-1-1
#: §6.6.1.1(5): δ_uk = 6 mm, the characteristic slip capacity of a ductile connector).
ULTIMATE_SLIP = 6.0
#: Ollgaard et al. (1971): β = 18 /in in /mm, α, and the program's linear start s₀ [mm].
OLLGAARD_BETA = 18.0 / 25.4
OLLGAARD_ALPHA = 0.4
OLLGAARD_S0 = 0.03
#: Axial (uplift) stiffness of a stud [N/mm] (the validation's value since 0.1; no test measured it).
STUD_UPLIFT_K = 50_000.0
#: Bilateral uplift stiffness of a connector anchored over its length or clamped [N/mm].
STIFF_UPLIFT_K = 1e6
#: Spacing of the samples of a fitted push-out curve [mm].
CURVE_SAMPLE = 0.5


@dataclass(frozen=True)
class PushOut:
    """What a programme's push-out tests give for one connector (per connector, N and mm).

    ``ultimate``: the ultimate load D_u (mean of the specimens); ``points``: a measured
    load–slip backbone ((slip, force), ...), empty if not given; ``stiffness``: a stated secant
    stiffness k [N/mm], ``None`` if not given."""

    ultimate: float
    points: tuple[tuple[float, float], ...] = ()
    stiffness: float | None = None

    def __post_init__(self) -> None:
        if not (self.ultimate > 0.0 and math.isfinite(self.ultimate)):
            raise ValueError(f"push-out ultimate must be a positive force [N], got {self.ultimate}")
        for s, f in self.points:
            if not (s > 0.0 and f > 0.0):
                raise ValueError(f"push-out points need slip > 0 and force > 0, got ({s}, {f})")
        if self.stiffness is not None and not self.stiffness > 0.0:
            raise ValueError(f"push-out stiffness must be positive [N/mm], got {self.stiffness}")


def _backbone(points: Sequence[tuple[float, float]], ultimate: float) -> list[list[float]]:
    """The measured points sorted by slip, then the ultimate at :data:`ULTIMATE_SLIP` if the
    backbone ends before it (both below the ultimate: its last force is raised to it there)."""
    pts = sorted((float(s), float(f)) for s, f in points)
    out = [[s, f] for s, f in pts]
    if out[-1][0] < ULTIMATE_SLIP:
        out.append([ULTIMATE_SLIP, max(ultimate, out[-1][1])])
    return out


def stud(
    p: PushOut, tension: float, uplift_k: float = STUD_UPLIFT_K, beta: float = OLLGAARD_BETA
) -> dict[str, Any]:
    """The shear and uplift laws of one stud (the ``connection`` table's ``shear`` and
    ``uplift``) from its push-out data and its tensile strength ``tension`` = V_u [N].
    ``uplift_k`` and ``beta`` are the rule's :data:`STUD_UPLIFT_K` and :data:`OLLGAARD_BETA`;
    only a sensitivity study changes them."""
    if not tension > 0.0:
        raise ValueError(f"stud tensile strength must be positive [N], got {tension}")
    shear: dict[str, Any]
    if p.points:
        shear = {"type": "multilinear", "points": _backbone(p.points, p.ultimate)}
    elif p.stiffness is not None:
        shear = {"type": "elastic_plastic", "k": p.stiffness, "du": p.ultimate}
    else:
        shear = {
            "type": "ollgaard",
            "du": p.ultimate,
            "beta": beta,
            "alpha": OLLGAARD_ALPHA,
            "s0": OLLGAARD_S0,
        }
    return {"shear": shear, "uplift": {"type": "tension_plastic", "k": uplift_k, "vu": tension}}


def stud_tension(d: float, fu: float, fc: float, head: float | None) -> float:
    """Tensile strength V_u of a stud [N]: a headed stud's ACI 318-05 D.5.3 pull-out
    ψ 8 A_brg f_c (ψ = 1.4, A_brg = π (d_h² − d²)/4; the program's own rule for a stud with a
    head, docs/model-file.md; ``fu`` is not used); an L-stud (``head`` None: its hook anchors
    it) the shank's π d²/4 f_u."""
    from slipbeam import studs

    if head is None:
        return math.pi * d * d / 4.0 * fu
    return studs.aci_pullout(d, head, fc)


def channel_strength(tf: float, tw: float, length: float, fc: float, ec: float) -> float:
    """AISC 360-22 I8.2b: Q_n = 0.3 (t_f + 0.5 t_w) l_a √(f'_c E_c) [N] (mm, MPa)."""
    return 0.3 * (tf + 0.5 * tw) * length * math.sqrt(fc * ec)


def channel(p: PushOut) -> dict[str, Any]:
    """The shear and uplift laws of one channel connector from its push-out data (a backbone of
    at least one point is required: a channel's law is read from its push-out loads)."""
    if not p.points:
        raise ValueError("a channel's law needs push-out loads at given slips (PushOut.points)")
    return {
        "shear": {"type": "multilinear", "points": _backbone(p.points, p.ultimate)},
        "uplift": {"type": "linear", "k": STIFF_UPLIFT_K},
    }


@dataclass(frozen=True)
class FrictionPushOut:
    """A friction connector's push-out law (per connector, N and mm): ``friction`` the slip
    (friction) load P_f; ``k_initial`` the measured range (low, high) of the initial stiffness
    [N/mm]; ``curve`` the fitted bearing curve's polynomial coefficients, highest power first
    (force [N] against slip [mm]), valid from ``curve_from`` [mm]; ``slip_capacity`` [mm]."""

    friction: float
    k_initial: tuple[float, float]
    curve: tuple[float, ...]
    curve_from: float
    slip_capacity: float

    def force(self, s: float) -> float:
        """The fitted bearing curve at slip ``s`` [mm] (Horner)."""
        out = 0.0
        for c in self.curve:
            out = out * s + c
        return out


def friction_bolt(p: FrictionPushOut) -> dict[str, Any]:
    """The shear and uplift laws of one friction bolt from its push-out law (module docstring)."""
    lo, hi = p.k_initial
    if not (0.0 < lo <= hi and p.friction > 0.0 and p.curve_from > 0.0):
        raise ValueError("friction bolt: need 0 < k_low <= k_high, friction > 0, curve_from > 0")
    k = math.sqrt(lo * hi)
    s_f = p.friction / k
    if not s_f < p.curve_from:
        raise ValueError(f"friction bolt: the friction phase ends at {s_f} mm, after the curve starts")
    pts = [[s_f, p.friction]]
    n = max(1, math.ceil((p.slip_capacity - p.curve_from) / CURVE_SAMPLE))
    for i in range(n + 1):
        s = p.curve_from + (p.slip_capacity - p.curve_from) * i / n
        pts.append([s, p.force(s)])
    return {
        "shear": {"type": "multilinear", "points": pts},
        "uplift": {"type": "linear", "k": STIFF_UPLIFT_K},
    }
