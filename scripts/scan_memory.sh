#!/usr/bin/env bash
# Re-scans the two fitted medium-memory keys (memory_loosening, memory_relax_time) on SandBot, as
# docs/results.md describes: phi 0.580, 0.600, 0.633 at omega 8, 16, 24 rad/s for each pair, with
# every other setting at its default. Prints each pair's speed table; about 4 min on 2 cores.
# Results under results/memory_scan/ (not committed).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT"
for loosening in 0.04 0.05 0.06; do
  for relax in 0.1 0.2 0.3; do
    out="results/memory_scan/loosening_${loosening}_relax_${relax}"
    echo "[terradyn scan] memory_loosening $loosening, memory_relax_time $relax s"
    ./build/bin/terradyn_sandbot --sweep --memory on --resume no --phi 0.580,0.600,0.633 \
      --omega 8,16,24 --trace_periods 0 \
      --config "memory_loosening=$loosening,memory_relax_time=$relax" --out "$out" \
      | grep -E "omega \(rad/s\)|phi = "
  done
done
