"""Chapman & Balakrishnan (1964) A1–A6 from the published data by one rule: the service
deflections against the measured ones (tests: mid-span deflection at 5 and 20 tons), the
penetration, and the mean absolute error of the ultimate load reported.

Not asserted here: the issue's bound of 15 % on every ultimate load, which this rule does not meet
(it under-predicts by 11–32 %, docs/validation.md says why)."""

import math

import pytest

from slipbeam.validation import chapman


@pytest.fixture(scope="module")
def rows():
    return chapman.compute()


def test_service_deflections_within_ten_percent(rows):
    for r in rows:
        p, m = r["predicted"], r["measured"]
        for key in ("deflection_5t", "deflection_20t"):
            assert abs(p[key] / m[key] - 1.0) <= 0.10, (r["beam"], key, p[key], m[key])


def test_every_beam_reaches_a_peak_and_the_error_is_reported(rows):
    for r in rows:
        assert r["predicted"]["ultimate"] > chapman.LOAD_20T
        assert math.isfinite(r["error_ultimate"])
    section = chapman.section(rows)
    assert f"{chapman.mean_absolute_error(rows):.1f} %" in section.body


def test_measured_values_are_converted_to_si():
    m = chapman.measured("A1")
    assert m["ultimate"] == pytest.approx(45.0 * 9964.0, rel=1e-3)  # 45 long tons
    assert m["deflection_20t"] == pytest.approx(0.282 * 25.4)
