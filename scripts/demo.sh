#!/usr/bin/env bash
# The main job: set-up (if needed), then (1) the penetration experiment of the seed paper's
# Fig. 1C on the embedded default scene, printing the measured force law next to the paper's and
# writing CSV and a PNG plot under results/penetration/; (2) SandBot walking on loosely and
# closely packed poppy seeds (Fig. 2B), printing the two speeds and their ratio, without and with
# medium memory (the loose bed collapses to swimming with it), then rendering
# both walks with memory one after the other into results/sandbot/demo.mp4 (2.5 s each) and a
# still.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
cd "$ROOT"
echo "[terradyn demo] running build/bin/terradyn_penetration"
./build/bin/terradyn_penetration --out results/penetration
.venv/bin/python scripts/plot_penetration.py results/penetration
echo "[terradyn demo] running build/bin/terradyn_sandbot --demo"
./build/bin/terradyn_sandbot --demo --out results/sandbot
echo "[terradyn demo] running build/bin/terradyn_sandbot --demo --memory on (medium memory)"
./build/bin/terradyn_sandbot --demo --memory on --out results/sandbot_memory
echo "[terradyn demo] rendering SandBot with memory (off-screen, EGL):" \
  "terradyn_sandbot --demo --memory on --video ..."
./build/bin/terradyn_sandbot --demo --memory on --out results/sandbot_memory --threads 1 \
  --video results/sandbot/demo.mp4 --still results/sandbot/demo.png --size 640x480 \
  --fps 20 --window 0.5:3 --quality fast > results/sandbot_memory/render.log 2>&1 || {
    cat results/sandbot_memory/render.log; exit 1; }
echo "[terradyn demo] SandBot video with memory (phi 0.58 then 0.63, 2.5 s each, 640x480, 20 fps):" \
  "$ROOT/results/sandbot/demo.mp4"
echo "[terradyn demo] SandBot still (phi 0.58 at t = 0.5 s): $ROOT/results/sandbot/demo.png"
