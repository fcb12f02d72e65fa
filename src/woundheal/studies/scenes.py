"""Scenes: what each figure's runs record and model, what that saves and what it changes (issue 7).

A *scene* is the part of a run's configuration that a figure chooses for its own needs rather
than for the physics: which outputs are recorded (``output_geometry``, ``output_substrate`` and
how often, ``strain_energy_every``, ``frame_interval``: :data:`woundheal.pipeline.grid.SCENE_KEYS`)
and, where a figure's claims allow it, a cheaper model part (the rigid substrate; T1s off is
S10 Fig's own swept parameter, not a reduction). The pipeline merges the scenes of every sweep
that uses a run (booleans OR, intervals minimum), so each distinct merged scene is one cost class.

Two measurements, each a paired comparison at the same seed:

- :func:`measure_outputs`: every distinct scene of the config against :data:`FULL_SCENE`
  (everything recorded every frame) on one parameter point: wall time, trajectory bytes, and
  whether the dynamics changed (max |A_scene(t) - A_full(t)| / A(0) over the common frames,
  and the same for SE(t); recording must not feed back, so both are expected to be exactly 0).
- :func:`measure_model_reduction`: a model reduction (:data:`MODEL_CANDIDATES`) on the first
  point of a sweep, over several seeds, to t_max: closure time change, A(t) change, wall time,
  against the tolerance of the claim that the sweep serves. A reduction is used in the pipeline
  only where :func:`decide` says the change is inside that tolerance *and* it saves time net of
  the runs it would stop sharing with other sweeps (a reduced point gets its own run id).

Times are s, areas um^2, closure times min. Pure drivers over :func:`woundheal.simulate`; the
rules in ``workflow/rules/accuracy.smk`` call them, and :func:`scene_figure` draws the result.
"""
from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..io.atomic import write_json

__all__ = ["FULL_SCENE", "MODEL_CANDIDATES", "scene_label", "distinct_scenes",
           "measure_outputs", "measure_model_reduction", "decide", "scene_figure"]

#: everything recorded, displacements and SE(t) at every frame (the comparison point)
FULL_SCENE = dict(output_geometry=True, output_substrate=True, substrate_every=1,
                  strain_energy_every=1, frame_interval=10)

#: figure/sweep -> the candidate reduction: its name, the Params overrides of the reduced and
#: of the full run, the claim the sweep serves and how its tolerance is set, the grid point
#: measured (the sweep's default-valued one), and the sweeps the claim compares it with (they
#: must take the same reduction, or the claim would compare two models). Only sweeps whose
#: claims use closure time alone qualify for the rigid substrate; every other simulated sweep
#: feeds <SE>, tractions or mu_eff (directly, or pooled by S6 and S11).
MODEL_CANDIDATES = {
    "s14/A": dict(name="rigid substrate", reduced={"substrate": "rigid"},
                  full={"substrate": "elastic"}, claim="C07",
                  tolerance="relative 0.10 (C07: |t_c(N) - t_c(150)| / t_c(150) <= 0.10)",
                  at={"N": 150}, companions=()),
    "s7/B": dict(name="rigid substrate", reduced={"substrate": "rigid"},
                 full={"substrate": "elastic"}, claim="C61",
                 tolerance="the replicate SEM of t_c (C61 compares t_c(kappa*) with t_c(M) + SEM(M))",
                 at={"kappa_star": 0.05}, companions=("s7/B_modes",)),
}


def scene_label(scene: Mapping) -> str:
    """Short name of a scene, e.g. ``geom+sub/2`` (geometry, displacements every 2 frames)."""
    parts = []
    if scene.get("output_geometry"):
        parts.append("geom")
    if scene.get("output_substrate"):
        parts.append(f"sub/{int(scene.get('substrate_every', 1))}")
    lab = "+".join(parts) if parts else "scalars"
    if int(scene.get("frame_interval", 10)) != 10:
        lab += f" fi{int(scene['frame_interval'])}"
    return lab


