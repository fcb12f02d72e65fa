"""The layers of the package (docs/architecture.md) hold: every module under src/woundheal is
parsed with ``ast`` and every import it makes, at the top or inside a function, is checked.

(a) No upward or sideways import: a module imports from its own package and from packages of a
    lower rank in :data:`LAYERS` only (``model`` importing ``pipeline`` fails; so does
    ``figures`` importing ``claims``, of the same rank). The root package ``woundheal`` may import
    only ``model``; every module may read ``woundheal.__version__`` from it.
(b) No private name crosses a module: ``from m import _x`` only for ``_x`` a private submodule of
    the importer's own package (``from . import _kernels``), and a private module (``_common``,
    ``_core``, ``_frames``) is imported only from inside its package.
(c) No import cycle between modules.

:data:`ALLOWED` lists the exceptions, each with its reason; the table of docs/architecture.md
must be :data:`LAYERS`.
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SRC = REPO / "src" / "woundheal"

#: rank of each top-level package (or module) of woundheal: a module may import from its own
#: package and from any package of a LOWER rank, nothing else
LAYERS = {
    "woundheal.io": 0,
    "woundheal.cli": 0,
    "woundheal.model": 1,
    "woundheal.observables": 2,
    "woundheal.tracker": 2,
    "woundheal.figures": 3,
    "woundheal.claims": 3,
    "woundheal.pipeline": 4,
    "woundheal.studies": 5,
}

#: the exceptions: (rule, importer, imported module, name) -> why
ALLOWED = {
    ("cycle", "woundheal.model.params", "woundheal.model.calibration", "calibrated_f_p"):
        "Params.resolved() resolves f_p = calibrated by the C03 search, which runs the simulator "
        "on Params: a lazy import, inside the model, at call time",
}


def module_name(path: Path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(SRC.rglob("*.py"))}


MODULES = modules()


def is_package(name: str) -> bool:
    return MODULES.get(name, Path()).name == "__init__.py"


def imports_of(name: str, source: str):
    """``(lineno, target module, imported name or None)`` of every import in ``source`` (a
    module ``name`` of woundheal) that names a woundheal module; ``from p import x`` where x is
    a submodule of p gives the submodule."""
    base = name.split(".") if is_package(name) else name.split(".")[:-1]
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "woundheal":
                    yield node.lineno, a.name, None
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                pkg = base[:len(base) - node.level + 1]
                mod = ".".join(pkg + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if mod.split(".")[0] != "woundheal":
                continue
            for a in node.names:
                sub = f"{mod}.{a.name}"
                yield node.lineno, (sub if sub in MODULES else mod), a.name


def top(mod: str) -> str:
    """The entry of :data:`LAYERS` a module belongs to (``woundheal`` for the root)."""
    for k in sorted(LAYERS, key=len, reverse=True):
        if mod == k or mod.startswith(k + "."):
            return k
    return mod


def violations(name: str, source: str) -> list[tuple[str, str, str, str, str]]:
    """``(rule, importer, target, name, message)`` of each import of ``source`` that breaks
    rule (a) or (b) (and is not in :data:`ALLOWED`)."""
    out = []
    me = top(name)
    for line, target, imported in imports_of(name, source):
        where = f"{name} line {line}: imports {target}" + (f" ({imported})" if imported else "")
        there = top(target)
        # (a) layers
        if target == "woundheal" and imported != "__version__" and name != "woundheal":
            out.append(("layer", name, target, imported, f"{where}: only __version__ is read from the root"))
        elif name == "woundheal" and there not in ("woundheal", "woundheal.model"):
            out.append(("layer", name, target, imported, f"{where}: the root imports woundheal.model only"))
        elif there != me and there in LAYERS and me in LAYERS and LAYERS[there] >= LAYERS[me]:
            how = "sideways (same rank)" if LAYERS[there] == LAYERS[me] else "upward"
            out.append(("layer", name, target, imported,
                        f"{where}: {how} import, {me} (rank {LAYERS[me]}) -> {there} (rank {LAYERS[there]})"))
        # (b) private names and private modules
        private_mods = [i for i, part in enumerate(target.split(".")) if part.startswith("_")
                        and not part.startswith("__")]
        for i in private_mods:
            owner = ".".join(target.split(".")[:i])
            if not (name == owner or name.startswith(owner + ".")):
                out.append(("private", name, target, imported,
                            f"{where}: private module of {owner}, imported from outside it"))
        is_submodule = target.endswith("." + str(imported))  # `from pkg import _mod`: checked above
        if imported and imported.startswith("_") and not imported.startswith("__") and not is_submodule:
            out.append(("private", name, target, imported,
                        f"{where}: private name {imported} of another module"))
    return [v for v in out if v[:4] not in ALLOWED]


def graph() -> dict[str, set[str]]:
    """Module -> the woundheal modules it imports (every import, lazy ones included; the root's
    __version__ and the :data:`ALLOWED` cycle edges left out)."""
    g = {}
    allowed = {(k[1], k[2]) for k in ALLOWED if k[0] == "cycle"}
    for name, path in MODULES.items():
        g[name] = set()
        for _, target, imported in imports_of(name, path.read_text()):
            if target == "woundheal" and imported == "__version__":
                continue
            while target not in MODULES and "." in target:
                target = target.rsplit(".", 1)[0]
            if target != name and target in MODULES and (name, target) not in allowed:
                g[name].add(target)
    return g


def cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(g[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(g):
        if v not in index:
            visit(v)
    return out


# ---------------------------------------------------------------------------- the rules hold
def test_every_package_has_a_layer():
    tops = {top(m) for m in MODULES if m != "woundheal"}
    assert tops <= set(LAYERS), f"not in LAYERS (add it, and to docs/architecture.md): {sorted(tops - set(LAYERS))}"
    for k in LAYERS:
        assert k in MODULES, f"LAYERS names {k}, which is not a module or package"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_imports_follow_the_layers(name):
    bad = violations(name, MODULES[name].read_text())
    assert not bad, "\n".join(v[4] for v in bad)


def test_no_import_cycles():
    found = cycles(graph())
    assert not found, "import cycles: " + "; ".join(" <-> ".join(c) for c in found)


def test_the_allowed_exceptions_still_exist():
    """An exception that is no longer needed is removed from ALLOWED."""
    for (rule, importer, target, imported), why in ALLOWED.items():
        seen = {(t, n) for _, t, n in imports_of(importer, MODULES[importer].read_text())}
        assert (target, imported) in seen, f"ALLOWED {rule} {importer} -> {target}.{imported} is gone: drop it"


def test_the_docs_draw_the_same_table():
    """Its layer table: rows ``| rank | `woundheal.<package>` | ...``."""
    text = (REPO / "docs" / "architecture.md").read_text()
    rows = re.findall(r"^\|\s*(\d+)\s*\|\s*`(woundheal\.[a-z_]+)`", text, flags=re.M)
    assert {pkg: int(rank) for rank, pkg in rows} == LAYERS


# ---------------------------------------------------------------------------- the checker catches
@pytest.mark.parametrize("name, source, rule", [
    ("woundheal.model.energy", "from ..pipeline import grid", "layer"),
    ("woundheal.model.energy", "import woundheal.observables", "layer"),
    ("woundheal.figures.fig1", "from ..claims import check", "layer"),           # same rank
    ("woundheal.observables.closure", "from woundheal.pipeline.grid import run_id", "layer"),
    ("woundheal.model.energy", "from .. import figures", "layer"),
    ("woundheal.studies.accuracy", "from ..figures._common import new_figure", "private"),
    ("woundheal.pipeline.videos", "from .joblog import _private", "private"),
    ("woundheal.pipeline.grid", "from ..model.params import _unknown_msg", "private"),
])
def test_checker_finds(name, source, rule):
    assert [v[0] for v in violations(name, source)] == [rule]


@pytest.mark.parametrize("name, source", [
    ("woundheal.observables.geometry", "from . import _kernels"),
    ("woundheal.figures.fig1", "from ._common import panel_label"),
    ("woundheal.pipeline.runs", "from .. import __version__"),
    ("woundheal.studies.scenes", "from ..pipeline import grid"),
    ("woundheal.model.trajectory", "from ..io.atomic import atomic_write"),
    ("woundheal", "from .model.params import Params"),
])
def test_checker_allows(name, source):
    assert violations(name, source) == []


def test_checker_finds_a_cycle():
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
