"""Pipeline costs: per-job start-up (process, imports, numba kernels from the cache) against the
simulation time it is amortised over, and the number of runs and jobs at each scale.

    python benchmarks/bench_pipeline.py            # ~1-2 min on 2 shared cores
    python benchmarks/bench_pipeline.py --steps 200 --results results

Prints its figures; asserts nothing. With ``--results`` it also reads the Snakemake
``benchmark:`` files and run logs of a finished workflow (results/benchmarks) and reports the
measured per-job overhead (job wall time minus the simulations' own wall time).
"""
from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TINY = dict(N=30, t_max=0.3, relax_time=0.3, output_geometry=False, strain_energy_every=1000)


def _py(code: str, repeat: int = 3) -> float:
    """Best-of-n wall time (s) of a fresh interpreter running ``code``."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True, capture_output=True)
        best = min(best, time.perf_counter() - t0)
    return best


def _inproc(code: str) -> dict:
    """Run ``code`` in a fresh interpreter; it prints a JSON dict of timings."""
    r = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def startup(tmp: Path) -> dict:
    out = dict(python=_py("pass"), import_pipeline=_py("import woundheal.pipeline.configuration"),
               import_simulator=_py("import woundheal.model.simulation, woundheal.model.trajectory"))
    code = f"""
import json, time
t0 = time.perf_counter()
import woundheal
from woundheal import Params
from woundheal.model.trajectory import write
t1 = time.perf_counter()
p = Params(**{TINY!r})
ds = woundheal.simulate(p, seed=1); t2 = time.perf_counter()
ds = woundheal.simulate(p, seed=1); t3 = time.perf_counter()
write(ds, {str(tmp / 'tiny.nc')!r})
print(json.dumps(dict(imports=t1 - t0, first=t2 - t1, second=t3 - t2)))
"""
    sim = _inproc(code)
    out["simulate_first_call"] = sim["first"]
    out["simulate_second_call"] = sim["second"]
    out["numba_cache_load"] = max(0.0, sim["first"] - sim["second"])
    code = f"""
import json, time
t0 = time.perf_counter()
import woundheal.observables as o
t1 = time.perf_counter()
o.summarize({str(tmp / 'tiny.nc')!r}); t2 = time.perf_counter()
o.summarize({str(tmp / 'tiny.nc')!r}); t3 = time.perf_counter()
print(json.dumps(dict(imports=t1 - t0, first=t2 - t1, second=t3 - t2)))
"""
    try:
        s = _inproc(code)
        out["import_observables"] = s["imports"]
        out["summarize_cache_load"] = max(0.0, s["first"] - s["second"])
    except subprocess.CalledProcessError as e:  # observables not importable
        out["import_observables"] = float("nan")
        out["summarize_cache_load"] = float("nan")
        print("note: woundheal.observables failed:", e.stderr[-300:], file=sys.stderr)
    return out


def simulation_cost(steps: int) -> dict:
    code = f"""
import json, time
from woundheal import Params
from woundheal.model.simulation import Simulation
from woundheal.model.trajectory import Recorder
p = Params(output_geometry=False)
t0 = time.perf_counter(); sim = Simulation(p, 1); t1 = time.perf_counter()
sim.step()
t2 = time.perf_counter()
for _ in range({steps}):
    sim.step()
