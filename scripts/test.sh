#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (CTest + GoogleTest). Without a display the
# tests run under Xvfb, so the real-window tests run too (OSMesa ones need no display).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
run=(ctest --test-dir build --output-on-failure -j"$(nproc)")
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1280x800x24" "${run[@]}"
else
  "${run[@]}"
fi
