"""Surface Evolver (the paper's engine) as an independent oracle for the cell energy (Eq. 1).

``write_fe`` writes a tissue as an Evolver STRING datafile with per-cell quantities
K (A - A0)^2 + Gamma P^2 + gamma P, as the authors' scripts attach them (edge_area and
edge_length methods on each facet's edges); ``evolver_forces`` runs ``evolver`` headless, takes
``m 0; g`` and reads back ``v_force`` for every vertex (nN, = -dE/dx).
"""
from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

__all__ = ["write_fe", "evolver_forces", "evolver_available"]


def evolver_available() -> str | None:
    return shutil.which("evolver")


def write_fe(path, x, y, polys, K, A0, Gamma, gamma) -> None:
    """Evolver STRING datafile of the polygons (CCW vertex-index loops, positions in um)."""
    eid = {}
    edges = []
    faces = []
    for loop in polys:
        fe = []
        for k in range(len(loop)):
            a, b = int(loop[k]), int(loop[(k + 1) % len(loop)])
            if (b, a) in eid:
                fe.append(-eid[(b, a)])
            else:
                if (a, b) not in eid:
                    edges.append((a, b))
                    eid[(a, b)] = len(edges)
                fe.append(eid[(a, b)])
        faces.append(fe)
    L = ["STRING", "SPACE_DIMENSION 2", ""]
    for f in range(1, len(faces) + 1):
        L += [f"method_instance ar{f} method edge_area",
              f"quantity qa{f} energy modulus {float(K)!r} function (ar{f}.value - {float(A0)!r})^2",
              f"method_instance pe{f} method edge_length",
              f"quantity qp{f} energy modulus {float(Gamma)!r} function pe{f}.value^2",
              f"quantity qt{f} energy modulus {float(gamma)!r} function pe{f}.value"]
    L += ["", "vertices"] + [f"{i + 1} {float(x[i])!r} {float(y[i])!r}" for i in range(len(x))]
    L += ["", "edges"] + [f"{i + 1} {a + 1} {b + 1} tension 0" for i, (a, b) in enumerate(edges)]
    L += ["", "faces"] + [f"{i + 1} " + " ".join(map(str, fe)) for i, fe in enumerate(faces)]
    L += ["", "read", "",
          "attach := { foreach facet ff do {",
          '  exec sprintf "set facet[%d].edge method_instance ar%d", ff.id, ff.id;',
          '  exec sprintf "set facet[%d].edge method_instance pe%d", ff.id, ff.id; } };', ""]
    Path(path).write_text("\n".join(L) + "\n")


def evolver_forces(x, y, polys, K, A0, Gamma, gamma, timeout=60.0):
    """Vertex forces (nN) computed by Surface Evolver for the given tissue, shape (n, 2)."""
    exe = evolver_available()
    if exe is None:
        raise FileNotFoundError("Surface Evolver (`evolver`, Debian package evolver-nox) not found")
    with tempfile.TemporaryDirectory() as d:
        fe = Path(d) / "tissue.fe"
        cmd = Path(d) / "forces.cmd"
        write_fe(fe, x, y, polys, K, A0, Gamma, gamma)
        cmd.write_text('attach;\nquiet on;\nm 0;\ng;\nforeach vertex vv do printf "VF %d %.17g %.17g\\n", '
                       'vv.id, vv.v_force[1], vv.v_force[2];\nquit 0;\n')
        out = subprocess.run([exe, "-x", "-f", str(cmd), str(fe)], capture_output=True, text=True,
                             timeout=timeout, stdin=subprocess.DEVNULL)
    f = np.full((len(x), 2), np.nan)
    for line in out.stdout.splitlines():
        if line.startswith("VF "):
            _, i, fx, fy = line.split()
            f[int(i) - 1] = float(fx), float(fy)
    if np.isnan(f).any():
        raise RuntimeError(f"evolver did not report every vertex force:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    return f
