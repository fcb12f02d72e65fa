"""Speed of the simulator (issue 2), printed, never asserted.

    python benchmarks/bench_simulation.py [--quick] [--tyssue-python PATH]

Prints, for the default scene (150 cells, R = 15 um, k_p = 4/hr, elastic substrate,
dt = 3.6 s): wall time of one run to closure, simulated minutes per wall second, steps per
second, peak memory, where the time of a step goes, the first-call JIT time (fresh process,
empty numba cache) and the cached start-up of a fresh process (import to first step), a default
run in a fresh process and the floor under it (the libraries' start-up with no model work); then
the cost of one force evaluation and one step at 150 and 1,000 cells beside Surface Evolver's
``m 0; g`` on a 144-cell patch (and tyssue's explicit step when a Python with tyssue is given;
otherwise the figure of ../shared/spec/reference-systems.md, labelled so), the three timed in
turn, three rounds, the best of each kept.
"""
from __future__ import annotations

import argparse
import math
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


#: a default run to closure in a fresh process, as `woundheal run` does it (tissue cache), timed
#: from the interpreter's start: import, start-up (tissue from the cache, substrate, kernels
#: loaded by the first step), the run, and the process wall time seen from outside
_RUN_CODE = """
import sys, time
t0 = time.perf_counter()
import woundheal
from woundheal import Params
from woundheal.model.simulation import Simulation
from woundheal.model.trajectory import Recorder
t1 = time.perf_counter()
sim = Simulation(Params(output_geometry=True), 0, tissue_cache=sys.argv[1])
rec = Recorder(sim)
sim.step()
t2 = time.perf_counter()
sim.run(rec)
ds = rec.to_dataset(sim)
t3 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2, int(ds.attrs['n_steps']), float(ds.closure_time),
      int(ds.attrs['tissue_from_cache']), flush=True)
from woundheal.cli import end_of_process   # as the `woundheal` program ends
end_of_process()
"""


#: what every run in a fresh process pays before any model work: the interpreter, numba's import,
#: the simulator's modules (numpy and our own), numba's target start-up at the first call of a
#: cached kernel (it imports scipy.linalg for its BLAS check) and xarray's import (the trajectory
#: is a Dataset); goal 1 cannot go below it
_FLOOR_CODE = """
import time
t0 = time.perf_counter()
import numba
t1 = time.perf_counter()
import numpy as np
from woundheal.model.simulation import _count_flag
t2 = time.perf_counter()
_count_flag(np.zeros(3, np.int8), 3, 1)
t3 = time.perf_counter()
import xarray
t4 = time.perf_counter()
print(t1 - t0, t2 - t1, t3 - t2, t4 - t3, flush=True)
from woundheal.cli import end_of_process   # as _RUN_CODE ends
end_of_process()
"""


def _fresh_processes(code: str, n: int, *argv: str) -> list:
    """[(process wall s, the fields it printed)] of ``n`` fresh interpreters running ``code``
    (the caches warm: one unmeasured process fills them)."""
    subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, check=True)
    res = []
    for _ in range(n):
        t = time.perf_counter()
        r = subprocess.run([sys.executable, "-c", code, *argv], capture_output=True, text=True,
                           check=True)
        res.append((time.perf_counter() - t, r.stdout.split()))
    return res


def library_floor(n: int = 3) -> list:
    """[(process wall, numba import, the simulator's modules, first cached kernel, xarray
    import)] of ``n`` fresh processes, seconds."""
    return [(wall, *(float(f) for f in v)) for wall, v in _fresh_processes(_FLOOR_CODE, n)]


def fresh_default_run(cache: str, n: int = 3) -> list:
    """[(process wall, import, start-up, run, steps, t_c, from cache)] of ``n`` fresh processes
    (the numba cache and the tissue cache warm)."""
    return [(wall, float(v[0]), float(v[1]), float(v[2]), int(v[3]), float(v[4]), int(v[5]))
            for wall, v in _fresh_processes(_RUN_CODE, n, cache)]


