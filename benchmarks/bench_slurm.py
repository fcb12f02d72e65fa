"""The small grid of tests/cluster (Fig 3 at the tiny scale, 2 replicates, 1.5 simulated min: 12
runs, 6 point summaries, one figure; ``--target fig2``: the 12-point grid docs/cluster.md
measured) locally (-j2) and through a real single-node SLURM
(tests/cluster/start_slurm.sh) with the slurm profile, with and without job groups (a figure's
summary and render in one job); prints the wall times and the overhead per SLURM job.

    python benchmarks/bench_slurm.py                   # needs root; ~15 min on 2 shared cores
    python benchmarks/bench_slurm.py --modes grouped   # some of: local grouped ungrouped
    python benchmarks/bench_slurm.py --target fig2 --batch-size 12    # 12 runs per simulation job

"Ungrouped" runs a copy of the workflow with the rules' `group:` lines removed (the profile's
groups cannot be switched off from the command line: rule-level groups win), so every rule is
its own SLURM job. Per SLURM job it reports the time inside the job that is not the rules' own
(Snakemake start-up in the job, srun, the job-step's nested Snakemake per group member) and the
wall time lost against the local run, per job slot. Prints its figures; asserts nothing.
"""
from __future__ import annotations

import argparse
import csv
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.cluster.conftest import (GRID_TARGET, HERE, PROFILE, make_workdir,  # noqa: E402
                                    snakemake)

STATUS = ["--slurm-init-seconds-before-status-checks", "2", "--jobs", "2"]


def ungrouped_workflow(dest: Path) -> Path:
    """A copy of Snakefile + workflow/ without `group:` lines; returns the copy's Snakefile."""
    shutil.copy(ROOT / "Snakefile", dest / "Snakefile")
    shutil.copytree(ROOT / "workflow", dest / "workflow")
    for smk in (dest / "workflow" / "rules").glob("*.smk"):
        lines = smk.read_text().splitlines(keepends=True)
        out, skip = [], False
        for ln in lines:
            if ln.strip() == "group:":
                skip = True
                continue
            if skip:
                skip = False
                continue
            out.append(ln)
        smk.write_text("".join(out))
    return dest / "Snakefile"


def rule_seconds(wd: Path) -> float:
    """Sum of the rules' own wall time (the benchmark: files)."""
    total = 0.0
    for f in (wd / "results" / "benchmarks").rglob("*.tsv"):
        with open(f) as fh:
            rows = list(csv.DictReader(fh, delimiter="\t"))
        total += float(rows[-1]["s"])
    return total


def slurm_jobs(since: set[str]):
    out = subprocess.run(["squeue", "-h", "-t", "all", "-o", "%i|%S|%e"], capture_output=True,
                         text=True).stdout
    jobs = []
    for ln in out.splitlines():
        i, s, e = ln.split("|")
        if i not in since:
            jobs.append((i, datetime.fromisoformat(s), datetime.fromisoformat(e)))
    return jobs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modes", nargs="+", default=["local", "grouped", "ungrouped"])
    ap.add_argument("--batch-size", type=int, default=None,
                    help="runs per simulation job (the config's batch_size by default)")
    ap.add_argument("--target", default=GRID_TARGET, help="the figure of the small grid")
    a = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench_slurm-"))
    state = tempfile.mkdtemp(prefix="woundheal-slurm-", dir="/var/tmp")
    load0 = open("/proc/loadavg").read().split()[0]
    started = False
    try:
        if any(m != "local" for m in a.modes):
            r = subprocess.run(["bash", str(HERE / "start_slurm.sh"), state], capture_output=True, text=True)
            if r.returncode:
                sys.exit(f"SLURM: {r.stderr.strip().splitlines()[-1]}")
            started = True
        res = {}
        for mode in a.modes:
            wd = make_workdir(tmp / mode, **({"batch_size": a.batch_size} if a.batch_size else {}))
            if mode == "local":
                _, wall = snakemake(wd, "-j2", "--scheduler", "greedy", "--", a.target, timeout=3600)
                res[mode] = dict(wall=wall, rules=rule_seconds(wd))
                print(f"local -j2: {wall:.1f} s wall; rules' own wall {res[mode]['rules']:.1f} s", flush=True)
                continue
            extra = []
            if mode == "ungrouped":
                # snakemake() passes the repository's Snakefile first; a second -s wins
                extra = ["-s", str(ungrouped_workflow(wd))]
            before = {j[0] for j in slurm_jobs(set())}
            args = ["--profile", str(PROFILE), *STATUS, *extra, "--", a.target]
            _, wall = snakemake(wd, *args, timeout=3600)
            jobs = slurm_jobs(before)
            inside = sum((e - s).total_seconds() for _, s, e in jobs)
            rules = rule_seconds(wd)
            res[mode] = dict(wall=wall, jobs=len(jobs), inside=inside, rules=rules)
            print(f"SLURM {mode}: {wall:.1f} s wall, {len(jobs)} SLURM jobs, {inside:.1f} s inside "
                  f"jobs, rules' own wall {rules:.1f} s: {(inside - rules) / len(jobs):.1f} s per job "
                  f"inside a job not in a rule", flush=True)
        if "local" in res:
            for mode in ("grouped", "ungrouped"):
                if mode in res:
                    r = res[mode]
                    print(f"{mode}: {(r['wall'] - res['local']['wall']) * 2 / r['jobs']:.1f} s of wall "
                          f"per SLURM job per slot against local -j2", flush=True)
        print(f"load average at start {load0}, at end {open('/proc/loadavg').read().split()[0]} (2 cores)")
    finally:
        if started:
            subprocess.run(["bash", str(HERE / "stop_slurm.sh"), state], capture_output=True)
        shutil.rmtree(tmp, ignore_errors=True)
        shutil.rmtree(state, ignore_errors=True)


if __name__ == "__main__":
    main()
