"""Stability at the extremes (issue 7): every grid corner of the spec run in full, at the
paper's step and at half of it.

:data:`CORNERS` holds the smallest and largest value of each swept parameter (paper-spec.md
section 0) that a figure varies; each is combined with k_p = 0 (crawling) and 1000/hr
(purse-string) and run to closure or the 6 hr cap at dt = 3.6 s and 1.8 s on the same tissue.
:func:`run_corner` reports how the run ended (closed, censored, or the SimulationError /
TissueError message that stopped it), the closure time at both steps and its relative change,
the area left at the end, the largest number of locally folded cells in any frame, and whether
every recorded energy stayed finite. :func:`passive_energy` checks the physics of a passive
tissue (no activity, no kinetics): its energy must not increase. The short-window versions of
the same corners are the tests of ``tests/studies/test_extremes.py``. Times in min, areas in um^2.
"""
from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

__all__ = ["CORNERS", "K_P", "run_corner", "passive_energy", "corner_table", "corner_figure"]

#: corner name -> Params overrides (p0 through P0 = p0 sqrt(A0), A0 = 100 um^2, spec A37;
#: R = 30 um needs N = 250 as in the Fig 2A grid)
CORNERS: dict[str, dict] = {
    "E_s 0.1 kPa": dict(E_s=0.1), "E_s 64 kPa": dict(E_s=64.0),
    "p0 2.6": dict(P0=26.0), "p0 4.6": dict(P0=46.0),
    "v0 30 um/hr": dict(v0=30.0),
    "R 5 um": dict(R=5.0), "R 30 um": dict(R=30.0, N=250),
    "AR 4": dict(shape="ellipse", AR=4.0), "flower 0.2": dict(shape="flower", flower_eps=0.2),
    "k_off 500/hr": dict(k_off=500.0),
    "gamma_ps 0 nN": dict(gamma_ps=0.0), "gamma_ps 1200 nN": dict(gamma_ps=1200.0),
    "f_p 0.5 uN": dict(f_p=0.5), "f_p 8 uN": dict(f_p=8.0),
    "catch bonds": dict(adhesion="catch"),
}
#: the two ends of the motility grid every corner is combined with
K_P = (0.0, 1000.0)


def _one(params: Mapping, seed: int, tissue_cache) -> dict:
    from ..model.params import Params
    from ..model import model_errors
    from ..model.simulation import simulate

    t0 = time.perf_counter()
    try:
        ds = simulate(Params(**params), seed, tissue_cache=tissue_cache)
    except model_errors() as e:
        return dict(status="error", message=str(e).split(". Parameters")[0][:300],
                    wall_s=time.perf_counter() - t0)
    a = np.asarray(ds["wound_area"].values, float)
    energies = [np.asarray(ds[v].values, float) for v in ("tissue_energy", "substrate_strain_energy")
                if v in ds]
    folded = int(np.nanmax(ds["n_folded_cells"].values)) if "n_folded_cells" in ds else -1
    tc = float(ds["closure_time"].values)
    return dict(status="closed" if np.isfinite(tc) else "censored", message=ds.attrs["stop_reason"],
                closure_time=tc, area_end=float(a[-1] / a[0]), max_folded=folded,
                # SE(t) is NaN in frames where it is not computed; never infinite
                energies_finite=bool(np.isfinite(energies[0]).all()
                                     and not any(np.isinf(e).any() for e in energies)),
                wall_s=time.perf_counter() - t0, n_steps=int(ds.attrs.get("n_steps", 0)))


def run_corner(name: str, k_p: float, seed: int = 1, dt: float = 3.6, tissue_cache=None,
               extra: Mapping | None = None, log=print) -> dict:
    """Corner ``name`` at ``k_p`` run in full at ``dt`` and ``dt / 2`` (same seed and tissue):
    a row with both outcomes, ``d_tc_rel`` = |t_c(dt/2) - t_c(dt)| / t_c(dt/2) when both
    closed, and ``d_area_end`` = the change of A(end)/A(0) when both were censored."""
    base = {**CORNERS[name], "k_p": float(k_p), **(extra or {})}
    full = _one({**base, "dt": dt}, seed, tissue_cache)
    half = _one({**base, "dt": dt / 2}, seed, tissue_cache)
    row = dict(corner=name, k_p=float(k_p), seed=seed, dt=dt,
               params=json.dumps(base, sort_keys=True))
    for tag, r in (("", full), ("_half", half)):
        for k, v in r.items():
            row[f"{k}{tag}"] = v
    both_closed = full["status"] == half["status"] == "closed"
    both_cens = full["status"] == half["status"] == "censored"
    row["d_tc_rel"] = (abs(half["closure_time"] - full["closure_time"]) / half["closure_time"]
                       if both_closed else math.nan)
    row["d_area_end"] = abs(half["area_end"] - full["area_end"]) if both_cens else math.nan
    log(f"{name:>18} k_p={k_p:g}: {full['status']} / {half['status']} "
        f"t_c {full.get('closure_time', math.nan):.1f} / {half.get('closure_time', math.nan):.1f} min, "
        f"{full['wall_s']:.0f} + {half['wall_s']:.0f} s")
    return row


