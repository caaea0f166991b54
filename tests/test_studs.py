"""Stud strength formulas from Python: theory.md §4.6 worked numbers (d = 19, d_h = 32 mm,
f_c = 30, f_u = 450 MPa) to 4 digits, the EC4 α branch, and invalid inputs rejected."""

import math
import subprocess
import sys

import pytest
from conftest import EXAMPLES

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


def test_strengths_derived_from_the_stud_geometry_are_reported(tmp_path):
    """PI4 example with `du`/`vu` replaced by the stud geometry (d = 19, d_h = 32, h = 100 mm,
    f_u = 450, f_c = 30 MPa; slab E_cm = 32 000 MPa): EC4 α = 1, min(0.8·450·283.53,
    0.29·19²·√(30·32 000)) = min(102.07, 102.57) kN; ACI 1.4·8·520.72·30 = 174.96 kN."""
    m = slipbeam.Model.from_file(EXAMPLES / "pi4.toml")
    spec = m.to_dict()
    spec["connection"]["shear"].pop("du")
    spec["connection"]["uplift"].pop("vu")
    spec["connection"]["studs"]["stud"] = {"d": 19.0, "dh": 32.0, "h": 100.0, "fu": 450.0, "fc": 30.0}
    info = slipbeam.Model.from_dict(spec).check()
    assert len(info["notes"]) == 2
    du = float(info["notes"][0].split("=")[1].split()[0])
    vu = float(info["notes"][1].split("=")[1].split()[0])
    assert du / 1e3 == pytest.approx(102.07, abs=0.005)
    assert vu / 1e3 == pytest.approx(174.96, abs=0.005)
    path = tmp_path / "pi4_studs.json"
    path.write_text(slipbeam.Model.from_dict(spec).to_json())
    cmd = [sys.executable, "-m", "slipbeam.cli", "check", str(path)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert out.returncode == 0, out.stderr
    assert "derived: connection.shear.du = 102070 N per stud from EN 1994-1-1" in out.stdout
