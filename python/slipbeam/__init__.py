"""slipbeam: nonlinear analysis of steel-concrete composite beams in partial interaction.

The slab (layer b, top) and the steel beam (layer a, bottom) are joined by a deformable
connection, so they can slip along the interface and separate. Units everywhere: N, mm, MPa.

Examples
--------
>>> import slipbeam
>>> model = slipbeam.Model.from_file("examples/newmark.toml")  # doctest: +SKIP
>>> results = model.run()                                         # doctest: +SKIP
>>> results.deflection(x=2500.0)                                  # doctest: +SKIP
4.1297...
"""

from slipbeam import output, studs
from slipbeam._core import InternalError, ModelError, SlipbeamError, __version__
from slipbeam.model import Model, run
from slipbeam.results import ConvergenceError, Results

__all__ = [
    "ConvergenceError",
    "InternalError",
    "Model",
    "ModelError",
    "Results",
    "SlipbeamError",
    "__version__",
    "output",
    "run",
    "studs",
]
