"""Tests of the installed Python package terradyn (scripts/package.sh installs it into build/pyenv;
scripts/test.sh runs these there). They import `terradyn` from site-packages, never from the
source tree, and need no CMake build."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(os.environ.get("TERRADYN_ROOT", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT
