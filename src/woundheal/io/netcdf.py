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

__all__ = ["write_netcdf", "write_dataset", "write_tree", "netcdf_safe", "write_summary", "read_summary", "read_groups"]


def write_netcdf(obj, out, **kw) -> Path:
    """``obj.to_netcdf`` (a Dataset or a DataTree) to ``out``, atomically. A DataTree without
    keyword arguments is written by :func:`write_tree`, a Dataset with at most an ``encoding``
    by :func:`write_dataset` (the same file contents, in a fraction of the time)."""
    import xarray as xr

    if isinstance(obj, xr.DataTree) and not kw:
        return atomic_write(out, lambda tmp: write_tree(obj, tmp))
    if isinstance(obj, xr.Dataset) and set(kw) <= {"encoding"}:
        return atomic_write(out, lambda tmp: write_dataset(obj, tmp, kw.get("encoding")))
    return atomic_write(out, lambda tmp: obj.to_netcdf(tmp, **kw))


class _DeferredWrites:
    """xarray's ArrayWriter protocol (``add(source, target, region)``), keeping every array
    until all groups and variables are defined."""

    def __init__(self):
        self.pending = []

    def add(self, source, target, region=None):
        self.pending.append((source, target, region))

    def flush(self):
        for source, target, region in self.pending:
            target[region if region else ...] = source
        self.pending.clear()


def write_dataset(ds, path, encoding=None) -> None:
    """Write a Dataset to ``path`` (netCDF-4): the file ``ds.to_netcdf(path, engine="netcdf4",
    encoding=encoding)`` writes, read back identically (values, attributes, encodings), but with
    every variable defined before any data are written (see :func:`write_tree` for why): a
    trajectory of 40 variables takes about 20 ms against 40 ms, which a simulation job of 20
    runs pays 20 times. Falls back to ``ds.to_netcdf`` if this xarray's API is not the one
    expected (``Dataset.dump_to_store`` with ``writer`` and ``encoding``)."""
    try:
        _write_dataset_defined_first(ds, path, encoding or {})
    except (ImportError, AttributeError, TypeError):  # pragma: no cover - another xarray's API
        ds.to_netcdf(path, engine="netcdf4", encoding=encoding)


def _write_dataset_defined_first(ds, path, encoding) -> None:
    import netCDF4
    from xarray.backends import NetCDF4DataStore
    from xarray.backends.writers import _validate_attrs, _validate_dataset_names

    # to_netcdf's checks of names and attributes, with its error messages
    _validate_dataset_names(ds)
    _validate_attrs(ds, "netcdf4")
    if ds.encoding.get("unlimited_dims"):  # to_netcdf reads them from there: not handled here
        raise TypeError("unlimited dimensions")
    writes = _DeferredWrites()
    root = netCDF4.Dataset(path, mode="w", format="NETCDF4")
    try:
        ds.dump_to_store(NetCDF4DataStore(root, mode="a"), writer=writes, encoding=encoding)
        writes.flush()
    finally:
        root.close()


def write_tree(tree, path) -> None:
    """Write a DataTree to ``path`` (netCDF-4, a group per node): the file
    ``tree.to_netcdf(path)`` writes, read back identically, but every group and variable is
    defined before any data are written.

    Why: xarray writes each variable's data as soon as it is defined, and netCDF-C then leaves
    define mode and flushes the file's metadata, all groups' of it. The cost per variable grows
    with everything written before it: a figure summary of 10 sweeps (1,700 variables) took
    15.8 s, against 1.4 s defined first. Falls back to ``tree.to_netcdf`` if this xarray's
    store API is not the one expected (``Dataset.dump_to_store`` with ``writer``,
    ``NetCDF4DataStore(root, group=...)``)."""
    try:
        _write_tree_defined_first(tree, path)
    except (ImportError, AttributeError, TypeError):  # pragma: no cover - another xarray's API
        tree.to_netcdf(path)  # mode "w": whatever the fast path left is overwritten


def _write_tree_defined_first(tree, path) -> None:
    import netCDF4
    from xarray.backends import NetCDF4DataStore

    writes = _DeferredWrites()
    root = netCDF4.Dataset(path, mode="w", format="NETCDF4")
    try:
        for node in tree.subtree:
            at_root = node is tree
            store = NetCDF4DataStore(root, group=None if at_root else node.path, mode="a")
            node.to_dataset(inherit=at_root).dump_to_store(store, writer=writes)
        writes.flush()
    finally:
        root.close()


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
    return read_groups(path)


def read_groups(path) -> dict:
    """``{group name: Dataset}`` of the root's child groups of a netCDF-4 file, in memory: what
    ``{name: node.to_dataset().load() for name, node in xr.open_datatree(path).children.items()}``
    returns (decoded by xarray's own CF decoder), without xarray's lazy per-variable file
    access. Why: a batch of 16 point summaries (2,700 variables) took about 1.7 s through
    open_datatree and its loads, against 0.2 s read here. The encodings that xarray's reader
    records (source file, chunking) are left empty. A file whose root holds variables is read by
    ``open_datatree`` (its children inherit the root's coordinates)."""
    import netCDF4
    import xarray as xr
    from xarray import conventions
    from xarray.coding.strings import create_vlen_dtype

    vlen_str = create_vlen_dtype(str)  # how xarray's reader marks variable-length strings

    try:
        nc = netCDF4.Dataset(path, mode="r")
    except OSError as e:
        raise OSError(f"{path}: cannot read as netCDF-4 ({e})") from None
    if nc.variables:  # children would inherit the root's coordinates: xarray's reader does that
        nc.close()
        with xr.open_datatree(path) as tree:
            return {name: node.to_dataset().load() for name, node in tree.children.items()}
    out = {}
    with nc:
        nc.set_auto_maskandscale(False)  # raw values: xarray's decoder masks and scales
        nc.set_auto_chartostring(False)
        for name, g in nc.groups.items():
            # encoding["dtype"] as xarray's reader sets it: its decoder turns vlen str to "<U"
            raw = {vn: xr.Variable(v.dimensions, _values(v, vlen_str), _var_attrs(v), {"dtype": v.dtype})
                   for vn, v in g.variables.items()}
            attrs = {k: g.getncattr(k) for k in g.ncattrs()}
            variables, attrs, coord_names = conventions.decode_cf_variables(raw, attrs)
            coords = {k: v for k, v in variables.items() if k in coord_names or v.dims == (k,)}
            data = {k: v for k, v in variables.items() if k not in coords}
            out[name] = xr.Dataset(data, coords=coords, attrs=attrs)
    return out


def _var_attrs(var) -> dict:
    import numpy as np

    attrs = {k: var.getncattr(k) for k in var.ncattrs()}
    if var.dtype != str and var.dtype.kind == "S" and "_FillValue" in attrs:  # as xarray's reader
        attrs["_FillValue"] = np.bytes_(attrs["_FillValue"])
    return attrs


def _values(var, vlen_str):
    import numpy as np

    if var.dtype is str:
        return np.asarray(var[...], dtype=vlen_str)
    return np.asarray(var[...])
