#!/usr/bin/env bash
# Runs every test: set-up (if needed), a build with -Werror in build/werror (apart from the
# demo's build/, so that switching between the two commands never rebuilds everything), then ctest
# (C++ core and plugin tests, style, and the Python test against the pinned mujoco wheel).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export TERRADYN_BUILD_DIR="$ROOT/build/werror"
TERRADYN_WERROR=ON "$ROOT/scripts/setup.sh"
echo "[terradyn test] running ctest"
ctest --test-dir "$TERRADYN_BUILD_DIR" --output-on-failure -j "$(nproc)"
