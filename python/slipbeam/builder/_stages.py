"""Construction stages of a :class:`~slipbeam.builder.Beam`: entries of ``stages``.

Inside ``with beam.stage(...):`` the load and path-control methods (:meth:`point_load`,
:meth:`uniform_load`, :meth:`load_control`, :meth:`displacement_control`, ...) fill that
stage's ``loads`` and ``analysis`` instead of the model's.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from typing import Any

from slipbeam.builder._checks import BuilderTypeError, Spec, _int, _list, _num, _show, _str, _strs, _Table


def _parts(values: Any, where: str) -> list[Any]:
    """Parts a stage activates: names (str) or connection zones (dicts ``part, from, to``)."""
    out: list[Any] = []
    for i, v in enumerate(_list(values, where, 'parts ("slab", "connection", a support name, or a zone)')):
        at = f"{where}[{i}]"
        if isinstance(v, str):
            out.append(v)
        elif isinstance(v, Mapping):
            t = _Table(at).need("part", v.get("part", "connection"), _str)
            t.need("from", v.get("from"), _num).need("to", v.get("to"), _num)
            unknown = set(v) - {"part", "from", "to"}
            if unknown:
                raise BuilderTypeError(at, f"unknown keys {sorted(unknown)}: a zone has part, from, to")
            out.append(t.spec)
        else:
            raise BuilderTypeError(at, f"must be a part name or a zone dict, got {_show(v)}")
    return out


_IMPOSED = (
    "slab_strain",
    "slab_curvature",
    "slab_thermal_strain",
    "slab_thermal_curvature",
    "steel_strain",
    "steel_curvature",
)


def _imposed(values: Any, where: str) -> Spec:
    """The stress-free strains of a stage: a dict of numbers with the keys of ``imposed``."""
    if not isinstance(values, Mapping):
        raise BuilderTypeError(where, f"must be a dict of {', '.join(_IMPOSED)}, got {_show(values)}")
    unknown = sorted(set(values) - set(_IMPOSED))
    if unknown:
        raise BuilderTypeError(where, f"unknown keys {unknown}: expected {', '.join(_IMPOSED)}")
    t = _Table(where)
    for key in _IMPOSED:
        t.add(key, values.get(key), _num)
    return t.spec


def zone(from_: float, to: float) -> Spec:
    """A zone of the connection, from ``from_`` to ``to`` [mm], for ``activate`` of a stage.

    Examples
    --------
    >>> zone(0.0, 2000.0)
    {'part': 'connection', 'from': 0.0, 'to': 2000.0}
    """
    return (
        _Table("zone", call=True)
        .need("part", "connection", _str)
        .need("from", from_, _num)
        .need("to", to, _num)
        .spec
    )


class _Stages:
    """The method of :class:`~slipbeam.builder.Beam` that adds construction stages."""

    _spec: Spec
    _stage: tuple[Spec, str] | None = None

    def _home(self) -> tuple[Spec, str]:
        """Where loads and the analysis go: the open stage (with its path prefix) or the model."""
        return self._stage if self._stage is not None else (self._spec, "")

    @contextmanager
    def stage(
        self,
        name: str | None = None,
        *,
        activate: Sequence[str | Mapping[str, Any]] | None = None,
        remove: Sequence[str] | None = None,
        imposed: Mapping[str, float] | None = None,
        duration: float | None = None,
        time_steps: int | None = None,
    ) -> Iterator[None]:
        """A construction stage: one entry of ``stages``; the loads and the path control given
        inside the ``with`` block are the stage's.

        Parameters
        ----------
        name : str, optional
            Shown in outputs; model-file default ``"stage k"``.
        activate : list, optional
            Parts joined, stress-free, at the start of the stage: ``"slab"``, ``"connection"``,
            a support's ``name``, or a connection zone (:func:`zone`). A part activated by some
            stage is absent before it.
        remove : list of str, optional
            Supports (by name) removed at the start of the stage; each is replaced by its
            reaction, which the stage's load factor releases.
        imposed : dict, optional
            Stress-free strains reached at the end of the stage (load control only):
            ``slab_strain`` (shrinkage: negative), ``slab_curvature`` [1/mm] (the slab's concrete
            only), ``slab_thermal_strain``, ``slab_thermal_curvature`` [1/mm] (the whole slab, its
            rebars too: a temperature change), ``steel_strain``, ``steel_curvature`` [1/mm].
        duration : float, optional
            Days the stage's loads are then held while the concrete creeps and shrinks (needs
            ``time`` of the slab, :func:`time_dependent`).
        time_steps : int, optional
            Time steps over the duration, growing logarithmically from 0.1 day; model-file
            default 20.

        Examples
        --------
        >>> beam = Beam.simply_supported(5000.0)
        >>> with beam.stage("wet concrete"):
        ...     beam.uniform_load(-6.0)
        >>> with beam.stage("composite", activate=["slab", "connection"]):
        ...     beam.point_load(2500.0, fy=-100e3)
        ...     beam.load_control(steps=4)
        >>> beam.to_dict()["stages"][1]["analysis"]
        {'type': 'load_control', 'steps': 4}
        """
        if self._stage is not None:
            raise BuilderTypeError(
                self._stage[1].rstrip("."), "stages do not nest: close the open stage first"
            )
        stages = self._spec.setdefault("stages", [])
        where = f"stages[{len(stages)}]"
        t = (
            _Table(where)
            .add("name", name, _str)
            .add("activate", activate, _parts)
            .add("remove", remove, _strs)
            .add("imposed", imposed, _imposed)
            .add("duration", duration, _num)
            .add("time_steps", time_steps, _int)
        )
        stages.append(t.spec)
        self._stage = (t.spec, f"{where}.")
        try:
            yield
        finally:
            self._stage = None
