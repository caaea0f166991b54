"""The documentation site builds without a warning, with the Python API reference.

`python -m mkdocs build --strict` (mkdocs.yml at the root): every page of docs/ in the nav,
every link and anchor resolving (mkdocs.yml's `validation:` makes each of these a warning, and
`--strict` fails on warnings), and no warning of griffe or mkdocstrings on the docstrings of the
API page (docs/api.md). The site is written to a temporary folder, not to site/. The tools are
in the test extras (mkdocs, mkdocs-material, mkdocstrings[python]).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, subprocess.CompletedProcess[str]]:
    out = tmp_path_factory.mktemp("site")
    # Material's notice of its end of life is printed on every build: not a build warning
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")
    p = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    return out, p


def test_site_builds_without_warnings(site: tuple[Path, subprocess.CompletedProcess[str]]) -> None:
    out, p = site
    log = p.stdout + p.stderr
    assert p.returncode == 0, f"mkdocs build --strict exited with {p.returncode}:\n{log}"
    warnings = [line for line in log.splitlines() if "WARNING" in line or "ERROR" in line]
    assert not warnings, "mkdocs build printed:\n" + "\n".join(warnings)
    assert (out / "index.html").is_file()


def test_every_page_is_built(site: tuple[Path, subprocess.CompletedProcess[str]]) -> None:
    out, _ = site
    docs = ROOT / "docs"
    for page in sorted(docs.rglob("*.md")):
        rel = page.relative_to(docs).with_suffix("")
        html = out / "index.html" if rel.as_posix() == "index" else out / rel / "index.html"
        assert html.is_file(), f"{page.relative_to(ROOT)}: no page {html.relative_to(out)}"


def test_api_page_documents_the_public_api(site: tuple[Path, subprocess.CompletedProcess[str]]) -> None:
    out, _ = site
    html = (out / "api" / "index.html").read_text(encoding="utf-8")
    for name in [
        "slipbeam.Model",
        "slipbeam.Model.from_file",
        "slipbeam.Model.run",
        "slipbeam.Results",
        "slipbeam.Results.deflection",
        "slipbeam.ModelError",
        "slipbeam.builder.Beam",
        "slipbeam.builder.concrete_ec2",
        "slipbeam.design.sagging",
        "slipbeam.sweep.Sweep",
        "slipbeam.sweep.run_sweep",
        "slipbeam.sections.get",
        "slipbeam.studs.ec4",
    ]:
        assert f'id="{name}"' in html, f"api page: {name} is not documented"
    # a docstring's text, parsed (numpy style): the Parameters of Model.run
    assert "Called after every converged increment" in html
    # the maths of the theory is handed to MathJax
    theory = (out / "theory" / "index.html").read_text(encoding="utf-8")
    assert 'class="arithmatex"' in theory
