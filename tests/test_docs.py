"""The documentation runs as written, and the generated reference is current.

* Every ```python block of docs/tutorial.md and docs/howto/*.md is executed, in order, one
  namespace per file, in a temporary working directory holding a copy of the examples (made by
  the file's own `slipbeam examples examples` if it has one; so the relative paths of the text
  work and the outputs land there); the blocks state their checks
  as assertions (references: closed forms, statics, hand formulas; see each file).
* ```sh blocks: every `slipbeam ...` line runs (as `python -m slipbeam ...`) and must exit 0;
  `pip ...` lines are skipped; any other command is an error (the docs show only what is tested).
* A ```text block right after a python or sh block is output: each of its lines (but `...`)
  must be a line of what that block printed (the last command, for sh).
* docs/builder.md is run by tests/test_builder.py (test_builder_how_to_runs), not here.
* docs/reference.md is exactly the text generated from the schema (python -m slipbeam._reference).
"""

from __future__ import annotations

import contextlib
import doctest
import io
import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import matplotlib
import pytest

import slipbeam
from slipbeam import _examples, _reference

matplotlib.use("Agg")

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
RUN_FILES = [DOCS / "tutorial.md", *sorted((DOCS / "howto").glob("*.md"))]
FENCE = re.compile(r"^```([\w-]*)[^\n]*\n(.*?)^```[ \t]*$", re.S | re.M)


def blocks(path: Path) -> list[tuple[str, str, int]]:
    """(language, code, line number) of every fenced block of a Markdown file."""
    text = path.read_text(encoding="utf-8")
    return [(m.group(1), m.group(2), text.count("\n", 0, m.start()) + 1) for m in FENCE.finditer(text)]


def run_sh(code: str, where: str, cwd: Path) -> str:
    """Runs the `slipbeam` lines of a sh block; returns the stdout of the last one."""
    out = ""
    env = dict(os.environ, MPLBACKEND="Agg")
    for line in code.splitlines():
        words = shlex.split(line, comments=True)
        if not words or words[0] == "pip":
            continue
        assert words[0] == "slipbeam", f"{where}: only `slipbeam` and `pip` commands are run: {line!r}"
        p = subprocess.run(
            [sys.executable, "-m", "slipbeam", *words[1:]],
            capture_output=True,
            text=True,
            cwd=cwd,
            env=env,
            check=False,
        )
        assert p.returncode == 0, f"{where}: `{line}` exited with {p.returncode}:\n{p.stdout}\n{p.stderr}"
        out = p.stdout
    return out


def check_output(expected: str, printed: str, where: str) -> None:
    lines = {line.rstrip() for line in printed.splitlines()}
    for line in expected.splitlines():
        if line.strip() and line.strip() not in ("...", "…"):
            assert line.rstrip() in lines, f"{where}: printed output has no line {line!r}:\n{printed}"


@pytest.mark.parametrize("path", RUN_FILES, ids=[p.relative_to(DOCS).as_posix() for p in RUN_FILES])
def test_doc_runs(path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    found = blocks(path)
    assert any(lang == "python" for lang, _, _ in found), f"{path.name}: no python block"
    if not any(lang == "sh" and "slipbeam examples examples" in code for lang, code, _ in found):
        _examples.copy_to(tmp_path / "examples")  # as `slipbeam examples examples` does
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": "__doc__"}
    printed: str | None = None
    for lang, code, line in found:
        where = f"{path.relative_to(ROOT)}:{line}"
        if lang == "python":
            buffer = io.StringIO()
            with contextlib.redirect_stdout(buffer):
                exec(compile(code, where, "exec"), namespace)
            printed = buffer.getvalue()
        elif lang == "sh":
            printed = run_sh(code, where, tmp_path)
        elif lang == "text" and printed is not None:
            check_output(code, printed, where)
            printed = None
        else:
            printed = None


def test_howtos_exist() -> None:
    names = {p.stem for p in RUN_FILES}
    assert {"tutorial", "continuous-beam", "stud-layout", "connector-models", "solution-control"} <= names


def test_reference_is_current() -> None:
    """docs/reference.md is the generated text; regenerate with
    `python -m slipbeam._reference > docs/reference.md`."""
    committed = (DOCS / "reference.md").read_text(encoding="utf-8")
    assert committed == _reference.reference(), "docs/reference.md is stale: regenerate it"


def test_reference_docstring_examples() -> None:
    failures, tried = doctest.testmod(_reference)
    assert tried >= 3 and failures == 0


def test_reference_covers_every_key() -> None:
    """Every key of every table of the schema has a row, and the schema is the committed one."""
    schema = json.loads(slipbeam._core.schema())
    assert schema == json.loads((ROOT / "schema" / "model.schema.json").read_text(encoding="utf-8"))
    text = _reference.reference(schema)
    tables = [schema, *schema["$defs"].values()]
    tables += [v for d in schema["$defs"].values() for v in d.get("oneOf", []) if "properties" in v]
    for table in tables:
        for key in table.get("properties", {}):
            assert f"| `{key}` |" in text, key


def test_reference_links_resolve() -> None:
    """Every in-page link of the reference points at one of its headings (GitHub anchors)."""
    text = (DOCS / "reference.md").read_text(encoding="utf-8")
    slugs = [_reference._slug(h) for h in re.findall(r"^#+ (.+)$", text, re.M)]
    anchors = set(slugs)
    assert len(anchors) == len(slugs), "two headings with the same anchor"
    links = set(re.findall(r"\]\(#([^)]+)\)", text))
    assert links and links <= anchors, sorted(links - anchors)


def test_docs_link_each_other() -> None:
    head = (DOCS / "model-file.md").read_text(encoding="utf-8").split("\n## ", 1)[0]
    assert "(reference.md)" in head
    assert "(model-file.md)" in (DOCS / "reference.md").read_text(encoding="utf-8").split("\n## ", 1)[0]
    tutorial = (DOCS / "tutorial.md").read_text(encoding="utf-8")
    for p in RUN_FILES[1:]:
        assert f"(howto/{p.name})" in tutorial, p.name
