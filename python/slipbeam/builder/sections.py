"""Sections of a layer (``layers.<layer>.section``): elastic, a rectangle with its rebars, an
I-section, the rolled catalogue (IPE, HEA/HEB/HEM, W, UB, UC: docs/sections.md) and explicit
fibres.
"""

from __future__ import annotations

import numbers
from collections.abc import Mapping, Sequence
from typing import Any, Literal, Protocol

from slipbeam.builder._checks import (
    BuilderTypeError,
    Spec,
    _int,
    _num,
    _show,
    _str,
    _Table,
    _table,
    _tables,
)


def elastic_section(*, E: float, A: float, I: float) -> Spec:  # noqa: E741
    """Elastic section ``{type = "elastic", E, A, I}``: N = EA ε, M = EI κ.

    The layer needs ``h`` (``Beam.steel(..., h=...)``).

    Parameters
    ----------
    E : float
        Young's modulus [MPa].
    A : float
        Area [mm²].
    I : float
        Second moment of area about the layer's reference axis [mm⁴].

    Examples
    --------
    >>> elastic_section(E=210e3, A=8446, I=2.313e8)
    {'type': 'elastic', 'E': 210000.0, 'A': 8446.0, 'I': 231300000.0}
    """
    t = _Table("elastic_section", call=True, kind="elastic")
    return t.need("E", E, _num).need("A", A, _num).need("I", I, _num).spec


def rebar(area: float, from_top: float, material: Mapping[str, Any]) -> Spec:
    """One rebar layer of a :func:`rectangle` ``{area, from_top, material}``.

    Parameters
    ----------
    area : float
        Total area of the layer's bars [mm²].
    from_top : float
        Depth of the bar centres below the top face [mm].
    material : dict
        The bars' material, e.g. :func:`steel_bilinear`.

    Examples
    --------
    >>> rebar(628, 25, steel_bilinear(E=200e3, fy=500))
    {'area': 628.0, 'from_top': 25.0, 'material': {'type': 'steel_bilinear', 'E': 200000.0, 'fy': 500.0}}
    """
    t = _Table("rebar", call=True).need("area", area, _num).need("from_top", from_top, _num)
    return t.need("material", material, _table).spec


def rectangle(
    width: float,
    depth: float,
    *,
    layers: int | None = None,
    material: Mapping[str, Any] | None = None,
    rebars: Sequence[Mapping[str, Any]] | None = None,
) -> Spec:
    """Rectangular fibre section ``{type = "rectangle"}``, e.g. a slab.

    The material may be given here or to :meth:`Beam.slab`; reference axis at mid-depth, so the
    layer's ``h`` defaults to ``depth / 2`` (interface at the underside).

    Parameters
    ----------
    width, depth : float
        Width and depth [mm].
    layers : int, optional
        Number of fibre layers; model-file default 20.
    material : dict, optional
        Fibre material (required in the end), e.g. :func:`concrete_ec2`.
    rebars : list of dict, optional
        Reinforcement layers (:func:`rebar`); default none.

    Examples
    --------
    >>> rectangle(800, 100)
    {'type': 'rectangle', 'width': 800.0, 'depth': 100.0}
    """
    t = _Table("rectangle", call=True, kind="rectangle")
    t.need("width", width, _num).need("depth", depth, _num).add("layers", layers, _int)
    t.add("material", material, _table)
    return t.add("rebars", rebars, _tables).spec


def deck_slab(
    width: float,
    depth: float,
    rib_depth: float,
    ribs: Literal["parallel", "transverse"],
    *,
    rib_width: float | None = None,
    rib_pitch: float | None = None,
    layers: int | None = None,
    rib_layers: int | None = None,
    material: Mapping[str, Any] | None = None,
    rebars: Sequence[Mapping[str, Any]] | None = None,
) -> Spec:
    """Slab on profiled steel decking ``{type = "deck_slab"}`` in fibres: the topping
    (depth − rib_depth) over the full width; with ribs parallel to the beam the ribs' concrete as
    width × rib_width / rib_pitch, with transverse ribs none (docs/model-file.md). Reference axis
    at mid-depth of the total depth, so ``h`` defaults to ``depth / 2`` (interface at the
    underside of the ribs).

    Examples
    --------
    >>> deck_slab(2800, 150, 80, "transverse")
    {'type': 'deck_slab', 'width': 2800.0, 'depth': 150.0, 'rib_depth': 80.0, 'ribs': 'transverse'}
    """
    t = _Table("deck_slab", call=True, kind="deck_slab")
    t.need("width", width, _num).need("depth", depth, _num).need("rib_depth", rib_depth, _num)
    t.need("ribs", ribs, _str).add("rib_width", rib_width, _num).add("rib_pitch", rib_pitch, _num)
    t.add("layers", layers, _int).add("rib_layers", rib_layers, _int).add("material", material, _table)
    return t.add("rebars", rebars, _tables).spec


