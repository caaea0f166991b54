"""The figures of slipbeam.plots, checked without looking at pixels: axis labels with units,
the number of lines, and that the plotted data are the results' arrays.

Runs on PI4 (fibre sections, contact) to 20 mm in 20 steps, its coupled-connector variant for the
interaction diagram, and the elastic Newmark example.
"""

import copy
import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from conftest import EXAMPLES, pi4_spec
from matplotlib.figure import Figure

import slipbeam
from slipbeam import plots
from slipbeam.results import Results

UNIT = re.compile(r"\[[^\]]+\]")


def run_with_spec(spec: dict) -> Results:
    return slipbeam.Model.from_dict(spec).run()


@pytest.fixture(scope="module")
def pi4(request):
    return run_with_spec(pi4_spec(request.config.rootpath))


@pytest.fixture(scope="module")
def coupled(request):
    return run_with_spec(pi4_spec(request.config.rootpath, model="coupled"))


@pytest.fixture(scope="module")
def newmark(request):
    return run_with_spec(slipbeam.Model.from_file(EXAMPLES / "newmark.toml").spec)


def data_lines(ax) -> list:
    """The labelled lines (not the zero lines and other decorations)."""
    return [line for line in ax.lines if not line.get_label().startswith("_")]


def labels_have_units(ax) -> None:
    assert UNIT.search(ax.get_xlabel()), ax.get_xlabel()
    assert UNIT.search(ax.get_ylabel()), ax.get_ylabel()
    assert ax.get_title()


def test_load_displacement(pi4):
    fig = plots.load_displacement(pi4)
    assert isinstance(fig, Figure) and plt.get_fignums() == []  # not registered with pyplot
    ax = fig.axes[0]
    labels_have_units(ax)
    assert "[mm]" in ax.get_xlabel() and "mid-span" in ax.get_xlabel() and "[kN]" in ax.get_ylabel()
    assert len(ax.lines) == 1 + len(pi4.events)
    w, p = ax.lines[0].get_data()
    assert w[0] == p[0] == 0.0
    assert np.allclose(w[1:], -pi4.history_at("v_a", 2500.0)) and np.allclose(p[1:], pi4.total_load() / 1e3)
    cracks = ax.lines[1].get_data()
    assert cracks[1][0] == pytest.approx(pi4.total_load()[pi4.events[0]["step"]] / 1e3)
    assert ax.get_legend() is not None


def test_load_displacement_overlay_and_other_dofs(pi4):
    fig = plots.load_displacement(pi4, x=1250.0, layer="concrete", label="slab", events=False)
    ax = fig.axes[0]
    test = np.array([[0.0, 0.0], [5.0, 150e3], [10.0, 270e3]])  # (δ [mm], P [N])
    again = plots.load_displacement(pi4, x=1250.0, dof="slip", test_data=test, ax=ax, events=False)
    assert again is fig and len(ax.lines) == 3
    assert np.allclose(ax.lines[0].get_xdata()[1:], -pi4.history_at("v_b", 1250.0))
    assert np.allclose(ax.lines[1].get_xdata()[1:], pi4.history_at("slip", 1250.0))
    assert np.allclose(ax.lines[2].get_ydata(), test[:, 1] / 1e3)  # drawn in kN
    assert "slip" in ax.get_xlabel() and "[mm]" in ax.get_xlabel()
    fig = plots.load_displacement(pi4, dof="theta", load="factor", events=False)
    assert "[rad]" in fig.axes[0].get_xlabel() and fig.axes[0].get_ylabel() == "load factor λ [-]"
    assert np.allclose(fig.axes[0].lines[0].get_ydata()[1:], pi4.load_factor)
    with pytest.raises(ValueError, match="dof"):
        plots.load_displacement(pi4, dof="w")


