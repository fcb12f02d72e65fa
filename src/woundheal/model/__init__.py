"""The simulator: the paper's equations, one family a module, and the loop that integrates them
(docs/model.md; which module holds which equation: docs/architecture.md).

``simulate(params, seed)`` runs one wound to closure and returns its trajectory
(``xarray.Dataset``, docs/trajectory-format.md); :class:`Simulation` is the loop itself, one
:meth:`~Simulation.step` at a time. This package imports nothing from woundheal outside it except
the file helpers of :mod:`woundheal.io` and the command-line frame :mod:`woundheal.cli`.
"""
from .params import ParamError, Params, load_params

__all__ = ["Params", "ParamError", "load_params", "simulate", "Simulation", "SimulationError",
           "model_errors"]


def __getattr__(name):
    # the loop (numba kernels, xarray) loads only when used, so that `import woundheal` stays light
    if name in ("simulate", "Simulation", "SimulationError"):
        from . import simulation

        return getattr(simulation, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def model_errors() -> tuple:
    """The exceptions that mean the model could not complete a run (a folded cell, a wound that
    cannot be cut, a broken mesh): a runner records them as a failed run, never a crash. Every
    runner (the pipeline's points, accuracy, scenes, corners) catches exactly these. Imported
    lazily so that this package stays cheap to import."""
    from .mesh import MeshError
    from .simulation import SimulationError
    from .tissue import TissueError

    return (SimulationError, TissueError, MeshError)
