"""Shared fixtures: paths of the repository."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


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

    spec = slipbeam.Model.from_file(root / "examples" / "pi4.toml").to_dict()
    spec["analysis"].update(steps=20, target=-20.0)
    spec["connection"].update(connection)
    return spec
