"""woundheal.pipeline.scheduler: at most one pending re-evaluation timer per Snakemake scheduler."""
import threading
import time

from woundheal.pipeline.scheduler import single_reevaluation_timer


def _fake():
    class Scheduler:
        calls = 0

        def __init__(self):
            self._open_jobs = threading.Semaphore(0)

        def _schedule_reevalutation(self, delay):
            # Snakemake's own: a new timer on every call
            type(self).calls += 1
            threading.Timer(delay, self._open_jobs.release).start()

    return Scheduler


def _wakeups(sem):
    n = 0
    while sem.acquire(blocking=False):
        n += 1
    return n


def test_many_passes_leave_one_pending_timer():
    cls = _fake()
    assert single_reevaluation_timer(cls) and single_reevaluation_timer(cls)  # idempotent
    s = cls()
    before = set(threading.enumerate())
    for _ in range(200):
        s._schedule_reevalutation(0.2)
    started = set(threading.enumerate()) - before  # threads that end meanwhile do not count
    assert len(started) == 1 and cls.calls == 0
    # waits rather than sleeps a fixed time: a loaded CI machine may fire a 0.2 s timer late
    assert s._open_jobs.acquire(timeout=30)
    time.sleep(0.3)
    assert _wakeups(s._open_jobs) == 0  # one wake-up per timespan, not one per pass
    s._schedule_reevalutation(0.05)  # the next pass after it fired starts the next timer
    assert s._open_jobs.acquire(timeout=30)
    # timers are per scheduler, and daemon threads (they never hold up the exit)
    a, b = cls(), cls()
    before = set(threading.enumerate())
    a._schedule_reevalutation(10.0)
    b._schedule_reevalutation(10.0)
    timers = set(threading.enumerate()) - before
    assert len(timers) == 2 and all(isinstance(t, threading.Timer) and t.daemon for t in timers)


def test_an_unexpected_scheduler_keeps_its_own_behaviour():
    class Other:
        def _schedule_reevalutation(self, delay):
            self.called = delay

    assert single_reevaluation_timer(Other)
    o = Other()
    o._schedule_reevalutation(3)
    assert o.called == 3
    assert not single_reevaluation_timer(type("NoMethod", (), {}))


def test_snakemake_still_has_the_method_it_patches():
    """If this fails, Snakemake's scheduler changed: check whether its re-evaluation timers
    still pile up (docs/pipeline.md, "The scheduler's own cost") before dropping the patch."""
    from snakemake.scheduling.job_scheduler import JobScheduler

    assert single_reevaluation_timer()
    assert getattr(JobScheduler._schedule_reevalutation, "_woundheal_single_timer", False)
