"""Cost of each observable on one trajectory, against the run's own wall time (prints; no
assertions).

    python benchmarks/bench_observables.py [RUN.nc] [--t-max MIN] [--seed 1]

Without RUN.nc it simulates a default run (paper defaults, ``t_max`` = 360 min unless
``--t-max`` says otherwise) with ``output_substrate=True``, so that the traction observables have
displacements to work on (a default run records none; its summary is also timed, with the
displacements dropped). With RUN.nc the run's wall time is read from the file's
``wall_time_s`` + ``tissue_time_s`` attributes. Every observable is timed on a fresh copy of the
Dataset, so the shared extraction (centroids, wound loops, edge tables) is included in each
figure; numba compilation is done before timing. Also times ``woundheal.model.traction.strain_energy``
on a 200 um x 200 um lattice (the per-frame call the simulator makes).
"""
from __future__ import annotations

import argparse
import math
import time

import numpy as np


def _timed(fn, repeat=1):
    fn()  # warm-up: numba compilation and cached properties not counted
    t = time.perf_counter()
    for _ in range(repeat):
        fn()
    return (time.perf_counter() - t) / repeat


def bench_strain_energy():
    from woundheal.model import traction
    from woundheal.model.substrate import make_lattice

    a = math.sqrt(2.0 / (math.sqrt(3.0) * 0.6))
    lat = make_lattice(-100, 100, -100, 100, a)
    x0, y0 = lat.reference_positions()
    rng = np.random.default_rng(0)
    ux = 0.01 * np.sin(x0 / 7) + 1e-3 * rng.normal(size=x0.size)
    uy = 0.01 * np.cos(y0 / 5)
    traction.strain_energy(ux, uy, lat, 4.0, 1 / 3, 5.0)
    n = 200
    t = time.perf_counter()
    for _ in range(n):
        traction.strain_energy(ux, uy, lat, 4.0, 1 / 3, 5.0)
    se = (time.perf_counter() - t) / n
    g = traction.grid_map(lat, 1.0)
    tf = _timed(lambda: traction.grid_fields(ux, uy, lat, 4.0, 1 / 3, 5.0), 20)
    traction.grid_map.cache_clear()
    tm = _timed(lambda: (traction.grid_map.cache_clear(), traction.grid_map(lat, 1.0)), 3)
    print(f"lattice {lat.nx}x{lat.ny} = {lat.n_nodes} nodes, grid {g.x.size}x{g.y.size}")
    print(f"  traction.strain_energy      {se * 1e3:8.3f} ms per call")
    print(f"  traction.grid_fields        {tf * 1e3:8.3f} ms per call")
    print(f"  traction.grid_map (uncached){tm * 1e3:8.3f} ms per lattice")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("trajectory", nargs="?")
    ap.add_argument("--t-max", type=float, default=None,
                    help="simulated minutes (default: the paper default t_max)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)

    bench_strain_energy()

    import woundheal
    import woundheal.observables as O
    from woundheal.model import trajectory

    if args.trajectory:
        ds = trajectory.read(args.trajectory)
        run_s = float(ds.attrs.get("wall_time_s", np.nan)) + float(ds.attrs.get("tissue_time_s", 0.0))
        print(f"\ntrajectory {args.trajectory}: run wall time {run_s:.1f} s (wall_time_s + tissue_time_s)")
    else:
        over = dict(output_substrate=True)
        if args.t_max is not None:
            over["t_max"] = args.t_max
        t = time.perf_counter()
        ds = woundheal.simulate(woundheal.Params(**over), seed=args.seed)
        run_s = time.perf_counter() - t
        print(f"\nsimulated a default run ({over}) in {run_s:.1f} s")
    n_sub = ds.sizes.get("substrate_time", 0)
    print(f"  {ds.sizes['time']} frames ({float(ds['time'][-1]):.0f} min), {ds.sizes.get('vertex', 0)} vertex "
          f"slots, {ds.sizes.get('cell', 0)} cells, {ds.sizes.get('node', 0)} nodes, {n_sub} substrate frames, "
          f"stop: {ds.attrs.get('stop_reason', '')}")

    small = ds.isel(time=slice(0, 5))
    if n_sub:
        small = small.isel(substrate_time=slice(0, 5))
    O.summarize(small)  # compile everything
    O.direct_traction_field(small, 0.0) if n_sub else None

    def fresh():
        return ds.copy()  # a new object: no cached Frames

    rows = []

    def bench(name, fn, data=None):
        d = (data if data is not None else ds).copy()
        t = time.perf_counter()
        fn(d)
        rows.append((name, time.perf_counter() - t))

    bench("frames: cell centroids", lambda d: O.frames(d).cells)
    bench("frames: wound/outer edge tables", lambda d: O.frames(d).wound_cells)
    bench("closure_times + edge_velocity", lambda d: (O.closure_times(d), O.edge_velocity(d, smooth=True)))
    bench("purse_string_coverage_geometric", O.purse_string_coverage_geometric)
    if n_sub:
        bench(f"strain_energy_series (recompute, {n_sub} frames)",
              lambda d: O.strain_energy_series(d, source="displacements"))
        bench(f"traction_series ({n_sub} frames)", O.traction_series)
        bench("effective_friction (incl. series)", O.effective_friction)
        bench(f"traction_kymograph ({n_sub} frames)", O.traction_kymograph)
        bench("traction_field (1 frame)", lambda d: O.traction_field(d, 30.0))
        bench("direct_traction_field (1 frame)", lambda d: O.direct_traction_field(d, 30.0))
        bench("traction_comparison (3 times, 2 laws)", O.traction_comparison)
    bench("velocity_kymograph (centre)", O.velocity_kymograph)
    bench("velocity_kymograph (boundary)", lambda d: O.velocity_kymograph(d, by="boundary"))
    bench("theta_samples + guidance", lambda d: (O.guidance(d), O.guidance_all(d)))
    bench("velocity_correlation (5 targets)", O.velocity_correlation)
    bench("edge_velocity_curvature", O.edge_velocity_curvature)
    bench("cell_wound_curvature", O.cell_wound_curvature)
    bench("wound_shape", O.wound_shape)
    bench("t1_rates", O.t1_rates)
    bench("bond_angles", O.bond_angles)
    if n_sub:
        bench("summarize (everything, with displacements)", O.summarize)
        bench("summarize, --traction-stride 5", lambda d: O.summarize(d, traction_stride=5))
        plain = ds.drop_vars(["node_ux", "node_uy", "substrate_time"], errors="ignore")
        bench("summarize (as a default run records it: no displacements)", O.summarize, plain)
    else:
        bench("summarize (everything)", O.summarize)
    w = max(len(r[0]) for r in rows)
    print(f"\ncost per observable (fresh Dataset each, shared extraction included), "
          f"against the run's wall time {run_s:.1f} s:")
    for name, dt in rows:
        print(f"  {name:<{w}}  {dt * 1e3:9.1f} ms  {100 * dt / run_s:6.2f} % of the run")


if __name__ == "__main__":
    main()
