import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))

from synthetic import make_trajectory  # noqa: E402


@pytest.fixture(scope="session")
def traj():
    """Closing circular wound, R0 = 15 um shrinking at 14 um/hr, crawling cells switching to
    purse-string one by one, Gaussian radial substrate field."""
    return make_trajectory()


@pytest.fixture(scope="session")
def traj_censored():
    return make_trajectory(t_max_min=30.0, displacement=None, with_substrate=False)


@pytest.fixture(scope="session")
def traj_nosub():
    return make_trajectory(with_substrate=False)