def distinct_scenes(config) -> list[dict]:
    """The merged scenes of the config's runs: ``[{scene, label, n_points, n_runs, users}]``,
    most used first (``n_runs`` counts replicates)."""
    from ..pipeline import grid

    rt = grid.run_table(config)
    out = []
    for s, g in rt.groupby("scene"):
        users = sorted({u for us in g["users"] for u in us.split()})
        sc = json.loads(s)
        out.append(dict(scene=sc, label=scene_label(sc), n_points=int(len(g)),
                        n_runs=int(g["n_replicates"].sum()), users=users))
    return sorted(out, key=lambda d: -d["n_runs"])


def _run(params: Mapping, seed: int, tissue_cache, keep_file: Path | None = None) -> dict:
    """One simulation: wall time (s, tissue excluded), trajectory bytes, A(t)/A(0), SE(t), t_c."""
    from ..model.params import Params
    from ..model import model_errors
    from ..model.simulation import simulate

    t0 = time.perf_counter()
    c0 = time.process_time()
    try:
        ds = simulate(Params(**params), seed, tissue_cache=tissue_cache)
    except model_errors() as e:
        # recorded, as the pipeline records it (on_simulation_error: record)
        return dict(wall_s=time.perf_counter() - t0, cpu_s=time.process_time() - c0,
                    bytes=math.nan, time=np.zeros(0),
                    area=np.zeros(0), se=np.zeros(0), closure_time=math.nan, n_steps=0,
                    error=str(e).split(". Parameters")[0])
    wall = time.perf_counter() - t0 - float(ds.attrs.get("tissue_time_s", 0.0))
    # CPU time of this process: the runs are single-threaded, and unlike wall time it does not
    # count other jobs on a shared machine (tissue from the cache: a few ms)
    cpu = time.process_time() - c0
    nbytes = math.nan
    if keep_file is not None:
        from ..model.trajectory import write

        write(ds, keep_file)   # as the pipeline writes it (compressed)
        nbytes = keep_file.stat().st_size
    a = np.asarray(ds["wound_area"].values, float)
    return dict(wall_s=wall, cpu_s=cpu, bytes=nbytes, time=np.asarray(ds["time"].values, float),
                area=a / a[0], se=np.asarray(ds["substrate_strain_energy"].values, float),
                closure_time=float(ds["closure_time"].values),
                n_steps=int(ds.attrs.get("n_steps", 0)))


def _paired_change(ref: dict, run: dict, key: str) -> float:
    """max over the common frames of |run - ref| (scaled by max |ref| for SE)."""
    t = np.intersect1d(ref["time"], run["time"])
    if t.size == 0:
        return math.nan
    r = ref[key][np.searchsorted(ref["time"], t)]
    x = run[key][np.searchsorted(run["time"], t)]
    ok = np.isfinite(r) & np.isfinite(x)
    if not ok.any():
        return 0.0 if not (np.isfinite(r).any() or np.isfinite(x).any()) else math.nan
    d = float(np.max(np.abs(x[ok] - r[ok])))
    if key == "se":
        s = float(np.max(np.abs(r[ok])))
        return d / s if s > 0 else d
    return d


