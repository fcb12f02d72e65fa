"""Speed of the simulator (issue 2), printed, never asserted.

    python benchmarks/bench_simulation.py [--quick] [--tyssue-python PATH]

Prints, for the default scene (150 cells, R = 15 um, k_p = 4/hr, elastic substrate,
dt = 3.6 s): wall time of one run to closure, simulated minutes per wall second, steps per
second, peak memory, where the time of a step goes, the first-call JIT time (fresh process,
empty numba cache) and the cached start-up of a fresh process (import to first step); then the
cost of one force evaluation and one step at 150 and 1,000 cells beside Surface Evolver's
``m 0; g`` on a 144-cell patch timed in the same run (and tyssue's explicit step when a Python
with tyssue is given; otherwise the figure of ../shared/spec/reference-systems.md, labelled so).
"""
from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get("WOUNDHEAL_SHARED", REPO.parent / "shared"))


def fresh_process_times() -> dict:
    """JIT (empty cache) and cached start-up, each in a new interpreter."""
    code = ("import time; t0=time.perf_counter(); import woundheal; from woundheal.model.simulation import Simulation;"
            "from woundheal import Params; t1=time.perf_counter();"
            "s=Simulation(Params(), 0); t2=time.perf_counter(); s.step(); t3=time.perf_counter();"
            "print(f'{t1-t0} {t2-t1} {t3-t2}')")
    out = {}
    with tempfile.TemporaryDirectory() as d:
        env = dict(os.environ, NUMBA_CACHE_DIR=d)
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
        out["cold"] = [float(v) for v in r.stdout.split()]
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
        out["warm"] = [float(v) for v in r.stdout.split()]
    return out


def evolver_ms_per_eval(n_eval=100) -> float | None:
    exe = shutil.which("evolver")
    gen = SHARED / "anchors" / "gen_fe.py"
    if exe is None or not gen.exists():
        return None
    with tempfile.TemporaryDirectory() as d:
        fe = Path(d) / "hex144.fe"
        subprocess.run([sys.executable, str(gen), "12", "12", str(fe)], check=True, capture_output=True)
        cmd = Path(d) / "b.cmd"
        cmd.write_text(f"attach;\nquiet on;\nm 0;\nt0 := clock; g {n_eval}; t1 := clock;\n"
                       f'printf "RESULT %f\\n", 1000*(t1-t0)/{n_eval};\nquit 0;\n')
        r = subprocess.run([exe, "-x", "-f", str(cmd), str(fe)], capture_output=True, text=True, timeout=300)
    m = re.search(r"RESULT ([0-9.]+)", r.stdout)
    return float(m.group(1)) if m else None


