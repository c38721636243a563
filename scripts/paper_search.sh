#!/usr/bin/env bash
# Table I and II on the `paper` preset with the shipped paper fields (issue 12): the preset's 20
# test buildings (`generate --splits test`, the same world as the fields' train and val split, so
# the fields fit it without --allow-foreign-field), DINO at grid 16 and CLIP at its default grid,
# 5 challenges a building, the 7 agents and the 2 controls at 3 run seeds, ProReFF at the 4 taus
# of Table II, then `report` (SPL recomputed from the graphs, bootstrap intervals, paired
# differences) and the agent-path figure of one multi-floor challenge. About 25 GB of data and
# 35 minutes on 2 cores; re-running resumes (generate, extract and search skip what is done).
# Overridable: DATA, WORK, MODEL, SEEDS, TAUS, AGENTS, THREADS, FIGURE_CHALLENGE, PROREFF (the
# binary).
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/paper_test}
WORK=${WORK:-out/paper_search}
MODEL=${MODEL:-assets/fields/paper.safetensors}
SEEDS=${SEEDS:-1,2,3}
TAUS=${TAUS:-0.2,0.25,0.3,0.35}
AGENTS=${AGENTS:-random,bfs,dfs,cow,qf-clip,qf-dino,proreff,proreff-blind,proreff-nofield}
THREADS=${THREADS:-2}
proreff=${PROREFF:-build/app/proreff}
[ -x "$proreff" ] || bash scripts/build.sh

[ -f "$DATA/synthhouse.json" ] ||
  "$proreff" generate --preset paper --seed 1 --splits test --out "$DATA"
"$proreff" extract --data "$DATA" --encoder synth-dino --grid 16
"$proreff" extract --data "$DATA" --encoder synth-clip
mkdir -p "$WORK"
challenges=$WORK/challenges.json
[ -f "$challenges" ] ||
  "$proreff" challenges --data "$DATA" --split test --seed 1 --out "$challenges"
"$proreff" search --data "$DATA" --challenges "$challenges" --agents "$AGENTS" \
  --model "$MODEL" --tau "$TAUS" --seeds "$SEEDS" --threads "$THREADS" --out "$WORK/runs"
"$proreff" report "$WORK/runs" --data "$DATA" --out "$WORK/report"

# The agent-path figure: the first multi-floor challenge, Query Follower (DINO) against ProReFF.
figure_challenge=${FIGURE_CHALLENGE:-$(tr -d ' \n' <"$challenges" |
  grep -o '"id":"[^"]*","multi_floor":true' | head -1 | cut -d'"' -f4)}
if [ -n "$figure_challenge" ]; then
  "$proreff" figures --data "$DATA" --challenges "$challenges" --challenge "$figure_challenge" \
    --agents qf-dino,proreff --model "$MODEL" --seed 1 --out "$WORK/figures"
fi
echo "paper search: tables in $WORK/report/table.md (JSON: table.json); figure in $WORK/figures"
