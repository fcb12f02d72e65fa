"""notebooks/explore.ipynb executes on a tiny generated run and its figure summary."""
import os

import nbformat
import pytest
from nbclient import NotebookClient

from .conftest import ROOT

pytestmark = pytest.mark.slow


def test_explore_notebook(tiny_run, tmp_path):
    wd, _ = tiny_run
    run = sorted((wd / "results" / "runs").glob("*/rep0.nc"))[0]
    os.environ.update(WOUNDHEAL_RUN=str(run), WOUNDHEAL_SUMMARY=str(wd / "results/fig1/summary.nc"),
                      WOUNDHEAL_CONFIG=str(wd / "config/config.yaml"), MPLBACKEND="Agg")
    try:
        nb = nbformat.read(ROOT / "notebooks" / "explore.ipynb", as_version=4)
        NotebookClient(nb, timeout=300, kernel_name="python3",
                       resources={"metadata": {"path": str(tmp_path)}}).execute()
    finally:
        for k in ("WOUNDHEAL_RUN", "WOUNDHEAL_SUMMARY", "WOUNDHEAL_CONFIG"):
            os.environ.pop(k, None)
    text = "\n".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "new points" in text and "E_s" in text
