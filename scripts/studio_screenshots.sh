#!/usr/bin/env bash
# The README's studio screenshots (issue 13): studio_kettle.png, studio_cells.png and
# studio_agents.png, rendered headlessly (`proreff view --script`, OSMesa without a display), and
# each one's caption written from what that run printed (the studio's notices on stdout:
# app/studio/explore_actions.cpp, cells_coloring.cpp, agents_mode.cpp), not typed.
# A caption whose line is missing from the run's output stops the script (non-zero exit).
# Writes the screenshots, the scripts, the logs and the captions under OUT and prints the captions;
# UPDATE_README=1 copies the screenshots into screenshots/ and the captions into README.md's
# blocks studio-kettle, studio-cells and studio-agents (scripts/readme_block.sh). HUMAN=1 also
# runs scripts/human_study_demo.sh (the human_* screenshots and the human-demo block; it needs
# the main job's outputs in HUMAN_OUT, default out/, an X server or xvfb-run, and xdotool).
# Overridable: DATA, OUT, PROREFF (the binary), MODEL, BASE, SCAN (default: the first test
# scan), QUERY, CHALLENGES (default: made here with `proreff challenges` as
# scripts/run_default.sh makes it), CHALLENGE (default: SCAN-4), AGENTS, SEED, STEPS, CUT.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/default}
OUT=${OUT:-out/studio_screenshots}
proreff=${PROREFF:-build/app/proreff}
MODEL=${MODEL:-assets/fields/default.safetensors}
BASE=${BASE:-assets/fields/default_base.safetensors}
QUERY=${QUERY:-kettle}
AGENTS=${AGENTS:-qf-dino,proreff}
SEED=${SEED:-0}
STEPS=${STEPS:-3}
CUT=${CUT:-2.1}
HUMAN_OUT=${HUMAN_OUT:-out}

fail() {
  echo "studio_screenshots: $*" >&2
  exit 1
}
[ -x "$proreff" ] || fail "no proreff binary at $proreff (build it: bash scripts/build.sh; or set PROREFF)"
[ -d "$DATA" ] || fail "no data folder $DATA (run scripts/run_default.sh, or set DATA)"
[ -f "$DATA/scenes_test.txt" ] || fail "$DATA/scenes_test.txt: missing (not a data folder?)"
[ -f "$MODEL" ] || fail "no field $MODEL (set MODEL)"
[ -f "$BASE" ] || fail "no base field $BASE (set BASE)"
SCAN=${SCAN:-$(head -n 1 "$DATA/scenes_test.txt")}
[ -n "$SCAN" ] || fail "$DATA/scenes_test.txt: empty"
CHALLENGE=${CHALLENGE:-$SCAN-4}
world=$(basename "$DATA")
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
started=$SECONDS

# grab LOG ERE REPLACEMENT WHAT: the REPLACEMENT of the first line of LOG that the whole ERE
# matches (sed's \1, \2 ...); fails, naming WHAT, when no line does.
grab() {
  local got
  got=$(sed -nE "s/^$2\$/$3/p" "$1" | head -n 1)
  [ -n "$got" ] || fail "$1: no line '$2' ($4): has the studio's output changed?"
  printf '%s\n' "$got"
}
commas() { sed -E ':a;s/([0-9])([0-9]{3})($|[^0-9])/\1,\2\3/;ta' <<< "$1"; }
seconds() { awk -v ms="$1" 'BEGIN { printf "%.1f", ms / 1000 }'; }
code() { local IFS=$'\n'; sed 's/.*/`&`/' <<< "$*" | paste -sd, | sed 's/,/, /g'; }
num='(-?[0-9]+\.[0-9]+)'
int='([0-9]+)'

# studio NAME VIEW-OPTIONS...: runs the studio headlessly with the script lines of the arrays
# shot (before the screenshot) and after (after it) as OUT/NAME.txt, its stdout in OUT/NAME.log.
studio() {
  local name=$1
  shift
  printf '%s\n' "${shot[@]}" "screenshot $OUT/studio_$name.png" "${after[@]}" > "$OUT/$name.txt"
  echo "studio_screenshots: $name ..."
  env -u DISPLAY -u WAYLAND_DISPLAY "$proreff" view --data "$DATA" "$@" \
    --script "$OUT/$name.txt" > "$OUT/$name.log"
  grep -qxF "wrote $OUT/studio_$name.png" "$OUT/$name.log" || fail "$OUT/$name.log: no screenshot"
}

