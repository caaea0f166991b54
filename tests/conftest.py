"""Shared fixtures: paths of the repository."""

import importlib.util
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "python" / "slipbeam" / "examples"
"""The example models installed with the package (``slipbeam examples DIR`` copies them)."""


@pytest.fixture
def root() -> Path:
    return ROOT


@pytest.fixture
def newmark_spec() -> dict:
    """The Newmark worked example (theory.md §8.4) as a dict, 16 quadratic elements."""
    return newmark_dict(16)


def newmark_dict(elements: int) -> dict:
    """The Newmark worked example (theory.md §8.4) as a dict on ``elements`` elements."""
    return {
        "title": "Newmark",
        "beam": {"spans": [5000.0]},
        "layers": {
            "steel": {"h": 200.0, "section": {"type": "elastic", "E": 210000.0, "A": 8446.0, "I": 2.313e8}},
            "concrete": {
                "h": 50.0,
                "section": {"type": "elastic", "E": 30000.0, "A": 80000.0, "I": 800 * 100**3 / 12},
            },
        },
        "connection": {"shear": {"type": "linear", "k": 100.0}, "uplift": {"type": "linear", "k": 1e6}},
        "supports": [{"x": 0.0, "type": "pin"}, {"x": 5000.0, "type": "roller"}],
        "loads": [{"type": "point", "x": 2500.0, "fy": -100e3}],
        "mesh": {"elements_per_span": elements},
    }


def pi4_spec(root: Path, **connection: object) -> dict:
    """examples/pi4.toml to 20 mm in 20 steps, with ``connection`` keys changed."""
    import slipbeam

    spec = slipbeam.Model.from_file(root / "python" / "slipbeam" / "examples" / "pi4.toml").to_dict()
    spec["analysis"].update(steps=20, target=-20.0)
    spec["connection"].update(connection)
    return spec


#: Ways of running the command line with its standard streams disturbed (see :func:`launch`).
STREAMS = ["no-stdin", "no-stdout", "no-stderr", "full-stdout"]


def launch(args: list[str], stream: str, cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess:
    """``python -m slipbeam ARGS`` with one standard stream closed (``no-stdin``, ``no-stdout``,
    ``no-stderr``: the descriptor is closed before Python starts) or stdout on ``/dev/full``."""
    closed = {"no-stdin": 0, "no-stdout": 1, "no-stderr": 2}.get(stream)
    cmd = [sys.executable, "-m", "slipbeam", *args]
    if closed is not None:
        boot = f"import os, sys; os.close({closed}); os.execv(sys.executable, {cmd!r})"
        cmd = [sys.executable, "-c", boot]
    stdout: object = subprocess.PIPE
    if stream == "full-stdout":
        stdout = open("/dev/full", "w")
    try:
        return subprocess.run(
            cmd, stdout=stdout, stderr=subprocess.PIPE, text=True, cwd=cwd, timeout=timeout, check=False
        )
    finally:
        if stream == "full-stdout":
            stdout.close()  # type: ignore[attr-defined]


def opensees_bench() -> ModuleType:
    """``bench/opensees_pi4.py`` as a module (its PI4-size model and the OpenSeesPy loader),
    loaded once."""
    if "opensees_pi4" in sys.modules:
        return sys.modules["opensees_pi4"]
    spec = importlib.util.spec_from_file_location("opensees_pi4", ROOT / "bench" / "opensees_pi4.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["opensees_pi4"] = module
    spec.loader.exec_module(module)
    return module
