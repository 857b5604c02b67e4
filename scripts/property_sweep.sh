#!/usr/bin/env bash
# The passivity property tests with thousands of cases (the test command runs 120): prints the
# failures and writes results/reliability/property.csv (cases, failed, at rest, chains), which
# docs/reliability.md quotes. Usage: scripts/property_sweep.sh [cases] (default 5000; about a minute).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${TERRADYN_BUILD_DIR:-$ROOT/build}"
"$ROOT/scripts/setup.sh"
CASES="${1:-5000}"
mkdir -p "$ROOT/results/reliability"
LOG="$ROOT/results/reliability/property.log"
echo "[terradyn property] $CASES cases"
TERRADYN_PROPERTY_CASES="$CASES" TERRADYN_PLUGIN="$BUILD/lib/libterradyn.so" \
  "$BUILD/bin/property_test" > "$LOG" 2>&1 || true
grep -E "energy rose|jumped|finite" "$LOG" | cut -c1-240 || true
line=$(grep -E "^property cases" "$LOG")
echo "$line"
echo "cases,failed,at_rest,chains,above_1e-6" > "$ROOT/results/reliability/property.csv"
echo "$line" | sed -E 's/property cases ([0-9]+) \(at rest ([0-9]+), chains ([0-9]+)\): ([0-9]+) failed; ([0-9]+) rose.*/\1,\4,\2,\3,\5/' \
  >> "$ROOT/results/reliability/property.csv"
echo "Wrote results/reliability/property.csv"