# 1. The text query, as scripts/run_default.sh renders it without a display; the shown points
# (ceiling cut applied) are counted by exporting them (README, "Export what you see").
shot=("cut on $CUT" "query $QUERY")
after=("export-cloud $OUT/kettle_shown.pcd")
studio kettle --scan "$SCAN"
rm -f "$OUT/kettle_shown.pcd"
log=$OUT/kettle.log
total=$(grab "$log" "scan $SCAN: $int viewpoints, $int floors, $int triangles, $int points \(.*\)" \
  '\4' "the scan")
best=$(grab "$log" "query $QUERY: max similarity $num at point $int \($num, $num, $num\)" \
  '\1 \2 \3 \4 \5' "the query's best point")
read -r sim index qx qy qz <<< "$best"
shown=$(grab "$log" "exported $int points \(.*\) to .*" '\1' "the shown points")
{
  echo "*\`proreff view\` headless on the \`$world\` world's test building $SCAN, text query" \
    "\"$QUERY\" (\`scripts/studio_screenshots.sh\`, $(date -u +%F): $(code "${shot[@]}")," \
    "\`screenshot F.png\` as \`--script\`, as \`scripts/run_default.sh\` renders it without a" \
    "display): $(commas "$shown") of $(commas "$total") points drawn under the $CUT m ceiling" \
    "cut; the best point, similarity $(printf '%.3f' "$sim"), is point $(commas "$index") at" \
    "($qx, $qy, $qz).*"
} | fmt -w 100 > "$OUT/kettle.md"

# 2. The cells colouring with both fields; after the screenshot, `level N` prints the level's D
# range and `fly-to-cell RANK` the centre of the RANK-th best cell.
shot=("query $QUERY" "level 0" "color cells")
after=("level 0" "fly-to-cell 1" "fly-to-cell 2" "fly-to-cell 3" "fly-to-cell 4" "level 1"
  "fly-to-cell 1")
studio cells --scan "$SCAN" --model "$MODEL" --base "$BASE"
log=$OUT/cells.log
scoring=$(grab "$log" "cells for \"$QUERY\" \(([^ ]+) \((.*)\)\): $int of $int cells scored, computed in $int ms \(map $int ms, $int cells clustered\)" \
  '\1 \3 \4 \5 \6 \7 \2' "the cells scoring")
read -r field scored cells ms map_ms clustered file <<< "$scoring"
level0=$(grab "$log" "level 0: r = $num m, Wasserstein D $num \.\. $num over $int cells" '\1 \2 \3' \
  "level 0's D")
level1=$(grab "$log" "level 1: r = $num m, Wasserstein D $num \.\. $num over $int cells" '\1 \2 \3' \
  "level 1's D")
read -r r0 lo0 hi0 <<< "$level0"
read -r r1 lo1 hi1 <<< "$level1"
# The fly-to lines in order: cells 1-4 at level 0, then cell 1 at level 1, as "(X, Y, Z)".
grep -E "^flew to cell [0-9]+ at \($num, $num, $num\)\$" "$log" |
  awk -F'[(), ]+' '{ printf "(%.1f, %.1f, %.1f)\n", $(NF - 3), $(NF - 2), $(NF - 1) }' > "$OUT/cells_flown.txt" || true
mapfile -t flown < "$OUT/cells_flown.txt"
[ "${#flown[@]}" = 5 ] || fail "$log: ${#flown[@]} 'flew to cell' lines, not 5"
apart=$(awk -F'[(), ]+' -v x="$qx" -v y="$qy" -v z="$qz" \
  '{ printf "%.1f", sqrt(($2 - x) ^ 2 + ($3 - y) ^ 2 + ($4 - z) ^ 2) }' <<< "${flown[0]}")
{
  echo "*The \`cells\` colouring on the same building, query \"$QUERY\", level r = $r0 m, the" \
    "$field field, $file ($(code "${shot[@]}"), \`screenshot F.png\` as \`--script\`, with" \
    "\`--model\` and \`--base\`; then $(code "${after[@]}") print the figures below):" \
    "$(commas "$total") points in $cells cells, $scored scored; the first scoring took" \
    "$(seconds "$ms") s off the UI thread ($(seconds "$map_ms") s to build the map of the whole" \
    "cloud, the rest for the K-means of its $clustered cells and the scoring). The lowest D at" \
    "r = $r0 m ($lo0; the highest $hi0) goes to the cell centred at ${flown[0]}, $apart m from" \
    "the query's most similar point ($qx, $qy, $qz); the next three are centred at ${flown[1]}," \
    "${flown[2]} and ${flown[3]}. At r = $r1 m D runs from $lo1 to $hi1 and the best cell is" \
    "the one at ${flown[4]}.*"
} | fmt -w 100 > "$OUT/cells.md"

