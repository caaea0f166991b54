"""Parametric sweeps and Monte Carlo (slipbeam.sweep, `slipbeam sweep`).

Reference values are independent of the sweep code: the Newmark (1951) closed form
(w(L/2) = 4.129711 mm, |s(0)| = 0.4873976 mm at P = 100 kN; the FE model with k_v = 1e6 is within
0.1 %), linearity of the elastic model in the load, direct `Model.run()` of the same spec, and the
closed forms of the distributions (moments, medians, quantiles).
"""

from __future__ import annotations

import csv
import itertools
import json
import math
import statistics
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from conftest import EXAMPLES

import slipbeam
from slipbeam.output import summary_document
from slipbeam.sweep import (
    OUTPUTS,
    LogNormal,
    Normal,
    Sweep,
    SweepError,
    Uniform,
    format_path,
    parse_path,
    run_sweep,
    summary_fields,
    sweep_command,
)

ROOT = Path(__file__).resolve().parent.parent
NEWMARK = EXAMPLES / "newmark.toml"
PI4 = EXAMPLES / "pi4.toml"
W_MID, S_END = 4.129711, 0.4873976


def newmark_sweep(parameters, method="grid", **kw) -> Sweep:
    return Sweep(NEWMARK, parameters, method=method, **kw)


def write_sweep(folder: Path, text: str, model: Path = NEWMARK) -> Path:
    path = folder / "sweep.toml"
    path.write_text(f"model = {json.dumps(str(model))}\n{text}", encoding="utf-8")
    return path


# ---- sampling ----------------------------------------------------------------------------------


def test_grid_is_the_cartesian_product_first_parameter_slowest():
    fy, k = [-50e3, -100e3, -150e3], [50.0, 100.0]
    s = newmark_sweep([{"path": "loads.0.fy", "values": fy}, {"path": "connection.shear.k", "values": k}])
    assert s.n_runs == 6
    got = [(row["loads.0.fy"], row["connection.shear.k"]) for row in s.samples()]
    assert got == list(itertools.product(fy, k))
    assert [row["run"] for row in s.samples()] == list(range(6))
    spec = s.model_spec(3)  # (-100e3, 100.0)
    assert spec["loads"][0]["fy"] == -100e3 and spec["connection"]["shear"]["k"] == 100.0


def test_list_pairs_the_values():
    s = newmark_sweep(
        [{"path": "loads[0].fy", "values": [-1e3, -2e3]}, {"path": "connection.shear.k", "values": [10, 20]}],
        method="list",
    )
    assert [(r["loads[0].fy"], r["connection.shear.k"]) for r in s.samples()] == [(-1e3, 10), (-2e3, 20)]


def test_paths_in_both_notations_and_missing_tables_from_the_defaults():
    assert parse_path("loads.0.fy") == parse_path("loads[0].fy") == ("loads", 0, "fy")
    assert format_path(("supports", 1, "x")) == "supports[1].x"
    # newmark.toml has no [analysis]: the table comes with its defaults (load control)
    s = newmark_sweep([{"path": "analysis.newton.max_iterations", "values": [3]}])
    analysis = s.model_spec(0)["analysis"]
    assert analysis["type"] == "load_control" and analysis["newton"]["max_iterations"] == 3
    assert run_sweep(s, backend="serial").rows[0]["status"] == "completed"


def lhs_sweep(n: int, seed: int | None) -> Sweep:
    return newmark_sweep(
        [
            {"path": "loads.0.fy", "distribution": {"type": "normal", "mean": -100e3, "std": 10e3}},
            {"path": "connection.shear.k", "distribution": {"type": "lognormal", "median": 100, "cov": 0.3}},
            {
                "path": "layers.steel.section.E",
                "distribution": {"type": "uniform", "low": 2e5, "high": 2.2e5},
            },
        ],
        method="lhs",
        samples=n,
        seed=seed,
    )


