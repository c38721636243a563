#!/usr/bin/env bash
# The paper-scale fields (issue 11): the `paper` preset's 20 train buildings (1,833 train
# viewpoints at seed 1) and its 6 val buildings, DINO extracted at grid 16 (19 GB, ~10 + 4.5 min
# on 2 cores). Base and aligned train side by side, one thread each, with the schedule the
# README's study chose: small steps of many viewpoints (POINTS=32 points of BV=4 viewpoints, 4,096
# triplets a step, a fresh point sample of every viewpoint each epoch of 1.9 M triplets), LR 1e-3,
# a checkpoint every 5 minutes and a validation loss (with the shuffled-query loss beside it)
# at every epoch end (and every VAL_EVERY steps when set) on VAL_VP seeded val viewpoints. It is a long run: run it again after a
# stop and both resume exactly where their checkpoints are (bit-identical to an uninterrupted
# run). EXPORT=1 writes the shipped float16 files and their logs into assets/fields/ from the
# current checkpoints.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/paper}
WORK=${WORK:-out/paper_fields}
EPOCHS=${EPOCHS:-40}
POINTS=${POINTS:-32}
LR=${LR:-1e-3}
BV=${BV:-4}
VAL_EVERY=${VAL_EVERY:-0}
VAL_VP=${VAL_VP:-8}
THREADS=${THREADS:-1}
EXPORT=${EXPORT:-0}
proreff=${PROREFF:-build/app/proreff}
[ -x "$proreff" ] || bash scripts/build.sh
if [ ! -f "$DATA/synthhouse.json" ]; then
  "$proreff" generate --preset paper --seed 1 --out "$DATA" --splits train val
fi
"$proreff" extract --data "$DATA" --encoder synth-dino --grid 16
mkdir -p "$WORK"

train() {  # name, extra flags
  local out="$WORK/$1.safetensors" resume=()
  [ -f "$WORK/$1.ckpt.safetensors" ] && resume=(--resume)
  "$proreff" train --data "$DATA" --out "$out" --epochs "$EPOCHS" --seed 1 --lr "$LR" \
    --points "$POINTS" --batch-viewpoints "$BV" --val-every "$VAL_EVERY" --val-viewpoints "$VAL_VP" \
    --checkpoint-minutes 5 --threads "$THREADS" "${resume[@]}" "${@:2}" \
    >>"$WORK/$1.out" 2>&1
}

if [ "$EXPORT" = 1 ]; then
  mkdir -p assets/fields
  for name in paper paper_base; do
    "$proreff" export-field "$WORK/$name.safetensors" --data "$DATA" \
      --out "assets/fields/$name.safetensors"
    cp "$WORK/$name.log.jsonl" "assets/fields/$name.log.jsonl"
  done
  exit 0
fi
train paper &
train paper_base --no-align &
wait
echo "done: $WORK/paper.safetensors and $WORK/paper_base.safetensors ($EPOCHS epochs)"
