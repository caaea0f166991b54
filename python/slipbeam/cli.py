"""Command line: ``slipbeam run``, ``resume``, ``check``, ``schema``, ``validate``, ``sweep`` and
``examples``.

Exit codes
----------
0  success
1  the analysis stopped before its target (the converged part is written)
2  usage error (unknown option, missing argument)
3  the model is invalid (message names the field) or a mechanism
4  an output or input file cannot be written or read
70 internal error (a bug: please report it)
130 interrupted by Ctrl-C or SIGTERM (the converged part is written, marked incomplete)
"""

from __future__ import annotations

import os
import shutil
import signal
import sys
import threading
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from slipbeam import _core, _examples, design
from slipbeam import outdir as _outdir
from slipbeam.model import Model, check_checkpoint_target, resume
from slipbeam.output import OUTPUT_BYTES_PER_RESULT_BYTE, write_results
from slipbeam.results import Results
from slipbeam.sweep import sweep_command
from slipbeam.validation.suite import PROGRAMMES as _PROGRAMMES

EXIT_STOPPED, EXIT_USAGE, EXIT_MODEL, EXIT_IO, EXIT_INTERNAL, EXIT_INTERRUPTED = 1, 2, 3, 4, 70, 130


def _fail(message: str, hint: str, code: int) -> None:
    click.echo(f"error: {message}", err=True)
    click.echo(f"hint: {hint}", err=True)
    sys.exit(code)


def _load(path: str) -> Model:
    try:
        return Model.from_file(path)
    except _core.ModelError as exc:
        _report_model_error(exc, path)
        raise  # unreachable: _report_model_error exits
    except _core.InternalError as exc:
        _internal(exc)
        raise  # unreachable: _internal exits


def _internal(exc: Exception) -> None:
    _fail(str(exc), "this is a bug in slipbeam: please report it with the model file", EXIT_INTERNAL)


def _report_model_error(exc: _core.ModelError, path: str) -> None:
    issues = getattr(exc, "issues", None) or [("", str(exc))]
    for where, message in issues:
        if message.startswith(f"cannot read {path}"):
            click.echo(f"error: {message}", err=True)
        else:
            click.echo(f"error: {path}: {where + ': ' if where else ''}{message}", err=True)
    text = str(exc)
    code = EXIT_MODEL
    if "mechanism" in text:
        hint = "every rigid-body motion must be restrained by the supports"
    elif text.startswith("cannot read"):
        hint = "check the file name and that it is a UTF-8 text file"
        code = EXIT_MODEL if "UTF-8" in text else EXIT_IO
    elif any(where == "checkpoint" for where, _ in issues):
        hint = "give a checkpoint of this version, written by `slipbeam run --save-after S --checkpoint F`"
        code = EXIT_IO
    elif any(where in ("stages", "save_after") for where, _ in issues) and "checkpoint" in text:
        hint = "a continued run keeps the model up to the checkpoint's stage and its mesh"
    else:
        hint = "`slipbeam schema` prints the model format; `slipbeam examples DIR` copies complete models"
    click.echo(f"hint: {hint}", err=True)
    sys.exit(code)


#: The test programmes of the validation suite (``validate --only``).
_VALIDATION_PROGRAMMES = tuple(p.key for p in _PROGRAMMES)

EPILOG = """\b
Examples (`slipbeam examples examples` copies the example models to ./examples):
  slipbeam run examples/newmark.toml -o out/newmark
  slipbeam run examples/pi4.toml -o out/pi4 --plot
  slipbeam sweep examples/sweep_pi4.toml -o out/sweep
  slipbeam check examples/newmark.toml
  slipbeam schema > model.schema.json
  slipbeam validate -o docs
  slipbeam validate --quick --only viest -o /tmp/report
Units: N, mm, MPa. Exit codes: 0 ok, 1 stopped early, 2 usage, 3 invalid model, 4 file error,
130 interrupted (converged steps written).
"""


class _StdoutError(Exception):
    """Standard output cannot be written (a full device, a closed pipe, a closed descriptor)."""

    def __init__(self, exc: OSError) -> None:
        super().__init__(exc.strerror or str(exc))


class _GuardedStdout:
    """``sys.stdout`` whose write errors become :class:`_StdoutError` (told apart from the
    OSErrors of files, which have their own messages)."""

    def __init__(self, stream: Any) -> None:
        self._stream = stream

    def write(self, text: str) -> int:
        try:
            return int(self._stream.write(text))
        except OSError as exc:
            raise _StdoutError(exc) from None

    def flush(self) -> None:
        try:
            self._stream.flush()
        except OSError as exc:
            raise _StdoutError(exc) from None

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


