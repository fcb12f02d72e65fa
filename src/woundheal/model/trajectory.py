"""Trajectory recording and netCDF I/O (layout: ``docs/trajectory-format.md``).

The :class:`Recorder` copies what a frame needs out of the simulation state; ``to_dataset``
pads the ragged per-frame geometry into arrays; ``write`` saves to a temporary name and renames,
so a file with the final name is always complete.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from numba import njit

from .adhesion import bond_energy
from ..io.netcdf import write_netcdf
from .energy import purse_string_energy, tissue_energy
from .geometry import cell_geometry
from .motility import PS, purse_string_edges
from .reduce import np_sum
from .substrate import lattice_spring_energy, spring_energy

__all__ = ["Recorder", "write", "read"]

T1_KIND_NAMES = "0 internal, 1 wound removal, 2 wound insertion, 3 outer boundary"


def _strain_energy_fn():
    try:
        from .traction import strain_energy
    except ImportError:  # pragma: no cover - traction module not built yet
        return None
    return strain_energy


@njit(cache=True)
def _frame_scalars(loop_v, loop_id, loop_kind, x, y, wlen, mode, cell_n, bound, alive, n, A, P):
    """A frame's scalar series in one pass, bit for bit the numpy expressions they replace (sums
    by :func:`woundheal.model.reduce.np_sum`): the wound loops' total area (um^2; minus half
    the shoelace sum, loops in index order), perimeter (um) and area centroid (um; NaN for
    zero area), their count, the purse-string share of the wound length, the wound and
    purse-string cell counts, the bound fraction of the live vertices, and the mean and SD of
    the shape index P / sqrt(A) over cells with a loop. Also the wound loops' vertices and
    their new loop numbers (0, 1, ...), for the geometry output."""
    ne = loop_v.shape[0]
    wv = np.empty(ne, np.int64)
    wid = np.empty(ne, np.int64)
    buf = np.empty(max(ne, cell_n.shape[0]))
    buf2 = np.empty(ne)
    buf3 = np.empty(ne)
    area = 0.0
    per = 0.0
    cxw = 0.0
    cyw = 0.0
    a_sum = 0.0
    nw = 0
    n_loops = 0
    for L in range(loop_kind.shape[0]):
        if loop_kind[L] != 1:
            continue
        m0 = nw
        for q in range(ne):
            if loop_id[q] == L:
                wv[nw] = loop_v[q]
                wid[nw] = n_loops
                nw += 1
        m = nw - m0
        for k in range(m):
            u = wv[m0 + k]
            v = wv[m0 + (k + 1) % m]
            buf[k] = math.hypot(x[v] - x[u], y[v] - y[u])
            buf2[k] = x[u] * y[v] - x[v] * y[u]
        per += np_sum(buf, 0, m)
        a2 = np_sum(buf2, 0, m)
        area -= 0.5 * a2
        if a2 != 0:
            for k in range(m):
                u = wv[m0 + k]
                v = wv[m0 + (k + 1) % m]
                buf[k] = (x[u] + x[v]) * buf2[k]
                buf3[k] = (y[u] + y[v]) * buf2[k]
            cxw += np_sum(buf, 0, m) / 3.0
            cyw += np_sum(buf3, 0, m) / 3.0
            a_sum += a2
        n_loops += 1
    if a_sum != 0:
        cxw /= a_sum
        cyw /= a_sum
    else:
        cxw = np.nan
        cyw = np.nan
    nc = cell_n.shape[0]
    tot_w = np_sum(wlen, 0, nc)
    k = 0
    n_wc = 0
    n_psc = 0
    for i in range(nc):
        if mode[i] == PS:
            buf[k] = wlen[i]
            k += 1
        if wlen[i] > 0:
            n_wc += 1
            if mode[i] == PS:
                n_psc += 1
    ps_frac = np_sum(buf, 0, k) / tot_w if tot_w > 0 else 0.0
    n_alive = 0
    n_bound = 0
    for v in range(n):
        if alive[v]:
            n_alive += 1
            n_bound += bound[v]
    bound_frac = n_bound / n_alive if n_alive > 0 else 0.0
    m = 0
    for i in range(nc):
        if cell_n[i] > 0:
            a = A[i]
            if not (a >= 1e-12 or a != a):  # np.maximum(A, 1e-12): NaN stays NaN
                a = 1e-12
            buf[m] = P[i] / math.sqrt(a)
            m += 1
    q_mean = np.nan
    q_sd = np.nan
    if m > 0:
        q_mean = np_sum(buf, 0, m) / m
        for i in range(m):
            d = buf[i] - q_mean
            buf[i] = d * d
        q_sd = math.sqrt(np_sum(buf, 0, m) / m)
    return (area, per, cxw, cyw, n_loops, ps_frac, n_wc, n_psc, bound_frac, q_mean, q_sd,
            wv[:nw], wid[:nw])


@njit(cache=True)
def _frame_geometry(vid, x, y, bound, node, bond_fx, bond_fy, alive, n, cells, cell_n, wv):
    """A frame's geometry output in one pass: the live vertices' ids, positions (um), bonds
    and bond forces (nN; 0 where unbound), in slot order; the cell loops (int32, width the
    longest loop, -1 padding) and the wound-loop vertices ``wv`` (int32) renumbered to those
    live vertices."""
    remap = np.full(x.shape[0], -1, np.int64)
    m = 0
    for v in range(n):
        if alive[v]:
            remap[v] = m
            m += 1
    o_vid = np.empty(m, vid.dtype)
    o_x = np.empty(m)
    o_y = np.empty(m)
    o_b = np.empty(m, bound.dtype)
    o_n = np.empty(m, node.dtype)
    o_fx = np.empty(m)
    o_fy = np.empty(m)
    for v in range(n):
        k = remap[v]
        if k < 0:
            continue
        o_vid[k] = vid[v]
        o_x[k] = x[v]
        o_y[k] = y[v]
        o_b[k] = bound[v]
        o_n[k] = node[v]
        o_fx[k] = bond_fx[v] if bound[v] == 1 else 0.0
        o_fy[k] = bond_fy[v] if bound[v] == 1 else 0.0
    nc = cell_n.shape[0]
    w = 0
    for i in range(nc):
        w = max(w, cell_n[i])
    cl = np.empty((nc, w), np.int32)
    for i in range(nc):
        for j in range(w):
            c = cells[i, j]
            cl[i, j] = remap[c] if c >= 0 else -1
    o_wv = np.empty(wv.shape[0], np.int32)
    for k in range(wv.shape[0]):
        o_wv[k] = remap[wv[k]]
    return o_vid, o_x, o_y, o_b, o_n, o_fx, o_fy, cl, o_wv


@njit(cache=True)
def _displacements32(rx, ry, r0x, r0y):
    """Node displacements (um) as float32, rounded from the float64 differences."""
    ux = np.empty(rx.shape[0], np.float32)
    uy = np.empty(rx.shape[0], np.float32)
    for j in range(rx.shape[0]):
        ux[j] = rx[j] - r0x[j]
        uy[j] = ry[j] - r0y[j]
    return ux, uy


class Recorder:
    """Collects frames of one run."""

    def __init__(self, sim):
        p = sim.p
        self.p = p
        self.series: dict[str, list] = {k: [] for k in (
            "time", "step", "wound_area", "wound_perimeter", "wound_centroid_x", "wound_centroid_y",
            "n_wound_loops", "purse_string_fraction", "n_wound_cells", "n_purse_string_cells",
            "tissue_energy", "purse_string_energy", "adhesion_energy", "substrate_spring_energy",
            "substrate_strain_energy", "t1_count", "bound_fraction", "mean_shape_index",
            "sd_shape_index", "max_step_displacement", "n_folded_cells")}
        self.geom: list[dict] = []
        self.sub_t: list[float] = []
        self.sub_u: list[tuple] = []
        self.n_frames = 0
        self._se = _strain_energy_fn() if p.strain_energy_every > 0 else None

    def record(self, sim) -> None:
        st, p, ip, bs = sim.st, sim.p, sim.ip, sim.bs
        s = self.series
        n = st.n_vert
        alive = st.alive[:n]
        edge_flag, v_flag, loop_v, loop_id, loop_kind, loop_area = bs[:6]
        if sim.seg is not None:
            wlen = sim.seg[3]
        else:
            from .motility import wound_segments

            wlen = wound_segments(st.cells, st.cell_n, edge_flag, st.x, st.y)[3]
        A, P, _, _ = cell_geometry(st.cells, st.cell_n, st.x, st.y)
        (area, per, cxw, cyw, n_loops, ps_frac, n_wc, n_psc, bound_frac, q_mean, q_sd, wv,
         wid) = _frame_scalars(loop_v, loop_id, loop_kind, st.x, st.y, wlen, st.mode, st.cell_n,
                               st.bound, st.alive, n, A, P)
        s["time"].append(st.t * 60.0)
        s["step"].append(st.step)
        s["wound_area"].append(area)
        s["wound_perimeter"].append(per)
        s["wound_centroid_x"].append(cxw)
        s["wound_centroid_y"].append(cyw)
        s["n_wound_loops"].append(n_loops)
        s["purse_string_fraction"].append(ps_frac)
        s["n_wound_cells"].append(n_wc)
        s["n_purse_string_cells"].append(n_psc)
        s["tissue_energy"].append(tissue_energy(st.cells, st.cell_n, st.x, st.y, ip["K"], ip["A0"],
                                                ip["Gamma"], ip["P0"]))
        pu, pv, nps = purse_string_edges(st.cells, st.cell_n, edge_flag, st.mode)
        s["purse_string_energy"].append(purse_string_energy(pu, pv, nps, st.x, st.y, ip["gamma_ps"]))
        s["adhesion_energy"].append(
            bond_energy(st.alive, n, st.x, st.y, st.rx, st.ry, st.bound, st.node, st.l0, ip["k_f"])
            if p.integrator == "explicit" else 0.0)
        if getattr(sim, "lattice_layout", False):  # the same sum by lattice rows (bit for bit)
            lat = st.lattice
            e_sp = lattice_spring_energy(st.rx, st.ry, lat.nx, lat.ny, ip["k_s"], ip["a"], sim.rows.gE[0])
        else:
            e_sp = spring_energy(st.rx, st.ry, st.spring_a, st.spring_b, ip["k_s"], ip["a"])
        s["substrate_spring_energy"].append(e_sp)
        se = math.nan
        if self._se is not None and self.n_frames % p.strain_energy_every == 0 and p.substrate != "rigid":
            se = float(self._se(st.rx - st.r0x, st.ry - st.r0y, st.lattice, ip["E_s"], ip["nu"],
                                ip["h_s"], p.grid_spacing))
        elif p.substrate == "rigid":
            se = 0.0
        s["substrate_strain_energy"].append(se)
        s["t1_count"].append(st.t1_total)
        s["bound_fraction"].append(bound_frac)
        s["mean_shape_index"].append(q_mean)  # without extruded cells
        s["sd_shape_index"].append(q_sd)
        s["max_step_displacement"].append(float(sim.max_disp))
        s["n_folded_cells"].append(sim.n_folded_cells())
        if p.output_geometry:
            vid, gx, gy, gb, gn, bfx, bfy, cl, wvr = _frame_geometry(
                st.vid, st.x, st.y, st.bound, st.node, st.bond_fx, st.bond_fy, st.alive, n,
                st.cells, st.cell_n, wv)
            self.geom.append(dict(vid=vid, x=gx, y=gy, bound=gb, node=gn, bfx=bfx, bfy=bfy,
                                  cells=cl, mode=st.mode.copy(), theta=st.theta.copy(), wv=wvr,
                                  wid=wid.astype(np.int32)))
        if p.output_substrate and self.n_frames % p.substrate_every == 0:
            self.sub_t.append(st.t * 60.0)
            self.sub_u.append(_displacements32(st.rx, st.ry, st.r0x, st.r0y))
        self.n_frames += 1

    # ------------------------------------------------------------------ dataset
    def to_dataset(self, sim, wall_time=math.nan):
        import xarray as xr

        from .. import __version__

        p, st = sim.p, sim.st
        s = self.series
        units = dict(time="min", step="1", wound_area="um^2", wound_perimeter="um",
                     wound_centroid_x="um", wound_centroid_y="um", n_wound_loops="1",
                     purse_string_fraction="1", n_wound_cells="1", n_purse_string_cells="1",
                     tissue_energy="nN um", purse_string_energy="nN um", adhesion_energy="nN um",
                     substrate_spring_energy="nN um", substrate_strain_energy="nN um",
                     t1_count="1", bound_fraction="1", mean_shape_index="1", sd_shape_index="1",
                     max_step_displacement="um", n_folded_cells="1")
        long = dict(
            wound_area="total area of the wound loops", wound_perimeter="total wound perimeter",
            wound_centroid_x="wound area centroid c_w, x", wound_centroid_y="wound area centroid c_w, y",
            n_wound_loops="number of wound loops", purse_string_fraction="wound perimeter on purse-string cells / total",
            n_wound_cells="leading-edge cells", n_purse_string_cells="leading-edge cells in purse-string mode",
            tissue_energy="sum K(A-A0)^2 + Gamma(P-P0)^2 (A40)", purse_string_energy="gamma_ps x PS wound length",
            adhesion_energy="focal-adhesion spring energy (0 for rigid bonds)",
            substrate_spring_energy="spring-mesh energy", substrate_strain_energy="SE(t), paper's grid method",
            t1_count="cumulative accepted T1 transitions", bound_fraction="fraction of vertices bound",
            mean_shape_index="mean P/sqrt(A)", sd_shape_index="SD of P/sqrt(A)",
            max_step_displacement="largest vertex displacement in the last step", step="step number",
            n_folded_cells="cells whose polygon crosses itself (positive area)",
            time="time since wounding")
        data = {}
        for k, v in s.items():
            if k == "time":
                continue
            arr = np.asarray(v)
            data[k] = ("time", arr, {"units": units[k], "long_name": long.get(k, k)})
        coords = {"time": ("time", np.asarray(s["time"], float), {"units": "min", "long_name": "time since wounding"})}
        if p.output_geometry and self.geom:
            nf = len(self.geom)
            nvmax = max(g["x"].size for g in self.geom)
            csmax = max(g["cells"].shape[1] for g in self.geom)
            wmax = max(1, max(g["wv"].size for g in self.geom))
            nc = st.n_cells
            vid = np.full((nf, nvmax), -1, np.int64)
            vx = np.full((nf, nvmax), np.nan)
            vy = np.full((nf, nvmax), np.nan)
            vb = np.zeros((nf, nvmax), np.int8)
            vn = np.full((nf, nvmax), -1, np.int32)
            bfx = np.zeros((nf, nvmax))
            bfy = np.zeros((nf, nvmax))
            cv = np.full((nf, nc, csmax), -1, np.int32)
            cm = np.zeros((nf, nc), np.int8)
            ct = np.zeros((nf, nc))
            wv = np.full((nf, wmax), -1, np.int32)
            wid = np.full((nf, wmax), -1, np.int32)
            nv = np.zeros(nf, np.int32)
            for f, g in enumerate(self.geom):
                m = g["x"].size
                nv[f] = m
                vid[f, :m] = g["vid"]
                vx[f, :m] = g["x"]
                vy[f, :m] = g["y"]
                vb[f, :m] = g["bound"]
                vn[f, :m] = g["node"]
                bfx[f, :m] = g["bfx"]
                bfy[f, :m] = g["bfy"]
                cv[f, :, :g["cells"].shape[1]] = g["cells"]
                cm[f] = g["mode"]
                ct[f] = g["theta"]
                wv[f, :g["wv"].size] = g["wv"]
                wid[f, :g["wid"].size] = g["wid"]
            T, V = ("time", "vertex")
            data.update(
                n_vertices=(("time",), nv, {"units": "1", "long_name": "live vertices in the frame"}),
                vertex_id=((T, V), vid, {"units": "index", "long_name": "persistent vertex id, -1 padding"}),
                vertex_x=((T, V), vx, {"units": "um", "long_name": "vertex x"}),
                vertex_y=((T, V), vy, {"units": "um", "long_name": "vertex y"}),
                vertex_bound=((T, V), vb, {"units": "1", "long_name": "1 if bound to the substrate"}),
                vertex_node=((T, V), vn, {"units": "index", "long_name": "bound node, -1 if unbound"}),
                vertex_bond_fx=((T, V), bfx, {"units": "nN", "long_name": "bond force on the node (cell on substrate), x"}),
                vertex_bond_fy=((T, V), bfy, {"units": "nN", "long_name": "bond force on the node (cell on substrate), y"}),
                cell_vertices=((T, "cell", "cell_slot"), cv, {"units": "index", "long_name": "CCW vertex loop, -1 padding"}),
                cell_mode=((T, "cell"), cm, {"units": "1", "long_name": "0 bulk, 1 crawling, 2 purse-string"}),
                cell_polarity=((T, "cell"), ct, {"units": "rad", "long_name": "polarity angle"}),
                wound_loop_vertex=((T, "wound_slot"), wv, {"units": "index", "long_name": "wound loop vertices in order (CW), -1 padding"}),
                wound_loop_id=((T, "wound_slot"), wid, {"units": "index", "long_name": "wound loop of each entry, -1 padding"}),
            )
        lat = st.lattice
        data.update(
            node_x0=("node", st.r0x, {"units": "um", "long_name": "reference node x"}),
            node_y0=("node", st.r0y, {"units": "um", "long_name": "reference node y"}),
            node_fixed=("node", st.node_fixed.astype(np.int8), {"units": "1", "long_name": "fixed outer ring"}),
            node_lattice_i=("node", (np.arange(lat.n_nodes) % lat.nx).astype(np.int32), {"units": "index", "long_name": "lattice column"}),
            node_lattice_j=("node", (np.arange(lat.n_nodes) // lat.nx).astype(np.int32), {"units": "index", "long_name": "lattice row"}),
            spring_a=("spring", st.spring_a.astype(np.int32), {"units": "index", "long_name": "spring end a"}),
            spring_b=("spring", st.spring_b.astype(np.int32), {"units": "index", "long_name": "spring end b"}),
        )
        if self.sub_t:
            coords["substrate_time"] = ("substrate_time", np.asarray(self.sub_t), {"units": "min", "long_name": "times of stored displacements"})
            data["node_ux"] = (("substrate_time", "node"), np.stack([u[0] for u in self.sub_u]), {"units": "um", "long_name": "node displacement x"})
            data["node_uy"] = (("substrate_time", "node"), np.stack([u[1] for u in self.sub_u]), {"units": "um", "long_name": "node displacement y"})
        ev = sim.t1_events
        data.update(
            t1_time=("t1_event", np.array([e[0] for e in ev], float), {"units": "min", "long_name": "time of the T1"}),
            t1_kind=("t1_event", np.array([e[1] for e in ev], np.int8), {"units": "1", "long_name": T1_KIND_NAMES}),
            t1_vertex_a=("t1_event", np.array([e[2] for e in ev], np.int64), {"units": "index", "long_name": "persistent id of the first vertex"}),
            t1_vertex_b=("t1_event", np.array([e[3] for e in ev], np.int64), {"units": "index", "long_name": "persistent id of the second vertex"}),
            t1_cells=(("t1_event", "four"), np.array([e[4] for e in ev], np.int32).reshape(-1, 4), {"units": "index", "long_name": "cells i, j, k, l; -1 absent"}),
            closure_time=((), float(sim.closure_time), {"units": "min", "long_name": f"first time A <= {p.closure_fraction} A(0); NaN if censored"}),
            closure_time_5pct=((), float(sim.closure_time_5pct), {"units": "min", "long_name": "first time A <= 0.05 A(0)"}),
            initial_wound_area=((), float(sim.initial_wound_area), {"units": "um^2", "long_name": "A(0)"}),
        )
        xe = getattr(sim, "extrusion_events", [])
        data.update(
            extrusion_time=("extrusion_event", np.array([e[0] for e in xe], float), {"units": "min", "long_name": "time of the cell removal (edge extrusion or absorption)"}),
            extrusion_cell=("extrusion_event", np.array([e[1] for e in xe], np.int32), {"units": "index", "long_name": "removed cell (empty loop from then on)"}),
            extrusion_area=("extrusion_event", np.array([e[2] for e in xe], float), {"units": "um^2", "long_name": "signed area of the cell when extruded"}),
            extrusion_n_vertices=("extrusion_event", np.array([e[3] for e in xe], np.int32), {"units": "1", "long_name": "vertices deleted with the cell"}),
            extrusion_absorber=("extrusion_event", np.array([e[4] for e in xe], np.int32), {"units": "index", "long_name": "cell that absorbed the removed one; -1 for an edge extrusion"}),
        )
        attrs = dict(
            params=p.to_json(), seed=int(sim.seed), woundheal_version=__version__,
            closed=int(sim.closed), censored=int(not sim.closed), stop_reason=sim.stop_reason,
            n_steps=int(st.step), wall_time_s=float(wall_time), tissue_time_s=float(sim.tissue_time),
            tissue_from_cache=int(getattr(sim, "tissue_cached", False)),
            lattice_spacing=float(lat.a), lattice_nx=int(lat.nx), lattice_ny=int(lat.ny),
            lattice_x_min=float(lat.x_min), lattice_y_min=float(lat.y_min),
            n_cells=int(st.n_cells),
            n_extruded=int(len(getattr(sim, "extrusion_events", []))),
            conventions="see docs/trajectory-format.md; traction and bond forces are cell-on-substrate",
        )
        for k, v in p.to_dict().items():
            if v is None:
                v = "reading"  # not resolved (a run records its resolved values; netCDF has no None)
            attrs[f"param_{k}"] = int(v) if isinstance(v, bool) else v
        for k, v in sim.tissue_diag.items():
            attrs[f"tissue_{k}"] = float(v)
        return xr.Dataset(data, coords=coords, attrs=attrs)


#: what :func:`write` compresses (zlib level 4, lossless: the data read back are the same):
#: the dtype kinds of the 2-D variables it compresses
COMPRESSION = {
    # integer arrays (cell loops padded with -1, bound nodes, ids) shrink about tenfold in a few ms
    "integers": "iub",
    # float arrays (node displacements, vertex positions) shrink only 25-30 % for ten times the
    # write time: 0.43 against 0.05 s for a 12 MB trajectory, 1.74 against 0.13 s for 50 MB
    "all": "iubfc",
    "none": "",
}


def check_compression(compression: str) -> None:
    """ValueError unless ``compression`` is a key of :data:`COMPRESSION`."""
    if compression not in COMPRESSION:
        raise ValueError(f"compression must be one of {', '.join(COMPRESSION)}; got {compression!r}")


def write(ds, path, compression: str = "integers") -> Path:
    """Write ``ds`` to ``path`` atomically (temporary name in the same folder, then rename).

    ``compression``: which 2-D variables are zlib-compressed, one of :data:`COMPRESSION`."""
    check_compression(compression)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    enc = {k: {"zlib": True, "complevel": 4} for k, v in ds.data_vars.items()
           if v.ndim >= 2 and v.dtype.kind in COMPRESSION[compression]}
    return write_netcdf(ds, path, encoding=enc)


def read(path):
    """Open a trajectory written by :func:`write` (loaded into memory)."""
    import xarray as xr

    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()


def params_of(ds):
    """The :class:`~woundheal.model.params.Params` a trajectory was run with."""
    from .params import Params

    return Params.from_dict(json.loads(ds.attrs["params"]))
