"""The ``deck_slab`` section from Python: a simply supported, elastic, (practically) fully
connected beam whose slab is cast on profiled decking, against the transformed-section closed
form w = P L³/(48 E I) under a mid-span point load, for ribs parallel and transverse to the beam.

Reference (by hand, below): the layers' own numbers — the steel an elastic section of E_a, A_a,
I_a with its axis h_a below the interface; the slab's topping (b × h_c, h_c = h − h_p) and, for
parallel ribs, the ribs (b b_0/pitch × h_p), each a rectangle with its own I = b t³/12, and a bar
layer; E I of the composite section about its elastic centroid, Σ E_i (I_i + A_i d_i²). The fibre
section integrates a rectangle in n layers by the midpoint rule, whose own I is b t³/12 (1 − 1/n²):
with the topping's 20 and the ribs' 8 layers that is 0.25 % and 1.6 % of their own I, here
7·10⁻⁵ of E I at most (computed in the test). The shear connection is a linear law of k = 10⁷ N/mm per
mm: by Newmark's solution it adds ≈ 12/(αL)² (αL ≈ 10³) of the full-interaction deflection,
≈ 10⁻⁵. Tolerance: 2·10⁻⁴, a margin over both.
"""

import pytest

import slipbeam

L = 8000.0  # span [mm]
P = 100e3  # mid-span load [N]
E_A, A_A, I_A, H_A = 210_000.0, 8446.0, 2.313e8, 200.0  # IPE400-like steel, elastic
E_C = 30_000.0  # slab concrete, elastic [MPa]
B, H, HP, B0, PITCH = 2000.0, 130.0, 50.0, 150.0, 300.0  # slab [mm]
E_S, A_S, A_TOP = 200_000.0, 500.0, 30.0  # one bar layer: E, area, depth below the top


def spec(ribs: str) -> dict:
    return {
        "beam": {"spans": [L]},
        "layers": {
            "steel": {"h": H_A, "section": {"type": "elastic", "E": E_A, "A": A_A, "I": I_A}},
            "concrete": {
                "section": {
                    "type": "deck_slab",
                    "width": B,
                    "depth": H,
                    "rib_depth": HP,
                    "ribs": ribs,
                    "rib_width": B0,
                    "rib_pitch": PITCH,
                    "material": {"type": "elastic", "E": E_C},
                    "rebars": [{"area": A_S, "from_top": A_TOP, "material": {"type": "elastic", "E": E_S}}],
                }
            },
        },
        "connection": {"shear": {"type": "linear", "k": 1e7}, "uplift": {"type": "linear", "k": 1e7}},
        "supports": [{"x": 0.0, "type": "pin"}, {"x": L, "type": "roller"}],
        "loads": [{"type": "point", "x": L / 2, "layer": "concrete", "fy": -P}],
        "mesh": {"element_length": 250.0},
    }


def hand_ei(ribs: str) -> tuple[float, float]:
    """(E I of the composite section [N mm²], the fibres' midpoint-rule shortfall of it)."""
    hc = H - HP
    # parts: (E, A, own I, height above the interface (the underside of the ribs), own-I shortfall)
    parts = [
        (E_A, A_A, I_A, -H_A, 0.0),
        (E_C, B * hc, B * hc**3 / 12, HP + hc / 2, B * hc**3 / 12 / 20**2),
        (E_S, A_S, 0.0, H - A_TOP, 0.0),
    ]
    if ribs == "parallel":
        br = B * B0 / PITCH
        parts.append((E_C, br * HP, br * HP**3 / 12, HP / 2, br * HP**3 / 12 / 8**2))
    ea = sum(e * a for e, a, _, _, _ in parts)
    z = sum(e * a * y for e, a, _, y, _ in parts) / ea
    ei = sum(e * (i + a * (y - z) ** 2) for e, a, i, y, _ in parts)
    return ei, sum(e * d for e, _, _, _, d in parts)


@pytest.mark.parametrize("ribs", ["parallel", "transverse"])
def test_deflection_matches_the_transformed_section(ribs):
    ei, shortfall = hand_ei(ribs)
    assert shortfall / ei < 1e-4  # the fibres' own-I shortfall named in the docstring
    r = slipbeam.Model.from_dict(spec(ribs)).run()
    assert r.completed
    i = int(abs(r.x - L / 2).argmin())
    w = -r.node_values("v_a", r.n_steps - 1)[i]
    assert w == pytest.approx(P * L**3 / (48 * ei), rel=2e-4)


def test_transverse_ribs_leave_out_the_ribs():
    """Ribs parallel add the ribs' concrete: the beam is stiffer, by the hand ratio of E I."""
    w = {}
    for ribs in ("parallel", "transverse"):
        r = slipbeam.Model.from_dict(spec(ribs)).run()
        i = int(abs(r.x - L / 2).argmin())
        w[ribs] = -r.node_values("v_a", r.n_steps - 1)[i]
    ratio = hand_ei("parallel")[0] / hand_ei("transverse")[0]
    # the ribs lie near the composite centroid: they add 0.30 % to E I, 15 times the tolerance
    assert ratio > 1.0029
    assert w["transverse"] / w["parallel"] == pytest.approx(ratio, rel=2e-4)


def test_bad_deck_slab_names_the_field():
    s = spec("parallel")
    del s["layers"]["concrete"]["section"]["rib_pitch"]
    with pytest.raises(slipbeam.ModelError, match=r"layers\.concrete\.section\.rib_pitch: missing"):
        slipbeam.Model.from_dict(s).check()
    s = spec("transverse")
    s["layers"]["concrete"]["section"]["rebars"][0]["from_top"] = 100.0
    with pytest.raises(slipbeam.ModelError, match=r"rebars\[0\]\.from_top: must lie in the topping"):
        slipbeam.Model.from_dict(s).check()