def test_seeds_make_samples_reproducible():
    a, b, c = lhs_sweep(30, 7), lhs_sweep(30, 7), lhs_sweep(30, 8)
    assert a.samples() == b.samples()
    assert a.samples() == a.samples()  # drawn once
    assert a.samples() != c.samples()
    # without a seed one is drawn and recorded: the resolved sweep reproduces the samples
    d = lhs_sweep(30, None)
    again = Sweep.from_dict(d.to_dict())
    assert d.seed == again.seed and d.samples() == again.samples()
    r1 = newmark_sweep([{"path": "loads.0.fy", "distribution": {"type": "normal", "mean": 1, "std": 1}}],
                       method="random", samples=5, seed=3)  # fmt: skip
    r2 = Sweep.from_dict(r1.to_dict(inline_model=True))
    assert r1.samples() == r2.samples()


def test_latin_hypercube_has_one_sample_per_stratum_in_each_dimension():
    n = 50
    s = lhs_sweep(n, 11)
    for p in s.parameters:
        x = np.array([row[p.name] for row in s.samples()])
        strata = np.floor(p.distribution.cdf(x) * n).astype(int)
        assert sorted(strata) == list(range(n)), p.path


def test_distribution_closed_forms():
    z975 = 1.959963984540054
    assert Normal(240.0, 12.0).ppf(np.array([0.975]))[0] == pytest.approx(240 + 12 * z975, rel=1e-12)
    ln = LogNormal.from_moments(median=240.0, cov=0.07)
    assert ln.sigma == pytest.approx(math.sqrt(math.log(1 + 0.07**2)), rel=1e-14)
    assert ln.median() == pytest.approx(240.0, rel=1e-14)
    assert ln.cdf(np.array([240.0]))[0] == pytest.approx(0.5, abs=1e-14)
    ln_mean = LogNormal.from_moments(mean=240.0, sigma=0.1)
    assert math.exp(ln_mean.mu + ln_mean.sigma**2 / 2) == pytest.approx(240.0, rel=1e-14)
    u = Uniform(2.0, 6.0)
    assert u.ppf(np.array([0.25]))[0] == 3.0 and u.cdf(np.array([5.0]))[0] == 0.75


def test_random_sampling_statistics_match_the_closed_forms():
    n = 2000
    s = newmark_sweep(
        [
            {"path": "loads.0.fy", "distribution": {"type": "normal", "mean": -100e3, "std": 10e3}},
            {"path": "connection.shear.k", "distribution": {"type": "lognormal", "median": 100, "cov": 0.3}},
            {"path": "connection.uplift.k", "distribution": {"type": "lognormal", "mean": 1e6, "cov": 0.2}},
            {
                "path": "layers.steel.section.E",
                "distribution": {"type": "uniform", "low": 2e5, "high": 2.2e5},
            },
        ],
        method="random",
        samples=n,
        seed=2024,
    )
    cols = {p.path: np.array([row[p.name] for row in s.samples()]) for p in s.parameters}
    fy = cols["loads.0.fy"]  # standard errors: σ/√n for the mean, σ/√(2n) for the std
    assert abs(fy.mean() + 100e3) < 4 * 10e3 / math.sqrt(n)
    assert abs(fy.std(ddof=1) - 10e3) < 4 * 10e3 / math.sqrt(2 * n)
    k = cols["connection.shear.k"]  # median of a lognormal: se ≈ 1.2533 σ_ln median / √n
    sigma = math.sqrt(math.log(1 + 0.3**2))
    assert abs(np.median(k) - 100) < 4 * 1.2533 * sigma * 100 / math.sqrt(n)
    assert abs(np.log(k).std(ddof=1) - sigma) < 4 * sigma / math.sqrt(2 * n)
    kv = cols["connection.uplift.k"]
    assert abs(kv.mean() - 1e6) < 4 * 0.2 * 1e6 / math.sqrt(n)
    assert abs(kv.std(ddof=1) / kv.mean() - 0.2) < 0.02
    e = cols["layers.steel.section.E"]
    assert e.min() >= 2e5 and e.max() <= 2.2e5
    assert abs(e.mean() - 2.1e5) < 4 * (2e4 / math.sqrt(12)) / math.sqrt(n)
    assert abs(e.var(ddof=1) - 2e4**2 / 12) < 0.1 * 2e4**2 / 12
    # Latin hypercube: the stratified mean of a normal is far closer than random sampling's
    lhs = lhs_sweep(n, 5)
    fy_lhs = np.array([row["loads.0.fy"] for row in lhs.samples()])
    assert abs(fy_lhs.mean() + 100e3) < 0.1 * 10e3 / math.sqrt(n)