class _Group(click.Group):
    """The command group, robust to the standard streams and to signals.

    * A closed stdout or stderr is replaced by the null device; stdout that cannot be written
      (``> /dev/full``, a closed pipe) ends the command with a message on stderr and exit code 4
      instead of a traceback.
    * SIGTERM is handled like Ctrl-C (both raise KeyboardInterrupt, also in a process started in
      the background, which inherits SIGINT ignored). ``run`` stops at the next step boundary and
      writes the converged steps; anywhere else (reading the model, checking the output folder)
      the command ends with "interrupted", writes nothing, and exits with 130.
    """

    def main(self, *args: Any, **kwargs: Any) -> Any:
        for name in ("stdin", "stdout", "stderr"):
            if getattr(sys, name) is None:  # the descriptor was closed when Python started
                setattr(sys, name, open(os.devnull, "r" if name == "stdin" else "w", encoding="utf-8"))
        sys.stdout = _GuardedStdout(sys.stdout)
        restore = _handle_signals()
        try:
            return super().main(*args, **kwargs)
        except _StdoutError as exc:
            _silence_stdout()
            _fail(f"cannot write to standard output: {exc}", "check where the output is redirected", EXIT_IO)
        finally:
            restore()

    def invoke(self, ctx: click.Context) -> Any:
        try:
            rv = super().invoke(ctx)
        except KeyboardInterrupt:
            _fail("interrupted by the user", "nothing was written", EXIT_INTERRUPTED)
        sys.stdout.flush()  # a full device shows here, while the error can still be reported
        return rv


def _handle_signals() -> Callable[[], None]:
    """SIGTERM and SIGINT raise KeyboardInterrupt (main thread only); returns the undo."""
    if not _main_thread():
        return lambda: None
    previous = {sig: signal.signal(sig, _interrupt) for sig in (signal.SIGTERM, signal.SIGINT)}

    def restore() -> None:
        for sig, handler in previous.items():
            signal.signal(sig, handler)

    return restore


def _interrupt(signum: int, frame: object) -> None:
    """SIGTERM/SIGINT handler: stop like Ctrl-C (``run``: at the next step boundary)."""
    raise KeyboardInterrupt


def _silence_stdout() -> None:
    """Points the stdout descriptor at the null device: nothing more can be written there, not
    even the buffered text Python flushes at exit."""
    try:
        fd = sys.__stdout__.fileno() if sys.__stdout__ is not None else 1
        with open(os.devnull, "w", encoding="utf-8") as null:
            os.dup2(null.fileno(), fd)
    except (OSError, ValueError):
        pass


@click.group(cls=_Group, epilog=EPILOG)
@click.version_option(_core.__version__, prog_name="slipbeam")
def main() -> None:
    """slipbeam: composite beams in partial interaction (slip and uplift)."""


def _output_options(command: Callable[..., None]) -> Callable[..., None]:
    """The output options of `run` and `resume`: -o, --force, --format, --plot, -q."""
    options = [
        click.option(
            "-o", "--output", "outdir", type=click.Path(), help="Folder for the results (new or empty)."
        ),
        click.option("--force", is_flag=True, help="Replace a previous slipbeam output (never other files)."),
        click.option(
            "--format",
            "fmt",
            type=click.Choice(["parquet", "csv", "both"]),
            default="parquet",
            show_default=True,
            help="Table format of the results: Parquet (read back by slipbeam.Results.load), the CSV "
            "export, or both; results.json and the summaries are always written.",
        ),
        click.option(
            "--plot", is_flag=True, help="Also write the standard figures (PNG) into OUTPUT/figures."
        ),
        click.option(
            "-q", "--quiet", is_flag=True, help="Print nothing but errors (no progress bar, no summary)."
        ),
    ]
    for option in reversed(options):
        command = option(command)
    return command