def i_section(
    *,
    h: float,
    b: float,
    tw: float,
    tf: float,
    r: float | None = None,
    material: Mapping[str, Any] | None = None,
    flange_material: Mapping[str, Any] | None = None,
    web_material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
    """Doubly symmetric I-section ``{type = "i_section"}`` in fibres.

    The four root fillets are two lumped fibres, so A and I match the catalogue's tables within
    0.5 % (docs/sections.md).
    Reference axis at mid-depth: the layer's ``h`` defaults to ``h / 2``.

    Parameters
    ----------
    h, b : float
        Depth and flange width [mm].
    tw, tf : float
        Web and flange thickness [mm].
    r : float, optional
        Root radius [mm]; model-file default 0.
    material : dict, optional
        Fibre material (required in the end; may be given to :meth:`Beam.steel` instead).
    flange_material, web_material : dict, optional
        Materials of the flanges (with the root fillets) and of the web where they differ from
        ``material`` (a mill certificate with separate flange and web strengths).
    flange_layers, web_layers : int, optional
        Fibre layers per flange and in the web; model-file defaults 4 and 16.

    Examples
    --------
    >>> i_section(h=400, b=180, tw=8.6, tf=13.5, r=21)
    {'type': 'i_section', 'h': 400.0, 'b': 180.0, 'tw': 8.6, 'tf': 13.5, 'r': 21.0}
    """
    t = _Table("i_section", call=True, kind="i_section")
    t.need("h", h, _num).need("b", b, _num).need("tw", tw, _num).need("tf", tf, _num)
    t.add("r", r, _num).add("material", material, _table)
    t.add("flange_material", flange_material, _table).add("web_material", web_material, _table)
    return t.add("flange_layers", flange_layers, _int).add("web_layers", web_layers, _int).spec


def catalogue(
    name: str,
    *,
    material: Mapping[str, Any] | None = None,
    flange_material: Mapping[str, Any] | None = None,
    web_material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
    """A rolled section by name ``{type = "catalogue"}`` (docs/sections.md).

    IPE 80–600, HEA/HEB/HEM 100–1000, W shapes by metric or US name (``"W310x310x97"`` or
    ``"W12x65"``), UB and UC (``"UB457x191x67"``); spaces, case and ``×`` are ignored by the core
    (``"HEB 300"``). Their properties: :mod:`slipbeam.sections`. See also :func:`IPE`,
    :func:`HEA`, :func:`HEB`, :func:`HEM`.

    Parameters
    ----------
    name : str
        Catalogue name, e.g. ``"IPE400"``.
    material : dict, optional
        Fibre material (required in the end; may be given to :meth:`Beam.steel` instead).
    flange_material, web_material : dict, optional
        Materials of the flanges (with the root fillets) and of the web where they differ from
        ``material`` (a mill certificate with separate flange and web strengths).
    flange_layers, web_layers : int, optional
        Fibre layers per flange and in the web; model-file defaults 4 and 16.

    Examples
    --------
    >>> catalogue("HEB 300")
    {'type': 'catalogue', 'name': 'HEB 300'}
    """
    t = _Table("catalogue", call=True, kind="catalogue").need("name", name, _str)
    t.add("material", material, _table)
    t.add("flange_material", flange_material, _table).add("web_material", web_material, _table)
    return t.add("flange_layers", flange_layers, _int).add("web_layers", web_layers, _int).spec


class _Series(Protocol):
    """The signature of :func:`IPE`, :func:`HEA`, :func:`HEB` and :func:`HEM`."""

    def __call__(
        self,
        size: int,
        *,
        material: Mapping[str, Any] | None = None,
        flange_layers: int | None = None,
        web_layers: int | None = None,
    ) -> Spec: ...


def _series(series: str, doc: str) -> _Series:
    """The helper of one catalogue series, named ``series``: ``IPE(400)`` is ``catalogue("IPE400")``."""

    def profile(
        size: int,
        *,
        material: Mapping[str, Any] | None = None,
        flange_layers: int | None = None,
        web_layers: int | None = None,
    ) -> Spec:
        if isinstance(size, bool) or not isinstance(size, numbers.Integral | str):
            raise BuilderTypeError(
                f"{series}(size=...)", f"must be a whole number such as 400, got {_show(size)}"
            )
        return catalogue(
            f"{series}{size}", material=material, flange_layers=flange_layers, web_layers=web_layers
        )

    profile.__name__ = profile.__qualname__ = series
    profile.__doc__ = doc
    return profile


IPE = _series(
    "IPE",
    """IPE section from the catalogue: ``IPE(400)`` is ``catalogue("IPE400")`` (IPE 80–600).

    Parameters
    ----------
    size : int
        Nominal depth [mm].
    material, flange_layers, web_layers
        As for :func:`catalogue`.

    Examples
    --------
    >>> IPE(400)
    {'type': 'catalogue', 'name': 'IPE400'}
    """,
)

#: The docstring of HEA, HEB and HEM: the same but for the series.
_HE_DOC = """{0} section from the catalogue: ``{0}(300)`` is ``catalogue("{0}300")`` ({0} 100–1000).

    Examples
    --------
    >>> {0}(300)["name"]
    '{0}300'
    """
HEA = _series("HEA", _HE_DOC.format("HEA"))
HEB = _series("HEB", _HE_DOC.format("HEB"))
HEM = _series("HEM", _HE_DOC.format("HEM"))


def fibre(y: float, area: float, material: Mapping[str, Any]) -> Spec:
    """One fibre ``{y, area, material}`` of a :func:`fibres` section.

    Parameters
    ----------
    y : float
        Position above the layer's reference axis [mm].
    area : float
        Area [mm²].
    material : dict
        The fibre's material.

    Examples
    --------
    >>> fibre(-190.0, 2430.0, elastic(210e3))
    {'y': -190.0, 'area': 2430.0, 'material': {'type': 'elastic', 'E': 210000.0}}
    """
    t = _Table("fibre", call=True).need("y", y, _num).need("area", area, _num)
    return t.need("material", material, _table).spec


def fibres(fibres: Sequence[Mapping[str, Any]]) -> Spec:
    """Any section as explicit fibres ``{type = "fibres", fibres}``; the layer needs ``h``.

    Parameters
    ----------
    fibres : list of dict
        The fibres (:func:`fibre`).

    Examples
    --------
    >>> s = fibres([fibre(-190, 2430, elastic(210e3)), fibre(190, 2430, elastic(210e3))])
    >>> len(s["fibres"])
    2
    """
    return _Table("fibres", call=True, kind="fibres").need("fibres", fibres, _tables).spec