# ---- outputs -------------------------------------------------------------------------------------


def test_grid_over_the_load_scales_the_elastic_response_linearly():
    loads = [-50e3, -100e3, -200e3]
    outputs = [
        "peak_load", "final_load", "deflection_at_peak", "final_deflection", "max_slip",
        "slip_at_load:50e3", "deflection_at_load:25e3", "load_at_deflection:1", "completed", "stopped",
        "n_steps", "max_deflection_mm", "end_slips_mm.0", "end_slips_mm[1]", "peak_load_factor", "ended",
    ]  # fmt: skip
    s = newmark_sweep([{"path": "loads.0.fy", "values": loads}], outputs=outputs)
    result = run_sweep(s, backend="serial")
    rows = result.rows
    assert [r["status"] for r in rows] == ["completed"] * 3
    for r, p in zip(rows, loads, strict=True):
        scale = -p / 100e3
        assert r["peak_load"] == pytest.approx(-p, rel=1e-12) and r["final_load"] == r["peak_load"]
        assert r["deflection_at_peak"] == pytest.approx(W_MID * scale, rel=1e-3)
        assert r["deflection_at_peak"] == r["final_deflection"]
        # measured under the load, on the slab (the point load's layer): the steel's within 0.1 %
        assert r["max_deflection_mm"] == pytest.approx(r["deflection_at_peak"], rel=1e-3)
        assert r["max_slip"] == pytest.approx(S_END * scale, rel=2e-3)
        assert r["end_slips_mm.0"] == pytest.approx(-r["max_slip"]) and r["end_slips_mm[1]"] > 0
        # one load step of a linear model: interpolating from the unloaded state is exact
        assert r["slip_at_load:50e3"] == pytest.approx(r["max_slip"] * 50e3 / -p, rel=1e-12)
        assert r["deflection_at_load:25e3"] == pytest.approx(r["deflection_at_peak"] * 25e3 / -p, rel=1e-12)
        assert r["load_at_deflection:1"] == pytest.approx(-p / r["deflection_at_peak"], rel=1e-12)
        assert r["completed"] is True and r["stopped"] is None and r["n_steps"] == 1
        assert r["peak_load_factor"] == 1.0 and r["ended"]
    # linear in the load, to rounding
    d = result.column("deflection_at_peak")
    assert d[1] / d[0] == pytest.approx(2.0, rel=1e-9) and d[2] / d[0] == pytest.approx(4.0, rel=1e-9)
    # an independent check: the same spec run directly
    direct = slipbeam.Model.from_dict(s.model_spec(2)).run()
    assert rows[2]["deflection_at_peak"] == direct.deflection(2500.0, layer="concrete")


def test_a_load_never_reached_gives_an_empty_value():
    s = newmark_sweep(
        [{"path": "loads.0.fy", "values": [-100e3]}], outputs=["slip_at_load:150e3", "event_load:yields"]
    )
    assert run_sweep(s, backend="serial").rows[0]["slip_at_load:150e3"] is None


def test_every_summary_field_is_an_output():
    doc = summary_document(slipbeam.run(NEWMARK))
    assert set(doc) == set(summary_fields())
    names = [k for k in doc if k not in OUTPUTS] + ["end_slips_mm.1", "gap_range_mm[0]"]
    s = newmark_sweep([{"path": "loads.0.fy", "values": [-100e3]}], outputs=names)
    row = run_sweep(s, backend="serial").rows[0]
    for key, value in doc.items():
        if key in OUTPUTS:
            continue
        expected = json.dumps(value) if isinstance(value, list | dict) else value
        assert row[key] == expected, key
    assert (
        row["end_slips_mm.1"] == doc["end_slips_mm"][1] and row["gap_range_mm[0]"] == doc["gap_range_mm"][0]
    )


# ---- failures -----------------------------------------------------------------------------------


