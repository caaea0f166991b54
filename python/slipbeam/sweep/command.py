"""The command line ``slipbeam sweep`` (:func:`sweep_command`, registered in :mod:`slipbeam.cli`):
its options, messages, exit codes, progress bar and the handling of SIGTERM and Ctrl-C.
"""

from __future__ import annotations

import csv
import io
import signal
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

import click

from slipbeam import outdir as _outdir
from slipbeam.sweep.dask_backend import SchedulerError
from slipbeam.sweep.document import Sweep
from slipbeam.sweep.errors import SweepError
from slipbeam.sweep.pool import _TIMES, MAX_ATTEMPTS
from slipbeam.sweep.result import SweepResult, _csv_cell, _typed_columns
from slipbeam.sweep.run import BACKENDS, SweepInterrupted, run_sweep

EXIT_NONE_COMPLETED, EXIT_USAGE, EXIT_SWEEP, EXIT_IO, EXIT_INTERRUPTED = 1, 2, 3, 4, 130


SWEEP_EPILOG = """\b
Examples:
  slipbeam sweep examples/sweep_pi4.toml -o out/sweep_pi4
  slipbeam sweep examples/sweep_pi4.toml -o out/sweep_pi4 --workers 4
  slipbeam sweep examples/sweep_pi4.toml -o out/sweep_pi4 --scheduler tcp://10.0.0.5:8786
  slipbeam sweep examples/sweep_pi4.toml --dry-run        # print the samples only
Writes OUTPUT/runs.parquet (runs.csv without pyarrow), failed.csv and sweep.json.
Sweep file format, outputs and backends: docs/sweeps.md.
Exit codes: 0 done (failed runs are listed in failed.csv), 1 no run completed,
2 usage, 3 invalid sweep or model, 4 file or connection error, 130 interrupted.
"""


def _fail(message: str, hint: str, code: int) -> None:
    click.echo(f"error: {message}", err=True)
    click.echo(f"hint: {hint}", err=True)
    sys.exit(code)


@click.command("sweep", epilog=SWEEP_EPILOG)
@click.argument("sweep_file", metavar="SWEEP", type=click.Path(dir_okay=False))
@click.option("-o", "--output", "outdir", type=click.Path(), help="Folder for the tables (new or empty).")
@click.option("--force", is_flag=True, help="Replace a previous slipbeam output (never other files).")
@click.option(
    "--backend",
    type=click.Choice(BACKENDS),
    default=None,
    help="Where to run: a local process pool (default), serially, or Dask (implied by --scheduler).",
)
@click.option(
    "-j",
    "--workers",
    type=click.IntRange(min=1),
    default=None,
    help="Processes of the pool or of a temporary local Dask cluster [default: CPU count].",
)
@click.option("--scheduler", metavar="ADDRESS", default=None, help="Dask scheduler, e.g. tcp://host:8786.")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["auto", "parquet", "csv"]),
    default="auto",
    show_default=True,
    help="Table format of the runs (auto: Parquet if pyarrow is installed).",
)
@click.option("--dry-run", is_flag=True, help="Print the samples as CSV and run nothing.")
@click.option("-q", "--quiet", is_flag=True, help="Print nothing but errors (no progress bar).")
def sweep_command(
    sweep_file: str,
    outdir: str | None,
    force: bool,
    backend: str | None,
    workers: int | None,
    scheduler: str | None,
    fmt: str,
    dry_run: bool,
    quiet: bool,
) -> None:
    """Run the parametric sweep or Monte Carlo study described in SWEEP (.toml).

    Every sample of the parameters gives one run of the model and one row of
    OUTPUT/runs.parquet; runs that fail or stop early are recorded with their reason
    (and listed in failed.csv) without stopping the sweep.
    """
    try:
        sweep = Sweep.from_file(sweep_file)
    except SweepError as exc:
        hint = "docs/sweeps.md describes the sweep file; examples/sweep_pi4.toml is a complete one"
        if exc.field == "sweep.model":
            hint = "`slipbeam check MODEL` lists the model's problems"
        _fail(f"{sweep_file}: {exc}", hint, EXIT_SWEEP)
    except OSError as exc:
        where = exc.filename or sweep_file
        _fail(
            f"cannot read {where}: {exc.strerror or exc}", "check the file name and the model path", EXIT_IO
        )
    if dry_run:
        buf = io.StringIO()
        samples = sweep.samples()
        names = ["run", *(p.name for p in sweep.parameters)]
        w = csv.writer(buf)
        w.writerow(names)
        cols = _typed_columns(samples, names, names[1:])
        w.writerows([_csv_cell(cols[n][1][i]) for n in names] for i in range(len(samples)))
        click.echo(buf.getvalue(), nl=False)
        return
    if outdir is None:
        raise click.UsageError("give the output folder: -o/--output OUT (or --dry-run to see the samples)")
    try:
        _outdir.check(outdir, "sweep", force)
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "nothing was run or written", EXIT_IO)
    with _interrupt_signals() as received:
        try:
            result = _run_with_bar(sweep, backend, workers, scheduler, quiet)
        except SweepInterrupted as exc:
            _interrupted(exc.result, received, outdir, fmt, force, quiet)
        except KeyboardInterrupt:
            _fail(f"interrupted by {_signal_name(received)}", "nothing was written", EXIT_INTERRUPTED)
        except ValueError as exc:
            _fail(str(exc), "see `slipbeam sweep --help`", EXIT_USAGE)
        except ImportError as exc:
            _fail(str(exc), "or use --backend process", EXIT_USAGE)
        except SchedulerError as exc:
            _fail(str(exc), "check the address and that a Dask scheduler runs there", EXIT_IO)
        except (OSError, TimeoutError) as exc:
            if scheduler is not None:
                _fail(
                    f"cannot reach the Dask scheduler {scheduler}: {exc}",
                    "check the address and that it runs",
                    EXIT_IO,
                )
            _fail(
                f"cannot run the sweep: {exc.strerror or exc}",
                "the worker processes could not be started: try fewer --workers or --backend serial",
                EXIT_IO,
            )
        _note_worker_deaths(result, quiet)
        written = _write_result(result, outdir, fmt, force)
    c = result.counts()
    if not quiet:
        n = result.workers
        where = f"{result.backend}" + (f", {n} worker{'s' if n != 1 else ''}" if n else "")
        click.echo(
            f"{len(result.rows)} runs: {c['completed']} completed, {c['stopped']} stopped, "
            f"{c['failed']} failed ({result.wall_time:.1f} s, {where})"
        )
        files = ", ".join(sorted(p.name for p in written.iterdir() if not p.name.startswith(".")))
        click.echo(f"written to {written}: {files}")
        problems = result.failed_rows
        for row in problems[:5]:
            click.echo(f"run {row['run']} {row['status']}: {row['reason']}", err=True)
        if len(problems) > 5:
            click.echo(f"... and {len(problems) - 5} more in failed.csv", err=True)
    if c["completed"] == 0:
        _fail(
            "no run completed",
            "see failed.csv for the reasons; `slipbeam check` the model with one sample's values",
            EXIT_NONE_COMPLETED,
        )


