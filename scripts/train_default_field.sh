#!/usr/bin/env bash
# The commands that made the shipped default-world fields in assets/fields/: the aligned field
# (with its alignment network) and the base field, trained by this code on the default SynthHouse
# world (`proreff generate --preset default --seed 1`) with the schedule of the README's training
# study (32 points of 4 viewpoints a step, lr 1e-3, perturbation + one random rotation per
# viewpoint for both), validated on 8 seeded val viewpoints at N = 100 at every epoch end, then
# exported as float16 and stamped with the world and encoder fingerprints that
# tests/core/shipped_field_test.cpp checks. The val losses flatten after ~1.6 M triplets (25
# epochs) while the train loss keeps falling (62 train viewpoints): aligned stops at epoch 40,
# the val minimum of a first run (it rose from -1.03 to -0.79 by epoch 57), base at epoch 62
# (flat at -0.37 to -0.38 from epoch 28). Aligned trains on 2 threads, base on 1, as the
# shipped files were (the thread count changes the float sums). About 4 + 5 minutes on 2 cores.
# DATA, WORK, EPOCHS_ALIGNED and EPOCHS_BASE can be overridden from the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/default}
EPOCHS_ALIGNED=${EPOCHS_ALIGNED:-40}
EPOCHS_BASE=${EPOCHS_BASE:-62}
WORK=${WORK:-out/fields}
proreff=build/app/proreff
bash scripts/build.sh
if [ ! -f "$DATA/synthhouse.json" ]; then
  "$proreff" generate --preset default --seed 1 --out "$DATA"
fi
"$proreff" extract --data "$DATA" --encoder synth-dino --grid 16
mkdir -p "$WORK" assets/fields
schedule=(--seed 1 --lr 1e-3 --points 32 --batch-viewpoints 4 --val-viewpoints 8 --val-points 100
  --checkpoint-minutes 5)
resume() { [ -f "$WORK/$1.ckpt.safetensors" ] && echo --resume || true; }
"$proreff" train --data "$DATA" --out "$WORK/default.safetensors" --epochs "$EPOCHS_ALIGNED" \
  "${schedule[@]}" --threads 2 $(resume default)
"$proreff" train --data "$DATA" --out "$WORK/default_base.safetensors" --epochs "$EPOCHS_BASE" \
  "${schedule[@]}" --threads 1 --no-align $(resume default_base)
for name in default default_base; do
  "$proreff" export-field "$WORK/$name.safetensors" --data "$DATA" \
    --out "assets/fields/$name.safetensors"
  cp "$WORK/$name.log.jsonl" "assets/fields/$name.log.jsonl"
done
