#!/usr/bin/env bash
# The sensitivity study (README, "Sensitivity to the world's confusion"): the paper-preset
# benchmark (7 agents, 5 challenges in each of the 20 test buildings) on worlds that differ only in
# one encoder knob of DATA/synthhouse.json, at three levels of each knob, and the figure of every
# agent's SPL against each knob (proreff figures --sensitivity). It measures how much each agent's
# rank depends on how clean the features are; the world's defaults are never picked from it.
# The field is the shipped default-world field for every world (--allow-foreign-field): it was
# trained on the default knobs, so off-default worlds also test it on features it has not seen.
#
# Each world is generated (test split only), extracted, searched and then deleted (KEEP=1 keeps
# it): one world of the paper test split is ~25 GB at the grids used here. About 12 minutes a
# world on 2 cores. Re-running skips the worlds whose run folder is complete.
# Overridable: PRESET, SEED, WORK, MODEL, NOISE (levels), PRIOR (levels), AGENTS, KEEP, PROREFF
# (the binary).
set -euo pipefail
cd "$(dirname "$0")/.."
PRESET=${PRESET:-paper}
SEED=${SEED:-1}
WORK=${WORK:-out/sensitivity}
MODEL=${MODEL:-assets/fields/default.safetensors}
NOISE=${NOISE:-"1 0.5 2"}  # the default world first: the challenges are made on it
PRIOR=${PRIOR:-"0 1 2"}
AGENTS=${AGENTS:-random,bfs,dfs,cow,qf-clip,qf-dino,proreff,proreff-blind,proreff-nofield}
KEEP=${KEEP:-0}
proreff=${PROREFF:-build/app/proreff}
bash scripts/build.sh >/dev/null

worlds=()
for n in $NOISE; do worlds+=("noise-$n:$n:1"); done
for p in $PRIOR; do [ "$p" = 1 ] || worlds+=("prior-$p:1:$p"); done

challenges=$WORK/challenges.json
mkdir -p "$WORK/runs"
for entry in "${worlds[@]}"; do
  IFS=: read -r name noise prior <<<"$entry"
  run=$WORK/runs/$name
  if [ -f "$run/table.json" ] && [ -f "$run/done" ]; then
    echo "sensitivity: $name done"
    continue
  fi
  data=$WORK/data/$name
  echo "sensitivity: world $name (encoder noise x$noise, prior strength $prior)"
  [ -f "$data/synthhouse.json" ] ||
    "$proreff" generate --preset "$PRESET" --seed "$SEED" --splits test \
      --encoder-noise "$noise" --prior-strength "$prior" --out "$data"
  "$proreff" extract --data "$data" --encoder synth-dino --grid 16
  "$proreff" extract --data "$data" --encoder synth-clip
  # One challenge file for every world: the knobs do not move objects or viewpoints.
  [ -f "$challenges" ] ||
    "$proreff" challenges --data "$data" --split test --seed "$SEED" --out "$challenges"
  "$proreff" search --data "$data" --challenges "$challenges" --agents "$AGENTS" \
    --model "$MODEL" --allow-foreign-field --seed 1 --out "$run"
  touch "$run/done"
  [ "$KEEP" = 1 ] || rm -rf "$data"
done
"$proreff" figures --sensitivity "$WORK"/runs/* --out "$WORK"
echo "Sensitivity figure: $WORK/sensitivity.png; runs in $WORK/runs/."
