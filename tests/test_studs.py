"""Stud strength formulas from Python: theory.md §4.6 worked numbers (d = 19, d_h = 32 mm,
f_c = 30, f_u = 450 MPa) to 4 digits, the EC4 α branch, and invalid inputs rejected."""

import math

import pytest

import slipbeam
from slipbeam import studs


def test_worked_numbers():
    assert studs.kim(19.0, 450.0) / 1e3 == pytest.approx(92.50, abs=0.005)
    assert studs.ec4(19.0, 100.0, 450.0, 30.0, 32837.0) / 1e3 == pytest.approx(102.07, abs=0.005)
    ec = 4700.0 * math.sqrt(30.0)
    assert studs.aashto(19.0, 30.0, ec, 450.0) / 1e3 == pytest.approx(124.58, abs=0.005)
    assert studs.aci_pullout(19.0, 32.0, 30.0) / 1e3 == pytest.approx(174.96, abs=0.005)


def test_ec4_alpha_branch_and_gamma():
    concrete = 0.29 * 0.9 * 20.0**2 * math.sqrt(25.0 * 31000.0)  # h_sc/d = 3.5: α = 0.9
    assert studs.ec4(20.0, 70.0, 450.0, 25.0, 31000.0) == pytest.approx(concrete, rel=1e-12)
    assert studs.ec4(20.0, 70.0, 450.0, 25.0, 31000.0, 1.25) == pytest.approx(concrete / 1.25)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: studs.ec4(20.0, 50.0, 450.0, 25.0, 31000.0), "h_sc: EN 1994-1-1 needs h_sc/d ≥ 3"),
        (lambda: studs.ec4(20.0, 100.0, 550.0, 25.0, 31000.0), "fu: EN 1994-1-1 limits f_u to 500 MPa"),
        (lambda: studs.kim(-19.0, 450.0), "d: must be a finite number > 0"),
        (lambda: studs.aci_pullout(19.0, 18.0, 30.0), "dh: the head"),
    ],
)
def test_invalid_inputs(call, message):
    with pytest.raises(slipbeam.ModelError, match=message):
        call()
