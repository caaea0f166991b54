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

from typing import TYPE_CHECKING, Any

from slipbeam import builder, design, output, sections, studs, sweep, units
from slipbeam._core import InternalError, ModelError, SlipbeamError, __version__
from slipbeam.builder import Beam, BuilderTypeError
from slipbeam.model import Model, resume, run
from slipbeam.results import ConvergenceError, NotStoredError, Results
from slipbeam.sweep import Sweep, SweepError, SweepResult, run_sweep

if TYPE_CHECKING:
    from slipbeam import plots


def __getattr__(name: str) -> Any:
    """``slipbeam.plots`` is imported on first use (matplotlib takes about half a second)."""
    if name == "plots":
        import importlib

        return importlib.import_module("slipbeam.plots")
    raise AttributeError(f"module 'slipbeam' has no attribute {name!r}")


__all__ = [
    "Beam",
    "BuilderTypeError",
    "ConvergenceError",
    "InternalError",
    "Model",
    "ModelError",
    "NotStoredError",
    "Results",
    "SlipbeamError",
    "Sweep",
    "SweepError",
    "SweepResult",
    "__version__",
    "builder",
    "design",
    "output",
    "plots",
    "resume",
    "run",
    "run_sweep",
    "sections",
    "studs",
    "sweep",
    "units",
]
