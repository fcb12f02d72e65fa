"""Shared fixtures for the wound-tracker tests."""
from __future__ import annotations

import pytest

from woundheal.tracker.validation import shared_data_dir

WOUND_IMAGES = shared_data_dir() / "wound_images"


@pytest.fixture(scope="session")
def wound_images():
    """The real image folder (../shared/data/wound_images or $WOUNDHEAL_SHARED_DATA)."""
    if not WOUND_IMAGES.is_dir():
        pytest.skip(f"real wound images not found at {WOUND_IMAGES} "
                    "(set WOUNDHEAL_SHARED_DATA to the shared data folder)")
    return WOUND_IMAGES


@pytest.fixture(scope="session")
def small_series():
    """A small, fast synthetic brightfield series (FOV 140 um at 0.7 um/px, 4 frames)."""
    from woundheal.tracker.validation import synthetic_case

    return synthetic_case("ellipse", "brightfield", noise=0.02, seed=5, pixel_size=0.7,
                          fov=140.0, size=40.0, times=[0, 30, 60, 90])


def _no_leftovers(parent, name):
    return not any(p.name == name or p.name.startswith(f".{name}.") for p in parent.iterdir())


@pytest.fixture
def no_leftovers():
    """no_leftovers(parent, name): True if nothing named like the output folder (final or
    temporary) exists in ``parent``."""
    return _no_leftovers
