"""``woundheal observe RUN.nc --out OBS.nc``: summarise one trajectory (woundheal.observables.
summarize), write the summary as netCDF (temporary name, then rename) and print it."""
from __future__ import annotations

import argparse
import math
import os


def _positive_int(s: str) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {s!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {v}")
    return v


def _grid_spacing(s: str) -> float:
    from ..params import FIELD_INFO

    lo, hi = FIELD_INFO["grid_spacing"]["lo"], FIELD_INFO["grid_spacing"]["hi"]
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number of um in [{lo}, {hi}], got {s!r}") from None
    if not lo <= v <= hi:
        raise argparse.ArgumentTypeError(f"must be in [{lo}, {hi}] um, got {v:g}")
    return v


def add_subparser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser("observe", help="compute a run's scalar observables",
                              description=__doc__.splitlines()[0])
    p.add_argument("trajectory", help="trajectory netCDF written by `woundheal run`")
    p.add_argument("--out", help="write the summary Dataset to this netCDF file (checked "
                                 "writable before computing)")
    p.add_argument("--law", choices=("paper", "network"), default="paper",
                   help="stress law of the traction observables (default: the paper's, spec A27)")
    p.add_argument("--grid-spacing", type=_grid_spacing, default=None, metavar="UM",
                   help="traction grid spacing h_g in um (default: the run's grid_spacing)")
    p.add_argument("--traction-stride", type=_positive_int, default=1, metavar="N",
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
    """Write atomically (woundheal.atomic.atomic_write: a temporary name beside ``path``, then
    rename; missing folders created)."""
    from ..atomic import atomic_write

    atomic_write(path, lambda tmp: ds.to_netcdf(tmp))


_NETCDF_MAGIC = (b"CDF\x01", b"CDF\x02", b"CDF\x05", b"\x89HDF\r\n\x1a\n")


def read_trajectory(path):
    """The trajectory at ``path`` as a loaded Dataset; a file that is not one raises CLIError,
    one line naming the file: missing, a folder, empty, not netCDF, unreadable (truncated or
    corrupt), or netCDF without the trajectory's variables (e.g. a summary)."""
    import xarray as xr

    from ..cli import CLIError

    if not os.path.exists(path):
        raise CLIError(f"{path}: no such file")
    if os.path.isdir(path):
        raise CLIError(f"{path}: is a folder, not a trajectory file")
    size = os.path.getsize(path)
    if size == 0:
        raise CLIError(f"{path}: empty file (0 bytes), not a trajectory")
    with open(path, "rb") as fh:
        head = fh.read(8)
    if not any(head.startswith(m) for m in _NETCDF_MAGIC):
        raise CLIError(f"{path}: not a netCDF file (expected a trajectory written by `woundheal run`)")
    try:
        with xr.open_dataset(path) as ds:
            ds = ds.load()
    except Exception as e:  # noqa: BLE001 - any failure to read the file is reported as one line
        why = e.strerror if isinstance(e, OSError) and e.strerror else " ".join(str(e).split())
        raise CLIError(f"{path}: cannot read this netCDF file, truncated or corrupt? "
                       f"({type(e).__name__}: {why[:160]})") from None
    need = [k for k in ("time", "wound_area") if k not in ds.variables]
    if need:
        what = ("a summary written by `woundheal observe --out`"
                if "closure_time" in ds and "time" not in ds.dims else "netCDF")
        raise CLIError(f"{path}: not a woundheal trajectory ({what}, no variable "
                       f"{' or '.join(repr(k) for k in need)})")
    return ds


def run(args) -> int:
    from ..atomic import output_problem
    from ..cli import CLIError
    from .summary import summarize

    if args.out:
        problem = output_problem(args.out)  # before the work, not after it
        if problem:
            raise CLIError(f"--out {problem}")
    traj = read_trajectory(args.trajectory)
    ds = summarize(traj, law=args.law, h_g=args.grid_spacing,
                   traction_stride=args.traction_stride, traction=not args.no_traction)
    if args.out:
        write_summary(ds, args.out)
    if not args.quiet:
        print(format_summary(ds))
    return 0
