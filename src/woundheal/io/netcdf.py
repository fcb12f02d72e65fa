"""netCDF files written atomically, and the figure-summary file.

A figure summary (``results/<figure>/summary.nc``, docs/pipeline.md) is ``{sweep: Dataset}``
stored as one netCDF file with a group per sweep; :func:`write_summary` writes it and
:func:`read_summary` reads it back. The pipeline computes the summaries
(:mod:`woundheal.pipeline.summaries`); the figures, the claims and the studies read them.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Mapping

from .atomic import atomic_write

__all__ = ["write_netcdf", "netcdf_safe", "write_summary", "read_summary"]


def write_netcdf(obj, out, **kw) -> Path:
    """``obj.to_netcdf`` (a Dataset or a DataTree) to ``out``, atomically."""
    return atomic_write(out, lambda tmp: obj.to_netcdf(tmp, **kw))


def netcdf_safe(ds):
    """``ds`` with netCDF-safe attributes (booleans as 0/1, nested values as JSON, None as ""),
    and no inherited on-disk encodings (an int encoding of a variable that gained NaNs by
    alignment would corrupt it); modified in place and returned."""
    for v in ds.variables.values():
        v.encoding = {}
    for v in list(ds.variables.values()) + [ds]:
        for k, a in list(v.attrs.items()):
            if isinstance(a, bool):
                v.attrs[k] = int(a)
            elif isinstance(a, (dict, list, tuple)) and not all(isinstance(x, (int, float)) for x in a):
                v.attrs[k] = json.dumps(a)
            elif a is None:
                v.attrs[k] = ""
    return ds


def write_summary(summary: Mapping[str, Any], out) -> Path:
    """Write ``{sweep: Dataset}`` as one netCDF file with a group per sweep (atomically)."""
    import xarray as xr

    tree = xr.DataTree.from_dict({f"/{k}": v for k, v in summary.items()})
    tree.attrs["sweeps"] = ",".join(summary)
    return write_netcdf(tree, out)


def read_summary(path) -> dict:
    """``{sweep: Dataset}`` from a figure summary written by :func:`write_summary`."""
    import xarray as xr

    with xr.open_datatree(path) as tree:
        return {name: node.to_dataset().load() for name, node in tree.children.items()}
