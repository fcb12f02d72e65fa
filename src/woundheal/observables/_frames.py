"""One trajectory's arrays, extracted once and shared by the observable families.

:func:`frames` turns a trajectory (path or ``xarray.Dataset`` in the layout of
``docs/trajectory-format.md``) into a :class:`Frames` object of numpy arrays with lazily
computed, cached derived quantities (cell centroids, wound loops, wound-edge and outer-boundary
cells). It is cached per Dataset object, so the family functions can each be called on the
Dataset without repeating the extraction.

Times: the file stores minutes; ``Frames.time`` is in min and ``Frames.t_hr`` in hr.
"""
from __future__ import annotations

import json
import os
import weakref
from functools import cached_property

import numpy as np
import xarray as xr

from ..model.substrate import Lattice
from . import _kernels as K

BULK, CRAWL, PS = 0, 1, 2

_CACHE: dict[int, tuple] = {}


def open_trajectory(traj) -> xr.Dataset:
    """A trajectory as a loaded Dataset (accepts a Dataset, a :class:`Frames` or a path)."""
    if isinstance(traj, Frames):
        return traj.ds
    if isinstance(traj, xr.Dataset):
        return traj
    if isinstance(traj, (str, os.PathLike)):
        with xr.open_dataset(traj) as ds:
            return ds.load()
    raise TypeError(f"expected a trajectory path or xarray.Dataset, got {type(traj).__name__}")


def frames(traj) -> "Frames":
    """The (cached) :class:`Frames` of a trajectory."""
    if isinstance(traj, Frames):
        return traj
    ds = open_trajectory(traj)
    hit = _CACHE.get(id(ds))
    if hit is not None and hit[0]() is ds:
        return hit[1]
    f = Frames(ds)
    key = id(ds)
    # bind the dict itself: at interpreter exit the module global may already be None
    _CACHE[key] = (weakref.ref(ds, lambda _r, k=key, c=_CACHE: c.pop(k, None)), f)
    return f


def first_crossing(time, area, fraction):
    """First recorded time (same units as ``time``) with area <= fraction * area[0]; NaN if
    never."""
    area = np.asarray(area, dtype=float)
    if area.size == 0 or not np.isfinite(area[0]):
        return np.nan
    hit = np.nonzero(area <= fraction * area[0])[0]
    return float(time[hit[0]]) if hit.size else np.nan


