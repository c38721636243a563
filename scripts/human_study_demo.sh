#!/usr/bin/env bash
# The human study end to end through the real window (issue 13): two stand-in participants
# driven by xdotool with the mouse and keyboard only (not people: each walks to the numbered
# circles at random from its own seed, backs up and looks around now and then, declares "I found
# it" at the view's centre at random and gives up after 30 actions), then `human-export` of each session and `report` of the main job's
# agents beside the humans on the same challenges. It shows that the study runs and is scored;
# its human row says nothing about people.
# Needs the main job's outputs (scripts/run_default.sh: DATA and OUT/challenges.json,
# OUT/runs), xdotool and a display (Xvfb is started when DISPLAY is unset). Writes the sessions,
# the exports and the tables under OUT/human_demo, and three screenshots to SHOTS.
# Overridable: DATA, OUT, SHOTS, PARTICIPANTS, COUNT, PROREFF (the binary); UPDATE_README=1
# writes the tables into README.md's "human-demo" block.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${DATA:-data/default}
OUT=${OUT:-out}
SHOTS=${SHOTS:-screenshots}
PARTICIPANTS=${PARTICIPANTS:-demo-a demo-b}
COUNT=${COUNT:-3}
proreff=${PROREFF:-build/app/proreff}
WORK=$OUT/human_demo
for f in "$OUT/challenges.json" "$OUT/runs/episodes.jsonl"; do
  [ -f "$f" ] || { echo "missing $f: run scripts/run_default.sh first" >&2; exit 1; }
done
command -v xdotool >/dev/null || { echo "needs xdotool (apt-get install xdotool)" >&2; exit 1; }
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x800x24" "$0" "$@"
fi
mkdir -p "$WORK/sessions" "$SHOTS"
# The practice must not be a study building: one challenge in the val house.
[ -f "$WORK/practice.json" ] || "$proreff" challenges --data "$DATA" --split val \
  --per-building 1 --seed 3 --out "$WORK/practice.json"

key() {  # held for 150 ms: the studio samples keys once a frame
  xdotool keydown "$1"
  sleep 0.15
  xdotool keyup "$1"
}
lines() { [ -f "$1" ] && wc -l < "$1" || echo 0; }
shot() { import -window root -crop 1280x720+0+0 "$1"; }

play() {  # participant
  local id=$1 session=$WORK/sessions/$1.jsonl
  RANDOM=$(printf '%s' "$id" | cksum | cut -d' ' -f1)
  "$proreff" view --human --backend glfw --data "$DATA" --challenges "$OUT/challenges.json" \
    --sessions "$WORK/sessions" --count "$COUNT" --practice "$WORK/practice.json" --seed 1 \
    --size 1280x720 \
    > "$WORK/$id.log" 2>&1 &
  local pid=$!
  xdotool search --sync --onlyvisible --name "ProReFF Studio" windowfocus --sync >/dev/null
  sleep 1
  xdotool type --delay 100 "$id"
  key Return
  sleep 1
  [ "$id" = "${PARTICIPANTS%% *}" ] && shot "$SHOTS/human_instructions.png"
  key p  # the practice: two moves, then give up (confirmed)
  sleep 3
  key 1
  sleep 2
  key g
  sleep 0.5
  key Return
  sleep 2
  key Return  # begin the study
  sleep 3
  local done=0 actions=0 challenges
  while ! grep -q "finished ($COUNT challenges)" "$WORK/$id.log"; do
    local before
    before=$(lines "$session")
    challenges=$(grep -c '"challenge"' "$session" || true)
    [ "${last:-}" != "$challenges" ] && actions=0 && last=$challenges
    actions=$((actions + 1))
    if [ $actions -gt 30 ]; then  # tired of it
      key g; sleep 0.5; key Return
    else
      case $((RANDOM % 25)) in
        0) xdotool mousemove --sync 640 350 click 1; sleep 0.3; key f ;;
        1 | 2) key b ;;
        3 | 4) key Left; key Left ;;
        *) key $((1 + RANDOM % 2)) ;;
      esac
    fi
    sleep 1.2
    if [ "$id" = "${PARTICIPANTS%% *}" ] && [ $done = 0 ] && [ "$(lines "$session")" -ge 5 ]; then
      shot "$SHOTS/human_challenge.png"
      done=1
    fi
    [ "$(lines "$session")" = "$before" ] && key 1 && sleep 1.2  # no marker 2 here: walk on
  done
  sleep 1
  [ "$id" = "${PARTICIPANTS%% *}" ] && shot "$SHOTS/human_summary.png"
  kill "$pid"
  wait "$pid" 2>/dev/null || true
}

exports=()
for id in $PARTICIPANTS; do
  echo "participant $id ..."
  play "$id"
  "$proreff" human-export "$WORK/sessions/$id.jsonl" --data "$DATA" \
    --challenges "$OUT/challenges.json" --out "$WORK/humans/$id.jsonl"
  exports+=("$WORK/humans/$id.jsonl")
done
"$proreff" report "$OUT/runs" "${exports[@]}" --data "$DATA" --out "$WORK/tables"
{
  episodes=$(cat "${exports[@]}" | grep -c . || true)
  echo "Measured by \`scripts/human_study_demo.sh\` ($(date -u +%F); stand-in participants" \
    "$PARTICIPANTS; $episodes human episodes):"
  echo
  sed -n '/^Humans beside each agent/,$p' "$WORK/tables/table.md"
  echo
  cat "$WORK/tables/humans.md"
} > "$WORK/readme_block.md"
if [ "${UPDATE_README:-0}" = 1 ]; then
  bash scripts/readme_block.sh human-demo "$WORK/readme_block.md"
fi
echo "Sessions: $WORK/sessions; tables: $WORK/tables/table.md; screenshots: $SHOTS/human_*.png"
