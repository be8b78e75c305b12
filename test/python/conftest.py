"""Finds the build: LC3SIM_BUILD_DIR (default build/ of the source tree) holds the lc3sim
executable and python/lc3sim, the package as built (README, "lc3sim from Python")."""
import os
import pathlib
import sys

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
BUILD_DIR = pathlib.Path(os.environ.get("LC3SIM_BUILD_DIR", SOURCE_DIR / "build")).resolve()
if "lc3sim" not in sys.modules and not os.environ.get("LC3SIM_TEST_INSTALLED"):
    sys.path.insert(0, str(BUILD_DIR / "python"))


@pytest.fixture(scope="session")
def lc3sim_cli():
    return str(BUILD_DIR / "lc3sim")


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="module")
def ur10():
    """The built-in UR10's chain base_link → tool0, with its limits.yaml."""
    import lc3sim
    return lc3sim.load_chain("ur10", "base_link", "tool0")
