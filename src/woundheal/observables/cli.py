"""``woundheal observe RUN.nc --out OBS.nc``: summarise one trajectory (woundheal.observables.
summarize), write the summary as netCDF (temporary name, then rename) and print it."""
from __future__ import annotations

import argparse
import math
import os
import sys


def add_subparser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser("observe", help="compute a run's scalar observables",
                              description=__doc__.splitlines()[0])
    p.add_argument("trajectory", help="trajectory netCDF written by `woundheal run`")
    p.add_argument("--out", help="write the summary Dataset to this netCDF file")
    p.add_argument("--law", choices=("paper", "network"), default="paper",
                   help="stress law of the traction observables (default: the paper's, spec A27)")
    p.add_argument("--grid-spacing", type=float, default=None,
                   help="traction grid spacing h_g in um (default: the run's grid_spacing)")
    p.add_argument("--traction-stride", type=int, default=1,
                   help="use every n-th stored substrate frame for traction reductions")
    p.add_argument("--no-traction", action="store_true", help="skip traction reductions")
    p.add_argument("--quiet", action="store_true", help="do not print the summary")
    p.set_defaults(func=run)
    return p


def _value(ds, name):
    return float(ds[name].values) if name in ds else math.nan


def headline(ds) -> list[str]:
    """The four numbers issue 3 asks for (closure time, <SE>, T1 rate, G) with their units, the
    censoring stated in words, and a check that each is finite and physically signed
    (t_c > 0, <SE> >= 0, T1 rate >= 0, 0 <= G <= 1)."""
    tc, se, t1, g = (_value(ds, k) for k in ("closure_time", "mean_strain_energy", "t1_rate", "guidance"))
    win = _value(ds, "closure_time_capped")
    if math.isfinite(tc):
        closure = f"closure time {tc:.4g} min"
    else:
        closure = (f"closure time censored (not closed by t_end = {_value(ds, 't_end'):.4g} min, "
                   f"A/A0 = {_value(ds, 'area_ratio_final'):.3g} there; capped value {win:.4g} min)")
    lines = [f"headline: {closure}; <SE> = {se:.6g} nN um over [0, {win:.4g}] min; "
             f"T1 rate = {t1:.4g} hr-1; G = {g:.4g}"]
    checks = dict(closure_time=math.isfinite(win) and win > 0 and (not math.isfinite(tc) or tc > 0),
                  mean_strain_energy=math.isfinite(se) and se >= 0,
                  t1_rate=math.isfinite(t1) and t1 >= 0,
                  guidance=math.isfinite(g) and 0 <= g <= 1)
    bad = [k for k, ok in checks.items() if not ok]
    lines.append("signs: " + ("finite and physically signed (t_c > 0 or censored, <SE> >= 0, T1 rate >= 0, "
                              "0 <= G <= 1)" if not bad else "NOT finite or wrongly signed: " + ", ".join(bad)))
    return lines


def format_summary(ds) -> str:
    """A headline (:func:`headline`), then one line per observable: name, value, units, and the
    reason when it is missing."""
    lines = [f"run seed={ds.attrs.get('seed')} stop_reason={ds.attrs.get('stop_reason', '')}"]
    lines += headline(ds)
    w = max(len(k) for k in ds.data_vars)
    for k, v in ds.data_vars.items():
        x = v.values.item()
        s = f"{x:.6g}" if isinstance(x, float) and math.isfinite(x) else str(x)
        extra = f"  ({v.attrs['missing']})" if "missing" in v.attrs else ""
        lines.append(f"{k:<{w}}  {s:>12}  {v.attrs.get('units', '')}{extra}")
    return "\n".join(lines)


def write_summary(ds, path) -> None:
    """Write atomically: to ``path.tmp-<pid>``, then rename."""
    tmp = f"{path}.tmp-{os.getpid()}"
    try:
        ds.to_netcdf(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def run(args) -> int:
    from .summary import summarize

    if not os.path.exists(args.trajectory):
        print(f"woundheal observe: no such file: {args.trajectory}", file=sys.stderr)
        return 2
    ds = summarize(args.trajectory, law=args.law, h_g=args.grid_spacing,
                   traction_stride=args.traction_stride, traction=not args.no_traction)
    if args.out:
        write_summary(ds, args.out)
    if not args.quiet:
        print(format_summary(ds))
    return 0
