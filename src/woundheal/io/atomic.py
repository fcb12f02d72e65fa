"""Atomic file writes: every output of the package (trajectories, summaries, figures, reports,
cached tissues, tracker results) goes to a temporary name beside its target and is renamed, so
a crash or a killed job never leaves a half-written file under the real name."""
from __future__ import annotations

import os
import socket
import tempfile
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


def output_problem(path) -> str | None:
    """Why :func:`atomic_write` could not write ``path``, or None: checked before a command
    computes anything, so that a long run does not end in a PermissionError. ``path`` must not be
    a folder, and its nearest existing ancestor (the missing folders are created on writing) must
    be a folder in which a file can be created (tried: a probe file is made and removed)."""
    path = Path(path)
    try:
        if path.is_dir():
            return f"{path}: is a folder, not a file name"
        folder = path.parent
        while not folder.exists():
            folder = folder.parent
        if not folder.is_dir():
            return f"{path}: {folder} is not a folder"
        fd, probe = tempfile.mkstemp(prefix=f".{path.name}.probe-", dir=folder)
    except OSError as e:
        return f"{path}: cannot write there ({e.strerror or e})"
    os.close(fd)
    os.unlink(probe)
    return None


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
