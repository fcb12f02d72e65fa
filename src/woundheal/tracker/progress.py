"""Progress reporting: a one-line bar on a terminal, a periodic log line otherwise (Snakemake
logs, CI), nothing when disabled."""
from __future__ import annotations

import sys
import time

__all__ = ["Progress"]


class Progress:
    """``Progress(total, desc)``; call ``update()`` once per item and ``close()`` at the end.

    enabled: None = auto (bar on a TTY, log lines otherwise), True = on, False = silent.
    Without a TTY a line is printed every ``every`` seconds and at the end.
    """

    def __init__(self, total: int, desc: str = "track", enabled: bool | None = None,
                 stream=None, every: float = 10.0):
        self.total = max(int(total), 1)
        self.desc = desc
        self.stream = stream or sys.stderr
        self.enabled = True if enabled is None else bool(enabled)
        try:
            self.tty = bool(self.stream.isatty())
        except (AttributeError, ValueError):
            self.tty = False
        self.every = every
        self.n = 0
        self.t0 = time.monotonic()
        self._last = self.t0

    def _eta(self) -> str:
        el = time.monotonic() - self.t0
        rate = el / self.n if self.n else 0.0
        rem = rate * (self.total - self.n)
        return f"{rate:.2f} s/frame, {el:.0f} s elapsed, ~{rem:.0f} s left"

    def update(self, k: int = 1) -> None:
        self.n += k
        if not self.enabled:
            return
        now = time.monotonic()
        if self.tty:
            w = 30
            done = int(w * self.n / self.total)
            self.stream.write(f"\r{self.desc} [{'#' * done}{'.' * (w - done)}] "
                              f"{self.n}/{self.total} ({self._eta()})")
            self.stream.flush()
        elif now - self._last >= self.every or self.n == self.total:
            self._last = now
            self.stream.write(f"{self.desc}: {self.n}/{self.total} frames ({self._eta()})\n")
            self.stream.flush()

    def close(self) -> None:
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()