def test_deformed_shape(pi4):
    """One scale for both layers (the steel's top is scale × v_a, the slab's underside scale ×
    v_b), and the gap in its own panel at the contact points."""
    fig = plots.deformed_shape(pi4)
    ax, ax_g = fig.axes[:2]
    assert UNIT.search(ax_g.get_xlabel()) and UNIT.search(ax_g.get_ylabel())
    assert UNIT.search(ax.get_ylabel()) and ax.get_title()
    scale = float(re.search(r"w ×(\S+)\)", ax.get_ylabel()).group(1))
    peak = pi4.peak_step()
    assert scale == 20.0  # 1.5 × 500 mm / 20 mm rounded down to 1-2-5
    long = [line for line in ax.lines if len(line.get_xdata()) > 100]
    steel_top, slab_bottom = long[0], long[1]
    assert np.allclose(steel_top.get_ydata(), scale * pi4.value_at("v_a", steel_top.get_xdata(), peak))
    assert np.allclose(slab_bottom.get_ydata(), scale * pi4.value_at("v_b", slab_bottom.get_xdata(), peak))
    labels = [t.get_text() for t in ax_g.get_legend().get_texts()]
    assert any(t.startswith("uplift g > 0") for t in labels)
    (gap,) = data_lines(ax_g)[:1]
    assert np.array_equal(gap.get_ydata(), pi4.contact_values("gap", peak))
    fig = plots.deformed_shape(pi4, step=5, scale=100.0)
    assert "w ×100)" in fig.axes[0].get_ylabel() and "step 5" in fig.axes[0].get_title()
    plt.close("all")


@pytest.mark.parametrize("field", ["gap", "uplift"])
def test_gap_with_contact_is_drawn_at_the_contact_points(pi4, field):
    """PI4 has contact at the nodes: the gap line is the contact points' gaps (where
    non-penetration holds); the field between them only with ``sampled``."""
    ax = plots.distribution(pi4, field, step=12).axes[0]
    labels_have_units(ax)
    (line,) = data_lines(ax)
    assert np.array_equal(line.get_xdata(), pi4.contact_values("x", 12))
    assert np.array_equal(line.get_ydata(), pi4.contact_values("gap", 12))
    ax = plots.distribution(pi4, field, step=12, sampled=True).axes[0]
    points, between = data_lines(ax)
    assert np.array_equal(points.get_ydata(), pi4.contact_values("gap", 12))
    assert np.allclose(between.get_ydata(), pi4.value_at("gap", between.get_xdata(), 12))
    plt.close("all")


@pytest.mark.parametrize("field", ["slip", "gap", "uplift", "v_a"])
def test_distribution_of_element_fields(pi4, newmark, field):
    # the gap as a field where there is no contact (Newmark's bilateral uplift spring)
    r = newmark if field in ("gap", "uplift") else pi4
    step = 12 if r.n_steps > 12 else -1
    ax = plots.distribution(r, field, step=step).axes[0]
    labels_have_units(ax)
    name = "gap" if field == "uplift" else field
    line, nodes = ax.lines[0], ax.lines[1]
    assert np.allclose(line.get_ydata(), r.value_at(name, line.get_xdata(), step))
    assert np.array_equal(nodes.get_ydata(), r.node_values(name, step))
    assert line.get_xdata().min() == 0.0 and line.get_xdata().max() == 5000.0


