#!/usr/bin/env bash
# The main job: set-up (if needed), then (1) the penetration experiment of the seed paper's
# Fig. 1C on the embedded default scene, printing the measured force law next to the paper's and
# writing CSV and a PNG plot under results/penetration/; (2) SandBot walking on loosely and
# closely packed poppy seeds (Fig. 2B), printing the two speeds and their ratio.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT"
echo "[terradyn demo] running build/bin/terradyn_penetration"
./build/bin/terradyn_penetration --out results/penetration
.venv/bin/python scripts/plot_penetration.py results/penetration
echo "[terradyn demo] running build/bin/terradyn_sandbot --demo"
./build/bin/terradyn_sandbot --demo --out results/sandbot
