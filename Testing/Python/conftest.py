# SPDX-License-Identifier: AGPL-3.0-or-later
"""Shared fixtures: data paths handed over by ctest through the environment."""
import os
import pathlib

import pytest


def _path_from_env(name):
    value = os.environ.get(name)
    if not value:
        pytest.skip(f"{name} is not set (run through ctest)")
    return pathlib.Path(value)


@pytest.fixture
def mesh_dir():
    return _path_from_env("CROSSVOL_TEST_MESH_DIR")


@pytest.fixture
def example_dir():
    return _path_from_env("CROSSVOL_EXAMPLE_DATA_DIR")


@pytest.fixture
def cli():
    return str(_path_from_env("CROSSVOL_CLI"))
