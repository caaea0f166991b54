"""The layers and the connection of a :class:`~slipbeam.builder.Beam`: the tables ``layers``,
``connection`` and ``contact``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Literal

from slipbeam.builder._checks import BuilderTypeError, Spec, _int, _num, _str, _Table, _table, _tables

_SECTION_HINT = "use a helper such as IPE(400), rectangle(800, 100) or elastic_section(E=..., A=..., I=...)"
_LAW_HINT = "use a helper such as linear(k), elastic_plastic(k, du=...) or tension_plastic(k, vu=...)"


class _Layers:
    """The methods of :class:`~slipbeam.builder.Beam` that give its layers and connection."""

    _spec: Spec

    def _layer(
        self,
        name: str,
        section: Mapping[str, Any],
        material: Mapping[str, Any] | None,
        rebars: Sequence[Mapping[str, Any]] | None,
        h: float | None,
        time: Mapping[str, Any] | None = None,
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
        if time is not None:
            layer["time"] = _table(time, f"{where}.time", "use time_dependent(rh=..., h0=..., age=...)")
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
        time: Mapping[str, Any] | None = None,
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
        time : dict, optional
            Creep and shrinkage of the concrete (``layers.concrete.time``,
            :func:`time_dependent`); time passes in the stages with a ``duration``.

        Examples
        --------
        >>> beam = Beam(5000.0)
        >>> bar = steel_bilinear(E=200e3, fy=500)
        >>> beam.slab(rectangle(800, 100), concrete_ec2(35), rebars=[rebar(628, 25, bar)])
        >>> sorted(beam.to_dict()["layers"]["concrete"]["section"])
        ['depth', 'material', 'rebars', 'type', 'width']
        """
        self._layer("concrete", section, material, rebars, h, time)

    def connect(
        self,
        shear: Mapping[str, Any],
        uplift: Mapping[str, Any],
        *,
        studs: Mapping[str, Any] | None = None,
        model: Literal["uncoupled", "coupled"] | None = None,
        hardening: Mapping[str, Any] | None = None,
        fracture: bool | Mapping[str, Any] | None = None,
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
        fracture : bool or dict, optional
            Connector fracture (off unless given or ``False``): ``True`` for the defaults
            (the table ``{}``), or
            ``{"slip": s_u, "drop": Δs, "residual": r}`` [mm, mm, fraction] (each optional;
            defaults s_u = 6 mm or the last point of a multilinear law, Δs = s_u/10, r = 0).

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
        if fracture is True:
            t.spec["fracture"] = {}
        elif fracture is not False:
            t.add("fracture", fracture, _table)
        self._spec["connection"] = t.spec

    def contact(
        self,
        *,
        method: Literal["augmented_lagrangian", "penalty"] | None = None,
        penalty: float | None = None,
        tolerance: float | None = None,
        max_updates: int | None = None,
        points: Literal["adaptive", "nodes", "integration_points"] | None = None,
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
        points : {"adaptive", "nodes", "integration_points"}, optional
            Where g ≥ 0 is enforced; model-file default ``"adaptive"`` (the nodes, and every
            sample point of the elements where the gap sampled between them penetrates by more
            than the tolerance, the analysis being run again).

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
