"""The paper's claims (paper-spec.md section 2, C01-C87) as named checks on the pipeline's figure
summaries, and the comparison report (docs/claims.md).

    from woundheal import claims
    data = claims.load_summaries("results")          # {figure: {sweep: Dataset}}
    rows = claims.evaluate(data)                      # [ClaimResult], one per claim (+ variants)
    claims.write_report(rows, "results/report", figures_dir="results")

Each check is registered by id (``claims.REGISTRY``) in the module of its spec section
(calibration, patterns, rigidity, shape, fluidity, crosscut) and returns PASS, FAIL or NOT RUN
with the measured statistic, the threshold, the sample sizes and the p-value where there is one.
"""
from ._core import (FAIL, META, NOT_RUN, PASS, REGISTRY, VERDICTS, ClaimResult, NotRun, Outcome, Part,
                    Summaries, check, counts, evaluate, evaluate_one, load_summaries)
from . import calibration, patterns, rigidity, shape, fluidity, crosscut  # noqa: F401 - registers the checks
from .report import build_report, write_report

__all__ = ["PASS", "FAIL", "NOT_RUN", "VERDICTS", "META", "REGISTRY", "ClaimResult", "NotRun", "Outcome", "Part",
           "Summaries", "check", "counts", "evaluate", "evaluate_one", "load_summaries", "write_report",
           "build_report"]
