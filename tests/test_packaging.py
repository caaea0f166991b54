"""The version is set in one place, the workspace's Cargo.toml, and every other place reads it:
the package metadata (pyproject's dynamic version, filled by maturin), ``slipbeam.__version__``
(the extension's CARGO_PKG_VERSION) and the changelog's heading of it."""

import sys

import slipbeam
from tests.conftest import ROOT

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib


def test_one_version():
    cargo = tomllib.loads((ROOT / "Cargo.toml").read_text(encoding="utf-8"))
    version = cargo["workspace"]["package"]["version"]
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert slipbeam.__version__ == version
    assert f"\n## {version}\n" in (ROOT / "CHANGELOG.md").read_text(encoding="utf-8")