def passive_energy(seed: int = 2, t_max: float = 60.0, tissue_cache=None) -> dict:
    """A passive tissue (v0 = f_p = gamma_ps = 0, no adhesion kinetics) relaxing for ``t_max``
    min: the largest increase of tissue + substrate spring energy between frames, relative to
    the initial energy (must be <= 0 up to round-off)."""
    from ..model.params import Params
    from ..model.simulation import simulate

    ds = simulate(Params(t_max=t_max, v0=0.0, f_p=0.0, gamma_ps=0.0, k_on=0.0, k_off=0.0),
                  seed, tissue_cache=tissue_cache)
    e = ds["tissue_energy"].values + ds["substrate_spring_energy"].values
    return dict(corner="passive tissue", seed=seed, t_max=t_max,
                max_rel_increase=float(np.max(np.diff(e)) / abs(e[0])),
                energy_start=float(e[0]), energy_end=float(e[-1]))


def corner_table(rows: Sequence[Mapping]):
    """The corner rows as a DataFrame, sorted by corner and k_p."""
    import pandas as pd

    return pd.DataFrame(list(rows)).sort_values(["corner", "k_p"], kind="stable")


def corner_figure(rows: Sequence[Mapping]):
    """Closure time (censored: the cap, open markers; errors: crosses) at dt against dt/2 per
    corner and k_p."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    df = corner_table([r for r in rows if "k_p" in r])
    fig, ax = plt.subplots(figsize=(9, 0.28 * len(df) + 1.5), layout="constrained")
    y = np.arange(len(df))
    for tag, off, col in (("", -0.15, "tab:blue"), ("_half", 0.15, "tab:orange")):
        for yi, (_, r) in zip(y, df.iterrows()):
            st = r[f"status{tag}"]
            if st == "closed":
                ax.plot(r[f"closure_time{tag}"], yi + off, "o", color=col)
            elif st == "censored":
                ax.plot(360.0, yi + off, "o", mfc="none", color=col)
                ax.annotate(f"A={r[f'area_end{tag}']:.2f}", (360.0, yi + off), fontsize=6,
                            xytext=(4, -2), textcoords="offset points")
            else:
                ax.plot(0.0, yi + off, "x", color="tab:red")
    ax.set_yticks(y, [f"{c}, k_p={k:g}" for c, k in zip(df["corner"], df["k_p"])], fontsize=7)
    ax.set_xlabel("closure time (min); open = censored at the cap (A/A0 left), x = error")
    ax.plot([], [], "o", color="tab:blue", label="dt = 3.6 s")
    ax.plot([], [], "o", color="tab:orange", label="dt = 1.8 s")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_xlim(-10, 420)
    return fig


# ---------------------------------------------------------------------------- pipeline steps
def slug(name: str, k_p: float) -> str:
    """File-name token of a corner run, e.g. ``E_s_0.1_kPa__kp1000``."""
    import re

    return re.sub(r"[^A-Za-z0-9.]+", "_", name).strip("_") + f"__kp{k_p:g}"


def jobs() -> dict[str, tuple[str, float]]:
    """token -> (corner, k_p) of every corner run."""
    return {slug(c, k): (c, k) for c in CORNERS for k in K_P}


def scale_extra(config) -> dict:
    """Reduced scales run the same corners over a short window (the tests' kind of check)."""
    return {"paper": {}, "tiny": {"t_max": 3.0}}.get(config.get("scale", "paper"), {"t_max": 10.0})


def corner_step(config, token: str, out, tissue_cache=None, log=print) -> Path:
    """Rule ``corner_run``: one corner at one k_p, both steps, as JSON."""
    from ..io.atomic import write_json

    c, k = jobs()[token]
    return write_json(run_corner(c, k, tissue_cache=tissue_cache, extra=scale_extra(config),
                                  log=log), out)


def passive_step(config, out, tissue_cache=None) -> Path:
    from ..io.atomic import write_json

    t = 60.0 if config.get("scale", "paper") == "paper" else 3.0
    return write_json(passive_energy(t_max=t, tissue_cache=tissue_cache), out)


def report_step(inputs: Sequence, passive_json, csv, png, pdf=None) -> None:
    """Rule ``corner_report``: the table (one row per corner and k_p, then the passive tissue)
    and the figure."""
    import pandas as pd

    from ..io.atomic import atomic_write

    rows = [json.loads(Path(p).read_text()) for p in inputs]
    df = pd.concat([corner_table(rows), pd.DataFrame([json.loads(Path(passive_json).read_text())])],
                   ignore_index=True)
    atomic_write(csv, lambda tmp: df.to_csv(tmp, index=False))
    fig = corner_figure(rows)
    for p in [q for q in (png, pdf) if q]:
        atomic_write(p, lambda tmp: fig.savefig(tmp, dpi=150))
    import matplotlib.pyplot as plt

    plt.close(fig)
