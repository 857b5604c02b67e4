#!/usr/bin/env bash
# The main job: set-up (if needed), then the penetration experiment of the seed paper's Fig. 1C on
# the embedded default scene. Prints the measured force law next to the paper's; writes CSV and a
# PNG plot under results/penetration/.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT"
echo "[terradyn demo] running build/bin/terradyn_penetration"
./build/bin/terradyn_penetration --out results/penetration "$@"
.venv/bin/python scripts/plot_penetration.py results/penetration
