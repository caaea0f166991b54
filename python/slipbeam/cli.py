"""Command line: ``slipbeam run``, ``slipbeam check``, ``slipbeam schema``, ``slipbeam validate``.

Exit codes
----------
0  success
1  the analysis stopped before its target (the converged part is written)
2  usage error (unknown option, missing argument)
3  the model is invalid (message names the field) or a mechanism
4  an output or input file cannot be written or read
70 internal error (a bug: please report it)
"""

from __future__ import annotations

import sys
from pathlib import Path

import click

from slipbeam import _core
from slipbeam.model import Model
from slipbeam.output import write_results

EXIT_STOPPED, EXIT_MODEL, EXIT_IO, EXIT_INTERNAL = 1, 3, 4, 70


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


def _report_model_error(exc: _core.ModelError, path: str) -> None:
    issues = getattr(exc, "issues", None) or [("", str(exc))]
    for where, message in issues:
        click.echo(f"error: {path}: {where + ': ' if where else ''}{message}", err=True)
    text = str(exc)
    if "mechanism" in text:
        hint = "every rigid-body motion must be restrained by the supports"
    elif "cannot read" in text:
        hint = "check the file name and that it is a UTF-8 text file"
    else:
        hint = "`slipbeam schema` prints the model format; examples/ has complete models"
    click.echo(f"hint: {hint}", err=True)
    sys.exit(EXIT_MODEL)


EPILOG = """\b
Examples:
  slipbeam run examples/newmark.toml -o out/newmark
  slipbeam check examples/newmark.toml
  slipbeam schema > model.schema.json
  slipbeam validate -o docs
Units: N, mm, MPa. Exit codes: 0 ok, 1 stopped early, 2 usage, 3 invalid model, 4 file error.
"""


@click.group(epilog=EPILOG)
@click.version_option(_core.__version__, prog_name="slipbeam")
def main() -> None:
    """slipbeam: composite beams in partial interaction (slip and uplift)."""


@main.command(epilog=EPILOG)
@click.argument("model", type=click.Path(dir_okay=False))
@click.option("-o", "--output", "outdir", type=click.Path(file_okay=False), help="Folder for the results.")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["csv", "json", "both"]),
    default="both",
    show_default=True,
    help="Table format of the results.",
)
@click.option("-q", "--quiet", is_flag=True, help="Print nothing but errors.")
def run(model: str, outdir: str | None, fmt: str, quiet: bool) -> None:
    """Run MODEL (.toml or .json) and write the results to OUTPUT."""
    m = _load(model)
    try:
        results = m.run()
    except _core.ModelError as exc:
        _report_model_error(exc, model)
    except _core.InternalError as exc:
        _fail(str(exc), "this is a bug in slipbeam: please report it with the model file", EXIT_INTERNAL)
    if outdir is not None:
        formats = ("csv", "json") if fmt == "both" else (fmt,)
        try:
            written = write_results(results, outdir, formats)
        except OSError as exc:
            _fail(f"cannot write {outdir}: {exc.strerror or exc}", "choose a writable output folder", EXIT_IO)
        if not quiet:
            click.echo(f"results written to {written}")
    if not quiet:
        click.echo(results.summary())
    if not results.completed:
        _fail(
            f"the analysis stopped early: {results.stopped}",
            f"{results.n_steps} converged steps are kept; try more steps or check the model",
            EXIT_STOPPED,
        )


@main.command(epilog=EPILOG)
@click.argument("model", type=click.Path(dir_okay=False))
def check(model: str) -> None:
    """Validate MODEL without solving it."""
    m = _load(model)
    try:
        info = m.check()
    except _core.ModelError as exc:
        _report_model_error(exc, model)
    click.echo(
        f"{model}: valid; {info['nodes']} nodes, {info['elements']} elements, {info['dofs']} DOFs "
        f"({info['restrained']} restrained), length {info['length']:g} mm"
    )
    for note in info["notes"]:
        click.echo(f"derived: {note}")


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
    type=click.Path(file_okay=False),
    default="docs",
    show_default=True,
    help="Folder for validation.md and validation/ (figures, CSV, JSON).",
)
def validate(output: str) -> None:
    """Run PI4, CTB1 and Chapman & Balakrishnan A1–A6 and write the validation report."""
    from slipbeam.validation import validate as run_all

    try:
        md = run_all(output, progress=lambda what: click.echo(what, err=True))
    except OSError as exc:
        message = f"cannot write the report to {output}: {exc.strerror or exc}"
        _fail(message, "choose a writable folder", EXIT_IO)
    except RuntimeError as exc:
        hint = "a validation run did not finish: this is a regression, please report it"
        _fail(str(exc), hint, EXIT_STOPPED)
    click.echo(f"report written to {md}")


if __name__ == "__main__":  # pragma: no cover
    main()
