"""Atomic file writes: every output of the package (trajectories, summaries, figures, reports,
cached tissues, tracker results) goes to a temporary name beside its target and is renamed, so
a crash or a killed job never leaves a half-written file under the real name."""
from __future__ import annotations

import os
import socket
from pathlib import Path
from typing import Callable


def atomic_write(path, writer: Callable[[Path], None]) -> Path:
    """Call ``writer(tmp_path)`` and rename the result to ``path`` (parents created). The
    temporary name keeps the extension (writers pick the format from it) and carries host and
    pid (unique on a file system shared by cluster nodes); it is removed if the writer fails."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.stem}.tmp-{socket.gethostname()}-{os.getpid()}{path.suffix}")
    try:
        writer(tmp)
        os.replace(tmp, path)
    except BaseException:
        if tmp.exists():
            tmp.unlink()
        raise
    return path


def write_json(obj, path) -> Path:
    """``obj`` as indented JSON at ``path``, atomically (numpy scalars and arrays as numbers
    and lists)."""
    import json

    def default(o):
        if hasattr(o, "tolist"):     # numpy scalar or array
            return o.tolist()
        raise TypeError(f"{type(o).__name__} is not JSON serialisable")

    text = json.dumps(obj, indent=1, default=default)
    return atomic_write(path, lambda tmp: Path(tmp).write_text(text))
