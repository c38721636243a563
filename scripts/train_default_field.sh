#!/usr/bin/env bash
# The commands that made the shipped fields in assets/fields/: the aligned field (with its
# alignment network) and the base field, trained by this code on the default SynthHouse world
# (`proreff generate --preset default --seed 1`), exported as float16 and stamped with the world
# and encoder fingerprints that tests/core/shipped_field_test.cpp checks. Base and aligned are
# trained alike (perturbation + one random rotation per viewpoint). About 20 + 18 minutes on a
# quiet 2-core machine. DATA and EPOCHS can be overridden from the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/default}
EPOCHS=${EPOCHS:-8}
WORK=${WORK:-out/fields}
proreff=build/app/proreff
bash scripts/build.sh
if [ ! -f "$DATA/synthhouse.json" ]; then
  "$proreff" generate --preset default --seed 1 --out "$DATA"
fi
"$proreff" extract --data "$DATA" --encoder synth-dino --grid 16
mkdir -p "$WORK" assets/fields
"$proreff" train --data "$DATA" --out "$WORK/default.safetensors" --epochs "$EPOCHS" --seed 1
"$proreff" train --data "$DATA" --out "$WORK/default_base.safetensors" --epochs "$EPOCHS" --seed 1 \
  --no-align
"$proreff" export-field "$WORK/default.safetensors" --data "$DATA" \
  --out assets/fields/default.safetensors
"$proreff" export-field "$WORK/default_base.safetensors" --data "$DATA" \
  --out assets/fields/default_base.safetensors
cp "$WORK/default.log.jsonl" assets/fields/default.log.jsonl
cp "$WORK/default_base.log.jsonl" assets/fields/default_base.log.jsonl