t3 = time.perf_counter()
print(json.dumps(dict(build=t1 - t0, per_step=(t3 - t2) / {steps})))
"""
    return _inproc(code)


def counts() -> list[str]:
    from woundheal.pipeline import batches, configuration, grid

    lines = []
    for scale in ("paper", "quick", "tiny"):
        cfg = configuration.load_config(overrides={"scale": scale})
        tab = grid.run_table(cfg)
        n_batches = len(batches.config_batches(cfg))
        jobs = len(batches.config_simulation_batches(cfg))
        undup = sum(grid.expand_grid(cfg, f).drop_duplicates(["run_id", "replicate"]).shape[0]
                    for f in grid.figure_names(cfg))
        lines.append(f"  {scale:5s}: {len(tab):4d} points, {int(tab.n_replicates.sum()):5d} runs "
                     f"({undup} before dedup across figures), {jobs} simulation jobs "
                     f"(batch_size {cfg.get('batch_size', batches.DEFAULT_BATCH_RUNS)}) + "
                     f"{len(tab)} point summaries in {n_batches} jobs "
                     f"(summary_batch_size {cfg.get('summary_batch_size', batches.DEFAULT_BATCH_POINTS)})")
    return lines


def measured(results: Path) -> list[str]:
    """Per-job overhead of a finished workflow: benchmark wall minus simulated wall."""
    import xarray as xr

    lines, over, sims = [], [], []
    for b in sorted((results / "benchmarks" / "simulate").glob("*.tsv")):
        wall = float(b.read_text().splitlines()[1].split("\t")[0])
        if "." in b.stem:  # one point's replicate chunk: <run id>.r<first>-<last>
            rid, tag = b.stem.split(".")
            a, z = (int(x) for x in tag[1:].split("-"))
            files = [results / "runs" / rid / f"rep{k}.nc" for k in range(a, z + 1)]
        else:  # a simulation batch: its log names every run it wrote ("rep k (seed s) -> path")
            log = results / "logs" / "simulate" / f"{b.stem}.log"
            text = log.read_text(errors="replace") if log.exists() else ""
            files = [results.parent / m for m in re.findall(r"\) -> (\S+\.nc)$", text, re.M)]
            if not files:
                continue
        sim = 0.0
        for f in files:
            if not f.exists():
                break
            with xr.open_dataset(f) as ds:
                sim += float(ds.attrs.get("wall_time_s", 0.0))
        else:
            over.append(wall - sim)
            sims.append(sim)
    if over:
        lines.append(f"  {len(over)} simulation jobs: median job wall {statistics.median([o + s for o, s in zip(over, sims)]):.1f} s, "
                     f"median simulate() wall {statistics.median(sims):.1f} s, median overhead "
                     f"{statistics.median(over):.2f} s/job ({100 * sum(over) / max(1e-9, sum(over) + sum(sims)):.1f} % of job time)")
    sm, sm_over, n_pts = [], [], 0
    for b in sorted((results / "benchmarks" / "summarize").glob("*.tsv")):
        wall = float(b.read_text().splitlines()[1].split("\t")[0])
        sm.append(wall)
        # a batch job's log ends "<n> points summarized in <s> s" (summarize_batch)
        log = results / "logs" / "summarize" / f"{b.stem}.log"
        m = re.search(r"(\d+) points summarized in ([0-9.]+) s", log.read_text()) if log.exists() else None
        if m:
            n_pts += int(m.group(1))
            sm_over.append(wall - float(m.group(2)))
    if sm:
        lines.append(f"  {len(sm)} point-summary jobs: median wall {statistics.median(sm):.1f} s"
                     + (f"; {n_pts} points, start-up and writing {sum(sm_over) / 60:.1f} min "
                        f"({100 * sum(sm_over) / sum(sm):.1f} % of their job time)" if sm_over else ""))
    # every job's own wall time (Snakemake benchmark: files), summed: the workflow's wall time on
    # c cores is about this sum / c when the cores are kept busy (the greedy scheduler does)
    by_rule: dict[str, float] = {}
    for b in (results / "benchmarks").rglob("*.tsv"):
        rows = b.read_text().splitlines()
        if len(rows) > 1:
            rule = b.relative_to(results / "benchmarks").parts[0]
            by_rule[rule] = by_rule.get(rule, 0.0) + float(rows[1].split("\t")[0])
    if by_rule:
        tot = sum(by_rule.values())
        parts = ", ".join(f"{k} {v / 60:.1f}" for k, v in sorted(by_rule.items(), key=lambda kv: -kv[1]))
        lines.append(f"  sum of job wall times {tot / 60:.1f} min ({parts} min): about "
                     f"{tot / 120:.1f} min of wall time on 2 busy cores")
        wall = workflow_wall(results.parent / ".snakemake" / "log")
        if wall:
            n, first, last = wall
            w = (last - first).total_seconds()
            lines.append(f"  workflow wall time {w / 60:.1f} min ({first:%Y-%m-%d %H:%M} to {last:%H:%M}, "
                         f"the newest of {n} Snakemake log(s)); slot time not in any job "
                         f"{(2 * w - tot) / 60:.1f} min of {2 * w / 60:.1f} "
                         f"({100 * (2 * w - tot) / (2 * w):.0f} %: scheduling, and one core idle "
                         f"while a long job ends the DAG)")
        if over and sm:
            sim = sum(sims)
            lines.append(f"  time not in simulate(): {100 * (tot - sim) / tot:.0f} % of the job time "
                         f"(simulation-job start-up and writing {sum(over) / 60:.1f} min, point "
                         f"summaries {sum(sm) / 60:.1f} min, figures, videos and report "
                         f"{(tot - sim - sum(over) - sum(sm)) / 60:.1f} min)")
    return lines


def workflow_wall(logdir: Path):
    """(number of logs, first, last timestamp) of the newest Snakemake log in ``logdir``."""
    from datetime import datetime

    logs = sorted(logdir.glob("*.snakemake.log"))
    if not logs:
        return None
    stamps = [datetime.strptime(ln.strip()[1:-1], "%a %b %d %H:%M:%S %Y")
              for ln in logs[-1].read_text(errors="replace").splitlines()
              if ln.startswith("[") and ln.strip().endswith("]") and len(ln.strip()) == 26]
    return (len(logs), stamps[0], stamps[-1]) if stamps else None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=100, help="steps of a default run to time")
    ap.add_argument("--results", type=Path, default=None, help="a finished results/ folder")
    a = ap.parse_args(argv)
    print("runs and jobs per scale (at most batch_size runs per simulation job):")
    print("\n".join(counts()))
    with tempfile.TemporaryDirectory() as tmp:
        s = startup(Path(tmp))
    print("\nper-job start-up (fresh process, best of 3 where repeated):")
    for k, v in s.items():
        print(f"  {k:22s} {v:6.2f} s")
    job = s["import_simulator"] + s["numba_cache_load"] + 0.12 + 0.011  # + snakemake script preamble, greedy scheduling (workflow-notes)
    c = simulation_cost(a.steps)
    print(f"\ndefault run (N = 150): tissue build {c['build']:.1f} s, {1e3 * c['per_step']:.1f} ms/step "
          f"({a.steps} steps timed)")
    for steps in (1000, 2000):
        run = c["build"] + steps * c["per_step"]
        for batch in (1, 5):
            print(f"  {steps} steps: run {run:5.1f} s; start-up {job:.1f} s per job of {batch} "
                  f"= {100 * job / (job + batch * run):4.1f} % of the job")
    if a.results:
        print(f"\nmeasured in {a.results}:")
        print("\n".join(measured(a.results)) or "  (no benchmark files)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
