"""Writing a long run to disk (benchmark, not a test): solve time against the time to write it.

A two-span continuous PI4-like fibre beam (the inputs of ``examples/pi4.toml`` on two 5 m spans,
``--per-span`` elements each, a point load at each mid-span, displacement control of the first
to 40 mm in ``--steps`` steps) is solved once; then its results are written with every table
format, each to a fresh folder, ``--repeats`` times: the Parquet tables (the default), the CSV
export, and both. For each the script prints the median time, its ratio to the solve time and
the size on disk; then the time to read the Parquet run back (``Results.load``). ``--every``
and ``--fields`` set the model's ``[output]`` (the field tables kept, and at which steps).

Run: ``python bench/writing.py [--per-span 40] [--steps 200] [--repeats 3] [--every 1]
[--fields points,connectors,contact,fibers]``.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import tempfile
import time
from pathlib import Path

import slipbeam
from slipbeam.output import write_results
from slipbeam.validation.common import packaged_model


def model(per_span: int, steps: int) -> dict:
    """The two-span PI4-like fibre beam."""
    spec = packaged_model("pi4")
    spec["title"] = f"two-span PI4-like fibre beam, {per_span} elements per span, {steps} steps"
    spec["beam"]["spans"] = [5000.0, 5000.0]
    supports = ((0.0, "pin"), (5000.0, "roller"), (10000.0, "roller"))
    spec["supports"] = [{"x": x, "type": t} for x, t in supports]
    spec["loads"] = [{"type": "point", "x": x, "layer": "concrete", "fy": -1.0} for x in (2500.0, 7500.0)]
    spec["mesh"] = {"elements_per_span": per_span}
    spec["analysis"] = {
        "type": "displacement_control",
        "control": {"x": 2500.0, "layer": "concrete", "dof": "v"},
        "target": -40.0,
        "steps": steps,
    }
    return spec


def size(folder: Path) -> int:
    return sum(f.stat().st_size for f in folder.rglob("*") if f.is_file())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-span", type=int, default=40)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--every", type=int, default=1)
    parser.add_argument("--fields", default="points,connectors,contact,fibers")
    args = parser.parse_args()
    spec = model(args.per_span, args.steps)
    fields = [f for f in args.fields.split(",") if f]
    if args.every != 1 or fields != ["points", "connectors", "contact", "fibers"]:
        spec["output"] = {"fields": fields, "every": args.every}
        spec["title"] += f", [output] fields = {fields}, every = {args.every}"
    t0 = time.perf_counter()
    r = slipbeam.run(spec)
    solve = time.perf_counter() - t0
    print(spec["title"])
    print(f"solve: {solve:.2f} s, {r.n_steps} steps ({len(r.field_steps)} with field tables), {r.work}")
    root = Path(tempfile.mkdtemp(prefix="slipbeam-bench-"))
    try:
        for formats in (("parquet",), ("csv",), ("parquet", "csv")):
            times, written = [], 0
            for k in range(args.repeats):
                out = root / f"{'-'.join(formats)}-{k}"
                t0 = time.perf_counter()
                write_results(r, out, formats)
                times.append(time.perf_counter() - t0)
                written = size(out)
            median = statistics.median(times)
            print(
                f"write {'+'.join(formats):12s}: {median:7.2f} s median of {args.repeats} "
                f"({median / solve:5.2f} × the solve), {written / 1e6:7.1f} MB"
            )
        t0 = time.perf_counter()
        loaded = slipbeam.Results.load(root / "parquet-0")
        print(f"Results.load: {time.perf_counter() - t0:.2f} s ({loaded.n_steps} steps)")
    finally:
        shutil.rmtree(root)


if __name__ == "__main__":
    main()
