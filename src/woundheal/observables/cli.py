"""``woundheal observe RUN.nc [--out OBS.nc] [--all]``: summarise one trajectory (woundheal.observables.
summarize), write the summary as netCDF (temporary name, then rename) and print its headline
observables (``--all``: every observable)."""
from __future__ import annotations

import argparse
import math
import os

from .summary import N_OPPOSITE_BINS, N_PROFILE_BINS, N_THETA_BINS, VN_KAPPA_STATS
from .traction_obs import NO_SUBSTRATE

#: the default table: (variable, what it is), in the order printed
HEADLINE = (
    ("closure_time", "closure time t_c (A <= closure_fraction A(0))"),
    ("area_ratio_final", "final wound area A(t_end)/A(0)"),
    ("edge_speed", "closing speed of R_eff (linear fit)"),
    ("coverage_mean", "purse-string coverage, mean over [0, t_c]"),
    ("mean_strain_energy", "<SE>, substrate strain energy over [0, t_c]"),
    ("mean_traction_magnitude", "mean traction |T| under the tissue"),
    ("mu_eff", "effective friction <F_r / v_r>"),
    ("t1_count", "T1 transitions over [0, t_c]"),
    ("t1_rate", "T1 rate"),
    ("guidance", "guidance G (cells moving toward the wound)"),
)

#: per-bin counts and sufficient statistics the claim checks pool over replicates: in the
#: summary file, not printed (woundheal.observables.summary, "claim reductions")
ACCUMULATORS = frozenset(
    [f"theta_count_{i:02d}" for i in range(N_THETA_BINS)]
    + [f"vn_kappa_{k}" for k in VN_KAPPA_STATS]
    + [f"speed_profile_{q}_{i:02d}" for q in ("vr", "vt", "n") for i in range(N_PROFILE_BINS)]
    + [f"cvv_opposite_{j:02d}" for j in range(N_OPPOSITE_BINS)])

#: how to get what a run did not record (the ``missing`` reasons of summarize)
HINTS = {
    NO_SUBSTRATE: "record the substrate: `woundheal run --set output_substrate=true` (every frame; "
                  "--set substrate_every=N for every N-th)",
    "per-frame geometry not recorded (output_geometry was false)":
        "record it: `woundheal run --set output_geometry=true`",
    "traction reductions skipped (traction=False)": "run `woundheal observe` without --no-traction",
}


def _positive_int(s: str) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {s!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be a positive integer, got {v}")
    return v


def _grid_spacing(s: str) -> float:
    from ..model.params import FIELD_INFO

    lo, hi = FIELD_INFO["grid_spacing"]["lo"], FIELD_INFO["grid_spacing"]["hi"]
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number of um in [{lo}, {hi}], got {s!r}") from None
    if not lo <= v <= hi:
        raise argparse.ArgumentTypeError(f"must be in [{lo}, {hi}] um, got {v:g}")
    return v


def add_subparser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "observe", help="compute a run's scalar observables",
        description="Summarise one trajectory (woundheal.observables.summarize; docs/observables.md): "
                    "print the headline observables with their units (--all: every observable), "
                    "and with --out write all of them to netCDF (temporary name, then rename).")
    p.add_argument("trajectory", help="trajectory netCDF written by `woundheal run`")
    p.add_argument("--out", help="write the summary Dataset (every observable) to this netCDF "
                                 "file (checked writable before computing)")
    p.add_argument("--all", dest="full", action="store_true",
                   help="print every observable, not only the headline table")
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


def _fmt(x) -> str:
    if isinstance(x, float):
        return f"{x:.6g}" if math.isfinite(x) else "nan"
    return str(x)


def _missing_notes(ds) -> tuple[dict, list[str]]:
    """``({reason: note number}, note lines)``: one line per reason an observable is NaN, with
    how many are and, where known, the option that records what is missing."""
    count: dict[str, int] = {}
    for k, v in ds.data_vars.items():
        if "missing" in v.attrs and k not in ACCUMULATORS:
            count[v.attrs["missing"]] = count.get(v.attrs["missing"], 0) + 1
    number = {r: i + 1 for i, r in enumerate(count)}
    lines = []
    for r, i in number.items():
        hint = f"; {HINTS[r]}" if r in HINTS else ""
        lines.append(f"[{i}] {count[r]} observable{'s' * (count[r] != 1)} NaN: {r}{hint}")
    return number, lines


def format_summary(ds, full: bool = False, source: str | None = None) -> str:
    """The printed summary: the run, the headline table (:data:`HEADLINE`: name, value, units,
    what it is), the sign check of :func:`headline`, then (``full``) one line per other
    observable (name, value, units), the per-bin :data:`ACCUMULATORS` only counted. An
    observable the run cannot give (``missing``) points to a note ``[k]``; the notes come last,
    one per reason, with the option that records what is missing."""
    number, notes = _missing_notes(ds)
    who = f"{source}: " if source else ""
    lines = [f"{who}seed {ds.attrs.get('seed')}, {ds.attrs.get('stop_reason', '') or 'stop reason not recorded'}"]
    rows = []
    for k, what in HEADLINE:
        if k not in ds:
            continue
        v = ds[k]
        x = v.values.item()
        s = f"{x:.4g}" if isinstance(x, float) and math.isfinite(x) else _fmt(x)
        if k == "closure_time" and s == "nan" and _value(ds, "censored") == 1:
            s = "censored"
            what = f"closure time t_c: not closed by t_end = {_value(ds, 't_end'):.4g} min"
        if "missing" in v.attrs:
            what += f" [{number[v.attrs['missing']]}]"
        rows.append((k, s, v.attrs.get("units", ""), what))
    w = max(len(r[0]) for r in rows) if rows else 0
    wu = max(len(r[2]) for r in rows) if rows else 0
    lines += [f"{k:<{w}}  {s:>10}  {u:<{wu}}  {what}" for k, s, u, what in rows]
    lines.append(headline(ds)[1])
    shown = {k for k, _ in HEADLINE}
    rest = [k for k in ds.data_vars if k not in shown and k not in ACCUMULATORS]
    n_acc = sum(k in ACCUMULATORS for k in ds.data_vars)
    if full:
        lines.append(f"other observables ({len(rest)}):")
        w = max((len(k) for k in rest), default=0)
        wu = max((len(ds[k].attrs.get("units", "")) for k in rest), default=0)
        for k in rest:
            v = ds[k]
            note = f"  [{number[v.attrs['missing']]}]" if "missing" in v.attrs else ""
            lines.append(f"{k:<{w}}  {_fmt(v.values.item()):>12}  {v.attrs.get('units', ''):<{wu}}{note}".rstrip())
        if n_acc:
            lines.append(f"not printed: {n_acc} per-bin accumulators the claim checks pool over "
                         "replicates (theta_count_*, vn_kappa_*, speed_profile_*, cvv_opposite_NN); "
                         "they are in the --out file")
    lines += notes
    if not full:
        lines.append(f"--all prints {len(rest)} more observables; --out writes every one to netCDF")
    return "\n".join(lines)


def write_summary(ds, path) -> None:
    """Write atomically (woundheal.io.atomic.atomic_write: a temporary name beside ``path``, then
    rename; missing folders created)."""
    from ..io.atomic import atomic_write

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
    from ..io.atomic import output_problem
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
        print(format_summary(ds, full=args.full, source=args.trajectory))
    return 0