def test_failed_runs_are_recorded_and_the_others_still_run():
    s = newmark_sweep([{"path": "layers.steel.section.E", "values": [210000, -1, "abc", 200000]}])
    result = run_sweep(s, backend="serial")
    assert [r["status"] for r in result.rows] == ["completed", "failed", "failed", "completed"]
    assert result.rows[1]["reason"] == "layers.steel.section.E: must be a finite number > 0 [MPa], got -1"
    assert result.rows[2]["reason"] == 'layers.steel.section.E: invalid type: string "abc", expected a number'
    assert result.rows[1]["peak_load"] is None and result.rows[0]["peak_load"] == pytest.approx(100e3)
    assert [r["run"] for r in result.failed_rows] == [1, 2]
    assert result.counts() == {"completed": 2, "stopped": 0, "failed": 2}


def test_runs_that_stop_early_are_recorded_with_their_reason():
    s = Sweep(
        PI4,
        [
            {"path": "analysis.target", "values": [-50.0, -400.0, -50.0]},
            {"path": "analysis.newton.max_cuts", "values": [10, 2, 0]},
            {"path": "analysis.newton.max_iterations", "values": [25, 25, 2]},
        ],
        method="list",
        outputs=["peak_load", "n_steps", "completed", "stopped"],
    )
    rows = run_sweep(s, backend="serial").rows
    assert rows[0]["status"] == "completed" and rows[0]["n_steps"] == 100
    # stopped short of 400 mm (cut steps and snap-back bridges can add steps beyond the nominal 100)
    assert rows[1]["status"] == "stopped" and rows[1]["n_steps"] > 0 and rows[1]["completed"] is False
    assert rows[1]["reason"] == rows[1]["stopped"] and "did not converge" in rows[1]["reason"]
    assert rows[1]["peak_load"] > 0  # the converged part of the path is used
    assert rows[2]["status"] == "stopped" and rows[2]["n_steps"] == 0 and rows[2]["peak_load"] is None


# ---- backends -----------------------------------------------------------------------------------


def mixed_sweep() -> Sweep:
    """20 LHS runs of which a few fail (E ~ N(150 GPa, 150 GPa) goes negative)."""
    return newmark_sweep(
        [
            {
                "path": "layers.steel.section.E",
                "distribution": {"type": "normal", "mean": 1.5e5, "std": 1.5e5},
            },
            {"path": "connection.shear.k", "distribution": {"type": "lognormal", "median": 100, "cov": 0.5}},
            {"path": "loads.0.fy", "distribution": {"type": "uniform", "low": -200e3, "high": -50e3}},
        ],
        method="lhs",
        samples=20,
        seed=42,
        outputs=["peak_load", "deflection_at_peak", "max_slip", "max_uplift", "max_penetration", "n_steps"],
    )


@pytest.fixture(scope="module")
def serial_result():
    return run_sweep(mixed_sweep(), backend="serial")


@pytest.fixture(scope="module")
def cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as c:
        yield c


def test_the_mixed_sweep_has_failures_and_successes(serial_result):
    c = serial_result.counts()
    assert c["failed"] >= 1 and c["completed"] >= 10 and c["failed"] + c["completed"] == 20
    for row in serial_result.failed_rows:
        assert row["layers.steel.section.E"] <= 0 and "layers.steel.section.E" in row["reason"]


def test_process_pool_gives_the_serial_table(serial_result):
    pooled = run_sweep(mixed_sweep(), backend="process", workers=2)
    assert pooled.rows == serial_result.rows
    assert pooled.workers == 2 and pooled.backend == "process"


def test_dask_gives_the_serial_table(serial_result, cluster):
    by_cluster = run_sweep(mixed_sweep(), backend="dask", scheduler=cluster)
    by_address = run_sweep(mixed_sweep(), scheduler=cluster.scheduler_address)
    assert by_cluster.rows == serial_result.rows
    assert by_address.rows == serial_result.rows
    assert by_address.backend == "dask" and by_address.scheduler == cluster.scheduler_address


def test_cli_on_a_dask_scheduler(tmp_path, cluster, serial_result):
    path = tmp_path / "mixed.json"
    path.write_text(json.dumps(mixed_sweep().to_dict()))
    out = tmp_path / "out"
    res = CliRunner().invoke(
        sweep_command, [str(path), "-o", str(out), "--scheduler", cluster.scheduler_address, "-q"]
    )
    assert res.exit_code == 0, res.output
    pq = pytest.importorskip("pyarrow.parquet")
    assert pq.read_table(out / "runs.parquet").to_pylist() == serial_result.rows
    assert json.loads((out / "sweep.json").read_text())["backend"] == "dask"


