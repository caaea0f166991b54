"""The notebook display (``_repr_html_``) and the text ``repr`` of models, results and sweeps:
what they show is the model's and the results' own values (the Newmark example: P = 100 kN,
the closed-form mid-span deflection 4.1297 mm, theory.md §8.4), and the HTML is escaped."""

import html

from conftest import EXAMPLES

import slipbeam
from slipbeam import Sweep, run_sweep
from tests.conftest import ROOT, newmark_dict, pi4_spec

NEWMARK = EXAMPLES / "newmark.toml"


def test_model_shows_its_parts_escaped():
    spec = newmark_dict(8)
    spec["title"] = "beam <b>&</b> slab"
    m = slipbeam.Model.from_dict(spec)
    text = repr(m)
    assert "'beam <b>&</b> slab'" in text and "spans [mm] 5000" in text and "elastic, elastic" in text
    page = m._repr_html_()
    assert html.escape("beam <b>&</b> slab") in page and "<b>&</b>" not in page
    assert "linear shear, linear uplift" in page


def test_results_show_completion_peak_and_events():
    r = slipbeam.run(NEWMARK)
    page, text = r._repr_html_(), repr(r)
    assert "completed" in page and "completed" in text
    assert "peak</th><td style='text-align:left'>100 kN at step 0" in page
    # the closed-form deflection of theory.md §8.4 to the 4 digits shown
    assert "4.13 mm" in page


def test_a_stopped_run_says_why():
    spec = newmark_dict(8)
    spec["analysis"] = {"type": "load_control", "steps": 2}
    spec["layers"]["steel"]["section"] = {
        "type": "i_section",
        "h": 400.0,
        "b": 180.0,
        "tw": 8.6,
        "tf": 13.5,
        "material": {"type": "steel_bilinear", "E": 210000.0, "fy": 1.0},
    }
    spec["loads"][0]["fy"] = -1e7
    r = slipbeam.Model.from_dict(spec).run()  # 10 MN on a steel of f_y = 1 MPa
    assert not r.completed
    assert "stopped early" in r._repr_html_() and "stopped early" in repr(r)


def test_sweep_result_counts_its_runs():
    s = Sweep(NEWMARK, [{"path": "loads.0.fy", "values": [-50e3, -100e3]}], method="grid")
    page = run_sweep(s, backend="serial")._repr_html_()
    assert (
        "2 runs" in page
        and "<th style='text-align:left'>completed</th><td style='text-align:left'>2</td>" in page
    )


def test_the_summary_speaks_kn():
    """Loads in kN beside the load factor: Newmark's 100 kN; PI4 with a constant 10 N/mm over its
    5 m besides the 1 N reference load, so an event's total load is P = λ · 1 N + 50 kN; a model
    without a vertical load prints 0 kN, not the round-off of its reactions."""
    assert "sum of vertical reactions: 100 kN" in slipbeam.run(NEWMARK).summary()
    spec = pi4_spec(ROOT)
    spec["loads"].append({"type": "uniform", "qy": -10.0, "constant": True})
    r = slipbeam.Model.from_dict(spec).run()
    text = r.summary()
    assert r.events
    for e in r.events:
        p = (e["load_factor"] * 1.0 + 50e3) / 1e3
        assert f"P = {p:.4g} kN (load factor {e['load_factor']:.6g})" in text
    spec = pi4_spec(ROOT)
    spec["loads"] = [{"type": "point", "x": 5000.0, "fx": 300e3, "layer": "steel"}]
    spec["analysis"] = {"type": "load_control", "steps": 1}
    spec.pop("contact")
    assert "sum of vertical reactions: 0 kN" in slipbeam.Model.from_dict(spec).run().summary()
