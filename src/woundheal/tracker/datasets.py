"""The tracker in the pipeline: which datasets a configured folder holds, with which options,
and the one call the Snakemake rule ``track_wound`` makes per dataset (docs/tracker.md,
"Pipeline").

The ``tracker:`` section of config/config.yaml::

    tracker:
      enabled: true
      data: src/woundheal/data/example_wound   # relative paths: from the repository root
      options: {bin: 1}                   # track_dataset keywords for every dataset
      datasets:                           # per dataset (= sub-folder name), from its README
        nu_scratchanalyseg_brightfield_bin2: {interval: 60, modality: brightfield}
      exclude: []

Every non-hidden sub-folder of ``data`` is one dataset, listed when the workflow is parsed (so a
new folder is a new job); ``datasets`` only adds options (entries for folders that ``data``
does not hold are unused, so one config can name the datasets of several data folders).
``input`` (a file or sub-folder inside the dataset folder) or ``frames`` (a list of ``"file"`` /
``"file[k]"`` entries, for a series split over several stacks) say what to read when it is not
the folder itself. The default ``data`` is the example shipped with the package
(:mod:`woundheal.tracker.example`). A ``data`` folder that does not exist is an error
(:class:`TrackerConfigError`, naming ``tracker/data`` and the path) unless the tracker is off
(``enabled: false``); an existing one without datasets gives no tracker jobs and a message.
"""
from __future__ import annotations

import json
import logging
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from .io import FRAME_PICK, IMAGE_EXTENSIONS

__all__ = ["TrackedDataset", "TrackerConfigError", "discover", "data_folder", "track_configured",
           "TRACK_KEYWORDS", "DATASET_KEYS", "NAME_PATTERN", "DEFAULT_DATA"]

log = logging.getLogger(__name__)

#: track_dataset keywords a config may give (globally under ``options`` or per dataset)
TRACK_KEYWORDS = ("pixel_size", "interval", "times", "channel", "bin", "overlays", "save_masks",
                  "modality", "texture_sigma", "window", "threshold", "refine", "debris",
                  "debris_contrast", "edge_offset", "seed_point", "max_hole", "dark_fraction")
#: keys of a ``datasets`` entry that select the input or label it (not track_dataset keywords)
DATASET_KEYS = ("input", "frames", "label", "skip")
#: dataset names become Snakemake wildcards and folder names under results/tracker/
NAME_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")
#: default ``tracker/data``, from the repository root: the example shipped with the package
#: (woundheal.tracker.example.example_data() is the same folder in an installed package)
DEFAULT_DATA = "src/woundheal/data/example_wound"


class TrackerConfigError(ValueError):
    """A ``tracker:`` setting that cannot work (the message names the key)."""


@dataclass(frozen=True)
class TrackedDataset:
    """One dataset to track: ``input`` is what :func:`track_dataset` reads (a path, or a list of
    ``"file"`` / ``"file[k]"`` paths), ``files`` every file it reads (the rule's inputs)."""

    name: str
    folder: str
    input: str | list
    files: list = field(default_factory=list)
    options: dict = field(default_factory=dict)
    label: str = ""

    def params(self) -> dict:
        """JSON-safe form for the rule's ``params``."""
        return {"name": self.name, "input": self.input, "options": self.options,
                "label": self.label or self.name}


def data_folder(tracker_config: Mapping | None, root) -> Path:
    """The configured data folder; a relative one is taken from ``root`` (the repository)."""
    import os

    p = Path(str((tracker_config or {}).get("data", DEFAULT_DATA))).expanduser()
    return p if p.is_absolute() else Path(os.path.normpath(Path(root).absolute() / p))


def _images(folder: Path) -> list[Path]:
    from .io import natural_key

    return sorted((p for p in folder.iterdir() if p.is_file() and not p.name.startswith(".")
                   and p.suffix.lower() in IMAGE_EXTENSIONS), key=lambda p: natural_key(p.name))


def _check_keys(where: str, d: Mapping, allowed) -> None:
    bad = sorted(set(d) - set(allowed))
    if bad:
        raise ValueError(f"config: {where}: unknown key(s) {', '.join(bad)}; valid: {', '.join(allowed)}")


