"""Wound-area tracker for real microscopy time-lapses of closing wounds (S12 Fig).

``track_dataset(input, out_dir, pixel_size=None, interval=None, times=None, **options)`` is the
pipeline entry point (one call per dataset folder); ``woundheal track`` is its command line.
Modules: ``io`` (frames in, files out), ``segment`` (per-frame texture segmentation),
``track`` (following the wound), ``fit`` (exponential closure fit), ``overlay`` (pictures),
``synthetic`` (rendering frames with a known wound area, incl. simulator trajectories),
``pipeline`` (the above wired together), ``datasets`` (the Snakemake side: datasets of a
configured folder, the rule's call), ``example`` (the shipped example time-lapse:
``example_dataset()``). Method and parameter choices: docs/tracker.md.
"""
__all__ = ["track_dataset", "track_frames", "TrackOptions", "WoundTracker", "TrackerInputError",
           "open_frames", "render_trajectory_frames", "example_data", "example_dataset"]

# Lazy: `import woundheal.tracker.datasets` (the workflow, at parse time) and
# `woundheal.tracker.fit` (the S12 figure) must not pay for scipy.ndimage / scikit-image.
_WHERE = {"track_dataset": "pipeline", "track_frames": "pipeline", "TrackOptions": "track",
          "WoundTracker": "track", "TrackerInputError": "io", "open_frames": "io",
          "render_trajectory_frames": "synthetic", "example_data": "example",
          "example_dataset": "example"}


def __getattr__(name):
    if name in _WHERE:
        import importlib

        return getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
