#!/usr/bin/env bash
# The main job on the embedded default world: installs what is missing, builds, generates the
# default SynthHouse world, extracts its feature clouds, takes the shipped fields (or trains them
# when they no longer fit the world), evaluates them, and renders the figures headlessly.
# Re-running reuses what is already there. DATA and OUT can be overridden from the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/default}
OUT=${OUT:-out}
bash scripts/build.sh
proreff=build/app/proreff
started=$SECONDS
if [ ! -f "$DATA/synthhouse.json" ]; then
  "$proreff" generate --preset default --seed 1 --out "$DATA"
fi
# DINO at a 16 x 16 grid (DINOv2 at 224 px) keeps the real-size test houses at ~4.4 GB.
"$proreff" extract --data "$DATA" --encoder synth-dino --grid 16
"$proreff" extract --data "$DATA" --encoder synth-clip
"$proreff" info "$DATA"
test_scans=$(paste -sd, "$DATA/scenes_test.txt")

# How the stand-in encoders are fooled on the test houses, and how their language prior agrees
# with the generator (README, "Calibration").
mkdir -p "$OUT"
"$proreff" calibration --data "$DATA" --grid 16 --scans "$test_scans" --rooms prior \
  --max-images 1500 --spins 90 --markdown "$OUT/calibration.md" --json "$OUT/calibration.json" \
  > /dev/null

# The fields: shipped in assets/fields/ for the default world; trained here otherwise.
MODEL=assets/fields/default.safetensors
BASE=assets/fields/default_base.safetensors
if ! "$proreff" field-info "$MODEL" --data "$DATA" || ! "$proreff" field-info "$BASE" --data "$DATA"; then
  echo "The shipped fields do not fit $DATA: training them here (about 6 minutes on 2 cores)."
  MODEL=$OUT/fields/default.safetensors
  BASE=$OUT/fields/default_base.safetensors
  mkdir -p "$OUT/fields"
  schedule=(--seed 1 --lr 1e-3 --points 32 --batch-viewpoints 4 --val-viewpoints 8 --val-points 100)
  [ -f "$MODEL" ] || "$proreff" train --data "$DATA" --out "$MODEL" --epochs 40 "${schedule[@]}"
  [ -f "$BASE" ] || "$proreff" train --data "$DATA" --out "$BASE" --epochs 62 "${schedule[@]}" \
    --no-align
fi

test_scan=$(head -n 1 "$DATA/scenes_test.txt")
FIG=$OUT/figures
"$proreff" figures --data "$DATA" --scan "$test_scan" --query kettle --out "$FIG"

# The predictive evaluation of the fields (issue 3) and its figures.
"$proreff" eval-field --data "$DATA" --model "$MODEL" --base "$BASE" --viewpoints 8 \
  --out "$OUT/eval/report.json"
"$proreff" figures --eval "$OUT/eval/report.json" --out "$FIG"
"$proreff" figures --data "$DATA" --model "$MODEL" --base "$BASE" --qualitative --out "$FIG"
"$proreff" figures --umap --data "$DATA" --model "$MODEL" --base "$BASE" --out "$FIG"

# The search benchmark on the default world's three test houses, 5 challenges each.
[ -f "$OUT/challenges.json" ] ||
  "$proreff" challenges --data "$DATA" --split test --seed 1 --out "$OUT/challenges.json"
"$proreff" search --data "$DATA" --challenges "$OUT/challenges.json" \
  --agents random,bfs,dfs,cow,qf-clip,qf-dino,proreff,proreff-blind,proreff-nofield \
  --model "$MODEL" --seed 1 --out "$OUT/runs"

# The studio: a window when there is a display, otherwise a headless screenshot.
printf 'query kettle\nscreenshot %s\n' "$FIG/studio_kettle.png" > "$OUT/studio_script.txt"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -z "${CI:-}" ]; then
  "$proreff" view --data "$DATA" --scan "$test_scan" --model "$MODEL" --base "$BASE" --runs "$OUT/runs"
else
  "$proreff" view --data "$DATA" --scan "$test_scan" --script "$OUT/studio_script.txt"
  echo
  echo "No display: the studio rendered headlessly."
fi
echo
echo "Figures are in $FIG/ (building_overview.png, feature_pca.png, similarity_kettle.png,"
echo "  eval_cosine_distributions.png, eval_distance_bars.png, eval_qualitative.png, studio_kettle.png)."
echo "Evaluation report: $OUT/eval/report.md; search tables: $OUT/runs/table.md;"
echo "  calibration: $OUT/calibration.md."
echo "Fields: $MODEL (aligned) and $BASE (base)."
echo "Main job: $((SECONDS - started)) s after the build; disk: $(du -sh "$DATA" | cut -f1) in $DATA," \
  "$(du -sh "$OUT" | cut -f1) in $OUT."
