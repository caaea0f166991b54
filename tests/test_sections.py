"""The section catalogue from Python (``slipbeam.sections``): every family there, lookups by any
spelling, the errors, and spot values against published tables typed in by hand — IPE200 from
``../shared/data/ipe.md``, W21×50 from the AISC Design Examples' Example I.1 (A = 14.7 in²,
I_x = 984 in⁴, Z_x = 110 in³; the catalogue's W table is ArcelorMittal's, which rounds the
dimensions to millimetres: within 0.5 %). Every row against its own table through the fibre
model: ``crates/slipbeam-core/tests/fibre_sections_catalogue.rs``."""

from pathlib import Path

import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam import sections

IN = 25.4  # mm, exact (a reference of its own, not slipbeam.units)


def test_every_family_is_there():
    counts = {f: len(sections.names(f)) for f in sections.FAMILIES}
    assert counts == {"IPE": 18, "HEA": 24, "HEB": 24, "HEM": 24, "W": 290, "UB": 107, "UC": 46}
    assert len(sections.names()) == sum(counts.values())
    for name in ["IPE80", "IPE600", "HEA1000", "HEB1000", "HEM1000", "W1100x400x607", "UC152x152x23"]:
        assert name in sections.names()
    table = sections.table("HEB")
    assert list(table.index) == sections.names("HEB")
    assert table.loc["HEB300", "Wpl_y"] == sections.get("HEB300").Wpl_y


def test_published_values():
    ipe = sections.get("IPE200")
    assert (ipe.A, ipe.Iy, ipe.Wpl_y) == (2848.0, 1.943e7, 2.206e5)  # ../shared/data/ipe.md
    w = sections.get("W21x50")
    assert w.name == "W530x165x74" and w.alias == "W21x50"
    assert w.A == pytest.approx(14.7 * IN**2, rel=5e-3)
    assert w.Iy == pytest.approx(984.0 * IN**4, rel=5e-3)
    assert w.Wpl_y == pytest.approx(110.0 * IN**3, rel=5e-3)
    assert "structuralcodes" in w.source and "Blue Book" in sections.get("UB457x191x67").source


@pytest.mark.parametrize("spelling", ["UB457x191x67", "ub 457 × 191 × 67", "UB457X191X67", " UB 457*191*67"])
def test_any_spelling(spelling):
    assert sections.get(spelling).name == "UB457x191x67"


def test_w_shapes_by_each_name():
    """ArcelorMittal's metric designation, the US one, and AISC's metric depth × mass."""
    assert sections.get("W310x310x97") == sections.get("W12x65") == sections.get("W310x97")


def test_errors_name_the_field():
    closest = r"name: unknown section 'IPE 410'.*closest: IPE450, IPE400"
    with pytest.raises(slipbeam.ModelError, match=closest):
        sections.get("IPE 410")
    # the hints look at the US aliases too (W12x65 is W310x310x97)
    with pytest.raises(slipbeam.ModelError, match=r"closest: .*W310x310x97"):
        sections.get("W12x66")
    with pytest.raises(slipbeam.ModelError, match="name: expected a section designation"):
        sections.get(400)  # type: ignore[arg-type]
    with pytest.raises(slipbeam.ModelError, match="family: expected one of IPE, HEA"):
        sections.names("HE")


def test_a_catalogue_section_builds_a_model():
    """PI4 on a US W shape with a flange material of its own, from the catalogue row."""
    m = slipbeam.Model.from_file(EXAMPLES / "pi4.toml").to_dict()
    steel = {"type": "steel_bilinear", "E": 200000.0, "fy": 345.0, "Eh": 1000.0}
    flange = dict(steel, fy=380.0)
    m["layers"]["steel"]["section"] = sections.get("W16x40").to_spec(steel, flange_material=flange)
    assert slipbeam.Model.from_dict(m).check()["elements"] == 12
    m["layers"]["steel"]["section"]["name"] = "W16x41"
    with pytest.raises(slipbeam.ModelError, match=r"layers.steel.section.name: unknown section \"W16x41\""):
        slipbeam.Model.from_dict(m).check()


def test_the_docs_page_runs():
    """Every Python block of docs/sections.md executes as written."""

    text = (Path(__file__).resolve().parent.parent / "docs" / "sections.md").read_text(encoding="utf-8")
    blocks = [b.split("```", 1)[0] for b in text.split("```python\n")[1:]]
    assert blocks
    namespace: dict = {}
    for i, code in enumerate(blocks):
        exec(compile(code, f"docs/sections.md block {i + 1}", "exec"), namespace)
    assert namespace["s"].name == "W530x165x74"


def test_docstring_examples_of_sections_and_units():
    """The examples in the docstrings of slipbeam.sections and slipbeam.units."""
    import doctest

    from slipbeam import units

    for module in (sections, units):
        failures, tried = doctest.testmod(module)
        assert tried >= 3 and failures == 0, module.__name__
    assert units.kip == pytest.approx(4448.2216152605) and units.ksi == pytest.approx(6.894757293)
    assert 100 * units.kN_per_m == 100.0 and 1 * units.kNm == 1e6
