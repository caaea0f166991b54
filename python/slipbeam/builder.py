"""A Python builder for slipbeam models: the model file written as calls.

Every helper is named after a ``type`` of the model file (``docs/model-file.md``) and takes the
keys of that table as keywords, so the model-file reference is also the reference of this module.
Helpers return plain dicts (the tables of the model file); a :class:`Beam` collects them and
:meth:`Beam.build` gives the same :class:`slipbeam.Model` as the equivalent TOML file.

The builder never invents a default: an argument left at ``None`` is left out of the model, and
the core applies its documented default (quoted in each docstring). Values are checked by the
core, whose :class:`slipbeam.ModelError` names the field (``layers.steel.section.E: must be a
finite number > 0 [MPa], got -1``); the builder only checks the *types* of its arguments, at the
call, and raises :class:`BuilderTypeError` (a ``TypeError`` and a ``ModelError``) naming the field.
Numbers may be numpy scalars and lists may be numpy arrays; they are stored as Python floats and
lists. Units: N, mm, MPa.

Examples
--------
Newmark's (1951) elastic beam (``examples/newmark.toml``; closed form 4.129711 mm at mid-span):

>>> from slipbeam.builder import Beam, elastic_section, linear
>>> beam = Beam.simply_supported(5000.0)
>>> beam.steel(elastic_section(E=210e3, A=8446.0, I=2.313e8), h=200.0)
>>> beam.slab(elastic_section(E=30e3, A=80e3, I=6.6666667e7), h=50.0)
>>> beam.connect(shear=linear(100.0), uplift=linear(1e6))
>>> beam.point_load(2500.0, fy=-100e3)
>>> beam.mesh(elements_per_span=16)
>>> results = beam.run()
>>> round(results.deflection(2500.0), 4)
4.1297
"""

from __future__ import annotations

import copy
import numbers
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Literal, TypeAlias

from slipbeam._core import ModelError
from slipbeam.model import Model
from slipbeam.results import Results

__all__ = [
    "HEA",
    "HEB",
    "HEM",
    "IPE",
    "Beam",
    "BuilderTypeError",
    "catalogue",
    "concrete_ec2",
    "elastic",
    "elastic_plastic",
    "elastic_section",
    "fibre",
    "fibres",
    "hardening",
    "i_section",
    "isotropic_hardening",
    "linear",
    "multilinear",
    "ollgaard",
    "rebar",
    "rectangle",
    "steel_bilinear",
    "steel_trilinear",
    "stud_rows",
    "tension_plastic",
]

#: A table of the model file (a material, section, law, stud layout ...), as a dict.
Spec: TypeAlias = dict[str, Any]
#: Layer names (``layer`` of loads and of the controlled DOF).
LayerName: TypeAlias = Literal["steel", "concrete"]
#: Layer of a support: a layer, its alias (``a`` = steel, ``b`` / ``slab`` = concrete), or both.
SupportLayer: TypeAlias = Literal["steel", "concrete", "both", "a", "b", "slab"]
#: Degrees of freedom of a node of one layer.
Dof: TypeAlias = Literal["u", "v", "theta"]
#: Kinematics of the whole model.
Kinematics: TypeAlias = Literal["auto", "linear", "corotational"]

#: Order of the top-level tables of the model file (that of :meth:`Beam.to_dict` and of
#: docs/reference.md).
TABLE_ORDER = (
    "title",
    "kinematics",
    "beam",
    "layers",
    "connection",
    "contact",
    "supports",
    "loads",
    "mesh",
    "element",
    "analysis",
)


class BuilderTypeError(ModelError, TypeError):
    """A builder argument has the wrong type.

    It is both a :class:`TypeError` and a :class:`slipbeam.ModelError`, so code that handles
    invalid models catches it too; ``issues`` holds one ``(where, message)`` pair, where ``where``
    is the model-file path (``supports[1].x``) or the helper's argument (``steel_bilinear(fy=...)``).

    Examples
    --------
    >>> from slipbeam.builder import Beam
    >>> Beam(spans=["5000"])
    Traceback (most recent call last):
    ...
    slipbeam.builder.BuilderTypeError: beam.spans[0]: must be a number, got '5000' (str)
    """

    def __init__(self, where: str, message: str) -> None:
        super().__init__(f"{where}: {message}")
        self.issues = [(where, message)]

    def __reduce__(self) -> tuple[type[BuilderTypeError], tuple[str, str]]:
        return type(self), self.issues[0]  # picklable (e.g. raised in a worker process)


# --- conversion and type checks of arguments ---------------------------------------------------


def _show(value: object) -> str:
    return f"{value!r} ({type(value).__name__})"


