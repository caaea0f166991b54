"""The one runner of the validation studies: reads a study file (``validation/studies/*.toml``,
the format is ``docs/validation-studies.md``), runs its runs, evaluates its values and builds its
report :class:`~slipbeam.validation.common.Section` (text, figures, CSV tables, numbers).

Everything is read through :mod:`importlib.resources` from the installed package (the study
files and the model files they name), so ``slipbeam validate`` works from a wheel. :func:`load`
checks every field and expression before anything runs and raises :class:`StudyError` naming the
file and the field; an expression that fails while the study runs is reported the same way.
``python -m slipbeam.validation.runner STUDY.toml`` runs a study file from anywhere (while
writing one; or ``... runner ctb1``, a packaged study) and prints its numbers as JSON.
"""

from __future__ import annotations

import copy
import importlib
import json
import sys
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from slipbeam import _examples
from slipbeam.model import Model
from slipbeam.validation import common, expr
from slipbeam.validation.common import Figure, Run, Section

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

PACKAGE = "slipbeam.validation"


class StudyError(ValueError):
    """A study file that cannot be read, has a wrong field or an expression that fails (the
    message names the file and the field)."""


def _event_load(rn: Run, kinds: Sequence[str] = (), layer: str | None = None) -> float:
    hits = [
        e["load_factor"]
        for e in rn.results.events
        if any(e["kind"].startswith(k) for k in kinds) or (layer is not None and e["layer"] == layer)
    ]
    return min(hits) if hits else float("inf")


def _event_deflection(rn: Run, x: float, kinds: Sequence[str]) -> float:
    """The deflection under ``x`` [mm] at the step of the first event of one of ``kinds`` (+∞
    when none occurs): read at the step, so it holds past a peak where the load is not
    monotonic."""
    steps = [e["step"] for e in rn.results.events if any(e["kind"].startswith(k) for k in kinds)]
    if not steps:
        return float("inf")
    w, _ = common.load_deflection(rn.results, x)
    return float(w[min(steps) + 1])


def _deflection_at(rn: Run, x: float, load: float) -> float:
    w, lam = common.load_deflection(rn.results, x)
    return float(np.interp(load, lam, w))


def _gap(rn: Run, xs: np.ndarray, step: int = -1) -> np.ndarray:
    r = rn.results
    return np.array([r.deflection(x, step, "steel") - r.deflection(x, step, "concrete") for x in xs])


def _path_rows(runs: list[Run], x: float) -> list[list[Any]]:
    rows: list[list[Any]] = []
    for rn in runs:
        w, lam = common.load_deflection(rn.results, x)
        rows += [[rn.label, float(a), float(b)] for a, b in zip(w, lam, strict=True)]
    return rows


#: The measurements every study may call (docs/validation-studies.md lists them); ``rn`` is a
#: run, ``x`` the position of the load–deflection path [mm] (the steel node nearest it).
MEASURES: dict[str, Callable[..., Any]] = {
    "linspace": np.linspace,
    "arange": np.arange,
    "amin": lambda a: float(np.min(a)),
    "amax": lambda a: float(np.max(a)),
    "max_rel_diff": lambda a, b: float(np.abs(a / b - 1.0).max()),
    "load_deflection": lambda rn, x: common.load_deflection(rn.results, x),
    "load_at": lambda rn, x, w: common.load_at(rn.results, x, w),
    "first_event": _event_load,
    "deflection_at": _deflection_at,
    "event_deflection": _event_deflection,
    "load_factor": lambda rn: rn.results.load_factor,
    "peak_step": lambda rn: int(np.argmax(rn.results.load_factor)),
    "node_values": lambda rn, field, step=-1: rn.results.node_values(field, step),
    "point_x": lambda rn: rn.results.point_x,
    "point_values": lambda rn, field, step=-1: rn.results.point_values(field, step),
    "gap_along": _gap,
    "nodal_penetration": lambda rn: common.nodal_penetration(rn.results),
    "sampled_penetration": lambda rn: float(rn.results.max_penetration.max()),
    "path_rows": _path_rows,
}