def measure_outputs(config, params: Mapping | None = None, seed: int = 1, t_max: float = 60.0,
                    tissue_cache=None, workdir=None, log=print) -> list[dict]:
    """Every distinct scene of ``config`` and :data:`FULL_SCENE` on one point (default: the
    default wound, k_p = 4) for ``t_max`` min at ``seed``; rows with the scene's label, its use
    in the config, wall time (s), bytes, their ratios to the full scene, and the change of the
    dynamics (``d_area``: max |Delta A/A(0)|; ``d_se``: max |Delta SE| / max SE)."""
    import tempfile

    base = dict(params or {"k_p": 4.0})
    base["t_max"] = float(t_max)
    wd = Path(workdir or tempfile.mkdtemp(prefix="scenes-"))
    scenes = [dict(scene=FULL_SCENE, label="full", n_points=0, n_runs=0, users=[])] + \
        distinct_scenes(config)
    _run({**base, **FULL_SCENE}, seed, tissue_cache)   # warm: JIT and tissue out of the timings
    ref = None
    rows = []
    for k, s in enumerate(scenes):
        r = _run({**base, **s["scene"]}, seed, tissue_cache, keep_file=wd / f"scene{k}.nc")
        if ref is None:
            ref = r
        row = dict(label=s["label"], scene=json.dumps(s["scene"], sort_keys=True),
                   n_points=s["n_points"], n_runs=s["n_runs"], users=" ".join(s["users"]),
                   wall_s=r["wall_s"], cpu_s=r["cpu_s"], bytes=r["bytes"],
                   cost_ratio=r["cpu_s"] / ref["cpu_s"],
                   bytes_ratio=r["bytes"] / ref["bytes"], d_area=_paired_change(ref, r, "area"),
                   d_se=_paired_change(ref, r, "se"), t_max=t_max, seed=seed)
        rows.append(row)
        log(f"scene {row['label']:>14}: {row['cpu_s']:.2f} s CPU ({row['cost_ratio']:.2f} of full), "
            f"{row['bytes'] / 1e6:.1f} MB, dA = {row['d_area']:.2g}, dSE = {row['d_se']:.2g}")
    return rows


def measure_model_reduction(config, sweep: str, n_seeds: int = 3, tissue_cache=None,
                            log=print) -> dict:
    """The reduction :data:`MODEL_CANDIDATES` ``[sweep]`` on the default-valued grid point of ``sweep``
    (``"figure/name"``), paired over the pipeline's first ``n_seeds`` replicate seeds of that
    point, each run to closure or its t_max (a seed whose run stops with an error is left out of
    both means and logged): mean closure
    times (min, censored runs count as t_max), the replicate SEM, |Delta t_c| / t_c, max
    |Delta A/A(0)|, and the wall-time ratio reduced / full."""
    from ..pipeline import grid

    cand = MODEL_CANDIDATES[sweep]
    name, claim, tol, at = cand["name"], cand["claim"], cand["tolerance"], cand["at"]
    fig, sw = sweep.split("/")
    g = grid.expand_grid(config, fig)
    g = g[g["sweep"] == sw]
    if g.empty:
        raise ValueError(f"{sweep}: no such sweep in the config")
    hit = g
    for k, v in at.items():
        hit = hit[np.isclose(hit[k].astype(float), float(v))] if k in hit else hit.iloc[:0]
    # reduced scales may thin the default value away: then the sweep's first point
    row = (hit if not hit.empty else g).iloc[0]
    # the full run is the unreduced model even where the config already uses the reduction
    params = {**json.loads(row["params"]), **json.loads(row["scene"]), **cand["full"]}
    t_cap = float(params.get("t_max", 360.0))
    pts = g[g["run_id"] == row["run_id"]].sort_values("replicate")
    seeds = [int(x) for x in pts["seed"]][:n_seeds]
    full, red = [], []
    _run({**params, "t_max": 1.0}, seeds[0], tissue_cache)   # JIT out of the timings
    for s in seeds:
        f, r = _run(params, s, tissue_cache), _run({**params, **cand["reduced"]}, s, tissue_cache)
        if "error" in f or "error" in r:
            log(f"{sweep} seed {s}: left out ({f.get('error') or r.get('error')})")
            continue
        full.append(f)
        red.append(r)
    if not full:
        raise RuntimeError(f"{sweep}: every seed stopped with an error")
    tc_f = np.array([r["closure_time"] if np.isfinite(r["closure_time"]) else t_cap for r in full])
    tc_r = np.array([r["closure_time"] if np.isfinite(r["closure_time"]) else t_cap for r in red])
    sem = float(np.std(tc_f, ddof=1) / math.sqrt(len(tc_f))) if len(tc_f) > 1 else math.nan
    out = dict(sweep=sweep, reduction=name, claim=claim, tolerance=tol,
               point=json.dumps({k: row[k] for k in str(row["dims"]).split(",") if k}),
               n_seeds=len(full), seeds=json.dumps(seeds), tc_full=float(tc_f.mean()),
               tc_reduced=float(tc_r.mean()),
               tc_sem=sem, n_censored_full=int(sum(not np.isfinite(r["closure_time"]) for r in full)),
               n_censored_reduced=int(sum(not np.isfinite(r["closure_time"]) for r in red)),
               d_tc_rel=float(abs(tc_r.mean() - tc_f.mean()) / tc_f.mean()),
               d_area=float(np.nanmax([_paired_change(f, r, "area") for f, r in zip(full, red)])),
               wall_full_s=float(sum(r["wall_s"] for r in full)),
               wall_reduced_s=float(sum(r["wall_s"] for r in red)),
               cpu_full_s=float(sum(r["cpu_s"] for r in full)),
               cpu_reduced_s=float(sum(r["cpu_s"] for r in red)))
    out["cost_ratio"] = out["cpu_reduced_s"] / out["cpu_full_s"]
    out.update(decide(config, out))
    log(f"{sweep} {name}: t_c {out['tc_full']:.1f} -> {out['tc_reduced']:.1f} min "
        f"(|d| {100 * out['d_tc_rel']:.1f} %, SEM {sem:.1f}), CPU x{out['cost_ratio']:.2f}: "
        f"{out['decision']}")
    return out


