"""The fast netCDF writers and group reader (`woundheal.io.netcdf.write_dataset`, `write_tree`,
`read_groups`) against xarray's own `to_netcdf`, `open_dataset` and `open_datatree`: the same
datasets back, to the variable order, index order, dtypes, attributes and on-disk encodings."""
import numpy as np
import pytest
import xarray as xr

from woundheal.io.netcdf import netcdf_safe, read_groups, read_summary, write_netcdf, write_summary


def _sweep(seed: int, n_t: int = 7) -> xr.Dataset:
    rng = np.random.default_rng(seed)
    k_p = np.array([0.0, 4.0, 1000.0])
    closure = rng.normal(40.0, 5.0, (3, 4))
    closure[1, 2] = np.nan  # an open wound
    ds = xr.Dataset(
        {
            "closure_time": (("k_p", "replicate"), closure, {"units": "min"}),
            "n_t1": (("k_p", "replicate"), rng.integers(0, 50, (3, 4))),
            "closed": (("k_p", "replicate"), np.isfinite(closure)),
            "area": (("k_p", "replicate", "t"), rng.random((3, 4, n_t)), {"units": "um^2"}),
            "run_id": (("k_p",), np.array(["a1b2c3d4e5f", "0f9e8d7c6b5", "x"], dtype=object)),
            "label": (("k_p",), np.array(["crawl", "mixed", "purse"])),
            "dt_used": ((), 0.05),
            "n_cells": ((), np.int64(150)),
        },
        coords={"k_p": k_p, "replicate": np.arange(4), "t": np.arange(n_t) * 0.6,
                "note": ("k_p", np.array(["p", "q", "r"], dtype=object))},
        attrs={"figure": "fig1", "sweep": "G", "dims": "k_p", "n_rep": 4, "dt": 0.05,
               "edges": [1.0, 2.5], "flag": True, "empty": None},
    )
    return netcdf_safe(ds)


def _summary() -> dict:
    return {"G": _sweep(1), "H": _sweep(2, n_t=3), "I": _sweep(3).drop_dims("t")}


def _xarray_read(path) -> dict:
    with xr.open_datatree(path) as tree:
        return {name: node.to_dataset().load() for name, node in tree.children.items()}


def _same(a: dict, b: dict) -> None:
    assert list(a) == list(b)
    for name in a:
        x, y = a[name], b[name]
        xr.testing.assert_identical(x, y)
        assert list(x.variables) == list(y.variables), name
        assert list(x.data_vars) == list(y.data_vars), name
        assert list(x.xindexes) == list(y.xindexes), name
        assert {k: v.dtype for k, v in x.variables.items()} == {k: v.dtype for k, v in y.variables.items()}
        assert {k: type(v) for k, v in x.attrs.items()} == {k: type(v) for k, v in y.attrs.items()}


def test_write_tree_writes_what_xarray_writes(tmp_path, monkeypatch):
    summary = _summary()
    tree = xr.DataTree.from_dict(summary)
    tree.to_netcdf(tmp_path / "xarray.nc")

    def not_used(*a, **k):
        raise AssertionError("write_netcdf fell back to DataTree.to_netcdf")

    monkeypatch.setattr(xr.DataTree, "to_netcdf", not_used)
    write_summary(summary, tmp_path / "ours.nc")
    _same(_xarray_read(tmp_path / "xarray.nc"), _xarray_read(tmp_path / "ours.nc"))

    import netCDF4

    with netCDF4.Dataset(tmp_path / "xarray.nc") as a, netCDF4.Dataset(tmp_path / "ours.nc") as b:
        assert list(a.groups) == list(b.groups)
        for g in a.groups:
            ga, gb = a.groups[g], b.groups[g]
            assert list(ga.dimensions) == list(gb.dimensions)
            assert [(v.name, v.dimensions, v.dtype, v.ncattrs()) for v in ga.variables.values()] == \
                   [(v.name, v.dimensions, v.dtype, v.ncattrs()) for v in gb.variables.values()]
            assert ga.ncattrs() == gb.ncattrs()


def test_read_groups_reads_what_open_datatree_reads(tmp_path):
    write_summary(_summary(), tmp_path / "s.nc")
    _same(_xarray_read(tmp_path / "s.nc"), read_groups(tmp_path / "s.nc"))
    _same(read_summary(tmp_path / "s.nc"), read_groups(tmp_path / "s.nc"))
    back = read_groups(tmp_path / "s.nc")["G"]
    assert back["closed"].dtype == bool and np.isnan(back["closure_time"].values[1, 2])
    assert back["run_id"].values.tolist() == ["a1b2c3d4e5f", "0f9e8d7c6b5", "x"]


