#!/usr/bin/env bash
# The benchmark's protocol as a stated choice (issue 23, item 3): Table I under every combination
# of `search --step decision|edge`, `--observe path|destination` and `--stop-test patch|image` on
# one world, then `report --protocols`, which writes the sensitivity table (each agent's SR and
# SPL per combination, ProReFF's rank, and each combination's success-region share: how much of a
# building passes the stop test or is a goal). Resumable (each combination's search resumes).
# Defaults: world 1 of the `paper` preset as scripts/many_worlds.sh leaves it with KEEP_CLOUDS=1
# (its data folder, challenges and the empirical ceiling's table), 1 run seed.
# Overridable: DATA, CHALLENGES, WORK, MODEL, EMPIRICAL, SEEDS, AGENTS, THREADS, FOREIGN (1 adds
# --allow-foreign-field), PROREFF (the binary).
set -euo pipefail
cd "${REPO:-$(dirname "$0")/..}"
DATA=${DATA:-data/worlds/paper-1}
CHALLENGES=${CHALLENGES:-out/many_worlds/world-1/challenges.json}
WORK=${WORK:-out/protocols}
MODEL=${MODEL:-assets/fields/paper.safetensors}
EMPIRICAL=${EMPIRICAL:-out/many_worlds/empirical.safetensors}
SEEDS=${SEEDS:-1}
AGENTS=${AGENTS:-random,bfs,dfs,cow,qf-clip,qf-dino,proreff,proreff-blind,proreff-nofield,proreff-empirical,proreff-gt}
THREADS=${THREADS:-2}
proreff=${PROREFF:-build/app/proreff}
[ -x "$proreff" ] || bash scripts/build.sh
foreign=()
[ "${FOREIGN:-0}" = 1 ] && foreign=(--allow-foreign-field)
runs=()
for step in decision edge; do
  for observe in path destination; do
    for stop in patch image; do
      out=$WORK/$step-$observe-$stop
      echo "[protocols] --step $step --observe $observe --stop-test $stop -> $out"
      "$proreff" search --data "$DATA" --challenges "$CHALLENGES" --agents "$AGENTS" \
        --model "$MODEL" "${foreign[@]}" --empirical "$EMPIRICAL" --seeds "$SEEDS" \
        --threads "$THREADS" --step "$step" --observe "$observe" --stop-test "$stop" \
        --out "$out" >"$out.log" 2>&1 || { tail -5 "$out.log"; exit 1; }
      runs+=("$out")
    done
  done
done
"$proreff" report --protocols "${runs[@]}" --data "$DATA" --challenges "$CHALLENGES" \
  --out "$WORK/sensitivity"
echo "protocol sensitivity: $WORK/sensitivity/table.md (JSON: table.json)"