def step_profile(sim, n=200) -> dict:
    """Time per call of each part of a step (ms), by wrapping the kernels the step calls."""
    import woundheal.model.simulation as S

    names = ["update_adhesions", "wound_segments", "update_modes_stochastic", "rigid_bond_step"]
    acc = {}
    orig = {}
    for nm in names:
        f = getattr(S, nm)
        orig[nm] = f

        def wrap(*a, _f=f, _n=nm, **k):
            t = time.perf_counter()
            r = _f(*a, **k)
            acc[_n] = acc.get(_n, 0.0) + time.perf_counter() - t
            return r

        setattr(S, nm, wrap)
    for part in ("refine", "t1_step", "boundary"):
        f = getattr(S.topology, part)
        orig["topology." + part] = f

        def wrap(*a, _f=f, _n="topology." + part, **k):
            t = time.perf_counter()
            r = _f(*a, **k)
            acc[_n] = acc.get(_n, 0.0) + time.perf_counter() - t
            return r

        setattr(S.topology, part, wrap)
    forces = sim.forces

    def fwrap(*a, **k):
        t = time.perf_counter()
        r = forces(*a, **k)
        acc["forces (cells, cable, activity, springs)"] = acc.get("forces (cells, cable, activity, springs)", 0.0) + time.perf_counter() - t
        return r

    sim.forces = fwrap
    t = time.perf_counter()
    for _ in range(n):
        sim.step()
    total = time.perf_counter() - t
    for nm, f in orig.items():
        if nm.startswith("topology."):
            setattr(S.topology, nm.split(".", 1)[1], f)
        else:
            setattr(S, nm, f)
    sim.forces = forces
    out = {k: 1e3 * v / n for k, v in sorted(acc.items(), key=lambda kv: -kv[1])}
    out["total"] = 1e3 * total / n
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="skip the full run to closure")
    ap.add_argument("--tyssue-python", help="a Python with tyssue installed (../shared/anchors/setup.sh)")
    args = ap.parse_args()

    import numpy as np

    import woundheal
    from woundheal import Params
    from woundheal.model.energy import cell_forces
    from woundheal.model.simulation import Simulation

    print("== fresh processes (numba cache empty, then warm) ==")
    fp = fresh_process_times()
    for k, (imp, build, step) in fp.items():
        print(f"  {k:5s}: import {imp:.2f} s, build tissue+substrate {build:.2f} s, first step {step:.3f} s, "
              f"start-up to first step {imp + build + step:.2f} s")

    print("== default scene ==")
    if not args.quick:
        t0 = time.perf_counter()
        ds = woundheal.simulate(Params(output_geometry=False), seed=0)
        wall = time.perf_counter() - t0
        n = int(ds.attrs["n_steps"])
        tsim = float(ds.time[-1])
        print(f"  one run: {wall:.2f} s wall ({ds.attrs['tissue_time_s']:.2f} s building the tissue), "
              f"{n} steps, closed={bool(ds.attrs['closed'])}, t_end={tsim:.1f} min")
        print(f"  {tsim / wall:.2f} simulated min per wall s; {n / (wall - ds.attrs['tissue_time_s']):.0f} steps/s")
    print(f"  peak memory (this process so far): {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")
    sim = Simulation(Params(), 0)
    for _ in range(20):
        sim.step()
    prof = step_profile(sim)
    print("  per step (ms): " + ", ".join(f"{k} {v:.3f}" for k, v in prof.items()))

    print("== force evaluation and step, 150 and 1000 cells ==")
    ev = evolver_ms_per_eval()
    for N in (150, 1000):
        s = Simulation(Params(N=N, R=15.0 if N == 150 else 30.0), 0)
        st = s.st
        fx = np.zeros(st.capacity)
        fy = np.zeros(st.capacity)
        ip = s.ip
        cell_forces(st.cells, st.cell_n, st.x, st.y, ip["K"], ip["A0"], ip["Gamma"], ip["gamma"], fx, fy)
        t = time.perf_counter()
        for _ in range(200):
            fx[:] = 0
            fy[:] = 0
            cell_forces(st.cells, st.cell_n, st.x, st.y, ip["K"], ip["A0"], ip["Gamma"], ip["gamma"], fx, fy)
        t_force = 1e3 * (time.perf_counter() - t) / 200
        for _ in range(5):
            s.step()
        t = time.perf_counter()
        for _ in range(50):
            s.step()
        t_step = 1e3 * (time.perf_counter() - t) / 50
        print(f"  N={st.n_cells}: {st.n_vert} vertices, {st.rx.size} substrate nodes: cell forces {t_force:.3f} ms, "
              f"full step (with substrate, adhesions, topology) {t_step:.2f} ms")
        if N == 150:
            if ev:
                print(f"    Surface Evolver m 0; g on 144 cells / 336 vertices (measured now): {ev:.2f} ms -> "
                      f"ratio Evolver/ours (force evaluation) {ev / t_force:.0f}x, per vertex "
                      f"{ev / 336 * 1e3:.1f} vs {t_force / st.n_vert * 1e3:.2f} us")
            else:
                print("    Surface Evolver not available: no ratio")
            if args.tyssue_python:
                r = subprocess.run([args.tyssue_python, str(SHARED / "anchors" / "tyssue_bench.py")],
                                   capture_output=True, text=True)
                print("    tyssue (measured now):", r.stdout.strip().replace("\n", "; "))
            else:
                print(f"    tyssue explicit step on 154 cells: 23-33 ms (reference-systems.md, not measured "
                      f"here) -> ratio tyssue/ours about {23 / t_step:.0f}-{33 / t_step:.0f}x (our step "
                      f"includes the substrate and adhesions tyssue lacks)")


if __name__ == "__main__":
    main()