# 3. Agents side by side, live: one decision a `step 1`, so the step line where an agent's
# outcome first shows says after how many decisions it ended (AgentsMode::summary).
if [ -z "${CHALLENGES:-}" ]; then
  CHALLENGES=$OUT/challenges.json
  [ -f "$CHALLENGES" ] ||
    "$proreff" challenges --data "$DATA" --split test --seed 1 --out "$CHALLENGES"
fi
[ -f "$CHALLENGES" ] || fail "no challenge file $CHALLENGES (set CHALLENGES, or leave it unset)"
grep -q "\"id\": *\"$CHALLENGE\"" "$CHALLENGES" || fail "$CHALLENGES has no challenge $CHALLENGE"
shot=("challenge $CHALLENGE")
for _ in $(seq "$STEPS"); do shot+=("step 1"); done
after=()
studio agents --challenges "$CHALLENGES" --agents "$AGENTS" --model "$MODEL" --seed "$SEED"
log=$OUT/agents.log
opened=$(grab "$log" \
  "agents: challenge $CHALLENGE \(([^ ]+) in $SCAN, from ([0-9a-f]+)\), seed $int, .*" '\1 \2 \3' \
  "the challenge")
read -r target start seed <<< "$opened"
grep -E '^step [0-9]+ of [0-9]+: ' "$log" > "$OUT/agents_steps.log" || true
[ "$(wc -l < "$OUT/agents_steps.log")" = "$STEPS" ] || fail "$log: not $STEPS step lines"
outcomes=$(awk -v agents="$AGENTS" -v steps="$STEPS" '
  function commas(n,  s) {
    s = ""
    while (length(n) > 3) { s = "," substr(n, length(n) - 2) s; n = substr(n, 1, length(n) - 3) }
    return n s
  }
  function times(k) { return k " decision" (k > 1 ? "s" : "") }
  { # step K of K: NAME path P visited V points N [(OUTCOME)]; ...
    sub(/^step [0-9]+ of [0-9]+: /, "")
    n = split($0, part, "; ")
    for (i = 1; i <= n; ++i) {
      if (split(part[i], w, " ") < 7 || w[2] != "path" || w[4] != "visited" || w[6] != "points") {
        print "studio_screenshots: bad step line: " $0 > "/dev/stderr"
        bad = 1
        exit 1
      }
      name = w[1]; path[name] = w[3]; points[name] = w[7]
      if (!(name in ended) && match(part[i], /\(.*\)$/)) {
        ended[name] = NR; outcome[name] = substr(part[i], RSTART + 1, RLENGTH - 2)
      }
    }
  }
  END {
    if (bad) exit 1
    m = split(agents, a, ",")
    for (i = 1; i <= m; ++i) {
      x = a[i]
      if (!(x in path)) { print "studio_screenshots: no agent " x " in the step lines" > "/dev/stderr"; exit 1 }
      if (!(x in ended)) s = x " is still searching after " times(steps)
      else if (outcome[x] ~ /^success, /) s = x " reaches a goal after " times(ended[x])
      else s = x " ends without success (" outcome[x] ") after " times(ended[x])
      s = s " (a path of " path[x] " viewpoints, " commas(points[x]) " points observed)"
      out = out (i == 1 ? "" : (i == m ? " and " : ", ")) s
    }
    print out
  }' "$OUT/agents_steps.log")
{
  echo "*${AGENTS//,/ and } side by side on challenge $CHALLENGE (find a $target from viewpoint" \
    "${start:0:8}...), live with seed $seed (headless: \`challenge $CHALLENGE\`, then \`step 1\`" \
    "$STEPS times and \`screenshot F.png\` as \`--script\`, \`--agents $AGENTS --model $MODEL" \
    "--seed $seed\`): $outcomes. The Agents panel shows the agent picker and the seed.*"
} | fmt -w 100 > "$OUT/agents.md"

for name in kettle cells agents; do
  echo
  echo "studio-$name ($OUT/studio_$name.png):"
  cat "$OUT/$name.md"
done
if [ "${UPDATE_README:-0}" = 1 ]; then
  mkdir -p screenshots
  for name in kettle cells agents; do
    cp "$OUT/studio_$name.png" "screenshots/studio_$name.png"
    bash scripts/readme_block.sh "studio-$name" "$OUT/$name.md"
  done
  echo "README.md's blocks studio-kettle, studio-cells, studio-agents and screenshots/studio_*.png updated."
fi
echo "Studio screenshots: $((SECONDS - started)) s."
if [ "${HUMAN:-0}" = 1 ]; then
  shots=$OUT
  [ "${UPDATE_README:-0}" = 1 ] && shots=screenshots
  DATA=$DATA OUT=$HUMAN_OUT SHOTS=$shots PROREFF=$proreff UPDATE_README=${UPDATE_README:-0} \
    bash scripts/human_study_demo.sh
fi
