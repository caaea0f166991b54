"""Figures of a :class:`~slipbeam.results.Results`: load–displacement, deformed shape,
distributions along the beam, section profiles and the connectors' interaction diagram.

Every function draws with matplotlib on the ``ax`` it is given, or on a new
:class:`matplotlib.figure.Figure` (not registered with pyplot, so nothing is shown and any backend,
Agg included, works), and returns the Figure: save it with ``fig.savefig("name.png")``, or pass
``ax`` from ``plt.subplots()`` to draw into an interactive window. Axis labels carry units: lengths
and displacements in mm, forces in kN, moments in kN·m, stresses in MPa, strains in ‰ (the
program's units are N and mm; the figures convert).

Examples
--------
>>> import slipbeam
>>> from slipbeam import plots
>>> r = slipbeam.run("examples/newmark.toml")
>>> fig = plots.load_displacement(r)
>>> fig.axes[0].get_ylabel()
'load P [kN] (sum of the vertical reactions)'
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from slipbeam.results import NODE_FIELDS, POINT_FIELDS, UNITS, Results

__all__ = [
    "deformed_shape",
    "distribution",
    "interaction_diagram",
    "load_displacement",
    "section_profile",
    "standard_figures",
    "time_history",
]

#: Size [in] and resolution [dpi] of a new figure (as the validation report's).
FIGSIZE = (7.0, 4.2)
DPI = 110
_LAYER_SUFFIX = {"steel": "a", "concrete": "b"}
_LAYER_WORD = {"steel": "steel", "concrete": "slab"}
_COLOURS = {"steel": "tab:blue", "concrete": "tab:gray", "rebar": "tab:red", "gap": "tab:orange"}
#: Quantities of :func:`distribution` beyond the nodal and integration-point fields.
DISTRIBUTIONS = ("slip", "gap", "uplift", "contact", "shear", "tension", "N", "M", "shear_force")


def _root(ax: Axes) -> Figure:
    """The figure holding ``ax`` (the root figure for an Axes of a subfigure)."""
    fig = ax.figure.figure
    assert isinstance(fig, Figure)
    return fig


def _figure(ax: Axes | None, figsize: tuple[float, float] = FIGSIZE) -> tuple[Figure, Axes]:
    if ax is not None:
        return _root(ax), ax
    fig = Figure(figsize=figsize, dpi=DPI, layout="constrained")
    return fig, fig.add_subplot()


def _finish(ax: Axes, title: str | None = None, outside: bool = False) -> None:
    ax.grid(True, lw=0.3)
    if title:
        ax.set_title(title, fontsize=10)
    if ax.get_legend_handles_labels()[0]:
        if outside:
            ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        else:
            ax.legend(fontsize=8)


def _step(results: Results, step: int | str) -> int:
    """A converged step from ``step``: an index (negative from the end), ``"last"``, or
    ``"peak"`` — :meth:`Results.peak_step`, the step of the largest total load, where the run kept
    its field tables (with ``[output] every`` it keeps each stage's peak of λ; else the last
    step)."""
    _check_steps(results)
    if step == "last":
        return results.n_steps - 1
    if step == "peak":
        k = results.peak_step()
        return k if k in results.field_steps else results.n_steps - 1
    if isinstance(step, str):
        raise ValueError(f"step must be a step index, 'peak' or 'last', got {step!r}")
    if not -results.n_steps <= int(step) < results.n_steps:
        raise IndexError(f"step {step} out of range: {results.n_steps} converged steps")
    return int(step) % results.n_steps


def _step_text(results: Results, step: int) -> str:
    s = step % results.n_steps if results.n_steps else step
    return f"step {s}, λ = {results.load_factor[s]:.4g}"


def _check_steps(results: Results) -> None:
    if results.n_steps == 0:
        raise ValueError(f"nothing to plot: no converged step ({results.stopped})")


def _nice_floor(v: float) -> float:
    """The largest of 1, 2, 5 × 10^k not above ``v`` (v > 0)."""
    k = math.floor(math.log10(v))
    for m in (5.0, 2.0, 1.0):
        if m * 10.0**k <= v * (1 + 1e-12):
            return m * 10.0**k
    return 10.0**k


def _samples(results: Results, per_element: int = 20) -> np.ndarray:
    """Positions [mm]: the nodes and ``per_element - 1`` points inside every element."""
    t = np.linspace(0.0, 1.0, per_element + 1)[:-1]
    i, j = results.elements[:, 0], results.elements[:, 1]
    xs = (results.x[i][:, None] + t[None, :] * (results.x[j] - results.x[i])[:, None]).ravel()
    return np.append(np.sort(xs), results.x[-1])


def _where(results: Results, x: float) -> str:
    """``mid-span`` (when the spans are known and x is the middle of one) or ``x = … mm``."""
    spans = ((results.spec or {}).get("beam") or {}).get("spans")
    if spans:
        ends = np.concatenate([[0.0], np.cumsum(spans)])
        mids = (ends[:-1] + ends[1:]) / 2.0
        if np.isclose(mids, x, rtol=0.0, atol=1e-6 * results.length).any():
            return f"mid-span (x = {x:g} mm)"
    return f"x = {x:g} mm"


def _dof_field(dof: str, layer: str) -> str:
    if dof in ("slip", "gap"):
        return dof
    if dof not in ("u", "v", "theta"):
        raise ValueError(f"dof must be u, v, theta, slip or gap, got {dof!r}")
    if layer not in _LAYER_SUFFIX:
        raise ValueError(f"layer must be 'steel' or 'concrete', got {layer!r}")
    return f"{dof}_{_LAYER_SUFFIX[layer]}"


def _load_axis(results: Results, load: str) -> tuple[np.ndarray, str, float]:
    """Load of every step in plot units, its axis label, and the factor from N (or λ)."""
    if load not in ("total", "factor"):
        raise ValueError(f"load must be 'total' or 'factor', got {load!r}")
    total = results.total_load()
    if load == "total" and np.abs(total).max(initial=0.0) > 0.0:
        return total / 1e3, "load P [kN] (sum of the vertical reactions)", 1e-3
    return results.load_factor.copy(), "load factor λ [-]", 1.0


def load_displacement(
    results: Results,
    x: float | None = None,
    layer: str = "steel",
    dof: str = "v",
    test_data: Any = None,
    label: str | None = None,
    ax: Axes | None = None,
    load: str = "total",
    events: bool = True,
    test_label: str = "test",
    design: bool = False,
) -> Figure:
    """Load against a displacement along the path, from the origin.

    Parameters
    ----------
    results : Results
        The analysis.
    x : float, optional
        Position [mm] of the displacement; default :meth:`Results.control_point` (the
        controlled DOF or the main point load, with :attr:`Results.spec`).
    layer : {"steel", "concrete"}
        Layer of ``u``, ``v`` or ``theta``.
    dof : {"v", "u", "theta", "slip", "gap"}
        ``v`` is drawn as the deflection w = −v [mm] (downward positive); ``u`` [mm],
        ``theta`` [rad], ``slip`` [mm] and ``gap`` [mm] as they are. Values between the nodes
        come from :meth:`Results.value_at`.
    test_data : array_like, optional
        Measured (δ [mm], P) pairs, shape (n, 2), drawn as markers; P in N when ``load`` is
        ``"total"`` (drawn in kN), a load factor otherwise.
    label : str, optional
        Legend entry of the computed curve (default: the model title, or "model").
    ax : matplotlib.axes.Axes, optional
        Where to draw (e.g. to overlay several analyses); a new figure otherwise.
    load : {"total", "factor"}
        Vertical axis: the total vertical load P [kN] (sum of the vertical reactions, equal to
        the applied vertical load), or the load factor λ. ``"total"`` falls back to λ when there
        is no vertical load (e.g. axial loading only).
    events : bool
        Mark the first occurrence of each event (cracking, yielding, …) on the curve.
    test_label : str
        Legend entry of ``test_data``.
    design : bool
        Draw the EN 1994 resistances of the section (:meth:`Results.design_check`, every γ = 1)
        as the loads at which the FE moment at the section of largest sagging moment reaches
        M_pl,Rd and M_Rd (partial connection), scaled from the peak: dashed lines (``load``
        ``"total"`` only; nothing when the model's section cannot be checked).

    Returns
    -------
    matplotlib.figure.Figure
    """
    _check_steps(results)
    xc, _ = results.control_point()
    x = xc if x is None else float(x)
    field = _dof_field(dof, layer)
    delta = results.history_at(field, x)
    if dof == "v":
        delta = -delta
    p, ylabel, to_plot = _load_axis(results, load)
    delta, p = np.concatenate([[0.0], delta]), np.concatenate([[0.0], p])
    fig, ax = _figure(ax)
    (curve,) = ax.plot(delta, p, label=label or results.title or "model")
    if events:
        markers = "osD^v<>p"
        for n, ev in enumerate(results.events):
            k = int(ev["step"]) + 1
            ax.plot(
                delta[k],
                p[k],
                markers[n % len(markers)],
                ls="none",
                ms=5,
                mfc="none",
                color=curve.get_color(),
                label=f"{ev['what']} (λ = {ev['load_factor']:.4g})",
            )
    if design and to_plot != 1.0:
        _design_lines(ax, results, to_plot)
    if test_data is not None:
        data = np.asarray(test_data, dtype=float).reshape(-1, 2)
        ax.plot(data[:, 0], data[:, 1] * to_plot, "k.", ls="none", label=test_label)
    where, word = _where(results, x), _LAYER_WORD.get(layer, layer)
    xlabels = {
        "v": f"deflection w = −v of the {word} at {where} [mm]",
        "u": f"axial displacement u of the {word} at {where} [mm]",
        "theta": f"rotation θ of the {word} at {where} [rad]",
        "slip": f"slip s at {where} [mm]",
        "gap": f"gap g (uplift > 0) at {where} [mm]",
    }
    ax.set_xlabel(xlabels[dof])
    ax.set_ylabel(ylabel)
    _finish(ax, results.title or "load–displacement")
    return fig


def time_history(
    results: Results,
    field: str = "v_a",
    x: float | None = None,
    ax: Axes | None = None,
    label: str | None = None,
) -> Figure:
    """A quantity at one section against the age of the concrete, on a logarithmic time axis:
    how the beam creeps and shrinks (a model with ``layers.concrete.time``).

    Every converged step after the age 0 is drawn (several steps at one age, an instantaneous
    loading, make a vertical segment); a dotted line marks the start of each stage, with its
    name.

    Parameters
    ----------
    results : Results
        The analysis; it must have times (:attr:`Results.timed`).
    field : str
        A nodal or integration-point field (:data:`~slipbeam.results.NODE_FIELDS`,
        :data:`~slipbeam.results.POINT_FIELDS`) read by :meth:`Results.value_at`; ``v_a`` and
        ``v_b`` are drawn as the deflection w = −v (downward positive).
    x : float, optional
        Position [mm]; default :meth:`Results.control_point`.
    ax : matplotlib.axes.Axes, optional
        Where to draw (e.g. to overlay a step-by-step and an age-adjusted run).
    label : str, optional
        Legend entry (none by default; the title names the model).

    Returns
    -------
    matplotlib.figure.Figure
    """
    _check_steps(results)
    if not results.timed:
        raise ValueError(
            "the results have no times: give the slab a time-dependent concrete (layers.concrete.time)"
        )
    if x is None:
        x, _ = results.control_point()
    values = results.history_at(field, float(x))
    deflection = field in ("v_a", "v_b")
    if deflection:
        values = -values
    keep = results.time > 0.0
    fig, ax = _figure(ax)
    ax.plot(results.time[keep], values[keep], ".-", ms=3, label=label)
    ax.set_xscale("log")
    starts: dict[float, list[str]] = {}
    for st in results.stages:
        # a stage starts where the one before ended
        t0 = float(results.time[max(st["first_step"] - 1, 0)]) if st["steps"] else 0.0
        if t0 > 0.0:
            starts.setdefault(t0, []).append(st["name"])
    for t0, names in starts.items():
        ax.axvline(t0, color="0.7", ls=":", lw=0.8)
        ax.annotate(
            " / ".join(names),
            (t0, 0.02),
            xycoords=("data", "axes fraction"),
            rotation=90,
            va="bottom",
            ha="right",
            fontsize=7,
            color="0.4",
        )
    name = f"deflection w = −{field}" if deflection else field
    ax.set_xlabel("age of the concrete t [days]")
    ax.set_ylabel(f"{name} at {_where(results, float(x))} [{UNITS.get(field, '-')}]")
    _finish(ax, results.title or "time history")
    return fig


def _depths(results: Results) -> tuple[float, float]:
    """Steel and slab depths [mm]: twice h_a and h_b (exact for sections symmetric about their
    reference axes, as the builders make them)."""
    h_a, h_b = results.layer_offsets()
    return 2.0 * h_a, 2.0 * h_b


def deformed_shape(
    results: Results,
    step: int | str = "peak",
    scale: float | None = None,
    ax: Sequence[Axes] | None = None,
) -> Figure:
    """Elevation of both layers deformed at one scale, and the gap between them in a panel of
    its own below.

    Top: the steel drawn below the interface and the slab above it at their depths (2 h_a and
    2 h_b, from the core), each moved by ``scale`` × its own deflection (v_a, v_b = v_a + g):
    one scale for both, so a deflection of tens of millimetres reads as it is and an uplift of
    hundredths stays as small as it is. Bottom: the gap g = v_b − v_a [mm] along the beam (> 0
    uplift, shaded; < 0 penetration, red), at the contact points where the model has contact
    (where non-penetration holds), else the element field.

    Parameters
    ----------
    results : Results
        The analysis.
    step : int or {"peak", "last"}
        Converged step: an index (negative from the end), ``"last"``, or ``"peak"`` (the
        default: the step of the largest total load, :meth:`Results.peak_step`, where the run
        kept its field tables, else the last).
    scale : float, optional
        Exaggeration of the deflection (default: a round number drawing the largest deflection
        at about 1.5 × the depth of the composite section, at least 1).
    ax : pair of matplotlib.axes.Axes, optional
        Where to draw the elevation and the gap panel.

    Returns
    -------
    matplotlib.figure.Figure
    """
    step = _step(results, step)
    xs = _samples(results)
    v_a = results.value_at("v_a", xs, step)
    v_b = results.value_at("v_b", xs, step)
    d_a, d_b = _depths(results)
    depth = d_a + d_b
    vmax = float(max(np.abs(v_a).max(), np.abs(v_b).max()))
    if scale is None:
        scale = max(1.0, _nice_floor(1.5 * depth / vmax)) if vmax > 0.0 else 1.0
    if ax is None:
        fig = Figure(figsize=(9.0, 5.6), dpi=DPI, layout="constrained")
        ax_e, ax_g = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 1.3]})
    else:
        if not isinstance(ax, Sequence) or len(ax) != 2:
            raise ValueError("deformed_shape draws two panels: give ax as a pair of axes (elevation, gap)")
        ax_e, ax_g = ax
        fig = _root(ax_e)
    ends = [results.x[0], results.x[-1]]
    for lo, hi in ((-d_a, 0.0), (0.0, d_b)):
        ax_e.plot(
            [ends[0], ends[1], ends[1], ends[0], ends[0]],
            [lo, lo, hi, hi, lo],
            color="0.6",
            lw=0.6,
            ls="--",
            label="undeformed" if lo < 0 else None,
        )
    steel_top, slab_bottom = scale * v_a, scale * v_b
    ax_e.fill_between(xs, steel_top - d_a, steel_top, color=_COLOURS["steel"], alpha=0.35, label="steel (a)")
    ax_e.fill_between(
        xs, slab_bottom, slab_bottom + d_b, color=_COLOURS["concrete"], alpha=0.45, label="slab (b)"
    )
    ax_e.plot(xs, steel_top, color=_COLOURS["steel"], lw=0.8)
    ax_e.plot(xs, slab_bottom, color="0.3", lw=0.8)
    seen: set[tuple[float, str]] = set()
    for r in results.restraints:
        key = (float(r["x"]), r["layer"])
        if r["dof"] != "v" or key in seen:
            continue
        seen.add(key)
        steel = r["layer"] == "steel"
        v = scale * results.value_at("v_a" if steel else "v_b", key[0], step)
        ax_e.plot(
            key[0],
            v - d_a if steel else v + d_b,
            "^" if steel else "v",
            color="k",
            ms=8,
            ls="none",
            label="support" if len(seen) == 1 else None,
        )
    ax_e.set_ylabel(f"y [mm] (depths 2 h_a, 2 h_b; w ×{scale:g})")
    title = f"deformed shape, {_step_text(results, step)}: max w = {vmax:.3g} mm"
    _finish(ax_e, title, outside=True)
    contact = _has_contact_points(results, step)
    if contact:
        gx, g = results.contact_values("x", step), results.contact_values("gap", step)
        ax_g.plot(gx, g, "o-", ms=2.5, color="0.2", lw=0.8, label="gap at the contact points")
    else:
        gx, g = xs, results.value_at("gap", xs, step)
        ax_g.plot(gx, g, color="0.2", lw=0.8, label="gap g")
    if (g > 0).any():
        ax_g.fill_between(
            gx,
            0.0,
            g,
            where=g > 0,
            color=_COLOURS["gap"],
            alpha=0.8,
            interpolate=True,
            label=f"uplift g > 0 (max {g.max():.3g} mm)",
        )
    if (g < 0).any():
        ax_g.fill_between(
            gx,
            g,
            0.0,
            where=g < 0,
            color="red",
            alpha=0.8,
            interpolate=True,
            label=f"penetration g < 0 (max {-g.min():.3g} mm)",
        )
    ax_g.axhline(0.0, color="k", lw=0.5)
    ax_g.set_xlabel("x [mm]")
    ax_g.set_ylabel("gap g [mm]")
    _finish(ax_g, None, outside=True)
    return fig


def _connector_per_stud(results: Results) -> bool:
    studs = ((results.spec or {}).get("connection") or {}).get("studs")
    if results.spec is not None:
        return isinstance(studs, dict) and studs.get("placement", "smeared") == "discrete"
    cx = results.coordinates("connectors")["x"]
    return not (len(cx) == len(results.point_x) and np.allclose(cx, results.point_x))


def _by_element(results: Results, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Integration-point values as one polyline per element, separated by NaN."""
    xs: list[float] = []
    ys: list[float] = []
    for e in range(len(results.elements)):
        idx = np.nonzero(results.point_element == e)[0]
        xs += [*results.point_x[idx], np.nan]
        ys += [*values[idx], np.nan]
    return np.array(xs), np.array(ys)


_POINT_UNITS = {"N": ("kN", 1e-3), "N·mm": ("kN·m", 1e-6)}


def distribution(
    results: Results, field: str, step: int | str = "peak", ax: Axes | None = None, sampled: bool = False
) -> Figure:
    """A quantity along the beam at one step.

    The largest positive and the most negative value of the main curve (the first drawn; the
    composite line of ``"M"``) are marked with their value and position.

    Parameters
    ----------
    results : Results
        The analysis.
    field : str
        * ``"slip"`` [mm], ``"gap"`` (alias ``"uplift"``; > 0 separation) [mm]: the element
          fields (:meth:`Results.value_at`, 20 samples per element) with the nodal values; with
          contact the gap at the contact points, where non-penetration holds (``sampled``: also
          the field between them, where the interpolation may overlap the layers);
        * ``"contact"``: contact force per unit length [N/mm] (compression, > 0 where closed)
          at the contact points (models with a ``[contact]`` table);
        * ``"shear"``, ``"tension"``: connector shear and normal force (N/mm when smeared,
          kN per stud when discrete) at the connectors, yielded ones marked;
        * ``"N"``: axial force of both layers [kN]; ``"M"``: bending moment of both layers at
          the integration points, element by element, and of the composite section [kN·m]
          (sagging positive) by statics of the loads and reactions
          (:meth:`Results.moment_diagram`; where they do not close, M_a + M_b − N_b (h_a + h_b)
          at the integration points);
        * ``"shear_force"``: the transverse shear force of the composite section [kN] by statics
          (:meth:`Results.shear_diagram`), and of each layer (V_a, V_b, by statics of each
          layer with the forces across the interface) where the step keeps its connector table
          (V of the connectors' normal force is the point field ``V``);
        * any other nodal field (``u_a``, ``v_b``, ``theta_a``, …) sampled along the elements,
          or integration-point field (``N_a``, ``M_b``, ``kappa_a``, ``D``, ``V``, …) at the
          integration points (forces in kN, moments in kN·m).
    step : int or {"peak", "last"}
        Converged step: an index (negative from the end), ``"last"``, or ``"peak"`` (the
        default: the step of the largest total load, :meth:`Results.peak_step`, where the run
        kept its field tables, else the last).
    ax : matplotlib.axes.Axes, optional
        Where to draw.
    sampled : bool
        With contact, also draw the gap between the contact points (dashed).

    Returns
    -------
    matplotlib.figure.Figure
    """
    step = _step(results, step)
    fig, ax = _figure(ax)
    title = f"{{}} along the beam, {_step_text(results, step)}"
    contact = field in ("gap", "uplift") and _has_contact_points(results, step)
    n0 = len(ax.lines)
    if contact:
        # non-penetration holds at the contact points: the gap there, and between them (where the
        # layers may overlap by the element's interpolation) only when asked for
        cx, gap = results.contact_values("x", step), results.contact_values("gap", step)
        ax.plot(cx, gap, "o-", ms=3, label="gap at the contact points")
        if sampled:
            xs = _samples(results)
            ax.plot(xs, results.value_at("gap", xs, step), "--", lw=0.8, label="gap between them (sampled)")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel("gap g [mm] (> 0: uplift)")
        text = "gap (uplift)"
    elif field in ("slip", "gap", "uplift") or (field in NODE_FIELDS):
        name = "gap" if field == "uplift" else field
        xs = _samples(results)
        labels = {"slip": "slip s [mm]", "gap": "gap g [mm] (> 0: uplift)"}
        ax.plot(xs, results.value_at(name, xs, step), label=name)
        ax.plot(results.x, results.node_values(name, step), ".", color="k", ms=3, ls="none", label="nodes")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(labels.get(name, f"{name} [{UNITS[name]}]"))
        text = {"slip": "slip", "gap": "gap (uplift)"}.get(name, name)
    elif field == "contact":
        cx, force = results.contact_values("x", step), results.contact_values("force", step)
        if not len(cx):
            raise ValueError("the model has no contact (no [contact] table): no contact force to draw")
        ax.plot(cx, force, "o-", ms=3, label="contact force")
        ax.set_ylabel("contact force p [N/mm] (compression > 0)")
        text = "contact force"
    elif field in ("shear", "tension", "normal"):
        col = "shear" if field == "shear" else "normal"
        per_stud = _connector_per_stud(results)
        cx, value = results.connector_values("x", step), results.connector_values(col, step)
        value = value / 1e3 if per_stud else value
        status = results.connector_status(step)
        yielded = np.array([st[0 if col == "shear" else 1] == "yielded" for st in status], dtype=bool)
        style = "o" if per_stud else "-"
        ax.plot(cx, value, style, ms=4, label=f"connector {'shear' if col == 'shear' else 'normal'} force")
        if yielded.any():
            ax.plot(cx[yielded], value[yielded], "x", color="red", ls="none", label="yielded")
        ax.axhline(0.0, color="k", lw=0.5)
        unit = "kN per stud" if per_stud else "N/mm"
        strength = results.connector_strength()
        if strength is not None:
            du, vu = (v / 1e3 if per_stud else v for v in strength)
            if col == "shear":
                _capacity(ax, [du, -du], f"±D_u = {du:.4g} {unit} (shear strength)")
            else:
                _capacity(ax, [vu], f"V_u = {vu:.4g} {unit} (tensile strength)")
        ax.set_ylabel(f"{'shear D' if col == 'shear' else 'normal force V (tension > 0)'} [{unit}]")
        text = "connector shear" if col == "shear" else "connector normal force"
    elif field in ("N", "M"):
        scale, unit = (1e-3, "kN") if field == "N" else (1e-6, "kN·m")
        for layer, sfx in (("steel", "a"), ("concrete", "b")):
            xs_, ys_ = _by_element(results, results.point_values(f"{field}_{sfx}", step) * scale)
            ax.plot(xs_, ys_, color=_COLOURS[layer], label=f"{_LAYER_WORD[layer]} {field}_{sfx}")
        if field == "M":
            diagram = results.moment_diagram(step) if results.spec is not None else None
            if diagram is not None and diagram["method"] == "statics":
                ax.plot(
                    diagram["x"],
                    diagram["M"] * scale,
                    color="k",
                    label="composite M (statics of loads and reactions)",
                )
            else:
                xs_, ys_ = _by_element(results, results.composite_moment(step) * scale)
                ax.plot(xs_, ys_, color="k", label="composite M_a + M_b − N_b d")
            _moment_capacities(ax, results, scale, np.asarray(ax.lines[-1].get_ydata(), dtype=float))
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(f"{'axial force N' if field == 'N' else 'bending moment M'} [{unit}]")
        text = "layer axial forces" if field == "N" else "bending moments"
    elif field == "shear_force":
        diagram = results.shear_diagram(step) if results.spec is not None else None
        if diagram is None:
            raise ValueError(
                "the shear-force diagram needs the model (Results.spec) and loads and reactions in "
                "equilibrium at the step (not while a stage releases a support, nor for a resumed run)"
            )
        ax.plot(
            diagram["x"],
            diagram["V"] * 1e-3,
            color="k",
            label="shear force V (statics of loads and reactions)",
        )
        if diagram["V_a"] is not None:
            for layer, key in (("steel", "V_a"), ("concrete", "V_b")):
                ax.plot(
                    diagram["x"],
                    diagram[key] * 1e-3,
                    color=_COLOURS[layer],
                    lw=1.0,
                    label=f"{_LAYER_WORD[layer]} {key}",
                )
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel("shear force V [kN] (left of the cut, upward +)")
        text = "shear force"
    elif field in POINT_FIELDS:
        unit, scale = _POINT_UNITS.get(UNITS[field], (UNITS[field], 1.0))
        xs_, ys_ = _by_element(results, results.point_values(field, step) * scale)
        ax.plot(xs_, ys_, label=field)
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_ylabel(f"{field} [{unit}]")
        text = field
    else:
        raise KeyError(
            f"unknown distribution {field!r}: expected one of {', '.join(DISTRIBUTIONS)} or a nodal "
            "or integration-point field"
        )
    ax.set_xlabel("x [mm]")
    # the main curve: the first this call drew (the composite line of the moments)
    drawn = ax.lines[n0:]
    if drawn:
        _annotate_extremes(ax, drawn[min(2, len(drawn) - 1)] if field == "M" else drawn[0])
    _finish(ax, title.format(text))
    return fig


def _has_contact_points(results: Results, step: int) -> bool:
    """Whether ``step`` kept the contact table of a model with contact points."""
    return (
        "contact" in results.tables
        and step in results.field_steps
        and bool(len(results.contact_values("x", step)))
    )


def _annotate_extremes(ax: Axes, line: Any) -> None:
    """Marks the largest positive and the most negative value of ``line`` (either where there is
    one beyond round-off, 1e-9 of its largest magnitude) with its value and position, in the units
    of the y label."""
    x = np.asarray(line.get_xdata(), float)
    y = np.asarray(line.get_ydata(), float)
    if not np.isfinite(y).any():
        return
    unit = ax.get_ylabel().split("[")[-1].split("]")[0] if "[" in ax.get_ylabel() else ""
    tiny = 1e-9 * float(np.nanmax(np.abs(y)))  # round-off is no extreme
    for k, word, offset in ((int(np.nanargmax(y)), "max", 8), (int(np.nanargmin(y)), "min", -14)):
        if (word == "max" and y[k] > tiny) or (word == "min" and y[k] < -tiny):
            ax.plot(x[k], y[k], "o", mfc="none", color="k", ms=6, ls="none")
            ax.annotate(
                f"{word} {y[k]:.4g} {unit} at x = {x[k]:.0f} mm",
                (x[k], y[k]),
                xytext=(4, offset),
                textcoords="offset points",
                fontsize=7,
            )


def _layer_profile(results: Results, layer: str, k: int, s: int) -> dict[str, np.ndarray] | None:
    lay = results.fiber_layout(layer)
    if not len(lay["y"]):
        return None
    return {
        "y": lay["y"],
        "concrete": lay["concrete"],
        "strain": results.fiber_values(layer, "strain", s)[k],
        "stress": results.fiber_values(layer, "stress", s)[k],
    }


def section_profile(
    results: Results, x: float, step: int | str = "peak", ax: Sequence[Axes] | None = None
) -> Figure:
    """Strain and stress through the depth of both layers at the integration point nearest x.

    Two panels from the fibre states: strain [‰] and stress [MPa] (tension positive) against
    the height above the interface [mm]; the steel below, the slab above (its reinforcement
    as markers). The jump of the strain at the interface is the slip strain of partial
    interaction.

    Parameters
    ----------
    results : Results
        The analysis (fibre sections; an elastic layer is drawn from its generalised strains,
        with no stress).
    x : float
        Position [mm]; the nearest integration point is used (:meth:`Results.nearest_point`).
    step : int or {"peak", "last"}
        Converged step: an index (negative from the end), ``"last"``, or ``"peak"`` (the
        default: the step of the largest total load, :meth:`Results.peak_step`, where the run
        kept its field tables, else the last).
    ax : pair of matplotlib.axes.Axes, optional
        Where to draw the strain and the stress panels.

    Returns
    -------
    matplotlib.figure.Figure
    """
    step = _step(results, step)
    offsets = results.layer_offsets()
    s = step % results.n_steps
    k = results.nearest_point(x)
    if ax is None:
        fig = Figure(figsize=(8.0, 4.5), dpi=DPI, layout="constrained")
        axes = fig.subplots(1, 2, sharey=True)
        ax_eps, ax_sig = axes[0], axes[1]
    else:
        ax_eps, ax_sig = ax[0], ax[1]
        fig = _root(ax_eps)
    for layer, h, sfx in (("steel", -offsets[0], "a"), ("concrete", offsets[1], "b")):
        prof = _layer_profile(results, layer, k, s)
        word, colour = _LAYER_WORD[layer], _COLOURS[layer]
        if prof is None:  # elastic layer: ε(y) = ε − κ y over the depth 2|h|
            eps0 = results.point_values(f"eps_{sfx}", s)[k]
            kappa = results.point_values(f"kappa_{sfx}", s)[k]
            y = np.array([-abs(h), abs(h)])
            ax_eps.plot((eps0 - kappa * y) * 1e3, y + h, color=colour, label=f"{word} (elastic)")
            continue
        body = prof["concrete"] if layer == "concrete" else np.ones_like(prof["concrete"])
        order = np.argsort(prof["y"][body])
        z = prof["y"][body][order] + h
        ax_eps.plot(prof["strain"][body][order] * 1e3, z, ".-", ms=3, color=colour, label=word)
        ax_sig.plot(prof["stress"][body][order], z, ".-", ms=3, color=colour, label=word)
        bars = ~body
        if bars.any():
            zb = prof["y"][bars] + h
            ax_eps.plot(
                prof["strain"][bars] * 1e3, zb, "s", color=_COLOURS["rebar"], ls="none", label="reinforcement"
            )
            ax_sig.plot(
                prof["stress"][bars], zb, "s", color=_COLOURS["rebar"], ls="none", label="reinforcement"
            )
    for a in (ax_eps, ax_sig):
        a.axhline(0.0, color="k", lw=0.6)
        a.axvline(0.0, color="k", lw=0.4)
    fy = _steel_yield_stress(results)
    if fy is not None and _layer_profile(results, "steel", k, s) is not None:
        for v in (fy, -fy):
            ax_sig.axvline(
                v, color="red", ls="--", lw=0.8, label=f"±f_y = {fy:.4g} MPa (steel)" if v > 0 else None
            )
    ax_eps.set_xlabel("strain ε [‰] (tension > 0)")
    ax_sig.set_xlabel("stress σ [MPa] (tension > 0)")
    ax_eps.set_ylabel("height z above the interface [mm]")
    e, i = int(results.point_element[k]), int(results.point_index[k])
    where = f"x = {results.point_x[k]:.6g} mm (element {e}, point {i}), {_step_text(results, step)}"
    _finish(ax_eps, f"strain at {where}")
    _finish(ax_sig, "stress")
    return fig


def interaction_diagram(
    results: Results,
    step: int | str = "peak",
    du: float | None = None,
    vu: float | None = None,
    ax: Axes | None = None,
) -> Figure:
    """States of all connectors against the circular shear–tension yield surface.

    (D/D_u)² + (V/V_u)² = 1 acts while a stud is in tension (V > 0); in compression the stud
    is outside the interaction and only |D| ≤ D_u limits it (drawn dashed). Each connector is a
    point (D/D_u, V/V_u), yielded ones marked. For an uncoupled connection the independent
    limits |D| ≤ D_u, V ≤ V_u are drawn too.

    Parameters
    ----------
    results : Results
        The analysis.
    step : int or {"peak", "last"}
        Converged step: an index (negative from the end), ``"last"``, or ``"peak"`` (the
        default: the step of the largest total load, :meth:`Results.peak_step`, where the run
        kept its field tables, else the last).
    du, vu : float, optional
        Shear and tensile strengths in the units of the connector outputs (N/mm smeared, N per
        stud discrete); default :meth:`Results.connector_strength` (from the model).
    ax : matplotlib.axes.Axes, optional
        Where to draw.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        If the strengths are neither given nor known from the model.
    """
    step = _step(results, step)
    if du is None or vu is None:
        known = results.connector_strength()
        if known is None:
            raise ValueError(
                "interaction_diagram needs D_u and V_u: pass du= and vu= (connector units); the "
                "connection of these results has a law without a strength (linear)"
            )
        du = known[0] if du is None else du
        vu = known[1] if vu is None else vu
    d = results.connector_values("shear", step) / du
    v = results.connector_values("normal", step) / vu
    status = results.connector_status(step)
    yielded = np.array(["yielded" in st for st in status], dtype=bool)
    fig, ax = _figure(ax, figsize=(8.0, 4.5))
    t = np.linspace(0.0, np.pi, 181)
    ax.plot(np.cos(t), np.sin(t), color="k", label="(D/D_u)² + (V/V_u)² = 1 (stud in tension)")
    bottom = min(-0.3, float(v.min(initial=0.0)) - 0.1)
    ax.plot(
        [1.0, 1.0, np.nan, -1.0, -1.0],
        [0.0, bottom, np.nan, 0.0, bottom],
        "k--",
        lw=0.8,
        label="|D| = D_u (compression: no interaction)",
    )
    model = ((results.spec or {}).get("connection") or {}).get("model", "coupled")
    if model == "uncoupled":
        ax.plot(
            [-1.0, -1.0, 1.0, 1.0],
            [0.0, 1.0, 1.0, 0.0],
            ":",
            color="tab:purple",
            label="uncoupled limits |D| ≤ D_u, V ≤ V_u",
        )
    ax.plot(d[~yielded], v[~yielded], "o", ms=4, mfc="none", color="tab:blue", ls="none", label="elastic")
    if yielded.any():
        ax.plot(d[yielded], v[yielded], "x", ms=5, color="tab:red", ls="none", label="yielded")
    util = np.sqrt(d**2 + np.maximum(v, 0.0) ** 2)
    lim = max(1.2, float(np.abs(d).max(initial=0.0)) + 0.1)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(bottom, max(1.2, float(v.max(initial=0.0)) + 0.1))
    ax.set_aspect("equal", adjustable="box")
    ax.axhline(0.0, color="k", lw=0.4)
    ax.axvline(0.0, color="k", lw=0.4)
    ax.set_xlabel("shear D / D_u [-]")
    ax.set_ylabel("tension V / V_u [-] (> 0: stud in tension)")
    _finish(ax, f"connectors, {_step_text(results, step)}: max utilisation {util.max(initial=0.0):.3f}", True)
    return fig


def _capacity(ax: Axes, values: Sequence[float], label: str) -> None:
    """Horizontal lines at the capacities ``values`` (one legend entry)."""
    for i, v in enumerate(values):
        ax.axhline(v, color="red", ls="--", lw=0.8, label=label if i == 0 else None)


def _design(results: Results) -> dict[str, Any] | None:
    """The design checks of the model's own section (EN 1994-1-1, γ = 1), or None."""
    if results.spec is None:
        return None
    check = results.design_check()
    return check if check is not None and check["available"] else None


def _moment_capacities(ax: Axes, results: Results, scale: float, moments: np.ndarray) -> None:
    """M_pl,Rd sagging (> 0) and hogging (< 0) of the model's section (EN 1994-1-1, γ = 1),
    each where the composite ``moments`` (as plotted) reach that sign (1 % of the largest)."""
    check = _design(results)
    if check is None or not len(moments):
        return
    big = float(np.max(np.abs(moments)))
    sag = check["sagging"]["m_pl_rd"] if check.get("sagging") else None
    hog = check["hogging"]["m_pl_rd"] if check.get("hogging") else None
    if sag and float(np.max(moments)) > 0.01 * big:
        _capacity(ax, [sag * scale], f"M_pl,Rd = {sag * scale:.4g} kN·m (sagging, EN 1994, γ = 1)")
    if hog and float(np.min(moments)) < -0.01 * big:
        value = abs(hog) * scale
        ax.axhline(-value, color="red", ls=":", lw=0.8, label=f"M_pl,Rd⁻ = {value:.4g} kN·m (hogging, γ = 1)")


def _steel_yield_stress(results: Results) -> float | None:
    """f_y of the steel section as the design checks read it from the model (γ = 1: f_yd = f_y)."""
    check = _design(results)
    return float(check["sagging"]["fyd"]) if check is not None and check.get("sagging") else None


def _design_lines(ax: Axes, results: Results, to_plot: float) -> None:
    """The loads of M_pl,Rd and M_Rd on a load axis in N × ``to_plot``."""
    check = results.design_check()
    fe = check.get("fe") if check is not None and check["available"] else None
    if not fe:
        return
    for key, name, style in (("load_at_m_pl_rd", "M_pl,Rd", "--"), ("load_at_m_rd", "M_Rd (η)", ":")):
        if fe.get(key):
            ax.axhline(
                fe[key] * to_plot,
                color="0.35",
                ls=style,
                lw=1.0,
                label=f"P at {name}, EN 1994 (γ = 1) = {fe[key] / 1e3:.4g} kN",
            )


def standard_figures(results: Results, folder: str | Path) -> list[Path]:
    """Writes the standard figures as PNG files into ``folder`` (and nowhere else).

    ``load_displacement.png`` (at :meth:`Results.control_point`, with the EN 1994 resistances
    where the section can be checked), ``deformed_shape.png``,
    ``slip.png``, ``gap.png``, ``connector_shear.png``, ``connector_tension.png``,
    ``axial_forces.png``, ``moments.png`` (the last four and the figures below only from the
    field tables the run stored, the model's ``[output]``), ``shear_force.png`` (by statics,
    where the loads and reactions close), and when they apply ``contact.png``
    (with contact),
    ``section_profile.png`` (fibre sections; at the control point, last step) and
    ``interaction.png`` (connector strengths known), ``deflection_time.png`` and
    ``slip_time.png`` (at the control point and the left end, against the age of the concrete:
    results with times). Each file is written under a temporary
    name in ``folder`` and renamed, so a file is either complete or absent.

    Parameters
    ----------
    results : Results
        The analysis; nothing is written without a converged step.
    folder : str or Path
        Target folder (created if missing).

    Returns
    -------
    list of Path
        The files written, in the order above.
    """
    if results.n_steps == 0:
        return []
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    xc, _ = results.control_point()
    # the field tables the run stored (the model's [output])
    tables = set(results.tables)
    jobs: list[tuple[str, Any]] = [
        ("load_displacement", lambda: load_displacement(results, design=True)),
        ("deformed_shape", lambda: deformed_shape(results)),
        ("slip", lambda: distribution(results, "slip")),
        ("gap", lambda: distribution(results, "gap")),
    ]
    if "connectors" in tables:
        jobs.append(("connector_shear", lambda: distribution(results, "shear")))
        jobs.append(("connector_tension", lambda: distribution(results, "tension")))
    if "points" in tables:
        jobs.append(("axial_forces", lambda: distribution(results, "N")))
        jobs.append(("moments", lambda: distribution(results, "M")))
    if results.spec is not None and results.shear_diagram() is not None:
        jobs.append(("shear_force", lambda: distribution(results, "shear_force")))
    if "contact" in tables and len(results.contact_values("x")):
        jobs.append(("contact", lambda: distribution(results, "contact")))
    fibres = any(len(results.fiber_layout(layer)["y"]) for layer in ("steel", "concrete"))
    if fibres and {"fibers", "points"} <= tables:
        jobs.append(("section_profile", lambda: section_profile(results, xc)))
    if results.connector_strength() is not None and "connectors" in tables:
        jobs.append(("interaction", lambda: interaction_diagram(results)))
    if results.timed:
        jobs.append(("deflection_time", lambda: time_history(results)))
        jobs.append(("slip_time", lambda: time_history(results, "slip", x=float(results.x[0]))))
    written = []
    for name, draw in jobs:
        fig = draw()
        path = folder / f"{name}.png"
        tmp = folder / f".{name}.png.tmp"
        try:
            fig.savefig(tmp, format="png", metadata={"Software": None})
            os.replace(tmp, path)
        finally:
            tmp.unlink(missing_ok=True)
        written.append(path)
    return written
