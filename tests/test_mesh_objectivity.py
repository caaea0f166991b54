"""Mesh objectivity of the regularised (crack-band) concrete, issue 17: Chapman & Balakrishnan's
A3, whose slab crushes, and the paper's two-span CTB1, each with 8, 16, 32, 64 and 128 elements
per span and otherwise the same model (the models of the report's study,
``slipbeam.validation.objectivity``). The reference is the finest mesh of the same model, which
is what objectivity means. Work = the area under the load–deflection curve (the energy
dissipated plus the small elastic energy left).

What holds (asserted): A3's first peaks (the crushing of its slab: the largest load before the
load first falls 5 % below its running maximum) within 2 % of the finest mesh, and its work
within 5 % up to the deflection every mesh reaches, which lies past the finest mesh's first peak
(the largest loads of the whole paths come later, on the residual branch where the steel
hardens, and are not compared: past the crushing of the slab through its depth the fine meshes
do not follow one path, and whether the 128-element mesh goes on to 200 mm, and how high it
climbs there, depends on the round-off of the linear solver: it stopped at 136 mm with faer's
sparse LU and reaches 200 mm at 447 kN with the band LU of issue 19); CTB1, whose reinforced
slab has tension stiffening in tension and the crack band in compression, reaching 60 mm on
every mesh with its largest load within 2 % and its work within 5 % of the finest mesh; and A3
reaching 200 mm with 64 elements (it stopped after its peak, where the slab of one element has
crushed through its depth, until the Chapman rule took the line search in issue 22; it was a
strict expected failure until then).
docs/validation.md gives the numbers, and those of CTB1 with the crack band of plain concrete in
tension, which stops where the hogging slab cracks.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import pytest
import tomllib

import slipbeam
from slipbeam import _examples
from slipbeam.validation import objectivity
from slipbeam.validation.common import Run

MESHES = objectivity.MESHES
PEAK_TOL = 0.02
WORK_TOL = 0.05


@cache
def reading(name: str, n: int) -> dict[str, Any]:
    model = {"A3": objectivity.a3, "CTB1": objectivity.ctb1}[name](n)
    return objectivity.reading(Run(label=f"{name}, {n}", results=slipbeam.run(model), seconds=0.0))


def test_a3_peaks_and_work_agree_on_every_mesh() -> None:
    fine = reading("A3", MESHES[-1])
    for n in MESHES:
        p = reading("A3", n)["first_peak"]
        assert abs(p / fine["first_peak"] - 1.0) <= PEAK_TOL, (
            f"A3, {n}: first peak {p:.0f} vs {fine['first_peak']:.0f} N"
        )
    common = min(reading("A3", n)["reached"] for n in MESHES)
    peak_at = fine["first_peak_at"]
    assert common > peak_at, f"all reach {common:.1f} mm, before the finest mesh's peak at {peak_at:.1f} mm"
    reference = objectivity.work_to(fine, common)
    for n in MESHES:
        w = objectivity.work_to(reading("A3", n), common)
        assert abs(w / reference - 1.0) <= WORK_TOL, f"A3, {n}: work {w:.0f} vs {reference:.0f} N·mm"


@pytest.mark.parametrize("n", [64])
def test_a3_fine_meshes_reach_the_target(n: int) -> None:
    r = reading("A3", n)
    assert r["completed"], f"stopped at {r['reached']:.1f} mm: {r['ended']}"


def test_a3_coarse_meshes_reach_the_target() -> None:
    for n in (8, 16, 32):
        r = reading("A3", n)
        assert r["completed"], f"A3, {n} elements: stopped at {r['reached']:.1f} mm: {r['ended']}"


def test_ctb1_every_mesh_reaches_the_target_with_the_same_peak_and_work() -> None:
    """CTB1's reinforced slab with tension stiffening (the objectivity model): every mesh reaches
    60 mm, its largest load within 2 % of the finest mesh's and its work to 60 mm within 5 %."""
    fine = reading("CTB1", MESHES[-1])
    for n in MESHES:
        r = reading("CTB1", n)
        assert r["completed"], f"CTB1, {n} elements: stopped at {r['reached']:.1f} mm: {r['ended']}"
    reference = objectivity.work_to(fine, objectivity.CTB1_TARGET_MM)
    for n in MESHES:
        r = reading("CTB1", n)
        assert abs(r["peak"] / fine["peak"] - 1.0) <= PEAK_TOL, f"CTB1, {n}: peak {r['peak']:.0f} N"
        w = objectivity.work_to(r, objectivity.CTB1_TARGET_MM)
        assert abs(w / reference - 1.0) <= WORK_TOL, f"CTB1, {n}: work {w:.0f} vs {reference:.0f} N·mm"


def test_elements_too_long_for_their_fracture_energy_are_noted() -> None:
    """PI4's slab (f_cm = 35, E_cm = 32 000, f_ct = 2.7 MPa) with the default crack band:
    G_F = 73 · 35^0.18 N/m = 0.1391 N/mm, so the tension line is steeper than unloading in
    elements longer than G_F E/f_ct² = 0.1391 · 32 000 / 2.7² = 611 mm; G_fc = 8.8 √35 = 52.06
    N/mm, so the compression line is in elements longer than G_fc E₀/((1 − r²) f_c²) =
    52.06 · 33 600 / (0.96 · 35²) = 1487 mm (E₀ = 1.05 E_cm, r = 0.2). Two elements on each 5 m
    span are 2500 mm long (both noted); twelve are 417 mm (no note)."""
    text = _examples.text("pi4.toml")
    gf, gfc = 73.0 * 35.0**0.18 * 1e-3, 8.8 * 35.0**0.5
    assert 417.0 < gf * 32000.0 / 2.7**2 < gfc * 1.05 * 32000.0 / (0.96 * 35.0**2) < 2500.0
    notes = {}
    for n in (2, 12):
        m = tomllib.loads(text)
        m["layers"]["concrete"]["section"]["material"]["regularisation"] = "crack_band"
        m["mesh"] = {"elements_per_span": n}
        m["analysis"]["target"] = -2.0
        m["analysis"]["steps"] = 2
        notes[n] = [s for s in slipbeam.run(m).notes if s.startswith("crack band:")]
    assert len(notes[2]) == 1 and "tension and compression softening" in notes[2][0], notes[2]
    assert notes[12] == []
