"""Cost of each observable on one trajectory (prints; no assertions).

    python benchmarks/bench_observables.py [RUN.nc] [--t-max 90] [--seed 1]

Without RUN.nc it simulates a default run with substrate output (``t_max`` min, default 90,
about 150 frames, the size of a default closing run) and times the observables on it. Also
times ``woundheal.traction.strain_energy`` on a 200 um x 200 um lattice at the default spacing
(the per-frame call the simulator makes).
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
    from woundheal import traction
    from woundheal.substrate import make_lattice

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
    ap.add_argument("--t-max", type=float, default=90.0)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)

    bench_strain_energy()

    import woundheal
    import woundheal.observables as O
    from woundheal import trajectory

    if args.trajectory:
        ds = trajectory.read(args.trajectory)
        print(f"\ntrajectory {args.trajectory}")
    else:
        t = time.perf_counter()
        ds = woundheal.simulate(woundheal.Params(t_max=args.t_max, output_substrate=True), seed=args.seed)
        print(f"\nsimulated t_max={args.t_max} min in {time.perf_counter() - t:.1f} s")
    print(f"  {ds.sizes['time']} frames, {ds.sizes.get('vertex', 0)} vertex slots, "
          f"{ds.sizes.get('cell', 0)} cells, {ds.sizes.get('node', 0)} nodes, "
          f"{ds.sizes.get('substrate_time', 0)} substrate frames")

    O.summarize(ds.isel(time=slice(0, 5), substrate_time=slice(0, 5)))  # compile everything

    def fresh():
        return ds.copy()  # a new object: no cached Frames

    rows = []

    def bench(name, fn):
        d = fresh()
        t = time.perf_counter()
        fn(d)
        rows.append((name, time.perf_counter() - t))

    bench("frames: cell centroids", lambda d: O.frames(d).cells)
    bench("frames: wound/outer edge tables", lambda d: O.frames(d).wound_cells)
    bench("closure_times + edge_velocity", lambda d: (O.closure_times(d), O.edge_velocity(d, smooth=True)))
    bench("purse_string_coverage_geometric", O.purse_string_coverage_geometric)
    bench("strain_energy_series (recompute)", lambda d: O.strain_energy_series(d, source="displacements"))
    bench("traction_series (all frames)", O.traction_series)
    bench("effective_friction (incl. series)", O.effective_friction)
    bench("traction_kymograph (all frames)", O.traction_kymograph)
    bench("traction_comparison (3 times, 2 laws)", O.traction_comparison)
    bench("traction_field (1 frame)", lambda d: O.traction_field(d, 30.0))
    bench("velocity_kymograph (centre)", O.velocity_kymograph)
    bench("velocity_kymograph (boundary)", lambda d: O.velocity_kymograph(d, by="boundary"))
    bench("theta_samples + guidance", lambda d: (O.guidance(d), O.guidance_all(d)))
    bench("velocity_correlation (5 targets)", O.velocity_correlation)
    bench("edge_velocity_curvature", O.edge_velocity_curvature)
    bench("cell_wound_curvature", O.cell_wound_curvature)
    bench("wound_shape", O.wound_shape)
    bench("t1_rates", O.t1_rates)
    bench("bond_angles", O.bond_angles)
    bench("summarize (everything)", O.summarize)
    w = max(len(r[0]) for r in rows)
    print("\ncost per observable (fresh Dataset each, so shared extraction is included):")
    for name, dt in rows:
        print(f"  {name:<{w}}  {dt * 1e3:9.1f} ms")


if __name__ == "__main__":
    main()