def test_backend_options_are_checked():
    s = newmark_sweep([{"path": "loads.0.fy", "values": [-1e3]}])
    with pytest.raises(ValueError, match="backend must be one of"):
        run_sweep(s, backend="threads")
    with pytest.raises(ValueError, match="scheduler is for the dask backend"):
        run_sweep(s, backend="process", scheduler="tcp://127.0.0.1:1")
    with pytest.raises(ValueError, match="workers must be"):
        run_sweep(s, workers=0)


def test_ctrl_c_stops_the_pool():
    s = newmark_sweep([{"path": "loads.0.fy", "values": [-1e3 * i for i in range(1, 41)]}])

    def interrupt(done, total):
        if done == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(s, backend="process", workers=2, progress=interrupt)


def test_progress_callback_counts_every_run():
    s = newmark_sweep([{"path": "loads.0.fy", "values": [-1e3, -2e3, -3e3]}])
    seen = []
    run_sweep(s, backend="serial", progress=lambda done, total: seen.append((done, total)))
    assert seen == [(1, 3), (2, 3), (3, 3)]


# ---- PI4: nonlinear runs ---------------------------------------------------------------------------


def test_pi4_example_sweep_on_two_workers():
    s = Sweep.from_file(EXAMPLES / "sweep_pi4.toml")
    assert s.method == "lhs" and s.n_runs == 20 and s.seed == 1
    result = run_sweep(s, workers=2)
    assert result.counts()["completed"] == 20
    fy, peak = result.column("fy"), result.column("peak_load")
    assert np.corrcoef(fy, peak)[0, 1] > 0.8  # the plastic resistance follows f_y
    k, slip = result.column("k_stud"), result.column("slip_at_load:250e3")
    assert np.corrcoef(k, slip)[0, 1] < -0.5  # stiffer studs, less slip
    # one row against a direct run of the same spec (reference load 1 N: load = load factor)
    i = int(np.argmax(fy))
    direct = slipbeam.Model.from_dict(s.model_spec(i)).run()
    row = result.rows[i]
    assert row["peak_load"] == float(direct.load_factor.max())
    assert row["deflection_at_peak"] == direct.deflection(
        2500.0, int(np.argmax(direct.load_factor)), "concrete"
    )
    first_yield = next(e for e in direct.events if e["what"].startswith("steel yields"))
    assert row["event_load:steel yields"] == first_yield["load_factor"]
    w = np.array([direct.deflection(2500.0, j, "concrete") for j in range(direct.n_steps)])
    j = int(np.nonzero(w >= 10.0)[0][0])
    lam = direct.load_factor
    expected = lam[j - 1] + (10.0 - w[j - 1]) / (w[j] - w[j - 1]) * (lam[j] - lam[j - 1])
    assert row["load_at_deflection:10"] == pytest.approx(expected, rel=1e-12)


# ---- files and the command line -------------------------------------------------------------------


def good_sweep_text() -> str:
    return """
[sampling]
method = "lhs"
samples = 6
seed = 3

[[parameters]]
path = "loads.0.fy"
name = "P"
distribution = { type = "uniform", low = -150e3, high = -50e3 }

[[parameters]]
path = "connection.shear.k"
distribution = { type = "lognormal", median = 100, cov = 0.2 }

[outputs]
names = ["peak_load", "deflection_at_peak", "slip_at_load:40e3", "completed", "stopped", "n_steps"]
"""


