#!/usr/bin/env bash
# Runs every test: set-up (if needed, building with -Werror), then ctest (C++ core and plugin
# tests, and the Python test against the pinned mujoco wheel).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TERRADYN_WERROR=ON "$ROOT/scripts/setup.sh"
echo "[terradyn test] running ctest"
ctest --test-dir "$ROOT/build" --output-on-failure -j "$(nproc)"
