"""Limits (issue 9, point 6): a model whose stored results would not fit in memory fails at once
with a message naming the field, before any step is solved."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import EXAMPLES

import slipbeam

ROOT = Path(__file__).resolve().parent.parent


def huge() -> dict:
    spec = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").to_dict()
    spec["mesh"] = {"elements_per_span": 20_000}
    spec["analysis"]["steps"] = 1_000_000
    return spec


def test_results_that_cannot_fit_in_memory_are_refused_before_solving() -> None:
    # 20 000 fibre elements × 5 points × ~40 fibres × 17 bytes ≈ 70 MB per step; 10⁶ steps ≈ 200 TB
    with pytest.raises(slipbeam.ModelError) as info:
        slipbeam.Model.from_dict(huge()).check()
    message = str(info.value)
    assert "analysis.steps" in message
    assert "would need about" in message and "TB" not in message  # printed in GB
    assert "use fewer steps (at most about" in message


def test_the_limit_follows_the_available_memory(tmp_path: Path) -> None:
    """PI4 (100 steps × about 60 kB) fits in any machine, but not in 5 MB."""
    model = EXAMPLES / "pi4.toml"
    ok = subprocess.run(
        [sys.executable, "-m", "slipbeam", "check", str(model)], capture_output=True, text=True, timeout=120
    )
    assert ok.returncode == 0, ok.stderr
    small = subprocess.run(
        [sys.executable, "-m", "slipbeam", "check", str(model)],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "SLIPBEAM_MEMORY_LIMIT_MB": "5"},
    )
    assert small.returncode == 3
    assert "analysis.steps: the results of 100 steps would need about" in small.stderr
    assert "Traceback" not in small.stderr


def test_arc_length_counts_its_max_steps() -> None:
    spec = huge()
    spec["analysis"] = {"type": "arc_length", "initial_load_factor": 1000.0, "max_steps": 1_000_000}
    with pytest.raises(slipbeam.ModelError, match=r"analysis\.max_steps"):
        slipbeam.Model.from_dict(spec).check()


def test_a_deeply_nested_document_is_refused_without_a_crash() -> None:
    """100 000 nested lists under a raised recursion limit used to overflow the C stack in the
    JSON encoder (a segmentation fault found by the fuzzer); now refused before any recursion."""
    code = (
        "import sys; sys.setrecursionlimit(1_000_000)\n"
        "import slipbeam\n"
        "x = 1.0\n"
        "for _ in range(100_000): x = [x]\n"
        "try:\n"
        "    slipbeam.Model.from_dict({'title': x})\n"
        "except slipbeam.ModelError as e:\n"
        "    print(e)\n"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "the model is nested more than 64 levels deep" in p.stdout