def test_cli_writes_the_documented_files(tmp_path):
    path = write_sweep(tmp_path, good_sweep_text())
    out = tmp_path / "out"
    (out).mkdir()  # an empty folder is filled
    res = CliRunner().invoke(sweep_command, [str(path), "-o", str(out), "--workers", "2"])
    assert res.exit_code == 0, res.output
    assert "6 runs: 6 completed, 0 stopped, 0 failed" in res.stdout
    files = sorted(p.name for p in out.iterdir())
    assert files == [".slipbeam-output.json", "failed.csv", "runs.parquet", "sweep.json"]
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no temporary folder
    api = run_sweep(Sweep.from_file(path), backend="serial")
    pq = pytest.importorskip("pyarrow.parquet")
    table = pq.read_table(out / "runs.parquet")
    assert table.column_names == api.columns
    assert table.to_pylist() == api.rows
    meta = json.loads((out / "sweep.json").read_text())
    assert meta["sweep"]["sampling"] == {"method": "lhs", "seed": 3, "samples": 6}
    assert meta["backend"] == "process" and meta["workers"] == 2 and meta["runs"] == 6
    assert meta["model_file"] == str(NEWMARK) and meta["files"]["runs"] == "runs.parquet"
    assert Sweep.from_dict(meta["sweep"]).samples() == api.sweep.samples()  # re-runnable
    failed = list(csv.DictReader((out / "failed.csv").open()))
    assert failed == []
    # CSV: the same values (floats round-trip), empty cells for missing values
    args = [str(path), "-o", str(out), "--format", "csv", "-q", "--force"]
    res = CliRunner().invoke(sweep_command, args)
    assert res.exit_code == 0 and res.output == ""
    rows = list(csv.DictReader((out / "runs.csv").open()))
    assert [float(r["deflection_at_peak"]) for r in rows] == [r["deflection_at_peak"] for r in api.rows]
    assert (
        rows[0]["completed"] == "true" and rows[0]["stopped"] == "" and rows[0]["P"] == repr(api.rows[0]["P"])
    )


def test_cli_lists_failed_runs(tmp_path):
    text = '[sampling]\nmethod = "grid"\n[[parameters]]\npath = "layers.steel.section.E"\n'
    text += "values = [210000, -1]\n"
    out = tmp_path / "out"
    res = CliRunner().invoke(
        sweep_command, [str(write_sweep(tmp_path, text)), "-o", str(out), "--backend", "serial"]
    )
    assert res.exit_code == 0, res.output
    assert "run 1 failed: layers.steel.section.E: must be a finite number > 0" in res.stderr
    failed = list(csv.DictReader((out / "failed.csv").open()))
    assert failed == [
        {
            "run": "1",
            "layers.steel.section.E": "-1",
            "status": "failed",
            "reason": "layers.steel.section.E: must be a finite number > 0 [MPa], got -1",
        }
    ]


def test_cli_exits_1_when_no_run_completes(tmp_path):
    text = '[[parameters]]\npath = "layers.steel.section.E"\nvalues = [-1, -2]\n'
    res = CliRunner().invoke(
        sweep_command,
        [str(write_sweep(tmp_path, text)), "-o", str(tmp_path / "o"), "-q", "--backend", "serial"],
    )
    assert res.exit_code == 1 and "error: no run completed" in res.stderr
    assert (tmp_path / "o" / "failed.csv").is_file()


def test_dry_run_prints_the_samples(tmp_path):
    path = write_sweep(tmp_path, good_sweep_text())
    res = CliRunner().invoke(sweep_command, [str(path), "--dry-run"])
    assert res.exit_code == 0
    rows = list(csv.DictReader(res.stdout.splitlines()))
    expected = Sweep.from_file(path).samples()
    assert [float(r["P"]) for r in rows] == [r["P"] for r in expected]


def test_python_tables(tmp_path):
    pd = pytest.importorskip("pandas")
    s = newmark_sweep([{"path": "layers.steel.section.E", "values": [210000, -1]}])
    result = run_sweep(s, backend="serial")
    assert isinstance(result.table, pd.DataFrame) and list(result.table.columns) == result.columns
    assert result.table["status"].tolist() == ["completed", "failed"]
    assert result.failed["run"].tolist() == [1]
    assert math.isnan(result.column("peak_load")[1])
    written = result.write(tmp_path / "w", format="csv")
    assert (written / "runs.csv").is_file() and not (written / "runs.parquet").exists()


def test_table_valued_parameters(tmp_path):
    sections = [
        {"type": "elastic", "E": 210000.0, "A": 8446.0, "I": 2.313e8},
        {"type": "elastic", "E": 210000.0, "A": 8446.0, "I": 2 * 2.313e8},
    ]
    s = newmark_sweep([{"path": "layers.steel.section", "name": "section", "values": sections}])
    result = run_sweep(s, backend="serial")
    d = result.column("deflection_at_peak")
    assert d[1] < d[0]
    out = result.write(tmp_path / "t")
    pq = pytest.importorskip("pyarrow.parquet")
    assert json.loads(pq.read_table(out / "runs.parquet").column("section")[1].as_py()) == sections[1]


