"""The study files of the validation (``python/slipbeam/validation/studies/*.toml``) and their
runner: every packaged file is read and checked; a wrong field or expression is refused before
anything runs, with a message naming the file and the field; the expressions are a closed subset
of Python (no imports, methods or private attributes); the packaged data are found through
importlib.resources, from any working directory."""

import json
import os
import subprocess
import sys
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

import slipbeam
from slipbeam.validation import expr, runner
from slipbeam.validation.runner import StudyError

PI4 = resources.files("slipbeam.validation").joinpath("studies", "pi4.toml").read_text("utf-8")


def test_every_packaged_study_is_read_and_checked():
    assert runner.names() == ["pi4", "ctb1", "chapman", "objectivity", "fracture"]  # in their `order`
    for name in runner.names():
        study = runner.load(name)
        assert study.source == f"studies/{name}.toml"
        for ref in study.doc.get("references", []):
            assert ref["source"].strip(), (name, ref["name"])  # every published value names its source
        for target in study.doc.get("python", {}).values():
            assert target.startswith("slipbeam.validation.")


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("order = 1\n", 'order = "1"\n', "studies/pi4.toml: order: expected int, got str"),
        ("order = 1\n", 'order = 1\ncolour = "red"\n', "studies/pi4.toml: unknown field 'colour'"),
        ('short = "PI4"\n', "", "studies/pi4.toml: missing field 'short'"),
        ('file = "examples/pi4.toml"', 'function = "x:y"\nfile = "m"', "model: give exactly one of"),
        ('id = "db_fine"', 'id = "db_fine"\nmesh = 3', "runs[2]: unknown field 'mesh'"),
        ('id = "db_fine"', 'id = "db"', "runs[2] 'db': 'db' is already runs[0] 'db'"),
        (
            'from = "reference"',
            'from = "db"',
            "runs[6] 'at_load_reference': from: 'db' is not an earlier run",
        ),
        (
            'each = "n in MESHES"',
            'each = "n, k in MESHES"',
            "runs[0] 'db': each: a group of runs loops over one name",
        ),
        (
            'label = "DB, {{ n }} elements"',
            'label = "DB, {{ n. }} elements"',
            "runs[0] 'db': label: 'n.': not an expression",
        ),
        (
            'ref = "load_at(reference, MID, GRID)"',
            'ref = "reference.__class__"',
            "values.ref: 'reference.__class__': the private attribute",
        ),
        (
            'ref = "load_at(reference, MID, GRID)"',
            "ref = \"open('x').read()\"",
            "values.ref: \"open('x').read()\": a call of",
        ),
        (
            'ref = "load_at(reference, MID, GRID)"',
            'ref = "lambda: 1"',
            "values.ref: 'lambda: 1': Lambda is not",
        ),
        (
            'ref = "load_at(reference, MID, GRID)"',
            'ref = "2 ** 3"',
            "values.ref: '2 ** 3': Pow is not allowed",
        ),
        ('ref = "load_at(', 'max = "load_at(', "values.max: 'max' is not a free name"),
        ("mesh_rows = { each", "mesh_rows = { colour = 1, each", "values.mesh_rows: unknown field 'colour'"),
        ('"elastic_limit_mm", "steel', '"elastic_limit", "steel', "numbers: 'elastic_limit' is not a value"),
        ('x = "point_x(r)"', 'x = "point_x(r"', "figures[2].series[0]: x: 'point_x(r': not an expression"),
        (
            '{ kind = "hline"',
            '{ kind = "dots"',
            "figures[3].series[1]: kind: 'dots' is not one of line, hline, bar",
        ),
        ('name = "pi4_load_deflection"', "name = 3", "csv[0]: name: expected str, got int"),
        ("{{ mesh_rows }}", "{{ mesh_rows[0 }}", "report: text: 'mesh_rows[0': not an expression"),
        ("[[references]]\nname", "[python]\nx = 'os:system'\n\n[[references]]\nname", "python.x: expected"),
        ('name = "pi4_coupled"', 'name = "pi4_mesh"', "figures[1]: name: 'pi4_mesh' is used twice"),
        ("title = ", "title = [", "studies/pi4.toml: not valid TOML"),
    ],
)
def test_a_wrong_field_is_refused_naming_the_file_and_the_field(old, new, message):
    assert old in PI4
    with pytest.raises(StudyError) as err:
        runner.parse(PI4.replace(old, new, 1), "studies/pi4.toml")
    assert message in str(err.value)