def _num(value: Any, where: str) -> float:
    """A real number as a Python float (numpy scalars accepted; bool and str are not numbers)."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return float(value)
    raise BuilderTypeError(where, f"must be a number, got {_show(value)}")


def _int(value: Any, where: str) -> int:
    """A whole number as a Python int (numpy integers accepted; not floats, not bool)."""
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        return int(value)
    raise BuilderTypeError(where, f"must be a whole number, got {_show(value)}")


def _bool(value: Any, where: str) -> bool:
    """True or False (numpy booleans accepted; not 0/1, not text)."""
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        return bool(value)
    raise BuilderTypeError(where, f"must be True or False, got {_show(value)}")


def _str(value: Any, where: str) -> str:
    if isinstance(value, str):
        return value
    raise BuilderTypeError(where, f"must be a string, got {_show(value)}")


def _list(values: Any, where: str, what: str) -> list[Any]:
    """A list, tuple or numpy array as a list (a string or a scalar is refused)."""
    if hasattr(values, "tolist") and not isinstance(values, list | tuple):
        values = values.tolist()
    if isinstance(values, list | tuple):
        return list(values)
    raise BuilderTypeError(where, f"must be a list of {what}, got {_show(values)}")


def _nums(values: Any, where: str) -> list[float]:
    return [_num(v, f"{where}[{i}]") for i, v in enumerate(_list(values, where, "numbers"))]


def _strs(values: Any, where: str) -> list[str]:
    return [_str(v, f"{where}[{i}]") for i, v in enumerate(_list(values, where, "strings"))]


def _points(values: Any, where: str) -> list[list[float]]:
    rows = _list(values, where, "[x, y] pairs")
    return [_nums(p, f"{where}[{i}]") for i, p in enumerate(rows)]


def _plain(obj: Any, where: str) -> Any:
    """A deep copy of nested dicts/lists made of JSON values (numpy values become Python values)."""
    if obj is None or isinstance(obj, bool | str):
        return obj
    if isinstance(obj, numbers.Integral):
        return int(obj)
    if isinstance(obj, numbers.Real):
        return float(obj)
    if isinstance(obj, Mapping):
        out: Spec = {}
        for k, v in obj.items():
            if not isinstance(k, str):
                raise BuilderTypeError(where or "(root)", f"keys must be strings, got {_show(k)}")
            out[k] = _plain(v, f"{where}.{k}" if where else k)
        return out
    if hasattr(obj, "tolist") or isinstance(obj, list | tuple):
        items = obj.tolist() if hasattr(obj, "tolist") else obj
        if not isinstance(items, list | tuple):
            return _plain(items, where)
        return [_plain(v, f"{where}[{i}]") for i, v in enumerate(items)]
    raise BuilderTypeError(where or "(root)", f"cannot be written to a model file: {_show(obj)}")


def _table(value: Any, where: str, hint: str = "") -> Spec:
    """A model-file table given as a mapping (e.g. the result of a helper), copied."""
    if isinstance(value, Mapping):
        out: Spec = _plain(value, where)
        return out
    message = f"must be a table (a dict), got {_show(value)}"
    raise BuilderTypeError(where, f"{message}; {hint}" if hint else message)


_Conv: TypeAlias = Callable[[Any, str], Any]


class _Table:
    """Collects the keys given for one table, converted and type-checked; ``None`` = left out."""

    def __init__(self, where: str, *, call: bool = False, kind: str | None = None) -> None:
        self._where = where
        self._call = call
        self.spec: Spec = {} if kind is None else {"type": kind}

    def at(self, key: str) -> str:
        """Where a key is: ``helper(key=...)`` for a helper, ``path.key`` for a :class:`Beam` table."""
        if self._call:
            return f"{self._where}({key}=...)"
        return f"{self._where}.{key}" if self._where else key

    def need(self, key: str, value: Any, conv: _Conv) -> _Table:
        """A required key (``None`` is a type error)."""
        self.spec[key] = conv(value, self.at(key))
        return self

    def add(self, key: str, value: Any, conv: _Conv) -> _Table:
        """An optional key, left out when ``None`` (the core's default applies)."""
        if value is not None:
            self.spec[key] = conv(value, self.at(key))
        return self


# --- materials ---------------------------------------------------------------------------------


def elastic(E: float) -> Spec:
    """Linear elastic fibre material ``{type = "elastic", E}``.

    Parameters
    ----------
    E : float
        Young's modulus [MPa].

    Examples
    --------
    >>> elastic(E=210e3)
    {'type': 'elastic', 'E': 210000.0}
    """
    return _Table("elastic", call=True, kind="elastic").need("E", E, _num).spec


def steel_bilinear(*, E: float, fy: float, Eh: float | None = None) -> Spec:
    """Elastic–plastic steel with linear kinematic hardening ``{type = "steel_bilinear"}``.

    For structural steel and reinforcement.

    Parameters
    ----------
    E : float
        Young's modulus [MPa].
    fy : float
        Yield stress [MPa].
    Eh : float, optional
        Post-yield slope [MPa]; model-file default 0 (perfectly plastic).

    Examples
    --------
    >>> steel_bilinear(E=210e3, fy=240, Eh=1050)
    {'type': 'steel_bilinear', 'E': 210000.0, 'fy': 240.0, 'Eh': 1050.0}
    """
    t = _Table("steel_bilinear", call=True, kind="steel_bilinear")
    return t.need("E", E, _num).need("fy", fy, _num).add("Eh", Eh, _num).spec


def steel_trilinear(*, E: float, fy: float, eps_sh: float, Esh: float, fu: float) -> Spec:
    """Steel with a yield plateau and strain hardening ``{type = "steel_trilinear"}``.

    Yield plateau to ``eps_sh``, hardening ``Esh`` up to ``fu``, constant beyond; isotropic
    hardening, symmetric.

    Parameters
    ----------
    E : float
        Young's modulus [MPa].
    fy : float
        Yield stress [MPa].
    eps_sh : float
        Strain at the end of the yield plateau [-].
    Esh : float
        Hardening slope [MPa].
    fu : float
        Ultimate stress [MPa].

    Examples
    --------
    >>> steel_trilinear(E=200e3, fy=355, eps_sh=0.015, Esh=4000, fu=510)["eps_sh"]
    0.015
    """
    t = _Table("steel_trilinear", call=True, kind="steel_trilinear")
    t.need("E", E, _num).need("fy", fy, _num).need("eps_sh", eps_sh, _num)
    return t.need("Esh", Esh, _num).need("fu", fu, _num).spec


def concrete_ec2(
    fcm: float,
    *,
    Ecm: float | None = None,
    fct: float | None = None,
    eps_c1: float | None = None,
    eps_cu1: float | None = None,
    tension: Literal["softening", "none"] | None = None,
    softening_factor: float | None = None,
    residual: float | None = None,
) -> Spec:
    """EN 1992-1-1 §3.1.5 concrete ``{type = "concrete_ec2"}`` from its mean strength.

    Parameters left out follow from ``fcm`` in the core (EC2 Table 3.1).

    Parameters
    ----------
    fcm : float
        Mean cylinder compressive strength [MPa] (positive).
    Ecm : float, optional
        Secant modulus [MPa]; default from ``fcm`` (EC2 Table 3.1).
    fct : float, optional
        Tensile strength [MPa]; default f_ctm from ``fcm``.
    eps_c1, eps_cu1 : float, optional
        Strain at the peak stress and ultimate strain [-]; defaults from ``fcm``.
    tension : {"softening", "none"}, optional
        Tension branch; model-file default ``"softening"``.
    softening_factor : float, optional
        Tension softening to ``softening_factor`` × the cracking strain; default 10.
    residual : float, optional
        Residual compressive stress beyond ε_cu1, as a fraction of f_cm; model-file default
        0.2 (``docs/formulation.md``).

    Examples
    --------
    >>> concrete_ec2(35)
    {'type': 'concrete_ec2', 'fcm': 35.0}
    >>> concrete_ec2(35, Ecm=32000, fct=2.7)
    {'type': 'concrete_ec2', 'fcm': 35.0, 'Ecm': 32000.0, 'fct': 2.7}
    """
    t = _Table("concrete_ec2", call=True, kind="concrete_ec2").need("fcm", fcm, _num)
    t.add("Ecm", Ecm, _num).add("fct", fct, _num).add("eps_c1", eps_c1, _num)
    t.add("eps_cu1", eps_cu1, _num).add("tension", tension, _str)
    return t.add("softening_factor", softening_factor, _num).add("residual", residual, _num).spec


def multilinear(points: Sequence[Sequence[float]]) -> Spec:
    """Multilinear law ``{type = "multilinear", points}``: a fibre material or a shear law.

    As a material the points are ``[strain, stress]`` (first point = elastic limit; symmetric,
    isotropic hardening, constant beyond the last point); as a shear law (``connection.shear``)
    they are ``[slip, force]``, a push-out curve.

    Parameters
    ----------
    points : sequence of [float, float]
        The backbone, from the first point outwards.

    Examples
    --------
    >>> multilinear([[0.5, 80e3], [6.0, 110e3]])
    {'type': 'multilinear', 'points': [[0.5, 80000.0], [6.0, 110000.0]]}
    """
    return _Table("multilinear", call=True, kind="multilinear").need("points", points, _points).spec


# --- sections ----------------------------------------------------------------------------------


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


def _tables(values: Any, where: str) -> list[Spec]:
    return [_table(v, f"{where}[{i}]") for i, v in enumerate(_list(values, where, "tables"))]


def i_section(
    *,
    h: float,
    b: float,
    tw: float,
    tf: float,
    r: float | None = None,
    material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
    """Doubly symmetric I-section ``{type = "i_section"}`` in fibres.

    The four root fillets are two lumped fibres, so A and I match the catalogue within 0.1 %.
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
    return t.add("flange_layers", flange_layers, _int).add("web_layers", web_layers, _int).spec


def catalogue(
    name: str,
    *,
    material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
    """A European rolled section by name ``{type = "catalogue"}`` (EN 10365 dimensions).

    IPE 80–600 and HEA/HEB/HEM 100–600; case and spaces are ignored by the core (``"HEB 300"``).
    See also :func:`IPE`, :func:`HEA`, :func:`HEB`, :func:`HEM`.

    Parameters
    ----------
    name : str
        Catalogue name, e.g. ``"IPE400"``.
    material : dict, optional
        Fibre material (required in the end; may be given to :meth:`Beam.steel` instead).
    flange_layers, web_layers : int, optional
        Fibre layers per flange and in the web; model-file defaults 4 and 16.

    Examples
    --------
    >>> catalogue("HEB 300")
    {'type': 'catalogue', 'name': 'HEB 300'}
    """
    t = _Table("catalogue", call=True, kind="catalogue").need("name", name, _str)
    t.add("material", material, _table)
    return t.add("flange_layers", flange_layers, _int).add("web_layers", web_layers, _int).spec


def _profile(series: str, size: Any, **kw: Any) -> Spec:
    if isinstance(size, bool) or not isinstance(size, numbers.Integral | str):
        raise BuilderTypeError(
            f"{series}(size=...)", f"must be a whole number such as 400, got {_show(size)}"
        )
    return catalogue(f"{series}{size}", **kw)


def IPE(
    size: int,
    *,
    material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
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
    """
    return _profile("IPE", size, material=material, flange_layers=flange_layers, web_layers=web_layers)


def HEA(
    size: int,
    *,
    material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
    """HEA section from the catalogue: ``HEA(300)`` is ``catalogue("HEA300")`` (HEA 100–600).

    Examples
    --------
    >>> HEA(300)["name"]
    'HEA300'
    """
    return _profile("HEA", size, material=material, flange_layers=flange_layers, web_layers=web_layers)


def HEB(
    size: int,
    *,
    material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
    """HEB section from the catalogue: ``HEB(300)`` is ``catalogue("HEB300")`` (HEB 100–600).

    Examples
    --------
    >>> HEB(300)["name"]
    'HEB300'
    """
    return _profile("HEB", size, material=material, flange_layers=flange_layers, web_layers=web_layers)


def HEM(
    size: int,
    *,
    material: Mapping[str, Any] | None = None,
    flange_layers: int | None = None,
    web_layers: int | None = None,
) -> Spec:
    """HEM section from the catalogue: ``HEM(300)`` is ``catalogue("HEM300")`` (HEM 100–600).

    Examples
    --------
    >>> HEM(300)["name"]
    'HEM300'
    """
    return _profile("HEM", size, material=material, flange_layers=flange_layers, web_layers=web_layers)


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


# --- connection laws ---------------------------------------------------------------------------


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
    if s.spec:
        t.spec["stud"] = s.spec
    return t.spec


# --- the beam ----------------------------------------------------------------------------------

_SECTION_HINT = "use a helper such as IPE(400), rectangle(800, 100) or elastic_section(E=..., A=..., I=...)"
_LAW_HINT = "use a helper such as linear(k), elastic_plastic(k, du=...) or tension_plastic(k, vu=...)"


class Beam:
    """A composite beam, built call by call into a model-file spec.

    Each call fills one table of the model file; tables given again replace the earlier ones,
    supports and loads accumulate. Only what is given goes into the spec.

    Parameters
    ----------
    spans : float or sequence of float
        Span lengths [mm] laid end to end from x = 0 (``beam.spans``); several make a
        continuous beam. Supports are not implied (see :meth:`simply_supported`,
        :meth:`continuous`).
    title : str, optional
        Free text copied to the outputs; model-file default empty.
    kinematics : {"auto", "linear", "corotational"}, optional
        Model-file default ``"auto"``: co-rotational unless every law is linear elastic.

    Examples
    --------
    >>> beam = Beam([5000.0, 5000.0], title="two spans")
    >>> beam.roller(0.0)
    >>> beam.pin(5000.0)
    >>> beam.roller(10000.0)
    >>> beam.to_dict()["supports"][1]
    {'x': 5000.0, 'type': 'pin'}
    >>> beam
    Beam(spans=[5000.0, 5000.0], supports=3, loads=0)
    """

    def __init__(
        self,
        spans: float | Sequence[float],
        *,
        title: str | None = None,
        kinematics: Kinematics | None = None,
    ) -> None:
        one = isinstance(spans, numbers.Real) and not isinstance(spans, bool)
        self._spec: Spec = {}
        t = _Table("").add("title", title, _str).add("kinematics", kinematics, _str)
        self._spec.update(t.spec)
        self._spec["beam"] = {"spans": _nums([spans] if one else spans, "beam.spans")}

    @classmethod
    def simply_supported(
        cls,
        span: float,
        *,
        title: str | None = None,
        kinematics: Kinematics | None = None,
    ) -> Beam:
        """A single span with a pin at x = 0 and a roller at x = ``span`` (steel layer).

        Examples
        --------
        >>> Beam.simply_supported(5000.0).to_dict()["supports"]
        [{'x': 0.0, 'type': 'pin'}, {'x': 5000.0, 'type': 'roller'}]
        """
        return cls.continuous([_num(span, "beam.spans[0]")], title=title, kinematics=kinematics)

    @classmethod
    def continuous(
        cls,
        spans: Sequence[float],
        *,
        pinned: int = 0,
        title: str | None = None,
        kinematics: Kinematics | None = None,
    ) -> Beam:
        """Spans end to end on a support at every span end: one pin, the others rollers.

        Parameters
        ----------
        spans : sequence of float
            Span lengths [mm].
        pinned : int
            Index of the pinned support (0 = left end, the default; -1 = right end); the pin
            holds the beam horizontally.
        title, kinematics
            As for :class:`Beam`.

        Examples
        --------
        >>> beam = Beam.continuous([5000.0, 5000.0], pinned=1)
        >>> [(s["x"], s["type"]) for s in beam.to_dict()["supports"]]
        [(0.0, 'roller'), (5000.0, 'pin'), (10000.0, 'roller')]
        """
        beam = cls(spans, title=title, kinematics=kinematics)
        lengths = beam.spans
        xs = [0.0]
        for length in lengths:
            xs.append(xs[-1] + length)
        k = _int(pinned, "Beam.continuous(pinned=...)")
        if not -len(xs) <= k < len(xs):
            raise IndexError(f"Beam.continuous(pinned=...): support index 0–{len(xs) - 1}, got {k}")
        k %= len(xs)
        for i, x in enumerate(xs):
            beam.support(x, type="pin" if i == k else "roller")
        return beam

    def __repr__(self) -> str:
        n_s, n_l = len(self._spec.get("supports", [])), len(self._spec.get("loads", []))
        return f"Beam(spans={self.spans}, supports={n_s}, loads={n_l})"

    @property
    def spans(self) -> list[float]:
        """The span lengths [mm] (a copy)."""
        spans: list[float] = list(self._spec["beam"]["spans"])
        return spans

    # --- layers and connection -------------------------------------------------------------------

    def _layer(
        self,
        name: str,
        section: Mapping[str, Any],
        material: Mapping[str, Any] | None,
        rebars: Sequence[Mapping[str, Any]] | None,
        h: float | None,
    ) -> None:
        where = f"layers.{name}"
        sec = _table(section, f"{where}.section", _SECTION_HINT)
        for key, value in (("material", material), ("rebars", rebars)):
            if value is None:
                continue
            if key in sec:
                raise BuilderTypeError(
                    f"{where}.section.{key}", "given twice: in the section and as an argument"
                )
            sec[key] = (_table if key == "material" else _tables)(value, f"{where}.section.{key}")
        layer = _Table(where).add("h", h, _num).spec
        layer["section"] = sec
        self._spec.setdefault("layers", {})[name] = layer

    def steel(
        self,
        section: Mapping[str, Any],
        material: Mapping[str, Any] | None = None,
        *,
        h: float | None = None,
    ) -> None:
        """The steel layer (layer a, bottom): ``layers.steel``.

        Parameters
        ----------
        section : dict
            The section: :func:`IPE` (HEA, HEB, HEM), :func:`catalogue`, :func:`i_section`,
            :func:`rectangle`, :func:`elastic_section` or :func:`fibres`.
        material : dict, optional
            The fibre material of the section (``section.material``), if not given in it.
        h : float, optional
            Distance from the layer's reference axis to the interface [mm]; required for
            ``elastic_section`` and ``fibres``, default for the other sections half the depth
            (interface at the top of the steel).

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.steel(IPE(400), steel_bilinear(E=210e3, fy=355))
        >>> beam.to_dict()["layers"]["steel"]["section"]["material"]["fy"]
        355.0
        """
        self._layer("steel", section, material, None, h)

    def slab(
        self,
        section: Mapping[str, Any],
        material: Mapping[str, Any] | None = None,
        *,
        rebars: Sequence[Mapping[str, Any]] | None = None,
        h: float | None = None,
    ) -> None:
        """The concrete layer (layer b, top): ``layers.concrete``.

        Parameters
        ----------
        section : dict
            The section, usually :func:`rectangle` or :func:`elastic_section`.
        material : dict, optional
            The fibre material (``section.material``), e.g. :func:`concrete_ec2`, if not given
            in the section.
        rebars : list of dict, optional
            Reinforcement of a rectangle (``section.rebars``, :func:`rebar`), if not given in
            the section.
        h : float, optional
            Distance from the interface to the slab's reference axis [mm]; required for
            ``elastic_section`` and ``fibres``, default for a rectangle half its depth.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> bar = steel_bilinear(E=200e3, fy=500)
        >>> beam.slab(rectangle(800, 100), concrete_ec2(35), rebars=[rebar(628, 25, bar)])
        >>> sorted(beam.to_dict()["layers"]["concrete"]["section"])
        ['depth', 'material', 'rebars', 'type', 'width']
        """
        self._layer("concrete", section, material, rebars, h)

    def connect(
        self,
        shear: Mapping[str, Any],
        uplift: Mapping[str, Any],
        *,
        studs: Mapping[str, Any] | None = None,
        model: Literal["uncoupled", "coupled"] | None = None,
        hardening: Mapping[str, Any] | None = None,
    ) -> None:
        """The shear connection between the layers: ``connection``.

        Parameters
        ----------
        shear : dict
            Slip law (force against slip): :func:`linear`, :func:`elastic_plastic`,
            :func:`hardening`, :func:`ollgaard` or :func:`multilinear`.
        uplift : dict
            Normal law (force against gap): :func:`linear` (bilateral) or
            :func:`tension_plastic`.
        studs : dict, optional
            Stud layout (:func:`stud_rows`); with it the laws are per stud, without it per unit
            length of interface.
        model : {"uncoupled", "coupled"}, optional
            Model-file default ``"uncoupled"``; ``"coupled"``: circular shear–tension
            interaction (needs ``elastic_plastic`` and ``tension_plastic``).
        hardening : dict, optional
            Isotropic hardening of the coupled model (:func:`isotropic_hardening`); default none.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.connect(shear=elastic_plastic(100e3), uplift=tension_plastic(50e3),
        ...              studs=stud_rows(400, first=200, d=19, h=100, fu=450))
        >>> beam.to_dict()["connection"]["studs"]["stud"]
        {'d': 19.0, 'h': 100.0, 'fu': 450.0}
        """
        t = _Table("connection")
        t.need("shear", shear, lambda v, w: _table(v, w, _LAW_HINT))
        t.need("uplift", uplift, lambda v, w: _table(v, w, _LAW_HINT))
        t.add("studs", studs, lambda v, w: _table(v, w, "use stud_rows(spacing, ...)"))
        t.add("model", model, _str).add("hardening", hardening, _table)
        self._spec["connection"] = t.spec

    def contact(
        self,
        *,
        method: Literal["augmented_lagrangian", "penalty"] | None = None,
        penalty: float | None = None,
        tolerance: float | None = None,
        max_updates: int | None = None,
        points: Literal["nodes", "integration_points"] | None = None,
    ) -> None:
        """Non-penetration of the layers: ``contact`` (none unless this is called).

        With contact the uplift law acts only in separation. Without it the uplift spring also
        resists penetration (bilateral).

        Parameters
        ----------
        method : {"augmented_lagrangian", "penalty"}, optional
            Model-file default ``"augmented_lagrangian"`` (Uzawa updates).
        penalty : float, optional
            Penalty [N/mm²]; default 100 × the uplift stiffness per unit length, at least 1e4.
        tolerance : float, optional
            Largest penetration accepted [mm]; model-file default 1e-3.
        max_updates : int, optional
            Uzawa updates per increment before it is cut; model-file default 25.
        points : {"nodes", "integration_points"}, optional
            Where g ≥ 0 is enforced; model-file default ``"nodes"``.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.contact()
        >>> beam.to_dict()["contact"]
        {}
        """
        t = _Table("contact").add("method", method, _str).add("penalty", penalty, _num)
        t.add("tolerance", tolerance, _num).add("max_updates", max_updates, _int)
        self._spec["contact"] = t.add("points", points, _str).spec

    # --- supports and loads ----------------------------------------------------------------------

    def support(
        self,
        x: float,
        *,
        layer: SupportLayer | None = None,
        type: Literal["pin", "roller", "fixed"] | None = None,
        restrain: Sequence[Dof] | None = None,
    ) -> None:
        """A support at ``x``: one entry of ``supports``.

        Parameters
        ----------
        x : float
            Position [mm], on the beam.
        layer : {"steel", "concrete", "both"}, optional
            Supported layer (aliases ``a``, ``b``, ``slab``); model-file default ``"steel"``.
        type : {"pin", "roller", "fixed"}, optional
            Preset: pin restrains u and v, roller v, fixed u, v and θ.
        restrain : list of {"u", "v", "theta"}, optional
            Explicit restrained DOFs; give either ``type`` or ``restrain``.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.support(0.0, layer="both", restrain=["u", "v"])
        >>> beam.to_dict()["supports"]
        [{'x': 0.0, 'layer': 'both', 'restrain': ['u', 'v']}]
        """
        supports = self._spec.setdefault("supports", [])
        t = _Table(f"supports[{len(supports)}]").need("x", x, _num).add("layer", layer, _str)
        supports.append(t.add("type", type, _str).add("restrain", restrain, _strs).spec)

    def pin(self, x: float, *, layer: SupportLayer | None = None) -> None:
        """A pinned support (u and v restrained) at ``x``; ``layer`` as in :meth:`support`."""
        self.support(x, layer=layer, type="pin")

    def roller(self, x: float, *, layer: SupportLayer | None = None) -> None:
        """A roller (v restrained) at ``x``; ``layer`` as in :meth:`support`."""
        self.support(x, layer=layer, type="roller")

    def fixed(self, x: float, *, layer: SupportLayer | None = None) -> None:
        """A fixed support (u, v and θ restrained) at ``x``; ``layer`` as in :meth:`support`."""
        self.support(x, layer=layer, type="fixed")

    def point_load(
        self,
        x: float,
        *,
        fx: float | None = None,
        fy: float | None = None,
        m: float | None = None,
        layer: LayerName | None = None,
        constant: bool | None = None,
    ) -> None:
        """A point load (reference load × load factor, or a constant dead load): ``loads`` entry
        of type ``point``.

        Parameters
        ----------
        x : float
            Position [mm].
        fx, fy : float, optional
            Forces along x and y (up) [N]; model-file default 0. Gravity is ``fy < 0``.
        m : float, optional
            Moment, counter-clockwise [N·mm]; model-file default 0.
        layer : {"steel", "concrete"}, optional
            Loaded layer; model-file default ``"concrete"``.
        constant : bool, optional
            True for a dead load: applied in full before the analysis and held while the load
            factor multiplies the other loads; model-file default False.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.point_load(2500.0, fy=-1.0)
        >>> beam.to_dict()["loads"]
        [{'type': 'point', 'x': 2500.0, 'fy': -1.0}]
        """
        loads = self._spec.setdefault("loads", [])
        t = _Table(f"loads[{len(loads)}]", kind="point").need("x", x, _num).add("layer", layer, _str)
        t.add("fx", fx, _num).add("fy", fy, _num).add("m", m, _num).add("constant", constant, _bool)
        loads.append(t.spec)

    def uniform_load(
        self,
        qy: float,
        *,
        from_: float | None = None,
        to: float | None = None,
        layer: LayerName | None = None,
        constant: bool | None = None,
    ) -> None:
        """A uniform transverse load [N/mm] over [``from_``, ``to``]: ``loads`` entry of type
        ``uniform`` (consistent nodal loads).

        Parameters
        ----------
        qy : float
            Load per unit length, up positive [N/mm].
        from_ : float, optional
            Start [mm] (the model file's ``from``); model-file default 0.
        to : float, optional
            End [mm]; default the end of the beam.
        layer : {"steel", "concrete"}, optional
            Loaded layer; model-file default ``"concrete"``.
        constant : bool, optional
            True for a dead load (self-weight): applied before the analysis and held, as for
            :meth:`point_load`; model-file default False.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.uniform_load(-20.0, from_=1000.0)
        >>> beam.to_dict()["loads"]
        [{'type': 'uniform', 'qy': -20.0, 'from': 1000.0}]
        """
        loads = self._spec.setdefault("loads", [])
        t = _Table(f"loads[{len(loads)}]", kind="uniform").need("qy", qy, _num)
        t.add("from", from_, _num).add("to", to, _num).add("layer", layer, _str)
        loads.append(t.add("constant", constant, _bool).spec)

    # --- discretisation ---------------------------------------------------------------------------

    def mesh(self, elements_per_span: int | None = None, *, element_length: float | None = None) -> None:
        """How the beam is divided into elements: ``mesh`` (give one of the two).

        Parameters
        ----------
        elements_per_span : int, optional
            Elements per span (model-file default 16), shared among the pieces between nodes.
        element_length : float, optional
            Target element length [mm].

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.mesh(elements_per_span=12)
        >>> beam.to_dict()["mesh"]
        {'elements_per_span': 12}
        """
        t = _Table("mesh").add("elements_per_span", elements_per_span, _int)
        self._spec["mesh"] = t.add("element_length", element_length, _num).spec

    def element(
        self,
        axial: Literal["linear", "quadratic"] | None = None,
        *,
        rule: Literal["gauss_lobatto", "gauss_legendre"] | None = None,
        points: int | None = None,
    ) -> None:
        """Element formulation: ``element``.

        Parameters
        ----------
        axial : {"linear", "quadratic"}, optional
            Model-file default ``"quadratic"`` (locking-free); ``"linear"`` is the paper's
            displacement-based element.
        rule : {"gauss_lobatto", "gauss_legendre"}, optional
            ``integration.rule``; model-file default ``"gauss_lobatto"``.
        points : int, optional
            ``integration.points``; model-file default 5.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.element("linear", points=4)
        >>> beam.to_dict()["element"]
        {'axial': 'linear', 'integration': {'points': 4}}
        """
        t = _Table("element").add("axial", axial, _str)
        integration = _Table("element.integration").add("rule", rule, _str).add("points", points, _int)
        if integration.spec:
            t.spec["integration"] = integration.spec
        self._spec["element"] = t.spec

    # --- analysis ---------------------------------------------------------------------------------

    @staticmethod
    def _newton(
        t: _Table,
        max_iterations: int | None,
        tolerance: float | None,
        displacement_tolerance: float | None,
        max_cuts: int | None,
        stop_at_load_drop: float | None,
    ) -> None:
        n = _Table("analysis.newton").add("max_iterations", max_iterations, _int)
        n.add("tolerance", tolerance, _num).add("displacement_tolerance", displacement_tolerance, _num)
        n.add("max_cuts", max_cuts, _int).add("stop_at_load_drop", stop_at_load_drop, _num)
        if n.spec:
            t.spec["newton"] = n.spec

    def load_control(
        self,
        *,
        steps: int | None = None,
        target: float | None = None,
        max_iterations: int | None = None,
        tolerance: float | None = None,
        displacement_tolerance: float | None = None,
        max_cuts: int | None = None,
        stop_at_load_drop: float | None = None,
    ) -> None:
        """Load control: the load factor in equal increments to ``target`` (``analysis``).

        Without any analysis call the model-file default applies: one step to λ = 1.

        Parameters
        ----------
        steps : int, optional
            Number of increments; model-file default 1.
        target : float, optional
            Final load factor; model-file default 1.
        max_iterations, tolerance, displacement_tolerance, max_cuts, stop_at_load_drop : optional
            Newton options (``analysis.newton``); model-file defaults 25, 1e-6, 1e-6, 10, none.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.load_control(steps=4, max_cuts=12)
        >>> beam.to_dict()["analysis"]
        {'type': 'load_control', 'steps': 4, 'newton': {'max_cuts': 12}}
        """
        t = _Table("analysis", kind="load_control").add("steps", steps, _int).add("target", target, _num)
        self._newton(t, max_iterations, tolerance, displacement_tolerance, max_cuts, stop_at_load_drop)
        self._spec["analysis"] = t.spec

    def displacement_control(
        self,
        *,
        x: float,
        target: float,
        layer: LayerName | None = None,
        dof: Dof | None = None,
        steps: int | None = None,
        snap_back: Literal["bridge", "stop"] | None = None,
        max_iterations: int | None = None,
        tolerance: float | None = None,
        displacement_tolerance: float | None = None,
        max_cuts: int | None = None,
        stop_at_load_drop: float | None = None,
    ) -> None:
        """Displacement control: one DOF goes to ``target`` in equal steps, λ follows (passes
        load maxima).

        Parameters
        ----------
        x : float
            Position of the controlled DOF [mm] (``analysis.control.x``); it must not be
            restrained.
        target : float
            Final value of the DOF [mm or rad]; negative = downward for ``v``.
        layer : {"steel", "concrete"}, optional
            ``control.layer``; model-file default ``"concrete"``.
        dof : {"u", "v", "theta"}, optional
            ``control.dof``; model-file default ``"v"``.
        steps : int, optional
            Number of steps; model-file default 100.
        snap_back : {"bridge", "stop"}, optional
            Where the DOF cannot advance (a snap-back, e.g. local crushing of the slab):
            ``"bridge"`` (model-file default) passes it by controlling the rotation of the
            softening hinge, ``"stop"`` ends the run there.
        max_iterations, tolerance, displacement_tolerance, max_cuts, stop_at_load_drop : optional
            Newton options, as in :meth:`load_control`.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.displacement_control(x=2500.0, target=-50.0, steps=100)
        >>> beam.to_dict()["analysis"]
        {'type': 'displacement_control', 'control': {'x': 2500.0}, 'target': -50.0, 'steps': 100}
        """
        t = _Table("analysis", kind="displacement_control")
        c = _Table("analysis.control").need("x", x, _num).add("layer", layer, _str).add("dof", dof, _str)
        t.spec["control"] = c.spec
        t.need("target", target, _num).add("steps", steps, _int).add("snap_back", snap_back, _str)
        self._newton(t, max_iterations, tolerance, displacement_tolerance, max_cuts, stop_at_load_drop)
        self._spec["analysis"] = t.spec

    def arc_length(
        self,
        *,
        initial_load_factor: float | None = None,
        max_steps: int | None = None,
        target_load_factor: float | None = None,
        x: float | None = None,
        layer: LayerName | None = None,
        dof: Dof | None = None,
        target_displacement: float | None = None,
        desired_iterations: int | None = None,
        max_iterations: int | None = None,
        tolerance: float | None = None,
        displacement_tolerance: float | None = None,
        max_cuts: int | None = None,
        stop_at_load_drop: float | None = None,
    ) -> None:
        """Cylindrical arc length (passes load and displacement maxima): ``analysis``.

        Stops at ``target_load_factor``, at ``target_displacement`` of the DOF at ``x`` or after
        ``max_steps``.

        Parameters
        ----------
        initial_load_factor : float, optional
            Load factor of the first step; model-file default 0.05.
        max_steps : int, optional
            Model-file default 200.
        target_load_factor : float, optional
            Stop when λ reaches it; default none.
        x, layer, dof : optional
            The monitored DOF (``analysis.control``; defaults as in :meth:`displacement_control`);
            default none.
        target_displacement : float, optional
            Stop when the monitored DOF reaches it [mm]; default none.
        desired_iterations : int, optional
            Newton iterations per step aimed at by the step size; model-file default 5.
        max_iterations, tolerance, displacement_tolerance, max_cuts, stop_at_load_drop : optional
            Newton options, as in :meth:`load_control`.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.arc_length(x=2500.0, target_displacement=-50.0)
        >>> beam.to_dict()["analysis"]
        {'type': 'arc_length', 'control': {'x': 2500.0}, 'target_displacement': -50.0}
        """
        t = _Table("analysis", kind="arc_length").add("initial_load_factor", initial_load_factor, _num)
        t.add("max_steps", max_steps, _int).add("target_load_factor", target_load_factor, _num)
        c = _Table("analysis.control").add("x", x, _num).add("layer", layer, _str).add("dof", dof, _str)
        if c.spec:
            t.spec["control"] = c.spec
        t.add("target_displacement", target_displacement, _num)
        t.add("desired_iterations", desired_iterations, _int)
        self._newton(t, max_iterations, tolerance, displacement_tolerance, max_cuts, stop_at_load_drop)
        self._spec["analysis"] = t.spec

    # --- escape hatch and outputs ---------------------------------------------------------------

    def update(self, spec: Mapping[str, Any]) -> None:
        """Merges model-file tables into the spec: nested tables are merged key by key, anything
        else (numbers, strings, lists such as ``supports``) is replaced.

        For keys without a builder argument (e.g. added to the model file later).

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> beam.load_control(steps=4)
        >>> beam.update({"analysis": {"newton": {"max_cuts": 12}}})
        >>> beam.to_dict()["analysis"]
        {'type': 'load_control', 'steps': 4, 'newton': {'max_cuts': 12}}
        """
        if not isinstance(spec, Mapping):
            raise BuilderTypeError("Beam.update(spec=...)", f"must be a dict of tables, got {_show(spec)}")
        _merge(self._spec, _plain(spec, ""))

    def to_dict(self) -> Spec:
        """The spec as given (no defaults filled in, not validated), in the model file's order.

        ``Beam.build().to_dict()`` is the normalised spec, with the core's defaults.
        """
        keys = [k for k in TABLE_ORDER if k in self._spec] + [k for k in self._spec if k not in TABLE_ORDER]
        return {k: copy.deepcopy(self._spec[k]) for k in keys}

    def build(self, *, check: bool = True) -> Model:
        """The :class:`slipbeam.Model` of this beam.

        Parameters
        ----------
        check : bool
            Also validate the values and mesh the model (:meth:`slipbeam.Model.check`), so that
            every error appears here rather than at ``run()``; default True.

        Raises
        ------
        slipbeam.ModelError
            The core's error, naming the field (``layers.steel.section.E: ...``) or the free
            rigid-body motion.

        Examples
        --------
        >>> beam = Beam.simply_supported(5000.0)
        >>> beam.steel(elastic_section(E=-1.0, A=8446, I=2.313e8), h=200)
        >>> beam.slab(elastic_section(E=30e3, A=80e3, I=6.67e7), h=50)
        >>> beam.connect(linear(100.0), linear(1e6))
        >>> beam.point_load(2500.0, fy=-100e3)
        >>> import slipbeam
        >>> try:
        ...     beam.build()
        ... except slipbeam.ModelError as err:
        ...     print(err)
        layers.steel.section.E: must be a finite number > 0 [MPa], got -1
        """
        model = Model.from_dict(self.to_dict())
        if check:
            model.check()
        return model

    def run(self) -> Results:
        """Builds and runs the model (:meth:`slipbeam.Model.run`)."""
        return self.build(check=False).run()

    def to_toml(self) -> str:
        """The model as TOML text (:meth:`slipbeam.Model.to_toml`: normalised, defaults written).

        ``Model.from_toml(beam.to_toml())`` is the same model as ``beam.build()``. The spec is
        parsed (types, required keys) but not checked; see :meth:`build`.
        """
        return self.build(check=False).to_toml()

    def to_json(self) -> str:
        """The model as JSON text (:meth:`slipbeam.Model.to_json`), as :meth:`to_toml`."""
        return self.build(check=False).to_json()

    def save(self, path: str | Path) -> Path:
        """Writes the model to ``path``: JSON for ``.json``, TOML otherwise; returns the path.

        The file runs with ``slipbeam run PATH``.
        """
        p = Path(path)
        text = self.to_json() if p.suffix.lower() == ".json" else self.to_toml()
        p.write_text(text, encoding="utf-8")
        return p


def _merge(into: Spec, new: Spec) -> None:
    for k, v in new.items():
        if isinstance(v, dict) and isinstance(into.get(k), dict):
            _merge(into[k], v)
        else:
            into[k] = v
