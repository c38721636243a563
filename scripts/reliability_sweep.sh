#!/usr/bin/env bash
# Issue 26's sweep as CTest categories: each category's tests on the tiny world, run and counted
# (one line per category, then the total). `SANITIZE=1` adds the memory-checked run
# (scripts/sanitize.sh). Needs the build (scripts/build.sh); the window tests need a display
# (xvfb-run is used when none is set). Exit 1 when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/app/proreff ] || bash scripts/build.sh
run=(ctest --test-dir build -j"$(nproc)" --timeout 900)
[ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null && run=(xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}")
categories=(
  "options: every verb's options walked with NaN, inf, -1, 0, huge, empty, text|OptionWalk|CheckedOption|OptionChecks"
  "outputs over inputs, generate --force, leftover temporaries|OutputPolicy|Reliability.NoVerb|Reliability.Generate|Reliability.AKilled|TrainCli.Outputs"
  "bad cloud contents and corrupt files|Reliability.BadCloud|FeatureStore|BadInput|Refused|fuzz_smoke"
  "challenge files and empty inputs|Reliability.Every|Reliability.Empty|BenchmarkTest.BadInput"
  "runs resumed on other data, locks|Reliability.Resumes|SearchCli"
  "a full disk|DiskFull"
  "kill -9 at random moments|Killed"
)
failed=0
total=0
for entry in "${categories[@]}"; do
  name=${entry%%|*}
  regex=${entry#*|}
  log=$(mktemp)
  if "${run[@]}" -R "$regex" >"$log" 2>&1; then status=ok; else status=FAILED; failed=1; fi
  counts=$(grep -E 'tests passed' "$log" | tail -1)
  n=$(echo "$counts" | sed -E 's/.* out of ([0-9]+).*/\1/')
  total=$((total + ${n:-0}))
  printf '%-70s %s  (%s)\n' "$name" "$status" "$counts"
  [ "$status" = ok ] || grep -E '\*\*\*Failed|Timeout' "$log" || true
  rm -f "$log"
done
echo "sweep: $total tests over ${#categories[@]} categories"
if [ "${SANITIZE:-0}" = 1 ]; then bash scripts/sanitize.sh || failed=1; fi
exit $failed
