"""Substrate margin against accuracy (issue 17), printed, never asserted.

    python benchmarks/bench_margin.py [--margins 30,20,15,10,5] [--seeds 1,2,3] [--set KEY=VALUE]

The lattice covers the tissue's bounding box plus ``substrate_margin`` on every side (outer ring
fixed, A07). For each margin and seed (the same tissue at every margin, from a tissue cache)
this runs the scene (the default, or ``--set`` overrides) to closure and prints the substrate
nodes, the wall time per step, and the errors against the first margin listed (the reference),
paired per seed then averaged (the table of docs/accuracy.md, "Substrate margin"):

- ``err t_c``: |t_c - t_c,ref| / t_c,ref;
- ``err <SE>``: |<SE> - <SE>_ref| / <SE>_ref, <SE> the time-mean grid strain energy to closure;
- ``err SE(t)``: largest |SE(t) - SE_ref(t)| over t <= 10 min, relative to the largest SE_ref
  there (before the runs' random realisations can part);
- ``err T(t)``: the same for the summed magnitude sum_a |F_a| of the bond forces on the
  substrate (the tractions' source);
- ``max dA``: largest |A(t)/A(0) - A_ref(t)/A_ref(0)| over the common time range.
"""
from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np


def one(p, seed, cache):
    from woundheal import simulate

    t0 = time.perf_counter()
    ds = simulate(p, seed=seed, tissue_cache=cache)
    wall = time.perf_counter() - t0 - float(ds.attrs["tissue_time_s"])
    t = ds.time.values
    se = ds.substrate_strain_energy.values
    trac = np.nansum(np.hypot(ds.vertex_bond_fx.values, ds.vertex_bond_fy.values), axis=1)
    return dict(tc=float(ds.closure_time), t=t, se=se, trac=trac, a=ds.wound_area.values / ds.wound_area.values[0],
                steps=int(ds.attrs["n_steps"]), wall=wall,
                nodes=int(ds.attrs["lattice_nx"]) * int(ds.attrs["lattice_ny"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--margins", default="30,20,15,10,5")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--t-early", type=float, default=10.0, help="min: window of SE(t), T(t) errors")
    ap.add_argument("--set", action="append", default=[], help="KEY=VALUE scene overrides")
    args = ap.parse_args()
    from woundheal.model.params import load_params

    margins = [float(m) for m in args.margins.split(",")]
    seeds = [int(s) for s in args.seeds.split(",")]
    base = load_params(None, args.set)
    print(f"load before: {os.getloadavg()}")
    with tempfile.TemporaryDirectory() as cache:
        from woundheal import simulate

        simulate(base.replace(t_max=0.6), seed=seeds[0], tissue_cache=cache)  # warm the kernels
        res = {}
        for m in margins:
            for s in seeds:
                res[m, s] = one(base.replace(substrate_margin=m), s, cache)
    ref = margins[0]
    print(f"scene: {base.differences() or 'default'}; seeds {seeds}; reference margin {ref:g} um")
    print("| margin (um) | nodes | ms/step | mean t_c (min) | err t_c | err <SE> | err SE(t<=10) | "
          "err T(t<=10) | max dA/A0 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for m in margins:
        etc, ese, eset, etr, eda = [], [], [], [], []
        for s in seeds:
            r, q = res[m, s], res[ref, s]
            etc.append(abs(r["tc"] - q["tc"]) / q["tc"])
            mr = lambda x, t, tc: np.nanmean(x[t <= tc])
            ese.append(abs(mr(r["se"], r["t"], r["tc"]) - mr(q["se"], q["t"], q["tc"])) / mr(q["se"], q["t"], q["tc"]))
            w = (q["t"] <= args.t_early)
            n = min(w.sum(), r["t"].size)
            eset.append(np.nanmax(np.abs(r["se"][:n] - q["se"][:n])) / np.nanmax(q["se"][:n]))
            etr.append(np.nanmax(np.abs(r["trac"][:n] - q["trac"][:n])) / np.nanmax(q["trac"][:n]))
            tt = np.linspace(0, min(r["t"][-1], q["t"][-1]), 400)
            eda.append(np.max(np.abs(np.interp(tt, r["t"], r["a"]) - np.interp(tt, q["t"], q["a"]))))
        msstep = 1e3 * np.mean([res[m, s]["wall"] / res[m, s]["steps"] for s in seeds])
        tcm = np.mean([res[m, s]["tc"] for s in seeds])
        print(f"| {m:g} | {res[m, seeds[0]]['nodes']} | {msstep:.3f} | {tcm:.1f} | {np.mean(etc):.3f} | "
              f"{np.mean(ese):.3f} | {np.mean(eset):.2e} | {np.mean(etr):.2e} | {np.mean(eda):.3f} |")
    print(f"load after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