def decide(config, m: Mapping) -> dict:
    """Use a model reduction only inside its claim's tolerance and only if it saves time net of
    the runs it would stop sharing. Returns ``decision`` and ``why``."""
    from ..pipeline import grid

    fig, sw = m["sweep"].split("/")
    if m["claim"] == "C07":
        inside = m["d_tc_rel"] <= 0.10
        tol = "0.10 relative"
    else:
        inside = abs(m["tc_reduced"] - m["tc_full"]) <= (m["tc_sem"] if np.isfinite(m["tc_sem"]) else 0.0)
        tol = f"SEM {m['tc_sem']:.1f} min"
    censored = m["n_censored_full"] + m["n_censored_reduced"] > 0
    if censored:
        # a censored closure time is the cap in both runs, so it cannot show a change: judge
        # the wound-area curve instead, against the same relative tolerance
        inside = inside and m["d_area"] <= 0.10
        tol += f"; censored runs, so also max |dA/A0| = {m['d_area']:.3f} <= 0.10"
    # sharing is judged on the config without the reduction (where it is already applied, the
    # reduced points no longer share and would hide the cost of the runs they stopped sharing)
    base = _without_reduction(config, [m["sweep"], *MODEL_CANDIDATES[m["sweep"]]["companions"]])
    rt = grid.run_table(base)
    ids = set()
    for sweep in [m["sweep"], *MODEL_CANDIDATES[m["sweep"]]["companions"]]:
        f_, s_ = sweep.split("/")
        g = grid.expand_grid(base, f_)
        ids |= set(g[g["sweep"] == s_]["run_id"])
    sub = rt[rt["run_id"].isin(ids)]
    users = [len([u for u in us.split() if u not in (m["sweep"], *MODEL_CANDIDATES[m["sweep"]]["companions"])])
             for us in sub["users"]]
    shared = int(sum(u > 0 for u in users))
    reps = sub["n_replicates"].to_numpy()
    # runs after the reduction: every point gets a reduced run; shared points keep the full one
    before = float(reps.sum())
    after = float(reps.sum() * m["cost_ratio"] + sum(r for r, u in zip(reps, users) if u > 0))
    net = 1.0 - after / before
    use = bool(inside and net > 0.05)
    comp = MODEL_CANDIDATES[m["sweep"]]["companions"]
    why = (f"change {100 * m['d_tc_rel']:.1f} % ({'inside' if inside else 'outside'} {tol}); "
           f"{shared} of {len(sub)} points" + (f" (with {', '.join(comp)}, which the claim compares "
                                              "and must take the same model)" if comp else "")
           + f" shared with other sweeps; net saving {100 * net:.0f} %")
    return dict(decision="use" if use else "not used", why=why, net_saving=net,
                shared_points=shared, n_points=int(len(sub)))


