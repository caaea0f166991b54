"""Parametric sweeps and Monte Carlo runs of a model.

A sweep is a base model, a list of parameters addressed by their path in the model
(``layers.steel.section.material.fy``, ``loads.0.fy`` or ``loads[0].fy``), a sampling method
(``grid``, ``list``, ``lhs`` or ``random``) and named outputs (``peak_load``,
``deflection_at_peak``, ``max_slip``, ``slip_at_load:250e3``, any scalar of the run summary, ...).
Every run gives one row of a table; a run that fails (an invalid parameter value, an error) or
stops early is recorded with its reason and never stops the sweep.

The samples are drawn once, up front, from ``numpy.random.Generator(PCG64(seed))``, and the rows
are ordered by run index, so the table is the same whatever the backend (serial, a local process
pool, a Dask cluster) and the number of workers. The file format, the outputs and the backends are
described in ``docs/sweeps.md``.

Examples
--------
>>> from slipbeam.sweep import Sweep, run_sweep
>>> sweep = Sweep.from_dict({
...     "model": "examples/newmark.toml",
...     "sampling": {"method": "grid"},
...     "parameters": [{"path": "loads.0.fy", "values": [-50e3, -100e3]}],
...     "outputs": {"names": ["peak_load", "deflection_at_peak"]},
... })
>>> result = run_sweep(sweep, backend="serial")
>>> [round(row["deflection_at_peak"], 3) for row in result.rows]
[2.065, 4.13]
"""

# The modules, each importing only those above it:
#   errors        SweepError and the small checks that raise it
#   distributions Normal, LogNormal, Uniform
#   paths         paths into the model, Parameter
#   outputs       output names, the summary fields, Point
#   reading       a TOML/JSON file as a dict
#   evaluate      one run and its outputs (what the workers execute)
#   document      Sweep: the sweep file checked, the samples drawn
#   backends      progress and outcomes shared by the backends; the serial backend
#   pool          the process backend: a pool of worker processes of its own
#   dask_backend  the dask backend, SchedulerError
#   result        SweepResult: typed columns, Parquet/CSV
#   run           run_sweep, SweepInterrupted
#   command       the `slipbeam sweep` command

from __future__ import annotations

from slipbeam.sweep.backends import ProgressCallback as ProgressCallback
from slipbeam.sweep.command import EXIT_INTERRUPTED as EXIT_INTERRUPTED
from slipbeam.sweep.command import EXIT_IO as EXIT_IO
from slipbeam.sweep.command import EXIT_NONE_COMPLETED as EXIT_NONE_COMPLETED
from slipbeam.sweep.command import EXIT_SWEEP as EXIT_SWEEP
from slipbeam.sweep.command import EXIT_USAGE as EXIT_USAGE
from slipbeam.sweep.command import SWEEP_EPILOG as SWEEP_EPILOG
from slipbeam.sweep.command import sweep_command
from slipbeam.sweep.dask_backend import SCHEDULER_TIMEOUT, SchedulerError
from slipbeam.sweep.distributions import Distribution, LogNormal, Normal, Uniform
from slipbeam.sweep.document import MAX_RUNS as MAX_RUNS
from slipbeam.sweep.document import METHODS, Sweep
from slipbeam.sweep.errors import SweepError
from slipbeam.sweep.evaluate import RunOutcome as RunOutcome
from slipbeam.sweep.outputs import DEFAULT_OUTPUTS, OUTPUTS, PARAMETRISED_OUTPUTS, Point, summary_fields
from slipbeam.sweep.paths import Key as Key
from slipbeam.sweep.paths import Parameter, format_path, parse_path
from slipbeam.sweep.pool import MAX_ATTEMPTS
from slipbeam.sweep.result import SweepResult
from slipbeam.sweep.run import BACKENDS, SweepInterrupted, run_sweep
from slipbeam.sweep.run import NOT_RUN as NOT_RUN

__all__ = [
    "BACKENDS",
    "DEFAULT_OUTPUTS",
    "MAX_ATTEMPTS",
    "METHODS",
    "OUTPUTS",
    "PARAMETRISED_OUTPUTS",
    "SCHEDULER_TIMEOUT",
    "Distribution",
    "LogNormal",
    "Normal",
    "Parameter",
    "Point",
    "SchedulerError",
    "Sweep",
    "SweepError",
    "SweepInterrupted",
    "SweepResult",
    "Uniform",
    "format_path",
    "parse_path",
    "run_sweep",
    "summary_fields",
    "sweep_command",
]