BAD = [
    (
        '[sampling]\nmethod = "lhs"\nsamples = 4\n[[parameters]]\npath = "loads.0.fy"\n'
        'distribution = { type = "normal", mean = 1, std = 1 }\n[[parameters]]\npath = "connection.shear.k"\n'
        'distribution = { type = "normal", mean = 240, std = -1 }\n',
        "sweep.parameters[1].distribution.std: must be > 0, got -1",
    ),
    (
        '[sampling]\nmethod = "sobol"\n',
        'sweep.sampling.method: must be one of "grid", "list", "lhs", "random"',
    ),
    ('[sampling]\nmethod = "lhs"\n[[parameters]]\npath = "loads.0.fy"\n', "sweep.sampling.samples: required"),
    (
        '[sampling]\nsamples = 3\n[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\n',
        "sweep.sampling.samples: only",
    ),
    ("[sampling]\nseeed = 3\n", "sweep.sampling.seeed: unknown field `seeed`"),
    (
        '[sampling]\nseed = -3\n[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\n',
        "sweep.sampling.seed: must be",
    ),
    (
        '[sampling]\nmethod = "random"\nsamples = 0\n',
        "sweep.sampling.samples: must be a whole number ≥ 1, got 0",
    ),
    ("", "sweep.parameters: required"),
    ('[[parameters]]\npath = "loads.0.fy"\n', "sweep.parameters[0].values: required"),
    (
        '[[parameters]]\npath = "loads.0.fy"\nvalues = []\n',
        "sweep.parameters[0].values: must be a non-empty list",
    ),
    (
        '[sampling]\nmethod = "random"\nsamples = 2\n[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\n',
        'sweep.parameters[0].values: method "random" samples a `distribution`',
    ),
    (
        '[[parameters]]\npath = "loads.0.fy"\ndistribution = { type = "normal", mean = 1, std = 1 }\n',
        'sweep.parameters[0].distribution: method "grid" takes `values`',
    ),
    (
        '[sampling]\nmethod = "lhs"\nsamples = 2\n[[parameters]]\npath = "loads.0.fy"\n'
        'distribution = { type = "gamma", k = 1 }\n',
        'sweep.parameters[0].distribution.type: must be one of "normal", "lognormal", "uniform", got "gamma"',
    ),
    (
        '[sampling]\nmethod = "lhs"\nsamples = 2\n[[parameters]]\npath = "loads.0.fy"\n'
        'distribution = { type = "lognormal", median = 1, mean = 1, cov = 0.1 }\n',
        "sweep.parameters[0].distribution: a lognormal distribution needs exactly one of `median` and `mean`",
    ),
    (
        '[sampling]\nmethod = "lhs"\nsamples = 2\n[[parameters]]\npath = "loads.0.fy"\n'
        'distribution = { type = "lognormal", median = -1, cov = 0.1 }\n',
        "sweep.parameters[0].distribution.median: must be > 0, got -1",
    ),
    (
        '[sampling]\nmethod = "lhs"\nsamples = 2\n[[parameters]]\npath = "loads.0.fy"\n'
        'distribution = { type = "uniform", low = 2, high = 1 }\n',
        "sweep.parameters[0].distribution.high: must be > low = 2, got 1",
    ),
    (
        '[sampling]\nmethod = "lhs"\nsamples = 2\n[[parameters]]\npath = "loads.0.fy"\n'
        'distribution = { type = "normal", mean = "big", std = 1 }\n',
        'sweep.parameters[0].distribution.mean: must be a finite number, got "big"',
    ),
    (
        '[[parameters]]\npath = "layers.steel.section.Ex"\nvalues = [1]\n',
        "sweep.parameters[0].path: layers.steel.section.Ex is not in the model: "
        "layers.steel.section.Ex: unknown field `Ex`",
    ),
    (
        '[[parameters]]\npath = "loads.3.fy"\nvalues = [1]\n',
        "sweep.parameters[0].path: loads has 1 entry: no index 3",
    ),
    (
        '[[parameters]]\npath = "loads..fy"\nvalues = [1]\n',
        "sweep.parameters[0].path: 'loads..fy' is not a path",
    ),
    (
        '[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\n'
        '[[parameters]]\npath = "loads[0].fy"\nvalues = [2]\n',
        "sweep.parameters[1].path: loads[0].fy overlaps loads.0.fy of sweep.parameters[0]",
    ),
    (
        '[sampling]\nmethod = "list"\n[[parameters]]\npath = "loads.0.fy"\nvalues = [1, 2]\n'
        '[[parameters]]\npath = "connection.shear.k"\nvalues = [1]\n',
        'sweep.parameters[1].values: method "list" takes the i-th value of every parameter together',
    ),
    (
        '[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\n[outputs]\nnames = ["peak_lod"]\n',
        "sweep.outputs.names[0]: unknown output 'peak_lod'; available: peak_load",
    ),
    (
        '[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\n'
        '[outputs]\nnames = ["peak_load", "slip_at_load:abc"]\n',
        "sweep.outputs.names[1]: slip_at_load needs a load [N] > 0 after the colon",
    ),
    (
        '[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\n[outputs]\npoint = { x = 9000 }\n',
        "sweep.outputs.point.x: must lie on the beam (0 ≤ x ≤ 5000 mm), got 9000",
    ),
    (
        '[[parameters]]\npath = "loads.0.fy"\nvalues = [1]\nunits = "N"\n',
        "sweep.parameters[0].units: unknown field",
    ),
    ("[[parameters]\n", "sweep: "),  # not TOML
]


