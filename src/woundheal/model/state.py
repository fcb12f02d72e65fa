"""The simulation state: one dataclass of flat arrays (vertices, cells, bonds, substrate).

Vertex slots ``0 .. n_vert-1`` are in use or dead (``alive``); new vertices are appended and dead
slots are reclaimed by :meth:`SimState.compact`, which renumbers slots but keeps the persistent
``vid`` of every vertex. Cells are rows of the padded ``cells`` array and never change identity.
Units: um, hr, nN.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numba import njit

from .mesh import build_adjacency
from .substrate import Lattice


@dataclass
class SimState:
    # --- vertices (capacity-sized arrays; slots >= n_vert unused) ---
    x: np.ndarray
    y: np.ndarray
    alive: np.ndarray          # bool
    vid: np.ndarray            # persistent id, int64
    bound: np.ndarray          # int8, 1 if the vertex has a focal adhesion
    node: np.ndarray           # int64, bound node or -1
    l0: np.ndarray             # bond rest length (um)
    bond_fx: np.ndarray        # force the bond exerts on its node (nN), last step
    bond_fy: np.ndarray
    n_vert: int
    next_vid: int
    # --- cells ---
    cells: np.ndarray          # (n_cells, cmax) int64, CCW loops, -1 padding
    cell_n: np.ndarray         # (n_cells,) int64
    mode: np.ndarray           # (n_cells,) int8: 0 bulk, 1 crawl, 2 PS
    theta: np.ndarray          # (n_cells,) polarity angle (rad)
    # --- substrate ---
    lattice: Lattice | None = None
    rx: np.ndarray = field(default_factory=lambda: np.zeros(0))
    ry: np.ndarray = field(default_factory=lambda: np.zeros(0))
    r0x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    r0y: np.ndarray = field(default_factory=lambda: np.zeros(0))
    node_fixed: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    spring_a: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    spring_b: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    # --- bookkeeping ---
    t: float = 0.0             # hr since wounding
    step: int = 0
    t1_total: int = 0
    # vertex -> cells table (rebuilt after topology changes)
    vc: np.ndarray = field(default_factory=lambda: np.zeros((0, 6), np.int64))
    vcn: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))

    @classmethod
    def from_polygons(cls, x, y, polys, capacity_factor=2.0, cmax=None):
        """A state from vertex positions and a list of CCW vertex-index loops."""
        nv = len(x)
        cap = max(64, int(nv * capacity_factor))
        if cmax is None:
            cmax = max(24, 2 * max(len(p) for p in polys))
        st = cls(
            x=_grow(np.asarray(x, float), cap), y=_grow(np.asarray(y, float), cap),
            alive=_grow(np.ones(nv, bool), cap), vid=_grow(np.arange(nv, dtype=np.int64), cap, -1),
            bound=_grow(np.zeros(nv, np.int8), cap), node=_grow(np.full(nv, -1, np.int64), cap, -1),
            l0=_grow(np.zeros(nv), cap), bond_fx=_grow(np.zeros(nv), cap),
            bond_fy=_grow(np.zeros(nv), cap), n_vert=nv, next_vid=nv,
            cells=np.full((len(polys), cmax), -1, np.int64),
            cell_n=np.array([len(p) for p in polys], np.int64),
            mode=np.zeros(len(polys), np.int8), theta=np.zeros(len(polys)),
        )
        for i, p in enumerate(polys):
            st.cells[i, :len(p)] = p
        st.rebuild_adjacency()
        return st

    @property
    def n_cells(self) -> int:
        return self.cell_n.shape[0]

    @property
    def capacity(self) -> int:
        return self.x.shape[0]

    def rebuild_adjacency(self) -> None:
        self.vc, self.vcn = build_adjacency(self.cells, self.cell_n, self.capacity)

    def ensure_capacity(self, n_new_vertices: int, max_cell_growth: int = 0) -> None:
        """Make room for ``n_new_vertices`` more vertex slots and cell loops longer by
        ``max_cell_growth``."""
        need = self.n_vert + n_new_vertices
        if need > self.capacity:
            cap = max(need, int(self.capacity * 1.5))
            for name, fill in (("x", 0.0), ("y", 0.0), ("alive", False), ("vid", -1),
                               ("bound", 0), ("node", -1), ("l0", 0.0), ("bond_fx", 0.0),
                               ("bond_fy", 0.0)):
                setattr(self, name, _grow(getattr(self, name), cap, fill))
            self.rebuild_adjacency()
        width = _longest(self.cell_n) + max_cell_growth
        if width > self.cells.shape[1]:
            new = np.full((self.n_cells, max(width, int(self.cells.shape[1] * 1.5))), -1, np.int64)
            new[:, :self.cells.shape[1]] = self.cells
            self.cells = new

    def compact(self) -> None:
        """Drop dead vertex slots, renumbering cells; persistent ids are kept."""
        live = np.flatnonzero(self.alive[:self.n_vert])
        if live.size == self.n_vert:
            return
        remap = np.full(self.capacity, -1, np.int64)
        remap[live] = np.arange(live.size)
        for name in ("x", "y", "alive", "vid", "bound", "node", "l0", "bond_fx", "bond_fy"):
            arr = getattr(self, name)
            new = np.empty_like(arr)
            new[:live.size] = arr[live]
            new[live.size:] = {"alive": False, "vid": -1, "node": -1}.get(name, 0)
            setattr(self, name, new)
        m = self.cells >= 0
        self.cells[m] = remap[self.cells[m]]
        self.n_vert = live.size
        self.rebuild_adjacency()

    def copy(self) -> "SimState":
        import copy

        return copy.deepcopy(self)


@njit(cache=True)
def _longest(cell_n):
    """The longest loop (cell_n.max(), 0 for no cells) without numpy's per-call overhead:
    ensure_capacity runs three times a step."""
    m = cell_n[0] if cell_n.shape[0] else 0
    for k in range(1, cell_n.shape[0]):
        if cell_n[k] > m:
            m = cell_n[k]
    return m


def _grow(a: np.ndarray, cap: int, fill=0):
    out = np.full(cap, fill, dtype=a.dtype)
    out[:a.shape[0]] = a
    return out
