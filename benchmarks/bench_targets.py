"""Wall time of Snakemake targets, as the README quotes them: each target from scratch in a fresh
working directory, then (``--rerender RULE ...``) again with only the named rules forced, which
times the render step on top of existing simulations.

    python benchmarks/bench_targets.py --scale tiny videos s12          # ~2 min on 2 cores
    python benchmarks/bench_targets.py video_s1 --rerender video_s1     # paper scale: one point + render
    python benchmarks/bench_targets.py --tracker ../shared/data/wound_images s12 --rerender track_wound render_s12

Prints one line per target (wall time, jobs run, date, cores, load) and asserts nothing. The
numba cache of the installed package is shared with the working directories, so the numbers are
"warm cache" numbers; the first run on a new machine adds its JIT compilation (about 20 s).
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def snakemake(workdir: Path, target: str, extra: list[str]) -> tuple[float, int, str]:
    """(wall s, jobs run, log tail) of ``snakemake -j2 ... -- target`` in ``workdir``."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir), "-j2",
           "--scheduler", "greedy", *extra, "--", target]
    t0 = time.perf_counter()
    r = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"))
    wall = time.perf_counter() - t0
    log = r.stdout + r.stderr
    if r.returncode != 0:
        raise SystemExit(f"snakemake {target} failed ({r.returncode}):\n{log[-3000:]}")
    done = re.findall(r"(\d+) of (\d+) steps", log)
    return wall, int(done[-1][1]) if done else 0, log


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("targets", nargs="+")
    ap.add_argument("--scale", default=None, help="config scale (paper when omitted)")
    ap.add_argument("--tracker", default=None, help="tracker/data folder (default: the shipped example)")
    ap.add_argument("--rerender", nargs="*", default=[], metavar="RULE",
                    help="then force these rules and time the target again")
    ap.add_argument("--keep", type=Path, default=None, help="working directory to use and keep")
    a = ap.parse_args(argv)

    extra = []
    cfg = ([f"scale={a.scale}"] if a.scale else []) + \
          ([f"tracker={{data: {Path(a.tracker).resolve()}}}"] if a.tracker else [])
    if cfg:
        extra = ["--config", *cfg]
    print(f"{date.today()}  {os.cpu_count()} cores  load {os.getloadavg()[0]:.1f}  "
          f"scale {a.scale or 'paper'}")
    for target in a.targets:
        wd = a.keep or Path(tempfile.mkdtemp(prefix=f"bench_{target}_"))
        (wd / "config").mkdir(parents=True, exist_ok=True)
        for f in (ROOT / "config").glob("*.yaml"):
            shutil.copy(f, wd / "config" / f.name)
        wall, jobs, _ = snakemake(wd, target, extra)
        print(f"  {target:12s} from scratch: {wall:7.1f} s, {jobs} jobs  (load {os.getloadavg()[0]:.1f})")
        if a.rerender:
            wall2, jobs2, _ = snakemake(wd, target, extra + ["--forcerun", *a.rerender])
            print(f"  {target:12s} re-render ({', '.join(a.rerender)}): {wall2:7.1f} s, {jobs2} jobs")
        if a.keep is None:
            shutil.rmtree(wd, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
