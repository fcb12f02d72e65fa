"""Snakemake's scheduler, kept from spinning: one pending re-evaluation timer, not one per pass.

Snakemake 9's job scheduler (``snakemake.scheduling.job_scheduler.JobScheduler``) limits job
submissions per timespan (``--max-jobs-per-timespan``, default 100/1s, always on). After every
scheduling pass it starts a ``threading.Timer`` that wakes the scheduler once the timespan is up
(``_schedule_reevalutation``), and each finished job wakes it too. A pass never cancels a timer,
so every job that finishes adds one more timer chain, each waking the scheduler once a
timespan, forever: after k finished jobs the scheduler makes about k passes a second, and every
pass stats every input file of every job waiting for a core. At paper scale the Snakemake
process took 65 % of one of the two cores half-way through the run (measured with py-spy and
strace, 2026-12-24; docs/pipeline.md, "The scheduler's own cost").

:func:`single_reevaluation_timer` replaces that method with one that keeps at most one timer
pending per scheduler (a daemon thread, so it never delays the exit): the rate limit is
re-evaluated once a timespan as before, and finished jobs still wake the scheduler at once.
The Snakefile calls it; where Snakemake's scheduler lacks the method it changes nothing, and
the Snakefile says so in the log.
"""
from __future__ import annotations

import threading

__all__ = ["single_reevaluation_timer"]

_MARK = "_woundheal_single_timer"


def single_reevaluation_timer(cls=None) -> bool:
    """Patch ``cls`` (default Snakemake's ``JobScheduler``) so that at most one re-evaluation
    timer is pending per scheduler. Returns True if patched now or before, False if ``cls``
    lacks the method (nothing changed). A scheduler without the ``_open_jobs`` semaphore the
    timer releases keeps its own method's behaviour, call by call."""
    if cls is None:
        try:
            from snakemake.scheduling.job_scheduler import JobScheduler as cls
        except ImportError:
            return False
    original = getattr(cls, "_schedule_reevalutation", None)
    if original is None:
        return False
    if getattr(original, _MARK, False):
        return True

    def _schedule_reevalutation(self, delay) -> None:
        sem = getattr(self, "_open_jobs", None)
        if sem is None:  # not the scheduler this was written for: keep its own behaviour
            return original(self, delay)
        lock = self.__dict__.setdefault("_woundheal_timer_lock", threading.Lock())
        with lock:
            pending = self.__dict__.get("_woundheal_timer")
            if pending is not None and pending.is_alive():
                return

            def fire():
                with lock:
                    self.__dict__["_woundheal_timer"] = None
                sem.release()

            t = threading.Timer(delay, fire)
            t.daemon = True
            self.__dict__["_woundheal_timer"] = t
            t.start()

    setattr(_schedule_reevalutation, _MARK, True)
    _schedule_reevalutation.__doc__ = original.__doc__
    cls._schedule_reevalutation = _schedule_reevalutation
    return True
