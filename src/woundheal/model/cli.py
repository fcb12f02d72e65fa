"""``woundheal run`` (one simulation to a netCDF trajectory) and ``woundheal params``."""
from __future__ import annotations

import argparse
import sys
import time


def add_subparser(sub) -> None:
    from .params import FIELD_INFO

    keys = ", ".join(FIELD_INFO)
    p = sub.add_parser(
        "run", help="simulate one wound to closure and write its trajectory",
        description="Simulate one wound closing under the full model (the calibrated reading of "
                    "Table 1, docs/model.md; --set reading=literal for the table as printed) and "
                    "write the run as a netCDF trajectory (docs/trajectory-format.md).",
        epilog=f"Parameter keys for --set (see `woundheal params` for units and ranges): {keys}",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", metavar="FILE", help="YAML file of parameter overrides (key: value)")
    p.add_argument("--set", dest="sets", metavar="KEY=VALUE", action="append", default=[],
                   help="override one parameter, e.g. --set k_p=1000 --set E_s=16 (repeatable)")
    p.add_argument("--seed", type=_seed, default=0, help="replicate seed (default 0; 0 to "
                   "2^63 - 1): drives the initial tissue, polarity noise, adhesion kinetics and "
                   "mode switching")
    p.add_argument("--out", required=True, metavar="RUN.nc", help="trajectory file to write "
                   "(checked writable before the run; written to a temporary name, then renamed)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--compression", choices=COMPRESSION_CHOICES, default="integers",
                   help="zlib-compress the 2-D integer arrays only (default: the float arrays "
                        "shrink 25-30 %% for ten times the write time), every 2-D array, or none")
    p.add_argument("--tissue-cache", metavar="DIR", default=None,
                   help="folder of cached initial tissues (bit-identical to a fresh build; default "
                        "$WOUNDHEAL_CACHE/tissues or ~/.cache/woundheal/tissues)")
    p.add_argument("--no-tissue-cache", action="store_true",
                   help="build the initial tissue even when a cached one exists")
    p.set_defaults(func=_run)

    q = sub.add_parser("params", help="list every parameter with its default, unit and range")
    q.set_defaults(func=_params)


#: the keys of woundheal.model.trajectory.COMPRESSION (not imported here: it loads numba)
COMPRESSION_CHOICES = ("integers", "all", "none")
SEED_MAX = 2**63 - 1  # stored as a 64-bit integer in the trajectory and the summaries


def _seed(s: str) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid seed {s!r}: must be an integer in [0, {SEED_MAX}]") from None
    if not 0 <= v <= SEED_MAX:
        raise argparse.ArgumentTypeError(f"invalid seed {v}: must be an integer in [0, {SEED_MAX}]")
    return v


def _progress_printer(quiet: bool):
    if quiet:
        return None
    tty = sys.stderr.isatty()
    t0 = time.perf_counter()
    last = [0.0]

    def cb(step, n_max, frac):
        now = time.perf_counter()
        if tty:
            if now - last[0] > 0.1:
                last[0] = now
                done = int(30 * step / n_max)
                sys.stderr.write(f"\r[{'#' * done}{'.' * (30 - done)}] step {step}/{n_max} "
                                 f"A/A0 = {frac:.3f}  {now - t0:.1f} s")
                sys.stderr.flush()
        elif now - last[0] > 10.0:  # a log line every 10 s when not on a terminal
            last[0] = now
            sys.stderr.write(f"step {step}/{n_max} A/A0 = {frac:.3f} wall {now - t0:.1f} s\n")
            sys.stderr.flush()

    return cb


def _run(args) -> int:
    from ..io.atomic import output_problem
    from ..cli import CLIError
    from .params import ParamError, load_params

    try:
        params = load_params(args.config, args.sets)
    except ParamError as e:
        raise CLIError(e) from None
    problem = output_problem(args.out)  # before the run, not after it
    if problem:
        raise CLIError(f"--out {problem}")
    from .simulation import SimulationError, simulate
    from .trajectory import write

    t0 = time.perf_counter()
    try:
        ds = simulate(params, seed=args.seed, progress=_progress_printer(args.quiet),
                      tissue_cache=_tissue_cache(args))
    except SimulationError as e:
        if not args.quiet and sys.stderr.isatty():
            sys.stderr.write("\n")
        print(f"woundheal run: error: {e}", file=sys.stderr)
        return 1
    if not args.quiet and sys.stderr.isatty():
        sys.stderr.write("\n")
    write(ds, args.out, args.compression)
    tc = float(ds.closure_time)
    closed = "closed at t_c = %.1f min" % tc if ds.attrs["closed"] else (
        "not closed by t_max = %.0f min (censored)" % params.t_max)
    print(f"{args.out}: {closed}; {ds.attrs['n_steps']} steps, {time.perf_counter() - t0:.1f} s wall")
    return 0


def _tissue_cache(args):
    """The tissue cache folder of ``woundheal run`` (None: build every time)."""
    import os
    from pathlib import Path

    if args.no_tissue_cache:
        return None
    if args.tissue_cache:
        return Path(args.tissue_cache)
    root = Path(os.environ.get("WOUNDHEAL_CACHE") or Path.home() / ".cache" / "woundheal")
    d = root / "tissues"
    try:
        d.mkdir(parents=True, exist_ok=True)
    except OSError:  # no writable cache: build (speed only)
        return None
    return d


def _params(args) -> int:
    from .params import F_P_CALIBRATE, FIELD_INFO, READINGS

    print("Defaults of the calibrated reading; a value marked * is the reading's choice "
          "(--set reading=literal for Table 1 as printed: docs/model.md, 'Readings').")
    for k, m in FIELD_INFO.items():
        rng = f"[{m['lo']}, {m['hi']}]" if m.get("lo") is not None else (
            "{" + ", ".join(m["choices"]) + "}" if m.get("choices") else "")
        d = m["default"]
        if m.get("kind") == "reading":
            v = READINGS["calibrated"][k]
            lit = READINGS["literal"][k]
            d = ("C03*" if v == F_P_CALIBRATE else f"{v}*")
            m = dict(m, doc=f"{m['doc']}; literal: {lit}")
        print(f"{k:24s} {d!s:>12} {m['unit']:12s} {rng:22s} {m['doc']} ({m['spec']})")
    return 0
