"""The validation rule per connector kind (``slipbeam.validation.connectors``): each law by hand
from its definition, equal push-out data give equal laws whichever programme asks, no beam or
programme is named in the rule, and every programme's models take their connection from it.

References: the module's definitions written out here (EN 1994-1-1 §6.6.1.1(5) δ_uk = 6 mm;
Ollgaard et al. 1971 β = 18 /in, α = 0.4; AISC 360-22 I8.2b Q_n = 0.3 (t_f + 0.5 t_w) l_a √(f'_c E_c);
ACI 318-05 D.5.3 ψ 8 A_brg f_c) and the programmes' data files read directly (json), not through
the modules under test. Exact arithmetic on the same numbers: tolerances 1e-12 relative.
"""

import inspect
import json
import math
from importlib import resources

import pytest

from slipbeam.validation import chapman, connectors, sheehan, slutter, suite, suwaed, viest

INCH = 25.4
KIP = 4448.2216152605
TON = 2240 * 4.4482216152605


def _json(name):
    return json.loads(resources.files("slipbeam.validation").joinpath("data", name).read_text("utf-8"))


def _same_law(a, b, rel):
    assert a.keys() == b.keys() and a["type"] == b["type"]
    for k in a:
        if k != "type":
            assert a[k] == pytest.approx(b[k], rel=rel), k


def test_stud_backbone_then_the_ultimate_at_6_mm():
    p = connectors.PushOut(60e3, ((0.5, 40e3), (0.1, 20e3), (2.0, 55e3)))
    law = connectors.stud(p, 80e3)
    assert law["shear"] == {
        "type": "multilinear",
        "points": [[0.1, 20e3], [0.5, 40e3], [2.0, 55e3], [6.0, 60e3]],
    }
    assert law["uplift"] == {"type": "tension_plastic", "k": 50e3, "vu": 80e3}
    # a backbone that ends past 6 mm is kept as measured; one ending above the ultimate keeps its force
    assert connectors.stud(connectors.PushOut(50e3, ((7.0, 52e3),)), 1.0)["shear"]["points"] == [[7.0, 52e3]]
    assert connectors.stud(connectors.PushOut(50e3, ((1.0, 52e3),)), 1.0)["shear"]["points"][-1] == [
        6.0,
        52e3,
    ]


def test_stud_by_stiffness_or_by_the_ultimate_only():
    law = connectors.stud(connectors.PushOut(68e3, stiffness=70e3), 1.0)
    assert law["shear"] == {"type": "elastic_plastic", "k": 70e3, "du": 68e3}
    law = connectors.stud(connectors.PushOut(124.5e3), 1.0)
    assert law["shear"] == {"type": "ollgaard", "du": 124.5e3, "beta": 18.0 / 25.4, "alpha": 0.4, "s0": 0.03}


def test_stud_tension_headed_and_hooked():
    d, dh, fc, fu = 19.05, 31.75, 30.0, 450.0
    assert connectors.stud_tension(d, fu, fc, dh) == pytest.approx(
        1.4 * 8 * math.pi * (dh**2 - d**2) / 4 * fc, rel=1e-12
    )
    assert connectors.stud_tension(12.7, fu, fc, None) == pytest.approx(math.pi * 12.7**2 / 4 * fu, rel=1e-12)


def test_channel_law_and_aisc_strength():
    p = connectors.PushOut(
        81.9 * KIP, ((0.003 * INCH, 23.4 * KIP), (0.006 * INCH, 29.6 * KIP), (0.020 * INCH, 46.0 * KIP))
    )
    law = connectors.channel(p)
    pts = law["shear"]["points"]
    assert pts[:3] == [[0.003 * INCH, 23.4 * KIP], [0.006 * INCH, 29.6 * KIP], [0.020 * INCH, 46.0 * KIP]]
    assert pts[3] == [6.0, 81.9 * KIP]
    assert law["uplift"] == {"type": "linear", "k": 1e6}
    with pytest.raises(ValueError, match="push-out loads"):
        connectors.channel(connectors.PushOut(1e5))
    # C4 × 5.4 (t_f 0.296 in, t_w 0.184 in), 4 in long, f'c 4 ksi, E_c 3605 ksi: Q_n by hand
    tf, tw, la = 0.296 * INCH, 0.184 * INCH, 4.0 * INCH
    fc, ec = 4.0 * 6.894757293168361, 3605 * 6.894757293168361
    q = connectors.channel_strength(tf, tw, la, fc, ec)
    assert q == pytest.approx(0.3 * (0.296 + 0.092) * 4.0 * math.sqrt(4.0 * 3605) * KIP, rel=1e-9)


def test_friction_bolt_law_by_hand():
    p = connectors.FrictionPushOut(72e3, (230e3, 900e3), (-1.04e1, 3.88e2, -4.93e3, 2.95e4, 7.2e4), 1.0, 15.7)
    pts = connectors.friction_bolt(p)["shear"]["points"]
    k = math.sqrt(230e3 * 900e3)
    assert pts[0] == pytest.approx([72e3 / k, 72e3], rel=1e-12)
    n = math.ceil(14.7 / 0.5)
    assert len(pts) == n + 2
    for i, (s, f) in enumerate(pts[1:]):
        assert s == pytest.approx(1.0 + 14.7 * i / n, rel=1e-12)
        assert f == pytest.approx(-10.4 * s**4 + 388 * s**3 - 4930 * s**2 + 29500 * s + 72000, rel=1e-12)
    assert pts[-1][0] == pytest.approx(15.7, rel=1e-12)