def test_read_groups_of_a_tree_with_root_coordinates_inherits_them(tmp_path):
    tree = xr.DataTree.from_dict({"/": xr.Dataset(coords={"replicate": np.arange(4)}),
                                  "/G": _sweep(1).drop_vars("replicate")})
    write_netcdf(tree, tmp_path / "r.nc")
    back = read_groups(tmp_path / "r.nc")
    _same(_xarray_read(tmp_path / "r.nc"), back)
    assert back["G"]["replicate"].values.tolist() == [0, 1, 2, 3]


def test_read_groups_of_a_flat_file_is_empty(tmp_path):
    _sweep(1).to_netcdf(tmp_path / "flat.nc")
    assert read_groups(tmp_path / "flat.nc") == {}


@pytest.mark.parametrize("content", [b"", b"not a netCDF file\n" * 10])
def test_read_groups_names_an_unreadable_file(tmp_path, content):
    bad = tmp_path / "broken.nc"
    bad.write_bytes(content)
    with pytest.raises(OSError, match="broken.nc"):
        read_groups(bad)


def test_read_groups_names_a_missing_file(tmp_path):
    with pytest.raises(OSError, match="missing.nc"):
        read_groups(tmp_path / "missing.nc")


def _structure(path) -> list:
    """Every variable's name, dimensions, dtype, attributes, filters and chunking in file order."""
    import netCDF4

    with netCDF4.Dataset(path) as nc:
        return [[(d, len(v), v.isunlimited()) for d, v in nc.dimensions.items()],
                [(v.name, v.dimensions, v.dtype, {a: repr(v.getncattr(a)) for a in v.ncattrs()},
                  v.filters(), v.chunking()) for v in nc.variables.values()],
                {a: repr(nc.getncattr(a)) for a in nc.ncattrs()}]


def test_write_dataset_writes_what_xarray_writes(tmp_path, monkeypatch):
    ds = _sweep(1)
    enc = {"area": {"zlib": True, "complevel": 4}, "n_t1": {"zlib": True, "complevel": 4}}
    ds.to_netcdf(tmp_path / "xarray.nc", engine="netcdf4", encoding=enc)

    def not_used(*a, **k):
        raise AssertionError("write_netcdf fell back to Dataset.to_netcdf")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", not_used)
    write_netcdf(ds, tmp_path / "ours.nc", encoding=enc)
    with xr.open_dataset(tmp_path / "xarray.nc") as a, xr.open_dataset(tmp_path / "ours.nc") as b:
        _same({"": a.load()}, {"": b.load()})
        for k in a.variables:
            drop = ("source",)
            assert repr({e: v for e, v in a[k].encoding.items() if e not in drop}) == \
                   repr({e: v for e, v in b[k].encoding.items() if e not in drop}), k
    assert _structure(tmp_path / "xarray.nc") == _structure(tmp_path / "ours.nc")


def test_trajectory_write_is_xarray_s_file(tmp_path):
    """A real trajectory (every output switched on) through trajectory.write and through
    to_netcdf with the same encodings: the same file contents."""
    from woundheal.model.params import Params
    from woundheal.model.simulation import simulate
    from woundheal.model.trajectory import COMPRESSION, write

    ds = simulate(Params(N=30, t_max=0.5, output_geometry=True, output_substrate=True), seed=3)
    write(ds, tmp_path / "ours.nc", "integers")
    enc = {k: {"zlib": True, "complevel": 4} for k, v in ds.data_vars.items()
           if v.ndim >= 2 and v.dtype.kind in COMPRESSION["integers"]}
    assert enc  # the test covers compressed variables
    ds.to_netcdf(tmp_path / "xarray.nc", engine="netcdf4", encoding=enc)
    with xr.open_dataset(tmp_path / "xarray.nc") as a, xr.open_dataset(tmp_path / "ours.nc") as b:
        xr.testing.assert_identical(a.load(), b.load())
    assert _structure(tmp_path / "xarray.nc") == _structure(tmp_path / "ours.nc")


def test_write_dataset_rejects_what_xarray_rejects(tmp_path):
    ds = _sweep(1)
    ds.attrs["nested"] = {"a": 1}
    with pytest.raises(TypeError, match="nested"):
        write_netcdf(ds, tmp_path / "bad.nc")
    assert not list(tmp_path.iterdir())  # nothing half-written
