"""Strength of headed stud connectors (paper Eq. 9–12, theory.md §4.6), in N from mm and MPa.

Examples
--------
>>> from slipbeam import studs
>>> round(studs.kim(d=19.0, fu=450.0) / 1e3, 2)
92.5
>>> round(studs.ec4(d=19.0, h_sc=100.0, fu=450.0, fck=30.0, ecm=32837.0) / 1e3, 2)
102.07
"""

from slipbeam import _core


def kim(d: float, fu: float) -> float:
    """Kim et al.: D_u = 0.725 A_sc f_u [N]; d shank diameter [mm], f_u [MPa]."""
    return _core.stud_kim(d, fu)


def ec4(d: float, h_sc: float, fu: float, fck: float, ecm: float, gamma_v: float = 1.0) -> float:
    """EN 1994-1-1 §6.6.3.1: min(0.8 f_u π d²/4, 0.29 α d² √(f_ck E_cm)) / γ_V [N].

    α = 0.2 (h_sc/d + 1) for 3 ≤ h_sc/d ≤ 4, 1 above. Raises :class:`slipbeam.ModelError` outside
    the code's limits (h_sc/d < 3, f_u > 500 MPa, d outside 16–25 mm). Use γ_V = 1 and mean
    strengths to compare with tests, γ_V = 1.25 for design.
    """
    return _core.stud_ec4(d, h_sc, fu, fck, ecm, gamma_v)


def aashto(d: float, fc: float, ec: float, fu: float) -> float:
    """AASHTO LRFD 6.10.10.4.3 / AISC 360 I8.2a: 0.5 A_sc √(f'_c E_c) ≤ A_sc f_u [N]."""
    return _core.stud_aashto(d, fc, ec, fu)


def aci_pullout(d: float, dh: float, fc: float, psi: float = 1.4) -> float:
    """ACI 318-05 D.5.3 pull-out: ψ_c,P · 8 A_brg f'_c with A_brg = π (d_h² − d²)/4 [N]."""
    return _core.stud_aci_pullout(d, dh, fc, psi)