@pytest.mark.parametrize(
    ("text", "message"), BAD, ids=[m.split(":")[0] + f"-{i}" for i, (_, m) in enumerate(BAD)]
)
def test_bad_sweeps_name_the_field(tmp_path, text, message):
    path = write_sweep(tmp_path, text)
    with pytest.raises(SweepError) as err:
        Sweep.from_file(path)
    assert str(err.value).startswith(message), str(err.value)
    res = CliRunner().invoke(sweep_command, [str(path), "-o", str(tmp_path / "out")])
    assert res.exit_code == 3
    assert res.stderr.startswith(f"error: {path}: {message}") and "\nhint: " in res.stderr
    assert "Traceback" not in res.output and not (tmp_path / "out").exists()


def test_bad_model_and_missing_files(tmp_path):
    bad_model = tmp_path / "bad.toml"
    bad_model.write_text(NEWMARK.read_text().replace("E = 210000.0", "E = -1.0"))
    res = CliRunner().invoke(
        sweep_command, [str(write_sweep(tmp_path, "", bad_model)), "-o", str(tmp_path / "o")]
    )
    assert res.exit_code == 3
    assert (
        "sweep.model: " in res.stderr and "layers.steel.section.E: must be a finite number > 0" in res.stderr
    )
    assert "slipbeam check" in res.stderr
    res = CliRunner().invoke(sweep_command, [str(write_sweep(tmp_path, "", tmp_path / "nope.toml"))])
    assert res.exit_code == 4 and "cannot read" in res.stderr and "nope.toml" in res.stderr
    res = CliRunner().invoke(sweep_command, [str(tmp_path / "missing.toml"), "-o", str(tmp_path / "o")])
    assert res.exit_code == 4 and "Traceback" not in res.output
    res = CliRunner().invoke(sweep_command, [str(write_sweep(tmp_path, good_sweep_text()))])
    assert res.exit_code == 2 and "--output" in res.output


def test_help_has_an_example():
    res = CliRunner().invoke(sweep_command, ["--help"])
    assert res.exit_code == 0 and "slipbeam sweep examples/sweep_pi4.toml -o out/sweep_pi4" in res.output


def test_python_parameter_objects_and_statistics_helper():
    from slipbeam.sweep import Parameter

    p = Parameter("connection.shear.k", "k", distribution=LogNormal(math.log(100.0), 0.3))
    s = newmark_sweep([p], method="lhs", samples=200, seed=9)
    k = np.array([row["k"] for row in s.samples()])
    assert statistics.median(k) == pytest.approx(100.0, rel=0.02)