# ------------------------------------------------------------------------- reading and checking


@dataclass(frozen=True)
class Study:
    """A checked study file: ``doc`` is its content as read (see the format), ``source`` names
    it in messages."""

    name: str
    source: str
    doc: dict[str, Any]

    @property
    def title(self) -> str:
        """The section heading (and the key of the study in ``numbers.json``)."""
        return str(self.doc["title"])


def resource_text(relative: str) -> str:
    """A file of the package ``slipbeam.validation`` (``models/fracture_beam.toml``), or an
    installed example (``examples/pi4.toml``), as text."""
    if relative.startswith("examples/"):
        try:
            return _examples.text(relative.removeprefix("examples/"))
        except FileNotFoundError as exc:
            raise StudyError(f"{relative}: {exc}") from None
    node = resources.files(PACKAGE)
    for part in relative.split("/"):
        node = node.joinpath(part)
    try:
        return node.read_text("utf-8")
    except OSError:
        raise StudyError(f"{relative}: no such file in the package {PACKAGE}") from None


def names() -> list[str]:
    """The packaged studies (``studies/*.toml``) in their ``order``."""
    found = [p.name[:-5] for p in resources.files(PACKAGE).joinpath("studies").iterdir()]
    studies = [load(n) for n in found if not n.startswith((".", "_"))]
    return [s.name for s in sorted(studies, key=lambda s: (s.doc["order"], s.name))]


def load(name: str) -> Study:
    """The packaged study ``name`` (``studies/<name>.toml``), checked."""
    if not name.replace("_", "").isalnum():
        raise StudyError(f"{name!r} is not a study name")
    return parse(resource_text(f"studies/{name}.toml"), f"studies/{name}.toml", name)


def load_file(path: str | Path) -> Study:
    """A study file outside the package (while writing one); the files it names come from the
    package."""
    p = Path(path)
    try:
        text = p.read_text("utf-8")
    except OSError as exc:
        raise StudyError(f"{p}: cannot read: {exc.strerror or exc}") from None
    return parse(text, str(p), p.stem)


_ANY = object
_TOP = {
    "title": (str, True),
    "short": (str, True),
    "order": (int, True),
    "about": (str, False),
    "model": (dict, True),
    "python": (dict, False),
    "constants": (dict, False),
    "references": (list, False),
    "runs": (list, True),
    "values": (dict, False),
    "numbers": (list, True),
    "figures": (list, False),
    "csv": (list, False),
    "report": (dict, True),
}
_MODEL = {"file": (str, False), "function": (str, False)}
_REFERENCE = {"name": (str, True), "value": (_ANY, True), "source": (str, True)}
_RUN = {
    "id": (str, True),
    "label": (str, True),
    "each": (str, False),
    "from": (str, False),
    "model": (str, False),
    "args": (dict, False),
    "set": (dict, False),
    "must_complete": (bool, False),
}
_TEXT = {"text": (str, True), "each": (str, False), "when": (str, False), "otherwise": (str, False)}
_FIGURE = {
    "name": (str, True),
    "caption": (str, True),
    "xlabel": (str, True),
    "ylabel": (str, True),
    "legend": (dict, False),
    "xticks": (str, False),
    "series": (list, True),
}
_SERIES = {
    "kind": (str, False),
    "each": (str, False),
    "x": (str, False),
    "y": (str, True),
    "label": (str, False),
    "style": (dict, False),
}
_CSV = {"name": (str, True), "header": (list, True), "rows": (str, True)}
SERIES_KINDS = ("line", "hline", "bar")


def _check(obj: Any, where: str, fields: dict[str, tuple[Any, bool]]) -> None:
    if not isinstance(obj, dict):
        raise StudyError(f"{where}: expected a table, got {type(obj).__name__}")
    for key in obj:
        if key not in fields:
            raise StudyError(f"{where}: unknown field {key!r} (known: {', '.join(fields)})")
    for key, (kind, required) in fields.items():
        if key not in obj:
            if required:
                raise StudyError(f"{where}: missing field {key!r}")
        elif not isinstance(obj[key], kind) or (isinstance(obj[key], bool) and kind is int):
            got = type(obj[key]).__name__
            raise StudyError(f"{where}: {key}: expected {kind.__name__}, got {got}")