def test_distribution_of_forces(pi4):
    ax = plots.distribution(pi4, "contact").axes[0]
    assert "[N/mm]" in ax.get_ylabel() and np.array_equal(
        ax.lines[0].get_ydata(), pi4.contact_values("force")
    )
    ax = plots.distribution(pi4, "shear").axes[0]
    assert "[N/mm]" in ax.get_ylabel()  # smeared studs
    assert np.array_equal(ax.lines[0].get_ydata(), pi4.connector_values("shear"))
    n_yielded = sum(s == "yielded" for s, _ in pi4.connector_status())
    assert len(ax.lines[1].get_xdata()) == n_yielded > 0
    ax = plots.distribution(pi4, "tension").axes[0]
    assert np.array_equal(ax.lines[0].get_ydata(), pi4.connector_values("normal"))
    ax = plots.distribution(pi4, "N").axes[0]
    assert "[kN]" in ax.get_ylabel() and len(data_lines(ax)) == 2
    assert np.nanmax(ax.lines[0].get_ydata()) == pytest.approx(pi4.point_values("N_a").max() / 1e3)
    assert np.nanmin(ax.lines[1].get_ydata()) == pytest.approx(pi4.point_values("N_b").min() / 1e3)
    ax = plots.distribution(pi4, "M").axes[0]
    assert "[kN·m]" in ax.get_ylabel() and len(data_lines(ax)) == 4  # steel, slab, composite, M_pl,Rd
    # the composite moment by statics: P L/4 under the mid-span load P (the sum of the reactions)
    assert "statics" in ax.lines[2].get_label()
    assert np.nanmax(ax.lines[2].get_ydata()) == pytest.approx(
        pi4.total_load()[-1] * 5000.0 / 4 / 1e6, rel=1e-9
    )
    # at the integration points, M_a + M_b − N_b d (d = h_a + h_b = 250 mm) is only so on average
    m = pi4.point_values("M_a") + pi4.point_values("M_b") - 250.0 * pi4.point_values("N_b")
    assert np.array_equal(pi4.composite_moment(), m)
    ax = plots.distribution(pi4, "kappa_a").axes[0]
    assert "[1/mm]" in ax.get_ylabel()
    with pytest.raises(KeyError, match="unknown distribution"):
        plots.distribution(pi4, "temperature")


def test_composite_moment_is_the_static_moment(newmark):
    """Elastic, locking-free element: M_a + M_b − N_b d is the statical moment P x / 2."""
    ax = plots.distribution(newmark, "M").axes[0]
    x, m = ax.lines[2].get_data()
    ok = ~np.isnan(x)
    assert np.allclose(m[ok], 50e3 * np.minimum(x[ok], 5000 - x[ok]) / 1e6, atol=1e-6)
    with pytest.raises(ValueError, match="no contact"):
        plots.distribution(newmark, "contact")


def test_section_profile(pi4):
    fig = plots.section_profile(pi4, 2450.0)
    eps_ax, sig_ax = fig.axes
    assert "[‰]" in eps_ax.get_xlabel() and "[MPa]" in sig_ax.get_xlabel() and "[mm]" in eps_ax.get_ylabel()
    k = pi4.nearest_point(2450.0)
    assert f"x = {pi4.point_x[k]:.6g} mm" in eps_ax.get_title()
    steel, slab, bars = eps_ax.lines[:3]
    lay = pi4.fiber_layout("steel")
    order = np.argsort(lay["y"])
    assert np.allclose(steel.get_xdata(), pi4.fiber_values("steel", "strain")[k][order] * 1e3)
    assert np.allclose(steel.get_ydata(), lay["y"][order] - 200.0)  # below the interface
    assert slab.get_ydata().min() > 0 and slab.get_ydata().max() < 100.0 and len(bars.get_xdata()) == 2
    assert np.allclose(np.sort(sig_ax.lines[0].get_xdata()), np.sort(pi4.fiber_values("steel", "stress")[k]))


def test_section_profile_of_elastic_layers(newmark):
    fig = plots.section_profile(newmark, 1000.0)
    assert len(fig.axes[0].lines) >= 2  # strain lines of both elastic layers from ε and κ
    # the results carry h_a, h_b from the core: the same figure without the model spec
    bare = plots.section_profile(Results(newmark._raw), 1000.0)
    assert [list(ln.get_ydata()) for ln in bare.axes[0].lines] == [
        list(ln.get_ydata()) for ln in fig.axes[0].lines
    ]