def test_bad_push_out_data_are_refused_with_what_was_expected():
    with pytest.raises(ValueError, match="positive force"):
        connectors.PushOut(0.0)
    with pytest.raises(ValueError, match="slip > 0"):
        connectors.PushOut(1e3, ((0.0, 1.0),))
    with pytest.raises(ValueError, match="stiffness must be positive"):
        connectors.PushOut(1e3, stiffness=-1.0)
    with pytest.raises(ValueError, match="tensile strength"):
        connectors.stud(connectors.PushOut(1e3), 0.0)


def test_the_rule_names_no_beam_and_no_programme():
    text = inspect.getsource(connectors).lower()
    names = [*chapman.BEAMS, *viest.BEAMS, *slutter.BEAMS, *suwaed.BEAMS]
    for name in names:
        assert name.lower() not in text, name
    for p in suite.PROGRAMMES:
        assert p.key not in text, p.key


def test_every_programme_takes_its_connection_from_the_rule():
    # Chapman: studs, the mean push-out ultimate of the json (tons → N by hand), ACI pull-out
    data = _json("chapman1964.json")
    tons = list(data["common"]["studs"]["pushout_ultimate_per_stud_tons"].values())
    du = sum(tons) / len(tons) * TON
    for b in chapman.BEAMS:
        fc = chapman.materials(b)["fc"]
        vu = 1.4 * 8 * math.pi * ((1.25 * INCH) ** 2 - (0.75 * INCH) ** 2) / 4 * fc
        want = connectors.stud(connectors.PushOut(du), vu)
        conn = chapman.spec(b)["connection"]
        _same_law(conn["shear"], want["shear"], 1e-12)
        _same_law(conn["uplift"], want["uplift"], 1e-9)
    # Viest: channels, the push-out loads at 0.003/0.006/0.020 in (kip → N by hand)
    vdata = _json("viest1952.json")
    for b in viest.BEAMS:
        po = vdata["beams"][b]["pushout"]
        loads = po["load_per_connector_kip"]
        pts = tuple(
            (s * INCH, loads[k] * KIP)
            for k, s in (("0.003in", 0.003), ("0.006in", 0.006), ("0.020in", 0.020))
            if loads[k]
        )
        want = connectors.channel(connectors.PushOut(po["ultimate_kip"] * KIP, pts))
        for approach in viest.APPROACHES:
            conn = viest.spec(b, approach)["connection"]
            assert conn["shear"] == want["shear"] and conn["uplift"] == want["uplift"]
    # Slutter: B5's channels from P2, B9's 3/4 in headed studs from P3 (backbones in in, kip)
    sdata = _json("slutter1963.json")
    for beam, key in (("B5-S1", "P2"), ("B9-S1", "P3")):
        po = sdata["common"]["pushout_programme"][key]
        p = connectors.PushOut(
            po["qu"] * KIP, tuple((s * INCH, f * KIP) for s, f in po["envelope_slip_in_load_kip"])
        )
        conn = slutter.spec(beam)["connection"]
        if key == "P2":
            want = connectors.channel(p)
        else:
            fc = sdata["beams"][beam]["fc_psi"] * 6.894757293168361e-3
            head, d = 1.25 * INCH, 0.75 * INCH  # the AWS head of a 3/4 in stud (the rule)
            want = connectors.stud(p, 1.4 * 8 * math.pi * (head**2 - d**2) / 4 * fc)
        got, exp = conn["shear"]["points"], want["shear"]["points"]
        assert len(got) == len(exp)
        for a, b in zip(got, exp, strict=True):
            assert a == pytest.approx(b, rel=1e-12)
        _same_law(conn["uplift"], want["uplift"], 1e-9)
    # Sheehan: studs from DISCCO's stiffness and resistance (kN/mm, kN)
    hdata = _json("sheehan2018.json")["common"]["studs"]
    shear = sheehan.spec()["connection"]["shear"]
    assert shear == {
        "type": "elastic_plastic",
        "k": hdata["k_kN_per_mm_DISCCO"] * 1e3,
        "du": hdata["resistance_kN"] * 1e3,
    }
    # Suwaed: friction bolts
    assert {k: suwaed.spec()["connection"][k] for k in ("shear", "uplift")} == connectors.friction_bolt(
        suwaed.pushout()
    )


def test_beams_with_equal_push_out_data_get_equal_laws():
    # Slutter: the seven beams whose connectors are the P1/P4 L-studs share one law
    laws = {}
    for b in slutter.BEAMS:
        c = slutter.spec(b)["connection"]
        laws.setdefault(json.dumps([c["shear"], c["uplift"]], sort_keys=True), []).append(b)
    groups = sorted(laws.values(), key=len, reverse=True)
    assert len(groups[0]) >= 7
    # Viest: B21S, B24S, B24W against B21W: equal specimen data → equal laws
    vdata = _json("viest1952.json")
    by_data = {}
    for b in viest.BEAMS:
        key = json.dumps(vdata["beams"][b]["pushout"]["load_per_connector_kip"], sort_keys=True)
        by_data.setdefault(key, []).append(json.dumps(viest.spec(b)["connection"]["shear"], sort_keys=True))
    for shear_laws in by_data.values():
        assert len(set(shear_laws)) == 1