@main.command(epilog=EPILOG)
@click.argument("model", type=click.Path(dir_okay=False))
@_output_options
@click.option(
    "--save-after",
    "save_after",
    metavar="STAGE",
    help="With stages: write a checkpoint at the end of this stage (its index, from 0, or its name).",
)
@click.option(
    "--checkpoint",
    type=click.Path(dir_okay=False),
    help="The checkpoint file of --save-after (continue with `slipbeam resume`).",
)
def run(
    model: str,
    outdir: str | None,
    force: bool,
    fmt: str,
    plot: bool,
    quiet: bool,
    save_after: str | None,
    checkpoint: str | None,
) -> None:
    """Run MODEL (.toml or .json) and write the results to OUTPUT.

    OUTPUT must be a new or empty folder; a previous slipbeam output is replaced with --force;
    any other folder, a file or a device is refused before the analysis starts (slipbeam never
    deletes files it did not write).

    A progress bar on stderr shows the steps, the load factor and the Newton iterations.
    Ctrl-C (or SIGTERM) stops the run at the next step boundary: the converged steps are
    written, marked incomplete in summary.json ("completed": false), and the exit code is 130.

    With --save-after and --checkpoint the state at the end of that stage is written to the
    checkpoint file (whole or not at all; a file there that is not a checkpoint is refused), to
    continue from with `slipbeam resume`.
    """
    if plot and outdir is None:
        _fail("--plot needs an output folder", "add -o OUTPUT", EXIT_USAGE)
    if (save_after is None) != (checkpoint is None):
        _fail("--save-after and --checkpoint go together", "give both, or neither", EXIT_USAGE)
    if outdir is not None:
        _check_output(outdir, "run", force)
    if checkpoint is not None:
        _check_checkpoint_target(checkpoint)
    m = _load(model)
    stage = None if save_after is None else _stage_of(m, save_after)
    if outdir is not None:
        _check_disk(m, model, outdir)
    try:
        results = _run_with_progress(m, quiet, stage, checkpoint)
    except _core.ModelError as exc:
        _report_model_error(exc, model)
    except _core.InternalError as exc:
        _internal(exc)
    if results.checkpoint is not None and not quiet:
        click.echo(f"checkpoint written to {checkpoint}")
    if results.checkpoint_error is not None:
        click.echo(f"error: no checkpoint written: {results.checkpoint_error}", err=True)
    _finish(results, outdir, force, fmt, plot, quiet)
    if results.checkpoint_error is not None:
        _fail(
            f"the analysis ran, but its checkpoint was not written: {results.checkpoint_error}",
            "the results are written; run again with a checkpoint file that can be written",
            EXIT_IO,
        )


def _stage_of(m: Model, stage: str) -> int:
    """The index of the stage given on the command line by index (from 0, as everywhere) or name."""
    stages = m.spec.get("stages", [])
    names = [s.get("name", f"stage {k}") for k, s in enumerate(stages)]
    if stage.isdigit() and 0 <= int(stage) < len(stages):
        return int(stage)
    if stage in names:
        return names.index(stage)
    listed = ", ".join(f"{k} {n!r}" for k, n in enumerate(names)) or "the model has no stages"
    _fail(f"--save-after: no stage {stage!r}", f"stages: {listed}", EXIT_USAGE)
    raise AssertionError("unreachable: _fail exits")  # pragma: no cover


def _check_checkpoint_target(path: str) -> None:
    """Refuses a checkpoint path that cannot be written or holds something else (exit 4)."""
    try:
        check_checkpoint_target(path)
    except OSError as exc:
        _fail(f"cannot write {path}: {exc.strerror or exc}", "nothing was run or written", EXIT_IO)


@main.command(epilog=EPILOG)
@click.argument("checkpoint", type=click.Path(dir_okay=False))
@click.option(
    "--model",
    type=click.Path(dir_okay=False),
    help="Continue with this model's later stages (the same model up to the checkpoint's stage).",
)
@_output_options
def resume_command(
    checkpoint: str, model: str | None, outdir: str | None, force: bool, fmt: str, plot: bool, quiet: bool
) -> None:
    """Continue a run from CHECKPOINT (written by `slipbeam run --save-after`) with the stages
    after the checkpoint's stage, and write their results to OUTPUT (as `slipbeam run`).

    Without --model the checkpoint's own model goes on; with it, that model's later stages (it
    must be the same model up to the checkpoint's stage, on the same mesh). The results hold the
    stages run here; they equal those of the uninterrupted run bit for bit.
    """
    if plot and outdir is None:
        _fail("--plot needs an output folder", "add -o OUTPUT", EXIT_USAGE)
    if outdir is not None:
        _check_output(outdir, "run", force)
    m = None if model is None else _load(model)
    try:
        results = _with_progress(quiet, lambda progress: resume(checkpoint, m, progress))
    except _core.ModelError as exc:
        _report_model_error(exc, model or checkpoint)
    except _core.InternalError as exc:
        _internal(exc)
    except OSError as exc:
        _fail(f"cannot read {checkpoint}: {exc.strerror or exc}", "give a checkpoint file", EXIT_IO)
    _finish(results, outdir, force, fmt, plot, quiet)


