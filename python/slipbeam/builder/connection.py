"""Connection laws (``connection.shear`` and ``connection.uplift``), the isotropic hardening of
the coupled model and the stud layout (``connection.studs``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Literal

from slipbeam.builder._checks import Spec, _int, _num, _nums, _str, _Table, _table


def linear(k: float) -> Spec:
    """Linear law ``{type = "linear", k}``: a shear (slip) law or a bilateral uplift law.

    Parameters
    ----------
    k : float
        Stiffness: N/mm² per unit length of interface, or N/mm per stud with ``studs``.

    Examples
    --------
    >>> linear(100.0)
    {'type': 'linear', 'k': 100.0}
    """
    return _Table("linear", call=True, kind="linear").need("k", k, _num).spec


def elastic_plastic(k: float, *, du: float | None = None) -> Spec:
    """Elastic–perfectly plastic shear law ``{type = "elastic_plastic", k, du}``.

    Parameters
    ----------
    k : float
        Slip stiffness (per unit length, or per stud with ``studs``).
    du : float, optional
        Shear strength (N/mm, or N per stud); may be left out when the stud geometry is given
        (:func:`stud_rows` with ``d``, ``fu`` ...): the core derives it.

    Examples
    --------
    >>> elastic_plastic(100e3, du=102e3)
    {'type': 'elastic_plastic', 'k': 100000.0, 'du': 102000.0}
    """
    t = _Table("elastic_plastic", call=True, kind="elastic_plastic")
    return t.need("k", k, _num).add("du", du, _num).spec


def hardening(k: float, *, kh: float, du: float | None = None) -> Spec:
    """Elastic–plastic shear law with kinematic hardening ``{type = "hardening", k, du, kh}``.

    Parameters
    ----------
    k : float
        Slip stiffness.
    kh : float
        Post-yield stiffness.
    du : float, optional
        Shear strength; derived from the stud geometry when left out (see :func:`elastic_plastic`).

    Examples
    --------
    >>> hardening(100e3, kh=1e3, du=102e3)
    {'type': 'hardening', 'k': 100000.0, 'kh': 1000.0, 'du': 102000.0}
    """
    t = _Table("hardening", call=True, kind="hardening")
    return t.need("k", k, _num).need("kh", kh, _num).add("du", du, _num).spec


def ollgaard(
    du: float | None = None,
    *,
    beta: float | None = None,
    alpha: float | None = None,
    s0: float | None = None,
) -> Spec:
    """Ollgaard et al. (1971) shear law ``{type = "ollgaard"}``: D = du (1 − e^(−β s))^α (mm).

    Parameters
    ----------
    du : float, optional
        Shear strength; derived from the stud geometry when left out.
    beta, alpha : float, optional
        Model-file defaults 0.709 [1/mm] and 0.4.
    s0 : float, optional
        End of the linear start [mm]; model-file default 0.03.

    Examples
    --------
    >>> ollgaard(102e3)
    {'type': 'ollgaard', 'du': 102000.0}
    """
    t = _Table("ollgaard", call=True, kind="ollgaard").add("du", du, _num)
    return t.add("beta", beta, _num).add("alpha", alpha, _num).add("s0", s0, _num).spec


def tension_plastic(k: float, *, vu: float | None = None) -> Spec:
    """Uplift law ``{type = "tension_plastic", k, vu}``: linear in compression, elastic–perfectly
    plastic in tension.

    Parameters
    ----------
    k : float
        Normal stiffness (per unit length, or per stud with ``studs``).
    vu : float, optional
        Tensile strength; derived from the stud geometry (ACI pull-out, needs ``dh``) when left
        out.

    Examples
    --------
    >>> tension_plastic(50e3, vu=127.6e3)
    {'type': 'tension_plastic', 'k': 50000.0, 'vu': 127600.0}
    """
    t = _Table("tension_plastic", call=True, kind="tension_plastic")
    return t.need("k", k, _num).add("vu", vu, _num).spec


def isotropic_hardening(r0: float, hr: float) -> Spec:
    """Isotropic hardening ``{r0, hr}`` of the coupled connector: r = min(1, r0 + hr γ).

    Give it as ``Beam.connect(..., model="coupled", hardening=isotropic_hardening(...))``.

    Examples
    --------
    >>> isotropic_hardening(0.8, 5.0)
    {'r0': 0.8, 'hr': 5.0}
    """
    return _Table("isotropic_hardening", call=True).need("r0", r0, _num).need("hr", hr, _num).spec


def stud_rows(
    spacing: float | None = None,
    *,
    per_row: int | None = None,
    first: float | None = None,
    positions: Sequence[float] | None = None,
    placement: Literal["smeared", "discrete"] | None = None,
    d: float | None = None,
    h: float | None = None,
    dh: float | None = None,
    fu: float | None = None,
    fc: float | None = None,
    ec: float | None = None,
    shear_strength: Literal["ec4", "kim", "aashto"] | None = None,
    gamma_v: float | None = None,
    psi: float | None = None,
    deck: Mapping[str, Any] | None = None,
) -> Spec:
    """Stud layout ``connection.studs``, with the stud geometry ``connection.studs.stud``.

    With a layout the connection laws are **per stud**. Give either ``spacing`` (rows at
    ``first``, ``first + spacing``, ...) or ``positions``. The stud keys (``d`` ... ``psi``) form
    ``studs.stud`` when any is given; then a shear law without ``du`` gets the stud shear
    strength and a ``tension_plastic`` law without ``vu`` the pull-out strength (reported in
    ``Model.check()["notes"]`` and ``Results.notes``).

    Parameters
    ----------
    spacing : float, optional
        Spacing of the rows [mm].
    per_row : int, optional
        Studs per row; model-file default 1.
    first : float, optional
        Position of the first row [mm]; default ``spacing / 2``.
    positions : list of float, optional
        Row positions [mm] instead of a spacing.
    placement : {"smeared", "discrete"}, optional
        Model-file default ``"smeared"`` (per_row / spacing along the beam); ``"discrete"``: one
        connector per row at its position.
    d : float, optional
        Shank diameter [mm] (required with the stud geometry).
    h : float, optional
        Stud height [mm] (needed by ``ec4``).
    dh : float, optional
        Head diameter [mm] (needed for the pull-out strength).
    fu : float, optional
        Ultimate strength of the stud steel [MPa] (required with the stud geometry).
    fc, ec : float, optional
        Concrete strength and modulus [MPa]; defaults: the slab's ``concrete_ec2`` f_cm and E_cm.
    shear_strength : {"ec4", "kim", "aashto"}, optional
        Formula of D_u; model-file default ``"ec4"``.
    gamma_v : float, optional
        Partial factor; model-file default 1.
    psi : float, optional
        Pull-out factor ψ; model-file default 1.4.
    deck : dict, optional
        Studs in profiled decking (:func:`stud_deck`): EN 1994-1-1 k_l or k_t on the derived D_u.

    Examples
    --------
    >>> stud_rows(400, first=200)
    {'spacing': 400.0, 'first': 200.0}
    >>> stud_rows(150, per_row=2, d=19, h=100, fu=450)
    {'per_row': 2, 'spacing': 150.0, 'stud': {'d': 19.0, 'h': 100.0, 'fu': 450.0}}
    """
    t = _Table("stud_rows", call=True).add("per_row", per_row, _int).add("spacing", spacing, _num)
    t.add("first", first, _num).add("positions", positions, _nums).add("placement", placement, _str)
    s = _Table("stud_rows", call=True).add("d", d, _num).add("h", h, _num).add("dh", dh, _num)
    s.add("fu", fu, _num).add("fc", fc, _num).add("ec", ec, _num)
    s.add("shear_strength", shear_strength, _str).add("gamma_v", gamma_v, _num).add("psi", psi, _num)
    s.add("deck", deck, _table)
    if s.spec:
        t.spec["stud"] = s.spec
    return t.spec


def stud_deck(
    ribs: Literal["parallel", "transverse"],
    b0: float,
    hp: float,
    *,
    nr: int | None = None,
    kt_max: float | None = None,
) -> Spec:
    """Studs in profiled decking ``connection.studs.stud.deck`` (EN 1994-1-1 §6.6.4): ribs
    parallel (k_l, Eq. 6.22) or transverse (k_t, Eq. 6.23, with ``kt_max`` of Table 6.2 and
    ``nr`` studs per rib) to the beam; ``b0`` the mean rib width and ``hp`` the sheeting depth [mm].

    Examples
    --------
    >>> stud_deck("transverse", 150, 80, kt_max=0.85)
    {'ribs': 'transverse', 'b0': 150.0, 'hp': 80.0, 'kt_max': 0.85}
    """
    t = _Table("stud_deck", call=True).need("ribs", ribs, _str).need("b0", b0, _num).need("hp", hp, _num)
    return t.add("nr", nr, _int).add("kt_max", kt_max, _num).spec