def _expr(text: str, where: str, template: bool = False) -> None:
    try:
        for e in expr.placeholders(text) if template else [text]:
            expr.check(e)
    except expr.ExprError as exc:
        raise StudyError(f"{where}: {exc}") from None


def _each(text: str, where: str) -> None:
    _expr(f"[0 for {text}]", f"{where}: each")


def _fields(obj: dict[str, Any], keys: tuple[str, ...], where: str) -> None:
    for k in keys:
        if k in obj:
            _templates(obj[k], f"{where}: {k}")


def _templates(value: Any, where: str) -> None:
    if isinstance(value, str):
        _expr(value, where, template=True)
    elif isinstance(value, dict):
        for k, v in value.items():
            _templates(v, f"{where}.{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _templates(v, f"{where}[{i}]")


def parse(text: str, source: str, name: str = "study") -> Study:
    """Reads and checks a study file given as ``text`` (``source`` names it in messages)."""
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise StudyError(f"{source}: not valid TOML: {exc}") from None
    _check(doc, source, _TOP)
    _check(doc["model"], f"{source}: model", _MODEL)
    if ("file" in doc["model"]) == ("function" in doc["model"]):
        raise StudyError(f"{source}: model: give exactly one of 'file' (a model file) or 'function'")
    seen: dict[str, str] = {}

    def define(key: str, where: str) -> None:
        if not key.isidentifier() or key in expr.FUNCTIONS or key in MEASURES or key == "runs":
            raise StudyError(f"{where}: {key!r} is not a free name (an identifier not used by the runner)")
        if key in seen:
            raise StudyError(f"{where}: {key!r} is already {seen[key]}")
        seen[key] = where.partition(": ")[2]

    for key, target in doc.get("python", {}).items():
        define(key, f"{source}: python.{key}")
        if not isinstance(target, str) or not target.startswith("slipbeam.") or ":" not in target:
            raise StudyError(f"{source}: python.{key}: expected 'slipbeam.module:name', got {target!r}")
    for key in doc.get("constants", {}):
        define(key, f"{source}: constants.{key}")
    for i, ref in enumerate(doc.get("references", [])):
        _check(ref, f"{source}: references[{i}]", _REFERENCE)
        define(ref["name"], f"{source}: references[{i}] {ref['name']!r}")
    single: set[str] = set()
    for i, run in enumerate(doc["runs"]):
        where = f"{source}: runs[{i}]"
        _check(run, where, _RUN)
        where += f" {run['id']!r}"
        if "from" in run and run["from"] not in single:
            raise StudyError(f"{where}: from: {run['from']!r} is not an earlier run (not a group)")
        if ("model" in run or "args" in run) and "function" not in doc["model"]:
            raise StudyError(f"{where}: model, args: only for a study whose [model] is a function")
        define(run["id"], where)
        if "each" in run:
            _each(run["each"], where)
            if len(expr.loop_names(run["each"])) != 1:
                raise StudyError(f"{where}: each: a group of runs loops over one name ('n in MESHES')")
        else:
            single.add(run["id"])
        _fields(run, ("label", "args", "set"), where)
    for key, value in doc.get("values", {}).items():
        where = f"{source}: values.{key}"
        define(key, where)
        if isinstance(value, str):
            _expr(value, where)
            continue
        _check(value, where, _TEXT)
        if "each" in value:
            _each(value["each"], where)
        if "when" in value:
            _expr(value["when"], f"{where}: when")
        _fields(value, ("text", "otherwise"), where)
    for key in doc["numbers"]:
        if key not in seen:
            raise StudyError(f"{source}: numbers: {key!r} is not a value, constant or reference of the study")
    files: set[str] = set()
    for i, fig in enumerate(doc.get("figures", [])):
        where = f"{source}: figures[{i}]"
        _check(fig, where, _FIGURE)
        if fig["name"] in files:
            raise StudyError(f"{where}: name: {fig['name']!r} is used twice")
        files.add(fig["name"])
        if "xticks" in fig:
            _expr(fig["xticks"], f"{where}: xticks")
        for j, s in enumerate(fig["series"]):
            w = f"{where}.series[{j}]"
            _check(s, w, _SERIES)
            if s.get("kind", "line") not in SERIES_KINDS:
                raise StudyError(f"{w}: kind: {s['kind']!r} is not one of {', '.join(SERIES_KINDS)}")
            if s.get("kind", "line") != "hline" and "x" not in s:
                raise StudyError(f"{w}: missing field 'x'")
            if "each" in s:
                _each(s["each"], w)
            for k in ("x", "y"):
                if k in s:
                    _expr(s[k], f"{w}: {k}")
            _fields(s, ("label", "style"), w)
        _fields(fig, ("caption",), where)
    for i, table in enumerate(doc.get("csv", [])):
        _check(table, f"{source}: csv[{i}]", _CSV)
        if table["name"] in files:
            raise StudyError(f"{source}: csv[{i}]: name: {table['name']!r} is used twice")
        files.add(table["name"])
        _expr(table["rows"], f"{source}: csv[{i}]: rows")
    _check(doc["report"], f"{source}: report", {"text": (str, True)})
    _fields(doc["report"], ("text",), f"{source}: report")
    return Study(name, source, doc)


# ------------------------------------------------------------------------- running


def _fill(value: Any, ns: dict[str, Any]) -> Any:
    """``value`` with every string in it taken as a template (:func:`expr.value_of`)."""
    if isinstance(value, str):
        return expr.value_of(value, ns)
    if isinstance(value, dict):
        return {k: _fill(v, ns) for k, v in value.items()}
    if isinstance(value, list):
        return [_fill(v, ns) for v in value]
    return value


def _import(target: str) -> Any:
    module, _, attr = target.partition(":")
    try:
        return getattr(importlib.import_module(module), attr)
    except (ImportError, AttributeError) as exc:
        raise StudyError(f"{target}: cannot import: {exc}") from None


class Evaluation:
    """One evaluation of a study: :meth:`run` runs its analyses (in the file's order) and
    evaluates its values; ``ns`` then holds every name of the study (constants, references,
    runs, values) for expressions, ``runs`` every run in order."""

    def __init__(self, study: Study) -> None:
        self.study = study
        d = study.doc
        self.ns: dict[str, Any] = {**MEASURES, **{k: _import(v) for k, v in d.get("python", {}).items()}}
        self.ns.update(d.get("constants", {}))
        self.ns.update({r["name"]: r["value"] for r in d.get("references", [])})
        self.runs: list[Run] = []
        self._base: dict[str, Any] | None = None

    @contextmanager
    def _at(self, where: str) -> Iterator[None]:
        """Reports an expression that fails inside as a :class:`StudyError` naming the field."""
        try:
            yield
        except expr.ExprError as exc:
            raise StudyError(f"{self.study.source}: {where}: {exc}") from None

    def _one(self, decl: dict[str, Any], ns: dict[str, Any]) -> Run:
        model = self.study.doc["model"]
        if "from" in decl:
            spec = copy.deepcopy(self.ns[decl["from"]].spec)
        elif "file" in model:
            if self._base is None:
                self._base = Model.from_toml(resource_text(model["file"])).to_dict()
            spec = self._base
        else:
            spec = _import(decl.get("model", model["function"]))(**_fill(decl.get("args", {}), ns))
        changes = _fill(decl.get("set", {}), ns)
        label = expr.render(decl["label"], ns)
        rn = common.run(label, common.variant(spec, **changes), decl.get("must_complete", True))
        self.runs.append(rn)
        return rn

    def run(self) -> Evaluation:
        """Runs every analysis and evaluates every value of the study; returns itself."""
        for decl in self.study.doc["runs"]:
            with self._at(f"runs {decl['id']!r}"):
                if "each" in decl:
                    (name,) = expr.loop_names(decl["each"])
                    loops = list(expr.iterate(decl["each"], self.ns))
                    self.ns[decl["id"]] = {inner[name]: self._one(decl, inner) for inner in loops}
                else:
                    self.ns[decl["id"]] = self._one(decl, self.ns)
        self.ns["runs"] = self.runs
        for key, value in self.study.doc.get("values", {}).items():
            with self._at(f"values.{key}"):
                self.ns[key] = self._value(value)
        return self

    def _value(self, v: str | dict[str, Any]) -> Any:
        if isinstance(v, str):
            return expr.evaluate(v, self.ns)
        if "when" in v and not expr.evaluate(v["when"], self.ns):
            return expr.render(v.get("otherwise", ""), self.ns)
        if "each" in v:
            return "\n".join(expr.render(v["text"], i) for i in expr.iterate(v["each"], self.ns))
        return expr.render(v["text"], self.ns)

    def numbers(self) -> dict[str, Any]:
        """The study's numbers (``numbers`` of the file, in its order)."""
        return {k: self.ns[k] for k in self.study.doc["numbers"]}

    def _figure(self, i: int, fig: dict[str, Any]) -> Figure:
        items = []
        for j, s in enumerate(fig["series"]):
            with self._at(f"figures[{i}].series[{j}]"):
                for ns in expr.iterate(s["each"], self.ns) if "each" in s else [self.ns]:
                    style = _fill(s.get("style", {}), ns)
                    if "label" in s:
                        style["label"] = expr.render(s["label"], ns)
                    x = expr.evaluate(s["x"], ns) if "x" in s else None
                    items.append((s.get("kind", "line"), x, expr.evaluate(s["y"], ns), style))
        with self._at(f"figures[{i}]"):
            ticks = expr.evaluate(fig["xticks"], self.ns) if "xticks" in fig else None
            caption = expr.render(fig["caption"], self.ns)

        def draw(ax: Any) -> None:
            for kind, x, y, style in items:
                if kind == "hline":
                    ax.axhline(y, **style)
                elif kind == "bar":
                    ax.bar(x, y, **style)
                else:
                    ax.plot(x, y, **style)
            if ticks is not None:
                ax.set_xticks(*ticks)
            ax.set_xlabel(fig["xlabel"])
            ax.set_ylabel(fig["ylabel"])
            if "legend" in fig:
                ax.legend(**fig["legend"])

        return Figure(fig["name"], caption, draw)

    def section(self) -> Section:
        """The report section: the rendered report text, the figures, CSV tables and numbers."""
        d = self.study.doc
        with self._at("report: text"):
            body = expr.render(d["report"]["text"], self.ns)
        figures = [self._figure(i, f) for i, f in enumerate(d.get("figures", []))]
        tables = {}
        for i, t in enumerate(d.get("csv", [])):
            with self._at(f"csv[{i}]: rows"):
                tables[t["name"]] = (t["header"], expr.evaluate(t["rows"], self.ns))
        return Section(self.study.title, body, figures, tables, self.numbers())


def evaluate(name: str) -> Evaluation:
    """The packaged study ``name``, run (every analysis and value)."""
    return Evaluation(load(name)).run()


def findings(name: str) -> dict[str, Any]:
    """The numbers of the packaged study ``name`` (what ``numbers.json`` holds of it)."""
    return evaluate(name).numbers()


def sections(progress: Callable[[str], None] = lambda _: None) -> list[Section]:
    """Runs every packaged study and returns its report sections, in their order."""
    out = []
    for name in names():
        study = load(name)
        progress(f"running {study.doc['short']}")
        out.append(Evaluation(study).run().section())
    return out


def main(argv: list[str] | None = None) -> int:
    """``python -m slipbeam.validation.runner STUDY``: checks and runs a study (a file, or the
    name of a packaged one: ``ctb1``) and prints its numbers as JSON; a wrong field is reported
    in one line (exit status 2)."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m slipbeam.validation.runner STUDY.toml|NAME", file=sys.stderr)
        return 2
    try:
        study = load_file(args[0]) if args[0].endswith(".toml") else load(args[0])
        numbers = Evaluation(study).run().numbers()
    except StudyError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    from slipbeam.validation.report import jsonable

    print(json.dumps(jsonable(numbers), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
