"""EN 1992-1-1 Table 3.1 through the binding (the core's one copy, used by the validation studies):
the printed values of C30/37 (f_cm = 38 MPa: E_cm = 33 GPa, f_ctm = 2.9 MPa, ε_c1 = 2.2 ‰,
ε_cu1 = 3.5 ‰) and of C70/85 (f_cm = 78: E_cm = 41 GPa, f_ctm = 4.6 MPa, ε_c1 = 2.7 ‰,
ε_cu1 = 2.8 ‰), to the table's rounding; a strength that is not positive is refused."""

import pytest

from slipbeam import _core


@pytest.mark.parametrize(
    ("fcm", "ecm", "fctm", "eps_c1", "eps_cu1"),
    [(38.0, 33e3, 2.9, 2.2e-3, 3.5e-3), (78.0, 41e3, 4.6, 2.7e-3, 2.8e-3)],
)
def test_printed_table_values(fcm, ecm, fctm, eps_c1, eps_cu1):
    t = _core.ec2_table_3_1(fcm)
    assert t["fck"] == fcm - 8.0
    assert t["Ecm"] == pytest.approx(ecm, abs=500.0)  # printed in GPa, to 1
    assert t["fctm"] == pytest.approx(fctm, abs=0.05)
    assert t["eps_c1"] == pytest.approx(eps_c1, abs=0.05e-3)
    assert t["eps_cu1"] == pytest.approx(eps_cu1, abs=0.05e-3)


@pytest.mark.parametrize("fcm", [0.0, -30.0, float("nan"), float("inf")])
def test_a_strength_that_is_not_positive_is_refused(fcm):
    with pytest.raises(_core.ModelError, match="fcm must be a finite number > 0 MPa"):
        _core.ec2_table_3_1(fcm)
