"""The log of one workflow job: the pipeline's progress messages go to the job's Snakemake log
(``log:`` of its rule) when one is given, else to stderr."""
from __future__ import annotations

import logging
from contextlib import contextmanager
from pathlib import Path

__all__ = ["log", "job_log"]

#: the logger of every pipeline job
log = logging.getLogger("woundheal.pipeline")


@contextmanager
def job_log(log_path=None, also: tuple[str, ...] = ()):
    """Inside the block, :data:`log` (and the loggers named in ``also``) write INFO and above to
    ``log_path`` (created, truncated) or, without one, to stderr; yields :data:`log`."""
    if log_path:
        Path(log_path).parent.mkdir(parents=True, exist_ok=True)
        handlers = [logging.FileHandler(log_path, mode="w")]
    else:
        handlers = [logging.StreamHandler()]
    loggers = [log] + [logging.getLogger(name) for name in also]
    for h in handlers:
        h.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s", "%H:%M:%S"))
        for lg in loggers:
            lg.addHandler(h)
    for lg in loggers:
        lg.setLevel(logging.INFO)
    try:
        yield log
    finally:
        for h in handlers:
            for lg in loggers:
                lg.removeHandler(h)
            h.close()
