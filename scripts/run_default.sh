#!/usr/bin/env bash
# The main job on the embedded default world: installs what is missing, builds, generates the
# default SynthHouse world, extracts its feature clouds, and renders the figures headlessly.
# (The studio and field training arrive with their issues; with a display this will open it.)
# Re-running reuses what is already there. DATA and OUT can be overridden from the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/default}
OUT=${OUT:-out/figures}
bash scripts/build.sh
proreff=build/app/proreff
if [ ! -f "$DATA/synthhouse.json" ]; then
  "$proreff" generate --preset default --seed 1 --out "$DATA"
fi
"$proreff" extract --data "$DATA"
"$proreff" info "$DATA"
test_scan=$(head -n 1 "$DATA/scenes_test.txt")
"$proreff" figures --data "$DATA" --scan "$test_scan" --query kettle --out "$OUT"
echo
echo "Figures are in $OUT/ (building_overview.png, feature_pca.png, similarity_kettle.png)."
