"""The validation suite of real tests (issue 22) through ``slipbeam validate --quick``, run once
from a folder outside the repository: the report, its figures and tables, and the accuracy
targets asserted on the computed results (``validation/numbers.json``).

The references are the measurements (the programmes' data files); the errors are recomputed
here from the measured and predicted values of each comparison. A target a beam misses is a
finding of the validation, explained in the report's discussion of its programme: it is listed
in ``MISSES`` with that reason and marked as a strict expected failure, so it fails the moment the
prediction changes (better or worse) and the list must be revisited. No target is loosened.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import slipbeam
from slipbeam.validation import chapman, sheehan, slutter, suite, suwaed, viest

BEAMS = {
    "chapman": chapman.BEAMS,
    "viest": viest.BEAMS,
    "slutter": slutter.BEAMS,
    "sheehan": sheehan.BEAMS,
    "suwaed": suwaed.BEAMS,
}

#: (programme, beam, target) → the finding that explains the miss (see the report's discussions).
SHEAR = (
    "the Euler–Bernoulli model leaves out the web's shear deflection (12.7–18.2 % of these beams' "
    "deflection; added by hand, B7, B9, B11, B12 come within −0.6 to +5.8 % while the four that pass "
    "fall to −10 to −13 %: natural bond, not modelled, offsets it there)"
)
MISSES = {
    (
        "viest",
        "B21W",
        "stiffness",
    ): "the push-out specimen kept its natural bond: its law is 2.4 × stiffer than "
    "the connector stiffness the bulletin derived from the beam",
    ("slutter", "B4-S1", "stiffness"): SHEAR + "; loads hung through web holes of unstated size",
    ("slutter", "B7-S1", "stiffness"): SHEAR,
    ("slutter", "B9-S1", "stiffness"): SHEAR,
    ("slutter", "B11", "stiffness"): SHEAR,
    ("slutter", "B12", "stiffness"): SHEAR,
    ("viest", "B21W", "ultimate"): "the test ended when butt welds of the slab bars fractured, a failure the "
    "model cannot show",
    (
        "chapman",
        "A5",
        "ultimate",
    ): "the crushing slab's dissipation under the load plate (crack band over one "
    "element) and the studs' strength above the push-out values are not known from the data",
    ("suwaed", "FBSC-beam", "ultimate"): "the cycle-1 peak is a lower bound (unloaded, not failed), and "
    "over the same deflection the model carries 7 % less: the bolts' friction above the fit's 72 kN "
    "(the test's ends did not slip to ~500 kN·m) and slab–flange friction are not in the model",
    ("all", "all", "ultimate_mean"): "B21W (+33 %) and A5 (−17 %) above",
    (
        "sheehan",
        "DISCCO-11.2m",
        "stiffness",
    ): "the test beam is softer than full interaction by hand at 3 kN/m² "
    "with 0.017 mm of end slip: a softness the data do not explain (concrete modulus, bedding, cycling)",
}
_SHEEHAN_SOFT = "the test beam is softer than the model from the first level on (see the stiffness finding)"
_SHEEHAN_BOND = (
    "bond and friction at low load: the test's end slips are 0.017–0.30 mm, the model's studs slip by "
    "their push-out stiffness from the first load"
)
for _q in ("5", "7.5", "10", "12", "15", "18"):
    MISSES[("sheehan", f"deflection q = {_q} kN/m²", "level")] = _SHEEHAN_SOFT
for _q in ("3", "5", "7.5"):
    MISSES[("sheehan", f"slip q = {_q} kN/m²", "level")] = _SHEEHAN_BOND
MISSES[("sheehan", "slip q = 12 kN/m²", "level")] = (
    "the model's studs leave their elastic branch later than the test's (−19 %)"
)
MISSES[("sheehan", "slip q = 18 kN/m²", "level")] = (
    "the test's studs were past their 6 mm slip capacity in the failure cycle; the rule's never fracture"
)


def _cases(target):
    out = []
    for prog, beams in BEAMS.items():
        for b in beams:
            reason = MISSES.get((prog, b, target))
            marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
            out.append(pytest.param(prog, b, marks=marks, id=f"{prog}-{b}"))
    return out


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    cwd = tmp_path_factory.mktemp("suite")
    env = {**os.environ, "PYTHONPATH": str(Path(slipbeam.__file__).resolve().parents[1])}
    out = subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", "validate", "--quick", "-o", "report"],
        capture_output=True,
        text=True,
        check=False,
        cwd=cwd,
        env=env,
    )
    assert out.returncode == 0, out.stderr
    folder = cwd / "report"
    numbers = json.loads((folder / "validation" / "numbers.json").read_text())
    return folder, numbers


def _beams(numbers, prog):
    return numbers[f"Suite: {suite.programme(prog).title}"]["beams"]


def _comparisons(numbers, prog, beam, quantity):
    return [c for c in _beams(numbers, prog)[beam]["comparisons"] if c["quantity"] == quantity]


def _error(c):
    assert c["predicted"] is not None, f"{c['quantity']} {c['level']}: not reached by the model"
    return (c["predicted"] - c["measured"]) / c["measured"]


def test_the_report_holds_every_programme_with_its_figures_and_tables(report):
    folder, numbers = report
    text = (folder / "validation.md").read_text()
    for p in suite.PROGRAMMES:
        assert f"## Suite: {p.title}" in text
        assert f"](validation/suite_{p.key}_curves.png)" in text
        assert (folder / "validation" / f"suite_{p.key}_curves.png").stat().st_size > 10_000
        assert (folder / "validation" / f"suite_{p.key}.csv").is_file()
        assert "**What limits the agreement.**" in text[text.index(f"## Suite: {p.title}") :]
    assert "](validation/suite_ultimate.png)" in text
    summary = numbers["Validation suite: five test programmes"]
    assert summary["beams"] == sum(len(b) for b in BEAMS.values()) == 22
    assert summary["quick"] is True
    assert "Run time (quick mode, this machine)" in text
    assert not list(folder.glob(".validation*"))


@pytest.mark.parametrize(("prog", "beam"), _cases("run"))
def test_every_beam_runs_to_its_range_or_its_predicted_failure(report, prog, beam):
    b = _beams(report[1], prog)[beam]
    assert b["completed"], b["ended"]


@pytest.mark.parametrize(("prog", "beam"), _cases("stiffness"))
def test_elastic_stiffness_within_10_percent(report, prog, beam):
    cs = _comparisons(report[1], prog, beam, "stiffness")
    assert len(cs) == 1  # every beam of the suite has an elastic curve or service point
    assert abs(_error(cs[0])) <= 0.10


@pytest.mark.parametrize(("prog", "beam"), _cases("ultimate"))
def test_ultimate_within_15_percent(report, prog, beam):
    cs = _comparisons(report[1], prog, beam, "ultimate")
    if not cs:
        assert prog == "slutter"  # the digitisation holds no ultimate loads (the file's caveats)
        return
    (c,) = cs
    if c["lower_bound"]:  # the test was stopped before failure: the model must go beyond
        assert c["predicted"] >= c["measured"]
    else:
        assert abs(_error(c)) <= 0.15


@pytest.mark.xfail(strict=True, reason=MISSES[("all", "all", "ultimate_mean")])
def test_ultimate_mean_absolute_error_at_most_8_percent(report):
    errors = []
    for prog, beams in BEAMS.items():
        for b in beams:
            errors += [
                abs(_error(c)) for c in _comparisons(report[1], prog, b, "ultimate") if not c["lower_bound"]
            ]
    assert len(errors) >= 9
    assert sum(errors) / len(errors) <= 0.08


def _sheehan_levels():
    out = []
    for q in ("deflection", "slip"):
        for level in sheehan.LEVELS:
            reason = MISSES.get(("sheehan", f"{q} {level}", "level"))
            marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
            out.append(pytest.param(q, level, marks=marks, id=f"{q}-{level}"))
    return out


@pytest.mark.parametrize(("quantity", "level"), _sheehan_levels())
def test_sheehan_deflection_and_end_slip_within_15_percent_at_every_level(report, quantity, level):
    (beam,) = sheehan.BEAMS
    cs = [c for c in _comparisons(report[1], "sheehan", beam, quantity) if c["level"] == level]
    assert len(cs) == 1
    assert abs(_error(cs[0])) <= 0.15


def test_the_summary_statistics_are_those_of_the_comparisons(report):
    numbers = report[1]
    stats = numbers["Validation suite: five test programmes"]["stats"]
    for q in suite.QUANTITIES:
        errors = []
        for prog, beams in BEAMS.items():
            for b in beams:
                errors += [
                    abs((c["predicted"] - c["measured"]) / c["measured"])
                    for c in _comparisons(numbers, prog, b, q)
                    if c["predicted"] is not None and not c["lower_bound"]
                ]
        assert stats[q]["n"] == len(errors)
        if errors:
            assert stats[q]["mean_abs"] == pytest.approx(sum(errors) / len(errors), rel=1e-12)
            assert abs(stats[q]["worst"][2]) == pytest.approx(max(errors), rel=1e-12)


def test_an_unknown_programme_is_refused_naming_the_option_and_the_choices(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", "validate", "--only", "nope", "-o", "report"],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
    )
    assert out.returncode == 2
    assert "--only" in out.stderr and "chapman" in out.stderr and "suwaed" in out.stderr
    assert "Traceback" not in out.stderr
    assert not (tmp_path / "report").exists()
    with pytest.raises(ValueError, match="unknown programme 'nope'"):
        slipbeam.validation.validate(tmp_path / "r", only=["nope"])
    assert not (tmp_path / "r").exists()


def test_a_validation_model_refused_for_memory_is_an_error_not_a_traceback(tmp_path):
    env = {
        **os.environ,
        "PYTHONPATH": str(Path(slipbeam.__file__).resolve().parents[1]),
        "SLIPBEAM_MEMORY_LIMIT_MB": "1",
    }
    out = subprocess.run(
        [sys.executable, "-m", "slipbeam.cli", "validate", "--quick", "--only", "suwaed", "-o", "report"],
        capture_output=True,
        text=True,
        check=False,
        cwd=tmp_path,
        env=env,
    )
    assert out.returncode == 1, out.stderr
    assert "error: " in out.stderr and "memory" in out.stderr and "nothing was written" in out.stderr
    assert "Traceback" not in out.stderr
    assert not (tmp_path / "report").exists()