class Frames:
    """Numpy view of one trajectory (see module docstring)."""

    def __init__(self, ds: xr.Dataset):
        self.ds = ds
        self.time = np.asarray(ds["time"].values, dtype=float)  # min
        self.t_hr = self.time / 60.0
        self.n_frames = self.time.size
        try:
            self.params = json.loads(ds.attrs.get("params", "{}"))
        except (TypeError, ValueError):
            self.params = {}
        for k, v in ds.attrs.items():  # param_<name> attributes complete a missing JSON
            if k.startswith("param_") and k[6:] not in self.params:
                self.params[k[6:]] = v
        self.seed = ds.attrs.get("seed", -1)
        self.has_geometry = "vertex_x" in ds and "cell_vertices" in ds
        self.has_substrate = "node_ux" in ds and "substrate_time" in ds.dims
        self.area = np.asarray(ds["wound_area"].values, dtype=float) if "wound_area" in ds else None

    # ------------------------------------------------------------------ parameters
    def param(self, name, default=None):
        from ..model.params import Params

        if name in self.params:
            return self.params[name]
        return getattr(Params(), name, default)

    @property
    def dt_hr(self) -> float:
        return float(self.param("dt")) / 3600.0

    @cached_property
    def closure(self) -> dict:
        """Closure times (min) from the recorded A(t) (spec A04): ``tc``, ``tc5``, ``censored``,
        ``t_end`` (last recorded time) and ``window`` (t_c, or t_end for censored runs)."""
        frac = float(self.param("closure_fraction", 0.01))
        tc = first_crossing(self.time, self.area, frac)
        tc5 = first_crossing(self.time, self.area, 0.05)
        t_end = float(self.time[-1]) if self.n_frames else np.nan
        censored = not np.isfinite(tc)
        return dict(tc=tc, tc5=tc5, censored=censored, t_end=t_end,
                    window=t_end if censored else tc, fraction=frac)

    @property
    def circular(self) -> bool:
        return str(self.param("shape", "circle")) == "circle"

    def centre(self, kind: str = "current"):
        """Wound centre per frame (T,), (T,) in um: ``current`` c_w(t); ``initial`` c_w(0);
        ``auto`` c_w(0) for circular wounds, c_w(t) otherwise (spec 3.14, kymographs)."""
        cx = np.asarray(self.ds["wound_centroid_x"].values, dtype=float)
        cy = np.asarray(self.ds["wound_centroid_y"].values, dtype=float)
        if kind == "auto":
            kind = "initial" if self.circular else "current"
        if kind == "initial":
            return np.full_like(cx, cx[0]), np.full_like(cy, cy[0])
        if kind == "current":
            return cx, cy
        raise ValueError(f"centre must be auto, initial or current, got {kind!r}")

    # ------------------------------------------------------------------ geometry arrays
    def require_geometry(self):
        if not self.has_geometry:
            raise ValueError("trajectory has no per-frame geometry (output_geometry was false)")

    @cached_property
    def vx(self):
        self.require_geometry()
        return np.asarray(self.ds["vertex_x"].values, dtype=np.float64)

    @cached_property
    def vy(self):
        return np.asarray(self.ds["vertex_y"].values, dtype=np.float64)

    @cached_property
    def vid(self):
        return np.asarray(self.ds["vertex_id"].values, dtype=np.int64)

    @cached_property
    def cv(self):
        self.require_geometry()
        return np.ascontiguousarray(self.ds["cell_vertices"].values, dtype=np.int64)

    @cached_property
    def mode(self):
        return np.asarray(self.ds["cell_mode"].values, dtype=np.int64)

    @property
    def n_cells(self) -> int:
        return int(self.ds.sizes.get("cell", 0))

    @cached_property
    def cells(self):
        """(A, P, cx, cy), each (T, C): area um^2, perimeter um, area centroid um."""
        return K.cell_props(self.cv, self.vx, self.vy)

    @cached_property
    def wound_loops(self):
        """Per frame, (slots, start): concatenated vertex slots of the wound loops in file order
        and CSR offsets of the loops."""
        wlv = np.asarray(self.ds["wound_loop_vertex"].values, dtype=np.int64)
        wli = np.asarray(self.ds["wound_loop_id"].values, dtype=np.int64)
        out = []
        for t in range(self.n_frames):
            ok = (wlv[t] >= 0) & (wli[t] >= 0)
            slots = wlv[t][ok]
            ids = wli[t][ok]
            if slots.size == 0:
                out.append((slots, np.zeros(1, np.int64)))
                continue
            brk = np.nonzero(np.diff(ids) != 0)[0] + 1
            start = np.concatenate([[0], brk, [slots.size]]).astype(np.int64)
            out.append((slots, start))
        return out

    def loop_xy(self, t):
        """Wound loop coordinates of frame t: (x, y, start)."""
        slots, start = self.wound_loops[t]
        return self.vx[t, slots], self.vy[t, slots], start

    @cached_property
    def _edges(self):
        """Per frame: owner cell of each wound-loop entry's outgoing edge (-1 if no cell has
        that directed edge), and (T, C) masks of wound-edge and outer-boundary cells."""
        T = self.n_frames
        C = self.cv.shape[1]
        V = self.vx.shape[1]
        owners = []
        wound = np.zeros((T, C), bool)
        outer = np.zeros((T, C), bool)
        n_rev = n_none = 0
        for t in range(T):
            slots, start = self.wound_loops[t]
            own, w, o, r, z = K.edge_tables(self.cv[t], V, slots, start)
            owners.append(own)
            wound[t] = w
            outer[t] = o
            n_rev += r
            n_none += z
        self.edge_issues = dict(reversed_wound_edges=int(n_rev), unowned_wound_edges=int(n_none))
        return owners, wound, outer

    @property
    def wound_owner(self):
        return self._edges[0]

    @property
    def wound_cells(self):
        """(T, C) bool: cells with at least one wound edge (geometric leading-edge cells)."""
        return self._edges[1]

    @property
    def outer_cells(self):
        """(T, C) bool: cells with an edge on the tissue's outer boundary."""
        return self._edges[2]

    @property
    def centroid_velocity(self):
        """Cell-centroid velocities (um/hr), central difference over +-1 frame (spec 3.14);
        NaN on the first and last frame: (vx, vy), each (T, C)."""
        return self.velocity(1)

    def velocity(self, delta: int = 1):
        """Cell-centroid velocities (um/hr) by central differences over +-``delta`` frames (NaN
        within ``delta`` frames of either end), cached per delta."""
        cache = self.__dict__.setdefault("_velocity", {})
        if delta in cache:
            return cache[delta]
        d = int(delta)
        if d < 1:
            raise ValueError(f"delta must be a positive number of frames, got {delta}")
        _, _, cx, cy = self.cells
        vx = np.full_like(cx, np.nan)
        vy = np.full_like(cy, np.nan)
        if self.n_frames > 2 * d:
            dt = (self.t_hr[2 * d:] - self.t_hr[:-2 * d])[:, None]
            vx[d:-d] = (cx[2 * d:] - cx[:-2 * d]) / dt
            vy[d:-d] = (cy[2 * d:] - cy[:-2 * d]) / dt
        cache[delta] = (vx, vy)
        return vx, vy

    @cached_property
    def centroid_wound_distance(self):
        """(T, C) signed distance (um) from each cell centroid to the wound boundary."""
        _, _, cx, cy = self.cells
        d = np.full_like(cx, np.nan)
        for t in range(self.n_frames):
            lx, ly, start = self.loop_xy(t)
            if lx.size < 2:
                continue
            ok = np.isfinite(cx[t])
            d[t, ok] = K.distance_to_loops(cx[t, ok], cy[t, ok], lx, ly, start)
        return d

    @cached_property
    def max_vertex_id(self) -> int:
        return int(self.vid.max())

    def slot_of_id(self, t):
        """Array mapping persistent vertex id -> slot in frame t (-1 if absent)."""
        ids = self.vid[t]
        ok = ids >= 0
        m = np.full(self.max_vertex_id + 2, -1, np.int64)
        m[ids[ok]] = np.nonzero(ok)[0]
        return m

    # ------------------------------------------------------------------ substrate
    @cached_property
    def lattice(self) -> Lattice:
        a = self.ds.attrs
        return Lattice(float(a["lattice_x_min"]), float(a["lattice_y_min"]),
                       float(a["lattice_spacing"]), int(a["lattice_nx"]), int(a["lattice_ny"]))

    @cached_property
    def substrate_frames(self) -> np.ndarray:
        """Index into ``time`` of every stored substrate frame."""
        if not self.has_substrate:
            return np.zeros(0, np.int64)
        st = np.asarray(self.ds["substrate_time"].values, dtype=float)
        idx = np.searchsorted(self.time, st - 1e-9 * max(1.0, abs(self.time[-1])))
        idx = np.clip(idx, 0, self.n_frames - 1)
        bad = ~np.isclose(self.time[idx], st, rtol=1e-9, atol=1e-9)
        if bad.any():
            raise ValueError("substrate_time is not a subset of time (trajectory contract)")
        return idx.astype(np.int64)

    def displacement(self, s):
        """Node displacements (ux, uy) in um of substrate frame ``s`` (float64)."""
        return (np.asarray(self.ds["node_ux"].values[s], dtype=np.float64),
                np.asarray(self.ds["node_uy"].values[s], dtype=np.float64))

    def substrate_constants(self):
        """(E_s kPa, nu, h_s um)."""
        return float(self.param("E_s")), float(self.param("nu")), float(self.param("h_s"))