def test_interaction_diagram(coupled):
    ax = plots.interaction_diagram(coupled).axes[0]
    assert ax.get_xlabel() == "shear D / D_u [-]" and "V / V_u [-]" in ax.get_ylabel()
    circle = ax.lines[0]
    assert np.allclose(circle.get_xdata() ** 2 + circle.get_ydata() ** 2, 1.0)
    states = [line for line in ax.lines if line.get_marker() in ("o", "x")]
    assert sum(len(line.get_xdata()) for line in states) == len(coupled.connector_values("x"))
    du, vu = 102e3 / 400, 127.6e3 / 400
    d = np.concatenate([line.get_xdata() for line in states])
    v = np.concatenate([line.get_ydata() for line in states])
    assert np.sort(d) == pytest.approx(np.sort(coupled.connector_values("shear") / du))
    assert (d**2 + np.maximum(v, 0) ** 2).max() <= 1.0 + 1e-6  # on or inside the surface
    assert "max utilisation 1.000" in ax.get_title()
    bare = Results(coupled._raw)  # the strengths come from the core, not from the spec
    ax = plots.interaction_diagram(bare, du=du, vu=vu).axes[0]
    assert len(ax.lines) == len(plots.interaction_diagram(bare).axes[0].lines)


def test_interaction_diagram_needs_strengths(newmark):
    with pytest.raises(ValueError, match="D_u and V_u"):
        plots.interaction_diagram(newmark)  # linear connector laws: no strength


def test_shear_force_is_the_static_shear(newmark):
    """Simply supported, P = 100 kN at mid-span: V = +P/2 left of the load, −P/2 right of it; the
    figure draws Results.shear_diagram, and the moment diagram is its integral (P x/2)."""
    v = newmark.shear_diagram()
    x = v["x"]
    expected = np.where(x < 2500.0, 50e3, -50e3)
    assert np.allclose(v["V"], expected, rtol=1e-9, atol=1e-6)
    ax = plots.distribution(newmark, "shear_force").axes[0]
    assert np.array_equal(ax.lines[0].get_ydata(), v["V"] * 1e-3) and "[kN]" in ax.get_ylabel()
    m = newmark.moment_diagram()
    assert m["method"] == "statics"
    assert np.allclose(m["M"], 50e3 * np.minimum(m["x"], 5000 - m["x"]), rtol=1e-9, atol=1e-9 * 125e6)


def test_shear_force_of_each_layer_by_its_own_statics(newmark, request):
    """V_a and V_b: each layer's free body with the forces across the interface.

    Newmark's beam (small displacements; the load P = 100 kN on the slab, the supports on the
    steel): the slab's forces close, so the interface passes the whole of P to the steel (statics;
    to round-off); V_b jumps by −P at the load and V_a not at all (the load is on the slab); V_a
    takes the reactions' jumps at the supports; V_a + V_b = V. PI4 to 20 mm with co-rotational
    kinematics: the same closure within 1e-4 of P, which needs the vertical part D sin β of the
    connectors' shear in the rotated chord frame (without it the slab would pass 6 % more at 50
    mm). The figure draws the arrays."""
    from slipbeam.design import statics

    d = newmark.shear_diagram()
    x, v_a, v_b = d["x"], d["V_a"], d["V_b"]
    transfer = statics.interface_forces(newmark, newmark.n_steps - 1)
    assert -sum(f for _, f in transfer) == pytest.approx(100e3, rel=1e-9)
    assert np.allclose(v_a + v_b, d["V"], rtol=0, atol=1e-6 * 50e3)
    left, right = np.flatnonzero(x < 2500.0)[-1], np.flatnonzero(x > 2500.0)[0]
    # across the load: the slab's shear drops by P and by what the connectors at x = 2500 pass
    # down (T on the steel), the steel's rises by T: the load counts on the slab alone
    t = sum(f for xf, f in transfer if x[left] < xf < x[right])
    assert v_b[right] - v_b[left] == pytest.approx(-100e3 - t, rel=1e-9)
    assert v_a[right] - v_a[left] == pytest.approx(t, rel=1e-9)
    assert v_a[0] == pytest.approx(50e3 - v_b[0], rel=1e-9) and abs(v_b[0]) < 0.2 * 50e3
    ax = plots.distribution(newmark, "shear_force").axes[0]
    drawn = {ln.get_label(): ln.get_ydata() for ln in ax.lines}
    assert np.array_equal(drawn["steel V_a"], v_a * 1e-3) and np.array_equal(drawn["slab V_b"], v_b * 1e-3)
    pi4 = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").to_dict()
    pi4["analysis"].update(target=-20.0, steps=20)
    r = slipbeam.Model.from_dict(pi4).run()
    transfer = statics.interface_forces(r, r.n_steps - 1)
    assert -sum(f for _, f in transfer) == pytest.approx(r.load_factor[-1], rel=1e-4)
    assert r.shear_diagram()["V_a"] is not None