def test_a_failing_expression_is_reported_with_its_field(tmp_path):
    """A value that fails while the study runs names the file and the value; the rest of the
    file (one run of the packaged PI4 model, a few steps) has run by then."""
    text = """
title = "t"
short = "t"
order = 9
numbers = ["bad"]
[model]
file = "examples/pi4.toml"
[[runs]]
id = "a"
each = "n in [2]"
label = "DB, {{ n }} elements"
set = { "mesh.elements_per_span" = "{{ n }}", "analysis.steps" = 2, "analysis.target" = -1.0 }
[values]
label = "a[2].label"
bad = "a[2].results"
[report]
text = "{{ label }}"
"""
    path = tmp_path / "mine.toml"
    path.write_text(text)
    with pytest.raises(StudyError) as err:
        runner.Evaluation(runner.load_file(path)).run()
    assert f"{path}: values.bad: 'a[2].results': no attribute 'results' on Run" in str(err.value)
    path.write_text(text.replace('"a[2].results"', '"1"'))
    body = runner.Evaluation(runner.load_file(path)).run().section().body
    assert body == "DB, 2 elements"  # the run's label from its template


def test_expressions_are_a_closed_subset_of_python():
    ns = {"d": {"a": 1.5, "b": None}, "xs": [1, 2, 3], "g": np.linspace(0.0, 1.0, 5)}
    assert expr.evaluate("d.a * 2 + d['a']", ns) == 4.5
    assert expr.evaluate("{k: v for k, v in zip(['x', 'y'], xs)} | {'z': 0}", ns) == {"x": 1, "y": 2, "z": 0}
    assert expr.evaluate("[x for x in xs if x > 1 and x != 3]", ns) == [2]
    assert expr.evaluate("f'{d.a:.2f} and {len(xs)}'", ns) == "1.50 and 3"
    assert expr.evaluate("'none' if d.b is None else 'some'", ns) == "none"
    assert list(expr.evaluate("g[g <= 0.5]", ns)) == [0.0, 0.25, 0.5]  # an array comparison masks
    assert expr.evaluate("1 < 2 < 3", ns) is True
    for bad in (
        "__import__('os')",  # an unknown name
        "xs.append(4)",  # a method
        "d.__class__",  # a private attribute
        "(x := 1)",  # an assignment
        "[*xs]",  # unpacking
        "f'{xs!r}'",  # a conversion
        "open('/etc/passwd')",
        "getattr(d, 'a')",
    ):
        with pytest.raises(expr.ExprError):
            expr.evaluate(bad, ns)


def test_templates_format_and_keep_types():
    ns = {"x": 0.02804, "n": 12, "none": None, "d": {"a": 1}}
    assert expr.render("{{ 100 * x | .2f }} % of {{ n }}", ns) == "2.80 % of 12"
    assert expr.render("| {{ none }} | {{ n | +d }} |", ns) == "| — | +12 |"
    assert expr.value_of("{{ n }}", ns) == 12  # a single placeholder keeps its type
    assert expr.value_of("n = {{ n }}", ns) == "n = 12"
    assert expr.render("{{ d | {'b': 2} }}", ns) == "{'a': 1, 'b': 2}"  # | not a format: an operator
    with pytest.raises(expr.ExprError, match="cannot format"):
        expr.render("{{ 'text' | .2f }}", ns)


def _outside_env() -> dict[str, str]:
    """The environment of a subprocess that imports this slipbeam from a folder outside the
    repository (the package's parent on PYTHONPATH, absolute)."""
    return {**os.environ, "PYTHONPATH": str(Path(slipbeam.__file__).resolve().parents[1])}


def test_runner_reads_the_packaged_study_from_outside_the_repository(tmp_path):
    """The study file, the model file it names and the runner's own data come through
    importlib.resources: run from an empty folder, CTB1 gives the paper's findings."""
    p = subprocess.run(
        [sys.executable, "-m", "slipbeam.validation.runner", "ctb1"],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
        env=_outside_env(),
    )
    assert p.returncode == 0, p.stderr
    numbers = json.loads(p.stdout)
    assert numbers["elastic_difference"] <= 0.01  # the paper: the two models agree while elastic
    assert all(pen <= 1e-3 * (1 + 1e-9) for pen in numbers["nodal_penetration_mm"].values())
    assert list(tmp_path.iterdir()) == []  # nothing written where it ran


def test_runner_reports_a_wrong_study_file_in_one_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(PI4.replace("order = 1", 'order = "first"'))
    p = subprocess.run(
        [sys.executable, "-m", "slipbeam.validation.runner", str(bad)],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
        env=_outside_env(),
    )
    assert p.returncode == 2
    assert p.stderr == f"error: {bad}: order: expected int, got str\n"
