#!/usr/bin/env bash
# Partition plans for the preliminary arena (docs/PLAN_FORMAT.md): plan.json, plan.geojson and a
# picture for each method, then one with rocks, and a short check of the outputs with python3.
# Usage: examples/plan-prelim.sh [SWARMPLAN_BINARY] [OUTPUT_DIR]
set -euo pipefail
BIN=${1:-build/apps/swarmplan}
OUT=${2:-plans}
mkdir -p "$OUT"

for method in strips sectors balanced; do
  "$BIN" partition --field swarmathon-prelim --method "$method" \
    --out "$OUT/prelim-$method.json" --geojson "$OUT/prelim-$method.geojson" \
    --picture "$OUT/prelim-$method.png"
done

# Six rocks placed by seed 4, four rovers, outward spirals, drawn as SVG.
"$BIN" partition --field swarmathon-prelim-rocks --seed 4 --rovers 4 --method balanced \
  --pattern spiral-out --out "$OUT/rocks.json" --geojson "$OUT/rocks.geojson" --picture "$OUT/rocks.svg"

# Strips swept east-west (heading 0 degrees) with a 0.5 m swath on the final arena.
"$BIN" partition --field swarmathon-final --method strips --heading 0 --swath 0.5 \
  --out "$OUT/final-strips.json" --picture "$OUT/final-strips.png"

python3 - "$OUT" <<'PY'
import glob, json, sys
for name in sorted(glob.glob(sys.argv[1] + "/*.json")):
    p = json.load(open(name))
    c = p["certificate"]
    print("%-28s %-8s N=%d  area imbalance %5.2f %%  work imbalance %5.2f %%  min covered %5.1f %%"
          % (name.split("/")[-1], p["method"], p["rovers"], c["area_imbalance_percent"],
             c["work_imbalance_percent"],
             100 * min(part["path"]["covered_fraction"] for part in p["parts"])))
PY