@contextmanager
def _interrupt_signals() -> Iterator[list[str]]:
    """SIGTERM and SIGINT raise KeyboardInterrupt (main thread only), the name of the signal
    appended to the list yielded: SIGTERM stops a sweep as Ctrl-C does."""
    received: list[str] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return

    def handler(signum: int, frame: object) -> None:
        received.append("SIGTERM" if signum == signal.SIGTERM else "Ctrl-C (SIGINT)")
        raise KeyboardInterrupt

    previous = {sig: signal.signal(sig, handler) for sig in (signal.SIGTERM, signal.SIGINT)}
    try:
        yield received
    finally:
        for sig, old in previous.items():
            if old is not None:
                signal.signal(sig, old)


def _signal_name(received: Sequence[str]) -> str:
    return received[0] if received else "Ctrl-C"


def _write_result(result: SweepResult, outdir: str, fmt: str, force: bool) -> Path:
    try:
        return result.write(outdir, fmt, force)
    except ValueError as exc:
        _fail(str(exc), "use --format csv", EXIT_USAGE)
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "the runs were not written", EXIT_IO)
    except OSError as exc:
        _fail(f"cannot write {outdir}: {exc.strerror or exc}", "choose a writable output folder", EXIT_IO)
    except KeyboardInterrupt:
        _fail(
            f"interrupted while writing {outdir}",
            "a previous output there is still complete",
            EXIT_INTERRUPTED,
        )
    raise AssertionError("unreachable: _fail exits")  # pragma: no cover


def _note_worker_deaths(result: SweepResult, quiet: bool) -> None:
    deaths = result.worker_deaths
    if not deaths or quiet:
        return
    first = deaths[0]
    more = f" and {len(deaths) - 1} more" if len(deaths) > 1 else ""
    click.echo(
        f"note: {len(deaths)} worker process{'es' if len(deaths) > 1 else ''} died while running "
        f"a run (run {first['run']}: {first['how']}{more}); a run lost once was run again in a new "
        f"worker, a run lost {_TIMES.get(MAX_ATTEMPTS, f'{MAX_ATTEMPTS} times')} is recorded as failed",
        err=True,
    )


def _interrupted(
    result: SweepResult, received: Sequence[str], outdir: str, fmt: str, force: bool, quiet: bool
) -> None:
    """Ctrl-C or SIGTERM during the runs: the finished runs are written, marked incomplete."""
    done = sum(row["status"] != "not_run" for row in result.rows)
    what = f"interrupted by {_signal_name(received)} after {done} of {len(result.rows)} runs"
    _note_worker_deaths(result, quiet)
    if done == 0:
        _fail(what, "nothing was written", EXIT_INTERRUPTED)
    written = _write_result(result, outdir, fmt, force)
    _fail(
        what,
        f'the finished runs are written to {written}, marked incomplete (sweep.json: "complete": '
        "false; the other runs have status not_run)",
        EXIT_INTERRUPTED,
    )


def _run_with_bar(
    sweep: Sweep, backend: str | None, workers: int | None, scheduler: str | None, quiet: bool
) -> SweepResult:
    if quiet:
        return run_sweep(sweep, backend, workers, scheduler)
    with click.progressbar(length=sweep.n_runs, label="sweep", file=sys.stderr) as bar:

        def progress(done: int, total: int) -> None:
            bar.update(done - bar.pos)

        return run_sweep(sweep, backend, workers, scheduler, progress)
