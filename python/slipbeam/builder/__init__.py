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

from slipbeam.builder._checks import BuilderTypeError
from slipbeam.builder._checks import Dof as Dof
from slipbeam.builder._checks import Kinematics as Kinematics
from slipbeam.builder._checks import LayerName as LayerName
from slipbeam.builder._checks import Spec as Spec
from slipbeam.builder._checks import SupportLayer as SupportLayer
from slipbeam.builder._stages import zone
from slipbeam.builder.beam import TABLE_ORDER as TABLE_ORDER
from slipbeam.builder.beam import Beam
from slipbeam.builder.connection import (
    elastic_plastic,
    hardening,
    isotropic_hardening,
    linear,
    ollgaard,
    stud_deck,
    stud_rows,
    tension_plastic,
)
from slipbeam.builder.materials import (
    concrete_ec2,
    concrete_popovics,
    elastic,
    multilinear,
    steel_bilinear,
    steel_trilinear,
    time_dependent,
)
from slipbeam.builder.sections import (
    HEA,
    HEB,
    HEM,
    IPE,
    catalogue,
    deck_slab,
    elastic_section,
    fibre,
    fibres,
    i_section,
    rebar,
    rectangle,
)

__all__ = [
    "HEA",
    "HEB",
    "HEM",
    "IPE",
    "Beam",
    "BuilderTypeError",
    "catalogue",
    "concrete_ec2",
    "concrete_popovics",
    "deck_slab",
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
    "stud_deck",
    "stud_rows",
    "tension_plastic",
    "time_dependent",
    "zone",
]
