"""``python -m woundheal.pipeline count|table``: the size of the pipeline at a scale (points and
runs per figure), or its run table as TSV."""
from __future__ import annotations

from .configuration import load_config
from .grid import ConfigError, expand_grid, figure_names, run_table


def main(argv=None) -> int:
    """``python -m woundheal.pipeline count|table [--scale S] [--config FILE]``."""
    import argparse

    ap = argparse.ArgumentParser(prog="python -m woundheal.pipeline", description=main.__doc__)
    ap.add_argument("what", choices=["count", "table"])
    ap.add_argument("--config", default=None)
    ap.add_argument("--scale", default=None)
    a = ap.parse_args(argv)
    try:
        cfg = load_config(a.config, {"scale": a.scale} if a.scale else None)
    except ConfigError as e:
        ap.exit(2, f"{ap.prog}: error: {e}\n")
    tab = run_table(cfg)
    if a.what == "table":
        print(tab.to_csv(sep="\t", index=False), end="")
        return 0
    print(f"scale {cfg.get('scale', 'paper')}: {len(tab)} parameter points, "
          f"{int(tab['n_replicates'].sum())} runs")
    for fig in figure_names(cfg):
        t = expand_grid(cfg, fig)
        print(f"  {fig:5s} {t['run_id'].nunique():4d} points {len(t.drop_duplicates(['run_id', 'replicate'])):5d} runs")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
