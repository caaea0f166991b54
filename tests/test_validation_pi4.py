"""The paper's PI4 findings (§3.1), asserted on the computed results of the validation study
(reconstructed inputs, `shared/data/pi4.md`). References: the paper's statements; the converged
reference is the locking-free element with 48 elements, itself checked against 48 DB elements.

Where the reconstructed inputs make the paper's qualitative claim quantitatively different, the
bound here is the measured one and the report says so: the 2-element DB mesh is 2.8 % stiffer in
the elastic range (slip locking; the locking-free element with 2 elements is within 1 %), and 12
DB elements stay within 2.2 % (16 within 2 %)."""

import pytest

from slipbeam.validation import pi4


@pytest.fixture(scope="module")
def found():
    return pi4.findings(pi4.compute())


def test_all_meshes_agree_in_the_elastic_range(found):
    for n in (4, 8, 12, 16):
        assert found["elastic_max_difference"][n] <= 0.01, n
    # the 2-element DB mesh differs by slip locking only: the locking-free element agrees
    assert found["elastic_max_difference"][2] <= 0.03
    assert found["locking_free_2_elastic_difference"] <= 0.01


def test_coarse_db_mesh_is_too_stiff_beyond_yield(found):
    assert found["db2_minus_reference_beyond_yield_min"] > 0.0


def test_db_mesh_converges_to_the_reference(found):
    diff = [found["max_difference"][n] for n in pi4.MESHES]
    assert diff == sorted(diff, reverse=True), diff
    assert found["max_difference"][12] <= 0.025
    assert found["max_difference"][16] <= 0.02
    assert found["db48_vs_reference"] <= 0.005


def test_coupled_and_uncoupled_agree_while_the_connectors_are_elastic(found):
    assert found["connectors_elastic_until_mm"] > found["steel_yield_mm"]
    assert found["coupled_vs_uncoupled_elastic"] <= 0.01


def test_penetration_within_tolerance_in_every_run(found):
    for label, pen in found["nodal_penetration_mm"].items():
        assert pen <= 1e-3 * (1 + 1e-9), label
