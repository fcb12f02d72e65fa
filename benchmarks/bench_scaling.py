"""Cost per step against tissue size (issue 17, goal 3), printed and plotted, never asserted.

    python benchmarks/bench_scaling.py [--sizes 150,1000,10000] [--run-big] [--out docs/figures/scaling.png]

For each size N (wound radius R = 15, 30, 60 um at 150, 1,000, 10,000 cells, and R = 15 sqrt(N/150)
otherwise) this builds the tissue (timed), then times 50 full steps (20 at 10,000 cells) and
prints vertices, substrate nodes, the build time and the step's cost per vertex and per node.
``--run-big`` also runs the largest size to closure or t_max (the goal: < 2 min with the build);
``--closing-radius 15`` then also builds and runs the largest size with that wound radius (the
default scene does not close a 60 um wound within its 6-hr cap at any size above 150 cells:
A/A0 is still above 0.9 there, docs/pipeline.md). The figure shows ms per step against cells
and against substrate nodes on log-log axes with the linear references through the smallest
size.
"""
from __future__ import annotations

import argparse
import math
import os
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RADIUS = {150: 15.0, 1000: 30.0, 10000: 60.0}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="150,1000,10000")
    ap.add_argument("--run-big", action="store_true", help="run the largest size to closure")
    ap.add_argument("--closing-radius", type=float, default=None, metavar="R",
                    help="with --run-big: also build and run the largest size with wound radius R um")
    ap.add_argument("--out", default=str(REPO / "docs" / "figures" / "scaling.png"))
    ap.add_argument("--replot", action="store_true",
                    help="redraw the figure from the measurements saved beside it (.csv)")
    args = ap.parse_args()
    csv = Path(args.out).with_suffix(".csv")
    if args.replot:
        import numpy as np

        rows = [tuple(r) for r in np.loadtxt(csv, delimiter=",", skiprows=1, ndmin=2)]
        load = csv.read_text().splitlines()[0].split("load ")[-1]
        return plot(rows, args.out, load)
    from woundheal import Params
    from woundheal.model.simulation import Simulation

    print(f"load average at start: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    rows = []
    sizes = [int(s) for s in args.sizes.split(",")]
    for N in sizes:
        R = RADIUS.get(N, 15.0 * math.sqrt(N / 150.0))
        p = Params(N=N, R=R, output_geometry=False)
        t = time.perf_counter()
        sim = Simulation(p, 0)
        build = time.perf_counter() - t
        for _ in range(5):
            sim.step()
        n = 50 if N <= 2000 else 20
        t = time.perf_counter()
        for _ in range(n):
            sim.step()
        ms = 1e3 * (time.perf_counter() - t) / n
        st = sim.st
        rows.append((st.n_cells, st.n_vert, st.rx.size, build, ms))
        print(f"  N={st.n_cells} (R = {R:g} um): {st.n_vert} vertices, {st.rx.size} nodes, build "
              f"{build:.1f} s (tissue {sim.tissue_time:.1f} s), step {ms:.2f} ms = "
              f"{1e3 * ms / st.n_vert:.2f} us per vertex, {1e6 * ms / st.rx.size:.1f} ns per node",
              flush=True)
        if args.run_big and N == max(sizes):
            run_to_closure(sim, build, R)
            if args.closing_radius is not None:
                t = time.perf_counter()
                big = Simulation(Params(N=N, R=args.closing_radius, output_geometry=False), 0)
                run_to_closure(big, time.perf_counter() - t, args.closing_radius)
    c0, v0, n0, _, m0 = rows[0]
    for c, v, nn, b, m in rows[1:]:
        print(f"  {c0} -> {c} cells: step x{m / m0:.1f} for cells x{c / c0:.1f}, vertices x{v / v0:.1f}, "
              f"nodes x{nn / n0:.1f} (exponent in cells {math.log(m / m0) / math.log(c / c0):.2f})")
    load = f"{os.getloadavg()[0]:.1f}"
    print(f"load average at end: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    Path(csv).parent.mkdir(parents=True, exist_ok=True)
    with open(csv, "w") as fh:
        fh.write(f"# cells,vertices,nodes,build_s,step_ms; load {load}\n")
        for r in rows:
            fh.write(",".join(f"{v:g}" for v in r) + "\n")
    plot(rows, args.out, load)


def run_to_closure(sim, build, R):
    t = time.perf_counter()
    sim.run()
    run = time.perf_counter() - t
    frac = sim.wound_area(sim.bs) / sim.initial_wound_area
    print(f"    R = {R:g} um to closure: {run:.1f} s for {sim.st.step} steps (closed {sim.closed}, "
          f"t_c = {sim.closure_time:.1f} min, A/A0 at the end {frac:.3f}); build {build:.1f} s + run "
          f"= {build + run:.1f} s (goal < 120 s)", flush=True)


def plot(rows, out, load):
    import matplotlib
    import matplotlib.ticker

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 2, figsize=(8, 3.4))
    for ax, k, lab in ((axs[0], 0, "cells N"), (axs[1], 2, "substrate nodes")):
        xs = [r[k] for r in rows]
        ys = [r[4] for r in rows]
        ax.loglog(xs, ys, "o-", label="full step (measured)")
        ax.loglog(xs, [ys[0] * x / xs[0] for x in xs], "k--", lw=0.8, label="linear from the smallest")
        for x, y, r in zip(xs, ys, rows):
            ax.annotate(f"{y:.2g} ms", (x, y), textcoords="offset points", xytext=(4, -10), fontsize=7)
        ax.set_xlabel(lab)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_ylabel("ms per step")
        ax.grid(True, which="both", lw=0.3)
    axs[0].legend(fontsize=7)
    fig.suptitle("Cost of one step (default scene, wound R = 15/30/60 um; 2 cores, load average "
                 f"{load}; benchmarks/bench_scaling.py)", fontsize=8)
    fig.tight_layout()
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=130)
    print(f"figure: {out}")


if __name__ == "__main__":
    main()
