#!/usr/bin/env bash
# Regenerates docs/: runs the experiments, copies the figures that matter into docs/figures/ and
# rewrites docs/results.md from the results' CSV files.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT"
./build/bin/terradyn_penetration --out results/penetration
.venv/bin/python scripts/plot_penetration.py results/penetration --docs docs/figures
./build/bin/terradyn_lift --out results/lift
.venv/bin/python scripts/plot_lift.py results/lift --docs docs/figures
./build/bin/terradyn_convergence --out results/convergence
.venv/bin/python scripts/plot_convergence.py results/convergence --docs docs/figures
.venv/bin/python scripts/write_results.py results docs/results.md