def full_step_ms(p, n=100, warm=10, blocks=5):
    """Wall time (ms) of one ``Simulation.step`` at ``p`` (seed 0) after ``warm`` steps: the best
    of ``blocks`` consecutive blocks of ``n / blocks`` steps (the mean of a block), so that a
    moment of load on a shared machine does not set the number (Evolver's time is a best of
    runs too)."""
    from woundheal.model.simulation import Simulation

    s = Simulation(p, 0)
    for _ in range(warm):
        s.step()
    m = max(1, n // blocks)
    best = math.inf
    for _ in range(blocks):
        t = time.perf_counter()
        for _ in range(m):
            s.step()
        best = min(best, (time.perf_counter() - t) / m)
    return 1e3 * best, s


ROUNDS = 3  # goal 2: our step, Evolver and tyssue, each timed once per round


def _evolver_once(n_eval) -> float | None:
    """Surface Evolver's ``m 0; g`` on the 144-cell anchor patch: ms per iteration of one run of
    ``g n_eval`` (None without Evolver)."""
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

    names = ["update_adhesions", "wound_segments", "update_modes_stochastic", "rigid_bond_step_ws",
             "lattice_spring_forces_rows"]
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


def tyssue_euler_ms(text: str):
    """(cells, ms) of the first block's explicit Euler step in ../shared/anchors/tyssue_bench.py's
    output (the 154-cell sheet), or None."""
    m = re.search(r"cells=(\d+).*?\neuler_step\S*\s+([\d.]+) us/call", text, re.S)
    return (int(m.group(1)), float(m.group(2)) / 1e3) if m else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="skip the full run to closure")
    ap.add_argument("--big", action="store_true", help="also time a step at 10,000 cells")
    ap.add_argument("--tyssue-python", default=os.environ.get("WOUNDHEAL_TYSSUE_PYTHON"),
                    help="a Python with tyssue installed (../shared/anchors/setup.sh DIR makes DIR/venv/bin/python; "
                         "default $WOUNDHEAL_TYSSUE_PYTHON)")
    args = ap.parse_args()

    import numpy as np

    import woundheal
    from woundheal import Params
    from woundheal.model.energy import cell_forces
    from woundheal.model.simulation import Simulation

    print(f"load average at start: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    print("== fresh processes (numba cache empty, then warm) ==")
    fp = fresh_process_times()
    for k, (imp, build, step) in fp.items():
        print(f"  {k:5s}: import {imp:.2f} s, build tissue+substrate {build:.2f} s, first step {step:.3f} s, "
              f"start-up to first step {imp + build + step:.2f} s")
    if not args.quick:
        print("== goal 1: a default run to closure in a fresh process, caches warm (tissue cache as "
              "`woundheal run`) ==")
        with tempfile.TemporaryDirectory() as cache:
            for wall, imp, start, run, n, tc, hit in fresh_default_run(cache):
                print(f"  process {wall:.2f} s wall: import {imp:.2f} s + start-up (cached tissue, "
                      f"substrate, first step) {start:.2f} s + run {run:.2f} s ({n} steps, t_c = "
                      f"{tc:.1f} min, tissue from cache: {bool(hit)}); interpreter and exit "
                      f"{wall - imp - start - run:.2f} s")
        for wall, nb, mods, kern, xr in library_floor():
            print(f"  floor, no model work: process {wall:.2f} s wall: numba import {nb:.2f} s + "
                  f"the simulator's modules {mods:.2f} s + numba start-up at the first cached "
                  f"kernel {kern:.2f} s + xarray import {xr:.2f} s; interpreter and exit "
                  f"{wall - nb - mods - kern - xr:.2f} s (goal: the whole run < 1.0 s, start-up "
                  f"< 0.3 s)")

    print("== default scene ==")
    if not args.quick:
        simulate_cached = woundheal.simulate
        # each run followed by a block of single steps (the benchmark's step), three rounds: the
        # goal compares the two, and the machine drifts between moments
        run_steps, block_steps = [], []
        with tempfile.TemporaryDirectory() as cache:
            simulate_cached(Params(t_max=0.6), seed=0, tissue_cache=cache)
            wall = math.inf
            for _ in range(ROUNDS):
                t0 = time.perf_counter()
                ds = simulate_cached(Params(), seed=0, tissue_cache=cache)
                w = time.perf_counter() - t0
                wall = min(wall, w)
                run_steps.append(1e3 * (w - ds.attrs["tissue_time_s"]) / int(ds.attrs["n_steps"]))
                block_steps.append(full_step_ms(Params(), n=100)[0])
        n = int(ds.attrs["n_steps"])
        tsim = float(ds.time[-1])
        run_step = min(run_steps)
        print(f"  one run (geometry recorded, tissue cached; best of {ROUNDS}): {wall:.2f} s wall ({ds.attrs['tissue_time_s']:.2f} s "
              f"tissue), {n} steps, closed={bool(ds.attrs['closed'])}, t_end={tsim:.1f} min; "
              f"{run_step:.3f} ms per step averaged over the run (recording included; rounds "
              + ", ".join(f"{t:.3f}" for t in run_steps) + " ms), the single step after each run "
              + ", ".join(f"{t:.3f}" for t in block_steps) + f" ms: run / step {run_step / min(block_steps):.2f} "
              f"(goal <= 1.3; per round " + ", ".join(f"{r / b:.2f}" for r, b in zip(run_steps, block_steps)) + ")")
    print(f"  peak memory (this process so far): {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")
    sim = Simulation(Params(), 0)
    for _ in range(20):
        sim.step()
    prof = step_profile(sim)
    print("  per step (ms): " + ", ".join(f"{k} {v:.3f}" for k, v in prof.items()))
    from woundheal.model.trajectory import Recorder

    rec = Recorder(sim)
    rec.record(sim)
    t = time.perf_counter()
    for _ in range(50):
        rec.record(sim)
    print(f"  Recorder.record: {1e3 * (time.perf_counter() - t) / 50:.3f} ms per frame "
          f"(every {sim.p.frame_interval} steps)")

    print("== goal 2: one step at 150 cells against Evolver and tyssue; goal 3: cost per step ==")
    sizes = [(150, 15.0), (1000, 30.0)] + ([(10000, 60.0)] if args.big else [])
    for N, R in sizes:
        if N == 150:
            # the three timed in turn, ROUNDS times, and the best of each kept: the machine's
            # speed drifts by up to a third within minutes, so a ratio of two moments would
            # measure the drift
            ours, evs, tys = [], [], []
            for _ in range(ROUNDS):
                t_step, s = full_step_ms(Params(N=N, R=R), n=100)
                ours.append(t_step)
                ev = _evolver_once(100)
                if ev is not None:
                    evs.append(ev)
                if args.tyssue_python:
                    r = subprocess.run([args.tyssue_python, str(SHARED / "anchors" / "tyssue_bench.py")],
                                       capture_output=True, text=True)
                    ty = tyssue_euler_ms(r.stdout)
                    if ty:
                        tys.append(ty)
                    else:
                        print("    tyssue benchmark gave no Euler step:", (r.stdout + r.stderr).strip()[-400:])
            t_step = min(ours)
            ev = min(evs) if evs else None
        else:
            t_step, s = full_step_ms(Params(N=N, R=R), n=100 if N <= 1000 else 20)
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
        print(f"  N={st.n_cells}: {st.n_vert} vertices, {st.rx.size} substrate nodes: cell forces {t_force:.3f} ms, "
              f"full step (with substrate, adhesions, topology; best block of 5) {t_step:.3f} ms = "
              f"{1e3 * t_step / st.n_vert:.2f} us per vertex, {1e6 * t_step / st.rx.size:.1f} ns per node")
        if N == 150:
            print(f"    our full step in the {ROUNDS} rounds: " + ", ".join(f"{t:.3f}" for t in ours) + " ms")
            if ev:
                print(f"    Surface Evolver m 0; g on 144 cells / 336 vertices (measured now, in turn with "
                      f"ours, best of {len(evs)}): {ev:.2f} ms (rounds: "
                      + ", ".join(f"{t:.2f}" for t in evs) + f") -> Evolver / our full step "
                      f"{ev / t_step:.0f}x (goal >= 40x; per round "
                      + ", ".join(f"{e / o:.0f}x" for e, o in zip(evs, ours)) + f"); Evolver / our "
                      f"cell forces {ev / t_force:.0f}x")
            else:
                print("    Surface Evolver not available: no ratio")
            if args.tyssue_python:
                if tys:
                    cells = tys[0][0]
                    ms = min(t for _, t in tys)
                    print(f"    tyssue explicit Euler step (gradient, set_pos, update_all) on {cells} cells "
                          f"(measured now, in turn with ours; best of {len(tys)} runs' medians): "
                          f"{ms:.2f} ms (rounds: " + ", ".join(f"{t:.2f}" for _, t in tys)
                          + f") -> tyssue / our full step {ms / t_step:.0f}x (goal >= 100x; per round "
                          + ", ".join(f"{t / o:.0f}x" for (_, t), o in zip(tys, ours))
                          + "; our step includes the substrate and adhesions tyssue lacks)")
            else:
                print(f"    tyssue explicit step on 154 cells: 23.6 ms (../shared/anchors/README.md, not "
                      f"measured here: no tyssue installed) -> tyssue / our full step about "
                      f"{23.6 / t_step:.0f}x (goal >= 100x; our step includes the substrate and "
                      f"adhesions tyssue lacks)")
            for m in (30.0, 10.0, 5.0):
                tm, sm = full_step_ms(Params(substrate_margin=m), n=100)
                print(f"    substrate_margin {m:g} um: {sm.st.rx.size} nodes, full step {tm:.3f} ms")
            tm, sm = full_step_ms(Params(substrate="rigid"), n=100)
            print(f"    substrate rigid: full step {tm:.3f} ms")
    print(f"load average at end: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")


if __name__ == "__main__":
    main()
