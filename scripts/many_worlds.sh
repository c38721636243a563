#!/usr/bin/env bash
# Table I over many worlds (issue 23, item 1): for each world seed of the `paper` preset, its 20
# test buildings are generated, DINO (grid 16) and CLIP extracted, 100 challenges made, every agent,
# control and ceiling run at the run seeds, the world's own table written; then its clouds are
# deleted (KEEP_CLOUDS=1 keeps them) and its episodes kept, so the disk holds one world at a time
# (~25 GB). The fields were trained on world 1's train split: other worlds run them with
# --allow-foreign-field, which the tables say. Last, `report --worlds` pools every finished world
# with the hierarchical bootstrap (worlds, then challenges within each) and writes the per-world
# table, and `decisions` the floor analysis per world and pooled. Resumable: a finished world has WORK/world-S/done and is skipped; an unfinished one resumes
# where it stopped (generate, extract and search skip what is done). A job array shards it by world:
# WORLDS=$SLURM_ARRAY_TASK_ID POOL=0 bash scripts/many_worlds.sh, then POOL_ONLY=1 once at the end.
# The ceiling proreff-empirical needs world 1's train split extracted (TRAIN_DATA, made here once
# unless it exists) and its table (WORK/empirical.safetensors, `proreff ceiling`).
# Overridable: WORLDS, DATA_ROOT, WORK, MODEL, SEEDS, AGENTS, THREADS, KEEP_CLOUDS, POOL,
# POOL_ONLY, TRAIN_DATA, PROREFF (the binary), SEARCH_FLAGS (extra search options).
set -euo pipefail
cd "${REPO:-$(dirname "$0")/..}"
WORLDS=${WORLDS:-1,3,4,5,6,7}
DATA_ROOT=${DATA_ROOT:-data/worlds}
WORK=${WORK:-out/many_worlds}
MODEL=${MODEL:-assets/fields/paper.safetensors}
SEEDS=${SEEDS:-1,2,3}
AGENTS=${AGENTS:-random,bfs,dfs,cow,qf-clip,qf-dino,proreff,proreff-blind,proreff-nofield,proreff-empirical,proreff-gt}
THREADS=${THREADS:-2}
TRAIN_DATA=${TRAIN_DATA:-$DATA_ROOT/paper-1-train}
SEARCH_FLAGS=${SEARCH_FLAGS:-}
proreff=${PROREFF:-build/app/proreff}
[ -x "$proreff" ] || bash scripts/build.sh
mkdir -p "$WORK"
log() { echo "[many-worlds $(date +%H:%M:%S)] $*"; }

empirical=$WORK/empirical.safetensors
if [[ ",$AGENTS," == *",proreff-empirical,"* && ! -f "$empirical" && "${POOL_ONLY:-0}" != 1 ]]; then
  log "the empirical ceiling's table from world 1's train split ($TRAIN_DATA)"
  [ -f "$TRAIN_DATA/synthhouse.json" ] ||
    "$proreff" generate --preset paper --seed 1 --splits train --out "$TRAIN_DATA"
  "$proreff" extract --data "$TRAIN_DATA" --encoder synth-dino --grid 16
  "$proreff" ceiling --data "$TRAIN_DATA" --split train --out "$empirical"
fi

if [ "${POOL_ONLY:-0}" != 1 ]; then
  IFS=, read -ra worlds <<<"$WORLDS"
  for s in "${worlds[@]}"; do
    w=$WORK/world-$s
    data=$DATA_ROOT/paper-$s
    [ -f "$w/done" ] && { log "world $s: done before, skipped"; continue; }
    mkdir -p "$w"
    log "world $s: generate"
    [ -f "$data/synthhouse.json" ] ||
      "$proreff" generate --preset paper --seed "$s" --splits test --out "$data"
    log "world $s: extract"
    "$proreff" extract --data "$data" --encoder synth-dino --grid 16
    "$proreff" extract --data "$data" --encoder synth-clip
    [ -f "$w/challenges.json" ] ||
      "$proreff" challenges --data "$data" --split test --seed 1 --out "$w/challenges.json"
    foreign=()
    [ "$s" = 1 ] || foreign=(--allow-foreign-field)
    ceiling=()
    [[ ",$AGENTS," == *",proreff-empirical,"* ]] && ceiling=(--empirical "$empirical")
    log "world $s: search ($AGENTS, seeds $SEEDS)"
    # shellcheck disable=SC2086
    "$proreff" search --data "$data" --challenges "$w/challenges.json" --agents "$AGENTS" \
      --model "$MODEL" "${foreign[@]}" "${ceiling[@]}" --seeds "$SEEDS" --threads "$THREADS" \
      --out "$w/runs" $SEARCH_FLAGS
    "$proreff" report "$w/runs" --data "$data" --out "$w/report"
    "$proreff" decisions "$w/runs" --data "$data" --out "$w/decisions"
    "$proreff" info "$data" >"$w/info.txt"
    if [ "${KEEP_CLOUDS:-0}" != 1 ]; then
      log "world $s: deleting its clouds (episodes kept in $w/runs)"
      find "$data" -mindepth 3 -maxdepth 3 -path '*/features/*' -type d -exec rm -rf {} +
    fi
    touch "$w/done"
  done
fi

if [ "${POOL:-1}" = 1 ]; then
  runs=() datas=()
  for d in "$WORK"/world-*/; do
    [ -f "$d/done" ] || continue
    s=$(basename "$d")
    runs+=("$d/runs") datas+=(--data "$DATA_ROOT/paper-${s#world-}")
  done
  if [ ${#runs[@]} -gt 0 ]; then
    log "pooling ${#runs[@]} worlds"
    "$proreff" report --worlds "${runs[@]}" --out "$WORK/pooled"
    "$proreff" decisions "${runs[@]}" "${datas[@]}" --out "$WORK/pooled/decisions"
    log "tables in $WORK/pooled/table.md (JSON: table.json), decisions in $WORK/pooled/decisions"
  fi
fi
