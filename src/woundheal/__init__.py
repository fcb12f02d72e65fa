"""woundheal: a vertex-model replication of Staddon et al., PLoS Comput Biol,
"Cooperation of dual modes of cell motility promotes epithelial stress relaxation to accelerate
wound healing".

Working units: um, hr, nN (energies nN um). ``simulate(params, seed)`` runs one wound to closure
and returns its trajectory as an ``xarray.Dataset``.
"""
from importlib.metadata import PackageNotFoundError, version as _version

try:
    __version__ = _version("woundheal")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.0.0+src"

from .model.params import Params, ParamError, load_params  # noqa: E402

__all__ = ["Params", "ParamError", "load_params", "simulate", "__version__"]


def __getattr__(name):
    # keep `import woundheal` light (per-job start-up is measured): the simulator, with its numba
    # kernels and xarray, loads only when used
    if name == "simulate":
        from .model.simulation import simulate

        return simulate
    raise AttributeError(name)