resume_command.name = "resume"


def _finish(results: Results, outdir: str | None, force: bool, fmt: str, plot: bool, quiet: bool) -> None:
    """Writes the results (if asked), prints the summary, and exits as the run ended."""
    if outdir is not None:
        # a signal while writing removes the temporary folder and leaves OUTPUT as it was
        written = _write(results, outdir, force, fmt, plot)
        if not quiet:
            click.echo(f"results written to {written}")
    if not quiet:
        click.echo(results.summary())
    if results.interrupted:
        _fail(
            results.stopped or "interrupted by the user after the analysis had reached its target",
            f"{results.n_steps} converged steps are kept{' in ' + outdir if outdir else ''}",
            EXIT_INTERRUPTED,
        )
    if not results.completed:
        _fail(
            f"the analysis stopped early: {results.stopped}",
            f"{results.n_steps} converged steps are kept; try more steps or check the model",
            EXIT_STOPPED,
        )


def _check_output(outdir: str, kind: str, force: bool) -> None:
    """Refuses an output path before any work is done (exit 4, nothing written)."""
    try:
        _outdir.check(outdir, kind, force)
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "nothing was run or written", EXIT_IO)


def _check_disk(m: Model, model: str, outdir: str) -> None:
    """Refuses a run whose results would not fit on the disk of ``outdir`` (exit 4), from the
    core's estimate of the stored results and the measured size of the written tables."""
    try:
        stored = m.check()["result_bytes"]
    except _core.ModelError as exc:
        _report_model_error(exc, model)
    need = OUTPUT_BYTES_PER_RESULT_BYTE * stored
    place = Path(outdir).resolve()
    while not place.exists() and place != place.parent:
        place = place.parent
    free = shutil.disk_usage(place).free
    if need > free:
        _fail(
            f"the results would take about {need / 1e9:.3g} GB on disk, more than the "
            f"{free / 1e9:.3g} GB free in {place}",
            "use fewer steps or a coarser mesh, or write to another disk; nothing was run or written",
            EXIT_IO,
        )


def _write(results: Results, outdir: str, force: bool, fmt: str, plot: bool) -> Path:
    formats = ("parquet", "csv") if fmt == "both" else (fmt,)
    try:
        return write_results(results, outdir, formats, plots=plot, force=force)
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "the results were not written", EXIT_IO)
    except OSError as exc:
        _fail(f"cannot write {outdir}: {exc.strerror or exc}", "choose a writable output folder", EXIT_IO)
    except KeyboardInterrupt:
        _fail(
            f"interrupted while writing {outdir}",
            "nothing was changed there: a previous output is still complete",
            EXIT_INTERRUPTED,
        )
    raise AssertionError("unreachable: _fail exits")  # pragma: no cover


def _isatty(stream: Any) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):
        return False


def _main_thread() -> bool:
    return threading.current_thread() is threading.main_thread()


def _run_with_progress(
    m: Model, quiet: bool, stage: int | None = None, checkpoint: str | None = None
) -> Results:
    """Runs ``m`` with a progress bar on stderr (hidden when stderr is not a terminal), writing
    the checkpoint at the end of ``stage`` if asked."""
    with warnings.catch_warnings():
        # a checkpoint that could not be written is reported by the command itself
        warnings.simplefilter("ignore")
        return _with_progress(
            quiet, lambda progress: m.run(progress, save_after=stage, checkpoint=checkpoint)
        )


def _with_progress(quiet: bool, go: Callable[[Any], Results]) -> Results:
    """``go(progress)`` with a progress bar on stderr (``go(None)`` when quiet or when stderr is
    not a terminal)."""
    if quiet or not _isatty(sys.stderr):
        return go(None)
    status = {"text": ""}
    bar_context: Any = click.progressbar(
        length=1000,
        label="analysis",
        file=sys.stderr,
        show_eta=False,
        item_show_func=lambda _: status["text"],
    )
    with bar_context as bar:

        def progress(step: int, load_factor: float, iterations: int, fraction: float) -> None:
            status["text"] = f"step {step}  λ = {load_factor:.6g}  {iterations} iterations"
            bar.update(int(1000 * fraction) - bar.pos)

        return go(progress)


