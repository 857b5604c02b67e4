#!/usr/bin/env bash
# One-stop set-up: Debian packages, the project-local Python environment, the CMake build.
# Idempotent: a second run only checks. Sourced by demo.sh and test.sh; can be run alone.
#   TERRADYN_BUILD_DIR  build folder (default: build)
#   TERRADYN_WERROR     ON to build with -Werror (test.sh sets it)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${TERRADYN_BUILD_DIR:-$ROOT/build}"
VENV="$ROOT/.venv"
WERROR="${TERRADYN_WERROR:-OFF}"

say() { printf '[terradyn setup] %s\n' "$*"; }

# --- 1. Debian packages -----------------------------------------------------------------------
missing=()
while read -r pkg; do
  [[ -z "$pkg" || "$pkg" == \#* ]] && continue
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done < "$ROOT/scripts/debian-packages.txt"
if ((${#missing[@]})); then
  say "installing Debian packages: ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { say "error: need root or sudo to install ${missing[*]}"; exit 1; }
    SUDO="sudo"
  fi
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
else
  say "Debian packages: all present"
fi

# --- 2. Python environment with the pinned mujoco wheel ---------------------------------------
stamp="$VENV/.requirements.sha256"
want="$(sha256sum "$ROOT/requirements.txt" | cut -d' ' -f1)"
if [[ ! -x "$VENV/bin/python" ]]; then
  say "creating Python environment in .venv"
  python3 -m venv "$VENV"
fi
if [[ ! -f "$stamp" || "$(cat "$stamp")" != "$want" ]]; then
  say "installing Python packages from requirements.txt (mujoco, matplotlib, pytest)"
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r "$ROOT/requirements.txt"
  echo "$want" > "$stamp"
else
  say "Python environment: up to date ($("$VENV/bin/python" -c 'import mujoco; print("mujoco", mujoco.__version__)'))"
fi

# --- 3. CMake build ---------------------------------------------------------------------------
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]] || \
   ! grep -q "^TERRADYN_WERROR:BOOL=$WERROR$" "$BUILD_DIR/CMakeCache.txt"; then
  mkdir -p "$BUILD_DIR"
  say "configuring CMake in ${BUILD_DIR#"$ROOT"/} (TERRADYN_WERROR=$WERROR)"
  cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DTERRADYN_WERROR="$WERROR" \
    -DTERRADYN_PYTHON="$VENV/bin/python" > "$BUILD_DIR/configure.log" 2>&1 || {
      cat "$BUILD_DIR/configure.log"; exit 1; }
  grep -E "^-- terradyn:" "$BUILD_DIR/configure.log" || true
fi
say "building (cmake --build, $(nproc) jobs)"
set +e
cmake --build "$BUILD_DIR" -j "$(nproc)" 2>&1 | tee "$BUILD_DIR/build.log" | \
  grep --line-buffered -E "Linking|error|warning"
status=${PIPESTATUS[0]}
set -e
if [[ $status -ne 0 ]]; then say "error: build failed (log: ${BUILD_DIR#"$ROOT"/}/build.log)"; exit 1; fi
say "ready"