def test_standard_figures(pi4, coupled, newmark, tmp_path):
    folder = tmp_path / "figures"
    files = plots.standard_figures(pi4, folder)
    names = [f.name for f in files]
    assert names[:2] == ["load_displacement.png", "deformed_shape.png"]
    assert {"contact.png", "section_profile.png", "interaction.png", "moments.png", "shear_force.png"} <= set(
        names
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figures"]  # nothing beside the folder
    assert sorted(p.name for p in folder.iterdir()) == sorted(names)  # no leftovers
    assert all(f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for f in files)
    elastic = plots.standard_figures(newmark, tmp_path / "newmark")
    assert "contact.png" not in [f.name for f in elastic] and "section_profile.png" not in [
        f.name for f in elastic
    ]
    assert plt.get_fignums() == []


def test_time_history(request, newmark, tmp_path):
    """The curve is the results' history at the section against their times (those after age 0),
    on a log axis; results without times are refused."""
    r = slipbeam.run(EXAMPLES / "unshored_50_years.toml")
    fig = plots.time_history(r)
    ax = fig.axes[0]
    labels_have_units(ax)
    assert ax.get_xscale() == "log"
    (line,) = ax.lines[:1]
    keep = r.time > 0.0
    assert np.array_equal(line.get_xdata(), r.time[keep])
    assert np.array_equal(line.get_ydata(), -r.history_at("v_a", 2500.0)[keep])
    slip = plots.time_history(r, "slip", x=0.0).axes[0].lines[0]
    assert np.array_equal(slip.get_ydata(), r.history_at("slip", 0.0)[keep])
    with pytest.raises(ValueError, match="no times"):
        plots.time_history(newmark)
    names = [p.name for p in plots.standard_figures(r, tmp_path)]
    assert names[-2:] == ["deflection_time.png", "slip_time.png"]


def test_figures_default_to_the_peak(request):
    """examples/ctb1.toml stops once the load has dropped 0.5 % below its peak: the figures show
    the peak (the step of the largest total load) unless told otherwise."""
    r = slipbeam.run(EXAMPLES / "ctb1.toml")
    total = r.total_load()
    peak = int(np.argmax(total))
    assert peak < r.n_steps - 1 and total[-1] < total[peak]
    assert f"step {peak}," in plots.distribution(r, "slip").axes[0].get_title()
    assert f"step {r.n_steps - 1}," in plots.distribution(r, "slip", step="last").axes[0].get_title()
    assert f"step {peak}," in plots.deformed_shape(r).axes[0].get_title()
    with pytest.raises(ValueError, match="'peak' or 'last'"):
        plots.distribution(r, "slip", step="first")
    plt.close("all")


def test_extremes_are_annotated(pi4):
    """The moment figure names its largest value, P L/4 at mid-span; the slip figure both ends of
    its range, ± the largest slip (antisymmetric)."""
    texts = [t.get_text() for t in plots.distribution(pi4, "M").axes[0].texts]
    assert texts == [f"max {pi4.total_load()[pi4.peak_step()] * 5000.0 / 4 / 1e6:.4g} kN·m at x = 2500 mm"]
    ax = plots.distribution(pi4, "slip").axes[0]
    y = ax.lines[0].get_ydata()
    texts = [t.get_text() for t in ax.texts]
    assert texts[0].startswith(f"max {y.max():.4g} mm") and texts[1].startswith(f"min {y.min():.4g} mm")
    assert y.max() == pytest.approx(-y.min(), rel=1e-6)
    plt.close("all")


def test_thinned_output_and_overlays(request):
    """With ``[output] every = 10`` a step between the kept ones has no contact table: the gap
    and the deformed shape fall back to the nodal field. Two curves on one axes: each call marks
    its own curve. A single axes for the two-panel deformed shape is refused clearly."""
    spec = pi4_spec(request.config.rootpath)
    spec["output"] = {"every": 10}
    r = run_with_spec(spec)
    assert 3 not in r.field_steps
    ax = plots.distribution(r, "gap", step=3).axes[0]
    assert np.allclose(ax.lines[0].get_ydata(), r.value_at("gap", ax.lines[0].get_xdata(), 3))
    plots.deformed_shape(r, step=3)
    fig = plots.distribution(r, "slip", step=10)
    plots.distribution(r, "slip", step=19, ax=fig.axes[0])
    ax = fig.axes[0]
    first, second = [ln for ln in ax.lines if ln.get_label() == "slip"]
    expected = []
    for line in (first, second):
        y = line.get_ydata()
        expected += [f"max {y.max():.4g}", f"min {y.min():.4g}"]
    assert [t.get_text().split(" mm")[0] for t in ax.texts] == expected
    assert first.get_ydata().max() != second.get_ydata().max()
    with pytest.raises(ValueError, match="pair of axes"):
        plots.deformed_shape(r, ax=fig.axes[0])
    with pytest.raises(IndexError, match="out of range"):
        plots.distribution(r, "slip", step=20)
    plt.close("all")


def _lines(fig, word: str) -> list:
    return [ln for a in fig.axes for ln in a.lines if word in str(ln.get_label())]


def test_capacity_lines_where_they_exist(pi4, newmark):
    """The connector strengths, f_y and M_pl,Rd are drawn where the model has them: PI4's smeared
    studs of D_u = 102 kN every 400 mm are 255 N/mm (hand: 102 000 / 400), V_u as the model
    resolves it; the steel's f_y = 240 MPa (pi4.toml); M_pl,Rd the design check's (EN 1994-1-1,
    checked by hand in tests/test_design.py), drawn for sagging only on a simply supported beam.
    Newmark's linear connection has no strength, and no lines."""
    (du_line,) = _lines(plots.distribution(pi4, "shear"), "D_u")
    assert sorted(du_line.get_ydata()) == pytest.approx([255.0, 255.0])
    shear_fig = plots.distribution(pi4, "shear")
    ys = sorted(float(ln.get_ydata()[0]) for ln in shear_fig.axes[0].lines if ln.get_linestyle() == "--")
    assert ys == pytest.approx([-255.0, 255.0])
    (vu_line,) = _lines(plots.distribution(pi4, "tension"), "V_u")
    assert vu_line.get_ydata()[0] == pytest.approx(pi4.connector_strength()[1])
    (fy_line,) = _lines(plots.section_profile(pi4, 2500.0), "f_y")
    assert fy_line.get_xdata()[0] == pytest.approx(240.0)
    m_fig = plots.distribution(pi4, "M")
    (m_line,) = _lines(m_fig, "M_pl,Rd")
    assert m_line.get_ydata()[0] == pytest.approx(pi4.design_check()["sagging"]["m_pl_rd"] * 1e-6)
    assert not _lines(m_fig, "hogging")
    assert not _lines(plots.distribution(newmark, "shear"), "D_u")


@pytest.mark.parametrize("per_row", [1, 2])
def test_layer_shears_with_discrete_stud_rows(newmark, per_row):
    """Newmark's beam on discrete rows of ``per_row`` studs every 250 mm (each stud k / per_row,
    so the connection is the same): the interface passes the whole 100 kN to the steel (statics),
    counting every stud of a row."""
    from slipbeam.design import statics

    spec = copy.deepcopy(newmark.spec)
    spec["connection"]["shear"] = {"type": "linear", "k": 100.0 * 250.0 / per_row}
    spec["connection"]["uplift"] = {"type": "linear", "k": 1e6 * 250.0 / per_row}
    spec["connection"]["studs"] = {
        "per_row": per_row,
        "spacing": 250.0,
        "first": 125.0,
        "placement": "discrete",
    }
    r = slipbeam.Model.from_dict(spec).run()
    assert -sum(f for _, f in statics.interface_forces(r, -1)) == pytest.approx(100e3, rel=1e-9)
    assert r.shear_diagram()["V_a"] is not None
