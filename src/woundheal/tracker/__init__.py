"""Wound-area tracker for real microscopy time-lapses of closing wounds (S12 Fig).

``track_dataset(input, out_dir, pixel_size=None, interval=None, times=None, **options)`` is the
pipeline entry point (one call per dataset folder); ``woundheal track`` is its command line.
Modules: ``io`` (frames in, files out), ``segment`` (per-frame texture segmentation),
``track`` (following the wound), ``fit`` (exponential closure fit), ``overlay`` (pictures),
``synthetic`` (rendering frames with a known wound area, incl. simulator trajectories),
``pipeline`` (the above wired together). Method and parameter choices: docs/tracker.md.
"""
from .io import TrackerInputError, open_frames
from .pipeline import track_dataset, track_frames
from .track import TrackOptions, WoundTracker

__all__ = ["track_dataset", "track_frames", "TrackOptions", "WoundTracker", "TrackerInputError",
           "open_frames", "render_trajectory_frames"]


def __getattr__(name):
    # the renderer is only needed for validation; keep `import woundheal.tracker` light
    if name == "render_trajectory_frames":
        from .synthetic import render_trajectory_frames

        return render_trajectory_frames
    raise AttributeError(name)
