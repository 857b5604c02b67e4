#!/usr/bin/env bash
# Runs every test: set-up (if needed), a build with -Werror in build/werror (apart from the
# demo's build/, so that switching between the two commands never rebuilds everything), then ctest
# (C++ core and plugin tests, style, and the Python test against the pinned mujoco wheel), then the
# Python package installed into build/pyenv and its tests (scripts/package.sh, tests/package).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export TERRADYN_BUILD_DIR="$ROOT/build/werror"
TERRADYN_WERROR=ON "$ROOT/scripts/setup.sh"
echo "[terradyn test] running ctest"
ctest --test-dir "$TERRADYN_BUILD_DIR" --output-on-failure -j "$(nproc)"
# The Python package: `pip install ".[gym,ray]"` into a fresh build/pyenv (skipped when up to date),
# then its tests there, against the installed package (tests/package).
"$ROOT/scripts/package.sh"
echo "[terradyn test] running the package's tests in build/pyenv"
cd "$ROOT" && TERRADYN_ROOT="$ROOT" MUJOCO_GL=egl build/pyenv/bin/python -m pytest -q -p no:cacheprovider tests/package
