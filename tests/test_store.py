"""The columnar store of a run (slipbeam.store): the Parquet tables and results.json hold every
result array, ``Results.load(OUTDIR)`` returns the arrays of the live results bit for bit, and
the tables and the xarray view say the same numbers.

Reference: the live ``Results`` of the same run (array_equal, NaN equal to NaN for the times of
a run without time) — PI4 (fibre sections, a smeared connection, contact) and the unshored beam
over 50 years (construction stages, times)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
from conftest import EXAMPLES

import slipbeam
from slipbeam.output import write_results

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def pi4() -> slipbeam.Results:
    return slipbeam.run(EXAMPLES / "pi4.toml")


def same_raw(a: dict, b: dict) -> list[str]:
    """The keys of the core's result dictionaries that differ (value, shape or dtype)."""
    differ = []
    for key in sorted(set(a) | set(b)):
        x, y = a.get(key), b.get(key)
        if isinstance(x, np.ndarray):
            ok = (
                isinstance(y, np.ndarray)
                and x.shape == y.shape
                and x.dtype == y.dtype
                and np.array_equal(x, y, equal_nan=x.dtype.kind == "f")
            )
        elif isinstance(x, list) and x and isinstance(x[0], np.ndarray):
            ok = len(x) == len(y) and all(np.array_equal(p, q) for p, q in zip(x, y, strict=True))
        else:
            ok = x == y
        if not ok:
            differ.append(key)
    return differ


@pytest.mark.parametrize("example", ["pi4", "unshored_50_years"])
def test_a_written_run_reads_back_as_it_was(example, pi4, tmp_path):
    r = pi4 if example == "pi4" else slipbeam.run(EXAMPLES / f"{example}.toml")
    out = write_results(r, tmp_path / "out")
    loaded = slipbeam.Results.load(out)
    assert same_raw(r._raw, loaded._raw) == []
    assert loaded.spec == r.spec
    assert loaded.events == r.events and loaded.stages == r.stages and loaded.work == r.work
    assert loaded.summary_dict() == r.summary_dict()
    assert loaded.summary() == r.summary()
    for kind in ("nodes", "points"):
        for field in slipbeam.results.NODE_FIELDS if kind == "nodes" else slipbeam.results.POINT_FIELDS:
            assert np.array_equal(loaded.history(field, kind), r.history(field, kind))


def test_the_tables_hold_the_arrays_of_the_run(pi4, tmp_path):
    r = pi4
    out = write_results(r, tmp_path / "out")
    doc = json.loads((out / "results.json").read_text())
    assert doc["slipbeam_results"] == 1 and doc["model"] == r.spec
    assert doc["summary"]["peak_load_factor"] == r.summary_dict()["peak_load_factor"]
    tables = {name: pq.read_table(out / entry["file"]).to_pydict() for name, entry in doc["tables"].items()}
    assert tables["steps"]["load_factor"] == r.load_factor.tolist()
    assert tables["steps"]["iterations"] == r.iterations.tolist()
    n_nodes = len(r.x)
    assert len(tables["nodes"]["step"]) == r.n_steps * n_nodes
    for s in (0, 57, r.n_steps - 1):
        rows = slice(s * n_nodes, (s + 1) * n_nodes)
        assert tables["nodes"]["step"][rows] == [s] * n_nodes
        assert tables["nodes"]["slip"][rows] == r.node_values("slip", s).tolist()
        assert tables["points"]["M_b"][s * 60 : (s + 1) * 60] == r.point_values("M_b", s).tolist()
    # fibres: row (step, point, fibre), the concrete's at the peak
    fibers = tables["fibers_concrete"]
    n_p, n_f = len(r.point_x), len(r.fiber_layout("concrete")["y"])
    s = int(np.argmax(r.load_factor))
    block = slice(s * n_p * n_f, (s + 1) * n_p * n_f)
    assert fibers["stress"][block] == r.fiber_values("concrete", "stress", s).reshape(-1).tolist()
    assert fibers["status"][block] == r.fiber_values("concrete", "status", s).astype(int).reshape(-1).tolist()
    assert fibers["point"][block][n_f] == 1 and fibers["fiber"][block][n_f + 2] == 2
    # connectors and contact
    assert tables["connectors"]["slip"][:60] == r.connector_values("slip", 0).tolist()
    n_c = len(r.contact_values("x", 0))
    assert n_c > 0
    assert tables["contact"]["force"][-n_c:] == r.contact_values("force").tolist()
    assert len(tables["residuals"]["residuals"]) == r.n_steps


def test_the_xarray_view_says_the_same(pi4):
    pytest.importorskip("xarray")
    r = pi4
    ds = r.to_xarray()
    assert ds.sizes["step"] == r.n_steps and ds.sizes["node"] == len(r.x)
    assert np.array_equal(ds["v_a"].values, r.history("v_a"))
    assert np.array_equal(ds["point_slip"].values, r.history("slip", "points"))
    assert np.array_equal(ds["stress_steel"].values[5], r.fiber_values("steel", "stress", 5))
    assert np.array_equal(ds["y_concrete"].values, r.fiber_layout("concrete")["y"])
    assert np.array_equal(ds["load_factor"].values, r.load_factor)
    assert np.array_equal(ds["contact_force"].values[-1], r.contact_values("force"))
    assert np.array_equal(ds["connector_shear"].values[3], r.connector_values("shear", 3))
    assert np.array_equal(ds["reaction"].values, r._raw["reactions"])
    # the same view of the results read back
    assert ds.attrs["title"] == r.title


def test_load_says_what_is_wrong_with_a_folder(pi4, tmp_path):
    with pytest.raises(ValueError, match=r"no results\.json, not the output of a slipbeam run"):
        slipbeam.Results.load(tmp_path)
    out = write_results(pi4, tmp_path / "csv", formats=("csv",))
    with pytest.raises(ValueError, match=r"without its Parquet tables \(--format csv\)"):
        slipbeam.Results.load(out)
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "results.json").write_text('{"steps": []}')
    with pytest.raises(ValueError, match="expected slipbeam results of format 1"):
        slipbeam.Results.load(tmp_path / "other")
    with pytest.raises(ValueError, match="unknown table format 'xlsx'"):
        write_results(pi4, tmp_path / "x", formats=("xlsx",))
    assert not (tmp_path / "x").exists()


def test_a_run_that_stores_less_reads_back_and_says_what_it_lacks(pi4, tmp_path):
    """``[output] fields = ["points", "fibers"], every = 7``: the kept steps hold the numbers of
    the complete run (the live ``pi4``), the others none; the tables, the CSV export, the
    loaded results and the xarray view hold the same rows."""
    text = (EXAMPLES / "pi4.toml").read_text()
    thin = slipbeam.Model.from_toml(f'{text}\n[output]\nfields = ["points", "fibers"]\nevery = 7\n').run()
    keep = thin.field_steps
    peak = int(np.argmax(pi4.load_factor))
    events = {e["step"] for e in pi4.events}
    assert {0, 7, 98, peak, pi4.n_steps - 1} | events <= set(keep.tolist())
    assert len(keep) < pi4.n_steps // 3 and thin.tables == ("points", "fibers")
    assert thin.events == pi4.events
    assert np.array_equal(thin.history("v_b"), pi4.history("v_b"))
    assert np.array_equal(thin.history("M_a", "points"), pi4.history("M_a", "points")[keep])
    stress = thin.fiber_values("concrete", "stress", peak)
    assert np.array_equal(stress, pi4.fiber_values("concrete", "stress", peak))
    with pytest.raises(slipbeam.NotStoredError, match=r"step 8 did not keep its field tables.*every = 7"):
        thin.point_values("N_a", 8)
    with pytest.raises(slipbeam.NotStoredError, match="the connectors table was not stored"):
        thin.connector_values("shear")
    out = write_results(thin, tmp_path / "out", formats=("parquet", "csv"))
    loaded = slipbeam.Results.load(out)
    assert same_raw(thin._raw, loaded._raw) == []
    assert np.array_equal(loaded.field_steps, keep) and loaded.tables == thin.tables
    points = pq.read_table(out / "tables" / "points.parquet").to_pydict()
    assert sorted(set(points["step"])) == keep.tolist()
    assert pq.read_table(out / "tables" / "connectors.parquet").num_rows == 0
    assert not (out / "connectors.csv").exists() and not (out / "contact.csv").exists()
    csv_steps = {int(line.split(",")[0]) for line in (out / "points.csv").read_text().splitlines()[1:]}
    assert csv_steps == set(keep.tolist())
    if importlib.util.find_spec("xarray") is not None:
        ds = thin.to_xarray()
        assert np.array_equal(ds["field_step"].values, keep) and ds.sizes["step"] == pi4.n_steps
        assert np.array_equal(ds["M_a"].values, thin.history("M_a", "points"))
        assert "connector_shear" not in ds and "contact_force" not in ds
    assert thin.summary_dict()["peak_step"] == pi4.summary_dict()["peak_step"]
    # the standard figures are drawn from the tables there are
    from slipbeam import plots

    names = {p.stem for p in plots.standard_figures(thin, tmp_path / "figures")}
    assert {"moments", "section_profile", "slip"} <= names and "connector_shear" not in names