#: units of the coordinates the observables use, attached where a coordinate has none
COORD_UNITS = dict(time="min", substrate_time="min", r="um", x="um", y="um", theta="rad",
                   psi="deg", t_over_tc="1", window="index", node="index", cell="index")


def da(values, dims, coords=None, units="1", long_name="", **attrs) -> xr.DataArray:
    """A DataArray with ``units`` and ``long_name`` attributes (and units on its known
    coordinates, ``COORD_UNITS``)."""
    out = xr.DataArray(values, dims=dims, coords=coords, attrs=dict(units=units, long_name=long_name, **attrs))
    for name in out.coords:
        if name in COORD_UNITS and "units" not in out[name].attrs:
            out[name].attrs["units"] = COORD_UNITS[name]
    return out


def time_window(time, lo, hi):
    """Boolean mask of ``time`` in [lo, hi] with a small tolerance."""
    eps = 1e-9 * max(1.0, float(np.nanmax(np.abs(time))) if np.size(time) else 1.0)
    return (time >= lo - eps) & (time <= hi + eps)


def nanmean(a):
    a = np.asarray(a, dtype=float)
    a = a[np.isfinite(a)]
    return float(a.mean()) if a.size else np.nan


def trapezoid_mean(t, y):
    """Time average of y(t) by the trapezoid rule over the finite samples; NaN if < 2."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    ok = np.isfinite(t) & np.isfinite(y)
    t, y = t[ok], y[ok]
    if t.size == 0:
        return np.nan
    if t.size == 1 or t[-1] == t[0]:
        return float(y.mean())
    return float(np.trapezoid(y, t) / (t[-1] - t[0]))


__all__ = ["Frames", "frames", "open_trajectory", "first_crossing", "da", "time_window",
           "nanmean", "trapezoid_mean", "BULK", "CRAWL", "PS"]
