"""Scaling of slipbeam with model size (benchmark, not a test).

A continuous beam of ``spans`` PI4-like spans (5 m each, the inputs of ``examples/pi4.toml``: fibre
sections, smeared studs, contact), a point load at the middle of every span, displacement control
of the first load point to 20 mm in 20 steps. The number of elements runs from about 10 to 10⁴;
for each size the script prints the wall time, the Newton iterations and the time per iteration
and per element-iteration. Linear scaling means a constant time per element-iteration.

Run: ``python bench/scaling.py [--max-elements 10000] [--plot docs/scaling.png]``; with
``RAYON_NUM_THREADS=1`` (or 2, …) to set the threads that evaluate the elements.
"""

from __future__ import annotations

import argparse
import os
import time

import slipbeam
from slipbeam.validation.common import packaged_model


def model(spans: int, per_span: int) -> dict:
    """The multi-span PI4-like beam with ``per_span`` elements per span."""
    spec = packaged_model("pi4")
    spec["beam"]["spans"] = [5000.0] * spans
    spec["supports"] = [{"x": 5000.0 * k, "type": "pin" if k == 0 else "roller"} for k in range(spans + 1)]
    spec["loads"] = [
        {"type": "point", "x": 5000.0 * k + 2500.0, "layer": "concrete", "fy": -1.0} for k in range(spans)
    ]
    spec["mesh"] = {"elements_per_span": per_span}
    spec["analysis"] = {
        "type": "displacement_control",
        "control": {"x": 2500.0, "layer": "concrete", "dof": "v"},
        "target": -20.0,
        "steps": 20,
    }
    return spec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-elements", type=int, default=10_000)
    parser.add_argument("--plot", help="write a log-log plot of the time per iteration to this PNG")
    args = parser.parse_args()
    rows = []
    spans = 1
    threads = os.environ.get("RAYON_NUM_THREADS", "all")
    print(f"threads: {threads} (RAYON_NUM_THREADS; elements are evaluated in parallel from 64 on)")
    print(
        f"{'elements':>9} {'DOFs':>7} {'time s':>8} {'iters':>6} {'assemblies':>10} {'ms/iter':>9} "
        f"{'µs/(el·iter)':>13} {'µs/(el·asm)':>12}"
    )
    while 12 * spans <= args.max_elements:
        spec = model(spans, 12)
        t0 = time.perf_counter()
        r = slipbeam.Model.from_dict(spec).run()
        dt = time.perf_counter() - t0
        n_el = len(r.elements)
        iters = int(r.iterations.sum())
        asm = r.work["assemblies"]
        rows.append((n_el, dt, iters))
        print(
            f"{n_el:9d} {6 * len(r.x):7d} {dt:8.3f} {iters:6d} {asm:10d} {1e3 * dt / iters:9.3f} "
            f"{1e6 * dt / iters / n_el:13.2f} {1e6 * dt / asm / n_el:12.2f}"
            + ("" if r.completed else f"  stopped: {r.stopped}")
        )
        spans = spans * 2 if spans < 8 else int(spans * 2.5)
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        n = [r[0] for r in rows]
        ax.loglog(n, [1e3 * r[1] / r[2] for r in rows], "o-", label="slipbeam")
        ax.loglog(n, [1e3 * rows[0][1] / rows[0][2] * k / n[0] for k in n], "k--", lw=0.8, label="slope 1")
        ax.set_xlabel("number of elements")
        ax.set_ylabel("time per Newton iteration [ms]")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot)


if __name__ == "__main__":
    main()