def _without_reduction(config, sweeps):
    """A copy of ``config`` in which ``sweeps`` hold no ``substrate`` of their own."""
    import copy

    c = copy.deepcopy(config)
    for sweep in sweeps:
        f, s = sweep.split("/")
        sw = c["figures"][f]["sweeps"][s]
        (sw.get("held") or {}).pop("substrate", None)
    return c


def scene_figure(outputs: Sequence[Mapping], reductions: Sequence[Mapping]):
    """Bars of wall time and bytes per scene relative to the full scene (left) and the model
    reductions' closure-time change against wall-time ratio (right)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), layout="constrained")
    ax = axes[0]
    lab = [f"{r['label']}\n({r['n_runs']} runs)" if r["n_runs"] else r["label"] for r in outputs]
    x = np.arange(len(outputs))
    ax.bar(x - 0.2, [r["cost_ratio"] for r in outputs], 0.4, label="CPU time")
    ax.bar(x + 0.2, [r["bytes_ratio"] for r in outputs], 0.4, label="trajectory bytes")
    ax.set_xticks(x, lab, fontsize=7)
    ax.set_ylabel("relative to the full scene")
    ax.axhline(1, color="0.5", lw=0.6)
    same = all(r["d_area"] == 0 and (r["d_se"] == 0 or not np.isfinite(r["d_se"])) for r in outputs)
    ax.set_title("output scenes: dynamics " + ("identical (dA = dSE = 0)" if same else "CHANGED"),
                 fontsize=9)
    ax.legend(fontsize=7)
    ax = axes[1]
    for r in reductions:
        ax.scatter(r["cost_ratio"], 100 * r["d_tc_rel"], s=30)
        ax.annotate(f"{r['sweep']} ({r['reduction']}): {r['decision']}",
                    (r["cost_ratio"], 100 * r["d_tc_rel"]), fontsize=7, xytext=(4, 4),
                    textcoords="offset points")
    ax.axhline(10, color="0.5", lw=0.6, ls=":")
    ax.set_xlabel("CPU time, reduced / full")
    ax.set_ylabel(r"$|\Delta t_c| / t_c$ (%)")
    ax.set_title("model reductions (paired seeds)", fontsize=9)
    return fig


# ---------------------------------------------------------------------------- pipeline steps
def outputs_step(config, out, t_max: float | None = None, seed: int = 1, tissue_cache=None,
                 log=print) -> Path:
    """Rule ``scene_outputs``: :func:`measure_outputs` written as JSON (``t_max``: 60 min at the
    paper scale, 10 min at the reduced scales)."""
    if t_max is None:
        t_max = 60.0 if config.get("scale", "paper") == "paper" else 10.0
    rows = measure_outputs(config, seed=seed, t_max=t_max, tissue_cache=tissue_cache,
                           workdir=Path(out).parent / "scene_runs", log=log)
    return write_json(rows, out)


def reduction_step(config, sweep: str, out, tissue_cache=None, log=print) -> Path:
    """Rule ``scene_reduction``: :func:`measure_model_reduction` of one candidate as JSON (3
    seeds at the paper scale, 1 otherwise)."""
    n = 3 if config.get("scale", "paper") == "paper" else 1
    return write_json(measure_model_reduction(config, sweep, n, tissue_cache, log), out)


def report_step(outputs_json, reduction_jsons: Sequence, csv, png, pdf=None) -> None:
    """Rule ``scene_report``: one CSV (a row per output scene, then one per model reduction)
    and the figure."""
    import pandas as pd

    from ..io.atomic import atomic_write

    outs = json.loads(Path(outputs_json).read_text())
    reds = [json.loads(Path(p).read_text()) for p in reduction_jsons]
    df = pd.concat([pd.DataFrame(outs).assign(kind="output scene"),
                    pd.DataFrame(reds).assign(kind="model reduction")], ignore_index=True)
    atomic_write(csv, lambda tmp: df.to_csv(tmp, index=False))
    fig = scene_figure(outs, reds)
    for p in [q for q in (png, pdf) if q]:
        atomic_write(p, lambda tmp: fig.savefig(tmp, dpi=150))
    import matplotlib.pyplot as plt

    plt.close(fig)