def discover(tracker_config: Mapping | None, root, info: list | None = None,
             ) -> tuple[dict[str, TrackedDataset], list[str]]:
    """(``{name: TrackedDataset}``, messages) for the ``tracker:`` config section.

    Datasets are the sub-folders of the data folder (sorted by name), minus ``exclude`` and
    entries with ``skip: true``. Messages say why there are none or why one was left out; the
    workflow logs them. Unknown keys raise ValueError naming them (the schema catches them
    first in the workflow); a data folder that does not exist raises
    :class:`TrackerConfigError` naming ``tracker/data`` and the path (``enabled: false`` is the
    way to have no tracker). ``info``, if given, receives notes that are not problems: which
    datasets are tracked from where, and the ``datasets`` entries this data folder does not
    hold (the repository's config names those of the example and of ../shared).
    """
    cfg = dict(tracker_config or {})
    msgs: list[str] = []
    if not cfg.get("enabled", True):
        return {}, ["tracker: disabled (tracker/enabled: false): no tracker jobs, no S12 figure"]
    glob_opts = dict(cfg.get("options") or {})
    _check_keys("tracker/options", glob_opts, TRACK_KEYWORDS)
    per = dict(cfg.get("datasets") or {})
    for name, d in per.items():
        _check_keys(f"tracker/datasets/{name}", d or {}, TRACK_KEYWORDS + DATASET_KEYS)
    folder = data_folder(cfg, root)
    if not folder.is_dir():
        what = "is not a folder" if folder.exists() else "does not exist"
        raw = str(cfg.get("data", DEFAULT_DATA))
        raise TrackerConfigError(
            f"config: tracker/data: folder {folder} {what} (tracker/data = {raw!r}, relative "
            f"to {Path(root).absolute()}). Set tracker/data to a folder whose sub-folders are "
            f"the datasets (default: the shipped example, {DEFAULT_DATA}), or switch the tracker "
            "and S12 off with tracker/enabled: false")
    exclude = set(cfg.get("exclude") or [])
    found = sorted(p.name for p in folder.iterdir() if p.is_dir() and not p.name.startswith("."))
    unused = sorted(set(per) - set(found))
    out: dict[str, TrackedDataset] = {}
    for name in found:
        d = dict(per.get(name) or {})
        if name in exclude or d.get("skip"):
            msgs.append(f"tracker: {name} excluded by the config")
            continue
        if not NAME_PATTERN.match(name):
            msgs.append(f"tracker: {folder / name}: folder name not usable as a dataset name "
                        "(letters, digits, '_', '.', '-'); skipped")
            continue
        base = folder / name
        opts = {**glob_opts, **{k: v for k, v in d.items() if k in TRACK_KEYWORDS}}
        if d.get("frames"):
            entries = [str(x) for x in d["frames"]]
            files = []
            for e in entries:
                m = FRAME_PICK.match(e)
                files.append(str(base / (m["file"] if m else e)))
            inp = [str(base / e) for e in entries]
        elif d.get("input"):
            p = base / str(d["input"])
            inp = str(p)
            files = [str(x) for x in _images(p)] if p.is_dir() else [str(p)]
        else:
            inp = str(base)
            files = [str(x) for x in _images(base)]
            if not files:
                msgs.append(f"tracker: {base}: no images ({', '.join(IMAGE_EXTENSIONS)}); skipped")
                continue
        out[name] = TrackedDataset(name, str(base), inp, list(dict.fromkeys(files)), opts,
                                   str(d.get("label") or name))
    if not out:
        msgs.append(f"tracker: no datasets (sub-folders) in {folder}: no tracker jobs, no S12 figure")
    if info is not None:
        if out:
            info.append(f"tracker: {len(out)} dataset(s) from {folder} (tracker/data): "
                        f"{', '.join(out)}")
        if unused:
            info.append(f"tracker: tracker/datasets entries without a sub-folder there, not "
                        f"used: {', '.join(unused)}")
    return out, msgs


def track_configured(params: Mapping, out_dir) -> "xarray.Dataset":  # noqa: F821
    """What rule ``track_wound`` runs: :func:`woundheal.tracker.track_dataset` on one dataset
    (``params`` = :meth:`TrackedDataset.params`) into ``out_dir`` (replaced if it exists); logs
    the options and the fitted tau."""
    from .pipeline import track_dataset

    opts = dict(params.get("options") or {})
    for k in ("times", "seed_point"):
        if opts.get(k) is not None:
            opts[k] = [float(x) for x in opts[k]]
    if opts.get("seed_point") is not None:
        opts["seed_point"] = tuple(opts["seed_point"])
    log.info("tracking %s: input %s, options %s", params.get("name"), params["input"],
             json.dumps(opts, default=str))
    inp = params["input"]
    ds = track_dataset(list(inp) if isinstance(inp, (list, tuple)) else inp, out_dir,
                       overwrite=True, progress=False, **opts)
    log.info("%s: %d frames, tau = %s +- %s %s, A0 = %s %s", params.get("name"), ds.sizes["frame"],
             float(ds["tau"]), float(ds["tau_se"]), ds.attrs["time_units"], float(ds["A0"]),
             ds.attrs["area_units"])
    return ds