@main.command(epilog=EPILOG)
@click.argument("model", type=click.Path(dir_okay=False))
def check(model: str) -> None:
    """Validate MODEL without solving it."""
    m = _load(model)
    try:
        info = m.check()
    except _core.ModelError as exc:
        _report_model_error(exc, model)
    except _core.InternalError as exc:
        _internal(exc)
    click.echo(
        f"{model}: valid; {info['nodes']} nodes, {info['elements']} elements, {info['dofs']} DOFs "
        f"({info['restrained']} restrained), length {info['length']:g} mm"
    )
    if info["stages"]:
        click.echo(f"construction stages: {', '.join(repr(s) for s in info['stages'])}")
    for note in info["notes"]:
        click.echo(f"derived: {note}")
    try:
        lines = design.report(design.check_model(m))
    except _core.InternalError as exc:
        _internal(exc)
    for line in lines:
        click.echo(line)


@main.command(epilog=EPILOG)
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write to a file instead of stdout.")
def schema(output: str | None) -> None:
    """Print the JSON Schema of the model file."""
    text = _core.schema() + "\n"
    if output is None:
        click.echo(text, nl=False)
        return
    try:
        Path(output).write_text(text, encoding="utf-8")
    except OSError as exc:
        _fail(f"cannot write {output}: {exc.strerror or exc}", "choose a writable path", EXIT_IO)


@main.command(epilog=EPILOG)
@click.option(
    "-o",
    "--output",
    type=click.Path(),
    default="docs",
    show_default=True,
    help="Folder for validation.md and validation/ (figures, CSV, JSON).",
)
@click.option("--force", is_flag=True, help="Replace a previous report in OUTPUT (never other files).")
@click.option(
    "--only",
    "only",
    multiple=True,
    type=click.Choice(_VALIDATION_PROGRAMMES),
    help="Run only this test programme of the suite (repeat for several); implies the suite only.",
)
@click.option(
    "--quick",
    is_flag=True,
    help="The suite's comparisons only (every beam, without the studies and extra checks; CI).",
)
def validate(output: str, force: bool, only: tuple[str, ...], quick: bool) -> None:
    """Run the validation and write the report: the paper's examples (PI4, CTB1), the studies
    (mesh objectivity, stud fracture) and the suite of five test programmes (Chapman &
    Balakrishnan, Viest, Slutter & Driscoll, Sheehan, Suwaed: 22 beams).

    OUTPUT may hold other files; its validation/ and validation.md are replaced only with
    --force and only when slipbeam wrote them.
    """
    from slipbeam.validation import validate as run_all

    try:
        md = run_all(
            output,
            progress=lambda what: click.echo(what, err=True),
            force=force,
            only=only or None,
            quick=quick,
        )
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "nothing was written", EXIT_IO)
    except OSError as exc:
        message = f"cannot write the report to {output}: {exc.strerror or exc}"
        _fail(message, "choose a writable folder", EXIT_IO)
    except _core.ModelError as exc:
        # e.g. a study's run refused before solving because this machine's free memory cannot
        # hold its steps (another large run at the same time): nothing was written
        hint = (
            "a validation model was refused before solving; nothing was written "
            "(for memory: run one validation at a time, or set SLIPBEAM_MEMORY_LIMIT_MB)"
        )
        _fail(str(exc), hint, EXIT_STOPPED)
    except RuntimeError as exc:
        hint = "a validation run did not finish: this is a regression, please report it"
        _fail(str(exc), hint, EXIT_STOPPED)
    click.echo(f"report written to {md}")


@main.command(epilog=EPILOG)
@click.argument("folder", type=click.Path())
@click.option("--force", is_flag=True, help="Replace a previous copy in FOLDER (never other files).")
def examples(folder: str, force: bool) -> None:
    """Copy the example models installed with slipbeam into FOLDER.

    FOLDER is created, or must be empty, or a previous copy (replaced only with --force). Each
    model's comments say what it should show; PI4 and CTB1 hold reconstructed values (marked).
    """
    try:
        written = _examples.copy_to(folder, force=force)
    except _outdir.OutputFolderError as exc:
        _fail(str(exc), "give a new or empty folder (or --force to replace a previous copy)", EXIT_IO)
    except OSError as exc:
        _fail(
            f"cannot write the examples to {folder}: {exc.strerror or exc}",
            "choose a writable folder",
            EXIT_IO,
        )
    click.echo(f"{len(written)} example models written to {folder}:")
    for path in written:
        click.echo(f"  {path.name}")


if __name__ == "__main__":  # pragma: no cover
    main()


main.add_command(sweep_command)
